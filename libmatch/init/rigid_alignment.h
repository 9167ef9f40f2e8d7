// Rigid alignment of a source mesh to a target mesh: Kabsch on landmark positions, and ICP
// started from the principal axes, with detection of a mirror image (a reflection that fits far
// better than any rotation). Used before the nearest-point initial map.
#pragma once

#include <Eigen/Core>

#include "libmatch/init/landmarks.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

// x ↦ x·Rᵀ + t on row vectors.
struct RigidTransform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::RowVector3d t = Eigen::RowVector3d::Zero();
  bool reflection = false;  // det R = −1 (only when reflections were allowed)
  double rms_error = 0.0;   // weighted RMS residual of the fit that produced it

  Vertices Apply(const Vertices& V) const;  // #V×3 → #V×3
  RigidTransform Inverse() const;
};

// The R, t minimising Σ_i w_i |R p_i + t − q_i|² (weighted Kabsch/Procrustes). P, Q #n×3 matched
// rows, w #n non-negative with positive sum. With allow_reflection false, det R = +1 always.
RigidTransform FitRigidTransform(const Eigen::MatrixX3d& P, const Eigen::MatrixX3d& Q,
                                 const Eigen::VectorXd& w, bool allow_reflection = false);

// Kabsch on the landmark positions (source_V row s ↦ target_V row t for each pair). Needs ≥ 3
// pairs not on one line; throws InputError otherwise.
RigidTransform AlignByLandmarks(const Vertices& source_V, const Vertices& target_V,
                                const LandmarkPairs& landmarks, bool allow_reflection = false);

struct IcpOptions {
  int max_iterations = 60;     // vertex-to-nearest-vertex iterations per start
  int surface_iterations = 5;  // then vertex-to-closest-surface-point iterations for the winners
  int max_start_points =
      1000;  // the 8 starts use at most this many source vertices (even subsample)
  double relative_tolerance = 1e-7;  // stop when the RMS error changes by less than this fraction
  bool allow_reflection = false;     // may the result mirror the source?
  // A proper fit whose error exceeds mirror_ratio × the best mirrored fit's error marks the
  // result as "mirrored input suspected" (see IcpReport).
  double mirror_ratio = 2.0;
};

struct IcpReport {
  double best_proper_rms = 0.0;    // best fit among rotations
  double best_improper_rms = 0.0;  // best fit among reflections
  bool mirror_suspected = false;   // reflections fit clearly better: the input may be mirrored
  int iterations = 0;              // total over all starts
};

// Point-to-point ICP (source vertices to nearest target vertices, weighted by source vertex mass)
// from the 8 sign choices of the principal-axes frame: the 4 rotations and, for detection, the 4
// reflections; the best rotation and the best reflection are then refined against the target
// surface (closest points, not vertices). Returns the best allowed fit. Both meshes in comparable
// units (e.g. unit area).
RigidTransform AlignIcp(const TriangleMesh& source, const TriangleMesh& target,
                        const IcpOptions& options = {}, IcpReport* report = nullptr);

// ICP from a given start only (e.g. a landmark alignment), keeping its handedness.
RigidTransform RefineIcp(const TriangleMesh& source, const TriangleMesh& target,
                         const RigidTransform& start, const IcpOptions& options = {});

}  // namespace libmatch
