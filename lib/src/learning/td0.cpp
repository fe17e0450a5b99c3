#include "footfall/learning/td0.hpp"

#include <array>
#include <string>

#include "footfall/error.hpp"
#include "footfall/name_table.hpp"

namespace footfall {

namespace {
constexpr NameTable<UpdateRule, 2> kTable{"update rule", {"correct", "seed-literal"}};
}  // namespace

std::string_view to_string(UpdateRule value) { return kTable.name(value); }
UpdateRule update_rule_from_string(std::string_view name) { return kTable.parse(name); }
std::span<const std::string_view> update_rule_names() { return kTable.all(); }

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
