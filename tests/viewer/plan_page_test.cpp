// The 3-D plan page's content: the embedded plan is the plan, three.js is
// inlined, nothing is fetched, and bad input is named.

#include "footfall/viewer/plan_page.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "footfall/error.hpp"
#include "test_support.hpp"
#include "viewer_test_plan.hpp"

namespace footfall::viewer {
namespace {

using footfall::testing::expect_error;
using footfall::testing::read_text;
using footfall::testing::TempDir;
using nlohmann::json;
using planners::PlanRequest;
using planners::PlanResult;

/// The text of the page's element that starts with `open` (up to </script>).
std::string element(const std::string& page, const std::string& open) {
  const std::size_t at = page.find(open);
  if (at == std::string::npos) return "";
  const std::size_t begin = at + open.size();
  return page.substr(begin, page.find("</script>", begin) - begin);
}

json embedded_plan(const std::string& page) {
  return json::parse(element(page, R"(<script type="application/json" id="plan-data">)"));
}

std::string base64_decode(std::string_view in) {
  static const std::string kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned bits = 0;
  int count = 0;
  for (char c : in) {
    const std::size_t v = kAlphabet.find(c);
    if (v == std::string::npos) break;  // '=' padding
    bits = (bits << 6U) | static_cast<unsigned>(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out.push_back(static_cast<char>((bits >> static_cast<unsigned>(count)) & 0xFFU));
    }
  }
  return out;
}

class PlanPage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    request_ = new PlanRequest(footfall::testing::viewer_request());
    plan_ = new PlanResult(planners::FootstepPlanner().plan(*request_));
  }
  static void TearDownTestSuite() {
    delete request_;
    delete plan_;
  }
  static PlanRequest* request_;
  static PlanResult* plan_;
};
PlanRequest* PlanPage::request_ = nullptr;
PlanResult* PlanPage::plan_ = nullptr;

TEST_F(PlanPage, EmbedsEveryFootstepTheTrianglesTracksStartAndGoal) {
  ASSERT_TRUE(plan_->ok()) << plan_->message;
  ASSERT_GT(plan_->footsteps.size(), 20U);
  const json d = embedded_plan(plan_page(*request_, *plan_));
  EXPECT_EQ(d["status"], "success");
  ASSERT_EQ(d["footsteps"].size(), plan_->footsteps.size());
  for (std::size_t k = 0; k < plan_->footsteps.size(); ++k) {
    const planners::Footstep& f = plan_->footsteps[k];
    const json& g = d["footsteps"][k];
    EXPECT_EQ(g["leg"], std::string(to_string(f.leg))) << k;
    EXPECT_EQ(g["step"], f.step_index) << k;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(g["position"][c].get<double>(), f.position_W[c], 1e-4);
  }
  EXPECT_EQ(d["support_triangles"].size(), plan_->support_triangles.size());
  EXPECT_EQ(d["com_track"].size(), plan_->com_track.size());
  EXPECT_EQ(d["body_path"].size(), plan_->body_path.size());
  // 2-D points stand on the terrain: the last triangle's corners on the step.
  const json& last = d["support_triangles"].back();
  EXPECT_NEAR(last[0][2].get<double>(), 0.08, 1e-4);
  EXPECT_NEAR(d["goal"][0].get<double>(), 3.4, 1e-9);
  EXPECT_NEAR(d["goal"][2].get<double>(), 0.08, 1e-4);               // the goal is on the step
  EXPECT_NEAR(d["start"][3].get<double>(), plan_->start.z(), 1e-4);  // the yaw
  // The colours are the plan pictures'.
  for (Leg leg : kLegs) {
    const io::Rgb c = planners::leg_colour(leg);
    char hex[8];
    std::snprintf(hex, sizeof hex, "#%02x%02x%02x", c[0], c[1], c[2]);
    EXPECT_EQ(d["colours"]["legs"][std::string(to_string(leg))], hex);
  }
}

TEST_F(PlanPage, TheTerrainIsTheMapsHeightsAndReasonsAtEveryCellWhenSmall) {
  const json t = embedded_plan(plan_page(*request_, *plan_))["terrain"];
  const FootholdMap& map = *request_->map;
  ASSERT_EQ(t["stride"], 1);
  ASSERT_EQ(t["nx"], map.geometry().nx);
  ASSERT_EQ(t["ny"], map.geometry().ny);
  ASSERT_EQ(t["heights"].size(), map.cells().size());
  int holes = 0;
  for (std::size_t k = 0; k < map.cells().size(); ++k) {
    const FootholdCell& c = map.cells()[k];
    EXPECT_EQ(t["reasons"][k], static_cast<int>(c.reason)) << k;
    if (std::isnan(c.height_m)) {
      EXPECT_TRUE(t["heights"][k].is_null()) << k;
      ++holes;
    } else {
      EXPECT_NEAR(t["heights"][k].get<double>(), c.height_m, 1e-4) << k;
    }
  }
  EXPECT_EQ(holes, 20 * 27);  // the hole: 20 columns × 27 rows (y from 0.46)
}

TEST_F(PlanPage, ALargeMapIsSampledToTheVertexBound) {
  PlanPageOptions o;
  o.max_vertices = 1000;
  const json t = embedded_plan(plan_page(*request_, *plan_, o))["terrain"];
  const int nx = t["nx"], ny = t["ny"], stride = t["stride"];
  EXPECT_LE(nx * ny, 1000);
  EXPECT_GT(nx * ny, 1000 / 2);  // the smallest stride that fits, not a coarser one
  EXPECT_EQ(stride, 5);          // 200 × 100 cells → 40 × 20
  EXPECT_EQ(t["heights"].size(), static_cast<std::size_t>(nx * ny));
  EXPECT_NEAR(t["spacing_m"].get<double>(), 0.1, 1e-9);
  // Vertex (a, b) is cell (5a, 5b): its height (none in the hole) and reason.
  const FootholdMap& map = *request_->map;
  EXPECT_NEAR(t["first_vertex"][0].get<double>(), map.geometry().centre_W(0, 0).x(), 1e-9);
  int holes = 0;
  for (int b = 0; b < ny; ++b)
    for (int a = 0; a < nx; ++a) {
      const FootholdCell& c = map.cell(5 * a, 5 * b);
      const json& h = t["heights"][static_cast<std::size_t>(a + b * nx)];
      EXPECT_EQ(t["reasons"][static_cast<std::size_t>(a + b * nx)], static_cast<int>(c.reason));
      if (std::isnan(c.height_m)) {
        EXPECT_TRUE(h.is_null()) << a << ", " << b;
        ++holes;
      } else {
        EXPECT_NEAR(h.get<double>(), c.height_m, 1e-4) << a << ", " << b;
      }
    }
  EXPECT_EQ(holes, 4 * 5);  // of the hole's 20 × 27 cells, columns 80-95 and rows 75-95
}

TEST_F(PlanPage, ThreeIsInlinedAndNothingIsFetched) {
  const std::string page = plan_page(*request_, *plan_);
  const json map = json::parse(element(page, R"(<script type="importmap">)"));
  const std::string prefix = "data:text/javascript;base64,";
  for (const char* name : {"three", "three-core", "three/addons/controls/OrbitControls.js"}) {
    ASSERT_TRUE(map["imports"].contains(name)) << name;
    EXPECT_TRUE(map["imports"][name].get<std::string>().starts_with(prefix)) << name;
  }
  const std::string core =
      base64_decode(map["imports"]["three-core"].get<std::string>().substr(prefix.size()));
  EXPECT_NE(core.find("const REVISION = '187'"), std::string::npos);
  const std::string three =
      base64_decode(map["imports"]["three"].get<std::string>().substr(prefix.size()));
  EXPECT_NE(three.find("from 'three-core'"), std::string::npos);
  EXPECT_EQ(three.find("./three.core.js"), std::string::npos);  // a data: module cannot resolve it
  // No URL to fetch and no file to load beside the page.
  EXPECT_EQ(page.find("http:"), std::string::npos);
  EXPECT_EQ(page.find("https:"), std::string::npos);
  EXPECT_EQ(page.find(" src="), std::string::npos);
  EXPECT_EQ(page.find(" href="), std::string::npos);
  EXPECT_EQ(page.find(kPlanDataMarker), std::string::npos);
}

TEST_F(PlanPage, AMessageCannotEndTheScriptElement) {
  PlanResult r = *plan_;
  r.message = "<!-- </script><script>alert(1)</script>";
  const std::string page = plan_page(*request_, r);
  EXPECT_EQ(embedded_plan(page)["message"], r.message);
  EXPECT_EQ(page.find("<script>alert"), std::string::npos);
}

TEST_F(PlanPage, IsWrittenAtomicallyAndAFailedPlanStillShowsItsGoal) {
  TempDir dir;
  const std::string path = dir.file("plan.html");
  write_plan_page(path, *request_, *plan_);
  EXPECT_EQ(read_text(path), plan_page(*request_, *plan_));

  PlanRequest q = *request_;
  q.max_steps = 6;
  const PlanResult failed = planners::FootstepPlanner().plan(q);
  ASSERT_FALSE(failed.ok());
  const json d = embedded_plan(plan_page(q, failed));
  EXPECT_NE(d["status"], "success");
  EXPECT_EQ(d["message"], failed.message);
  EXPECT_NEAR(d["goal"][0].get<double>(), 3.4, 1e-9);
}

TEST_F(PlanPage, BadInputIsNamed) {
  TempDir dir;
  PlanRequest no_map = *request_;
  no_map.map = nullptr;
  expect_error([&] { (void)plan_page(no_map, *plan_); }, {"no foothold map"});
  PlanRequest empty = *request_;
  empty.map = std::make_shared<const FootholdMap>();
  expect_error([&] { (void)plan_page(empty, *plan_); }, {"empty"});
  PlanPageOptions few;
  few.max_vertices = 3;
  expect_error([&] { (void)plan_page(*request_, *plan_, few); }, {"max_vertices", "3"});

  PlanPageOptions missing;
  missing.template_path = dir.file("none.html");
  expect_error([&] { (void)plan_page(*request_, *plan_, missing); }, {"template", "none.html"});
  PlanPageOptions no_marker;
  no_marker.template_path = dir.file("plain.html");
  write_plan_page(dir.file("ok.html"), *request_, *plan_);  // any file without the marker
  std::filesystem::copy_file(dir.file("ok.html"), no_marker.template_path);
  expect_error([&] { (void)plan_page(*request_, *plan_, no_marker); },
               {"plain.html", kPlanDataMarker});

  expect_error([&] { write_plan_page(dir.file("no/such/folder/p.html"), *request_, *plan_); },
               {"no/such/folder/p.html"});
  expect_error([&] { write_plan_page(dir.file(""), *request_, *plan_); }, {});
}

TEST(PlanPageTemplate, OwnTemplateGetsThePlanAtItsMarker) {
  TempDir dir;
  const std::string path = dir.file("t.html");
  {
    std::ofstream(path) << "<p>before</p><script type=\"application/json\" id=\"plan-data\">"
                        << kPlanDataMarker << "</script><p>after</p>";
  }
  const PlanRequest q = footfall::testing::viewer_request();
  PlanResult r;  // a refused request: no steps, still a page
  r.message = "refused";
  PlanPageOptions o;
  o.template_path = path;
  const std::string page = plan_page(q, r, o);
  EXPECT_TRUE(page.starts_with("<p>before</p>"));
  EXPECT_TRUE(page.ends_with("</script><p>after</p>"));
  const json d = embedded_plan(page);
  EXPECT_EQ(d["footsteps"].size(), 0U);
  EXPECT_EQ(d["message"], "refused");
  EXPECT_NEAR(d["start"][0].get<double>(), 0.5, 1e-9);  // the request's start
}

}  // namespace
}  // namespace footfall::viewer
