#include "footfall/learning/td0.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "footfall/error.hpp"

namespace footfall {
namespace {

// A deterministic chain s0 → s1 → … → s4 → end with reward r_k on leaving s_k
// and one-hot features: V(s_k) = Σ_{j≥k} γ^{j−k} r_j, which TD(0) must find.
TEST(Td0, ConvergesToTheKnownValueOfAChain) {
  constexpr int kStates = 5;
  const double rewards[kStates] = {0.5, -1.0, 2.0, 0.0, 1.0};
  const double gamma = 0.9;
  Eigen::VectorXd w = Eigen::VectorXd::Zero(kStates);
  auto phi = [](int k) {
    FeatureVector f = FeatureVector::Zero(kStates);
    f[k] = 1.0;
    return f;
  };
  for (int episode = 0; episode < 2000; ++episode) {
    for (int k = 0; k < kStates; ++k) {
      const bool terminal = k == kStates - 1;
      const double v_next = terminal ? 0.0 : w.dot(phi(k + 1));
      const double delta = td_error(rewards[k], v_next, w.dot(phi(k)), gamma, terminal);
      td0_update(w, phi(k), delta, 0.1, UpdateRule::kSemiGradient);
    }
  }
  double expected = 0.0;
  for (int k = kStates - 1; k >= 0; --k) {
    expected = rewards[k] + gamma * expected;
    EXPECT_NEAR(w[k], expected, 1e-9) << "state " << k;
  }
}

TEST(Td0, LiteralUpdateKeepsWeightsAMultipleOfOnes) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(4);
  FeatureVector phi(4);
  phi << 1.0, 0.0, -2.0, 5.0;
  td0_update(w, phi, 0.7, 0.05, UpdateRule::kSeedLiteral);
  td0_update(w, phi, -0.2, 0.05, UpdateRule::kSeedLiteral);
  EXPECT_NEAR(w[0], 0.05 * 0.5, 1e-15);
  EXPECT_EQ((w.array() - w[0]).abs().maxCoeff(), 0.0);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(4);
  td0_update(g, phi, 1.0, 0.5, UpdateRule::kSemiGradient);
  EXPECT_EQ(g, Eigen::VectorXd(0.5 * phi));
}

TEST(Td0, TerminalErrorIgnoresTheNextValue) {
  EXPECT_DOUBLE_EQ(td_error(-100.0, 1e9, 2.0, 0.95, true), -102.0);
  EXPECT_DOUBLE_EQ(td_error(1.0, 10.0, 2.0, 0.5, false), 4.0);
}

TEST(Td0, UpdateRuleNames) {
  EXPECT_EQ(update_rule_from_string("correct"), UpdateRule::kSemiGradient);
  EXPECT_EQ(update_rule_from_string("seed-literal"), UpdateRule::kSeedLiteral);
  EXPECT_THROW(update_rule_from_string("td-lambda"), Error);
}

}  // namespace
}  // namespace footfall
