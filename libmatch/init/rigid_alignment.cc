#include "libmatch/init/rigid_alignment.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <string>

#include "libmatch/init/nearest_rows.h"
#include "libmatch/projection/projector.h"
#include "libmatch/util/error.h"

namespace libmatch {

Vertices RigidTransform::Apply(const Vertices& V) const {
  return ((V * R.transpose()).rowwise() + t).eval();
}

RigidTransform RigidTransform::Inverse() const {
  RigidTransform inv = *this;
  inv.R = R.transpose();
  inv.t = -t * R;  // x = (y − t)·R
  return inv;
}

RigidTransform FitRigidTransform(const Eigen::MatrixX3d& P, const Eigen::MatrixX3d& Q,
                                 const Eigen::VectorXd& w, bool allow_reflection) {
  if (P.rows() != Q.rows() || P.rows() != w.size())
    throw InputError("rigid fit: point sets and weights differ in size");
  const double total = w.sum();
  if (!(total > 0.0) || w.minCoeff() < 0.0)
    throw InputError("rigid fit: weights must be non-negative with a positive sum");
  const Eigen::RowVector3d cp = (w.transpose() * P) / total, cq = (w.transpose() * Q) / total;
  const Eigen::MatrixX3d P0 = P.rowwise() - cp, Q0 = Q.rowwise() - cq;
  const Eigen::Matrix3d H = P0.transpose() * w.asDiagonal() * Q0;  // Σ w p qᵀ
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  const double det = (svd.matrixV() * svd.matrixU().transpose()).determinant();
  if (!allow_reflection && det < 0.0) D(2, 2) = -1.0;  // nearest rotation: flip the weakest axis
  RigidTransform T;
  T.R = svd.matrixV() * D * svd.matrixU().transpose();
  T.t = cq - cp * T.R.transpose();
  T.reflection = T.R.determinant() < 0.0;
  const Eigen::MatrixX3d residual = (P * T.R.transpose()).rowwise() + T.t - Q;
  T.rms_error = std::sqrt(residual.rowwise().squaredNorm().dot(w) / total);
  return T;
}

RigidTransform AlignByLandmarks(const Vertices& source_V, const Vertices& target_V,
                                const LandmarkPairs& landmarks, bool allow_reflection) {
  CheckLandmarks(landmarks, static_cast<int>(source_V.rows()), static_cast<int>(target_V.rows()));
  if (landmarks.size() < 3)
    throw InputError("landmark alignment: need at least 3 landmark pairs, got " +
                     std::to_string(landmarks.size()));
  Eigen::MatrixX3d P(landmarks.size(), 3), Q(landmarks.size(), 3);
  for (int k = 0; k < landmarks.size(); ++k) {
    P.row(k) = source_V.row(landmarks.pairs[k].first);
    Q.row(k) = target_V.row(landmarks.pairs[k].second);
  }
  // Collinear landmarks leave the rotation about their line free.
  const Eigen::MatrixX3d P0 = P.rowwise() - P.colwise().mean();
  const Eigen::JacobiSVD<Eigen::MatrixX3d> spread(P0);
  const Eigen::Vector3d sv = spread.singularValues();
  if (!(sv(1) > 1e-9 * std::max(sv(0), 1e-300)))
    throw InputError("landmark alignment: the source landmarks are (nearly) collinear");
  return FitRigidTransform(P, Q, Eigen::VectorXd::Ones(landmarks.size()), allow_reflection);
}

namespace {

// ICP iterations from `start`, keeping its handedness. Adds the iteration count to *iterations.
// Matches go to the nearest target vertex, or with `surface` to the closest target surface point
// (exact, slower; removes the sampling floor from the residual).
RigidTransform Icp(const Vertices& source_V, const Eigen::VectorXd& weights,
                   const NearestRows& target_tree, const TriangleMesh* surface,
                   const RigidTransform& start, const IcpOptions& options, int max_iterations,
                   int* iterations) {
  RigidTransform T = start;
  const bool improper = start.R.determinant() < 0.0;
  const Eigen::MatrixXd& target = target_tree.points();
  double previous = std::numeric_limits<double>::infinity();
  for (int it = 0; it < max_iterations; ++it) {
    ++*iterations;
    const Vertices moved = T.Apply(source_V);
    Eigen::MatrixX3d matched(moved.rows(), 3);
    if (surface != nullptr) {
      matched = ProjectOnce(moved, surface->V(), surface->F()).Apply(surface->V(), surface->F());
    } else {
      const Eigen::VectorXi nearest = target_tree.Query(Eigen::MatrixXd(moved));
      for (Eigen::Index i = 0; i < moved.rows(); ++i) matched.row(i) = target.row(nearest(i));
    }
    // Fit the source (not the moved copy) to the matches: R, t are then absolute.
    RigidTransform next = FitRigidTransform(source_V, matched, weights, improper);
    if (improper && !next.reflection) {
      // Kabsch with reflections allowed returned a rotation: force the improper optimum.
      next = FitRigidTransform(source_V * Eigen::Vector3d(-1, 1, 1).asDiagonal(), matched, weights,
                               false);
      next.R = next.R * Eigen::Vector3d(-1, 1, 1).asDiagonal();
      next.reflection = true;
    }
    T = next;
    if (std::abs(previous - T.rms_error) <=
        options.relative_tolerance * std::max(T.rms_error, 1e-300))
      break;
    previous = T.rms_error;
  }
  return T;
}

void CheckMesh(const TriangleMesh& mesh, const char* which) {
  if (mesh.num_vertices() < 3 || mesh.total_area() <= 0.0)
    throw InputError(std::string("ICP: the ") + which + " mesh has no area");
}

}  // namespace

RigidTransform RefineIcp(const TriangleMesh& source, const TriangleMesh& target,
                         const RigidTransform& start, const IcpOptions& options) {
  CheckMesh(source, "source");
  CheckMesh(target, "target");
  const NearestRows tree(Eigen::MatrixXd(target.V()));
  int iterations = 0;
  const RigidTransform coarse = Icp(source.V(), source.vertex_mass(), tree, nullptr, start, options,
                                    options.max_iterations, &iterations);
  return Icp(source.V(), source.vertex_mass(), tree, &target, coarse, options,
             options.surface_iterations, &iterations);
}

RigidTransform AlignIcp(const TriangleMesh& source, const TriangleMesh& target,
                        const IcpOptions& options, IcpReport* report) {
  CheckMesh(source, "source");
  CheckMesh(target, "target");
  // Principal axes of the mass-weighted vertex distributions.
  auto frame = [](const TriangleMesh& mesh, Eigen::RowVector3d* centre) {
    const Eigen::VectorXd& m = mesh.vertex_mass();
    *centre = (m.transpose() * mesh.V()) / m.sum();
    const Eigen::MatrixX3d X = mesh.V().rowwise() - *centre;
    const Eigen::Matrix3d cov = X.transpose() * m.asDiagonal() * X;
    return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors();  // ascending
  };
  Eigen::RowVector3d cs, ct;
  const Eigen::Matrix3d Es = frame(source, &cs), Et = frame(target, &ct);
  const NearestRows tree(Eigen::MatrixXd(target.V()));
  // The eight starts run on an even subsample of the source (every stride-th vertex).
  const int stride = std::max(1, (source.num_vertices() + options.max_start_points - 1) /
                                     std::max(1, options.max_start_points));
  const int m = (source.num_vertices() + stride - 1) / stride;
  Vertices sample(m, 3);
  Eigen::VectorXd sample_mass(m);
  for (int i = 0; i < m; ++i) {
    sample.row(i) = source.V().row(i * stride);
    sample_mass(i) = source.vertex_mass()(i * stride);
  }
  IcpReport local;
  local.best_proper_rms = local.best_improper_rms = std::numeric_limits<double>::infinity();
  RigidTransform best_proper, best_improper;
  for (int signs = 0; signs < 8; ++signs) {
    const Eigen::Vector3d s((signs & 1) ? -1 : 1, (signs & 2) ? -1 : 1, (signs & 4) ? -1 : 1);
    RigidTransform start;
    start.R = Et * s.asDiagonal() * Es.transpose();
    start.t = ct - cs * start.R.transpose();
    const RigidTransform fit = Icp(sample, sample_mass, tree, nullptr, start, options,
                                   options.max_iterations, &local.iterations);
    if (fit.reflection) {
      if (fit.rms_error < local.best_improper_rms)
        local.best_improper_rms = fit.rms_error, best_improper = fit;
    } else if (fit.rms_error < local.best_proper_rms) {
      local.best_proper_rms = fit.rms_error, best_proper = fit;
    }
  }
  // The two winners, refined against the surface so their errors compare shapes, not samplings.
  best_proper = Icp(source.V(), source.vertex_mass(), tree, &target, best_proper, options,
                    options.surface_iterations, &local.iterations);
  best_improper = Icp(source.V(), source.vertex_mass(), tree, &target, best_improper, options,
                      options.surface_iterations, &local.iterations);
  local.best_proper_rms = best_proper.rms_error;
  local.best_improper_rms = best_improper.rms_error;
  local.mirror_suspected = local.best_proper_rms > options.mirror_ratio * local.best_improper_rms;
  if (report) *report = local;
  if (options.allow_reflection && local.best_improper_rms < local.best_proper_rms)
    return best_improper;
  return best_proper;
}

}  // namespace libmatch
