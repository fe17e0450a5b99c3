#pragma once
/// @file
/// The TD(0) update of a linear value (report Algorithm 1, DESIGN.md §2).

#include <Eigen/Core>
#include <span>
#include <string_view>

#include "footfall/learning/features.hpp"

namespace footfall {

/// How a TD error changes the weights.
enum class UpdateRule : std::uint8_t {
  /// "correct": the semi-gradient update W ← W + α·δ·φ(s).
  kSemiGradient,
  /// "seed-literal": the report's Algorithm 1, W_i ← W_i + α·δ for every i.
  /// W stays a multiple of (1, …, 1), so V = k·Σφ has one free parameter.
  kSeedLiteral,
};

/// The rule's name, as accepted by update_rule_from_string ("correct").
std::string_view to_string(UpdateRule rule);
/// @throws Error naming the unknown rule.
UpdateRule update_rule_from_string(std::string_view name);
/// Every rule's name, in the enum's order, for help texts.
std::span<const std::string_view> update_rule_names();

/// δ = r + γ·V̂(s') − V̂(s), with V̂(s') = 0 when `terminal`.
inline double td_error(double reward, double v_next, double v, double gamma, bool terminal) {
  return reward + (terminal ? 0.0 : gamma * v_next) - v;
}

/// Applies one TD(0) step with error `delta` at features `phi`.
void td0_update(Eigen::Ref<Eigen::VectorXd> w, const FeatureVector& phi, double delta, double alpha,
                UpdateRule rule);

}  // namespace footfall
