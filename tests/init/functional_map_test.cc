#include "libmatch/init/functional_map.h"

#include <gtest/gtest.h>

#include <random>

#include "init_test_meshes.h"
#include "libmatch/init/functional_map_conversion.h"
#include "libmatch/init/laplace_spectrum.h"
#include "libmatch/init/nearest_rows.h"
#include "libmatch/init/spectral_descriptors.h"
#include "libmatch/init/zoomout.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

using testing::Ellipsoid;

// The mesh with vertex i renamed perm(i); faces follow.
TriangleMesh Renumbered(const TriangleMesh& mesh, const Eigen::VectorXi& perm) {
  Vertices V(mesh.num_vertices(), 3);
  for (int i = 0; i < mesh.num_vertices(); ++i) V.row(perm(i)) = mesh.V().row(i);
  Faces F = mesh.F();
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) F(f, k) = perm(mesh.F()(f, k));
  return TriangleMesh(V, F);
}

Eigen::VectorXi RandomPermutation(int n, unsigned seed) {
  Eigen::VectorXi perm = Eigen::VectorXi::LinSpaced(n, 0, n - 1);
  std::mt19937 rng(seed);
  std::shuffle(perm.data(), perm.data() + n, rng);
  return perm;
}

TEST(SpectralDescriptors, WaveKernelSignatureAndMapAreInvariantUnderRenumberingAndMotion) {
  const TriangleMesh mesh = Ellipsoid(3);
  const Eigen::VectorXi perm = RandomPermutation(mesh.num_vertices(), 1);
  std::mt19937 rng(2);
  const TriangleMesh moved =
      Renumbered(mesh.WithVertices(testing::RandomRigidMotion(mesh.V(), rng)), perm);
  const LaplaceSpectrum a = ComputeLaplaceSpectrum(mesh, 30), b = ComputeLaplaceSpectrum(moved, 30);
  WaveKernelOptions wk;
  wk.num_energies = 12;
  const Eigen::MatrixXd wa = WaveKernelSignature(a, wk), wb = WaveKernelSignature(b, wk);
  const Eigen::MatrixXd ma = WaveKernelMap(a, {5}, wk), mb = WaveKernelMap(b, {perm(5)}, wk);
  ASSERT_EQ(wa.cols(), 12);
  double max_diff = 0.0, max_map_diff = 0.0;
  for (int i = 0; i < mesh.num_vertices(); ++i) {
    max_diff = std::max(max_diff, (wa.row(i) - wb.row(perm(i))).cwiseAbs().maxCoeff());
    max_map_diff = std::max(max_map_diff, (ma.row(i) - mb.row(perm(i))).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(max_diff, 1e-6 * wa.cwiseAbs().maxCoeff());
  EXPECT_LT(max_map_diff, 1e-6 * ma.cwiseAbs().maxCoeff());
  EXPECT_GT(wa.minCoeff(), 0.0);
}

TEST(SpectralDescriptors, StrideKeepsEveryNthEnergyExactly) {
  const LaplaceSpectrum s = ComputeLaplaceSpectrum(Ellipsoid(2), 20);
  WaveKernelOptions all{20, 7.0, 1}, every4{20, 7.0, 4};
  const Eigen::MatrixXd full = WaveKernelSignature(s, all), sub = WaveKernelSignature(s, every4);
  const Eigen::MatrixXd full_map = WaveKernelMap(s, {7}, all),
                        sub_map = WaveKernelMap(s, {7}, every4);
  ASSERT_EQ(sub.cols(), 5);
  for (int j = 0; j < 5; ++j) {
    EXPECT_LT((sub.col(j) - full.col(4 * j)).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((sub_map.col(j) - full_map.col(4 * j)).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(FunctionalMap, IdenticalShapesWithLandmarkDescriptorsGiveTheIdentity) {
  const TriangleMesh mesh = Ellipsoid(2);
  const LaplaceSpectrum s = ComputeLaplaceSpectrum(mesh, 20);
  const WaveKernelOptions wk{20, 7.0, 1};
  Eigen::MatrixXd D(mesh.num_vertices(), 80);
  D.leftCols(20) = WaveKernelSignature(s, wk);
  D.rightCols(60) = WaveKernelMap(s, {3, 50, 101}, wk);
  NormalizeDescriptors(s.mass, &D);
  const Eigen::MatrixXd C = FitFunctionalMap(s, s, D, D, 15, 15);
  EXPECT_LT((C - Eigen::MatrixXd::Identity(15, 15)).cwiseAbs().maxCoeff(), 1e-6);
  // The WKS alone is blind to the ellipsoid's symmetries: eigenfunctions that are odd under one
  // have no WKS coefficient, so the fit cannot tell +1 from −1 there and the diagonal is not I.
  const Eigen::MatrixXd wks_only = D.leftCols(20);
  const Eigen::MatrixXd C_wks = FitFunctionalMap(s, s, wks_only, wks_only, 15, 15);
  EXPECT_GT((C_wks - Eigen::MatrixXd::Identity(15, 15)).cwiseAbs().maxCoeff(), 0.5);
}

TEST(FunctionalMap, NonSquareSizesAndErrors) {
  const TriangleMesh mesh = Ellipsoid(2);
  const LaplaceSpectrum s = ComputeLaplaceSpectrum(mesh, 20);
  const Eigen::MatrixXd D = WaveKernelSignature(s, WaveKernelOptions{10, 7.0, 1});
  const Eigen::MatrixXd C = FitFunctionalMap(s, s, D, D, 12, 8);
  EXPECT_EQ(C.rows(), 8);
  EXPECT_EQ(C.cols(), 12);
  EXPECT_THROW(FitFunctionalMap(s, s, D, D, 21, 8), InputError);
  EXPECT_THROW(FitFunctionalMap(s, s, D, D.leftCols(5), 10, 10), InputError);
}

TEST(FunctionalMap, MultiplicationOperatorsEqualTheDirectProductsToRoundOff) {
  const TriangleMesh mesh = Ellipsoid(4);  // 2562 vertices: several blocks of vertices
  const LaplaceSpectrum spectrum = ComputeLaplaceSpectrum(mesh, 12);
  std::mt19937 rng(9);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd D(mesh.num_vertices(), 5);
  for (Eigen::Index i = 0; i < D.size(); ++i) D.data()[i] = normal(rng);
  const int k = 9;
  const FunctionalMapInputs in = PrepareFunctionalMapInputs(spectrum, D, k);
  ASSERT_EQ(in.operators.rows(), k * k);
  ASSERT_EQ(in.operators.cols(), D.cols());
  const Eigen::MatrixXd Phi = spectrum.eigenvectors.leftCols(k);
  for (Eigen::Index i = 0; i < D.cols(); ++i) {
    const Eigen::MatrixXd direct =
        Phi.transpose() * (spectrum.mass.array() * D.col(i).array()).matrix().asDiagonal() * Phi;
    const Eigen::Map<const Eigen::MatrixXd> O(in.operators.col(i).data(), k, k);
    EXPECT_LT((O - direct).cwiseAbs().maxCoeff(), 1e-13 * direct.cwiseAbs().maxCoeff()) << i;
  }
}

TEST(FunctionalMapConversion, ClosestPointOnTriangleMatchesDenseSampling) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::RowVectorXd a(5), b(5), c(5), q(5);
    for (int d = 0; d < 5; ++d) a(d) = n(rng), b(d) = n(rng), c(d) = n(rng), q(d) = 1.5 * n(rng);
    const Eigen::Vector3d w = ClosestPointOnTriangleBarycentric(q, a, b, c);
    EXPECT_GE(w.minCoeff(), 0.0);
    EXPECT_NEAR(w.sum(), 1.0, 1e-12);
    const double found = (w(0) * a + w(1) * b + w(2) * c - q).norm();
    double sampled = 1e300;
    const int N = 200;
    for (int i = 0; i <= N; ++i)
      for (int j = 0; i + j <= N; ++j) {
        const double s = double(i) / N, t = double(j) / N;
        sampled = std::min(sampled, ((1 - s - t) * a + s * b + t * c - q).norm());
      }
    EXPECT_LE(found, sampled + 1e-12);
    EXPECT_GE(found, sampled - 0.05);  // sampling resolution
  }
}

TEST(NearestRows, KdTreeAgreesWithBruteForceAndGraphDescentFindsTheMinimumOnAGrid) {
  std::mt19937 rng(4);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd P(500, 12), Q(300, 12);
  for (int i = 0; i < P.size(); ++i) P.data()[i] = n(rng);
  for (int i = 0; i < Q.size(); ++i) Q.data()[i] = n(rng);
  const Eigen::VectorXi found = NearestRowIndices(P, Q);
  for (int i = 0; i < Q.rows(); ++i) {
    int best = 0;
    (P.rowwise() - Q.row(i)).rowwise().squaredNorm().minCoeff(&best);
    EXPECT_EQ(found(i), best);
  }
  // On a planar grid the squared distance to a point has a single local minimum over the
  // vertex graph (plus ties), so descent from anywhere ends at the nearest vertex.
  const TriangleMesh grid = MakeGrid(20, 20);
  const Eigen::MatrixXd G = grid.V();
  Eigen::MatrixXd queries(100, 3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 100; ++i) queries.row(i) << u(rng), u(rng), 0.0;
  const Eigen::VectorXi start = Eigen::VectorXi::Zero(100);
  const Eigen::VectorXi descended =
      NearestRowsByGraphDescent(G, queries, VertexNeighbours(grid.F(), grid.num_vertices()), start);
  const Eigen::VectorXi exact = NearestRowIndices(G, queries);
  for (int i = 0; i < 100; ++i)
    EXPECT_NEAR((G.row(descended(i)) - queries.row(i)).norm(),
                (G.row(exact(i)) - queries.row(i)).norm(), 1e-12);
}

TEST(InducedFunctionalMaps, EqualTheDirectProductToRoundOffAsMapAndBasisChange) {
  const TriangleMesh mesh = Ellipsoid(3);
  const TriangleMesh renumbered = Renumbered(mesh, RandomPermutation(mesh.num_vertices(), 7));
  const LaplaceSpectrum A = ComputeLaplaceSpectrum(mesh, 30),
                        B = ComputeLaplaceSpectrum(renumbered, 30);
  std::mt19937 rng(8);
  std::uniform_int_distribution<int> vertex(0, mesh.num_vertices() - 1);
  Eigen::VectorXi T(renumbered.num_vertices());
  for (int y = 0; y < T.size(); ++y) T(y) = vertex(rng);
  InducedFunctionalMaps induced(A, B);
  // Growing, unchanged, growing by several, then shrinking (a full product again) bases; between
  // steps a tenth of the map (then none of it) changes.
  const int sizes[] = {10, 12, 12, 19, 30, 25};
  for (int step = 0; step < 6; ++step) {
    if (step != 2)
      for (int y = 0; y < T.size(); y += 10) T(y) = vertex(rng);
    const int k = sizes[step];
    const Eigen::MatrixXd direct = FunctionalMapFromVertexMap(T, A, B, k, k);
    const Eigen::MatrixXd& updated = induced.Update(T, k);
    ASSERT_EQ(updated.rows(), k);
    ASSERT_EQ(updated.cols(), k);
    EXPECT_LT((updated - direct).cwiseAbs().maxCoeff(), 1e-13 * direct.cwiseAbs().maxCoeff())
        << "step " << step;
  }
  T(0) = mesh.num_vertices();
  EXPECT_THROW(induced.Update(T, 25), InputError);
  T(0) = 0;
  EXPECT_THROW(induced.Update(T, 31), InputError);
}

// Vertex ids handed in by the caller are range-checked once at each entry; the message names
// the entry, its value and the valid range.
TEST(FunctionalMapConversion, VertexIdsOutsideTheMeshAreRejectedNamingTheEntry) {
  const TriangleMesh mesh = Ellipsoid(2);
  const int n = mesh.num_vertices();
  const LaplaceSpectrum A = ComputeLaplaceSpectrum(mesh, 10);
  const auto message = [](auto&& f) { return testing::InputErrorMessage(f); };
  const std::string range = "outside [0, " + std::to_string(n) + ")";
  Eigen::VectorXi T = Eigen::VectorXi::LinSpaced(n, 0, n - 1);
  EXPECT_EQ(message([&] { FunctionalMapFromVertexMap(T, A, A, 10, 10); }), "no error");
  T(3) = n;
  EXPECT_EQ(message([&] { FunctionalMapFromVertexMap(T, A, A, 10, 10); }),
            "functional map from vertex map: vertex map T_BA (ids of mesh A): entry 3 is " +
                std::to_string(n) + ", " + range);
  // The first Update takes the direct product's path, so it is checked there too.
  InducedFunctionalMaps induced(A, A);
  EXPECT_NE(message([&] { induced.Update(T, 10); }).find("entry 3 is"), std::string::npos);
  T(3) = -1;
  EXPECT_NE(message([&] { FunctionalMapFromVertexMap(T, A, A, 10, 10); }).find("entry 3 is -1"),
            std::string::npos);
  T(3) = 3;
  EXPECT_NE(message([&] { FunctionalMapFromVertexMap(T, A, A, -1, 10); }).find("k_A = -1"),
            std::string::npos);
  EXPECT_NE(message([&] { FunctionalMapFromVertexMap(T, A, A, 10, 11); }).find("k_B = 11"),
            std::string::npos);

  const Eigen::MatrixXd embedded = A.eigenvectors;
  EXPECT_EQ(message([&] { RefineVertexMapToSurfacePoints(embedded, A.eigenvectors, mesh.F(), T); }),
            "no error");
  T(7) = n + 5;
  EXPECT_EQ(message([&] { RefineVertexMapToSurfacePoints(embedded, A.eigenvectors, mesh.F(), T); }),
            "surface point refinement: vertex map (ids of mesh A): entry 7 is " +
                std::to_string(n + 5) + ", " + range);
  T(7) = 7;
  Faces bad_faces = mesh.F();
  bad_faces(2, 1) = n;
  EXPECT_EQ(
      message([&] { RefineVertexMapToSurfacePoints(embedded, A.eigenvectors, bad_faces, T); }),
      "surface point refinement: face 2 of A has vertex " + std::to_string(n) + ", " + range);
  const SurfaceMap map = SurfaceMap::FromVertexMap(T, mesh.F());
  EXPECT_EQ(message([&] { FunctionalMapFromSurfaceMap(map, bad_faces, A, A, 10, 10); }),
            "functional map from surface map: face 2 of A has vertex " + std::to_string(n) + ", " +
                range);

  const auto neighbours = VertexNeighbours(mesh.F(), n);
  Eigen::VectorXi start = Eigen::VectorXi::Zero(n);
  start(4) = n;
  EXPECT_EQ(
      message([&] { NearestRowsByGraphDescent(mesh.V(), mesh.V(), neighbours, start); }),
      "graph descent: start (rows of points): entry 4 is " + std::to_string(n) + ", " + range);
  start(4) = 0;
  auto bad_neighbours = neighbours;
  bad_neighbours[6].push_back(-2);
  EXPECT_EQ(message([&] { NearestRowsByGraphDescent(mesh.V(), mesh.V(), bad_neighbours, start); }),
            "graph descent: neighbour -2 of row 6 is " + range);

  const WaveKernelOptions wk{4, 7.0, 1};
  EXPECT_EQ(message([&] {
              WaveKernelMap(A, {1, n}, wk);
            }),
            "wave kernel map: landmark vertices: entry 1 is " + std::to_string(n) + ", " + range);
}

TEST(ZoomOut, RecoversAVertexRenumberingExactly) {
  const TriangleMesh mesh = Ellipsoid(3);
  const Eigen::VectorXi perm = RandomPermutation(mesh.num_vertices(), 5);
  const TriangleMesh renumbered = Renumbered(mesh, perm);
  const LaplaceSpectrum A = ComputeLaplaceSpectrum(mesh, 40),
                        B = ComputeLaplaceSpectrum(renumbered, 40);
  // Start from the true 10×10 map perturbed, and zoom out to 40 with graph descent.
  Eigen::VectorXi inverse(perm.size());
  for (int i = 0; i < perm.size(); ++i) inverse(perm(i)) = i;  // vertex of B → vertex of A
  Eigen::MatrixXd C0 = FunctionalMapFromVertexMap(inverse, A, B, 10, 10);
  std::mt19937 rng(6);
  std::normal_distribution<double> n(0.0, 0.05);
  for (int i = 0; i < C0.size(); ++i) C0.data()[i] += n(rng);
  const auto neighbours = VertexNeighbours(mesh.F(), mesh.num_vertices());
  ZoomOutOptions zo;
  zo.k_end = 40;
  const ZoomOutResult result = ZoomOut(C0, A, B, zo, &neighbours);
  ASSERT_EQ(result.C_AB.rows(), 40);
  // The embedding the last step matched, returned for the surface-point refinement.
  EXPECT_EQ(result.embedded_A, A.eigenvectors.leftCols(40) * result.C_AB.transpose());
  int wrong = 0;
  for (int y = 0; y < renumbered.num_vertices(); ++y) wrong += result.map_BA(y) != inverse(y);
  EXPECT_EQ(wrong, 0);
  zo.exact_nearest = false;
  EXPECT_THROW(ZoomOut(C0, A, B, zo, nullptr), InputError);
  auto bad_neighbours = neighbours;
  bad_neighbours[0].push_back(mesh.num_vertices());
  EXPECT_THROW(ZoomOut(C0, A, B, zo, &bad_neighbours), InputError);
  zo.k_end = 41;
  EXPECT_THROW(ZoomOut(C0, A, B, zo, &neighbours), InputError);
}

}  // namespace
}  // namespace libmatch
