#include "libmatch/driver/projection_guard.h"

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "libmatch/eval/curvature.h"
#include "libmatch/eval/distortion.h"
#include "libmatch/eval/ground_truth.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

enum State : int { kOk = 0, kDegenerate = 1, kFlipped = 2 };

// CheckOrientation's verdict (eval/distortion.cc) on one source triangle at a time, so that a
// round re-checks only the triangles around the rows it reset: the same reference normal
// (MappedTriangleNormals) and the same arithmetic, in the same order. The guard's tests compare it
// with CheckOrientation.
class TriangleOrientation {
 public:
  TriangleOrientation(const TriangleMesh& source, const TriangleMesh& target,
                      double degenerate_ratio)
      : source_(source),
        target_(target),
        degenerate_ratio_(degenerate_ratio),
        vertex_normals_(VertexNormals(target.V(), target.F())) {
    const Faces& TF = target.F();
    std::vector<int> count(target.num_vertices() + 1, 0);
    for (int f = 0; f < TF.rows(); ++f)
      for (int k = 0; k < 3; ++k) ++count[TF(f, k) + 1];
    for (int v = 0; v < target.num_vertices(); ++v) count[v + 1] += count[v];
    first_face_ = count;
    faces_of_vertex_.resize(3 * TF.rows());
    for (int f = 0; f < TF.rows(); ++f)  // in face order, as MappedTriangleNormals lists them
      for (int k = 0; k < 3; ++k) faces_of_vertex_[count[TF(f, k)]++] = f;
  }

  // map: #V rows on target faces; images: #V×3, map applied to the target's positions.
  State Of(int f, const SurfaceMap& map, const Vertices& images) const {
    const Faces& F = source_.F();
    const Eigen::Vector3d reference = ReferenceNormal(f, map);
    const Eigen::Vector3d e1 = (images.row(F(f, 1)) - images.row(F(f, 0))).transpose();
    const Eigen::Vector3d e2 = (images.row(F(f, 2)) - images.row(F(f, 0))).transpose();
    const Eigen::Vector3d normal = e1.cross(e2);
    if (!(0.5 * normal.norm() > degenerate_ratio_ * source_.face_areas()(f))) return kDegenerate;
    return normal.dot(reference) < 0.0 ? kFlipped : kOk;
  }

 private:
  // The target faces a mapped point lies on, [*begin, *end): all faces around it at a vertex.
  void FacesOfPoint(const SurfacePoint& p, const int** begin, const int** end) const {
    const int v = VertexOfSurfacePoint(p, target_.F(), 1e-9);
    if (v >= 0) {
      *begin = faces_of_vertex_.data() + first_face_[v];
      *end = faces_of_vertex_.data() + first_face_[v + 1];
    } else {
      *begin = &p.face;
      *end = &p.face + 1;
    }
  }

  static bool Contains(const int* begin, const int* end, int face) {
    for (const int* it = begin; it != end; ++it)
      if (*it == face) return true;
    return false;
  }

  Eigen::Vector3d ReferenceNormal(int f, const SurfaceMap& map) const {
    const Faces& F = source_.F();
    const Faces& TF = target_.F();
    // The first face of corner 0's list that corners 1 and 2 also lie on: MappedTriangleNormals'
    // common.front().
    const int *b0, *e0, *b1, *e1, *b2, *e2;
    FacesOfPoint(map[F(f, 0)], &b0, &e0);
    FacesOfPoint(map[F(f, 1)], &b1, &e1);
    FacesOfPoint(map[F(f, 2)], &b2, &e2);
    int common = -1;
    for (const int* it = b0; it != e0 && common < 0; ++it)
      if (Contains(b1, e1, *it) && Contains(b2, e2, *it)) common = *it;
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    if (common >= 0) {
      n = target_.face_normals().row(common).transpose();
    } else {
      for (int k = 0; k < 3; ++k) {
        const SurfacePoint& p = map[F(f, k)];
        for (int j = 0; j < 3; ++j) n += p.bary(j) * vertex_normals_.row(TF(p.face, j)).transpose();
      }
    }
    const double length = n.norm();
    if (length > 0.0) n /= length;
    return n;
  }

  const TriangleMesh& source_;
  const TriangleMesh& target_;
  double degenerate_ratio_;
  Eigen::MatrixX3d vertex_normals_;
  std::vector<int> first_face_;       // #Ṽ+1 offsets into faces_of_vertex_
  std::vector<int> faces_of_vertex_;  // the target faces around each target vertex
};

// The order the guard keeps: ok < degenerate < flipped, or against a mirrored map's majority.
int Rank(State s, bool mirrored) { return mirrored ? 2 - s : s; }

}  // namespace

ProjectionGuardReport GuardProjection(const TriangleMesh& source, const TriangleMesh& target,
                                      const SurfaceMap& before, SurfaceMap* after,
                                      const ProjectionGuardOptions& options) {
  if (before.size() != source.num_vertices() || after->size() != source.num_vertices())
    throw InputError("projection guard: maps of " + std::to_string(before.size()) + " and " +
                     std::to_string(after->size()) + " rows for a source of " +
                     std::to_string(source.num_vertices()) + " vertices");
  before.Check(target.num_faces(), 1e-6);
  after->Check(target.num_faces(), 1e-6);
  ProjectionGuardReport report;
  const Faces& F = source.F();
  const int num_faces = source.num_faces();
  const TriangleOrientation orientation(source, target, options.degenerate_ratio);
  const Vertices images_before = before.Apply(target.V(), target.F());
  Vertices images = after->Apply(target.V(), target.F());
  std::vector<State> old_state(num_faces);
  int flipped = 0;
  for (int f = 0; f < num_faces; ++f) {
    old_state[f] = orientation.Of(f, before, images_before);
    flipped += old_state[f] == kFlipped;
  }
  report.mirrored = 2 * flipped > num_faces;  // FoldReferenceNormals' rule
  std::vector<int> worse;
  for (int f = 0; f < num_faces; ++f) {
    const int rank = Rank(orientation.Of(f, *after, images), report.mirrored);
    report.flipped += rank == 2;
    report.bad += rank > 0;
    if (rank > Rank(old_state[f], report.mirrored)) worse.push_back(f);
  }
  report.triangles_worse = static_cast<int>(worse.size());
  if (worse.empty() ||
      (report.flipped <= options.allowed.flipped && report.bad <= options.allowed.bad))
    return report;

  // The source faces around each source vertex (offsets, ids).
  std::vector<int> first(source.num_vertices() + 1, 0);
  for (int f = 0; f < num_faces; ++f)
    for (int k = 0; k < 3; ++k) ++first[F(f, k) + 1];
  for (int v = 0; v < source.num_vertices(); ++v) first[v + 1] += first[v];
  std::vector<int> faces_around(3 * num_faces);
  {
    std::vector<int> next(first.begin(), first.end() - 1);
    for (int f = 0; f < num_faces; ++f)
      for (int k = 0; k < 3; ++k) faces_around[next[F(f, k)]++] = f;
  }

  std::vector<char> reverted(source.num_vertices(), 0);
  std::vector<int> stamp(num_faces, -1);  // the round a face was last queued for a re-check
  while (!worse.empty()) {
    std::vector<int> reset;
    for (int f : worse)
      for (int k = 0; k < 3; ++k) {
        const int v = F(f, k);
        if (reverted[v]) continue;
        reverted[v] = 1;
        reset.push_back(v);
        (*after)[v] = before[v];
        images.row(v) = images_before.row(v);
      }
    // Unreachable while the per-triangle check is exact (a fully reset triangle has its old
    // state); it keeps the loop finite regardless.
    if (reset.empty()) break;
    ++report.rounds;
    report.vertices_reverted += static_cast<int>(reset.size());
    worse.clear();
    for (int v : reset)
      for (int i = first[v]; i < first[v + 1]; ++i) {
        const int f = faces_around[i];
        if (stamp[f] == report.rounds) continue;
        stamp[f] = report.rounds;
        if (Rank(orientation.Of(f, *after, images), report.mirrored) >
            Rank(old_state[f], report.mirrored))
          worse.push_back(f);
      }
  }
  return report;
}

FlipAllowance InitialFlipAllowance(const TriangleMesh& source, const TriangleMesh& target,
                                   const SurfaceMap& initial, double degenerate_ratio) {
  const OrientationCheck check = CheckOrientation(source, target, initial, degenerate_ratio);
  FlipAllowance allowance;
  if (2 * check.num_flipped > source.num_faces()) return allowance;  // mirrored: none
  allowance.flipped = check.num_flipped;
  allowance.bad = check.num_flipped + check.num_degenerate;
  return allowance;
}

}  // namespace libmatch
