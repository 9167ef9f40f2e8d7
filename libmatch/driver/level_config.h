// The per-level configuration of a multiscale run (config key multiscale, docs/multiscale.md).
#pragma once

#include "libmatch/driver/config.h"

namespace libmatch {

// The config level `level` (0 = coarsest, config.multiscale.levels.size() = the full meshes) runs
// with: iterations.max = its multiscale.iterations entry; at the coarsest level every ramped
// schedule compressed to reach its end value after 2/3 of those iterations; at every later level
// each schedule constant at its end value (the last level starts at the final β); soft landmark
// anchors of weight multiscale.landmark_weight on the coarser levels, energy.landmark_weight on
// the full meshes.
MatchConfig LevelConfig(const MatchConfig& config, int level);

}  // namespace libmatch
