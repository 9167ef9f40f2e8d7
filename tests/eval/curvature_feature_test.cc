#include "libmatch/eval/curvature_feature.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
  for (int i = 0; i < H.size(); ++i)
    if (std::abs(H(i)) <= limit) EXPECT_EQ(f(i), H(i)) << "vertex " << i;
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

}  // namespace
}  // namespace libmatch
