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

}  // namespace libmatch
