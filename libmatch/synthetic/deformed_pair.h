// Mesh pairs with exactly known correspondence: a base surface, a smooth non-isometric deformation
// of it, and independent remeshings of both, so the two meshes share no connectivity. Used by the
// bundled example (`make-example`) and the end-to-end tests.
#pragma once

#include <functional>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

// The bundled example's deformation, in the coordinates of spot.obj (x across, y up, z along):
//   x' = 1.25 x                       (25 % wider)
//   y' = 0.9 y + 0.12 z²              (10 % lower, the body bent upwards towards head and tail)
//   z' = 0.85 z + 0.05 sin(4 y)       (15 % shorter, with a gentle S-shaped shear)
// Smooth and injective on spot's bounding box, and clearly not an isometry.
Vertices ExampleDeformation(const Vertices& X);

struct SyntheticPair {
  TriangleMesh source;      // remeshed base
  TriangleMesh target;      // remeshed deformed base
  SurfaceMap ground_truth;  // #V(source) rows on target faces: where each source vertex goes
  SurfaceMap ground_truth_reverse;  // #V(target) rows on source faces
};

// source = IsotropicRemesh(base, source_edge) (base itself when source_edge ≤ 0),
// target = IsotropicRemesh(deform(base), target_edge). The ground truth carries a point through
// base → deform(base) by its face and barycentrics, then onto the other remeshed surface by exact
// closest-point projection (error: the remeshing's distance to the surface, ≪ edge length).
SyntheticPair MakeDeformedRemeshedPair(const TriangleMesh& base,
                                       const std::function<Vertices(const Vertices&)>& deform,
                                       double source_edge, double target_edge, int threads = 0);

}  // namespace libmatch
