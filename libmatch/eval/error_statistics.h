// Summary of a set of non-negative errors (one per point or per triangle): mean, median, 90th
// percentile and the cumulative curve "fraction of errors ≤ x" on a grid x ∈ [0, curve_max]
// (the standard cumulative error graph of Kim, Lipman, Funkhouser 2011).
//
// Infinite errors (e.g. the conformal distortion of a triangle mapped to a segment) are kept: they
// count as above every threshold and sort last for the percentiles, but the mean is taken over
// the finite errors only and `num_infinite` says how many were left out. NaN is refused.
#pragma once

#include <Eigen/Core>

namespace libmatch {

struct CumulativeCurve {
  Eigen::VectorXd thresholds;  // #samples, 0 … curve_max evenly spaced
  Eigen::VectorXd fraction;    // #samples, fraction of errors ≤ thresholds(k), non-decreasing
};

struct ErrorStatistics {
  int count = 0;         // number of errors summarised
  int num_infinite = 0;  // how many of them are +∞
  double mean = 0.0;     // over the finite errors
  double median = 0.0;   // percentiles interpolate linearly between order statistics
  double p90 = 0.0;
  double max = 0.0;
  // Area under the cumulative curve divided by curve_max: 1 when every error is 0, 0 when every
  // error exceeds curve_max.
  double auc = 0.0;
  CumulativeCurve curve;
};

// errors: #n, each ≥ 0 or +∞. curve_samples ≥ 2.
ErrorStatistics SummarizeErrors(const Eigen::VectorXd& errors, double curve_max, int curve_samples);

// The q-quantile (q ∈ [0, 1]) of `sorted` (ascending), linear between order statistics.
double SortedQuantile(const Eigen::VectorXd& sorted, double q);

}  // namespace libmatch
