// A parameter schedule over outer iterations (paper §5.2: β increases linearly from 1e3 to 2e5).
#pragma once

namespace libmatch {

struct Schedule {
  enum class Kind { kConstant, kLinear, kGeometric };
  Kind kind = Kind::kConstant;
  double start = 0.0;  // value at iteration 0
  double end = 0.0;    // value from iteration `ramp_iterations` on
  int ramp_iterations = 0;

  static Schedule Constant(double value) { return {Kind::kConstant, value, value, 0}; }
  static Schedule Linear(double start, double end, int iterations) {
    return {Kind::kLinear, start, end, iterations};
  }

  // Value at outer iteration k ≥ 0 (0-based): start + (end − start)·min(k / (N−1), 1) for linear,
  // start·(end/start)^min(k/(N−1), 1) for geometric, so iteration N−1 is the first to use `end`.
  double operator()(int iteration) const;
  // True once the value has reached `end` and will stay there.
  bool Finished(int iteration) const;
};

}  // namespace libmatch
