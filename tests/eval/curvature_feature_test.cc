#include "libmatch/eval/curvature_feature.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "libmatch/mesh/generators.h"

namespace libmatch {
namespace {

// A bumpy surface: a grid with a height field, so H varies from vertex to vertex.
TriangleMesh BumpyGrid() {
  TriangleMesh grid = MakeGrid(12, 12, 1.0);
  Vertices V = grid.V();
  for (int i = 0; i < V.rows(); ++i) V(i, 2) = 0.05 * std::sin(9 * V(i, 0)) * std::cos(7 * V(i, 1));
  return TriangleMesh(V, grid.F());
}

TEST(CurvatureFeature, WithoutClampAndSmoothingIsTheMeanCurvature) {
  const TriangleMesh mesh = BumpyGrid();
  const Eigen::VectorXd H = MeanCurvature(mesh);
  const Eigen::VectorXd f = CurvatureFeature(mesh, CurvatureEstimator::kCotangent, 1.0, 0);
  ASSERT_EQ(f.size(), H.size());
  EXPECT_EQ((f - H).cwiseAbs().maxCoeff(), 0.0);
}

TEST(CurvatureFeature, ClampsAtTheQuantileOfTheMagnitude) {
  const TriangleMesh mesh = BumpyGrid();
  const Eigen::VectorXd H = MeanCurvature(mesh);
  std::vector<double> magnitude(H.size());
  for (int i = 0; i < H.size(); ++i) magnitude[i] = std::abs(H(i));
  std::sort(magnitude.begin(), magnitude.end());
  const double limit = magnitude[static_cast<size_t>(std::floor(0.5 * (magnitude.size() - 1)))];
  const Eigen::VectorXd f = CurvatureFeature(mesh, CurvatureEstimator::kCotangent, 0.5, 0);
  EXPECT_DOUBLE_EQ(f.cwiseAbs().maxCoeff(), limit);
  for (int i = 0; i < H.size(); ++i) {
    if (std::abs(H(i)) <= limit) {
      EXPECT_EQ(f(i), H(i)) << "vertex " << i;
    }
  }
}

TEST(CurvatureFeature, OneSmoothingRoundAveragesEachVertexWithItsOneRing) {
  const TriangleMesh mesh = BumpyGrid();
  const Eigen::VectorXd H = MeanCurvature(mesh);
  const Eigen::VectorXd f = CurvatureFeature(mesh, CurvatureEstimator::kCotangent, 1.0, 1);
  std::vector<std::vector<int>> ring(mesh.num_vertices());
  const Eigen::MatrixX2i& E = mesh.edges();
  for (int e = 0; e < E.rows(); ++e) {
    ring[E(e, 0)].push_back(E(e, 1));
    ring[E(e, 1)].push_back(E(e, 0));
  }
  for (int i = 0; i < mesh.num_vertices(); ++i) {
    double sum = H(i);
    for (const int j : ring[i]) sum += H(j);
    EXPECT_NEAR(f(i), sum / (ring[i].size() + 1), 1e-12) << "vertex " << i;
  }
  // Smoothing narrows the range of values.
  EXPECT_LT(f.maxCoeff() - f.minCoeff(), H.maxCoeff() - H.minCoeff());
}

TEST(CurvatureFeature, FeatureGradientsAreThoseOfTheLinearInterpolant) {
  // A linear function on a tilted, jittered grid: its interpolant is the function, its gradient
  // the function's gradient projected on each face; zero where the values are constant.
  std::mt19937 rng(53);
  const TriangleMesh grid = MakeGrid(4, 3);
  Vertices V = grid.V();
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (int i = 0; i < V.rows(); ++i) V(i, 2) = 0.3 * V(i, 0) + u(rng);
  const TriangleMesh mesh = grid.WithVertices(V);
  const Eigen::Vector3d c(1.5, -2.0, 0.5);
  const Eigen::VectorXd values = V * c;
  const Eigen::MatrixX3d G = FeatureGradients(mesh, values);
  for (int t = 0; t < mesh.num_faces(); ++t) {
    const Eigen::Vector3d n = mesh.face_normals().row(t).transpose();
    const Eigen::Vector3d expected = c - n.dot(c) * n;
    EXPECT_LT((G.row(t).transpose() - expected).norm(), 1e-12) << "face " << t;
  }
  EXPECT_EQ(FeatureGradients(mesh, Eigen::VectorXd::Constant(V.rows(), 0.37)).cwiseAbs().maxCoeff(),
            0.0);
}

}  // namespace
}  // namespace libmatch
