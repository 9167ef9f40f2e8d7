#include "libmatch/init/initial_maps.h"

#include <cmath>
#include <limits>

#include "libmatch/init/init_choices.h"
#include "libmatch/init/map_pair_choice.h"
#include "libmatch/util/error.h"

namespace libmatch {

InitMethod ParseInitMethod(const std::string& name) {
  return ParseChoice(name, "initial map method", InitMethodChoices());
}

const char* InitMethodName(InitMethod method) { return ChoiceName(method, InitMethodChoices()); }

SpectralInitOptions GuidedSpectralOptions(const SpectralInitOptions& options,
                                          LandmarkGuidance guidance) {
  if (guidance == LandmarkGuidance::kModerate) return DefaultGuidanceCandidates(options)[1];
  if (guidance == LandmarkGuidance::kStrong) return DefaultGuidanceCandidates(options)[2];
  return options;
}

namespace {

// The spectral maps with the options' guidance (select: SelectSpectralInitialMaps' choice).
InitialMaps GuidedSpectralMaps(const TriangleMesh& source, const TriangleMesh& target,
                               const LandmarkPairs& landmarks, const InitOptions& options) {
  if (options.guidance == LandmarkGuidance::kSelect)
    return SelectSpectralInitialMaps(source, target, landmarks,
                                     DefaultGuidanceCandidates(options.spectral))
        .maps;
  return SpectralInitialMaps(source, target, landmarks,
                             GuidedSpectralOptions(options.spectral, options.guidance));
}

}  // namespace

HotOrSpectralSelection SelectHotOrSpectral(const TriangleMesh& source, const TriangleMesh& target,
                                           const LandmarkPairs& landmarks,
                                           const InitOptions& options) {
  CheckLandmarks(landmarks, source.num_vertices(), target.num_vertices());
  CheckLandmarkGuidance(InitMethod::kHotOrSpectral, options.guidance, "landmark guidance");
  HotOrSpectralSelection out;
  out.maps = GuidedSpectralMaps(source, target, landmarks, options);
  InitialMaps hot;
  MapPairScore hot_score;
  try {
    // With guidance select the spectral candidate is HOT's tip guide too: computed once.
    hot = HotInitialMaps(source, target, landmarks, options.hot, nullptr,
                         options.guidance == LandmarkGuidance::kSelect ? &out.maps : nullptr);
    hot_score = ScoreMapPair(source, target, hot.forward, hot.backward);
    out.hot_round_trip = hot_score.round_trip;
    out.hot_flipped_fraction = hot_score.flipped_fraction;
  } catch (const InputError& e) {
    out.hot_refusal = e.what();
    out.hot_round_trip = std::numeric_limits<double>::infinity();
  }
  const MapPairScore spectral_score =
      ScoreMapPair(source, target, out.maps.forward, out.maps.backward);
  out.spectral_round_trip = spectral_score.round_trip;
  out.spectral_flipped_fraction = spectral_score.flipped_fraction;
  if (out.hot_refusal.empty() && ChooseMapPair({spectral_score, hot_score}) == 1) {
    out.chose_hot = true;
    out.maps = std::move(hot);
  }
  return out;
}

InitialMaps ComputeInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                               const LandmarkPairs& landmarks, const InitOptions& options) {
  CheckLandmarkGuidance(options.method, options.guidance, "landmark guidance");
  switch (options.method) {
    case InitMethod::kSpectral:
      return GuidedSpectralMaps(source, target, landmarks, options);
    case InitMethod::kNearest:
      return NearestInitialMaps(source, target, landmarks, options.nearest).maps;
    case InitMethod::kOrbifold:
      return OrbifoldInitialMaps(source, target, landmarks, options.orbifold);
    case InitMethod::kHot:
      return HotInitialMaps(source, target, landmarks, options.hot);
    case InitMethod::kHotOrSpectral:
      return SelectHotOrSpectral(source, target, landmarks, options).maps;
    case InitMethod::kHotZoomOut:
      return HotZoomOutInitialMaps(source, target, landmarks, options.hot,
                                   GuidedSpectralOptions(options.spectral, options.guidance),
                                   options.hot_zoomout);
  }
  throw InputError("initial maps: invalid method");
}

}  // namespace libmatch
