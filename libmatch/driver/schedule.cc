#include "libmatch/driver/schedule.h"

#include <algorithm>
#include <cmath>

namespace libmatch {

double Schedule::operator()(int iteration) const {
  if (kind == Kind::kConstant || ramp_iterations <= 1) return kind == Kind::kConstant ? start : end;
  const double t = std::min(1.0, std::max(0, iteration) / static_cast<double>(ramp_iterations - 1));
  if (kind == Kind::kLinear) return start + (end - start) * t;
  return start * std::pow(end / start, t);
}

bool Schedule::Finished(int iteration) const {
  return kind == Kind::kConstant || iteration >= ramp_iterations - 1;
}

}  // namespace libmatch
