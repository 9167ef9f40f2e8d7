#include "libmatch/init/spectral_init.h"

#include <algorithm>
#include <string>
#include <vector>

#include "libmatch/init/functional_map_conversion.h"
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

// The map B → A from descriptors already prepared on both shapes.
SurfaceMap MapBA(const SpectralShape& A, const SpectralShape& B, const FunctionalMapInputs& in_A,
                 const FunctionalMapInputs& in_B, const SpectralInitOptions& o) {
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
  const ZoomOutResult zoom =
      ZoomOut(C_AB.topLeftCorner(k0, k0), A.spectrum, B.spectrum, zo, &A.neighbours);
  if (!o.refine_to_surface_points) return SurfaceMap::FromVertexMap(zoom.map_BA, A.F);
  return RefineVertexMapToSurfacePoints(zoom.C_AB, A.spectrum.eigenvectors.leftCols(o.zoomout_end),
                                        B.spectrum.eigenvectors.leftCols(o.zoomout_end), A.F,
                                        zoom.map_BA);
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
  std::vector<int> lm_A, lm_B;
  for (const auto& [a, b] : landmarks_AB.pairs) lm_A.push_back(a), lm_B.push_back(b);
  const int k = options.num_eigs_fmap;
  const FunctionalMapInputs in_A =
      PrepareFunctionalMapInputs(A.spectrum, Descriptors(A.spectrum, lm_A, options), k);
  const FunctionalMapInputs in_B =
      PrepareFunctionalMapInputs(B.spectrum, Descriptors(B.spectrum, lm_B, options), k);
  return MapBA(A, B, in_A, in_B, options);
}

InitialMaps SpectralInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                                const LandmarkPairs& landmarks, const SpectralInitOptions& options) {
  CheckOptions(options);
  if (landmarks.empty()) throw InputError("spectral init: at least one landmark pair is needed");
  CheckLandmarks(landmarks, source.num_vertices(), target.num_vertices());
  const SpectralShape S = PrepareSpectralShape(source, options);
  const SpectralShape T = PrepareSpectralShape(target, options);
  std::vector<int> lm_S, lm_T;
  for (const auto& [s, t] : landmarks.pairs) lm_S.push_back(s), lm_T.push_back(t);
  const int k = options.num_eigs_fmap;
  const FunctionalMapInputs in_S =
      PrepareFunctionalMapInputs(S.spectrum, Descriptors(S.spectrum, lm_S, options), k);
  const FunctionalMapInputs in_T =
      PrepareFunctionalMapInputs(T.spectrum, Descriptors(T.spectrum, lm_T, options), k);
  InitialMaps maps;
  maps.forward = MapBA(T, S, in_T, in_S, options);   // P: per source vertex a point on the target
  maps.backward = MapBA(S, T, in_S, in_T, options);  // Q: per target vertex a point on the source
  return maps;
}

}  // namespace libmatch
