#include "libmatch/energy/dirichlet.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <random>

#include "energy_test_util.h"
#include "libmatch/energy/shell_elements.h"
#include "libmatch/mesh/generators.h"
#include "test_support.h"

namespace libmatch {
namespace {

using testing::GradientCheckError;
using testing::RandomPoint;

double Term(const MembraneRest& rest, double weight, const Eigen::Vector3d& y0,
            const Eigen::Vector3d& y1, const Eigen::Vector3d& y2) {
  double r[DirichletResidual::kNumResiduals];
  EXPECT_TRUE(DirichletResidual(rest, weight)(y0.data(), y1.data(), y2.data(), r));
  double e = 0.0;
  for (double v : r) e += 0.5 * v * v;
  return e;
}

TEST(Dirichlet, RigidMotionCostsTheAreaAndScalingItsSquare) {
  // An isometry has ‖dΦ‖² = 2, so E_D = area; y = s·x has ½ tr G = s².
  std::mt19937 rng(31);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d x[3] = {RandomPoint(rng), RandomPoint(rng), RandomPoint(rng)};
    const MembraneRest rest(x[0], x[1], x[2]);
    Vertices X(3, 3);
    for (int k = 0; k < 3; ++k) X.row(k) = x[k].transpose();
    const Vertices Y = testing::RandomRigidMotion(X, rng);
    const double weight = 2.5;
    EXPECT_NEAR(
        Term(rest, weight, Y.row(0).transpose(), Y.row(1).transpose(), Y.row(2).transpose()),
        weight * rest.area, 1e-12 * rest.area);
    const double s = 1.7;
    EXPECT_NEAR(Term(rest, weight, s * x[0], s * x[1], s * x[2]), weight * s * s * rest.area,
                1e-12 * rest.area);
  }
}

TEST(Dirichlet, SumOverAMeshIsTheCotangentFormula) {
  // ½ Σ_e ½(cot α + cot β)|y_i − y_j|², cotangents of the rest angles computed here independently;
  // a perturbed mesh has obtuse angles, so some weights are negative, which the triangle form
  // handles.
  std::mt19937 rng(32);
  TriangleMesh rest = MakeIcosphere(2);
  Vertices X = rest.V();
  for (int v = 0; v < X.rows(); ++v) X.row(v) += 0.08 * RandomPoint(rng).transpose();
  rest = rest.WithVertices(X);
  Vertices Y = X;
  for (int v = 0; v < Y.rows(); ++v)
    Y.row(v) = (Y.row(v).array() * Eigen::Array3d(1.5, 0.7, 1.1).transpose()).matrix() +
               0.1 * RandomPoint(rng).transpose();
  std::map<std::pair<int, int>, double> weight;  // edge (i < j) → ½ Σ cot of the opposite angles
  double triangle_sum = 0.0;
  const Faces& F = rest.F();
  for (int f = 0; f < F.rows(); ++f) {
    triangle_sum += Term(MembraneRest(X.row(F(f, 0)).transpose(), X.row(F(f, 1)).transpose(),
                                      X.row(F(f, 2)).transpose()),
                         1.0, Y.row(F(f, 0)).transpose(), Y.row(F(f, 1)).transpose(),
                         Y.row(F(f, 2)).transpose());
    for (int k = 0; k < 3; ++k) {
      const int o = F(f, k), i = F(f, (k + 1) % 3), j = F(f, (k + 2) % 3);
      const Eigen::Vector3d a = (X.row(i) - X.row(o)).transpose(),
                            b = (X.row(j) - X.row(o)).transpose();
      weight[{std::min(i, j), std::max(i, j)}] += 0.5 * a.dot(b) / a.cross(b).norm();
    }
  }
  double edge_sum = 0.0;
  int negative = 0;
  for (const auto& [edge, w] : weight) {
    edge_sum += 0.5 * w * (Y.row(edge.first) - Y.row(edge.second)).squaredNorm();
    negative += w < 0.0;
  }
  EXPECT_GT(negative, 0);
  EXPECT_NEAR(triangle_sum, edge_sum, 1e-12 * edge_sum);
}

TEST(Dirichlet, AddShellEnergyOfTheHarmonicModelIsAlphaTimesTheDirichletEnergy) {
  std::mt19937 rng(34);
  const TriangleMesh rest = MakeIcosphere(1);
  Vertices Y = rest.V();
  for (int v = 0; v < Y.rows(); ++v) Y.row(v) += 0.2 * RandomPoint(rng).transpose();
  ElasticParams params;
  params.model = DeformationModel::kHarmonic;
  params.alpha = 3.0;
  double expected = 0.0;
  const Faces& F = rest.F();
  for (int f = 0; f < F.rows(); ++f)
    expected +=
        Term(MembraneRest(rest.V().row(F(f, 0)).transpose(), rest.V().row(F(f, 1)).transpose(),
                          rest.V().row(F(f, 2)).transpose()),
             params.alpha, Y.row(F(f, 0)).transpose(), Y.row(F(f, 1)).transpose(),
             Y.row(F(f, 2)).transpose());
  ceres::Problem problem;
  AddShellEnergy(&problem, rest, params, Y.data());
  EXPECT_EQ(problem.NumResidualBlocks(), rest.num_faces());  // no membrane, no bending blocks
  double cost = 0.0;
  ASSERT_TRUE(
      problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr));
  EXPECT_NEAR(cost, expected, 1e-12 * expected);
}

TEST(Dirichlet, GradientCheck) {
  std::mt19937 rng(33);
  for (int trial = 0; trial < 20; ++trial) {
    const MembraneRest rest(RandomPoint(rng), RandomPoint(rng), RandomPoint(rng));
    const Eigen::Vector3d y[3] = {RandomPoint(rng), RandomPoint(rng), RandomPoint(rng)};
    std::string log;
    EXPECT_LT(GradientCheckError(DirichletResidual::Create(rest, 3.0),
                                 {y[0].data(), y[1].data(), y[2].data()}, &log),
              1e-5)
        << log;
  }
}

}  // namespace
}  // namespace libmatch
