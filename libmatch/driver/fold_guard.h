// Fold guard — beyond the paper. The membrane energy has a barrier at det G → 0 but cannot see
// orientation (energy/fold_penalty.h), so a discrete deformation step can carry a triangle through
// degeneracy into a folded state of finite energy, which no continuous descent path could reach.
// The guard pulls such a step back locally: with s_f = ⟨(y1 − y0) × (y2 − y0), ñ_f⟩ the signed
// (doubled) area of triangle f along its reference normal ñ_f (the fold penalty's), every triangle
// with s_f > 0 before the step must keep s_f > keep_fraction · s_f(before) after it. The vertices
// of the triangles that do not get y = y_before + t·(y_after − y_before), t halved per round
// (t = 0 after max_halvings: fully reverted) until none fails; shrinking one vertex's step can fold
// a neighbour, hence the rounds. A triangle with all corners reverted has its old s_f, so the
// rounds end. Triangles folded before the step are left to the fold penalty.
#pragma once

#include <Eigen/Core>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct FoldGuardOptions {
  // 0: only sign changes count; in (0, 1): a step may shrink a protected triangle's signed area
  // by at most this factor (guards against collapse too).
  double keep_fraction = 0.0;
  int max_halvings = 10;  // t = 2⁻ᵏ for k ≤ max_halvings, then 0
};

struct FoldGuardReport {
  int vertices_held_back = 0;  // vertices whose step was shortened (t < 1)
  int vertices_reverted = 0;   // of those, t = 0
  int rounds = 0;              // rounds that found a failing triangle
};

// F: #F×3 faces; normals: #F×3 reference normals (any length; only the sign of s_f matters);
// before: #V×3 positions before the step; after: #V×3 positions after it, shortened in place.
// With no failing triangle *after is left bit-for-bit unchanged.
FoldGuardReport GuardFolds(const Faces& F, const Eigen::MatrixX3d& normals, const Vertices& before,
                           Vertices* after, const FoldGuardOptions& options = {});

// The reference normals of the fold penalty and the guard for a deformation of `rest` towards
// `other` under `map` (rest → other): MappedTriangleNormals (eval/distortion.h), all turned over
// when the map reverses orientation as a whole (most mapped triangles flipped: a mirrored map is
// not folded, its folds are the triangles facing the other way than the majority).
Eigen::MatrixX3d FoldReferenceNormals(const TriangleMesh& rest, const TriangleMesh& other,
                                      const SurfaceMap& map);

}  // namespace libmatch
