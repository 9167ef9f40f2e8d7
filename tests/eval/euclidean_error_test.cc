#include "libmatch/eval/euclidean_error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "libmatch/mesh/generators.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

// 10×10 cells on a 2×2 square (√area = 2): every vertex moved one cell (0.2) right, the last
// column staying, gives 0.2 for 110 of 121 vertices and 0 for 11.
struct ShiftedGrid {
  TriangleMesh grid = MakeGrid(10, 10, 2.0, 2.0);
  SurfaceMap shifted;
  ShiftedGrid() {
    Eigen::VectorXi to(grid.num_vertices());
    for (int v = 0; v < to.size(); ++v) {
      const Eigen::RowVector3d q(std::min(2.0, grid.V()(v, 0) + 0.2), grid.V()(v, 1), 0.0);
      (grid.V().rowwise() - q).rowwise().squaredNorm().minCoeff(&to(v));
    }
    shifted = SurfaceMap::FromVertexMap(to, grid.F());
  }
};

TEST(MeanEuclideanError, ShiftedGridHasTheKnownErrorAtUnitArea) {
  const ShiftedGrid g;
  const double expected = 0.2 * 110.0 / 121.0 / 2.0;
  EXPECT_NEAR(MeanEuclideanError(g.shifted, g.grid, g.grid.V()), expected, 1e-12);

  std::vector<int> all(g.grid.num_vertices());
  for (int v = 0; v < g.grid.num_vertices(); ++v) all[v] = v;
  EXPECT_NEAR(MeanEuclideanError(g.shifted, g.grid, all, all), expected, 1e-12);
  // Only the last column, which stays: no error there.
  std::vector<int> last_column;
  for (int v = 0; v < g.grid.num_vertices(); ++v)
    if (g.grid.V()(v, 0) > 2.0 - 1e-9) last_column.push_back(v);
  ASSERT_EQ(last_column.size(), 11u);
  EXPECT_EQ(MeanEuclideanError(g.shifted, g.grid, last_column, last_column), 0.0);
}

TEST(MeanEuclideanError, MismatchedSizesAreRefused) {
  const ShiftedGrid g;
  EXPECT_THROW(MeanEuclideanError(g.shifted, g.grid, g.grid.V().topRows(5)), InputError);
  EXPECT_THROW(MeanEuclideanError(g.shifted, g.grid, std::vector<int>{0, 1}, std::vector<int>{0}),
               InputError);
  EXPECT_THROW(MeanEuclideanError(g.shifted, g.grid, std::vector<int>{}, std::vector<int>{}),
               InputError);
}

}  // namespace
}  // namespace libmatch
