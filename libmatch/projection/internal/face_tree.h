// Internal to the projection module: a CGAL AABB tree over the faces of one position set, hidden
// behind a plain interface (CGAL lives in projector_cgal.cc only), and the pruned row search that
// walks it.
#pragma once

#include <memory>
#include <vector>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/projection/internal/joint_mesh.h"

namespace libmatch::internal {

class FaceTree {
 public:
  // F  #F×3, X  #V×3. Builds the tree eagerly, so that later queries from many threads only read.
  FaceTree(const Faces& F, const Vertices& X);
  ~FaceTree();
  FaceTree(const FaceTree&) = delete;
  FaceTree& operator=(const FaceTree&) = delete;

  const FaceBoxes& boxes() const { return boxes_; }              // #F×6 per-face boxes
  double max_squared_norm() const { return max_squared_norm_; }  // max_j |X_j|²

  // The feature channel's ranges per tree node: face_ranges (#F×2, ComputeFeatureRanges) merged
  // over the faces below each node, so that a walk can skip a whole subtree whose feature values
  // are far from the row's, not only faces one by one. Call again when the feature changes.
  void SetFeatureRanges(const FeatureRanges& face_ranges);
  bool has_feature_ranges() const { return has_feature_ranges_; }
  // #nodes×2, indexed by a node's position in the tree's node array (the root is 0).
  const FeatureRanges& node_feature_ranges() const { return node_feature_ranges_; }

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
  FaceBoxes boxes_;
  double max_squared_norm_ = 0.0;
  FeatureRanges node_feature_ranges_;
  bool has_feature_ranges_ = false;
};

// Everything one pruned search needs. Set k ∈ {0, 1} has positions mesh.X[k], tree trees[k]
// (over the same positions) and row points points[k] (#rows×3); set 1 only for D ≥ 6. The walk
// runs in trees[lead]; the per-face lower bound uses the boxes of every set. The feature channel
// (D = 4, 7) adds κ·(gap from s_i to the feature's range)² to both bounds: per face from
// face_feature (#F×2), per node from trees[lead]->node_feature_ranges() (which must be set).
template <int D>
struct JointSearch {
  JointMesh<D> mesh;
  const FaceTree* trees[2] = {nullptr, nullptr};
  const Vertices* points[2] = {nullptr, nullptr};
  int lead = 0;
  const FeatureRanges* face_feature = nullptr;  // kFeature only
};

// Rows order[begin], …, order[end − 1]: the exact minimiser of each row i, written to out[i];
// previous (may be null) seeds each row's bound with its old face. Adds the exact evaluations to
// *candidates_tested.
template <int D>
void SearchRows(const JointSearch<D>& search, const SurfaceMap* previous, const int* order,
                int begin, int end, SurfacePoint* out, long* candidates_tested);

extern template void SearchRows<3>(const JointSearch<3>&, const SurfaceMap*, const int*, int, int,
                                   SurfacePoint*, long*);
extern template void SearchRows<4>(const JointSearch<4>&, const SurfaceMap*, const int*, int, int,
                                   SurfacePoint*, long*);
extern template void SearchRows<6>(const JointSearch<6>&, const SurfaceMap*, const int*, int, int,
                                   SurfacePoint*, long*);
extern template void SearchRows<7>(const JointSearch<7>&, const SurfaceMap*, const int*, int, int,
                                   SurfacePoint*, long*);

}  // namespace libmatch::internal
