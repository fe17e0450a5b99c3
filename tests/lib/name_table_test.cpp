#include "footfall/name_table.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace footfall {
namespace {

enum class Colour { kRed, kGreen, kBlue };
constexpr NameTable<Colour, 3> kColours{"colour", {"red", "green", "blue"}};

TEST(NameTable, NamesAndParsesEveryEnumerator) {
  for (std::string_view name : kColours.all()) EXPECT_EQ(kColours.name(kColours.parse(name)), name);
  EXPECT_EQ(kColours.parse("blue"), Colour::kBlue);
  EXPECT_EQ(kColours.name(Colour::kGreen), "green");
}

TEST(NameTable, UnknownNameListsTheKnownOnes) {
  testing::expect_error([] { (void)kColours.parse("mauve"); },
                        {"unknown colour 'mauve' (expected red, green or blue)"});
  testing::expect_error([] { (void)kColours.parse(""); }, {"unknown colour ''"});
}

}  // namespace
}  // namespace footfall
