#include "libmatch/driver/level_config.h"

#include <algorithm>

namespace libmatch {
namespace {

// Where a coarse level's compressed schedules end: the first 2/3 of its iterations.
int CompressedSpan(int iterations) { return std::max(2, 2 * iterations / 3); }

// The schedule over CompressedSpan(iterations): a delayed ramp (from > 0) keeps its share of the
// span before and in the ramp.
Schedule Compressed(Schedule s, int iterations) {
  if (s.kind == Schedule::Kind::kConstant) return s;
  const int cap = CompressedSpan(iterations);
  const int span = s.from + s.ramp_iterations;
  if (span <= cap) return s;
  s.from = static_cast<int>(static_cast<long long>(s.from) * cap / span);
  s.ramp_iterations = std::max(1, std::min(s.ramp_iterations, cap - s.from));
  return s;
}

Schedule AtEnd(const Schedule& s) { return Schedule::Constant(s.end); }

}  // namespace

MatchConfig LevelConfig(const MatchConfig& config, int level) {
  MatchConfig c = config;
  const std::vector<int>& iterations = config.multiscale.iterations;
  c.max_iterations = iterations.empty() ? (level == 0 ? 40 : 10) : iterations.at(level);
  // Soft landmark anchors: multiscale.landmark_weight on the coarser levels, energy.landmark_weight
  // (as in a single-level run) on the full meshes.
  if (level < static_cast<int>(config.multiscale.levels.size()))
    c.landmark_weight = config.multiscale.landmark_weight;
  if (level == 0) {
    c.beta = Compressed(c.beta, c.max_iterations);
    c.gamma = Compressed(c.gamma, c.max_iterations);
    c.eta = Compressed(c.eta, c.max_iterations);
    // The final solver stage no later than where the compressed schedules end (2/3 of the level).
    if (c.solver_final_stage.from > 0)
      c.solver_final_stage.from =
          std::min(c.solver_final_stage.from, CompressedSpan(c.max_iterations));
  } else {
    c.beta = AtEnd(c.beta);
    c.gamma = AtEnd(c.gamma);
    c.eta = AtEnd(c.eta);
    if (c.solver_final_stage.from > 0) c.solver_final_stage.from = 0;
  }
  return c;
}

}  // namespace libmatch
