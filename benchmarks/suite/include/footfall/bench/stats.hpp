#pragma once
/// @file
/// The small statistics the suite summary needs.

#include <vector>

namespace footfall::bench {

/// A confidence interval for a proportion, within [0, 1].
struct Interval {
  double low{0.0};   ///< the interval's lower end
  double high{0.0};  ///< the interval's upper end
};

/// Wilson score interval for `successes` of `n` (95 % by default); [0, 1] for n = 0.
Interval wilson_interval(int successes, int n, double z = 1.959963984540054);

/// Two-sided exact binomial test of k successes in n trials with p = ½: the
/// exact McNemar test on the discordant pairs, and the sign test. 1 for n = 0.
double binomial_two_sided_p(int k, int n);

/// Median of the values (NaN for none); the values are copied.
double median(std::vector<double> values);
/// Linear-interpolation quantile q in [0, 1] (NaN for none).
double quantile(std::vector<double> values, double q);

}  // namespace footfall::bench
