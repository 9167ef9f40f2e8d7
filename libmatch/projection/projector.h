// The projection step of the paper (§5.1, DESIGN §4): for every row i, the face t and barycentric
// b (b ≥ 0, Σb = 1) minimising
//     beta·|b·A_t − p_i|² + gamma·|b·B_t − q_i|²
// over all faces of one triangle mesh F whose vertices carry two position sets A and B. This is
// the exact closest point in R^6 (R^3 when gamma = 0), not a heuristic: results equal the
// brute-force scan over all faces (ProjectBruteForce), up to exact ties which both break towards
// the smaller face index.
//
// Optional feature channel (beyond the paper; FeatureTerm): + kappa·|b·h_t − s_i|² with h a scalar
// per vertex of F (SetFeature) and s one per row, e.g. the signed mean curvature of both meshes
// (MatcherOptions::curvature_feature_weight). Still exact: on face t the term is at least
// kappa·(gap from s_i to [min h, max h] over t's corners)², a bound the search adds to its
// position bounds per face and per tree node, so the feature axis prunes too; kappa = 0 is the
// plain projection, bit for bit.
//
// Matcher use. P-step: F = target faces, A = X̃ (fixed), B = Ỹ (SetSecondary every outer
// iteration), p = Y, q = X. Q-step: F = source faces, A = X, B = Y, p = Ỹ, q = X̃. Injective
// model: gamma = 0, no secondary set.
#pragma once

#include <memory>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

namespace internal {
class FaceTree;  // CGAL AABB tree over one position set (projector_cgal.cc)
}

// The feature channel's per-row values and weight for one Project call.
struct FeatureTerm {
  const Eigen::VectorXd* s = nullptr;  // #rows values matched against the mesh's h; null: off
  double kappa = 0;                    // ≥ 0, finite; 0: off
  bool active() const { return s != nullptr && kappa > 0; }
};

struct ProjectionStats {
  int rows = 0;
  int rows_changed_face = 0;   // rows whose face differs from `previous` (all rows on a cold start)
  long candidates_tested = 0;  // exact point–triangle evaluations, summed over rows
  double seconds = 0;          // wall-clock time of the call
};

// Stateful projector: the trees are built once per position set and then answer any number of
// Project calls (from any number of threads: Project is const and keeps no state).
class Projector {
 public:
  // F  #F×3 faces, A  #Ṽ×3 primary positions. Builds the AABB tree over A once.
  // Throws InputError for an empty F, a face index outside [0, #Ṽ) or non-finite positions.
  Projector(const Faces& F, const Vertices& A);
  ~Projector();
  Projector(Projector&&) noexcept;
  Projector& operator=(Projector&&) noexcept;

  // B  #Ṽ×3 secondary positions (same vertices as A). (Re)builds the tree over B; call whenever
  // B changes. Required before any Project call with gamma > 0.
  void SetSecondary(const Vertices& B);
  bool has_secondary() const { return secondary_ != nullptr; }

  // h  #Ṽ per-vertex feature values (finite). Required before any Project call with an active
  // FeatureTerm.
  void SetFeature(const Eigen::VectorXd& h);
  bool has_feature() const { return has_feature_; }

  // p  #rows×3 points matched against A (e.g. Y); q  #rows×3 points matched against B (e.g. X),
  // ignored (may be null) when gamma == 0. beta, gamma ≥ 0, finite, not both 0.
  // previous: the last map (#rows entries, faces of F) whose faces seed the pruning bound of each
  // row (warm start), or null (cold start); the result is the same either way, only the work
  // differs. threads: 0 = hardware concurrency. The output is identical for any thread count.
  // feature: the optional channel (s #rows finite values, kappa ≥ 0; needs SetFeature).
  SurfaceMap Project(const Vertices& p, const Vertices* q, double beta, double gamma,
                     const SurfaceMap* previous, int threads, ProjectionStats* stats = nullptr,
                     const FeatureTerm& feature = {}) const;

  // The projection guard's halving (driver/projection_guard.h): for each i, the row Project gives
  // the point midway between the images of a[i] and b[i] in Project's own space with these
  // weights, i.e. (√β A, √γ B) in R^6 (R^3 when gamma == 0), so the pulled-back point is weighed
  // exactly as the step that produced b. a, b: equally many rows on faces of F; b seeds the search.
  // kappa > 0 (needs SetFeature): the feature channel too, the midpoint's feature value being the
  // mean of h at a[i] and at b[i] (the embedding is linear in h as well).
  // Throws InputError for rows of other sizes or off F, and as Project does.
  SurfaceMap ProjectMidpoints(const SurfaceMap& a, const SurfaceMap& b, double beta, double gamma,
                              int threads, double kappa = 0) const;

  int num_faces() const { return static_cast<int>(F_.rows()); }
  int num_vertices() const { return static_cast<int>(A_.rows()); }

 private:
  Faces F_;
  Vertices A_;
  Vertices B_;
  Eigen::VectorXd h_;
  // #F×2 [min, max] of h over each face's corners (SetFeature; internal::FeatureRanges).
  Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> face_feature_ranges_;
  bool has_feature_ = false;
  std::unique_ptr<internal::FaceTree> primary_;
  std::unique_ptr<internal::FaceTree> secondary_;
};

// One-off convenience: the plain closest points of points (#rows×3) on the mesh (V, F).
SurfaceMap ProjectOnce(const Vertices& points, const Vertices& V, const Faces& F, int threads = 0);

// The oracle: the same minimisation by scanning every face for every row (single thread,
// O(#rows·#F)). B and q may be null when gamma == 0; h (#Ṽ) is needed when feature is active.
// For tests and benchmarks.
SurfaceMap ProjectBruteForce(const Faces& F, const Vertices& A, const Vertices* B,
                             const Vertices& p, const Vertices* q, double beta, double gamma,
                             const Eigen::VectorXd* h = nullptr, const FeatureTerm& feature = {});

}  // namespace libmatch
