// One entry point for every built-in initializer, selected by name (for the driver's config
// `initial_map: {method: spectral|nearest|orbifold|hot, ...}` and for init-map).
#pragma once

#include <string>

#include "libmatch/init/hyperbolic_orbifold.h"
#include "libmatch/init/landmarks.h"
#include "libmatch/init/nearest_init.h"
#include "libmatch/init/orbifold_tutte.h"
#include "libmatch/init/spectral_init.h"

namespace libmatch {

enum class InitMethod { kSpectral, kNearest, kOrbifold, kHot };

// "spectral", "nearest", "orbifold", "hot"; anything else throws InputError listing the choices.
InitMethod ParseInitMethod(const std::string& name);
const char* InitMethodName(InitMethod method);

struct InitOptions {
  InitMethod method = InitMethod::kSpectral;
  SpectralInitOptions spectral;
  NearestInitOptions nearest;
  OrbifoldType orbifold = OrbifoldType::k442;
  HotInitOptions hot;
};

// P (per source vertex) and Q (per target vertex) by the chosen method. Spectral needs ≥ 1
// landmark pair, orbifold 3 or 4 (its cones), hot ≥ 3 (all are cones), nearest none unless its alignment uses them.
InitialMaps ComputeInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                               const LandmarkPairs& landmarks, const InitOptions& options = {});

}  // namespace libmatch
