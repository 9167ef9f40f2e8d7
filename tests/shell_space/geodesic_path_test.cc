#include "libmatch/shell_space/geodesic_path.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "libmatch/energy/bending.h"
#include "libmatch/util/error.h"
#include "shell_test_meshes.h"

namespace libmatch {
namespace {

using testing::BendAroundY;
using testing::MakeSymmetricStrip;
using testing::MirrorVertex;

constexpr int kHalfNx = 6, kNy = 2;

Vertices Rigid(const Vertices& V, const Eigen::Matrix3d& R, const Eigen::RowVector3d& t) {
  Vertices out = V * R.transpose();
  out.rowwise() += t;
  return out;
}

// Largest relative change of an edge length from `rest` to `deformed`.
double MaxEdgeStrain(const TriangleMesh& rest, const Vertices& deformed) {
  double worst = 0.0;
  for (int e = 0; e < rest.num_edges(); ++e) {
    const int a = rest.edges()(e, 0), b = rest.edges()(e, 1);
    const double l = (rest.V().row(a) - rest.V().row(b)).norm();
    worst = std::max(worst, std::abs((deformed.row(a) - deformed.row(b)).norm() - l) / l);
  }
  return worst;
}

// Signed dihedral angles of the hinges crossing the strip's length (edges parallel to y).
std::vector<double> CrossAngles(const TriangleMesh& mesh, const Vertices& X) {
  std::vector<double> angles;
  for (const Hinge& h : mesh.hinges()) {
    if (std::abs(mesh.V()(h.v0, 0) - mesh.V()(h.v1, 0)) > 1e-12) continue;
    const Eigen::Vector3d x0 = X.row(h.v0), x1 = X.row(h.v1), o0 = X.row(h.opp0),
                          o1 = X.row(h.opp1);
    angles.push_back(BendingRest(x0, x1, o0, o1).angle);
  }
  return angles;
}

ShellPathOptions TestOptions(int frames) {
  ShellPathOptions options;
  options.interior_frames = frames;
  options.elastic.alpha = 20.0;
  options.elastic.eta = 0.1;
  options.max_iterations = 200;
  return options;
}

TEST(ShellGeodesic, EndpointsUnchangedAndEnergyBelowTheLinearBlend) {
  const TriangleMesh strip = MakeSymmetricStrip(kHalfNx, kNy, 0.4);
  const Vertices B =
      Rigid(BendAroundY(strip.V(), 1.5),
            Eigen::AngleAxisd(0.6, Eigen::Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix(),
            Eigen::RowVector3d(0.2, -0.1, 0.3));
  const ShellPath path = ComputeShellGeodesic(strip, B, TestOptions(4));
  ASSERT_EQ(path.frames.size(), 6u);
  EXPECT_EQ(path.frames.front(), strip.V());  // bit for bit
  EXPECT_EQ(path.frames.back(), B);
  EXPECT_GT(path.iterations, 0);
  EXPECT_GT(path.energy, 0.0);
  EXPECT_LT(path.energy, 0.5 * path.linear_blend_energy);
  // Without unit-area scaling the reported energies are those of the input path.
  ShellPathOptions as_given = TestOptions(4);
  as_given.unit_area = false;
  const ShellPath unscaled = ComputeShellGeodesic(strip, B, as_given);
  EXPECT_NEAR(unscaled.linear_blend_energy,
              ShellPathEnergy(strip, LinearBlendPath(strip.V(), B, 4), as_given.elastic),
              1e-12 * unscaled.linear_blend_energy);
  EXPECT_NEAR(unscaled.energy, ShellPathEnergy(strip, unscaled.frames, as_given.elastic),
              1e-12 * unscaled.energy);
  EXPECT_LT(unscaled.energy, 0.5 * unscaled.linear_blend_energy);
}

TEST(ShellGeodesic, IdentityPairGivesIdentityFrames) {
  const TriangleMesh strip = MakeSymmetricStrip(kHalfNx, kNy, 0.4);
  const Vertices A = BendAroundY(strip.V(), 0.8);  // a curved rest shell
  const TriangleMesh rest = strip.WithVertices(A);
  const ShellPath path = ComputeShellGeodesic(rest, A, TestOptions(3));
  ASSERT_EQ(path.frames.size(), 5u);
  for (const Vertices& frame : path.frames) EXPECT_LT((frame - A).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(path.energy, 1e-12);
}

// A rigid motion on top of an isometric bend: the geodesic bends isometrically (the rigid part
// costs nothing), so the midpoint keeps every edge length, is half as bent, and keeps the mirror
// symmetry x ↦ −x of both ends (the rigid motion, about the x axis, commutes with it). The linear
// blend shrinks edges instead.
TEST(ShellGeodesic, RigidMotionPlusIsometricBendHasASymmetricHalfwayMidpoint) {
  const TriangleMesh strip = MakeSymmetricStrip(kHalfNx, kNy, 0.4);
  const double curvature = 1.2;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Vertices B = Rigid(BendAroundY(strip.V(), curvature), R, Eigen::RowVector3d(0, 0.3, -0.2));
  ShellPathOptions options = TestOptions(3);
  options.elastic.bending = BendingModel::kDiscreteShells;
  const ShellPath path = ComputeShellGeodesic(strip, B, options);
  const Vertices& mid = path.frames[2];

  const std::vector<Vertices> blend = LinearBlendPath(strip.V(), B, 3);
  EXPECT_GT(MaxEdgeStrain(strip, blend[2]), 0.1);
  EXPECT_LT(MaxEdgeStrain(strip, mid), 0.01);

  double asymmetry = 0.0;
  for (int v = 0; v < mid.rows(); ++v) {
    const Eigen::RowVector3d mirrored(-mid(v, 0), mid(v, 1), mid(v, 2));
    asymmetry = std::max(asymmetry, (mirrored - mid.row(MirrorVertex(v, kHalfNx))).norm());
  }
  EXPECT_LT(asymmetry, 1e-6);

  const std::vector<double> end = CrossAngles(strip, B), half = CrossAngles(strip, mid);
  ASSERT_EQ(end.size(), half.size());
  ASSERT_FALSE(end.empty());
  for (size_t h = 0; h < end.size(); ++h)
    EXPECT_NEAR(half[h], 0.5 * end[h], 0.05 * std::abs(end[h])) << h;
}

TEST(ShellGeodesic, BadInputIsAnInputError) {
  const TriangleMesh strip = MakeSymmetricStrip(2, 1, 0.4);
  EXPECT_THROW(ComputeShellGeodesic(strip, Vertices(strip.V().topRows(3)), TestOptions(2)),
               InputError);
  ShellPathOptions none = TestOptions(0);
  EXPECT_THROW(ComputeShellGeodesic(strip, strip.V(), none), InputError);
  Vertices nan = strip.V();
  nan(0, 0) = std::nan("");
  EXPECT_THROW(ComputeShellGeodesic(strip, nan, TestOptions(2)), InputError);
}

}  // namespace
}  // namespace libmatch
