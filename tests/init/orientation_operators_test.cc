#include "libmatch/init/orientation_operators.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <limits>

#include "init_test_meshes.h"
#include "libmatch/eval/distortion.h"
#include "libmatch/init/functional_map.h"
#include "libmatch/init/nearest_rows.h"
#include "libmatch/init/spectral_init.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

// Two smooth functions of the positions (not symmetric under any reflection of the mesh below).
Eigen::MatrixXd TestFunctions(const Vertices& V) {
  Eigen::MatrixXd D(V.rows(), 2);
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    D(v, 0) = std::sin(1.3 * V(v, 0) + 0.4 * V(v, 1)) + 0.7 * V(v, 2);
    D(v, 1) = V(v, 0) * V(v, 1) + 0.5 * V(v, 2) * V(v, 2) - 0.3 * V(v, 1);
  }
  return D;
}

TEST(OrientationOperators, OnAPlaneTheOperatorOfXDifferentiatesAlongY) {
  // Unit square in the xy plane, normal +z: n × ∇x = ŷ, so ⟨n × ∇x, ∇y⟩ = 1 and ⟨n × ∇x, ∇x⟩ = 0.
  // With the basis (1, x, y): O(1, y) = ∫ 1 = area 1, O(1, x) = 0; ∇1 = 0 gives a zero column 0.
  const TriangleMesh grid = MakeGrid(6, 5);
  const Vertices& V = grid.V();
  Eigen::MatrixXd Phi(V.rows(), 3);
  Phi.col(0).setOnes();
  Phi.col(1) = V.col(0);
  Phi.col(2) = V.col(1);
  const Eigen::MatrixXd D = V.col(0);
  const Eigen::MatrixXd O = FlattenedOrientationOperators(V, grid.F(), Phi, D);
  ASSERT_EQ(O.rows(), 9);
  ASSERT_EQ(O.cols(), 1);
  const Eigen::Map<const Eigen::Matrix3d> op(O.data());
  const double width = V.col(0).maxCoeff() - V.col(0).minCoeff();
  const double height = V.col(1).maxCoeff() - V.col(1).minCoeff();
  EXPECT_NEAR(op(0, 2), width * height, 1e-12);
  EXPECT_NEAR(op(0, 1), 0.0, 1e-12);
  EXPECT_NEAR(op.col(0).norm(), 0.0, 1e-12);
  // The function f = y turns the other way: n × ∇y = −x̂.
  const Eigen::MatrixXd Oy = FlattenedOrientationOperators(V, grid.F(), Phi, V.col(1));
  EXPECT_NEAR(Oy(0 + 3 * 1), -width * height, 1e-12);
}

TEST(OrientationOperators, ChangeSignUnderAMirrorAndNotUnderARotation) {
  const TriangleMesh mesh = testing::Ellipsoid(2);
  const Eigen::MatrixXd D = TestFunctions(mesh.V());
  // Any per-vertex basis will do: the operators are defined for every Φ.
  Eigen::MatrixXd Phi(mesh.num_vertices(), 4);
  Phi << Eigen::VectorXd::Ones(mesh.num_vertices()), mesh.V().col(0), mesh.V().col(1),
      D.col(0).cwiseProduct(mesh.V().col(2));
  const Eigen::MatrixXd O = FlattenedOrientationOperators(mesh.V(), mesh.F(), Phi, D);
  ASSERT_GT(O.norm(), 1e-3);
  // The mirror image through x = 0, its faces reversed so that the normals still point outwards:
  // the same functions on the same vertices, the rotation n × ∇ reversed.
  Vertices mirrored = mesh.V();
  mirrored.col(0) *= -1.0;
  Faces reversed = mesh.F();
  reversed.col(1).swap(reversed.col(2));
  const Eigen::MatrixXd O_mirror = FlattenedOrientationOperators(mirrored, reversed, Phi, D);
  EXPECT_LT((O_mirror + O).norm(), 1e-10 * O.norm());
  // Reversing the faces alone (the inward normal) reverses it too; a rigid motion changes nothing.
  const Eigen::MatrixXd O_inward = FlattenedOrientationOperators(mesh.V(), reversed, Phi, D);
  EXPECT_LT((O_inward + O).norm(), 1e-10 * O.norm());
  const Vertices moved =
      (mesh.V() * testing::TestRotation().transpose()).rowwise() + Eigen::RowVector3d(1, -2, 3);
  const Eigen::MatrixXd O_moved = FlattenedOrientationOperators(moved, mesh.F(), Phi, D);
  EXPECT_LT((O_moved - O).norm(), 1e-10 * O.norm());

  EXPECT_THROW(FlattenedOrientationOperators(mesh.V(), mesh.F(), Phi.topRows(5), D), InputError);
  Faces bad = mesh.F();
  bad(0, 0) = mesh.num_vertices();
  EXPECT_THROW(FlattenedOrientationOperators(mesh.V(), bad, Phi, D), InputError);
}

// An ellipsoid (semi-axes 1.5, 1, 0.7) with one bump on its rim (in the plane z = 0): z ↦ −z is
// then its only symmetry, and four landmarks on that plane, which the mirror fixes, leave every
// intrinsic quantity unable to tell front from back. The target is the same shape triangulated
// independently and moved rigidly (no reflection), so the true map keeps the orientation.
struct SymmetricPair {
  TriangleMesh source, target;
  Vertices truth_forward;  // true image of every source vertex on the target
  LandmarkPairs landmarks;
};
SymmetricPair MakeSymmetricPair() {
  const TriangleMesh sphere_s = MakeIcosphere(3), sphere_t = MakeIcosphere(4);
  // Spun about the z axis only, so that the source's sampling stays symmetric in z as well.
  const Eigen::Matrix3d spin = Eigen::AngleAxisd(0.41, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto shape = [](const Eigen::RowVector3d& d) {
    const Eigen::RowVector3d bump = Eigen::RowVector3d(0.6, 0.8, 0.0);
    const double r = 1.0 + 0.6 * std::exp(-(d - bump).squaredNorm() / 0.1);
    return Eigen::RowVector3d(1.5 * r * d.x(), r * d.y(), 0.7 * r * d.z());
  };
  const Eigen::Matrix3d R = testing::TestRotation();
  const Eigen::RowVector3d shift(0.3, -0.8, 1.1);
  const Vertices dir_s = sphere_s.V() * spin.transpose();
  SymmetricPair pair;
  Vertices Vs(dir_s.rows(), 3), Vt(sphere_t.num_vertices(), 3);
  pair.truth_forward.resize(dir_s.rows(), 3);
  for (Eigen::Index i = 0; i < Vs.rows(); ++i) {
    Vs.row(i) = shape(dir_s.row(i));
    pair.truth_forward.row(i) = shape(dir_s.row(i)) * R.transpose() + shift;
  }
  for (Eigen::Index j = 0; j < Vt.rows(); ++j)
    Vt.row(j) = shape(sphere_t.V().row(j)) * R.transpose() + shift;
  pair.source = TriangleMesh(Vs, sphere_s.F());
  pair.target = TriangleMesh(Vt, sphere_t.F());
  for (const double angle : {0.2, 2.3, 3.6, 5.1}) {
    const Eigen::RowVector3d d(std::cos(angle), std::sin(angle), 0.0);
    const int s = static_cast<int>(NearestRowIndices(dir_s, d)(0));
    const int t = static_cast<int>(NearestRowIndices(Vt, pair.truth_forward.row(s))(0));
    pair.landmarks.pairs.emplace_back(s, t);
  }
  return pair;
}

// Mean distance of the mapped source vertices from their true images, over the target's size.
double MeanError(const SymmetricPair& pair, const SurfaceMap& P) {
  const Vertices images = P.Apply(pair.target.V(), pair.target.F());
  return (images - pair.truth_forward).rowwise().norm().mean();
}

TEST(OrientationPreservingFit, KeepsTheOrientationWhereTheUnaidedFitMirrorsParts) {
  const SymmetricPair pair = MakeSymmetricPair();
  SpectralInitOptions plain;
  plain.num_eigs_fmap = 30;
  plain.zoomout_start = 15;
  plain.zoomout_end = 60;
  SpectralInitOptions oriented = plain;
  oriented.fmap.orientation_weight = 1.0;
  const InitialMaps a = SpectralInitialMaps(pair.source, pair.target, pair.landmarks, plain);
  const InitialMaps b = SpectralInitialMaps(pair.source, pair.target, pair.landmarks, oriented);
  const int faces = pair.source.num_faces();
  const int flipped_plain = CheckOrientation(pair.source, pair.target, a.forward).num_flipped;
  const int flipped_oriented = CheckOrientation(pair.source, pair.target, b.forward).num_flipped;
  const double error_plain = MeanError(pair, a.forward);
  const double error_oriented = MeanError(pair, b.forward);
  std::printf("flipped of %d: unaided %d, oriented %d; mean error %.4f -> %.4f\n", faces,
              flipped_plain, flipped_oriented, error_plain, error_oriented);
  // The set-up: without the term a large part of the map is mirrored (front onto back).
  EXPECT_GT(flipped_plain, faces / 5);
  // With it, almost nothing is, and the map is close to the truth.
  EXPECT_LT(flipped_oriented, faces / 50);
  EXPECT_LT(error_oriented, 0.5 * error_plain);
  const int flipped_back = CheckOrientation(pair.target, pair.source, b.backward).num_flipped;
  EXPECT_LT(flipped_back, pair.target.num_faces() / 50);
}

TEST(OrientationPreservingFit, ZeroWeightIsTheUnchangedFitAndBadWeightsAreRefused) {
  const testing::MatchingPair pair = testing::MakeEllipsoidPair(2, 3);
  SpectralInitOptions o;
  o.num_eigs_fmap = 12;
  o.zoomout_start = 10;
  o.zoomout_end = 20;
  const InitialMaps plain = SpectralInitialMaps(pair.source, pair.target, pair.landmarks, o);
  o.fmap.orientation_weight = 0.0;  // explicitly zero: the same arithmetic
  const InitialMaps zero = SpectralInitialMaps(pair.source, pair.target, pair.landmarks, o);
  for (int v = 0; v < pair.source.num_vertices(); ++v) {
    ASSERT_EQ(plain.forward[v].face, zero.forward[v].face);
    ASSERT_EQ(plain.forward[v].bary, zero.forward[v].bary);
  }
  for (const double bad :
       {-1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    o.fmap.orientation_weight = bad;
    EXPECT_THROW(SpectralInitialMaps(pair.source, pair.target, pair.landmarks, o), InputError);
  }
  // The fit refuses a positive weight when the inputs carry no orientation operators.
  const SpectralShape S = PrepareSpectralShape(pair.source, SpectralInitOptions{});
  const Eigen::MatrixXd D = TestFunctions(S.V);
  FunctionalMapInputs in = PrepareFunctionalMapInputs(S.spectrum, D, 10);
  FunctionalMapOptions fo;
  fo.orientation_weight = 1.0;
  EXPECT_THROW(FitFunctionalMap(in, in, fo), InputError);
  EXPECT_THROW(AddOrientationOperators(S.V, S.F, D.leftCols(1), &in), InputError);
  AddOrientationOperators(S.V, S.F, D, &in);
  // Identical inputs: the identity commutes with everything, so it stays the minimiser.
  const Eigen::MatrixXd C = FitFunctionalMap(in, in, fo);
  EXPECT_LT((C - Eigen::MatrixXd::Identity(10, 10)).norm(), 0.05);
}

}  // namespace
}  // namespace libmatch
