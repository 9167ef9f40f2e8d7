#include <gtest/gtest.h>

#include "init_test_meshes.h"
#include "libmatch/init/orbifold_tutte.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

using testing::MatchingPair;
using testing::MeanMapError;

std::array<int, 3> Cones(const LandmarkPairs& lm, bool source) {
  std::array<int, 3> c{};
  for (int k = 0; k < 3; ++k) c[k] = source ? lm.pairs[k].first : lm.pairs[k].second;
  return c;
}

TEST(OrbifoldTutte, EmbeddingIsInjectiveSeamlessAndPutsConesOnTheSquareCorners) {
  const MatchingPair pair = testing::MakeEllipsoidPair(3, 4, 3, /*bumps=*/true);
  for (const TriangleMesh* mesh : {&pair.source, &pair.target}) {
    const std::array<int, 3> cones = Cones(pair.landmarks, mesh == &pair.source);
    const OrbifoldEmbedding e = OrbifoldTutteEmbedding(*mesh, cones);
    // Injective: every embedded triangle positively oriented; areas fill the unit square.
    const Eigen::VectorXd areas = EmbeddedSignedAreas(e);
    EXPECT_GT(areas.minCoeff(), 0.0);
    EXPECT_NEAR(areas.sum(), 1.0, 1e-9);
    // Cones where prescribed.
    EXPECT_LT((e.uv.row(cones[0]) - Eigen::RowVector2d(0, 0)).norm(), 1e-12);
    EXPECT_LT((e.uv.row(cones[1]) - Eigen::RowVector2d(1, 1)).norm(), 1e-12);
    EXPECT_LT((e.uv.row(cones[2]) - Eigen::RowVector2d(1, 0)).norm(), 1e-12);
    // Seamless: each seam copy is its original turned a quarter about c1 (first segment) or c2.
    const int n = mesh->num_vertices();
    ASSERT_EQ(e.uv.rows(), n + static_cast<int>(e.cut_path.size()) - 2);
    for (int c = n; c < e.uv.rows(); ++c) {
      const int v = e.original_vertex(c);
      const Eigen::Vector2d u = e.uv.row(v).transpose(), w = e.uv.row(c).transpose();
      const Eigen::Vector2d about_c1(-u(1), u(0));
      const Eigen::Vector2d about_c2 = Eigen::Vector2d(1, 1) + Eigen::Vector2d(u(1) - 1, -(u(0) - 1));
      EXPECT_LT(std::min((w - about_c1).norm(), (w - about_c2).norm()), 1e-9) << c;
    }
  }
}

TEST(OrbifoldTutte, ComposedMapIsBijectiveInTheSquareAndAccurateOnARemeshedPair) {
  const MatchingPair pair = testing::MakeEllipsoidPair(3, 4, 3, /*bumps=*/true);
  const OrbifoldEmbedding es = OrbifoldTutteEmbedding(pair.source, Cones(pair.landmarks, true));
  const OrbifoldEmbedding et = OrbifoldTutteEmbedding(pair.target, Cones(pair.landmarks, false));
  const SurfaceMap P = ComposeOrbifoldEmbeddings(es, et, pair.source.num_vertices());
  P.Check(pair.target.num_faces());
  // The mapped point has the source vertex's orbifold position (up to round-off): the map is the
  // inverse embedding of the target after the source embedding, modulo the orbifold group.
  const std::vector<PlaneIsometry> group = OrbifoldGroupElements(3);
  double worst = 0.0;
  for (int v = 0; v < P.size(); ++v) {
    const Eigen::Vector2d back = P[v].Evaluate(et.uv, et.cut_faces).transpose();
    double d = 1e300;
    for (const auto& h : group) d = std::min(d, (back - h(es.uv.row(v).transpose())).norm());
    worst = std::max(worst, d);
  }
  EXPECT_LT(worst, 1e-9);
  const InitialMaps maps = OrbifoldInitialMaps(pair.source, pair.target, pair.landmarks);
  const double fwd = MeanMapError(maps.forward, pair.target, pair.truth_forward);
  const double bwd = MeanMapError(maps.backward, pair.source, pair.truth_backward);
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
  LandmarkPairs two{{{0, 0}, {1, 1}}};
  EXPECT_THROW(OrbifoldInitialMaps(sphere, sphere, two), InputError);
}

}  // namespace
}  // namespace libmatch
