// The CGAL side of the projector: AABB trees over 3-D triangles and a branch-and-bound walk that
// keeps the exact pruning rule of DESIGN §4.
//
// Why the walk is exact: let U be the joint squared distance of the best face found so far. Any
// face t that could still win has w0·dist²(p0, t in set 0) + w1·dist²(p1, t in set 1) ≤ U, so
// in particular w_lead·dist²(p_lead, box of any tree node holding t) ≤ U and the sum of both
// sets' distances to t's own boxes is ≤ U. Nodes and faces failing these bounds are skipped;
// everything else gets the exact point–triangle test. An optional feature channel (D = 4, 7) adds
// κ·|b·h_t − s_i|² to every face's value; b·h_t lies in the range [min, max] of h over t's
// corners, hence in the range of any node holding t, so κ·(gap from s_i to that range)² is added
// to both bounds (without it they stay valid, but the feature axis could not prune: a feature far
// from s_i would still cost an exact test per nearby face). Starting from U = ∞ (cold) or from the
// row's previous face (warm) only changes how soon U becomes small. This is
// the box query of radius √(U/w_lead) of the design note with a radius that shrinks during the
// walk; we never use a Sphere_3 query (CGAL's do_intersect(Sphere_3, Triangle_3) misses triangles
// inside the ball).
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "libmatch/projection/internal/face_tree.h"
#include "libmatch/util/error.h"

namespace libmatch::internal {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;  // faster than EPICK for tree queries (DESIGN §4b)
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
using Node =
    std::remove_cv_t<std::remove_pointer_t<decltype(std::declval<const Tree&>().root_node())>>;

// Rounding allowance of the bounds: a relative part for U and an absolute part of the size of the
// rounding error of a squared distance between points of squared norm ~ `scale2`.
constexpr double kRelativeSlack = 1e-12;
constexpr double kAbsoluteSlack = 1e-14;

inline double SquaredDistanceToBbox(const double* x, const CGAL::Bbox_3& box) {
  const double lo[3] = {box.xmin(), box.ymin(), box.zmin()};
  const double hi[3] = {box.xmax(), box.ymax(), box.zmax()};
  return SquaredDistanceToBox(x, lo, hi);
}

// CGAL traversal traits for one row (the interface of AABB_tree::traversal_with_priority: the
// child with the higher priority, i.e. the smaller lower bound, is visited first).
template <int D>
class RowWalk {
 public:
  using Priority = double;
  using Point = typename JointMesh<D>::Point;

  RowWalk(const JointSearch<D>& search, int row, TriangleIterator first_triangle, const Node* root)
      : search_(search), first_triangle_(first_triangle), root_(root) {
    point_ = search.mesh.Row(*search.points[0], search.points[1], row);
    double scale2 = 0.0;
    for (int k = 0; k < JointMesh<D>::kSets; ++k) {
      for (int c = 0; c < 3; ++c) raw_[k][c] = (*search.points[k])(row, c);
      scale2 += search.mesh.weight[k] *
                (search.points[k]->row(row).squaredNorm() + search.trees[k]->max_squared_norm());
    }
    if constexpr (JointMesh<D>::kFeature) {
      const JointMesh<D>& m = search.mesh;
      const double s = (*m.s)(row);
      scale2 += m.feature_weight * (s * s + m.max_feature_squared);
      feature_ = s;
      node_ranges_ = search.trees[search.lead]->node_feature_ranges().data();
    }
    absolute_slack_ = kAbsoluteSlack * scale2;
  }

  void Seed(int face) { Test(face); }

  bool go_further() const { return true; }

  bool do_intersect(const int&, const Node& node) const { return NodeBound(node) <= Limit(); }
  std::pair<bool, Priority> do_intersect_with_priority(const int&, const Node& node) const {
    const double bound = NodeBound(node);
    return {bound <= Limit(), -bound};
  }
  void intersection(const int&, const Primitive& primitive) {
    const int face = static_cast<int>(primitive.id() - first_triangle_);
    double bound = 0.0;
    for (int k = 0; k < JointMesh<D>::kSets; ++k) {
      const double* box = search_.trees[k]->boxes().row(face).data();
      bound += search_.mesh.weight[k] * SquaredDistanceToBox(raw_[k], box, box + 3);
    }
    if constexpr (JointMesh<D>::kFeature) {
      const double* range = search_.face_feature->row(face).data();
      bound += search_.mesh.feature_weight * SquaredDistanceToRange(feature_, range[0], range[1]);
    }
    if (bound <= Limit()) Test(face);
  }

  int best_face() const { return best_face_; }
  const Eigen::Vector3d& best_bary() const { return best_bary_; }
  long tested() const { return tested_; }

 private:
  double Limit() const { return best_d2_ + kRelativeSlack * best_d2_ + absolute_slack_; }

  double NodeBound(const Node& node) const {
    const int k = search_.lead;
    double bound = search_.mesh.weight[k] * SquaredDistanceToBbox(raw_[k], node.bbox());
    if constexpr (JointMesh<D>::kFeature) {
      const double* range = node_ranges_ + 2 * (&node - root_);
      bound += search_.mesh.feature_weight * SquaredDistanceToRange(feature_, range[0], range[1]);
    }
    return bound;
  }

  void Test(int face) {
    ++tested_;
    const SimplexClosestPoint<D> r = search_.mesh.Closest(point_, face);
    if (Better(r.squared_distance, face, best_d2_, best_face_)) {
      best_d2_ = r.squared_distance;
      best_face_ = face;
      best_bary_ = r.bary;
    }
  }

  const JointSearch<D>& search_;
  TriangleIterator first_triangle_;
  const Node* root_;  // node i of the tree is root_[i]
  const double* node_ranges_ =
      nullptr;            // kFeature: the lead tree's node ranges, row-major #nodes×2
  double feature_ = 0.0;  // kFeature: s_i
  Point point_;
  double raw_[2][3] = {{0, 0, 0}, {0, 0, 0}};  // the unscaled 3-D row points of each set
  double absolute_slack_ = 0.0;
  double best_d2_ = std::numeric_limits<double>::infinity();
  int best_face_ = -1;
  Eigen::Vector3d best_bary_ = Eigen::Vector3d(1, 0, 0);
  long tested_ = 0;
};

}  // namespace

struct FaceTree::Impl {
  std::vector<Triangle> triangles;  // one per face, in face order; the tree points into it
  Tree tree;
};

FaceTree::FaceTree(const Faces& F, const Vertices& X) : impl_(std::make_unique<Impl>()) {
  impl_->triangles.reserve(F.rows());
  for (int f = 0; f < F.rows(); ++f) {
    const auto corner = [&](int k) {
      const int v = F(f, k);
      return Kernel::Point_3(X(v, 0), X(v, 1), X(v, 2));
    };
    impl_->triangles.emplace_back(corner(0), corner(1), corner(2));
  }
  impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
  impl_->tree.build();
  boxes_ = ComputeFaceBoxes(F, X);
  max_squared_norm_ = X.rows() ? X.rowwise().squaredNorm().maxCoeff() : 0.0;
}

FaceTree::~FaceTree() = default;

void FaceTree::SetFeatureRanges(const FeatureRanges& face_ranges) {
  const Tree& tree = impl_->tree;
  const std::size_t faces = tree.size();
  node_feature_ranges_.resize(faces > 1 ? static_cast<Eigen::Index>(faces - 1) : 0, 2);
  has_feature_ranges_ = true;
  if (faces < 2) return;  // a single face: the walk tests it without visiting any node
  const Node* root = tree.root_node();
  const auto first = impl_->triangles.cbegin();
  const auto face_range = [&](const Primitive& primitive) -> Eigen::RowVector2d {
    return face_ranges.row(static_cast<Eigen::Index>(primitive.id() - first));
  };
  const auto merge = [](const Eigen::RowVector2d& a, const Eigen::RowVector2d& b) {
    return Eigen::RowVector2d(std::min(a(0), b(0)), std::max(a(1), b(1)));
  };
  // The children of a node holding n primitives, as AABB_node::traversal_with_priority reads them:
  // n = 2: two primitives; n = 3: a primitive and a node of 2; else nodes of n/2 and n − n/2.
  const auto visit = [&](const auto& self, const Node& node, std::size_t n) -> Eigen::RowVector2d {
    Eigen::RowVector2d range;
    if (n == 2)
      range = merge(face_range(node.left_data()), face_range(node.right_data()));
    else if (n == 3)
      range = merge(face_range(node.left_data()), self(self, node.right_child(), 2));
    else
      range =
          merge(self(self, node.left_child(), n / 2), self(self, node.right_child(), n - n / 2));
    const std::ptrdiff_t index = &node - root;
    if (index < 0 || index >= node_feature_ranges_.rows())
      throw std::logic_error("FaceTree: a node outside the tree's node array");
    node_feature_ranges_.row(index) = range;
    return range;
  };
  visit(visit, *root, faces);
}

template <int D>
void SearchRows(const JointSearch<D>& search, const SurfaceMap* previous, const int* order,
                int begin, int end, SurfacePoint* out, long* candidates_tested) {
  const FaceTree::Impl& lead = search.trees[search.lead]->impl();
  const Node* root = lead.triangles.size() > 1 ? lead.tree.root_node() : nullptr;
  if constexpr (JointMesh<D>::kFeature) {
    if (!search.trees[search.lead]->has_feature_ranges() || !search.face_feature)
      throw std::logic_error("projection: a feature search without the feature ranges");
  }
  long tested = 0;
  for (int r = begin; r < end; ++r) {
    const int i = order[r];
    RowWalk<D> walk(search, i, lead.triangles.cbegin(), root);
    if (previous) walk.Seed((*previous)[i].face);
    lead.tree.traversal_with_priority(0, walk);
    if (walk.best_face() < 0)
      throw SolveError("projection: row " + std::to_string(i) + " found no face");
    out[i].face = walk.best_face();
    out[i].bary = walk.best_bary();
    tested += walk.tested();
  }
  *candidates_tested += tested;
}

template void SearchRows<3>(const JointSearch<3>&, const SurfaceMap*, const int*, int, int,
                            SurfacePoint*, long*);
template void SearchRows<4>(const JointSearch<4>&, const SurfaceMap*, const int*, int, int,
                            SurfacePoint*, long*);
template void SearchRows<6>(const JointSearch<6>&, const SurfaceMap*, const int*, int, int,
                            SurfacePoint*, long*);
template void SearchRows<7>(const JointSearch<7>&, const SurfaceMap*, const int*, int, int,
                            SurfacePoint*, long*);

}  // namespace libmatch::internal
