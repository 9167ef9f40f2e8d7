#include "libmatch/init/orbifold_tutte.h"

#include <gtest/gtest.h>

#include "init_test_meshes.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

using testing::MatchingPair;

std::vector<int> Cones(const LandmarkPairs& lm, bool source, int m) {
  std::vector<int> c;
  for (int k = 0; k < m; ++k) c.push_back(source ? lm.pairs[k].first : lm.pairs[k].second);
  return c;
}

// Injective, area-1 tile, cones pinned, seam copies = a seam isometry applied to the original.
void CheckEmbedding(const TriangleMesh& mesh, const std::vector<int>& cones, OrbifoldType type,
                    const std::vector<Eigen::RowVector2d>& cone_positions) {
  const OrbifoldEmbedding e = OrbifoldTutteEmbedding(mesh, cones, type);
  const Eigen::VectorXd areas = EmbeddedSignedAreas(e);
  EXPECT_GT(areas.minCoeff(), 0.0);
  EXPECT_NEAR(areas.sum(), 1.0, 1e-9);
  for (size_t k = 0; k < cones.size(); ++k)
    EXPECT_LT((e.uv.row(cones[k]) - cone_positions[k]).norm(), 1e-12) << k;
  const int n = mesh.num_vertices();
  ASSERT_EQ(e.uv.rows(), n + static_cast<int>(e.cut_path.size()) - 2);
  const std::vector<PlaneIsometry> seams = OrbifoldGroupElements(type, 1);
  for (int c = n; c < e.uv.rows(); ++c) {
    const Eigen::Vector2d u = e.uv.row(e.original_vertex(c)).transpose(),
                          w = e.uv.row(c).transpose();
    double d = 1e300;
    for (size_t g = 1; g < seams.size(); ++g) d = std::min(d, (w - seams[g](u)).norm());
    EXPECT_LT(d, 1e-9) << c;
  }
}

TEST(OrbifoldTutte, Type2222EmbeddingIsInjectiveSeamlessWithConesPinned) {
  const MatchingPair pair = testing::MakeEllipsoidPair(3, 4, 4, /*bumps=*/true);
  CheckEmbedding(pair.source, Cones(pair.landmarks, true, 4), OrbifoldType::k2222,
                 {{0.5, 0}, {1, 0}, {1, 1}, {0.5, 1}});
  const InitialMaps maps =
      OrbifoldInitialMaps(pair.source, pair.target, pair.landmarks, OrbifoldType::k2222);
  const double fwd = MeanEuclideanError(maps.forward, pair.target, pair.truth_forward);
  std::printf("orbifold (2,2,2,2): forward %.4f\n", fwd);
  EXPECT_LT(fwd, 0.03);
}

TEST(OrbifoldTutte, EmbeddingIsInjectiveSeamlessAndPutsConesOnTheSquareCorners) {
  const MatchingPair pair = testing::MakeEllipsoidPair(3, 4, 3, /*bumps=*/true);
  for (const TriangleMesh* mesh : {&pair.source, &pair.target}) {
    const std::vector<int> cones = Cones(pair.landmarks, mesh == &pair.source, 3);
    CheckEmbedding(*mesh, cones, OrbifoldType::k442, {{0, 0}, {1, 1}, {1, 0}});
    // Independent of the library's gluing table: each seam copy is its original turned a quarter
    // about c1 = (0,0) (counter-clockwise) or about c2 = (1,1) (clockwise).
    const OrbifoldEmbedding e = OrbifoldTutteEmbedding(*mesh, cones);
    const int n = mesh->num_vertices();
    for (int c = n; c < e.uv.rows(); ++c) {
      const int v = e.original_vertex(c);
      const Eigen::Vector2d u = e.uv.row(v).transpose(), w = e.uv.row(c).transpose();
      const Eigen::Vector2d about_c1(-u(1), u(0));
      const Eigen::Vector2d about_c2 =
          Eigen::Vector2d(1, 1) + Eigen::Vector2d(u(1) - 1, -(u(0) - 1));
      EXPECT_LT(std::min((w - about_c1).norm(), (w - about_c2).norm()), 1e-9) << c;
    }
  }
}

TEST(OrbifoldTutte, ComposedMapIsBijectiveInTheSquareAndAccurateOnARemeshedPair) {
  const MatchingPair pair = testing::MakeEllipsoidPair(3, 4, 3, /*bumps=*/true);
  const OrbifoldEmbedding es = OrbifoldTutteEmbedding(pair.source, Cones(pair.landmarks, true, 3));
  const OrbifoldEmbedding et = OrbifoldTutteEmbedding(pair.target, Cones(pair.landmarks, false, 3));
  const SurfaceMap P = ComposeOrbifoldEmbeddings(es, et, pair.source.num_vertices());
  P.Check(pair.target.num_faces());
  // The mapped point has the source vertex's orbifold position (up to round-off): the map is the
  // inverse embedding of the target after the source embedding, modulo the orbifold group.
  const std::vector<PlaneIsometry> group = OrbifoldGroupElements(OrbifoldType::k442, 3);
  double worst = 0.0;
  for (int v = 0; v < P.size(); ++v) {
    const Eigen::Vector2d back = P[v].Evaluate(et.uv, et.cut_faces).transpose();
    double d = 1e300;
    for (const auto& h : group) d = std::min(d, (back - h(es.uv.row(v).transpose())).norm());
    worst = std::max(worst, d);
  }
  EXPECT_LT(worst, 1e-9);
  const InitialMaps maps = OrbifoldInitialMaps(pair.source, pair.target, pair.landmarks);
  const double fwd = MeanEuclideanError(maps.forward, pair.target, pair.truth_forward);
  const double bwd = MeanEuclideanError(maps.backward, pair.source, pair.truth_backward);
  std::printf("orbifold: forward %.4f backward %.4f\n", fwd, bwd);
  EXPECT_LT(fwd, 0.03);
  EXPECT_LT(bwd, 0.03);
}

TEST(OrbifoldTutte, RefusesTorusOpenMeshAndBadCones) {
  const TriangleMesh torus = MakeTorus(20, 10);
  EXPECT_THROW(OrbifoldTutteEmbedding(torus, {0, 50, 100}), InputError);
  const TriangleMesh grid = MakeGrid(5, 5);
  EXPECT_THROW(OrbifoldTutteEmbedding(grid, {0, 5, 30}), InputError);
  const TriangleMesh sphere = MakeIcosphere(2);
  EXPECT_THROW(OrbifoldTutteEmbedding(sphere, {0, 0, 5}), InputError);
  EXPECT_THROW(OrbifoldTutteEmbedding(sphere, {0, 1, 5000}), InputError);
  EXPECT_THROW(OrbifoldTutteEmbedding(sphere, {0, 1, 5}, OrbifoldType::k2222), InputError);
  LandmarkPairs two{{{0, 0}, {1, 1}}};
  EXPECT_THROW(OrbifoldInitialMaps(sphere, sphere, two), InputError);
}

}  // namespace
}  // namespace libmatch
