#include "libmatch/init/initial_maps.h"

#include "libmatch/util/error.h"

namespace libmatch {

InitMethod ParseInitMethod(const std::string& name) {
  if (name == "spectral") return InitMethod::kSpectral;
  if (name == "nearest") return InitMethod::kNearest;
  if (name == "orbifold") return InitMethod::kOrbifold;
  if (name == "hot") return InitMethod::kHot;
  throw InputError("unknown initial map method '" + name + "' (spectral, nearest, orbifold or hot)");
}

const char* InitMethodName(InitMethod method) {
  switch (method) {
    case InitMethod::kSpectral: return "spectral";
    case InitMethod::kNearest: return "nearest";
    case InitMethod::kOrbifold: return "orbifold";
    case InitMethod::kHot: return "hot";
  }
  return "?";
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
  }
  throw InputError("initial maps: invalid method");
}

}  // namespace libmatch
