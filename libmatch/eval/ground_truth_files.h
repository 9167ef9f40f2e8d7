// Ground truth from the benchmark files, read exactly as each format says (DESIGN §2). The fields
// mirror the `ground_truth:` section of a match config, so the matcher and `evaluate` share this.
#pragma once

#include <optional>
#include <string>

#include "libmatch/eval/ground_truth.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct GroundTruthFiles {
  // none | vts       FAUST_r: `source`, `target` are .vts files of 1-based ids, line k ↔ line k
  //      | landmarks SHREC'07: `source`, `target` are "vid x y z" files (0-based), line k ↔ line k,
  //                  the first `skip_landmarks` lines left out (they fed the initializer)
  //      | v2v       `source` names a file of one 0-based target vertex per source vertex
  //      | map       `source` names a libmatch surface map file (source vertex → target point)
  std::string type = "none";
  std::string source, target;
  // vts only: the target's mirrored ground truth (.sym.vts). When empty and `find_symmetric` is
  // set, TARGET.sym.vts beside TARGET.vts is used if it exists.
  std::string target_symmetric;
  bool find_symmetric = true;
  int skip_landmarks = 0;
};

// std::nullopt for type "none". Throws InputError naming the file on any mismatch (ids out of
// range, different line counts, nothing left after skipping, unknown type).
std::optional<GroundTruth> LoadGroundTruth(const GroundTruthFiles& files,
                                           const TriangleMesh& source, const TriangleMesh& target);

}  // namespace libmatch
