// The names of the initializers' options, one table each, shared by the config reader (`match`),
// `init-map` and their help texts, so that both programs accept and print the same words.
// Adding a value is one line in its table (init_choices.cc).
#pragma once

#include <vector>

#include "libmatch/init/initial_maps.h"
#include "libmatch/util/parse.h"

namespace libmatch {

const std::vector<Choice<InitMethod>>&
InitMethodChoices();  // nearest | spectral | orbifold | hot | hot_or_spectral | hot_zoomout
const std::vector<Choice<RigidAlignmentMethod>>&
AlignmentChoices();  // none | icp | landmarks | landmarks+icp
const std::vector<Choice<OrbifoldType>>& OrbifoldChoices();  // 442 | 2222
const std::vector<Choice<LandmarkGuidance>>& LandmarkGuidanceChoices();
const std::vector<Choice<TutteWeights>>&
TutteWeightChoices();  // HOT: mean-value | cotangent | uniform

// Landmark guidance steers ZoomOut, so it applies to the methods that run one: spectral and
// hot_or_spectral (its spectral maps) take every value, hot_zoomout none | moderate | strong.
// Anything else throws InputError naming `option` (the flag or config key), the value and the
// method — e.g. method hot has no ZoomOut, so `select` would be silently ignored there.
void CheckLandmarkGuidance(InitMethod method, LandmarkGuidance guidance, const char* option);
// The orientation-preserving term belongs to the spectral functional-map fit: methods that fit
// none (everything but spectral and hot_or_spectral) refuse a weight > 0 rather than ignore it.
// Throws InputError naming `option` and the method.
void CheckOrientationWeight(InitMethod method, double weight, const char* option);

}  // namespace libmatch
