// What a user who only plans footsteps writes: their own height grid (a
// 6 m x 2 m floor with a 4 cm step up at x = 3 m and a strip of no support
// beside the path), footholds from it and a plan across it. It links
// footfall::planners alone; footfall::core comes with it. Prints one line and
// exits 0 when the plan succeeds.
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>

#include "footfall/model/foothold_map.hpp"
#include "footfall/planners/footstep_planner.hpp"

int main() {
  using namespace footfall;
  HeightGrid heights;
  heights.geometry.origin_W = {0.0, -1.0};
  heights.geometry.cell_m = 0.02;
  heights.geometry.nx = 300;
  heights.geometry.ny = 100;
  heights.height_m.resize(heights.geometry.cell_count());
  for (int j = 0; j < heights.geometry.ny; ++j)
    for (int i = 0; i < heights.geometry.nx; ++i) {
      const Eigen::Vector2d c = heights.geometry.centre_W(i, j);
      heights.at(i, j) =
          c.y() > 0.8 ? std::numeric_limits<float>::quiet_NaN() : (c.x() < 3.0 ? 0.0F : 0.04F);
    }

  planners::PlanRequest request;
  request.map = std::make_shared<FootholdMap>(FootholdMap::from_heights(heights));
  request.start = {0.5, 0.0, 0.0};
  request.goal = {5.5, 0.0};
  const planners::PlanResult plan = planners::FootstepPlanner().plan(request);
  const double last_z =
      plan.footsteps.empty() ? std::nan("") : plan.footsteps.back().position_W.z();
  std::printf("plan: %s, %d steps, last foot at z = %.2f m (%s)\n",
              std::string(planners::to_string(plan.status)).c_str(), plan.steps, last_z,
              plan.message.c_str());
  return plan.ok() ? 0 : 1;
}
