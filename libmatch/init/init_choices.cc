#include "libmatch/init/init_choices.h"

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

}  // namespace libmatch
