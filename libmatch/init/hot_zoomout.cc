#include "libmatch/init/hot_zoomout.h"

#include <cmath>

#include "libmatch/init/functional_map_conversion.h"
#include "libmatch/util/error.h"
#include "libmatch/util/parallel_for.h"

namespace libmatch {

InitialMaps HotZoomOutInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                                  const LandmarkPairs& landmarks, const HotInitOptions& hot,
                                  const SpectralInitOptions& spectral,
                                  const HotZoomOutOptions& options, HotInitReport* report) {
  if (!spectral.zoomout)
    throw InputError("hot_zoomout: ZoomOut is off (initial_map.spectral.zoomout: false); use hot");
  if (!(options.anchor_weight >= 0.0) || !std::isfinite(options.anchor_weight))
    throw InputError("hot_zoomout: anchor_weight must be finite and non-negative");
  const InitialMaps start = HotInitialMaps(source, target, landmarks, hot, report);
  SpectralShape S, T;
  ParallelFor(2, 0, [&](int i) {
    (i == 0 ? S : T) = PrepareSpectralShape(i == 0 ? source : target, spectral);
  });
  const int k0 = spectral.zoomout_start;
  const LandmarkPairs reversed = landmarks.Reversed();
  // The map B → A refined from HOT's map_BA (one point of A per vertex of B).
  auto refine = [&](const SpectralShape& A, const SpectralShape& B, const SurfaceMap& map_BA,
                    const LandmarkPairs& landmarks_AB) {
    ZoomOutGuidance anchor;
    if (options.anchor_weight > 0.0) {
      anchor.features_A = options.anchor_weight * A.V;
      anchor.features_B = options.anchor_weight * map_BA.Apply(Eigen::MatrixXd(A.V), A.F);
    }
    return ZoomOutMapBA(A, B,
                        FunctionalMapFromSurfaceMap(map_BA, A.F, A.spectrum, B.spectrum, k0, k0),
                        landmarks_AB, spectral, &anchor);
  };
  InitialMaps maps;
  // P (source vertex ↦ target point) is the map S → T, i.e. "B → A" with A = target, B = source.
  ParallelFor(2, 0, [&](int i) {
    if (i == 0)
      maps.forward = refine(T, S, start.forward, reversed);
    else
      maps.backward = refine(S, T, start.backward, landmarks);
  });
  return maps;
}

}  // namespace libmatch
