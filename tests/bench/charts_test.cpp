// The suite's charts (cairo) and report.html.

#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include "charts.hpp"
#include "footfall/bench/outputs.hpp"
#include "footfall/bench/suite.hpp"
#include "png_test_support.hpp"
#include "test_support.hpp"
#include "tiny_suite.hpp"

namespace footfall::bench {
namespace {

namespace fs = std::filesystem;
using footfall::testing::read_text;
using footfall::testing::TempDir;

using ChartFn = std::string (*)(const SuiteInfo&, const std::vector<RunRow>&);
const std::map<std::string, ChartFn> kChartFiles{{"success.png", success_plot_png},
                                                 {"margin.png", margin_plot_png},
                                                 {"time_per_plan.png", time_plot_png},
                                                 {"steps_per_metre.png", steps_per_metre_plot_png}};

using Decoded = footfall::testing::DecodedPng;
using footfall::testing::decode_png;

std::string base64_decoded(std::string_view text) {
  static const std::string kDigits =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::uint32_t v = 0;
  int bits = 0;
  for (char c : text) {
    if (c == '=') break;
    const std::size_t d = kDigits.find(c);
    if (d == std::string::npos) {
      ADD_FAILURE() << "not base64: " << c;
      return out;
    }
    v = (v << 6U) | static_cast<std::uint32_t>(d);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((v >> bits) & 0xFFU);
    }
  }
  return out;
}

class Charts : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    suite_ =
        std::make_unique<Suite>(parse_suite(footfall::bench::testing::tiny_suite(), "", "tiny"));
    info_ = std::make_unique<SuiteInfo>(SuiteInfo::of(*suite_));
    result_ = std::make_unique<BenchResult>(run_suite(*suite_, {.threads = 2}));
  }
  static void TearDownTestSuite() {
    result_.reset();
    info_.reset();
    suite_.reset();
  }
  /// The share of scorer `label`'s runs that succeeded.
  static double success_rate(const std::string& label) {
    int n = 0, ok = 0;
    for (const RunRow& r : result_->rows)
      if (r.scorer == label) {
        ++n;
        ok += r.status == planners::PlanStatus::kSuccess;
      }
    return n ? static_cast<double>(ok) / n : 0.0;
  }
  static std::unique_ptr<Suite> suite_;
  static std::unique_ptr<SuiteInfo> info_;
  static std::unique_ptr<BenchResult> result_;
};
std::unique_ptr<Suite> Charts::suite_;
std::unique_ptr<SuiteInfo> Charts::info_;
std::unique_ptr<BenchResult> Charts::result_;

TEST_F(Charts, DecodeAsPngAtTheLayoutsSizeInTheScorersColours) {
  // flat, stairs_up and "all" × three scorers.
  const charts::Size size = charts::chart_size(3, 3);
  EXPECT_GE(size.width, 640);
  EXPECT_LT(charts::chart_size(3, 3).width, charts::chart_size(12, 3).width);
  const std::vector<std::string> labels{"hand", "zero", "rand"};
  for (std::size_t k = 0; k < labels.size(); ++k)
    for (std::size_t j = 0; j < k; ++j)
      EXPECT_NE(charts::scorer_colour(k), charts::scorer_colour(j)) << k << " " << j;
  for (const auto& [file, draw] : kChartFiles) {
    SCOPED_TRACE(file);
    const std::string png = draw(*info_, result_->rows);
    ASSERT_EQ(png.rfind("\x89PNG\r\n\x1a\n", 0), 0U);
    const Decoded d = decode_png(png);
    ASSERT_EQ(d.status, CAIRO_STATUS_SUCCESS);
    EXPECT_EQ(d.width, size.width);
    EXPECT_EQ(d.height, size.height);
    // At least the legend's swatch (12 × 12 inside its edge) in each scorer's colour.
    for (std::size_t k = 0; k < labels.size(); ++k)
      EXPECT_GE(d.count(charts::scorer_colour(k)), 144) << labels[k];
  }
  // Success bars: the "all" bar alone is about 300 px × the rate tall and 14 px wide.
  const Decoded success = decode_png(success_plot_png(*info_, result_->rows));
  for (std::size_t k = 0; k < labels.size(); ++k)
    EXPECT_GE(success.count(charts::scorer_colour(k)),
              144 + static_cast<int>(14 * 0.8 * 300 * success_rate(labels[k])))
        << labels[k];
  EXPECT_GT(success_rate("hand"), 0.5);  // so the bound above says something
}

TEST_F(Charts, AreDeterministicAndFollowTheRows) {
  std::vector<RunRow> failed = result_->rows;
  for (RunRow& r : failed)
    if (r.scorer == "hand") r.status = planners::PlanStatus::kFell;
  std::vector<RunRow> slower = result_->rows;
  for (RunRow& r : slower) r.time_total_s *= 10.0;
  for (const auto& [file, draw] : kChartFiles) {
    SCOPED_TRACE(file);
    const std::string a = draw(*info_, result_->rows);
    EXPECT_EQ(a, draw(*info_, result_->rows));
    if (file == "success.png") {
      EXPECT_NE(a, draw(*info_, failed));
    }
    if (file == "time_per_plan.png") {
      EXPECT_NE(a, draw(*info_, slower));
    }
  }
  // A suite with no runs still draws its axes.
  const Decoded empty = decode_png(margin_plot_png(*info_, {}));
  EXPECT_EQ(empty.status, CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(empty.width, charts::chart_size(1, 3).width);
}

TEST_F(Charts, TheNewFilesAreFootfallsOutputs) {
  for (const auto& [file, draw] : kChartFiles) EXPECT_TRUE(is_output_file(file)) << file;
  EXPECT_TRUE(is_output_file("report.html"));
  EXPECT_TRUE(is_output_file("report.html.tmp.42"));
  EXPECT_FALSE(is_output_file("report.htm"));
  EXPECT_FALSE(is_output_file("time.png"));
}

/// The summary's table rows, as report.html writes them.
std::vector<std::string> table_rows_as_html(const std::string& md) {
  std::vector<std::string> rows;
  std::istringstream in(md);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.rfind("|", 0) != 0) {
      header = true;
      continue;
    }
    if (line.find_first_not_of("|-: ") == std::string::npos) continue;  // the separator
    const std::string cell = header ? "th" : "td";
    std::string html = "<tr>";
    std::stringstream cells(line.substr(1, line.size() - 2));
    for (std::string c; std::getline(cells, c, '|');) {
      c = c.substr(c.find_first_not_of(' '),
                   c.find_last_not_of(' ') - c.find_first_not_of(' ') + 1);
      if (c.rfind("**", 0) == 0) c = "<strong>" + c.substr(2, c.size() - 4) + "</strong>";
      html += "<" + cell + ">" + c + "</" + cell + ">";
    }
    rows.push_back(html + "</tr>");
    header = false;
  }
  return rows;
}

TEST_F(Charts, ReportIsOneSelfContainedPageWithTheSummaryChartsAndPictures) {
  const TempDir tmp;
  const std::string dir = tmp.file("out");
  write_outputs(dir, *info_, *result_, {1, 1}, 2);
  const std::string html = read_text(dir + "/report.html");
  ASSERT_EQ(html.rfind("<!DOCTYPE html>", 0), 0U);
  EXPECT_NE(html.find("<title>footfall suite tiny</title>"), std::string::npos);
  EXPECT_NE(html.find("<h1>Suite <code>tiny</code>: 12 runs</h1>"), std::string::npos);

  // The summary's tables, row by row (rows of the same numbers).
  const std::vector<std::string> rows = table_rows_as_html(read_text(dir + "/summary.md"));
  EXPECT_GT(rows.size(), 20U);
  for (const std::string& row : rows) EXPECT_NE(html.find(row), std::string::npos) << row;
  EXPECT_NE(html.find("<tr><td><strong>all</strong></td><td>4</td>"), std::string::npos);

  // Every picture in the folder, embedded byte for byte; nothing else loaded.
  std::multiset<std::string> embedded, files;
  for (std::size_t k = html.find("src=\""); k != std::string::npos;
       k = html.find("src=\"", k + 1)) {
    const std::string prefix = "src=\"data:image/png;base64,";
    ASSERT_EQ(html.compare(k, prefix.size(), prefix), 0) << html.substr(k, 80);
    const std::size_t start = k + prefix.size();
    embedded.insert(
        base64_decoded(std::string_view(html).substr(start, html.find('"', start) - start)));
  }
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".png") files.insert(read_text(e.path().string()));
  EXPECT_EQ(files.size(), kChartFiles.size() + 4);  // and the plans of 2 kinds × 2 compared scorers
  EXPECT_TRUE(embedded == files) << embedded.size() << " embedded, " << files.size() << " files";
  for (const char* outside : {"http://", "https://", "<link", "<script", "url(", "href="})
    EXPECT_EQ(html.find(outside), std::string::npos) << outside;
}

}  // namespace
}  // namespace footfall::bench
