// One entry point for every built-in initializer, selected by name (for the driver's config
// `initial_map: {method: spectral|nearest|orbifold|hot|hot_zoomout, ...}` and for init-map).
#pragma once

#include <string>

#include "libmatch/init/hot_zoomout.h"
#include "libmatch/init/hyperbolic_orbifold.h"
#include "libmatch/init/landmarks.h"
#include "libmatch/init/nearest_init.h"
#include "libmatch/init/orbifold_tutte.h"
#include "libmatch/init/spectral_init.h"

namespace libmatch {

enum class InitMethod { kSpectral, kNearest, kOrbifold, kHot, kHotOrSpectral, kHotZoomOut };

// ZoomOut's landmark guidance: none | moderate | strong (DefaultGuidanceCandidates 0, 1, 2) |
// select (all three, keeping the maps with the smallest round-trip error of those not mirrored:
// SelectSpectralInitialMaps). Which methods take
// which: CheckLandmarkGuidance (init_choices.h).
enum class LandmarkGuidance { kNone, kModerate, kStrong, kSelect };

// "spectral", "nearest", "orbifold", "hot", "hot_or_spectral", "hot_zoomout"; anything else
// throws InputError listing the choices.
InitMethod ParseInitMethod(const std::string& name);
const char* InitMethodName(InitMethod method);

struct InitOptions {
  InitMethod method = InitMethod::kSpectral;
  SpectralInitOptions spectral;
  NearestInitOptions nearest;
  OrbifoldType orbifold = OrbifoldType::k442;
  HotInitOptions hot;
  HotZoomOutOptions hot_zoomout;
  // Replaces spectral's guidance weights and pins unless kNone (spectral, hot_or_spectral's
  // spectral maps, hot_zoomout); other methods refuse anything but kNone.
  LandmarkGuidance guidance = LandmarkGuidance::kNone;
};

// options with guidance kModerate / kStrong: DefaultGuidanceCandidates(options)[1] / [2];
// kNone and kSelect: options unchanged.
SpectralInitOptions GuidedSpectralOptions(const SpectralInitOptions& options,
                                          LandmarkGuidance guidance);

// P (per source vertex) and Q (per target vertex) by the chosen method. Spectral needs ≥ 1
// landmark pair, orbifold 3 or 4 (its cones), hot and hot_zoomout ≥ 3 (all are cones), nearest
// none unless its alignment uses them. hot_zoomout: HOT's maps refined by ZoomOut with
// options.spectral's schedule, guidance and pins (HotZoomOutInitialMaps). hot_or_spectral: both HOT
// and spectral maps (options.spectral), keeping the pair with the smaller round-trip error ‖QPX̃ −
// X̃‖ + ‖PQX − X‖ (ComputeReversibility, a criterion of the inputs only), refusing a mirrored one
// and penalising flips as ChooseMapPair does (map_pair_choice.h); the spectral maps
// follow options.guidance (select: SelectSpectralInitialMaps over DefaultGuidanceCandidates). HOT's
// P and Q are inverse to each other except where the embedding crushed a part without a cone below
// round-off (then that part maps to the wrong place), so its round trip measures exactly its
// typical failure. HOT is skipped (spectral kept) when it refuses the meshes (not closed genus 0,
// or cones adjacent); `hot_refusal` says why. With guidance select the spectral maps are also
// HOT's protrusion-tip guide (HotInitialMaps' spectral_guide), computed once.
struct HotOrSpectralSelection {
  InitialMaps maps;
  bool chose_hot = false;
  double hot_round_trip = 0.0;  // +∞ when HOT refused the input
  double spectral_round_trip = 0.0;
  double hot_flipped_fraction = 0.0;  // MapPairScore's; 0 when HOT refused the input
  double spectral_flipped_fraction = 0.0;
  std::string hot_refusal;
};
HotOrSpectralSelection SelectHotOrSpectral(const TriangleMesh& source, const TriangleMesh& target,
                                           const LandmarkPairs& landmarks,
                                           const InitOptions& options = {});

InitialMaps ComputeInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                               const LandmarkPairs& landmarks, const InitOptions& options = {});

}  // namespace libmatch
