#include "libmatch/init/init_choices.h"

#include <string>

#include "libmatch/util/error.h"

namespace libmatch {

const std::vector<Choice<InitMethod>>& InitMethodChoices() {
  static const std::vector<Choice<InitMethod>> choices = {
      {"nearest", InitMethod::kNearest},
      {"spectral", InitMethod::kSpectral},
      {"orbifold", InitMethod::kOrbifold},
      {"hot", InitMethod::kHot},
      {"hot_or_spectral", InitMethod::kHotOrSpectral},
      {"hot_zoomout", InitMethod::kHotZoomOut},
  };
  return choices;
}

const std::vector<Choice<TutteWeights>>& TutteWeightChoices() {
  static const std::vector<Choice<TutteWeights>> choices = {
      {"mean-value", TutteWeights::kMeanValue},
      {"cotangent", TutteWeights::kCotangent},
      {"uniform", TutteWeights::kUniform},
  };
  return choices;
}

const std::vector<Choice<RigidAlignmentMethod>>& AlignmentChoices() {
  static const std::vector<Choice<RigidAlignmentMethod>> choices = {
      {"none", RigidAlignmentMethod::kNone},
      {"icp", RigidAlignmentMethod::kIcp},
      {"landmarks", RigidAlignmentMethod::kLandmarks},
      {"landmarks+icp", RigidAlignmentMethod::kLandmarksThenIcp},
  };
  return choices;
}

const std::vector<Choice<OrbifoldType>>& OrbifoldChoices() {
  static const std::vector<Choice<OrbifoldType>> choices = {
      {"442", OrbifoldType::k442},
      {"2222", OrbifoldType::k2222},
  };
  return choices;
}

const std::vector<Choice<LandmarkGuidance>>& LandmarkGuidanceChoices() {
  static const std::vector<Choice<LandmarkGuidance>> choices = {
      {"none", LandmarkGuidance::kNone},
      {"moderate", LandmarkGuidance::kModerate},
      {"strong", LandmarkGuidance::kStrong},
      {"select", LandmarkGuidance::kSelect},
  };
  return choices;
}

void CheckLandmarkGuidance(InitMethod method, LandmarkGuidance guidance, const char* option) {
  if (guidance == LandmarkGuidance::kNone || method == InitMethod::kSpectral ||
      method == InitMethod::kHotOrSpectral)
    return;
  const std::string head =
      std::string(option) + " " + ChoiceName(guidance, LandmarkGuidanceChoices());
  const std::string name = ChoiceName(method, InitMethodChoices());
  if (method == InitMethod::kHotZoomOut) {
    if (guidance != LandmarkGuidance::kSelect) return;
    throw InputError(head +
                     " is for methods spectral and hot_or_spectral; hot_zoomout takes none, "
                     "moderate or strong");
  }
  throw InputError(head + " guides ZoomOut, which method '" + name +
                   "' does not run; it applies to spectral, hot_or_spectral and hot_zoomout" +
                   (method == InitMethod::kHot ? " (HOT refined by ZoomOut: hot_zoomout)" : "") +
                   " — set it to none for " + name);
}

void CheckOrientationWeight(InitMethod method, double weight, const char* option) {
  if (weight == 0.0 || method == InitMethod::kSpectral || method == InitMethod::kHotOrSpectral)
    return;
  const std::string name = ChoiceName(method, InitMethodChoices());
  throw InputError(std::string(option) +
                   " weights a term of the spectral functional-map fit, which method '" + name +
                   "' does not run; it applies to spectral and hot_or_spectral — set it to 0 for " +
                   name);
}

}  // namespace libmatch
