// Per-triangle distortion of a map (paper §6.1). Source triangle t has rest vertices X (the
// source mesh) and mapped vertices Y = P·X̃ (its vertices' images on the target). With the 2×2
// first fundamental forms ĝ (rest) and g (mapped) in any frame of the triangle, G = ĝ⁻¹g has
// eigenvalues σ₁², σ₂², the squared singular values of the affine map between the two triangles.
#pragma once

#include <Eigen/Core>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

// Conformal (MIPS, Hormann–Greiner 2000) distortion σ₁/σ₂ + σ₂/σ₁ − 2 = tr G / √det G − 2 per face
// (#F). X, Y: #V×3 rest and mapped positions; F: #F×3. 0 exactly for a similarity; +∞ when the
// mapped triangle is degenerate (area below `degenerate_ratio` × rest area) or the rest one is.
Eigen::VectorXd ConformalDistortion(const Vertices& X, const Vertices& Y, const Faces& F,
                                    double degenerate_ratio = 1e-12);

// Area distortion |log(a_t / â_t)| per face (#F), both meshes at unit total area: â_t is the rest
// area divided by source_total_area, a_t the mapped area divided by target_total_area.
// +∞ for a degenerate mapped triangle.
Eigen::VectorXd AreaDistortion(const Vertices& X, const Vertices& Y, const Faces& F,
                               double source_total_area, double target_total_area,
                               double degenerate_ratio = 1e-12);

struct OrientationCheck {
  Eigen::VectorXi flipped;        // #F source faces: 1 when the mapped triangle is inverted
  Eigen::VectorXi degenerate;     // #F source faces: 1 when it is too small to have an orientation
  Eigen::VectorXi flipped_large;  // #F source faces: 1 when flipped and large (a fold; below)
  int num_flipped = 0;
  int num_degenerate = 0;     // mapped triangles too small to have an orientation
  int num_flipped_large = 0;  // the flipped ones that are large: folds, not flipped slivers
};

// Which flipped triangles count as large. Normalised as AreaDistortion: â_t = rest area / source
// total area, a_t = mapped area / target total area (common_scale: both divided by the target's
// total area). A flipped triangle is large when a_t ≥ large_fraction · â_t, i.e. its area ratio
// a_t/â_t (the quantity whose |log| is the area distortion) is at least large_fraction. The
// default 1 % tells a folded part from the flipped slivers of HOT's initial maps (BENCHMARKS.md,
// "Non-isometric pairs": 7–12 % of their mapped triangles are below 1 % of their rest area, and
// their orientation is noise).
struct OrientationOptions {
  double degenerate_ratio = 1e-12;  // mapped/rest area (raw, not normalised) below: degenerate
  double large_fraction = 0.01;     // finite, ≥ 0 (0: every flipped triangle is large)
  bool common_scale = false;        // partial matching (EvaluationOptions::partial)
};

// The unit normal of the target where each source triangle is mapped (#F(source)×3): the normal
// of a target face containing all three mapped corners if one exists, otherwise the normalised sum
// over the three corners of the target's (area-weighted, linearly interpolated) vertex normals.
// The reference of CheckOrientation and of the fold penalty (energy/fold_penalty.h); one triangle
// at a time: MappedTriangleOrientation::ReferenceNormal (mapped_orientation.h).
Eigen::MatrixX3d MappedTriangleNormals(const TriangleMesh& source, const TriangleMesh& target,
                                       const SurfaceMap& P);

// A mapped triangle (P's images of the three corners of source face t) is flipped when its normal
// points against the target surface there (MappedTriangleNormals). Degenerate mapped triangles
// (area below degenerate_ratio × the rest area) count as degenerate, not flipped. The large flips
// are those of OrientationOptions' default (1 %, each mesh at unit area). One triangle at a time:
// MappedTriangleOrientation::Of (mapped_orientation.h).
OrientationCheck CheckOrientation(const TriangleMesh& source, const TriangleMesh& target,
                                  const SurfaceMap& P, double degenerate_ratio = 1e-12);

// The same with the large-flip threshold and normalisation given. Throws InputError when
// options.large_fraction is negative or not finite.
OrientationCheck CheckOrientation(const TriangleMesh& source, const TriangleMesh& target,
                                  const SurfaceMap& P, const OrientationOptions& options);

}  // namespace libmatch
