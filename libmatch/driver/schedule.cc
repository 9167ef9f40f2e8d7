#include "libmatch/driver/schedule.h"

#include <algorithm>
#include <cmath>

namespace libmatch {

double Schedule::operator()(int iteration) const {
  if (kind == Kind::kConstant) return start;
  const int j = std::max(0, iteration) - from;
  if (j < 0) return start;
  if (ramp_iterations <= 1) return end;
  const double t = std::min(1.0, j / static_cast<double>(ramp_iterations - 1));
  if (kind == Kind::kLinear) return start + (end - start) * t;
  return start * std::pow(end / start, t);
}

bool Schedule::Finished(int iteration) const {
  return kind == Kind::kConstant || iteration >= from + std::max(1, ramp_iterations) - 1;
}

}  // namespace libmatch
