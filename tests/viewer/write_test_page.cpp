// Writes the page the browser test opens: write_test_page OUT.html
#include <cstdio>
#include <exception>

#include "footfall/viewer/plan_page.hpp"
#include "viewer_test_plan.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fputs("usage: write_test_page OUT.html\n", stderr);
    return 2;
  }
  try {
    const footfall::planners::PlanRequest q = footfall::testing::viewer_request();
    const footfall::planners::PlanResult r = footfall::planners::FootstepPlanner().plan(q);
    footfall::viewer::PlanPageOptions o;
    o.label = "viewer test";
    footfall::viewer::write_plan_page(argv[1], q, r, o);
    std::printf("%s: %s, %zu footsteps\n", argv[1],
                std::string(footfall::planners::to_string(r.status)).c_str(), r.footsteps.size());
    return r.ok() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "write_test_page: %s\n", e.what());
    return 1;
  }
}
