#include "libmatch/driver/fold_guard.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "libmatch/eval/distortion.h"
#include "libmatch/mesh/generators.h"
#include "test_support.h"

namespace libmatch {
namespace {

// ⟨(y1 − y0) × (y2 − y0), n_f⟩ of every face.
Eigen::VectorXd SignedAreas(const Vertices& Y, const Faces& F, const Eigen::MatrixX3d& normals) {
  Eigen::VectorXd s(F.rows());
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d e1 = (Y.row(F(f, 1)) - Y.row(F(f, 0))).transpose();
    const Eigen::Vector3d e2 = (Y.row(F(f, 2)) - Y.row(F(f, 0))).transpose();
    s(f) = e1.cross(e2).dot(normals.row(f).transpose());
  }
  return s;
}

// A planar grid with its (upward) face normals as the reference.
struct Grid {
  TriangleMesh mesh;
  Eigen::MatrixX3d up;
  const Eigen::VectorXd& areas;
  explicit Grid(int n = 6)
      : mesh(MakeGrid(n, n)),
        up(Eigen::MatrixX3d::Zero(mesh.num_faces(), 3)),
        areas(mesh.face_areas()) {
    up.col(2).setConstant(1.0);
    EXPECT_GT(SignedAreas(mesh.V(), mesh.F(), up).minCoeff(), 0.0) << "grid faces face up";
  }
  int Interior() const {  // the vertex nearest the centre
    return testing::NearestVertex(mesh.V(), Eigen::RowVector3d(0.5, 0.5, 0));
  }
};

TEST(FoldGuard, StepThatFoldsNothingIsUnchangedBitForBit) {
  const Grid g;
  Vertices after = g.mesh.V();
  for (int v = 0; v < after.rows(); ++v)  // a small step that folds nothing
    after.row(v) += 0.01 * Eigen::RowVector3d(std::sin(3.0 * v), std::cos(5.0 * v), 1.0 + v % 3);
  const Vertices expected = after;
  const FoldGuardReport report = GuardFolds(g.mesh.F(), g.areas, g.up, g.mesh.V(), &after);
  EXPECT_EQ(report.vertices_held_back, 0);
  EXPECT_EQ(report.rounds, 0);
  EXPECT_TRUE((after.array() == expected.array()).all());
}

TEST(FoldGuard, StepThatFoldsATriangleIsPulledBackLocally) {
  const Grid g;
  const int v = g.Interior();
  Vertices after = g.mesh.V();
  after.row(v) += Eigen::RowVector3d(0.5, 0.3, 0.0);  // 2.5 edge lengths: folds its ring
  const Vertices stepped = after;
  ASSERT_LE(SignedAreas(after, g.mesh.F(), g.up).minCoeff(), 0.0);
  const FoldGuardReport report = GuardFolds(g.mesh.F(), g.areas, g.up, g.mesh.V(), &after);
  EXPECT_EQ(report.vertices_held_back, 1);
  EXPECT_EQ(report.vertices_reverted, 0);
  EXPECT_GT(SignedAreas(after, g.mesh.F(), g.up).minCoeff(), 0.0);
  // Only v moved back, along its step, by a power of two.
  for (int w = 0; w < after.rows(); ++w) {
    if (w == v) continue;
    EXPECT_TRUE((after.row(w).array() == stepped.row(w).array()).all()) << w;
  }
  const double t = (after.row(v) - g.mesh.V().row(v)).norm() / 0.5831;
  EXPECT_NEAR(std::log2(t), std::round(std::log2(t)), 1e-3);
  EXPECT_LT(t, 0.5);
}

// x → −2x folds every triangle, and so does half of that step (x → −x/2); each vertex ends at a
// quarter of its step (x → x/4), after two rounds.
TEST(FoldGuard, StepThatFoldsEverythingEndsAtAQuarterStep) {
  const Grid g;
  Vertices after = g.mesh.V();
  after.col(0) *= -2.0;
  const FoldGuardReport report = GuardFolds(g.mesh.F(), g.areas, g.up, g.mesh.V(), &after);
  EXPECT_EQ(report.rounds, 2);
  Vertices quarter = g.mesh.V();
  quarter.col(0) *= 0.25;
  EXPECT_LT((after - quarter).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_GT(SignedAreas(after, g.mesh.F(), g.up).minCoeff(), 0.0);
}

// A step that folds for every t ≥ 2⁻¹⁰ (the apex jumps 10⁴ base lengths through the base): the
// vertex is reverted after max_halvings and the rounds end; the corners that do not move are not
// counted as held back.
TEST(FoldGuard, TerminatesByRevertingAVertexThatCannotMoveFarEnough) {
  Vertices before(3, 3);
  before << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  Vertices after = before;
  after(2, 1) = -1e4;
  Faces F(1, 3);
  F << 0, 1, 2;
  const Eigen::VectorXd half = Eigen::VectorXd::Constant(1, 0.5);  // its rest area
  Eigen::MatrixX3d up(1, 3);
  up << 0, 0, 1;
  const FoldGuardOptions options;
  const FoldGuardReport report = GuardFolds(F, half, up, before, &after, options);
  EXPECT_EQ(report.vertices_held_back, 1);
  EXPECT_EQ(report.vertices_reverted, 1);
  EXPECT_EQ(report.rounds, options.max_halvings + 1);
  EXPECT_TRUE((after.array() == before.array()).all());
}

// A step that is not finite at a vertex of a protected triangle fails every round; the vertex is
// reverted, so no NaN leaves the guard.
TEST(FoldGuard, NonFiniteStepIsReverted) {
  const Grid g;
  const int v = g.Interior();
  Vertices after = g.mesh.V();
  after(v, 0) = std::numeric_limits<double>::quiet_NaN();
  const FoldGuardReport report = GuardFolds(g.mesh.F(), g.areas, g.up, g.mesh.V(), &after);
  EXPECT_EQ(report.vertices_reverted, 1);
  EXPECT_TRUE(after.allFinite());
  EXPECT_TRUE((after.array() == g.mesh.V().array()).all());
}

TEST(FoldGuard, TrianglesFoldedBeforeTheStepAreLeftToThePenalty) {
  Vertices before(3, 3), after(3, 3);
  before << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  after << 0, 0, 0, 1, 0, 0, 0.3, -2, 0;
  Faces F(1, 3);
  F << 0, 1, 2;
  const Eigen::VectorXd half = Eigen::VectorXd::Constant(1, 0.5);  // its rest area
  Eigen::MatrixX3d down(1, 3);
  down << 0, 0, -1;  // the triangle faces against its reference: folded already
  const Vertices expected = after;
  EXPECT_EQ(GuardFolds(F, half, down, before, &after).vertices_held_back, 0);
  EXPECT_TRUE((after.array() == expected.array()).all());
}

// With a margin, a step may not take a triangle from above it to below it (1 % of the rest area is
// refused, half of that step, 50.5 %, is kept), nor shrink one that is below it already; without
// one, only a sign change would be refused.
TEST(FoldGuard, MarginGuardsAgainstCollapse) {
  Vertices before(3, 3), after(3, 3);
  before << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  after << 0, 0, 0, 1, 0, 0, 0, 0.01, 0;  // 1 % of its area, same orientation
  Faces F(1, 3);
  F << 0, 1, 2;
  const Eigen::VectorXd half = Eigen::VectorXd::Constant(1, 0.5);
  Eigen::MatrixX3d up(1, 3);
  up << 0, 0, 1;
  Vertices unguarded = after;
  EXPECT_EQ(GuardFolds(F, half, up, before, &unguarded).vertices_held_back, 0);
  const FoldGuardOptions margin{0.1};
  const FoldGuardReport report = GuardFolds(F, half, up, before, &after, margin);
  EXPECT_EQ(report.vertices_held_back, 1);
  EXPECT_DOUBLE_EQ(after(2, 1), 1.0 - 0.99 / 2);  // t = 1/2
  // Below the margin (5 %): shrinking to 1 % is reverted (every t > 0 shrinks it), growing to 8 %
  // passes.
  Vertices small = before;
  small(2, 1) = 0.05;
  Vertices shrunk = small, grown = small;
  shrunk(2, 1) = 0.01;
  grown(2, 1) = 0.08;
  EXPECT_EQ(GuardFolds(F, half, up, small, &shrunk, margin).vertices_reverted, 1);
  EXPECT_TRUE((shrunk.array() == small.array()).all());
  EXPECT_EQ(GuardFolds(F, half, up, small, &grown, margin).vertices_held_back, 0);
  EXPECT_EQ(grown(2, 1), 0.08);
}

// Triangles with a corner on a folded triangle are left free (for the fold penalty to unfold the
// fold); elsewhere the guard acts as usual.
TEST(FoldGuard, NeighboursOfFoldsAreLeftFree) {
  const Grid g(12);
  const int v = g.Interior();
  Vertices before = g.mesh.V();
  before.row(v) += Eigen::RowVector3d(0.5, 0.3, 0.0);  // folds v's ring
  ASSERT_LE(SignedAreas(before, g.mesh.F(), g.up).minCoeff(), 0.0);
  int neighbour = -1, far = -1;
  for (int e = 0; e < g.mesh.num_edges() && neighbour < 0; ++e)
    if (g.mesh.edges()(e, 0) == v) neighbour = g.mesh.edges()(e, 1);
  for (int w = 0; w < g.mesh.num_vertices(); ++w)  // an interior vertex far from v
    if ((g.mesh.V().row(w) - g.mesh.V().row(v)).norm() > 0.3 && g.mesh.V()(w, 0) > 0.1 &&
        g.mesh.V()(w, 0) < 0.9 && g.mesh.V()(w, 1) > 0.1 && g.mesh.V()(w, 1) < 0.9)
      far = w;
  ASSERT_GE(neighbour, 0);
  ASSERT_GE(far, 0);
  Vertices after = before;
  after.row(neighbour) += Eigen::RowVector3d(-0.5, 0.4, 0.0);
  after.row(far) += Eigen::RowVector3d(0.4, -0.5, 0.0);
  const FoldGuardReport report = GuardFolds(g.mesh.F(), g.areas, g.up, before, &after);
  EXPECT_EQ(report.vertices_held_back, 1);
  EXPECT_TRUE((after.row(neighbour).array() ==
               (before.row(neighbour) + Eigen::RowVector3d(-0.5, 0.4, 0.0)).array())
                  .all());
  EXPECT_LT((after.row(far) - before.row(far)).norm(), 0.5 * Eigen::Vector2d(0.4, 0.5).norm());
}

// The reference of a mirrored map (every mapped triangle flipped) is turned over, so the guard
// protects the mirrored orientation.
TEST(FoldGuard, MirroredMapKeepsItsOrientationAsReference) {
  const TriangleMesh source = MakeIcosphere(2);
  Vertices mirrored = source.V();
  mirrored.col(0) *= -1.0;
  Faces faces = source.F();
  faces.col(1).swap(faces.col(2));  // outward normals on the mirror image
  const TriangleMesh mirror(mirrored, faces);
  const SurfaceMap P = SurfaceMap::FromVertexMap(
      Eigen::VectorXi::LinSpaced(source.num_vertices(), 0, source.num_vertices() - 1), mirror.F());
  ASSERT_EQ(CheckOrientation(source, mirror, P).num_flipped, source.num_faces());
  const Eigen::MatrixX3d normals = FoldReferenceNormals(source, mirror, P);
  EXPECT_LT((normals + MappedTriangleNormals(source, mirror, P)).norm(), 1e-12);
  // Y = P X̃ (the mirror image) is unfolded with respect to this reference: a step towards it
  // from a slightly shrunk copy passes unchanged, a step back to the unmirrored source is held.
  const Vertices before = 0.95 * mirrored;
  Vertices towards_mirror = mirrored;
  EXPECT_EQ(GuardFolds(source.F(), source.face_areas(), normals, before, &towards_mirror)
                .vertices_held_back,
            0);
  Vertices back = source.V();
  EXPECT_GT(GuardFolds(source.F(), source.face_areas(), normals, before, &back).vertices_held_back,
            0);
  EXPECT_GT(SignedAreas(back, source.F(), normals).minCoeff(), 0.0);
}

}  // namespace
}  // namespace libmatch
