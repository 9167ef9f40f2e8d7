#include "libmatch/driver/projection_guard.h"

#include <string>
#include <vector>

#include "libmatch/eval/distortion.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

using State = MappedTriangleOrientation::State;
constexpr State kFlipped = MappedTriangleOrientation::kFlipped;

// The order the guard keeps: ok < degenerate < flipped, or against a mirrored map's majority.
int Rank(State s, bool mirrored) { return mirrored ? 2 - s : s; }

}  // namespace

ProjectionGuard::ProjectionGuard(const TriangleMesh& source, const TriangleMesh& target,
                                 double degenerate_ratio)
    : source_(source),
      target_(target),
      orientation_(source, target, degenerate_ratio),
      source_faces_(source) {}

ProjectionGuardReport GuardProjection(const TriangleMesh& source, const TriangleMesh& target,
                                      const SurfaceMap& before, SurfaceMap* after,
                                      const ProjectionGuardOptions& options) {
  return ProjectionGuard(source, target, options.degenerate_ratio)
      .Guard(before, after, options.allowed);
}

ProjectionGuardReport ProjectionGuard::Guard(const SurfaceMap& before, SurfaceMap* after,
                                             const FlipAllowance& allowed) const {
  const TriangleMesh& source = source_;
  const TriangleMesh& target = target_;
  if (before.size() != source.num_vertices() || after->size() != source.num_vertices())
    throw InputError("projection guard: maps of " + std::to_string(before.size()) + " and " +
                     std::to_string(after->size()) + " rows for a source of " +
                     std::to_string(source.num_vertices()) + " vertices");
  before.Check(target.num_faces(), 1e-6);
  after->Check(target.num_faces(), 1e-6);
  ProjectionGuardReport report;
  const Faces& F = source.F();
  const int num_faces = source.num_faces();
  const MappedTriangleOrientation& orientation = orientation_;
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
  if (worse.empty() || (report.flipped <= allowed.flipped && report.bad <= allowed.bad))
    return report;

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
      for (const int* it = source_faces_.begin(v); it != source_faces_.end(v); ++it) {
        const int f = *it;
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
