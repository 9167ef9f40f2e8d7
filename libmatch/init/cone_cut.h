// Cutting a closed genus-0 mesh into a disk along a path through cone vertices: the shared first
// step of the orbifold Tutte embeddings (Euclidean: orbifold_tutte.h, hyperbolic:
// hyperbolic_orbifold.h). The cut visits the cones in the order given, leg by leg along shortest
// edge paths; every vertex strictly inside the path gets a copy, used by the faces on the right of
// the path.
#pragma once

#include <string>
#include <vector>

#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct ConeCut {
  std::vector<int> path;  // input vertex ids along the cut, cones[0] first, cones.back() last
  std::vector<int> cone_path_index;  // per cone (cut order): its index in `path`
  Faces cut_faces;                   // #F×3, face f of the input with its vertices in the cut mesh
  std::vector<int> original;         // #V_cut: input vertex of each cut vertex (first #V: itself)
  std::vector<int> copy_of;          // #V: the copy of an interior path vertex, −1 for the others
  std::vector<int> segment_of;       // #V: cut segment s (between cones s and s+1) of an interior
                                     // path vertex that is not a cone, −1 for the others
  int num_cut_vertices() const { return static_cast<int>(original.size()); }
};

// Throws InputError (starting with `what`) unless mesh is closed, connected and genus 0.
void CheckClosedGenusZero(const TriangleMesh& mesh, const std::string& what);

// Throws InputError (starting with `what`) unless the cones are valid, distinct vertex ids; with
// forbid_adjacent also when two cones share an edge.
void CheckCones(const TriangleMesh& mesh, const std::vector<int>& cones, bool forbid_adjacent,
                const std::string& what);

// The cut through `cones` in this order. Each leg is a shortest edge path (Dijkstra on edge
// lengths) avoiding the earlier legs and the later cones. The left side of the path (faces with a
// path edge p → v counter-clockwise) keeps the original vertices; walked from cones[0] to
// cones.back() it is the counter-clockwise boundary of the disk, the copies return on the right.
ConeCut CutThroughCones(const TriangleMesh& mesh, const std::vector<int>& cones,
                        const std::string& what);

}  // namespace libmatch
