#include "libmatch/init/initial_maps.h"

#include "libmatch/init/init_choices.h"
#include "libmatch/util/error.h"

namespace libmatch {

InitMethod ParseInitMethod(const std::string& name) {
  return ParseChoice(name, "initial map method", InitMethodChoices());
}

const char* InitMethodName(InitMethod method) { return ChoiceName(method, InitMethodChoices()); }

InitialMaps ComputeInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                               const LandmarkPairs& landmarks, const InitOptions& options) {
  switch (options.method) {
    case InitMethod::kSpectral:
      return SpectralInitialMaps(source, target, landmarks, options.spectral);
    case InitMethod::kNearest:
      return NearestInitialMaps(source, target, landmarks, options.nearest).maps;
    case InitMethod::kOrbifold:
      return OrbifoldInitialMaps(source, target, landmarks, options.orbifold);
  }
  throw InputError("initial maps: invalid method");
}

}  // namespace libmatch
