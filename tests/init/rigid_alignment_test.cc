#include "libmatch/init/rigid_alignment.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "init_test_meshes.h"
#include "libmatch/init/nearest_init.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

// A blob without symmetries: unit-sphere directions pushed out by three bumps.
Vertices Blob(const Vertices& directions) {
  const Eigen::RowVector3d centres[] = {
      {0.9, 0.3, 0.1}, {-0.2, 0.8, 0.5}, {0.1, -0.4, -0.9}, {-0.7, -0.6, 0.3}};
  const double heights[] = {0.6, 0.3, 0.45, 0.2};
  Vertices out(directions.rows(), 3);
  for (Eigen::Index i = 0; i < directions.rows(); ++i) {
    const Eigen::RowVector3d d = directions.row(i);
    double r = 1.0;
    for (int c = 0; c < 4; ++c)
      r += heights[c] * std::exp(-(d - centres[c].normalized()).squaredNorm() / 0.15);
    out.row(i) = r * Eigen::RowVector3d(1.3 * d.x(), d.y(), 0.8 * d.z());
  }
  return out;
}

double AngleBetween(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return Eigen::AngleAxisd(A * B.transpose()).angle();
}

TEST(RigidAlignment, KabschRecoversAKnownMotionExactly) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixX3d P(20, 3);
  for (int i = 0; i < P.size(); ++i) P.data()[i] = n(rng);
  const Eigen::Matrix3d R = testing::TestRotation();
  const Eigen::RowVector3d t(1.0, -2.0, 0.5);
  const Eigen::MatrixX3d Q = (P * R.transpose()).rowwise() + t;
  const RigidTransform T = FitRigidTransform(P, Q, Eigen::VectorXd::Ones(20));
  EXPECT_LT((T.R - R).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((T.t - t).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(T.rms_error, 1e-12);
  EXPECT_FALSE(T.reflection);
  EXPECT_LT((T.Inverse().Apply(Vertices(Q)) - P).cwiseAbs().maxCoeff(), 1e-12);

  // Mirrored data: recovered only when reflections are allowed; otherwise the best rotation.
  const Eigen::MatrixX3d mirrored = Q * Eigen::Vector3d(1, 1, -1).asDiagonal();
  const RigidTransform with = FitRigidTransform(P, mirrored, Eigen::VectorXd::Ones(20), true);
  EXPECT_TRUE(with.reflection);
  EXPECT_LT(with.rms_error, 1e-12);
  const RigidTransform without = FitRigidTransform(P, mirrored, Eigen::VectorXd::Ones(20), false);
  EXPECT_FALSE(without.reflection);
  EXPECT_NEAR(without.R.determinant(), 1.0, 1e-12);
  EXPECT_GT(without.rms_error, 0.1);
}

TEST(RigidAlignment, LandmarkAlignmentNeedsThreeNonCollinearPairs) {
  const TriangleMesh grid = MakeGrid(4, 4);
  LandmarkPairs two{{{0, 0}, {1, 1}}};
  EXPECT_THROW(AlignByLandmarks(grid.V(), grid.V(), two), InputError);
  LandmarkPairs collinear{{{0, 0}, {1, 1}, {2, 2}}};  // first row of the grid
  EXPECT_THROW(AlignByLandmarks(grid.V(), grid.V(), collinear), InputError);
  LandmarkPairs good{{{0, 0}, {4, 4}, {24, 24}}};
  const RigidTransform T = AlignByLandmarks(grid.V(), grid.V(), good);
  EXPECT_LT((T.R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

struct BlobPair {
  TriangleMesh source, target;
  Eigen::Matrix3d R;
  Eigen::RowVector3d t;
};

// Source: blob on a rotated icosphere(3); target: the same blob on icosphere(4), moved by R, t.
BlobPair MakeBlobPair(bool mirror_source) {
  const Eigen::Matrix3d spin =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  const TriangleMesh s = MakeIcosphere(3), t = MakeIcosphere(4);
  BlobPair pair;
  pair.R = testing::TestRotation();
  pair.t = Eigen::RowVector3d(0.3, 0.2, -0.4);
  Vertices Vs = Blob(s.V() * spin.transpose());
  Faces Fs = s.F();
  if (mirror_source) {
    Vs.col(1) *= -1.0;
    Fs.col(1).swap(Fs.col(2));  // keep the faces outward
  }
  pair.source = TriangleMesh(Vs, Fs);
  pair.target = TriangleMesh((Blob(t.V()) * pair.R.transpose()).rowwise() + pair.t, t.F());
  return pair;
}

TEST(RigidAlignment, IcpRecoversTheMotionBetweenRemeshedCopies) {
  const BlobPair pair = MakeBlobPair(false);
  IcpReport report;
  const RigidTransform T = AlignIcp(pair.source, pair.target, {}, &report);
  EXPECT_FALSE(T.reflection);
  EXPECT_FALSE(report.mirror_suspected);
  EXPECT_LT(AngleBetween(T.R, pair.R), 0.02);  // radians; limited by the vertex-to-vertex matching
  EXPECT_LT((T.t - pair.t).norm(), 0.02);
  EXPECT_LT(report.best_proper_rms, 0.5 * report.best_improper_rms);
}

TEST(RigidAlignment, IcpDetectsAMirroredSource) {
  const BlobPair pair = MakeBlobPair(true);
  IcpReport report;
  const RigidTransform proper = AlignIcp(pair.source, pair.target, {}, &report);
  EXPECT_FALSE(proper.reflection);
  EXPECT_TRUE(report.mirror_suspected);
  IcpOptions allow;
  allow.allow_reflection = true;
  const RigidTransform mirrored = AlignIcp(pair.source, pair.target, allow);
  EXPECT_TRUE(mirrored.reflection);
  EXPECT_LT(mirrored.rms_error, 0.5 * proper.rms_error);
  // The recovered map is the motion composed with the mirror y ↦ −y.
  EXPECT_LT(AngleBetween(mirrored.R * Eigen::Vector3d(1, -1, 1).asDiagonal(), pair.R), 0.02);
}

TEST(NearestInit, SelfMapOfARigidlyMovedRemeshedCopyIsAccurate) {
  const BlobPair pair = MakeBlobPair(false);
  NearestInitOptions icp_only;
  icp_only.icp.surface_iterations = 15;
  const NearestInitResult result = NearestInitialMaps(pair.source, pair.target, {}, icp_only);
  // Ground truth: the source point moved by the known motion, then onto the target surface.
  const Vertices truth = (pair.source.V() * pair.R.transpose()).rowwise() + pair.t;
  double err = 0.0;
  for (int i = 0; i < result.maps.forward.size(); ++i)
    err +=
        (result.maps.forward[i].Evaluate(pair.target.V(), pair.target.F()) - truth.row(i)).norm();
  err /= result.maps.forward.size() * std::sqrt(pair.target.total_area());
  std::printf("nearest (ICP) self-map error %.4f\n", err);
  EXPECT_LT(err, 0.01);
  result.maps.backward.Check(pair.source.num_faces());
  // Landmarks then ICP gives the same alignment.
  LandmarkPairs lm;
  for (int s : {0, 100, 300, 500}) {
    int t = 0;
    (pair.target.V().rowwise() - truth.row(s)).rowwise().squaredNorm().minCoeff(&t);
    lm.pairs.emplace_back(s, t);
  }
  NearestInitOptions o;
  o.alignment = RigidAlignmentMethod::kLandmarksThenIcp;
  o.icp.surface_iterations = 15;  // the default 5 stops at ~0.02 rad; converge further here
  const NearestInitResult with_landmarks = NearestInitialMaps(pair.source, pair.target, lm, o);
  // Unit-area normalisation changes translations, not rotations: both must find pair.R.
  const double angle_icp = AngleBetween(result.alignment.R, pair.R);
  const double angle_lm = AngleBetween(with_landmarks.alignment.R, pair.R);
  std::printf("rotation error: ICP %.4f rad, landmarks+ICP %.4f rad\n", angle_icp, angle_lm);
  EXPECT_LT(angle_icp,
            0.02);  // measured 0.008 (ICP converges linearly; the map error is what matters)
  EXPECT_LT(angle_lm, 0.02);  // measured 0.012
}

}  // namespace
}  // namespace libmatch
