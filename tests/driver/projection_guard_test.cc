#include "libmatch/driver/projection_guard.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "libmatch/eval/distortion.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/projection/projector.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

SurfaceMap Identity(const TriangleMesh& onto) {
  return SurfaceMap::FromVertexMap(
      Eigen::VectorXi::LinSpaced(onto.num_vertices(), 0, onto.num_vertices() - 1), onto.F());
}

// CheckOrientation's state per face: 0 ok, 1 degenerate, 2 flipped.
std::vector<int> States(const TriangleMesh& source, const TriangleMesh& target,
                        const SurfaceMap& P) {
  const OrientationCheck c = CheckOrientation(source, target, P);
  std::vector<int> s(source.num_faces());
  for (int f = 0; f < source.num_faces(); ++f) s[f] = c.degenerate(f) ? 1 : 2 * c.flipped(f);
  return s;
}

bool SameRow(const SurfacePoint& a, const SurfacePoint& b) {
  return a.face == b.face && (a.bary.array() == b.bary.array()).all();
}

int InteriorVertexNearCentre(const TriangleMesh& grid) {
  return testing::NearestVertex(grid.V(), Eigen::RowVector3d(0.5, 0.5, 0));
}

// A map of the grid onto itself in which one vertex's image jumps past its neighbour's folds the
// triangles around it; the guard resets that row alone and leaves the other moved row as it was.
TEST(ProjectionGuard, ProjectionThatFlipsATriangleIsResetLocally) {
  const TriangleMesh grid = MakeGrid(6, 6);
  const SurfaceMap before = Identity(grid);
  const int c = InteriorVertexNearCentre(grid);
  int w = -1;  // a neighbour of c
  for (int e = 0; e < grid.num_edges() && w < 0; ++e)
    if (grid.edges()(e, 0) == c) w = grid.edges()(e, 1);
  ASSERT_GE(w, 0);
  const int far = 0;  // a corner of the grid, away from c
  ASSERT_NE(far, c);
  ASSERT_NE(far, w);
  Vertices moved(2, 3);
  moved.row(0) = grid.V().row(c) + 1.8 * (grid.V().row(w) - grid.V().row(c));
  moved.row(1) = grid.V().row(far) + Eigen::RowVector3d(0.02, 0.01, 0.0);  // harmless
  const SurfaceMap projected = ProjectOnce(moved, grid.V(), grid.F());
  SurfaceMap after = before;
  after[c] = projected[0];
  after[far] = projected[1];
  const SurfaceMap unguarded = after;
  ASSERT_EQ(CheckOrientation(grid, grid, before).num_flipped, 0);
  const OrientationCheck flips = CheckOrientation(grid, grid, unguarded);
  ASSERT_GT(flips.num_flipped, 0) << "the case flips mapped triangles";

  // The rows the guard must reset: the corners of the triangles the step flipped or collapsed.
  std::vector<char> corner(grid.num_vertices(), 0);
  for (int f = 0; f < grid.num_faces(); ++f)
    if (flips.flipped(f) || flips.degenerate(f))
      for (int k = 0; k < 3; ++k) corner[grid.F()(f, k)] = 1;
  int corners = 0;
  for (char x : corner) corners += x;

  const ProjectionGuardReport report = GuardProjection(grid, grid, before, &after);
  EXPECT_EQ(report.triangles_worse, flips.num_flipped + flips.num_degenerate);
  EXPECT_EQ(report.vertices_reverted, corners);
  EXPECT_EQ(report.rounds, 1) << "resetting c restores every triangle around it";
  EXPECT_FALSE(report.mirrored);
  EXPECT_EQ(CheckOrientation(grid, grid, after).num_flipped, 0);
  EXPECT_EQ(CheckOrientation(grid, grid, after).num_degenerate, 0);
  EXPECT_TRUE(SameRow(after[c], before[c]));
  EXPECT_TRUE(SameRow(after[far], unguarded[far])) << "a row away from the flips keeps its step";
  for (int v = 0; v < grid.num_vertices(); ++v)
    EXPECT_TRUE(v == far || SameRow(after[v], before[v])) << v;
}

// With an allowance the same step passes unchanged while its flipped and its flipped-or-
// degenerate counts stay within it.
TEST(ProjectionGuard, StepWithinTheAllowancePassesUnchanged) {
  const TriangleMesh grid = MakeGrid(6, 6);
  const SurfaceMap before = Identity(grid);
  const int c = InteriorVertexNearCentre(grid);
  Vertices moved(1, 3);
  moved.row(0) = grid.V().row(c) + Eigen::RowVector3d(0.3, 0.25, 0.0);  // past its neighbours
  SurfaceMap after = before;
  after[c] = ProjectOnce(moved, grid.V(), grid.F())[0];
  const OrientationCheck check = CheckOrientation(grid, grid, after);
  const int flipped = check.num_flipped, bad = check.num_flipped + check.num_degenerate;
  ASSERT_GT(flipped, 0);
  auto guarded = [&](int allowed_flipped, int allowed_bad, ProjectionGuardReport* report) {
    ProjectionGuardOptions options;
    options.allowed = {allowed_flipped, allowed_bad};
    SurfaceMap map = after;
    *report = GuardProjection(grid, grid, before, &map, options);
    return map;
  };
  ProjectionGuardReport report;
  const SurfaceMap within = guarded(flipped, bad, &report);
  EXPECT_EQ(report.flipped, flipped);
  EXPECT_EQ(report.bad, bad);
  EXPECT_GT(report.triangles_worse, 0);
  EXPECT_EQ(report.vertices_reverted, 0);
  EXPECT_TRUE(SameRow(within[c], after[c]));
  for (const auto& [f, b] : {std::pair{flipped - 1, bad}, std::pair{flipped, bad - 1}}) {
    const SurfaceMap beyond = guarded(f, b, &report);
    EXPECT_GT(report.vertices_reverted, 0) << "allowance " << f << ", " << b;
    EXPECT_TRUE(SameRow(beyond[c], before[c]));
    EXPECT_EQ(CheckOrientation(grid, grid, beyond).num_flipped, 0);
  }
  // The matcher's allowance: the initial map's counts, none for a mirrored map.
  const FlipAllowance initial = InitialFlipAllowance(grid, grid, after);
  EXPECT_EQ(initial.flipped, flipped);
  EXPECT_EQ(initial.bad, bad);
  Vertices mirrored = grid.V();
  mirrored.col(0) *= -1.0;
  Faces faces = grid.F();
  faces.col(1).swap(faces.col(2));  // the mirror image faces up again
  const FlipAllowance none = InitialFlipAllowance(grid, TriangleMesh(mirrored, faces), before);
  EXPECT_EQ(none.flipped, -1) << "every mapped triangle faces against the mirror image's normals";
  EXPECT_EQ(none.bad, -1);
}

TEST(ProjectionGuard, StepThatMakesNothingWorseIsUnchangedBitForBit) {
  const TriangleMesh sphere = MakeIcosphere(2);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  // Before: a map with a few folds (large jitter); after: every row changed, to the identity,
  // which unfolds them and folds nothing.
  Vertices rough = sphere.V();
  for (int v = 0; v < rough.rows(); v += 7)
    rough.row(v) += 0.25 * Eigen::RowVector3d(noise(rng), noise(rng), noise(rng));
  const SurfaceMap before = ProjectOnce(rough, sphere.V(), sphere.F());
  const int flipped_before = CheckOrientation(sphere, sphere, before).num_flipped;
  ASSERT_GT(flipped_before, 0);
  SurfaceMap after = Identity(sphere);
  std::vector<int> s0 = States(sphere, sphere, before), s1 = States(sphere, sphere, after);
  for (int f = 0; f < sphere.num_faces(); ++f)
    ASSERT_LE(s1[f], s0[f]) << "the case makes no triangle worse (face " << f << ")";
  ASSERT_LT(CheckOrientation(sphere, sphere, after).num_flipped, flipped_before);
  const SurfaceMap expected = after;
  const ProjectionGuardReport report = GuardProjection(sphere, sphere, before, &after);
  EXPECT_EQ(report.triangles_worse, 0);
  EXPECT_EQ(report.vertices_reverted, 0);
  EXPECT_EQ(report.rounds, 0);
  for (int v = 0; v < after.size(); ++v) ASSERT_TRUE(SameRow(after[v], expected[v])) << v;
}

// Random maps of a sphere onto itself (or onto its mirror image) and random projection steps
// from them: afterwards no face's state is worse than before (CheckOrientation's verdict), each
// row is either the step's or the old one, and the guard counts the same worse triangles as
// CheckOrientation does.
void CheckRandomSteps(bool mirror) {
  const TriangleMesh sphere = MakeIcosphere(2);
  TriangleMesh target = sphere;
  if (mirror) {
    Vertices V = sphere.V();
    V.col(0) *= -1.0;
    Faces F = sphere.F();
    F.col(1).swap(F.col(2));  // outward normals on the mirror image
    target = TriangleMesh(V, F);
  }
  std::mt19937 rng(mirror ? 11 : 5);
  std::normal_distribution<double> noise(0.0, 1.0);
  auto jitter = [&](const Vertices& P, double sigma) {
    Vertices out = P;
    for (int v = 0; v < out.rows(); ++v)
      out.row(v) += sigma * Eigen::RowVector3d(noise(rng), noise(rng), noise(rng));
    return ProjectOnce(out, target.V(), target.F());
  };
  int steps_with_worse = 0, cascades = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const SurfaceMap before = jitter(target.V(), 0.04 + 0.002 * trial);
    const SurfaceMap unguarded =
        jitter(before.Apply(target.V(), target.F()), 0.04 + 0.003 * (trial % 10));
    const std::vector<int> s0 = States(sphere, target, before);
    const std::vector<int> s1 = States(sphere, target, unguarded);
    const bool mirrored =
        2 * CheckOrientation(sphere, target, before).num_flipped > sphere.num_faces();
    ASSERT_EQ(mirrored, mirror);
    auto rank = [&](int s) { return mirrored ? 2 - s : s; };
    int worse = 0;
    for (int f = 0; f < sphere.num_faces(); ++f) worse += rank(s1[f]) > rank(s0[f]);

    SurfaceMap after = unguarded;
    const ProjectionGuardReport report = GuardProjection(sphere, target, before, &after);
    EXPECT_EQ(report.mirrored, mirrored);
    EXPECT_EQ(report.triangles_worse, worse) << "trial " << trial;
    steps_with_worse += worse > 0;
    cascades += report.rounds >= 2;
    const std::vector<int> s2 = States(sphere, target, after);
    for (int f = 0; f < sphere.num_faces(); ++f)
      ASSERT_LE(rank(s2[f]), rank(s0[f])) << "trial " << trial << " face " << f;
    int reset = 0;
    for (int v = 0; v < after.size(); ++v) {
      const bool kept = SameRow(after[v], unguarded[v]);
      ASSERT_TRUE(kept || SameRow(after[v], before[v])) << "trial " << trial << " row " << v;
      reset += !kept;
    }
    EXPECT_LE(reset, report.vertices_reverted);  // a reset row may equal the step's
    const int flipped_before = CheckOrientation(sphere, target, before).num_flipped;
    const int flipped_after = CheckOrientation(sphere, target, after).num_flipped;
    if (mirrored)
      EXPECT_GE(flipped_after, flipped_before);
    else
      EXPECT_LE(flipped_after, flipped_before);
    if (!mirrored) {  // an allowance between the two counts: within it or held to `before`
      const OrientationCheck b = CheckOrientation(sphere, target, before);
      const OrientationCheck u = CheckOrientation(sphere, target, unguarded);
      ProjectionGuardOptions options;
      options.allowed.flipped = (b.num_flipped + u.num_flipped) / 2;
      options.allowed.bad =
          (b.num_flipped + b.num_degenerate + u.num_flipped + u.num_degenerate + 1) / 2;
      SurfaceMap allowed = unguarded;
      GuardProjection(sphere, target, before, &allowed, options);
      const OrientationCheck a = CheckOrientation(sphere, target, allowed);
      EXPECT_LE(a.num_flipped, std::max(options.allowed.flipped, b.num_flipped));
      EXPECT_LE(a.num_flipped + a.num_degenerate,
                std::max(options.allowed.bad, b.num_flipped + b.num_degenerate));
      if (u.num_flipped <= options.allowed.flipped &&
          u.num_flipped + u.num_degenerate <= options.allowed.bad) {
        for (int v = 0; v < allowed.size(); ++v) ASSERT_TRUE(SameRow(allowed[v], unguarded[v]));
      }
    }
  }
  std::printf("%s: %d of 40 steps made a triangle worse, %d needed more than one round\n",
              mirror ? "mirrored" : "direct", steps_with_worse, cascades);
  EXPECT_GT(steps_with_worse, 20) << "the steps exercise the guard";
  EXPECT_GT(cascades, 0) << "some reset makes a neighbouring triangle worse";
}

TEST(ProjectionGuard, MapsOfTheWrongSizeAreRefused) {
  const TriangleMesh grid = MakeGrid(3, 3);
  const SurfaceMap before = Identity(grid);
  SurfaceMap shorter(std::vector<SurfacePoint>(before.points().begin(), before.points().end() - 1));
  EXPECT_NE(testing::InputErrorMessage([&] {
              GuardProjection(grid, grid, before, &shorter);
            }).find("rows for a source of"),
            std::string::npos);
  SurfaceMap off = before;
  off[0].face = grid.num_faces();  // no such face
  EXPECT_THROW(GuardProjection(grid, grid, before, &off), InputError);
}

TEST(ProjectionGuard, RandomStepsNeverMakeATriangleWorse) { CheckRandomSteps(false); }

// A mirrored map (every triangle flipped under CheckOrientation) is kept mirrored: its flipped
// count never falls, as FoldReferenceNormals takes the majority's orientation as the reference.
TEST(ProjectionGuard, MirroredMapKeepsItsMajorityOrientation) { CheckRandomSteps(true); }

}  // namespace
}  // namespace libmatch
