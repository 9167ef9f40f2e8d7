// Helpers for the energy tests: gradient checks and random geometry.
#pragma once

#include <ceres/gradient_checker.h>

#include <Eigen/Core>
#include <memory>
#include <random>
#include <vector>

namespace libmatch::testing {

// Runs ceres::GradientChecker on `cost` (owned) at the given blocks; returns the maximum relative
// error between the autodiff and the central-difference Jacobians (DESIGN §4b: ~1e-6 expected).
inline double GradientCheckError(ceres::CostFunction* cost, std::vector<const double*> blocks,
                                 std::string* log = nullptr) {
  std::unique_ptr<ceres::CostFunction> owned(cost);
  ceres::NumericDiffOptions options;
  // The checker extrapolates (Ridders) from a first step of 1e-2·|x|; that wide a step straddles
  // the C¹-only switches of the terms (ψ at ε, the Taylor branch) and spoils the reference, so
  // start at 1e-4·|x| (still far above round-off).
  options.ridders_relative_initial_step_size = 1e-4;
  ceres::GradientChecker checker(
      owned.get(), static_cast<const std::vector<const ceres::Manifold*>*>(nullptr), options);
  ceres::GradientChecker::ProbeResults results;
  checker.Probe(blocks.data(), 1e-5, &results);
  if (log) *log = results.error_log;
  return results.maximum_relative_error;
}

inline Eigen::Vector3d RandomPoint(std::mt19937& rng, double scale = 1.0) {
  std::normal_distribution<double> n(0.0, scale);
  return {n(rng), n(rng), n(rng)};
}

}  // namespace libmatch::testing
