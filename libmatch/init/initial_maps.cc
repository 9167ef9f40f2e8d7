#include "libmatch/init/initial_maps.h"

#include <cmath>
#include <limits>

#include "libmatch/eval/reversibility.h"
#include "libmatch/init/init_choices.h"
#include "libmatch/util/error.h"

namespace libmatch {

InitMethod ParseInitMethod(const std::string& name) {
  return ParseChoice(name, "initial map method", InitMethodChoices());
}

const char* InitMethodName(InitMethod method) { return ChoiceName(method, InitMethodChoices()); }

HotOrSpectralSelection SelectHotOrSpectral(const TriangleMesh& source, const TriangleMesh& target,
                                           const LandmarkPairs& landmarks,
                                           const InitOptions& options) {
  CheckLandmarks(landmarks, source.num_vertices(), target.num_vertices());
  HotOrSpectralSelection out;
  auto round_trip = [&](const InitialMaps& maps) {
    const Reversibility r = ComputeReversibility(source, target, maps.forward, maps.backward);
    const double sum = r.source_round_trip + r.target_round_trip;
    if (!std::isfinite(sum)) throw SolveError("hot_or_spectral: round-trip error is not finite");
    return sum;
  };
  InitialMaps hot;
  try {
    hot = HotInitialMaps(source, target, landmarks, options.hot);
    out.hot_round_trip = round_trip(hot);
  } catch (const InputError& e) {
    out.hot_refusal = e.what();
    out.hot_round_trip = std::numeric_limits<double>::infinity();
  }
  out.maps = SpectralInitialMaps(source, target, landmarks, options.spectral);
  out.spectral_round_trip = round_trip(out.maps);
  if (out.hot_round_trip < out.spectral_round_trip) {
    out.chose_hot = true;
    out.maps = std::move(hot);
  }
  return out;
}

InitialMaps ComputeInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                               const LandmarkPairs& landmarks, const InitOptions& options) {
  switch (options.method) {
    case InitMethod::kSpectral:
      return SpectralInitialMaps(source, target, landmarks, options.spectral);
    case InitMethod::kNearest:
      return NearestInitialMaps(source, target, landmarks, options.nearest).maps;
    case InitMethod::kOrbifold:
      return OrbifoldInitialMaps(source, target, landmarks, options.orbifold);
    case InitMethod::kHot:
      return HotInitialMaps(source, target, landmarks, options.hot);
    case InitMethod::kHotOrSpectral:
      return SelectHotOrSpectral(source, target, landmarks, options).maps;
    case InitMethod::kHotZoomOut:
      return HotZoomOutInitialMaps(source, target, landmarks, options.hot, options.spectral,
                                   options.hot_zoomout);
  }
  throw InputError("initial maps: invalid method");
}

}  // namespace libmatch
