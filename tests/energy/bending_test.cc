#include "libmatch/energy/bending.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "energy_test_util.h"
#include "libmatch/energy/mismatch.h"
#include "libmatch/energy/reversibility.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

using testing::GradientCheckError;
using testing::RandomPoint;

struct HingePoints {
  Eigen::Vector3d p[4];  // y0, y1, o0, o1
};

HingePoints RandomHinge(std::mt19937& rng) {
  return {{RandomPoint(rng), RandomPoint(rng), RandomPoint(rng), RandomPoint(rng)}};
}

BendingRest RestOf(const HingePoints& h) { return BendingRest(h.p[0], h.p[1], h.p[2], h.p[3]); }

template <typename Residual>
double Term(const BendingRest& rest, const HingePoints& y) {
  double r = 0.0;
  EXPECT_TRUE(Residual(rest, 1.0)(y.p[0].data(), y.p[1].data(), y.p[2].data(), y.p[3].data(), &r));
  return 0.5 * r * r;
}

// A planar-ish hinge along the x axis; o1 is rotated by `angle` about the edge.
HingePoints FoldedHinge(double angle) {
  HingePoints h;
  h.p[0] = {0, 0, 0};
  h.p[1] = {1, 0, 0};
  h.p[2] = {0.4, 0.9, 0};  // t = (y0, y1, o0) lies in z = 0, normal +z
  h.p[3] = {0.6, -0.8 * std::cos(angle), -0.8 * std::sin(angle)};  // angle 0: flat, normal +z
  return h;
}

TEST(Bending, ZeroAtRest) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const HingePoints x = RandomHinge(rng);
    const BendingRest rest = RestOf(x);
    EXPECT_NEAR(Term<CosineBendingResidual>(rest, x), 0.0, 1e-24);
    EXPECT_NEAR(Term<DiscreteShellsBendingResidual>(rest, x), 0.0, 1e-24);
  }
}

TEST(Bending, FlatRestClosedForm) {
  // Flat rest, fold by φ: cos term (1 − cos φ)² l̂²/d̂, Discrete Shells φ² l̂²/d̂ (|φ| < π).
  const HingePoints flat = FoldedHinge(0.0);
  const BendingRest rest = RestOf(flat);
  const double area0 = 0.5 * 0.9, area1 = 0.5 * 0.8;
  const double l2_over_d = 1.0 / ((area0 + area1) / 3.0);
  EXPECT_NEAR(rest.length_sq_over_d, l2_over_d, 1e-14);
  for (double phi : {0.3, 1.0, 2.5, -1.2}) {
    const HingePoints y = FoldedHinge(phi);
    EXPECT_NEAR(Term<CosineBendingResidual>(rest, y), std::pow(1 - std::cos(phi), 2) * l2_over_d,
                1e-12);
    EXPECT_NEAR(Term<DiscreteShellsBendingResidual>(rest, y), phi * phi * l2_over_d, 1e-12);
  }
}

TEST(Bending, RigidMotionInvariance) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 100; ++trial) {
    const BendingRest rest = RestOf(RandomHinge(rng));
    const HingePoints y = RandomHinge(rng);
    Vertices Y(4, 3);
    for (int k = 0; k < 4; ++k) Y.row(k) = y.p[k].transpose();
    const Vertices Z = testing::RandomRigidMotion(Y, rng);
    HingePoints z;
    for (int k = 0; k < 4; ++k) z.p[k] = Z.row(k).transpose();
    const double scale = 4 * rest.length_sq_over_d;
    EXPECT_NEAR(Term<CosineBendingResidual>(rest, y), Term<CosineBendingResidual>(rest, z),
                1e-12 * scale);
    EXPECT_NEAR(Term<DiscreteShellsBendingResidual>(rest, y),
                Term<DiscreteShellsBendingResidual>(rest, z), 1e-10 * scale);
  }
}

TEST(Bending, CosinePeriodicDiscreteShellsJumpsAtPi) {
  // Rest folded by 2.8 rad; rotate t′ through a full turn about the hinge.
  const BendingRest rest = RestOf(FoldedHinge(2.8));
  const double step = 2 * M_PI / 720;
  double max_cos_jump = 0, max_ds_jump = 0;
  double prev_cos = Term<CosineBendingResidual>(rest, FoldedHinge(0.0));
  double prev_ds = Term<DiscreteShellsBendingResidual>(rest, FoldedHinge(0.0));
  for (int i = 1; i <= 720; ++i) {
    const HingePoints y = FoldedHinge(i * step);
    const double c = Term<CosineBendingResidual>(rest, y),
                 d = Term<DiscreteShellsBendingResidual>(rest, y);
    max_cos_jump = std::max(max_cos_jump, std::abs(c - prev_cos));
    max_ds_jump = std::max(max_ds_jump, std::abs(d - prev_ds));
    prev_cos = c;
    prev_ds = d;
  }
  // After 2π both are back where they started for the cosine, and the cosine never jumps:
  // its per-step change is bounded by |d/dφ| · step ≤ 4·l̂²/d̂·step.
  EXPECT_NEAR(Term<CosineBendingResidual>(rest, FoldedHinge(2 * M_PI)),
              Term<CosineBendingResidual>(rest, FoldedHinge(0.0)), 1e-12);
  EXPECT_LT(max_cos_jump, 4 * rest.length_sq_over_d * step);
  // Discrete Shells: θ wraps from +π to −π, so (θ̂ − θ)² jumps by ≈ (θ̂+π)² − (θ̂−π)² = 4πθ̂.
  EXPECT_GT(max_ds_jump, 0.9 * 4 * M_PI * 2.8 * 0.5 * rest.length_sq_over_d);
}

TEST(Bending, DegenerateTriangleMakesHingeInadmissible) {
  const BendingRest rest = RestOf(FoldedHinge(0.5));
  HingePoints y = FoldedHinge(1.0);
  y.p[3] = 0.3 * y.p[0] + 0.7 * y.p[1];  // t′ collapsed onto the edge
  std::unique_ptr<ceres::CostFunction> cost(CosineBendingResidual::Create(rest, 1.0));
  double r, jac[4][3];
  double* jacobians[4] = {jac[0], jac[1], jac[2], jac[3]};
  const double* blocks[4] = {y.p[0].data(), y.p[1].data(), y.p[2].data(), y.p[3].data()};
  ASSERT_TRUE(cost->Evaluate(blocks, &r, jacobians));
  EXPECT_EQ(r, 0.0);
  for (auto& row : jac)
    for (double v : row) EXPECT_EQ(v, 0.0);
  // A tiny but non-zero area (above 1e-10 of the rest area) keeps it admissible.
  y.p[3] += Eigen::Vector3d(0, 0, 1e-6);
  ASSERT_TRUE(cost->Evaluate(blocks, &r, jacobians));
  EXPECT_NE(r, 0.0);
}

TEST(Bending, GradientCheck) {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 60; ++trial) {
    const BendingRest rest = RestOf(RandomHinge(rng));
    const HingePoints y = RandomHinge(rng);
    const std::vector<const double*> blocks = {y.p[0].data(), y.p[1].data(), y.p[2].data(),
                                               y.p[3].data()};
    std::string log;
    EXPECT_LT(GradientCheckError(CosineBendingResidual::Create(rest, 0.7), blocks, &log), 1e-5)
        << log;
    EXPECT_LT(GradientCheckError(DiscreteShellsBendingResidual::Create(rest, 0.7), blocks, &log),
              1e-5)
        << log;
  }
}

// The Jacobian through the normals (cosine) and the model switch against autodiff on the twelve
// coordinates: residual bit for bit, Jacobian to round-off; masked out and degenerate hinges give
// zero derivatives (and a degenerate admissible hinge fails, as before).
TEST(Bending, OwnJacobianMatchesAutodiff) {
  std::mt19937 rng(12);
  for (BendingModel model : {BendingModel::kCosine, BendingModel::kDiscreteShells})
    for (int trial = 0; trial < 40; ++trial) {
      const HingePoints x = RandomHinge(rng);
      HingePoints y = RandomHinge(rng);
      if (trial == 1) y.p[2] = y.p[0];  // degenerate face 0
      const char admissible = trial == 2 ? 0 : 1;
      const bool free = trial == 1;  // no mask: the degenerate hinge is simply inactive
      const BendingResidual functor(model, RestOf(x), 1.7, free ? nullptr : &admissible);
      std::unique_ptr<ceres::CostFunction> autodiff(
          BendingResidual::Create(model, RestOf(x), 1.7, free ? nullptr : &admissible));
      const double* blocks[4] = {y.p[0].data(), y.p[1].data(), y.p[2].data(), y.p[3].data()};
      double r_ad = 0, r = 0, j_ad[4][3], j[4][3];
      double* jac_ad[4] = {j_ad[0], j_ad[1], j_ad[2], j_ad[3]};
      double* jac[4] = {j[0], j[1], j[2], j[3]};
      ASSERT_TRUE(autodiff->Evaluate(blocks, &r_ad, jac_ad));
      ASSERT_TRUE(
          functor.EvaluateWithJacobian(blocks[0], blocks[1], blocks[2], blocks[3], &r, jac));
      EXPECT_EQ(r, r_ad) << "trial " << trial;
      double scale = 0.0;
      for (auto& block : j_ad)
        for (double v : block) scale = std::max(scale, std::abs(v));
      for (int k = 0; k < 4; ++k)
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(j[k][c], j_ad[k][c], 1e-13 * std::max(scale, 1.0)) << "trial " << trial;
      if (trial == 1 || trial == 2) EXPECT_EQ(scale, 0.0);
    }
  // A degenerate hinge marked admissible fails on both paths.
  HingePoints y = RandomHinge(rng);
  y.p[3] = y.p[1];
  const char admissible = 1;
  const BendingResidual functor(BendingModel::kCosine, RestOf(RandomHinge(rng)), 1.0, &admissible);
  double r, j[4][3];
  double* jac[4] = {j[0], j[1], j[2], j[3]};
  EXPECT_FALSE(functor.EvaluateWithJacobian(y.p[0].data(), y.p[1].data(), y.p[2].data(),
                                            y.p[3].data(), &r, jac));
}

TEST(Bending, ZeroAreaRestIsAnInputError) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(2, 0, 0), d(0, -1, 0);
  EXPECT_THROW(BendingRest(a, b, c, d), InputError);
}

TEST(Mismatch, ValueAndGradientCheck) {
  std::mt19937 rng(14);
  const Eigen::Vector3d anchor = RandomPoint(rng), y = RandomPoint(rng);
  std::unique_ptr<ceres::CostFunction> cost(MismatchResidual::Create(anchor, 2.5));
  double r[3];
  const double* blocks[1] = {y.data()};
  ASSERT_TRUE(cost->Evaluate(blocks, r, nullptr));
  EXPECT_NEAR(0.5 * Eigen::Vector3d(r[0], r[1], r[2]).squaredNorm(),
              2.5 * (y - anchor).squaredNorm(), 1e-13);
  EXPECT_LT(GradientCheckError(MismatchResidual::Create(anchor, 2.5), {y.data()}), 1e-7);
}

TEST(Mismatch, TangentialRelaxationValueAndGradientCheck) {
  std::mt19937 rng(16);
  const Eigen::Vector3d anchor = RandomPoint(rng), y = RandomPoint(rng);
  const Eigen::Vector3d n = RandomPoint(rng).normalized(), d = y - anchor;
  const double tau = 0.1;
  std::unique_ptr<ceres::CostFunction> cost(MismatchResidual::Create(anchor, 2.5, n, tau));
  double r[3];
  const double* blocks[1] = {y.data()};
  ASSERT_TRUE(cost->Evaluate(blocks, r, nullptr));
  const double across = n.dot(d), along = (d - across * n).squaredNorm();
  EXPECT_NEAR(0.5 * Eigen::Vector3d(r[0], r[1], r[2]).squaredNorm(),
              2.5 * (across * across + tau * along), 1e-13);
  EXPECT_LT(GradientCheckError(MismatchResidual::Create(anchor, 2.5, n, tau), {y.data()}), 1e-7);
  // τ = 1 is the plain term whatever the normal.
  std::unique_ptr<ceres::CostFunction> plain(MismatchResidual::Create(anchor, 2.5, n, 1.0));
  ASSERT_TRUE(plain->Evaluate(blocks, r, nullptr));
  EXPECT_NEAR(0.5 * Eigen::Vector3d(r[0], r[1], r[2]).squaredNorm(), 2.5 * d.squaredNorm(), 1e-13);
}

TEST(Reversibility, ValueAndGradientCheck) {
  std::mt19937 rng(15);
  const Eigen::Vector3d bary(0.2, 0.5, 0.3), target = RandomPoint(rng);
  const Eigen::Vector3d a = RandomPoint(rng), b = RandomPoint(rng), c = RandomPoint(rng);
  std::unique_ptr<ceres::CostFunction> cost(ReversibilityResidual::Create(bary, target, 1.5));
  double r[3];
  const double* blocks[3] = {a.data(), b.data(), c.data()};
  ASSERT_TRUE(cost->Evaluate(blocks, r, nullptr));
  const Eigen::Vector3d q = 0.2 * a + 0.5 * b + 0.3 * c;
  EXPECT_NEAR(0.5 * Eigen::Vector3d(r[0], r[1], r[2]).squaredNorm(),
              1.5 * (q - target).squaredNorm(), 1e-13);
  EXPECT_LT(GradientCheckError(ReversibilityResidual::Create(bary, target, 1.5),
                               {a.data(), b.data(), c.data()}),
            1e-7);
}

}  // namespace
}  // namespace libmatch
