#include "libmatch/init/spectral_init.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "libmatch/init/functional_map_conversion.h"
#include "libmatch/init/landmark_distances.h"
#include "libmatch/init/spectral_descriptors.h"
#include "libmatch/init/nearest_rows.h"
#include "libmatch/init/zoomout.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

int SpectrumSize(const SpectralInitOptions& o) {
  return o.zoomout ? std::max(o.num_eigs_fmap, o.zoomout_end) : o.num_eigs_fmap;
}

void CheckOptions(const SpectralInitOptions& o) {
  if (o.num_eigs_fmap < 2) throw InputError("spectral init: num_eigs_fmap must be at least 2");
  if (o.zoomout && (o.zoomout_start < 1 || o.zoomout_start > o.num_eigs_fmap ||
                    o.zoomout_end < o.zoomout_start || o.zoomout_step < 1))
    throw InputError("spectral init: need 1 <= zoomout_start <= num_eigs_fmap, zoomout_start <= "
                     "zoomout_end and zoomout_step >= 1");
  if (o.num_wks_energies < 1 || o.descriptor_stride < 1)
    throw InputError("spectral init: num_wks_energies and descriptor_stride must be positive");
  if (!(o.landmark_distance_weight >= 0.0) || !std::isfinite(o.landmark_distance_weight))
    throw InputError("spectral init: landmark_distance_weight must be finite and non-negative");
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

// Per-mesh landmark data for guided ZoomOut: w·(edge distances to the landmarks), #V×L, or empty.
Eigen::MatrixXd GuidanceFeatures(const SpectralShape& shape, const std::vector<int>& landmarks,
                                 const SpectralInitOptions& o) {
  if (o.landmark_distance_weight == 0.0) return {};
  Eigen::MatrixXd D = LandmarkEdgeDistances(shape.V, shape.F, landmarks);
  if (!D.allFinite())
    throw InputError("spectral init: landmark distances need every vertex connected to every "
                     "landmark (the mesh has several components)");
  return o.landmark_distance_weight * D;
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

// The map B → A from descriptors already prepared on both shapes. features_A/B: GuidanceFeatures
// (or empty); ids: the landmarks, pinned when the options say so.
SurfaceMap MapBA(const SpectralShape& A, const SpectralShape& B, const FunctionalMapInputs& in_A,
                 const FunctionalMapInputs& in_B, const Eigen::MatrixXd& features_A,
                 const Eigen::MatrixXd& features_B, const LandmarkIds& ids,
                 const SpectralInitOptions& o) {
  Eigen::MatrixXd C_AB = FitFunctionalMap(in_A, in_B, o.fmap);
  if (!o.zoomout) {
    const Eigen::MatrixXd Phi_A = A.spectrum.eigenvectors.leftCols(o.num_eigs_fmap);
    const Eigen::MatrixXd Phi_B = B.spectrum.eigenvectors.leftCols(o.num_eigs_fmap);
    if (o.refine_to_surface_points) return SurfaceMapFromFunctionalMap(C_AB, Phi_A, Phi_B, A.F);
    return SurfaceMap::FromVertexMap(VertexMapFromFunctionalMap(C_AB, Phi_A, Phi_B), A.F);
  }
  const int k0 = o.zoomout_start;
  ZoomOutOptions zo;
  zo.k_end = o.zoomout_end;
  zo.step = o.zoomout_step;
  ZoomOutGuidance guidance;
  guidance.features_A = features_A;
  guidance.features_B = features_B;
  if (o.pin_landmarks)
    for (size_t l = 0; l < ids.A.size(); ++l) guidance.pinned.emplace_back(ids.A[l], ids.B[l]);
  const ZoomOutResult zoom =
      ZoomOut(C_AB.topLeftCorner(k0, k0), A.spectrum, B.spectrum, zo, &A.neighbours, &guidance);
  if (!o.refine_to_surface_points) return SurfaceMap::FromVertexMap(zoom.map_BA, A.F);
  SurfaceMap map =
      RefineVertexMapToSurfacePoints(zoom.C_AB, A.spectrum.eigenvectors.leftCols(o.zoomout_end),
                                     B.spectrum.eigenvectors.leftCols(o.zoomout_end), A.F,
                                     zoom.map_BA);
  // The refinement may slide a pinned vertex into a neighbouring triangle: put it back.
  if (o.pin_landmarks)
    for (size_t l = 0; l < ids.A.size(); ++l) map[ids.B[l]] = PointAtVertex(A.F, ids.A[l]);
  return map;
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
  shape.spectrum = ComputeLaplaceSpectrum(mesh.WithVertices(unit.Apply(mesh.V())), k, options.spectrum);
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
  const int k = options.num_eigs_fmap;
  const FunctionalMapInputs in_A =
      PrepareFunctionalMapInputs(A.spectrum, Descriptors(A.spectrum, ids.A, options), k);
  const FunctionalMapInputs in_B =
      PrepareFunctionalMapInputs(B.spectrum, Descriptors(B.spectrum, ids.B, options), k);
  return MapBA(A, B, in_A, in_B, GuidanceFeatures(A, ids.A, options),
               GuidanceFeatures(B, ids.B, options), ids, options);
}

InitialMaps SpectralInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                                const LandmarkPairs& landmarks, const SpectralInitOptions& options) {
  CheckOptions(options);
  if (landmarks.empty()) throw InputError("spectral init: at least one landmark pair is needed");
  CheckLandmarks(landmarks, source.num_vertices(), target.num_vertices());
  const SpectralShape S = PrepareSpectralShape(source, options);
  const SpectralShape T = PrepareSpectralShape(target, options);
  const LandmarkIds ids = SplitLandmarks(landmarks);  // A = source, B = target
  const LandmarkIds reversed{ids.B, ids.A};
  const int k = options.num_eigs_fmap;
  const FunctionalMapInputs in_S =
      PrepareFunctionalMapInputs(S.spectrum, Descriptors(S.spectrum, ids.A, options), k);
  const FunctionalMapInputs in_T =
      PrepareFunctionalMapInputs(T.spectrum, Descriptors(T.spectrum, ids.B, options), k);
  const Eigen::MatrixXd features_S = GuidanceFeatures(S, ids.A, options);
  const Eigen::MatrixXd features_T = GuidanceFeatures(T, ids.B, options);
  InitialMaps maps;
  // P: per source vertex a point on the target; Q: per target vertex a point on the source.
  maps.forward = MapBA(T, S, in_T, in_S, features_T, features_S, reversed, options);
  maps.backward = MapBA(S, T, in_S, in_T, features_S, features_T, ids, options);
  return maps;
}

}  // namespace libmatch
