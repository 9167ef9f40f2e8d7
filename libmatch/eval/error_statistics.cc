#include "libmatch/eval/error_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "libmatch/util/error.h"

namespace libmatch {

double SortedQuantile(const Eigen::VectorXd& sorted, double q) {
  if (sorted.size() == 0) return std::numeric_limits<double>::quiet_NaN();
  const double position = q * static_cast<double>(sorted.size() - 1);
  const int lower = static_cast<int>(std::floor(position));
  const int upper = std::min<int>(lower + 1, static_cast<int>(sorted.size()) - 1);
  const double t = position - lower;
  if (t == 0.0 || sorted(lower) == sorted(upper)) return sorted(lower);
  if (std::isinf(sorted(upper))) return sorted(upper);
  return (1.0 - t) * sorted(lower) + t * sorted(upper);
}

ErrorStatistics SummarizeErrors(const Eigen::VectorXd& errors, double curve_max,
                                int curve_samples) {
  if (curve_samples < 2) throw InputError("error statistics: need at least 2 curve samples");
  if (!(curve_max > 0.0)) throw InputError("error statistics: curve maximum must be positive");
  ErrorStatistics s;
  s.count = static_cast<int>(errors.size());
  Eigen::VectorXd sorted = errors;
  for (int i = 0; i < sorted.size(); ++i)
    if (std::isnan(sorted(i)))
      throw InputError("error statistics: error " + std::to_string(i) + " is NaN");
  std::sort(sorted.data(), sorted.data() + sorted.size());

  double sum = 0.0;
  for (int i = 0; i < sorted.size(); ++i) {
    if (std::isinf(sorted(i)))
      ++s.num_infinite;
    else
      sum += sorted(i);
  }
  const int finite = s.count - s.num_infinite;
  s.mean = finite > 0 ? sum / finite : std::numeric_limits<double>::infinity();
  s.median = SortedQuantile(sorted, 0.5);
  s.p90 = SortedQuantile(sorted, 0.9);
  s.max = s.count > 0 ? sorted(s.count - 1) : 0.0;
  if (s.count == 0) s.mean = s.median = s.p90 = std::numeric_limits<double>::quiet_NaN();

  s.curve.thresholds = Eigen::VectorXd::LinSpaced(curve_samples, 0.0, curve_max);
  s.curve.fraction.resize(curve_samples);
  for (int k = 0; k < curve_samples; ++k) {
    const double x = s.curve.thresholds(k);
    const auto below =
        std::upper_bound(sorted.data(), sorted.data() + sorted.size(), x) - sorted.data();
    s.curve.fraction(k) = s.count > 0 ? static_cast<double>(below) / s.count : 0.0;
  }
  // Trapezoidal rule on the sampled curve.
  double area = 0.0;
  for (int k = 1; k < curve_samples; ++k)
    area += 0.5 * (s.curve.fraction(k) + s.curve.fraction(k - 1)) *
            (s.curve.thresholds(k) - s.curve.thresholds(k - 1));
  s.auc = area / curve_max;
  return s;
}

}  // namespace libmatch
