#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "libmatch/init/cotangent_laplacian.h"
#include "libmatch/init/laplace_spectrum.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

TEST(CotangentLaplacian, SymmetricRowsSumToZeroAndDirichletEnergyOfLinearFunctionIsArea) {
  const TriangleMesh grid = MakeGrid(7, 5, 2.0, 1.5);
  const Eigen::SparseMatrix<double> L = CotangentLaplacian(grid.V(), grid.F());
  const Eigen::MatrixXd dense = L;
  EXPECT_LT((dense - dense.transpose()).norm(), 1e-12);
  EXPECT_LT((dense * Eigen::VectorXd::Ones(grid.num_vertices())).norm(), 1e-12);
  // f = x: ∫|∇f|² = area, and L f vanishes at interior vertices (linear precision).
  const Eigen::VectorXd f = grid.V().col(0);
  EXPECT_NEAR(f.dot(dense * f), 2.0 * 1.5, 1e-12);
  const Eigen::VectorXd Lf = dense * f;
  for (int j = 1; j < 5; ++j)
    for (int i = 1; i < 7; ++i) EXPECT_NEAR(Lf(j * 8 + i), 0.0, 1e-12);
}

TEST(CotangentLaplacian, DegenerateTriangleGivesFiniteClampedWeights) {
  Vertices V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 0.5, 0, 0, 0.5, 1, 0;  // face 0 has zero area
  Faces F(2, 3);
  F << 0, 1, 2, 0, 3, 1;
  CotangentLaplacianOptions options;
  options.max_cotangent = 50.0;
  const Eigen::MatrixXd L = CotangentLaplacian(V, F, options);
  EXPECT_TRUE(L.allFinite());
  EXPECT_LE(L.cwiseAbs().maxCoeff(), 4 * 0.5 * options.max_cotangent + 1.0);
}

TEST(LaplaceSpectrum, UnitSphereEigenvaluesAreLTimesLPlusOne) {
  const TriangleMesh sphere = MakeIcosphere(3);
  const LaplaceSpectrum s = ComputeLaplaceSpectrum(sphere, 16);
  ASSERT_EQ(s.size(), 16);
  EXPECT_NEAR(s.eigenvalues(0), 0.0, 1e-8);
  // Spherical harmonics: λ = l(l+1) with multiplicity 2l+1 (discretisation error ~1%).
  const double expected[] = {0, 2, 2, 2, 6, 6, 6, 6, 6, 12, 12, 12, 12, 12, 12, 12};
  for (int j = 1; j < 16; ++j) EXPECT_NEAR(s.eigenvalues(j), expected[j], 0.02 * expected[j]) << j;
  for (int j = 1; j < 16; ++j) EXPECT_GE(s.eigenvalues(j), s.eigenvalues(j - 1));
}

TEST(LaplaceSpectrum, EigenpairsSolveTheGeneralisedProblemAndAreMassOrthonormal) {
  TriangleMesh torus = MakeTorus(30, 12, 1.0, 0.3);
  const LaplaceSpectrum s = ComputeLaplaceSpectrum(torus, 25);
  const Eigen::SparseMatrix<double> L = CotangentLaplacian(torus.V(), torus.F());
  const Eigen::MatrixXd gram = s.eigenvectors.transpose() * s.mass.asDiagonal() * s.eigenvectors;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(25, 25)).cwiseAbs().maxCoeff(), 1e-8);
  for (int j = 0; j < 25; ++j) {
    const Eigen::VectorXd r =
        L * s.eigenvectors.col(j) - s.eigenvalues(j) * s.mass.cwiseProduct(s.eigenvectors.col(j));
    EXPECT_LT(r.norm(), 1e-7 * std::max(1.0, s.eigenvalues(j))) << j;
  }
  // Reference: the dense generalised problem on this small mesh.
  const Eigen::MatrixXd Ld = L;
  const Eigen::MatrixXd Md = s.mass.asDiagonal();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(Ld, Md);
  for (int j = 1; j < 25; ++j)
    EXPECT_NEAR(s.eigenvalues(j), dense.eigenvalues()(j), 1e-8 * dense.eigenvalues()(j));
}

TEST(LaplaceSpectrum, StaysFiniteAndCloseWithZeroAreaTriangles) {
  // Move vertex (5,5) of a grid onto its neighbour (6,5): the two triangles on that edge get zero
  // area and corners with 0/0 cotangents; the clamp keeps everything finite.
  const TriangleMesh grid = MakeGrid(12, 12);
  Vertices V = grid.V();
  V.row(5 * 13 + 5) = V.row(5 * 13 + 6);
  const TriangleMesh damaged(V, grid.F());
  int zero_area = 0;
  for (int f = 0; f < damaged.num_faces(); ++f) zero_area += damaged.face_areas()(f) < 1e-15;
  ASSERT_EQ(zero_area, 2);
  const LaplaceSpectrum clean = ComputeLaplaceSpectrum(grid, 8);
  const LaplaceSpectrum s = ComputeLaplaceSpectrum(damaged, 8);
  ASSERT_TRUE(s.eigenvalues.allFinite());
  ASSERT_TRUE(s.eigenvectors.allFinite());
  for (int j = 1; j < 8; ++j)
    EXPECT_NEAR(s.eigenvalues(j), clean.eigenvalues(j), 0.1 * clean.eigenvalues(j)) << j;
}

TEST(LaplaceSpectrum, RefusesTooManyEigenpairs) {
  const TriangleMesh sphere = MakeIcosphere(0);  // 12 vertices
  EXPECT_THROW(ComputeLaplaceSpectrum(sphere, 12), InputError);
  EXPECT_THROW(ComputeLaplaceSpectrum(sphere, 0), InputError);
}

}  // namespace
}  // namespace libmatch
