#include "libmatch/projection/closest_point_simplex.h"

#include <gtest/gtest.h>

#include <array>
#include <random>
#include <vector>

namespace libmatch {
namespace {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

template <int D>
Vec<D> RandomVec(std::mt19937& rng, double scale = 1.0) {
  std::normal_distribution<double> n(0.0, scale);
  Vec<D> v;
  for (int k = 0; k < D; ++k) v(k) = n(rng);
  return v;
}

template <int D>
Vec<D> PointAt(const Vec<D>& a, const Vec<D>& b, const Vec<D>& c, const Eigen::Vector3d& w) {
  return w(0) * a + w(1) * b + w(2) * c;
}

// Smallest squared distance over a dense barycentric grid (n steps per side): an upper bound on
// the true minimum that no correct answer may exceed.
template <int D>
double GridMinimum(const Vec<D>& p, const Vec<D>& a, const Vec<D>& b, const Vec<D>& c, int n) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const Eigen::Vector3d w(double(n - i - j) / n, double(i) / n, double(j) / n);
      best = std::min(best, (p - PointAt<D>(a, b, c, w)).squaredNorm());
    }
  return best;
}

// Checks one answer: feasible weights, the reported distance is that of the weights, no grid point
// is closer, and the optimality condition of a projection onto a convex set holds at the corners:
// ⟨p − x*, v − x*⟩ ≤ 0 for v = a, b, c (which, with feasibility, proves x* is the minimiser).
template <int D>
void ExpectClosest(const Vec<D>& p, const Vec<D>& a, const Vec<D>& b, const Vec<D>& c,
                   int grid = 120) {
  const SimplexClosestPoint<D> r = ClosestPointOnTriangle<D>(p, a, b, c);
  ASSERT_TRUE(r.bary.allFinite());
  EXPECT_GE(r.bary.minCoeff(), 0.0);
  EXPECT_NEAR(r.bary.sum(), 1.0, 1e-15);
  const Vec<D> x = PointAt<D>(a, b, c, r.bary);
  EXPECT_DOUBLE_EQ(r.squared_distance, (p - x).squaredNorm());
  const double scale2 =
      std::max({(a - p).squaredNorm(), (b - p).squaredNorm(), (c - p).squaredNorm(), 1e-300});
  EXPECT_LE(r.squared_distance, GridMinimum<D>(p, a, b, c, grid) * (1 + 1e-12) + 1e-15 * scale2);
  for (const Vec<D>* v : {&a, &b, &c})
    EXPECT_LE((p - x).dot(*v - x), 1e-11 * scale2) << "not a minimiser";
}

template <int D>
void RandomTriangles(int trials, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < trials; ++trial) {
    const Vec<D> a = RandomVec<D>(rng), b = RandomVec<D>(rng), c = RandomVec<D>(rng);
    // Points around the triangle: near (mostly above the interior), far, and in the plane.
    Eigen::Vector3d w(u(rng), u(rng), u(rng));
    w /= w.sum();
    const double spread = (trial % 3 == 0) ? 0.01 : (trial % 3 == 1 ? 0.5 : 5.0);
    const Vec<D> p = PointAt<D>(a, b, c, w) + RandomVec<D>(rng, spread);
    ExpectClosest<D>(p, a, b, c);
  }
}

TEST(ClosestPointOnTriangle, RandomTrianglesInR3MatchGridSearch) { RandomTriangles<3>(300, 1); }
TEST(ClosestPointOnTriangle, RandomTrianglesInR6MatchGridSearch) { RandomTriangles<6>(300, 2); }

TEST(ClosestPointOnTriangle, InteriorPointOfAPlanarTriangleIsItself) {
  const Vec<3> a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  const SimplexClosestPoint<3> r = ClosestPointOnTriangle<3>(Vec<3>(0.5, 0.25, 0), a, b, c);
  EXPECT_NEAR(r.bary(0), 0.625, 1e-15);
  EXPECT_NEAR(r.bary(1), 0.25, 1e-15);
  EXPECT_NEAR(r.bary(2), 0.125, 1e-15);
  EXPECT_LE(r.squared_distance, 1e-30);
  // Above the interior: the foot of the perpendicular, at height 3.
  const SimplexClosestPoint<3> above = ClosestPointOnTriangle<3>(Vec<3>(0.5, 0.25, 3), a, b, c);
  EXPECT_NEAR(above.squared_distance, 9.0, 1e-14);
  EXPECT_NEAR(above.bary(1), 0.25, 1e-15);
}

TEST(ClosestPointOnTriangle, KnownEdgeAndVertexRegions) {
  const Vec<3> a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  // Beyond vertex b.
  SimplexClosestPoint<3> r = ClosestPointOnTriangle<3>(Vec<3>(3, -1, 1), a, b, c);
  EXPECT_EQ(r.bary, Eigen::Vector3d(0, 1, 0));
  EXPECT_DOUBLE_EQ(r.squared_distance, 4 + 1 + 1);
  // Beyond the hypotenuse bc, at its midpoint.
  r = ClosestPointOnTriangle<3>(Vec<3>(1, 1, 0), a, b, c);
  EXPECT_NEAR(r.bary(1), 0.5, 1e-15);
  EXPECT_NEAR(r.bary(2), 0.5, 1e-15);
  EXPECT_EQ(r.bary(0), 0.0);
  EXPECT_NEAR(r.squared_distance, 0.5, 1e-15);
}

TEST(ClosestPointOnTriangle, CornersAreReturnedExactly) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec<6> v[3] = {RandomVec<6>(rng), RandomVec<6>(rng), RandomVec<6>(rng)};
    for (int k = 0; k < 3; ++k) {
      const SimplexClosestPoint<6> r = ClosestPointOnTriangle<6>(v[k], v[0], v[1], v[2]);
      EXPECT_EQ(r.squared_distance, 0.0);
      EXPECT_EQ(r.bary(k), 1.0);
      EXPECT_EQ(r.bary.sum(), 1.0);
      EXPECT_EQ(PointAt<6>(v[0], v[1], v[2], r.bary), v[k]);
    }
  }
}

// Needles, slivers, collinear corners, repeated corners and a single point.
template <int D>
std::vector<std::array<Vec<D>, 3>> DegenerateTriangles(std::mt19937& rng) {
  std::vector<std::array<Vec<D>, 3>> out;
  for (int trial = 0; trial < 20; ++trial) {
    const Vec<D> a = RandomVec<D>(rng), d = RandomVec<D>(rng), e = RandomVec<D>(rng);
    for (double eps : {1e-3, 1e-6, 1e-9, 1e-13, 0.0}) {
      out.push_back({a, a + d, a + 0.5 * d + eps * e});  // sliver: c almost on ab
      out.push_back({a, a + d, a + d + eps * e});        // needle: b and c almost equal
      out.push_back({a, a + eps * e, a + d});            // needle at the other end
      out.push_back({a, a + d, a + 1.7 * d + eps * e});  // obtuse collinear-ish
    }
    out.push_back({a, a, a + d});
    out.push_back({a, a + d, a});
    out.push_back({a, a, a});
  }
  return out;
}

template <int D>
void DegenerateCases(unsigned seed) {
  std::mt19937 rng(seed);
  for (const auto& t : DegenerateTriangles<D>(rng)) {
    for (int k = 0; k < 6; ++k) {
      const Vec<D> p = (k < 3) ? Vec<D>(t[k] + RandomVec<D>(rng, 0.3))
                               : Vec<D>((t[0] + t[1] + t[2]) / 3.0 + RandomVec<D>(rng, 2.0));
      ExpectClosest<D>(p, t[0], t[1], t[2], 200);
    }
  }
}

TEST(ClosestPointOnTriangle, DegenerateTrianglesInR3) { DegenerateCases<3>(4); }
TEST(ClosestPointOnTriangle, DegenerateTrianglesInR6) { DegenerateCases<6>(5); }

}  // namespace
}  // namespace libmatch
