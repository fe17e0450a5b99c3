// PlanRequest fields from raw bytes (any double, NaN and infinities
// included) on a small flat map: plan() must return a status, never throw.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>

#include "footfall/model/foothold_map.hpp"
#include "footfall/planners/footstep_planner.hpp"

namespace {

struct Bytes {
  const std::uint8_t* data;
  std::size_t size;
  double next() {
    double v = 0.0;
    if (size >= sizeof v) {
      std::memcpy(&v, data, sizeof v);
      data += sizeof v;
      size -= sizeof v;
    }
    return v;
  }
};

const std::shared_ptr<const footfall::FootholdMap>& flat_map() {
  static const auto map = std::make_shared<const footfall::FootholdMap>(
      footfall::flat_foothold_map({-0.5, -1.0}, {3.5, 1.0}, 0.02));
  return map;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes b{data, size};
  footfall::planners::PlanRequest q;
  q.map = flat_map();
  q.start = {b.next(), b.next(), b.next()};
  q.goal = {b.next(), b.next()};
  q.goal_tolerance_m = b.next();
  q.robot.thigh_length_m = size > 48 ? b.next() : q.robot.thigh_length_m;
  q.robot.body_length_m = size > 56 ? b.next() : q.robot.body_length_m;
  // Budgets stay small so one input plans quickly.
  const double steps = b.next();  // any double: NaN, ±∞, huge, negative
  q.max_steps = std::isfinite(steps) ? static_cast<int>(std::fmod(steps, 60.0)) : -1;
  q.max_time_s = 0.05;
  q.body_path.max_iterations = 500;
  q.seed = static_cast<std::uint64_t>(size);
  // The dead-end check's depth, out of range too (−1 … 5), and each body-path planner.
  q.lookahead_steps = static_cast<int>(size % 7) - 1;
  q.body_path.planner = static_cast<footfall::planners::BodyPathPlanner>((size / 7) % 4);
  const footfall::planners::PlanResult r = footfall::planners::FootstepPlanner().plan(q);
  (void)footfall::planners::plan_to_json(r, q);
  return 0;
}
