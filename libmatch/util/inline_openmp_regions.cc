#include "libmatch/util/inline_openmp_regions.h"

#include <dlfcn.h>

namespace libmatch {
namespace {

struct OpenMpLevels {
  void (*set)(int) = nullptr;
  int (*get)() = nullptr;
};

const OpenMpLevels& Runtime() {
  static const OpenMpLevels functions{
      reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels")),
      reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_max_active_levels"))};
  return functions;
}

}  // namespace

InlineOpenMpRegions::InlineOpenMpRegions() {
  if (Runtime().set == nullptr || Runtime().get == nullptr) return;
  saved_ = Runtime().get();
  Runtime().set(0);
}

InlineOpenMpRegions::~InlineOpenMpRegions() {
  if (saved_ >= 0) Runtime().set(saved_);
}

}  // namespace libmatch
