#include "libmatch/energy/fold_penalty.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "energy_test_util.h"
#include "test_support.h"

namespace libmatch {
namespace {

using testing::GradientCheckError;
using testing::RandomPoint;

double Term(double rest_area, const Eigen::Vector3d& normal, double margin, double weight,
            const Eigen::Vector3d y[3]) {
  double r = 0.0;
  EXPECT_TRUE(FoldPenaltyResidual(rest_area, normal, margin, weight)(y[0].data(), y[1].data(),
                                                                     y[2].data(), &r));
  return 0.5 * r * r;
}

// A triangle of area 0.5·|(1,0,0) × (0,2,0)| = 1 in the plane z = 0, normal +z.
const Eigen::Vector3d kFlat[3] = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}};
const Eigen::Vector3d kUp(0, 0, 1);

TEST(FoldPenalty, ZeroForATriangleFacingTheTarget) {
  EXPECT_EQ(Term(1.0, kUp, 0.2, 5.0, kFlat), 0.0);
  // Tilted by 60° about x, half the area along ñ: s = 0.5 ≥ margin 0.2.
  const Eigen::Vector3d tilted[3] = {
      {0, 0, 0}, {1, 0, 0}, {0, 2 * std::cos(M_PI / 3), 2 * std::sin(M_PI / 3)}};
  EXPECT_NEAR(Term(1.0, kUp, 0.2, 5.0, tilted), 0.0, 1e-15);
  // The same tilt against margin 0.8: weight · â · (0.8 − 0.5)².
  EXPECT_NEAR(Term(1.0, kUp, 0.8, 5.0, tilted), 5.0 * 0.09, 1e-12);
}

TEST(FoldPenalty, AFoldedTriangleCostsItsSignedAreaShortfall) {
  // Mirrored (two corners swapped): s = −1, term = weight · â · (margin + 1)²; rest area 0.5 ⇒ s =
  // −2.
  const Eigen::Vector3d folded[3] = {kFlat[0], kFlat[2], kFlat[1]};
  EXPECT_NEAR(Term(1.0, kUp, 0.1, 3.0, folded), 3.0 * 1.0 * 1.1 * 1.1, 1e-12);
  EXPECT_NEAR(Term(0.5, kUp, 0.1, 3.0, folded), 3.0 * 0.5 * 2.1 * 2.1, 1e-12);
  // A collapsed triangle (all corners on a line) sits at s = 0: weight · â · margin².
  const Eigen::Vector3d collapsed[3] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  EXPECT_NEAR(Term(1.0, kUp, 0.1, 3.0, collapsed), 3.0 * 0.01, 1e-14);
}

TEST(FoldPenalty, InvariantUnderRotationsOfTheTriangleAndNormalTogether) {
  std::mt19937 rng(41);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d y[3] = {RandomPoint(rng), RandomPoint(rng), RandomPoint(rng)};
    const Eigen::Vector3d z[3] = {R * y[0], R * y[1], R * y[2]};
    const Eigen::Vector3d n = RandomPoint(rng).normalized();
    EXPECT_NEAR(Term(0.3, n, 0.1, 2.0, y), Term(0.3, R * n, 0.1, 2.0, z), 1e-12);
  }
}

TEST(FoldPenalty, GradientCheckWhereItActs) {
  std::mt19937 rng(42);
  int checked = 0;
  while (checked < 20) {
    const Eigen::Vector3d y[3] = {RandomPoint(rng), RandomPoint(rng), RandomPoint(rng)};
    const Eigen::Vector3d n = RandomPoint(rng).normalized();
    const double s = n.dot((y[1] - y[0]).cross(y[2] - y[0])) / (2 * 0.4);
    if (s > 0.1 - 0.05) continue;  // keep away from the kink at s = margin
    std::string log;
    EXPECT_LT(GradientCheckError(FoldPenaltyResidual::Create(0.4, n, 0.1, 2.0),
                                 {y[0].data(), y[1].data(), y[2].data()}, &log),
              1e-5)
        << log;
    ++checked;
  }
}

}  // namespace
}  // namespace libmatch
