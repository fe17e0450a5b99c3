// The library never writes to its host's stderr: OctoMap's chatter when an
// octree is read or written ("Reading binary octree type OcTree", " done.")
// stays inside footfall::terrain, and what it says about a damaged file
// reaches the caller in the Error instead.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "footfall/terrain/generators.hpp"
#include "footfall/terrain/terrain.hpp"
#include "test_support.hpp"

namespace footfall::terrain {
namespace {

using footfall::testing::read_text;
using footfall::testing::TempDir;
using footfall::testing::write_text;

/// Runs `f` with file descriptor 2 pointed at a temporary file, as a host
/// that collects its own stderr would, and returns what reached it.
template <typename F>
std::string stderr_of(F&& f) {
  std::fflush(stderr);
  std::FILE* capture = std::tmpfile();
  EXPECT_NE(capture, nullptr);
  const int saved = ::dup(2);
  EXPECT_GE(saved, 0);
  ::dup2(::fileno(capture), 2);
  const auto restore = [&] {
    std::fflush(stderr);
    ::dup2(saved, 2);
    ::close(saved);
  };
  try {
    f();
  } catch (...) {
    restore();
    std::fclose(capture);
    throw;
  }
  restore();
  std::string text(1 << 16, '\0');
  const ssize_t n = ::pread(::fileno(capture), text.data(), text.size(), 0);
  text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  std::fclose(capture);
  return text;
}

class QuietLibrary : public ::testing::Test {
 protected:
  void SetUp() override { ::unsetenv("FOOTFALL_VERBOSE"); }  // the opt-in to OctoMap's output
};

TEST_F(QuietLibrary, ReadingAndWritingOctreesWritesNothingToStderr) {
  const TempDir dir;
  const std::string scan = std::string(FOOTFALL_DATA_DIR) + "/terrains/scans/geb079.bt";
  GeneratorOptions g;
  g.kind = TerrainKind::kStairsUp;
  std::size_t leaves = 0;
  const std::string printed = stderr_of([&] {
    leaves += Terrain::load(scan).info().leaf_count;  // written by OctoMap's own tools
    const Terrain stairs = Terrain::from_heights(generate_heights(g));
    stairs.save(dir.file("stairs.bt"));
    stairs.save(dir.file("stairs.ot"));
    leaves += Terrain::load(dir.file("stairs.bt")).info().leaf_count;
    leaves += Terrain::load(dir.file("stairs.ot")).info().leaf_count;
    leaves += Terrain::load_any(dir.file("stairs.bt")).info().leaf_count;
    // The host's own stderr works again after each call, where it pointed.
    std::fprintf(stderr, "the host's line\n");
  });
  EXPECT_EQ(printed, "the host's line\n");
  EXPECT_GT(leaves, 4U);
}

TEST_F(QuietLibrary, WhatOctomapSaysAboutADamagedFileIsInTheErrorNotOnStderr) {
  const TempDir dir;
  const Terrain stairs = Terrain::from_heights(generate_heights(GeneratorOptions{}));
  stairs.save(dir.file("good.bt"));
  // A header whose node count is one more than the data holds: the node
  // stream is intact, so OctoMap reads it and then reports the mismatch.
  std::string bytes = read_text(dir.file("good.bt"));
  const auto at = bytes.find("size ") + 5;
  const auto end = bytes.find('\n', at);
  bytes.replace(at, end - at, std::to_string(std::stoull(bytes.substr(at, end - at)) + 1));
  const std::string path = dir.file("miscounted.bt");
  write_text(path, bytes);
  std::string message;
  const std::string printed = stderr_of([&] {
    try {
      (void)Terrain::load(path);
    } catch (const Error& e) {
      message = e.what();
    }
  });
  EXPECT_EQ(printed, "");
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("(OctoMap: ERROR: Tree size mismatch"), std::string::npos) << message;
}

}  // namespace
}  // namespace footfall::terrain
