#include "footfall/planners/plan_drawing.hpp"

#include <algorithm>
#include <array>

namespace footfall::planners {

io::Image draw_plan(const FootholdMap& map, const PlanResult& plan, int target_pixels) {
  io::MapView view;
  io::Image img = io::draw_foothold_map(map, target_pixels, &view);
  const auto px = [&](const Eigen::Vector2d& p) { return view.to_pixel(p); };
  const io::Rgb white{255, 255, 255}, black{0, 0, 0}, grey{200, 200, 200};
  for (std::size_t k = 0; k < plan.support_triangles.size(); k += 10) {
    const auto& t = plan.support_triangles[k];
    for (int e = 0; e < 3; ++e) {
      const Eigen::Vector2d a = px(t[e]), b = px(t[(e + 1) % 3]);
      img.line(a.x(), a.y(), b.x(), b.y(), grey);
    }
  }
  for (std::size_t k = 1; k < plan.body_path.size(); ++k) {
    const Eigen::Vector2d a = px(plan.body_path[k - 1]), b = px(plan.body_path[k]);
    img.line(a.x(), a.y(), b.x(), b.y(), white, 3);
  }
  for (std::size_t k = 1; k < plan.com_track.size(); ++k) {
    const Eigen::Vector2d a = px(plan.com_track[k - 1].head<2>()),
                          b = px(plan.com_track[k].head<2>());
    img.line(a.x(), a.y(), b.x(), b.y(), black, 2);
  }
  static constexpr std::array<io::Rgb, 4> kLegColours{
      {{230, 40, 40}, {40, 90, 230}, {255, 150, 0}, {0, 200, 220}}};
  const double r = std::max(2.0, 0.012 * view.pixels_per_m);
  for (const Footstep& f : plan.footsteps) {
    const Eigen::Vector2d c = px(f.position_W.head<2>());
    img.disc(c.x(), c.y(), r + 1.0, black);
    img.disc(c.x(), c.y(), r, kLegColours[index(f.leg)]);
  }
  return img;
}

}  // namespace footfall::planners
