// The names of the initializers' options, one table each, shared by the config reader (`match`),
// `init-map` and their help texts, so that both programs accept and print the same words.
// Adding a value is one line in its table (init_choices.cc).
#pragma once

#include <vector>

#include "libmatch/init/initial_maps.h"
#include "libmatch/util/parse.h"

namespace libmatch {

// ZoomOut's landmark guidance: none | moderate | strong (DefaultGuidanceCandidates 0, 1, 2) |
// select (all three, keeping the maps with the smallest round-trip error).
enum class LandmarkGuidance { kNone, kModerate, kStrong, kSelect };

const std::vector<Choice<InitMethod>>&
InitMethodChoices();  // nearest | spectral | orbifold | hot | hot_or_spectral | hot_zoomout
const std::vector<Choice<RigidAlignmentMethod>>&
AlignmentChoices();  // none | icp | landmarks | landmarks+icp
const std::vector<Choice<OrbifoldType>>& OrbifoldChoices();  // 442 | 2222
const std::vector<Choice<LandmarkGuidance>>& LandmarkGuidanceChoices();
const std::vector<Choice<TutteWeights>>&
TutteWeightChoices();  // HOT: mean-value | cotangent | uniform

}  // namespace libmatch
