// The per-vertex values of the curvature feature channel (MatcherOptions::curvature_feature_*,
// beyond the paper): the signed mean curvature, clamped and smoothed so that the channel matches
// features rather than estimator noise.
#pragma once

#include <Eigen/Core>

#include "libmatch/eval/curvature.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

// #V values: MeanCurvature(mesh, estimator) clamped to ± the `quantile` (in (0, 1]; 1: no clamp)
// of |H|, then `smoothing` (≥ 0) rounds of averaging each vertex with its 1-ring neighbours.
// H is in 1/length units of the mesh: the matcher passes meshes scaled to unit area.
Eigen::VectorXd CurvatureFeature(const TriangleMesh& mesh, CurvatureEstimator estimator,
                                 double quantile, int smoothing);

// #F×3: per face t the gradient of the linear interpolant of the per-vertex `values` (#V) on t,
// Σ_k v_k (n × e_k) / (2A) with e_k the edge opposite corner k (counter-clockwise), n the unit
// normal and A the area, written Σ_{k=1,2} (v_k − v_0)(n × e_k) / (2A) so that it is exactly zero
// where the values are equal; a tangent vector of t. Zero on degenerate faces.
Eigen::MatrixX3d FeatureGradients(const TriangleMesh& mesh, const Eigen::VectorXd& values);

}  // namespace libmatch
