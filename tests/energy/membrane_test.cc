#include "libmatch/energy/membrane.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "energy_test_util.h"
#include "libmatch/energy/log_extension.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

using testing::GradientCheckError;
using testing::RandomPoint;

struct Triangle {
  Eigen::Vector3d p[3];
};

Triangle RandomTriangle(std::mt19937& rng) {
  return {{RandomPoint(rng), RandomPoint(rng), RandomPoint(rng)}};
}

double ScalarForm(const MembraneRest& rest, const ElasticParams& p, const Triangle& y) {
  const double yy[9] = {y.p[0][0], y.p[0][1], y.p[0][2], y.p[1][0], y.p[1][1],
                        y.p[1][2], y.p[2][0], y.p[2][1], y.p[2][2]};
  double e = 0.0;
  MembraneEnergy(rest, p.mu, p.lambda, p.epsilon, 1.0)(yy, &e);
  return e;
}

double ResidualForm(const MembraneRest& rest, const ElasticParams& p, const Triangle& y) {
  double r[4];
  EXPECT_TRUE(MembraneResidual(rest, p.mu, p.lambda, p.epsilon, 1.0)(y.p[0].data(), y.p[1].data(),
                                                                     y.p[2].data(), r));
  double e = 0.0;
  for (double v : r) {
    EXPECT_TRUE(std::isfinite(v));
    e += 0.5 * v * v;
  }
  return e;
}

// The scale of the direct formula's summands: the round-off of W is relative to this, not to W.
double SummandScale(const MembraneRest& rest, const ElasticParams& p, const Triangle& y) {
  const Eigen::Vector3d e1 = y.p[1] - y.p[0], e2 = y.p[2] - y.p[0];
  const double trace = rest.ginv11 * e1.squaredNorm() + 2 * rest.ginv12 * e1.dot(e2) +
                       rest.ginv22 * e2.squaredNorm();
  const double det = e1.cross(e2).squaredNorm() * rest.det_ginv;
  return rest.area * (0.5 * p.mu * trace + 0.25 * p.lambda * det +
                      (0.5 * p.mu + 0.25 * p.lambda) * std::abs(ExtendedLog(det, p.epsilon)) +
                      p.mu + 0.25 * p.lambda);
}

TEST(LogExtension, ContinuousAndC1AtEpsilon) {
  for (double eps : {1e-4, 1e-2, 0.3}) {
    const double below = ExtendedLog(eps * (1 - 1e-12), eps), above = ExtendedLog(eps, eps);
    EXPECT_NEAR(below, above, 1e-10);
    double lo[3], hi[3];
    ExtendedLogDerivatives(eps * (1 - 1e-9), eps, lo);
    ExtendedLogDerivatives(eps * (1 + 1e-9), eps, hi);
    EXPECT_NEAR(lo[0], hi[0], 1e-8);
    EXPECT_NEAR(lo[1] * eps, hi[1] * eps, 1e-8);  // ψ′ = 1/ε from both sides
    // The continuation is finite (and linear) at and below 0.
    EXPECT_DOUBLE_EQ(ExtendedLog(0.0, eps), std::log(eps) - 1.0);
    EXPECT_DOUBLE_EQ(ExtendedLog(-eps, eps), std::log(eps) - 2.0);
  }
}

TEST(Membrane, FormsAgreeOnRandomTriangles) {
  std::mt19937 rng(1);
  ElasticParams p;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  int below_epsilon = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    p.mu = 0.2 + 2 * u(rng);
    p.lambda = 0.2 + 2 * u(rng);
    p.epsilon = trial % 2 ? 1e-4 : 0.05;
    const Triangle x = RandomTriangle(rng);
    const MembraneRest rest(x.p[0], x.p[1], x.p[2]);
    Triangle y = RandomTriangle(rng);
    if (trial % 4 == 1) {  // near-degenerate: squash towards the line y0–y1
      const double squash = std::pow(10.0, -1 - 6 * u(rng));
      y.p[2] = y.p[0] + 0.7 * (y.p[1] - y.p[0]) + squash * (y.p[2] - y.p[0]);
    }
    if (trial % 4 == 2) {  // a small perturbation of the rest state (the Taylor branch)
      for (auto& q : y.p) q = x.p[&q - y.p] + std::pow(10.0, -2 - 8 * u(rng)) * RandomPoint(rng);
    }
    const Eigen::Vector3d e1 = y.p[1] - y.p[0], e2 = y.p[2] - y.p[0];
    below_epsilon += e1.cross(e2).squaredNorm() * rest.det_ginv < p.epsilon;
    const double a = ScalarForm(rest, p, y), b = ResidualForm(rest, p, y);
    const double error = std::abs(a - b) / SummandScale(rest, p, y);
    worst = std::max(worst, error);
    ASSERT_LT(error, 1e-12) << "trial " << trial << ": scalar " << a << " residual " << b;
    ASSERT_GE(b, 0.0);
  }
  EXPECT_GT(below_epsilon, 100);  // the extension branch really was exercised
  std::printf("worst relative disagreement of the two forms: %.3g\n", worst);
}

TEST(Membrane, ZeroWithZeroGradientAtRest) {
  std::mt19937 rng(2);
  const ElasticParams p;
  for (int trial = 0; trial < 50; ++trial) {
    const Triangle x = RandomTriangle(rng);
    const MembraneRest rest(x.p[0], x.p[1], x.p[2]);
    // Scalar form: value and Jet gradient.
    using Jet = ceres::Jet<double, 9>;
    Jet y[9];
    for (int k = 0; k < 9; ++k) y[k] = Jet(x.p[k / 3][k % 3], k);
    Jet w;
    MembraneEnergy(rest, p.mu, p.lambda, p.epsilon, 1.0)(y, &w);
    const double scale = SummandScale(rest, p, x);
    EXPECT_NEAR(w.a, 0.0, 1e-14 * scale);
    EXPECT_LT(w.v.norm(), 1e-13 * scale);
    // Residual form: exactly zero residuals, finite Jacobian (no NaN from the Taylor branch).
    std::unique_ptr<ceres::CostFunction> cost(MembraneResidual::Create(rest, p, 1.0));
    double r[4], j0[12], j1[12], j2[12];
    double* jac[3] = {j0, j1, j2};
    const double* blocks[3] = {x.p[0].data(), x.p[1].data(), x.p[2].data()};
    ASSERT_TRUE(cost->Evaluate(blocks, r, jac));
    for (double v : r) EXPECT_LT(std::abs(v), 1e-7 * std::sqrt(scale));
    for (double* j : jac)
      for (int k = 0; k < 12; ++k) EXPECT_TRUE(std::isfinite(j[k]));
  }
}

TEST(Membrane, ExactlyAtRestResidualsVanishAndJacobianIsFinite) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  const MembraneRest rest(a, b, c);
  const ElasticParams p;
  std::unique_ptr<ceres::CostFunction> cost(MembraneResidual::Create(rest, p, 1.0));
  double r[4], j0[12], j1[12], j2[12];
  double* jac[3] = {j0, j1, j2};
  const double* blocks[3] = {a.data(), b.data(), c.data()};
  ASSERT_TRUE(cost->Evaluate(blocks, r, jac));
  for (double v : r) EXPECT_EQ(v, 0.0);
  for (double* j : jac)
    for (int k = 0; k < 12; ++k) EXPECT_TRUE(std::isfinite(j[k]));
}

TEST(Membrane, RigidMotionInvariance) {
  std::mt19937 rng(3);
  const ElasticParams p;
  for (int trial = 0; trial < 100; ++trial) {
    const Triangle x = RandomTriangle(rng), y = RandomTriangle(rng);
    const MembraneRest rest(x.p[0], x.p[1], x.p[2]);
    Vertices Y(3, 3);
    for (int k = 0; k < 3; ++k) Y.row(k) = y.p[k].transpose();
    const Vertices Z = testing::RandomRigidMotion(Y, rng);
    Triangle z;
    for (int k = 0; k < 3; ++k) z.p[k] = Z.row(k).transpose();
    const double scale = SummandScale(rest, p, y);
    EXPECT_NEAR(ScalarForm(rest, p, y), ScalarForm(rest, p, z), 1e-12 * scale);
    EXPECT_NEAR(ResidualForm(rest, p, y), ResidualForm(rest, p, z), 1e-12 * scale);
  }
}

TEST(Membrane, UniformScalingClosedForm) {
  std::mt19937 rng(4);
  for (double mu : {1.0, 0.5}) {
    for (double lambda : {1.0, 3.0}) {
      ElasticParams p;
      p.mu = mu;
      p.lambda = lambda;
      const Triangle x = RandomTriangle(rng);
      const MembraneRest rest(x.p[0], x.p[1], x.p[2]);
      for (double s : {0.3, 0.9, 1.0, 1.7, 4.0}) {
        Triangle y;
        for (int k = 0; k < 3; ++k) y.p[k] = s * x.p[k];
        const double expected =
            rest.area * (mu * s * s + lambda / 4 * std::pow(s, 4) -
                         (mu / 2 + lambda / 4) * 4 * std::log(s) - mu - lambda / 4);
        const double scale = SummandScale(rest, p, y);
        EXPECT_NEAR(ScalarForm(rest, p, y), expected, 1e-12 * scale) << "s = " << s;
        EXPECT_NEAR(ResidualForm(rest, p, y), expected, 1e-12 * scale) << "s = " << s;
      }
    }
  }
}

TEST(Membrane, ContinuousAndC1AcrossEpsilon) {
  // Scale a triangle in its plane along one axis so that det G = s² passes through ε.
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0.3, 0.8, 0);
  const MembraneRest rest(a, b, c);
  ElasticParams p;
  p.epsilon = 1e-2;
  auto energy = [&](double s, double* gradient) {
    using Jet = ceres::Jet<double, 1>;
    const Jet sj(s, 0);
    Jet y[9] = {Jet(0.0), Jet(0.0), Jet(0.0), Jet(1.0), Jet(0.0),
                Jet(0.0), Jet(0.3), 0.8 * sj, Jet(0.0)};
    Jet w;
    MembraneEnergy(rest, p.mu, p.lambda, p.epsilon, 1.0)(y, &w);
    *gradient = w.v[0];
    return w.a;
  };
  const double s_eps = std::sqrt(p.epsilon), h = 1e-9;
  double g_lo, g_hi;
  const double w_lo = energy(s_eps - h, &g_lo), w_hi = energy(s_eps + h, &g_hi);
  EXPECT_NEAR(w_lo, w_hi, 1e-6);
  EXPECT_NEAR(g_lo, g_hi, 1e-5 * std::abs(g_hi));
  // The residual form agrees on both sides too.
  for (double s : {s_eps - h, s_eps + h, 0.5 * s_eps, 0.0}) {
    Triangle y{{a, b, Eigen::Vector3d(0.3, 0.8 * s, 0)}};
    double g;
    EXPECT_NEAR(ResidualForm(rest, p, y), energy(s, &g), 1e-12 * SummandScale(rest, p, y));
  }
}

TEST(Membrane, CollapsedTrianglesStayFinite) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  const MembraneRest rest(a, b, c);
  const ElasticParams p;
  std::unique_ptr<ceres::CostFunction> cost(MembraneResidual::Create(rest, p, 1.0));
  const Eigen::Vector3d line(0.5, 0, 0), origin(0, 0, 0);
  const Eigen::Vector3d* cases[][3] = {{&a, &b, &line}, {&origin, &origin, &origin}};
  for (auto& tri : cases) {
    double r[4], j0[12], j1[12], j2[12];
    double* jac[3] = {j0, j1, j2};
    const double* blocks[3] = {tri[0]->data(), tri[1]->data(), tri[2]->data()};
    ASSERT_TRUE(cost->Evaluate(blocks, r, jac));
    for (double v : r) EXPECT_TRUE(std::isfinite(v));
    for (double* j : jac)
      for (int k = 0; k < 12; ++k) EXPECT_TRUE(std::isfinite(j[k]));
    // Finite energy, equal to the scalar form.
    const Triangle y{{*tri[0], *tri[1], *tri[2]}};
    EXPECT_NEAR(ResidualForm(rest, p, y), ScalarForm(rest, p, y), 1e-12 * SummandScale(rest, p, y));
  }
}

TEST(Membrane, GradientCheckResidualForm) {
  std::mt19937 rng(5);
  ElasticParams p;
  p.epsilon = 0.05;
  for (int trial = 0; trial < 60; ++trial) {
    const Triangle x = RandomTriangle(rng);
    Triangle y = RandomTriangle(rng);
    if (trial % 3 == 0)  // squashed below ε, away from the kink of √ at 0
      y.p[2] = y.p[0] + 0.4 * (y.p[1] - y.p[0]) + 0.05 * (y.p[2] - y.p[0]);
    const MembraneRest rest(x.p[0], x.p[1], x.p[2]);
    std::string log;
    const double error = GradientCheckError(MembraneResidual::Create(rest, p, 2.5),
                                            {y.p[0].data(), y.p[1].data(), y.p[2].data()}, &log);
    EXPECT_LT(error, 1e-5) << log;
  }
}

// The Jacobian through the Gram entries against autodiff on the nine coordinates: residuals bit
// for bit, Jacobians to round-off, in all branches (generic, near rest: the Taylor series, below
// ε: the extension, collapsed: the zero subgradient).
TEST(Membrane, JacobianThroughGramEntriesMatchesAutodiff) {
  std::mt19937 rng(8);
  ElasticParams p;
  p.epsilon = 0.05;
  for (int trial = 0; trial < 80; ++trial) {
    const Triangle x = RandomTriangle(rng);
    Triangle y = RandomTriangle(rng);
    if (trial % 4 == 1)  // squashed below ε
      y.p[2] = y.p[0] + 0.4 * (y.p[1] - y.p[0]) + 0.05 * (y.p[2] - y.p[0]);
    if (trial % 4 == 2)  // a rigid motion of the rest triangle plus a tiny stretch: Taylor branch
      for (int k = 0; k < 3; ++k)
        y.p[k] = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) * x.p[k] * 1.001;
    if (trial == 3) y.p[2] = y.p[1] = y.p[0];  // collapsed to a point
    const MembraneRest rest(x.p[0], x.p[1], x.p[2]);
    const MembraneResidual functor(rest, p.mu, p.lambda, p.epsilon, 2.5);
    std::unique_ptr<ceres::CostFunction> autodiff(MembraneResidual::Create(rest, p, 2.5));
    const double* blocks[3] = {y.p[0].data(), y.p[1].data(), y.p[2].data()};
    double r_ad[4], r[4], j_ad[3][12], j[3][12];
    double* jac_ad[3] = {j_ad[0], j_ad[1], j_ad[2]};
    double* jac[3] = {j[0], j[1], j[2]};
    ASSERT_TRUE(autodiff->Evaluate(blocks, r_ad, jac_ad));
    ASSERT_TRUE(functor.EvaluateWithJacobian(blocks[0], blocks[1], blocks[2], r, jac));
    double scale = 0.0;
    for (auto& block : j_ad)
      for (double v : block) scale = std::max(scale, std::abs(v));
    for (int i = 0; i < 4; ++i) EXPECT_EQ(r[i], r_ad[i]) << "trial " << trial;
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 12; ++i)
        EXPECT_NEAR(j[k][i], j_ad[k][i], 1e-13 * std::max(scale, 1.0)) << "trial " << trial;
  }
}

// The scalar form as a one-residual cost function, for the same Ceres gradient checker.
struct ScalarAsResidual {
  MembraneEnergy energy;
  template <typename T>
  bool operator()(const T* y0, const T* y1, const T* y2, T* r) const {
    const T y[9] = {y0[0], y0[1], y0[2], y1[0], y1[1], y1[2], y2[0], y2[1], y2[2]};
    return energy(y, r);
  }
};

TEST(Membrane, GradientCheckScalarForm) {
  std::mt19937 rng(6);
  ElasticParams p;
  p.epsilon = 0.05;
  for (int trial = 0; trial < 60; ++trial) {
    const Triangle x = RandomTriangle(rng);
    Triangle y = RandomTriangle(rng);
    if (trial % 3 == 0) y.p[2] = y.p[0] + 0.4 * (y.p[1] - y.p[0]) + 0.05 * (y.p[2] - y.p[0]);
    const MembraneRest rest(x.p[0], x.p[1], x.p[2]);
    auto* cost = new ceres::AutoDiffCostFunction<ScalarAsResidual, 1, 3, 3, 3>(
        new ScalarAsResidual{MembraneEnergy(rest, p.mu, p.lambda, p.epsilon, 1.0)});
    std::string log;
    EXPECT_LT(GradientCheckError(cost, {y.p[0].data(), y.p[1].data(), y.p[2].data()}, &log), 1e-5)
        << log;
  }
  // The FirstOrderFunction factory evaluates the same value.
  const Triangle x = RandomTriangle(rng), y = RandomTriangle(rng);
  const MembraneRest rest(x.p[0], x.p[1], x.p[2]);
  std::unique_ptr<ceres::FirstOrderFunction> f(MembraneEnergy::Create(rest, p, 3.0));
  const double yy[9] = {y.p[0][0], y.p[0][1], y.p[0][2], y.p[1][0], y.p[1][1],
                        y.p[1][2], y.p[2][0], y.p[2][1], y.p[2][2]};
  double value, gradient[9];
  ASSERT_TRUE(f->Evaluate(yy, &value, gradient));
  EXPECT_NEAR(value, 3.0 * ScalarForm(rest, p, y), 1e-12 * SummandScale(rest, p, y));
}

TEST(Membrane, ZeroAreaRestTriangleIsAnInputError) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(2, 0, 0);
  EXPECT_THROW(MembraneRest(a, b, c), InputError);
}

TEST(ElasticParams, CheckNamesTheBadField) {
  ElasticParams p;
  p.epsilon = 0.5;
  try {
    p.Check();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("epsilon"), std::string::npos);
  }
  p = ElasticParams();
  p.alpha = -1;
  EXPECT_THROW(p.Check(), InputError);
  EXPECT_NO_THROW(ElasticParams().Check());
}

}  // namespace
}  // namespace libmatch
