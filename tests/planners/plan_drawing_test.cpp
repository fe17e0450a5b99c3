// The plan picture: what a reader needs is in it, in PNG and in SVG.

#include "footfall/planners/plan_drawing.hpp"
#include "png_test_support.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "footfall/error.hpp"
#include "footfall/planners/footstep_planner.hpp"
#include "test_support.hpp"

namespace footfall::planners {
namespace {

using footfall::testing::expect_error;
using footfall::testing::read_text;
using footfall::testing::TempDir;

/// Flat ground over [0, 6] × [−1.5, 1.5] m with a hole (no support) at
/// x ∈ [2.5, 3], y > 0.6, and a ramp too steep to stand on (45°) at
/// x ∈ [4.5, 5], y < −0.6.
std::shared_ptr<const FootholdMap> terrain() {
  HeightGrid g = HeightGrid::flat({0.0, -1.5}, 300, 150, 0.02);
  for (int j = 0; j < g.geometry.ny; ++j)
    for (int i = 0; i < g.geometry.nx; ++i) {
      const Eigen::Vector2d p = g.geometry.centre_W(i, j);
      if (p.x() >= 2.5 && p.x() < 3.0 && p.y() > 0.6)
        g.at(i, j) = std::numeric_limits<float>::quiet_NaN();
      if (p.x() >= 4.5 && p.x() < 5.0 && p.y() < -0.6) g.at(i, j) = static_cast<float>(p.x() - 4.5);
    }
  return std::make_shared<const FootholdMap>(FootholdMap::from_heights(g));
}

PlanRequest request(int max_steps) {
  PlanRequest q;
  q.map = terrain();
  q.start = {0.6, 0.0, 0.0};
  q.goal = {4.0, 0.3};
  q.max_steps = max_steps;
  return q;
}

using Decoded = footfall::testing::DecodedPng;
using footfall::testing::decode_png;

/// Checks that every element of `xml` is closed in order, and returns the
/// first problem ("" when the tags balance).
std::string tag_balance_problem(const std::string& xml) {
  std::vector<std::string> open;
  for (std::size_t k = xml.find('<'); k != std::string::npos; k = xml.find('<', k + 1)) {
    const std::size_t end = xml.find('>', k);
    if (end == std::string::npos) return "a tag at " + std::to_string(k) + " does not end";
    const std::string tag = xml.substr(k + 1, end - k - 1);
    if (tag.starts_with("?") || tag.starts_with("!")) continue;
    if (tag.ends_with("/")) continue;
    const std::size_t name_end = tag.find_first_of(" \n\t/", tag.starts_with("/") ? 1 : 0);
    if (tag.starts_with("/")) {
      const std::string name =
          tag.substr(1, name_end == std::string::npos ? name_end : name_end - 1);
      if (open.empty() || open.back() != name) return "</" + name + "> closes nothing open";
      open.pop_back();
    } else {
      open.push_back(tag.substr(0, name_end));
    }
  }
  return open.empty() ? "" : "<" + open.back() + "> is never closed";
}

double distance(const io::Rgb& a, const io::Rgb& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

class PlanPicture : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ok_request_ = new PlanRequest(request(2000));
    ok_ = new PlanResult(FootstepPlanner().plan(*ok_request_));
    failed_request_ = new PlanRequest(request(6));
    failed_ = new PlanResult(FootstepPlanner().plan(*failed_request_));
  }
  static void TearDownTestSuite() {
    delete ok_request_;
    delete ok_;
    delete failed_request_;
    delete failed_;
  }
  static PlanRequest* ok_request_;
  static PlanResult* ok_;
  static PlanRequest* failed_request_;
  static PlanResult* failed_;
};
PlanRequest* PlanPicture::ok_request_ = nullptr;
PlanResult* PlanPicture::ok_ = nullptr;
PlanRequest* PlanPicture::failed_request_ = nullptr;
PlanResult* PlanPicture::failed_ = nullptr;

TEST_F(PlanPicture, PngShowsTheLegsTheStartTheGoalAndTheInvalidCellsWhereTheyAre) {
  ASSERT_EQ(ok_->status, PlanStatus::kSuccess) << ok_->message;
  const TempDir dir;
  const std::string path = dir.file("plan.png");
  write_plan_picture(path, PictureFormat::kPng, *ok_request_, *ok_);
  const std::string bytes = read_text(path);
  EXPECT_EQ(bytes, draw_plan(*ok_request_, *ok_, PictureFormat::kPng));  // the same bytes again

  const Decoded png = decode_png(bytes);
  ASSERT_EQ(png.status, CAIRO_STATUS_SUCCESS);
  const PlanPictureFrame f = plan_picture_frame(*ok_request_, *ok_);
  ASSERT_EQ(png.width, f.width);
  ASSERT_EQ(png.height, f.height);
  EXPECT_EQ(png.format, CAIRO_FORMAT_RGB24);
  // The map's longer side (6 m) has the default 900 pixels; margins around it.
  EXPECT_DOUBLE_EQ(f.map_width, 900.0);
  EXPECT_DOUBLE_EQ(f.map_height, 450.0);
  EXPECT_GT(f.width, f.map_left + f.map_width + 60.0);   // the colour bar
  EXPECT_GT(f.height, f.map_top + f.map_height + 60.0);  // axis labels and legend

  for (Leg leg : kLegs) EXPECT_GT(png.count(leg_colour(leg)), 20) << to_string(leg);
  EXPECT_EQ(png.at(f.to_pixel(ok_request_->goal)), kPictureColours.goal);
  EXPECT_EQ(png.at(f.to_pixel(ok_request_->start.head<2>())), kPictureColours.start);
  // The hole is drawn in its own colour, the ramp in the steep tint.
  EXPECT_EQ(png.at(f.to_pixel({2.75, 1.2})), foothold_reason_colour(FootholdReason::kNoSupport));
  const io::Rgb ramp = png.at(f.to_pixel({4.75, -1.2}));
  EXPECT_LT(distance(ramp, foothold_reason_colour(FootholdReason::kTooSteep)),
            distance(ramp, io::colour_map(0.5)));
  // Valid ground keeps its height colour: a flat part of the map is not tinted.
  const io::Rgb ground = png.at(f.to_pixel({1.5, -1.0}));
  EXPECT_LT(distance(ground, io::colour_map(0.0)), 30.0);
  // The title is written: dark text pixels in the band above the map.
  int dark = 0;
  for (int y = 0; y < static_cast<int>(f.map_top) - 4; ++y)
    for (int x = 0; x < png.width; ++x)
      dark += png.pixels[static_cast<std::size_t>(y) * png.width + x][0] < 80 ? 1 : 0;
  EXPECT_GT(dark, 300);
}

TEST_F(PlanPicture, AFailedPlanStillMarksItsGoalAndSaysWhyItFailed) {
  ASSERT_EQ(failed_->status, PlanStatus::kBudgetExhausted) << failed_->message;
  ASSERT_EQ(failed_->cause, FailureCause::kStepBudget);
  const Decoded png = decode_png(draw_plan(*failed_request_, *failed_, PictureFormat::kPng));
  ASSERT_EQ(png.status, CAIRO_STATUS_SUCCESS);
  const PlanPictureFrame f = plan_picture_frame(*failed_request_, *failed_);
  EXPECT_EQ(png.at(f.to_pixel(failed_request_->goal)), kPictureColours.goal);
  EXPECT_GT(png.count(kPictureColours.goal), 100);

  const std::string svg = draw_plan(*failed_request_, *failed_, PictureFormat::kSvg);
  EXPECT_EQ(tag_balance_problem(svg), "");
  EXPECT_NE(svg.find("<title>budget_exhausted (step_budget), 6 steps"), std::string::npos)
      << svg.substr(0, 600);
  EXPECT_NE(svg.find("goal (4.00, 0.30)"), std::string::npos);
  EXPECT_NE(svg.find(failed_->message), std::string::npos);
}

TEST_F(PlanPicture, SvgIsBalancedXmlWithTheTitleLegendAndAxisLabels) {
  const TempDir dir;
  const std::string path = dir.file("plan.svg");
  PlanPictureOptions o;
  o.label = "flat & hole";
  write_plan_picture(path, PictureFormat::kSvg, *ok_request_, *ok_, o);
  const std::string svg = read_text(path);
  ASSERT_TRUE(svg.starts_with("<?xml")) << svg.substr(0, 100);
  EXPECT_EQ(tag_balance_problem(svg), "");
  const PlanPictureFrame f = plan_picture_frame(*ok_request_, *ok_, o);
  EXPECT_NE(svg.find("viewBox=\"0 0 " + std::to_string(f.width) + " " + std::to_string(f.height)),
            std::string::npos);
  EXPECT_NE(svg.find("<title>flat &amp; hole: success, "), std::string::npos);
  for (const char* word : {"LF", "RF", "LH", "RH", "body path", "COM track", "support triangle",
                           "start", "goal (0.15 m tolerance)", "no support", "too steep",
                           "too rough", "near edge", "scale bar: ", "x [m]", "y [m]", "height [m]"})
    EXPECT_NE(svg.find(word), std::string::npos) << word;
  // Drawn, not only described: the map as an image and the text as glyphs.
  EXPECT_NE(svg.find("<image"), std::string::npos);
  EXPECT_GT(svg.find("xlink:href=\"#glyph"), svg.find("<desc>"));
}

TEST(PlanPictureErrors, BadPathsOptionsAndRequestsAreNamed) {
  PlanRequest q = request(1);
  PlanResult none;
  expect_error(
      [&] { write_plan_picture("/nonexistent-folder/p.png", PictureFormat::kPng, q, none); },
      {"/nonexistent-folder/p.png"});
  EXPECT_EQ(picture_format_from_path("a/b.SVG"), PictureFormat::kSvg);
  EXPECT_EQ(picture_format_from_path("b.png"), PictureFormat::kPng);
  expect_error([] { (void)picture_format_from_path("plan.jpg"); }, {"plan.jpg", ".png or .svg"});
  expect_error([] { (void)picture_format_from_path("a.png/plan"); }, {"a.png/plan"});
  PlanPictureOptions o;
  o.map_pixels = 10;
  expect_error([&] { (void)draw_plan(q, none, PictureFormat::kPng, o); }, {"map_pixels", "10"});
  o = {};
  o.triangles_every = -1;
  expect_error([&] { (void)draw_plan(q, none, PictureFormat::kSvg, o); }, {"triangles_every"});
  q.map = nullptr;
  expect_error([&] { (void)draw_plan(q, none, PictureFormat::kPng); }, {"no map"});
}

TEST(PlanPictureErrors, AnInvalidRequestIsStillDrawnWithItsGoalOffTheMapNamed) {
  PlanRequest q = request(10);
  q.goal = {50.0, std::numeric_limits<double>::quiet_NaN()};
  const PlanResult r = FootstepPlanner().plan(q);
  ASSERT_EQ(r.status, PlanStatus::kInvalidRequest);
  q.goal = {50.0, 0.0};
  const std::string svg = draw_plan(q, r, PictureFormat::kSvg);
  EXPECT_NE(svg.find("<title>invalid_request (invalid_request)"), std::string::npos);
  EXPECT_NE(svg.find("goal (50.00, 0.00) (off the map)"), std::string::npos);
  q.goal = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()};
  q.start = {1e300, -1e300, std::numeric_limits<double>::quiet_NaN()};
  const Decoded png = decode_png(draw_plan(q, r, PictureFormat::kPng));  // nothing to mark
  ASSERT_EQ(png.status, CAIRO_STATUS_SUCCESS);
  EXPECT_GT(png.width, 0);
}

}  // namespace
}  // namespace footfall::planners
