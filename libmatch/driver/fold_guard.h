// Fold guard — beyond the paper. The membrane energy has a barrier at det G → 0 but cannot see
// orientation (energy/fold_penalty.h), so a discrete deformation step can carry a triangle through
// degeneracy into a folded state of finite energy, which no continuous descent path could reach.
// The guard pulls such a step back locally. With s_f = ⟨(y1 − y0) × (y2 − y0), ñ_f⟩ / (2 â_f) the
// signed area ratio of triangle f along its reference normal ñ_f (the fold penalty's; â_f its rest
// area), a protected triangle must keep s_f ≥ min(margin, s_f before the step) and s_f > 0: it may
// shrink down to the margin, and one below it may not shrink at all (halving a step that would fold
// it otherwise leaves it nearly collapsed, and the next projection flips such slivers at will).
// The protected triangles are those with s_f > 0 before the step none of whose corners lies on a
// triangle with s_f ≤ 0: folded triangles and their neighbours are left free, for the fold penalty
// to unfold them. The vertices of the triangles that fail get y = y_before + t·(y_after −
// y_before), t halved per round (t = 0 after max_halvings: fully reverted) until none fails;
// shrinking one vertex's step can make a neighbour fail, hence the rounds. A triangle with all
// corners reverted has its old s_f, so the rounds end.
#pragma once

#include <Eigen/Core>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct FoldGuardOptions {
  double margin = 0.0;    // the signed area ratio protected triangles may shrink to
  int max_halvings = 10;  // t = 2⁻ᵏ for k ≤ max_halvings, then 0
};

struct FoldGuardReport {
  int vertices_held_back = 0;  // vertices whose step was shortened (t < 1)
  int vertices_reverted = 0;   // of those, t = 0
  int rounds = 0;              // rounds that found a failing triangle
};

// F: #F×3 faces; rest_areas: #F rest areas â; normals: #F×3 unit reference normals; before: #V×3
// positions before the step; after: #V×3 positions after it, shortened in place. With no failing
// triangle *after is left bit-for-bit unchanged.
FoldGuardReport GuardFolds(const Faces& F, const Eigen::VectorXd& rest_areas,
                           const Eigen::MatrixX3d& normals, const Vertices& before, Vertices* after,
                           const FoldGuardOptions& options = {});

// The reference normals of the fold penalty and the guard for a deformation of `rest` towards
// `other` under `map` (rest → other): MappedTriangleNormals (eval/distortion.h), all turned over
// when the map reverses orientation as a whole (most mapped triangles flipped: a mirrored map is
// not folded, its folds are the triangles facing the other way than the majority).
Eigen::MatrixX3d FoldReferenceNormals(const TriangleMesh& rest, const TriangleMesh& other,
                                      const SurfaceMap& map);

}  // namespace libmatch
