#include "libmatch/projection/projector.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <type_traits>
#include <vector>

#include "libmatch/mesh/reorder.h"
#include "libmatch/projection/internal/face_tree.h"
#include "libmatch/projection/internal/joint_mesh.h"
#include "libmatch/util/error.h"
#include "libmatch/util/parallel_for.h"

namespace libmatch {
namespace internal {

FaceBoxes ComputeFaceBoxes(const Faces& F, const Vertices& X) {
  FaceBoxes boxes(F.rows(), 6);
  for (int f = 0; f < F.rows(); ++f) {
    const auto a = X.row(F(f, 0)), b = X.row(F(f, 1)), c = X.row(F(f, 2));
    boxes.row(f).head<3>() = a.cwiseMin(b).cwiseMin(c);
    boxes.row(f).tail<3>() = a.cwiseMax(b).cwiseMax(c);
  }
  return boxes;
}

FeatureRanges ComputeFeatureRanges(const Faces& F, const Eigen::VectorXd& h) {
  FeatureRanges ranges(F.rows(), 2);
  for (int f = 0; f < F.rows(); ++f) {
    const double a = h(F(f, 0)), b = h(F(f, 1)), c = h(F(f, 2));
    ranges(f, 0) = std::min({a, b, c});
    ranges(f, 1) = std::max({a, b, c});
  }
  return ranges;
}

}  // namespace internal

namespace {

void CheckFaces(const Faces& F, int num_vertices) {
  if (F.rows() == 0) throw InputError("projection: the mesh has no faces");
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= num_vertices)
        throw InputError("projection: face " + std::to_string(f) + " has vertex index " +
                         std::to_string(F(f, k)) + " outside [0, " + std::to_string(num_vertices) +
                         ")");
}

void CheckFinite(const Vertices& X, const std::string& what) {
  for (int i = 0; i < X.rows(); ++i)
    if (!X.row(i).allFinite())
      throw InputError("projection: " + what + " row " + std::to_string(i) + " is not finite");
}

// What one call solves, after checking the arguments: which position sets take part and with
// which weights. A single set (the other weight 0) is a plain closest point in R^3.
struct Plan {
  bool joint = false;  // R^6 (both sets) or R^3 (set `single` only)
  int single = 0;      // 0: A with p, 1: B with q
};

Plan MakePlan(const Vertices& p, const Vertices* q, double beta, double gamma, bool has_secondary,
              const Vertices* B, int num_vertices) {
  if (!std::isfinite(beta) || !std::isfinite(gamma) || beta < 0 || gamma < 0)
    throw InputError("projection: beta and gamma must be finite and >= 0 (got beta = " +
                     std::to_string(beta) + ", gamma = " + std::to_string(gamma) + ")");
  if (beta == 0 && gamma == 0) throw InputError("projection: beta and gamma are both 0");
  CheckFinite(p, "point p");
  if (gamma > 0) {
    if (!has_secondary)
      throw InputError("projection: gamma > 0 needs the secondary positions (SetSecondary / B)");
    if (!q) throw InputError("projection: gamma > 0 needs the points q");
    if (q->rows() != p.rows())
      throw InputError("projection: p has " + std::to_string(p.rows()) + " rows but q has " +
                       std::to_string(q->rows()));
    CheckFinite(*q, "point q");
    if (B && B->rows() != num_vertices)
      throw InputError("projection: B has " + std::to_string(B->rows()) + " rows, the mesh has " +
                       std::to_string(num_vertices) + " vertices");
  }
  Plan plan;
  plan.joint = beta > 0 && gamma > 0;
  plan.single = beta > 0 ? 0 : 1;
  return plan;
}

// The feature channel's arguments: off (kappa 0 or no s) or valid.
bool CheckFeature(const FeatureTerm& feature, const Eigen::VectorXd* h, int rows,
                  int num_vertices) {
  if (!std::isfinite(feature.kappa) || feature.kappa < 0)
    throw InputError("projection: the feature weight must be finite and >= 0 (got " +
                     std::to_string(feature.kappa) + ")");
  if (!feature.active()) return false;
  if (!h) throw InputError("projection: a feature term needs the mesh's feature values");
  if (h->size() != num_vertices)
    throw InputError("projection: " + std::to_string(h->size()) + " feature values for " +
                     std::to_string(num_vertices) + " vertices");
  if (feature.s->size() != rows)
    throw InputError("projection: " + std::to_string(feature.s->size()) +
                     " row feature values for " + std::to_string(rows) + " rows");
  if (!feature.s->allFinite()) throw InputError("projection: a row feature value is not finite");
  return true;
}

void CheckPrevious(const SurfaceMap* previous, int rows, int num_faces) {
  if (!previous) return;
  if (previous->size() != rows)
    throw InputError("projection: the previous map has " + std::to_string(previous->size()) +
                     " rows, expected " + std::to_string(rows));
  for (int i = 0; i < rows; ++i)
    if ((*previous)[i].face < 0 || (*previous)[i].face >= num_faces)
      throw InputError("projection: previous map row " + std::to_string(i) + " names face " +
                       std::to_string((*previous)[i].face) + ", outside [0, " +
                       std::to_string(num_faces) + ")");
}

// Row indices sorted along a Morton (Z-order) curve of the points X (#rows×3), ties by index:
// consecutive rows then walk nearby parts of the tree, which keeps it in cache. Only the order of
// work changes, never a result.
std::vector<int> SpatialOrder(const Vertices& X) {
  const std::vector<std::uint64_t> code = MortonCodes(X);
  std::vector<int> order(X.rows());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return code[a] != code[b] ? code[a] < code[b] : a < b; });
  return order;
}

// Runs body(begin, end, &candidates) over blocks of rows on `threads` threads (0 = all cores).
// Rows are independent and each is written by exactly one call, so the result does not depend on
// the schedule; the counters are integers summed in block order, so their sum does not either.
template <typename Body>
long RunBlocks(int rows, int threads, const Body& body) {
  constexpr int kBlock = 64;
  const int blocks = (rows + kBlock - 1) / kBlock;
  std::vector<long> counts(blocks, 0);
  ParallelFor(blocks, threads,
              [&](int b) { body(b * kBlock, std::min(rows, (b + 1) * kBlock), &counts[b]); });
  long total = 0;
  for (long c : counts) total += c;
  return total;
}

}  // namespace

Projector::Projector(const Faces& F, const Vertices& A) : F_(F), A_(A) {
  CheckFaces(F_, static_cast<int>(A_.rows()));
  CheckFinite(A_, "primary position");
  primary_ = std::make_unique<internal::FaceTree>(F_, A_);
}

Projector::~Projector() = default;
Projector::Projector(Projector&&) noexcept = default;
Projector& Projector::operator=(Projector&&) noexcept = default;

void Projector::SetFeature(const Eigen::VectorXd& h) {
  if (h.size() != A_.rows())
    throw InputError("projection: " + std::to_string(h.size()) + " feature values for " +
                     std::to_string(A_.rows()) + " vertices");
  if (!h.allFinite()) throw InputError("projection: a feature value is not finite");
  h_ = h;
  face_feature_ranges_ = internal::ComputeFeatureRanges(F_, h_);
  primary_->SetFeatureRanges(face_feature_ranges_);
  if (secondary_) secondary_->SetFeatureRanges(face_feature_ranges_);
  has_feature_ = true;
}

void Projector::SetSecondary(const Vertices& B) {
  if (B.rows() != A_.rows())
    throw InputError("projection: the secondary positions have " + std::to_string(B.rows()) +
                     " rows, the primary " + std::to_string(A_.rows()));
  CheckFinite(B, "secondary position");
  secondary_.reset();
  B_ = B;
  secondary_ = std::make_unique<internal::FaceTree>(F_, B_);
  if (has_feature_) secondary_->SetFeatureRanges(face_feature_ranges_);
}

SurfaceMap Projector::Project(const Vertices& p, const Vertices* q, double beta, double gamma,
                              const SurfaceMap* previous, int threads, ProjectionStats* stats,
                              const FeatureTerm& feature) const {
  const auto start = std::chrono::steady_clock::now();
  const Plan plan = MakePlan(p, q, beta, gamma, has_secondary(), nullptr, num_vertices());
  const int rows = static_cast<int>(p.rows());
  CheckPrevious(previous, rows, num_faces());
  const bool with_feature =
      CheckFeature(feature, has_feature_ ? &h_ : nullptr, rows, num_vertices());

  std::vector<SurfacePoint> out(rows);
  long tested = 0;
  const bool lead_is_b = plan.joint ? gamma > beta : plan.single == 1;
  const std::vector<int> order = SpatialOrder(lead_is_b ? *q : p);
  // D: 3 or 6 for the position sets, +1 with the feature channel (relative to the unit weight of
  // the single set, so its kappa is divided by that set's weight).
  const auto run = [&](auto dim) {
    constexpr int D = decltype(dim)::value;
    using Mesh = internal::JointMesh<D>;
    if constexpr (Mesh::kSets == 2) {
      internal::JointSearch<D> search{Mesh(F_, A_, beta, &B_, gamma),
                                      {primary_.get(), secondary_.get()},
                                      {&p, q},
                                      lead_is_b ? 1 : 0};
      if constexpr (Mesh::kFeature) {
        search.mesh.WithFeature(&h_, feature.s, feature.kappa);
        search.face_feature = &face_feature_ranges_;
      }
      tested = RunBlocks(rows, threads, [&](int begin, int end, long* count) {
        internal::SearchRows<D>(search, previous, order.data(), begin, end, out.data(), count);
      });
    } else {
      const bool use_b = plan.single == 1;
      internal::JointSearch<D> search{Mesh(F_, use_b ? B_ : A_, 1.0, nullptr, 0.0),
                                      {use_b ? secondary_.get() : primary_.get(), nullptr},
                                      {use_b ? q : &p, nullptr},
                                      0};
      if constexpr (Mesh::kFeature) {
        search.mesh.WithFeature(&h_, feature.s, feature.kappa / (use_b ? gamma : beta));
        search.face_feature = &face_feature_ranges_;
      }
      tested = RunBlocks(rows, threads, [&](int begin, int end, long* count) {
        internal::SearchRows<D>(search, previous, order.data(), begin, end, out.data(), count);
      });
    }
  };
  if (plan.joint)
    with_feature ? run(std::integral_constant<int, 7>()) : run(std::integral_constant<int, 6>());
  else
    with_feature ? run(std::integral_constant<int, 4>()) : run(std::integral_constant<int, 3>());

  if (stats) {
    stats->rows = rows;
    stats->rows_changed_face = 0;
    for (int i = 0; i < rows; ++i)
      if (!previous || (*previous)[i].face != out[i].face) ++stats->rows_changed_face;
    stats->candidates_tested = tested;
    stats->seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return SurfaceMap(std::move(out));
}

SurfaceMap Projector::ProjectMidpoints(const SurfaceMap& a, const SurfaceMap& b, double beta,
                                       double gamma, int threads, double kappa) const {
  if (a.size() != b.size())
    throw InputError("projection: midpoints of " + std::to_string(a.size()) + " and " +
                     std::to_string(b.size()) + " rows");
  a.Check(num_faces(), 1e-6);
  b.Check(num_faces(), 1e-6);
  // The embedding is linear per set, so the midpoint in R^6 is the midpoint of each set's images.
  const Vertices p = 0.5 * (a.Apply(A_, F_) + b.Apply(A_, F_));
  if (gamma > 0 && !has_secondary())
    throw InputError("projection: gamma > 0 needs the secondary positions (SetSecondary / B)");
  const Vertices q = gamma > 0 ? Vertices(0.5 * (a.Apply(B_, F_) + b.Apply(B_, F_))) : Vertices();
  FeatureTerm feature;
  Eigen::VectorXd s;
  if (kappa > 0) {
    if (!has_feature_) throw InputError("projection: a feature term needs SetFeature");
    const Eigen::MatrixXd h = h_;
    s = 0.5 * (a.Apply(h, F_) + b.Apply(h, F_)).col(0);
    feature = {&s, kappa};
  }
  return Project(p, gamma > 0 ? &q : nullptr, beta, gamma, &b, threads, nullptr, feature);
}

SurfaceMap ProjectOnce(const Vertices& points, const Vertices& V, const Faces& F, int threads) {
  return Projector(F, V).Project(points, nullptr, 1.0, 0.0, nullptr, threads);
}

namespace {

template <int D>
SurfaceMap BruteForce(const internal::JointMesh<D>& mesh, const Vertices& p, const Vertices* q) {
  if constexpr (internal::JointMesh<D>::kFeature) {
    if (!mesh.h || !mesh.s) throw InputError("projection: the feature channel has no values");
  }
  std::vector<SurfacePoint> out(p.rows());
  for (int i = 0; i < p.rows(); ++i) {
    const auto row = mesh.Row(p, q, i);
    double best_d2 = std::numeric_limits<double>::infinity();
    int best_face = -1;
    for (int f = 0; f < mesh.F->rows(); ++f) {
      const SimplexClosestPoint<D> r = mesh.Closest(row, f);
      if (internal::Better(r.squared_distance, f, best_d2, best_face)) {
        best_d2 = r.squared_distance;
        best_face = f;
        out[i].face = f;
        out[i].bary = r.bary;
      }
    }
  }
  return SurfaceMap(std::move(out));
}

}  // namespace

SurfaceMap ProjectBruteForce(const Faces& F, const Vertices& A, const Vertices* B,
                             const Vertices& p, const Vertices* q, double beta, double gamma,
                             const Eigen::VectorXd* h, const FeatureTerm& feature) {
  CheckFaces(F, static_cast<int>(A.rows()));
  CheckFinite(A, "primary position");
  if (B) CheckFinite(*B, "secondary position");
  const Plan plan = MakePlan(p, q, beta, gamma, B != nullptr, B, static_cast<int>(A.rows()));
  if (CheckFeature(feature, h, static_cast<int>(p.rows()), static_cast<int>(A.rows()))) {
    if (!h->allFinite()) throw InputError("projection: a feature value is not finite");
    if (plan.joint)
      return BruteForce<7>(
          internal::JointMesh<7>(F, A, beta, B, gamma).WithFeature(h, feature.s, feature.kappa), p,
          q);
    const bool use_b = plan.single == 1;
    return BruteForce<4>(internal::JointMesh<4>(F, use_b ? *B : A, 1.0, nullptr, 0.0)
                             .WithFeature(h, feature.s, feature.kappa / (use_b ? gamma : beta)),
                         use_b ? *q : p, nullptr);
  }
  if (plan.joint) return BruteForce<6>(internal::JointMesh<6>(F, A, beta, B, gamma), p, q);
  if (plan.single == 1)
    return BruteForce<3>(internal::JointMesh<3>(F, *B, 1.0, nullptr, 0.0), *q, nullptr);
  return BruteForce<3>(internal::JointMesh<3>(F, A, 1.0, nullptr, 0.0), p, nullptr);
}

}  // namespace libmatch
