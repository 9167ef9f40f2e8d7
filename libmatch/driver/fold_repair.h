// Fold repair of a finished map (issue 14, beyond the paper): a local post-process of P that
// unfolds the mapped triangles the refinement left inverted or collapsed, without touching the
// rest of the map.
//
// Each round frees the corners of the bad mapped triangles (flipped or degenerate, eval/
// distortion.h CheckOrientation) grown by k rings of the source mesh (k = 1 at first, one more
// after every round in which some region was not kept). Their images are relaxed by `sweeps` × k
// Jacobi sweeps of uniform (Tutte) averaging of the neighbours' images in R³, each followed by the
// closest-point projection onto the target, with every other vertex held fixed: a small disc
// bounded by well-mapped vertices is thereby laid out without folds (Tutte's theorem, for a nearly
// flat and convex neighbourhood). Each connected free region keeps its relaxed rows only when it
// then has fewer bad triangles and no more flipped ones. So the repair never adds a flip, and
// vertices outside the grown bad regions keep their rows exactly. Uniform weights ignore the
// source's triangle shapes: repaired regions can gain area distortion (BENCHMARKS.md, "Flips from
// HOT initial maps").
#pragma once

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct FoldRepairOptions {
  int max_rounds = 8;  // rounds (region growths); 0 = no repair
  int sweeps = 10;     // averaging + projection sweeps per round and ring of growth
  int threads = 0;     // projection threads, 0 = all cores
};

struct FoldRepairStats {
  int flipped_before = 0, degenerate_before = 0;
  int flipped_after = 0, degenerate_after = 0;
  int rounds_accepted = 0;
  int rows_changed = 0;  // rows of P that differ from the input
};

// source, target: the meshes P runs between (any common scale); P: #V(source) rows on target
// faces. Returns the repaired map.
SurfaceMap RepairFolds(const TriangleMesh& source, const TriangleMesh& target, const SurfaceMap& P,
                       const FoldRepairOptions& options, FoldRepairStats* stats = nullptr);

}  // namespace libmatch
