// A parameter schedule over outer iterations (paper §5.2: β increases linearly from 1e3 to 2e5).
#pragma once

namespace libmatch {

struct Schedule {
  enum class Kind { kConstant, kLinear, kGeometric };
  Kind kind = Kind::kConstant;
  double start = 0.0;  // value until iteration `from`
  double end = 0.0;    // value from iteration `from + ramp_iterations − 1` on
  int ramp_iterations = 0;
  // First iteration of the ramp (0: from the start). A later one holds `start` until then, for a
  // stage that begins once another schedule has finished (e.g. η raised after β's ramp).
  int from = 0;

  static Schedule Constant(double value) { return {Kind::kConstant, value, value, 0}; }
  static Schedule Linear(double start, double end, int iterations, int from = 0) {
    return {Kind::kLinear, start, end, iterations, from};
  }

  // Value at outer iteration k ≥ 0 (0-based), with j = k − from: `start` for j < 0, then
  // start + (end − start)·min(j / (N−1), 1) for linear, start·(end/start)^min(j/(N−1), 1) for
  // geometric, so iteration from + N − 1 is the first to use `end` (N = 1: a step at `from`).
  double operator()(int iteration) const;
  // True once the value has reached `end` and will stay there.
  bool Finished(int iteration) const;
};

}  // namespace libmatch
