// Discrete mean curvature per vertex and the mean-curvature mismatch of a map (paper Table 1).
//
// Discretisation (documented because the paper's [KSNS07] estimator is a different one): the
// cotangent mean-curvature normal of Meyer, Desbrun, Schröder, Barr (2003),
//   K_i = 1/(2 A_i) Σ_j (cot α_ij + cot β_ij) (x_i − x_j),  A_i = mixed Voronoi area,
// and H_i = ½ ⟨K_i, n_i⟩ with n_i the area-weighted vertex normal, so H is the average of the two
// principal curvatures, positive where the surface bends away from its outward normal (a sphere of
// radius r has H = 1/r for counter-clockwise faces). On a boundary vertex the formula does not
// estimate curvature; it takes the mean of its interior neighbours' values (0 if it has none).
#pragma once

#include <Eigen/Core>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

// Mean curvature per vertex (#V), in 1/length units of the mesh.
Eigen::VectorXd MeanCurvature(const TriangleMesh& mesh);

// Unit area-weighted vertex normals (#V×3) of positions V with faces F (0 rows for isolated
// vertices).
Eigen::MatrixX3d VertexNormals(const Vertices& V, const Faces& F);

// ‖P H̃ − H‖_X = sqrt(Σ_i m_i ((P H̃)_i − H_i)²) with H, H̃ the mean curvatures of source and
// target and m the source's lumped mass, evaluated with both meshes scaled to unit total area
// (so the value is dimensionless and comparable across pairs). P: #V rows on the target.
// common_scale (partial matching, where the source is a part of the target): both meshes keep
// their relative size and are scaled together by the target's area.
double MeanCurvatureError(const TriangleMesh& source, const TriangleMesh& target,
                          const SurfaceMap& P, bool common_scale = false);

}  // namespace libmatch
