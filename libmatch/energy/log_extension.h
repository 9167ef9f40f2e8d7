// The C¹ linear continuation of the logarithm used by the membrane barrier (paper §4, DESIGN §3):
//   ψ(d) = log d                     for d ≥ ε
//   ψ(d) = log ε + (d − ε)/ε         for d < ε   (the tangent of log at ε)
// −ψ is the paper's barrier −log det G, finite and differentiable for every d (also d ≤ 0).
// It is applied to det G by both forms of the membrane term; the "loss-like" triple
// (value, first, second derivative) is what a hand-written Newton or barrier code needs.
#pragma once

#include <cmath>

namespace libmatch {

template <typename T>
T ExtendedLog(const T& d, double epsilon) {
  using std::log;
  if (d >= epsilon) return log(d);
  return d / epsilon + (std::log(epsilon) - 1.0);
}

// ψ and its first two derivatives at d: out[0] = ψ(d), out[1] = ψ′(d), out[2] = ψ″(d).
inline void ExtendedLogDerivatives(double d, double epsilon, double out[3]) {
  if (d >= epsilon) {
    out[0] = std::log(d);
    out[1] = 1.0 / d;
    out[2] = -1.0 / (d * d);
  } else {
    out[0] = std::log(epsilon) + (d - epsilon) / epsilon;
    out[1] = 1.0 / epsilon;
    out[2] = 0.0;
  }
}

}  // namespace libmatch
