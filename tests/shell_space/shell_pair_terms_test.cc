#include "libmatch/shell_space/shell_pair_terms.h"

#include <gtest/gtest.h>

#include <random>

#include "../energy/energy_test_util.h"

namespace libmatch {
namespace {

using testing::GradientCheckError;
using testing::RandomPoint;

// The pair terms at double values equal the fixed-rest functors (the matcher's terms) to round-off.
TEST(ShellPairTerms, AgreeWithTheFixedRestTerms) {
  std::mt19937 rng(3);
  ElasticParams params;
  params.mu = 1.3;
  params.lambda = 0.7;
  double worst_membrane = 0.0, worst_bending = 0.0;
  for (int trial = 0; trial < 500; ++trial) {
    Eigen::Vector3d x[4], y[4];
    for (int k = 0; k < 4; ++k) x[k] = RandomPoint(rng), y[k] = RandomPoint(rng);
    if (trial % 5 == 0) y[2] = y[0] + 1e-3 * (y[1] - y[0]) + 1e-4 * RandomPoint(rng);  // below ε
    double fixed[4], pair[4];
    const MembraneRest rest(x[0], x[1], x[2]);
    ASSERT_TRUE(MembraneResidual(rest, params.mu, params.lambda, params.epsilon, 2.5)(
        y[0].data(), y[1].data(), y[2].data(), fixed));
    ASSERT_TRUE(MembranePairResidual(params.mu, params.lambda, params.epsilon, 2.5)(
        x[0].data(), x[1].data(), x[2].data(), y[0].data(), y[1].data(), y[2].data(), pair));
    for (int k = 0; k < 4; ++k)
      worst_membrane =
          std::max(worst_membrane, std::abs(fixed[k] - pair[k]) / (1.0 + std::abs(fixed[k])));

    const BendingRest hinge(x[0], x[1], x[2], x[3]);
    for (BendingModel model : {BendingModel::kCosine, BendingModel::kDiscreteShells}) {
      double r_fixed = 0.0, r_pair = 0.0;
      std::unique_ptr<ceres::CostFunction> cost(CreateBendingResidual(model, hinge, 0.8));
      const double* blocks[4] = {y[0].data(), y[1].data(), y[2].data(), y[3].data()};
      ASSERT_TRUE(cost->Evaluate(blocks, &r_fixed, nullptr));
      ASSERT_TRUE(BendingPairResidual(model, 0.8)(x[0].data(), x[1].data(), x[2].data(),
                                                  x[3].data(), y[0].data(), y[1].data(),
                                                  y[2].data(), y[3].data(), &r_pair));
      worst_bending =
          std::max(worst_bending, std::abs(r_fixed - r_pair) / (1.0 + std::abs(r_fixed)));
    }
  }
  EXPECT_LT(worst_membrane, 1e-12);
  EXPECT_LT(worst_bending, 1e-12);
}

// Moderate deformations of random rest shells, as on a path (wild random pairs give hinges whose
// finite-difference reference is poor for the fixed-rest terms too).
TEST(ShellPairTerms, GradientCheckInBothShells) {
  std::mt19937 rng(4);
  ElasticParams params;
  for (int trial = 0; trial < 40; ++trial) {
    Eigen::Vector3d x[4], y[4];
    for (int k = 0; k < 4; ++k) x[k] = RandomPoint(rng), y[k] = x[k] + RandomPoint(rng, 0.3);
    std::string log;
    EXPECT_LT(
        GradientCheckError(
            MembranePairResidual::Create(params, 1.5),
            {x[0].data(), x[1].data(), x[2].data(), y[0].data(), y[1].data(), y[2].data()}, &log),
        1e-5)
        << log;
    // θ jumps by 2π at ±π (bending.h): no finite-difference reference near there.
    const bool near_jump = std::abs(BendingRest(x[0], x[1], x[2], x[3]).angle) > 0.9 * M_PI ||
                           std::abs(BendingRest(y[0], y[1], y[2], y[3]).angle) > 0.9 * M_PI;
    for (BendingModel model : {BendingModel::kCosine, BendingModel::kDiscreteShells}) {
      if (model == BendingModel::kDiscreteShells && near_jump) continue;
      EXPECT_LT(GradientCheckError(BendingPairResidual::Create(model, 0.7),
                                   {x[0].data(), x[1].data(), x[2].data(), x[3].data(), y[0].data(),
                                    y[1].data(), y[2].data(), y[3].data()},
                                   &log),
                1e-5)
          << log;
    }
  }
}

TEST(ShellPairTerms, ZeroAreaRestFailsTheEvaluation) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(2, 0, 0), d(0, -1, 0), e(0, 1, 0);
  double r[4];
  EXPECT_FALSE(MembranePairResidual(1, 1, 1e-4, 1)(a.data(), b.data(), c.data(), a.data(), b.data(),
                                                   e.data(), r));
  EXPECT_FALSE(BendingPairResidual(BendingModel::kCosine, 1)(
      a.data(), b.data(), c.data(), d.data(), a.data(), b.data(), e.data(), d.data(), r));
}

}  // namespace
}  // namespace libmatch
