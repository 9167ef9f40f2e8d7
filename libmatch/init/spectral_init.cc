#include "libmatch/init/spectral_init.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "libmatch/init/functional_map_conversion.h"
#include "libmatch/init/landmark_distances.h"
#include "libmatch/init/nearest_rows.h"
#include "libmatch/init/rigid_alignment.h"
#include "libmatch/init/spectral_descriptors.h"
#include "libmatch/init/zoomout.h"
#include "libmatch/util/error.h"
#include "libmatch/util/parallel_for.h"

namespace libmatch {
namespace {

int SpectrumSize(const SpectralInitOptions& o) {
  return o.zoomout ? std::max(o.num_eigs_fmap, o.zoomout_end) : o.num_eigs_fmap;
}

void CheckOptions(const SpectralInitOptions& o) {
  if (o.num_eigs_fmap < 2) throw InputError("spectral init: num_eigs_fmap must be at least 2");
  if (o.zoomout && (o.zoomout_start < 1 || o.zoomout_start > o.num_eigs_fmap ||
                    o.zoomout_end < o.zoomout_start || o.zoomout_step < 1))
    throw InputError(
        "spectral init: need 1 <= zoomout_start <= num_eigs_fmap, zoomout_start <= "
        "zoomout_end and zoomout_step >= 1");
  if (o.num_wks_energies < 1 || o.descriptor_stride < 1)
    throw InputError("spectral init: num_wks_energies and descriptor_stride must be positive");
  if (!(o.landmark_distance_weight >= 0.0) || !std::isfinite(o.landmark_distance_weight))
    throw InputError("spectral init: landmark_distance_weight must be finite and non-negative");
  if (!(o.landmark_position_weight >= 0.0) || !std::isfinite(o.landmark_position_weight))
    throw InputError("spectral init: landmark_position_weight must be finite and non-negative");
  if (!(o.fmap.orientation_weight >= 0.0) || !std::isfinite(o.fmap.orientation_weight))
    throw InputError("spectral init: orientation_weight must be finite and non-negative");
}

// Landmark ids of one mesh, in pair order.
struct LandmarkIds {
  std::vector<int> A, B;
};
LandmarkIds SplitLandmarks(const LandmarkPairs& landmarks_AB) {
  LandmarkIds ids;
  for (const auto& [a, b] : landmarks_AB.pairs) ids.A.push_back(a), ids.B.push_back(b);
  return ids;
}

// w·(edge distances to the landmarks), #V×L, each column optionally divided by its mean.
Eigen::MatrixXd DistanceFeatures(const SpectralShape& shape, const std::vector<int>& landmarks,
                                 const SpectralInitOptions& o) {
  Eigen::MatrixXd D = LandmarkEdgeDistances(shape.V, shape.F, landmarks);
  if (!D.allFinite())
    throw InputError(
        "spectral init: landmark distances need every vertex connected to every "
        "landmark (the mesh has several components)");
  if (o.normalize_landmark_distances) {
    const Eigen::VectorXd& mass = shape.spectrum.mass;
    for (Eigen::Index l = 0; l < D.cols(); ++l) {
      const double mean = mass.dot(D.col(l)) / mass.sum();
      if (mean > 0.0) D.col(l) /= mean;
    }
  }
  return o.landmark_distance_weight * D;
}

// The extra coordinates of guided ZoomOut for the map B → A (see SpectralInitOptions): distance
// and/or position blocks side by side, then the caller's own (extra, may be null); empty when
// there are none.
void GuidanceFeatures(const SpectralShape& A, const SpectralShape& B, const LandmarkIds& ids,
                      const SpectralInitOptions& o, const ZoomOutGuidance* extra,
                      Eigen::MatrixXd* features_A, Eigen::MatrixXd* features_B) {
  std::vector<Eigen::MatrixXd> blocks_A, blocks_B;
  if (o.landmark_distance_weight > 0.0) {
    blocks_A.push_back(DistanceFeatures(A, ids.A, o));
    blocks_B.push_back(DistanceFeatures(B, ids.B, o));
  }
  if (o.landmark_position_weight > 0.0) {
    LandmarkPairs pairs;
    for (size_t l = 0; l < ids.A.size(); ++l) pairs.pairs.emplace_back(ids.A[l], ids.B[l]);
    const RigidTransform A_to_B = AlignByLandmarks(A.V, B.V, pairs);
    blocks_A.push_back(o.landmark_position_weight * A_to_B.Apply(A.V));
    blocks_B.push_back(o.landmark_position_weight * B.V);
  }
  if (extra && extra->features_A.cols() > 0) {
    if (extra->features_A.rows() != A.V.rows() || extra->features_B.rows() != B.V.rows() ||
        extra->features_B.cols() != extra->features_A.cols())
      throw InputError("spectral init: extra ZoomOut features must be #V_A×m and #V_B×m");
    blocks_A.push_back(extra->features_A);
    blocks_B.push_back(extra->features_B);
  }
  auto join = [](const std::vector<Eigen::MatrixXd>& blocks, Eigen::Index rows) {
    Eigen::Index cols = 0;
    for (const auto& b : blocks) cols += b.cols();
    Eigen::MatrixXd out(rows, cols);
    Eigen::Index c = 0;
    for (const auto& b : blocks) out.middleCols(c, b.cols()) = b, c += b.cols();
    return out;
  };
  *features_A = join(blocks_A, A.V.rows());
  *features_B = join(blocks_B, B.V.rows());
}

// The point of A at vertex v (on its first incident face).
SurfacePoint PointAtVertex(const Faces& F, int v) {
  for (int f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      if (F(f, c) == v) {
        SurfacePoint p;
        p.face = f;
        p.bary = Eigen::Vector3d::Zero();
        p.bary(c) = 1.0;
        return p;
      }
  throw InputError("spectral init: landmark vertex " + std::to_string(v) + " is on no face");
}

// WKS columns followed by one wave-kernel-map block per landmark, every stride-th energy,
// normalised to unit mass norm.
Eigen::MatrixXd Descriptors(const LaplaceSpectrum& spectrum, const std::vector<int>& landmarks,
                            const SpectralInitOptions& o) {
  WaveKernelOptions wk;
  wk.num_energies = o.num_wks_energies;
  wk.stride = o.descriptor_stride;
  const Eigen::MatrixXd wks = WaveKernelSignature(spectrum, wk);
  const Eigen::MatrixXd wkm = WaveKernelMap(spectrum, landmarks, wk);
  Eigen::MatrixXd D(wks.rows(), wks.cols() + wkm.cols());
  D << wks, wkm;
  NormalizeDescriptors(spectrum.mass, &D);
  return D;
}

// What the functional-map fit needs of one shape: the descriptors' coefficients and operators,
// and their orientation operators when the fit uses them.
FunctionalMapInputs FitInputs(const SpectralShape& shape, const std::vector<int>& landmarks,
                              const SpectralInitOptions& o) {
  const Eigen::MatrixXd D = Descriptors(shape.spectrum, landmarks, o);
  FunctionalMapInputs in = PrepareFunctionalMapInputs(shape.spectrum, D, o.num_eigs_fmap);
  if (o.fmap.orientation_weight > 0.0) AddOrientationOperators(shape.V, shape.F, D, &in);
  return in;
}

// ZoomOut from C0_AB with the options' guidance and pins (and the extra ones, if any), then the
// conversion to points of A.
SurfaceMap ZoomOutFrom(const SpectralShape& A, const SpectralShape& B, const Eigen::MatrixXd& C0_AB,
                       const LandmarkIds& ids, const SpectralInitOptions& o,
                       const ZoomOutGuidance* extra = nullptr) {
  ZoomOutOptions zo;
  zo.k_end = o.zoomout_end;
  zo.step = o.zoomout_step;
  ZoomOutGuidance guidance;
  GuidanceFeatures(A, B, ids, o, extra, &guidance.features_A, &guidance.features_B);
  if (o.pin_landmarks)
    for (size_t l = 0; l < ids.A.size(); ++l) guidance.pinned.emplace_back(ids.A[l], ids.B[l]);
  if (extra)
    guidance.pinned.insert(guidance.pinned.end(), extra->pinned.begin(), extra->pinned.end());
  const ZoomOutResult zoom = ZoomOut(C0_AB, A.spectrum, B.spectrum, zo, &A.neighbours, &guidance);
  if (!o.refine_to_surface_points) return SurfaceMap::FromVertexMap(zoom.map_BA, A.F);
  SurfaceMap map = RefineVertexMapToSurfacePoints(
      zoom.embedded_A, B.spectrum.eigenvectors.leftCols(o.zoomout_end), A.F, zoom.map_BA);
  // The refinement may slide a pinned vertex into a neighbouring triangle: put it back.
  if (o.pin_landmarks)
    for (size_t l = 0; l < ids.A.size(); ++l) map[ids.B[l]] = PointAtVertex(A.F, ids.A[l]);
  return map;
}

// The map B → A from descriptors already prepared on both shapes; ids: the landmarks (guidance
// and pinning when the options ask for them).
SurfaceMap MapBA(const SpectralShape& A, const SpectralShape& B, const FunctionalMapInputs& in_A,
                 const FunctionalMapInputs& in_B, const LandmarkIds& ids,
                 const SpectralInitOptions& o) {
  Eigen::MatrixXd C_AB = FitFunctionalMap(in_A, in_B, o.fmap);
  if (!o.zoomout) {
    const Eigen::MatrixXd Phi_A = A.spectrum.eigenvectors.leftCols(o.num_eigs_fmap);
    const Eigen::MatrixXd Phi_B = B.spectrum.eigenvectors.leftCols(o.num_eigs_fmap);
    if (o.refine_to_surface_points) return SurfaceMapFromFunctionalMap(C_AB, Phi_A, Phi_B, A.F);
    return SurfaceMap::FromVertexMap(VertexMapFromFunctionalMap(C_AB, Phi_A, Phi_B), A.F);
  }
  return ZoomOutFrom(A, B, C_AB.topLeftCorner(o.zoomout_start, o.zoomout_start), ids, o);
}

void CheckShapeSizes(const SpectralShape& A, const SpectralShape& B, const SpectralInitOptions& o) {
  const int need = SpectrumSize(o);
  if (A.spectrum.size() < need || B.spectrum.size() < need)
    throw InputError("spectral init: spectra hold fewer than the " + std::to_string(need) +
                     " eigenpairs the options need");
}

}  // namespace

SpectralShape PrepareSpectralShape(const TriangleMesh& mesh, const SpectralInitOptions& options) {
  CheckOptions(options);
  const int k = SpectrumSize(options);
  if (k >= mesh.num_vertices())
    throw InputError("spectral init: mesh with " + std::to_string(mesh.num_vertices()) +
                     " vertices is too small for " + std::to_string(k) + " eigenpairs");
  const Similarity unit = UnitAreaSimilarity(mesh);
  SpectralShape shape;
  shape.spectrum =
      ComputeLaplaceSpectrum(mesh.WithVertices(unit.Apply(mesh.V())), k, options.spectrum);
  shape.V = unit.Apply(mesh.V());
  shape.F = mesh.F();
  shape.neighbours = VertexNeighbours(mesh.F(), mesh.num_vertices());
  return shape;
}

SurfaceMap SpectralMapBA(const SpectralShape& A, const SpectralShape& B,
                         const LandmarkPairs& landmarks_AB, const SpectralInitOptions& options) {
  CheckOptions(options);
  if (landmarks_AB.empty()) throw InputError("spectral init: at least one landmark pair is needed");
  CheckLandmarks(landmarks_AB, static_cast<int>(A.spectrum.eigenvectors.rows()),
                 static_cast<int>(B.spectrum.eigenvectors.rows()));
  CheckShapeSizes(A, B, options);
  const LandmarkIds ids = SplitLandmarks(landmarks_AB);
  const FunctionalMapInputs in_A = FitInputs(A, ids.A, options);
  const FunctionalMapInputs in_B = FitInputs(B, ids.B, options);
  return MapBA(A, B, in_A, in_B, ids, options);
}

SurfaceMap ZoomOutMapBA(const SpectralShape& A, const SpectralShape& B,
                        const Eigen::MatrixXd& C0_AB, const LandmarkPairs& landmarks_AB,
                        const SpectralInitOptions& options, const ZoomOutGuidance* extra) {
  CheckOptions(options);
  CheckLandmarks(landmarks_AB, static_cast<int>(A.spectrum.eigenvectors.rows()),
                 static_cast<int>(B.spectrum.eigenvectors.rows()));
  if (options.zoomout_end > std::min(A.spectrum.size(), B.spectrum.size()))
    throw InputError("spectral init: spectra hold fewer than the " +
                     std::to_string(options.zoomout_end) + " eigenpairs ZoomOut needs");
  return ZoomOutFrom(A, B, C0_AB, SplitLandmarks(landmarks_AB), options, extra);
}

InitialMaps SpectralInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                                const LandmarkPairs& landmarks,
                                const SpectralInitOptions& options) {
  CheckOptions(options);
  if (landmarks.empty()) throw InputError("spectral init: at least one landmark pair is needed");
  CheckLandmarks(landmarks, source.num_vertices(), target.num_vertices());
  const LandmarkIds ids = SplitLandmarks(landmarks);  // A = source, B = target
  const LandmarkIds reversed{ids.B, ids.A};
  // The two meshes, then the two directions, are independent: each pair runs as two tasks (the
  // same arithmetic as one after the other, so the maps do not depend on the thread count).
  SpectralShape S, T;
  FunctionalMapInputs in_S, in_T;
  ParallelFor(2, 0, [&](int i) {
    SpectralShape& shape = i == 0 ? S : T;
    shape = PrepareSpectralShape(i == 0 ? source : target, options);
    (i == 0 ? in_S : in_T) = FitInputs(shape, i == 0 ? ids.A : ids.B, options);
  });
  InitialMaps maps;
  // P: per source vertex a point on the target; Q: per target vertex a point on the source.
  ParallelFor(2, 0, [&](int i) {
    if (i == 0)
      maps.forward = MapBA(T, S, in_T, in_S, reversed, options);
    else
      maps.backward = MapBA(S, T, in_S, in_T, ids, options);
  });
  return maps;
}

SpectralSelection SelectSpectralInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                                            const LandmarkPairs& landmarks,
                                            const std::vector<SpectralInitOptions>& candidates,
                                            const MapPairChoiceOptions& choice) {
  if (candidates.empty()) throw InputError("spectral init: no candidate settings to choose from");
  if (landmarks.empty()) throw InputError("spectral init: at least one landmark pair is needed");
  CheckLandmarks(landmarks, source.num_vertices(), target.num_vertices());
  // One spectrum per mesh for all candidates; the descriptors use the whole spectrum, so a
  // candidate needing fewer eigenpairs would not give its own maps.
  for (const SpectralInitOptions& c : candidates) {
    CheckOptions(c);
    if (SpectrumSize(c) != SpectrumSize(candidates[0]))
      throw InputError("spectral init: candidate settings need spectra of different sizes (" +
                       std::to_string(SpectrumSize(c)) + " and " +
                       std::to_string(SpectrumSize(candidates[0])) + " eigenpairs)");
  }
  const SpectralShape S = PrepareSpectralShape(source, candidates[0]);
  const SpectralShape T = PrepareSpectralShape(target, candidates[0]);
  const LandmarkPairs reversed = landmarks.Reversed();
  SpectralSelection selection;
  std::vector<InitialMaps> maps(candidates.size());
  std::vector<MapPairScore> scores;
  for (size_t c = 0; c < candidates.size(); ++c) {
    maps[c].forward = SpectralMapBA(T, S, reversed, candidates[c]);
    maps[c].backward = SpectralMapBA(S, T, landmarks, candidates[c]);
    scores.push_back(ScoreMapPair(source, target, maps[c].forward, maps[c].backward));
    selection.round_trips.push_back(scores.back().round_trip);
    selection.flipped_fractions.push_back(scores.back().flipped_fraction);
  }
  selection.chosen = ChooseMapPair(scores, choice);
  selection.maps = std::move(maps[selection.chosen]);
  return selection;
}

std::vector<SpectralInitOptions> DefaultGuidanceCandidates(const SpectralInitOptions& base) {
  std::vector<SpectralInitOptions> out(3, base);
  out[0].landmark_distance_weight = out[0].landmark_position_weight = 0.0;
  out[0].pin_landmarks = false;
  for (int i = 1; i < 3; ++i) {
    out[i].normalize_landmark_distances = true;
    out[i].pin_landmarks = true;
  }
  out[1].landmark_distance_weight = 3.0, out[1].landmark_position_weight = 10.0;
  out[2].landmark_distance_weight = 10.0, out[2].landmark_position_weight = 30.0;
  return out;
}

}  // namespace libmatch
