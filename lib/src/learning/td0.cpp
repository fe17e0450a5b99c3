#include "footfall/learning/td0.hpp"

#include <array>
#include <string>

#include "footfall/error.hpp"

namespace footfall {

namespace {
constexpr std::array<std::string_view, 2> kNames{"correct", "seed-literal"};
}

std::string_view to_string(UpdateRule rule) { return kNames[static_cast<std::size_t>(rule)]; }

UpdateRule update_rule_from_string(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (name == kNames[i]) return static_cast<UpdateRule>(i);
  throw Error("unknown update rule '" + std::string(name) + "' (expected correct or seed-literal)");
}

std::span<const std::string_view> update_rule_names() { return kNames; }

void td0_update(Eigen::Ref<Eigen::VectorXd> w, const FeatureVector& phi, double delta, double alpha,
                UpdateRule rule) {
  switch (rule) {
    case UpdateRule::kSemiGradient:
      w += (alpha * delta) * phi;
      return;
    case UpdateRule::kSeedLiteral:
      w.array() += alpha * delta;
      return;
  }
}

}  // namespace footfall
