// The input files a match configuration names, for the checks that look at all of them (missing
// files in a batch, outputs that would overwrite an input).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "libmatch/driver/config.h"

namespace libmatch {

// Every input-file field as (key, path), in a fixed order; unset ones have an empty path.
std::vector<std::pair<std::string, std::string>> ConfigInputFiles(const MatchConfig& config);

}  // namespace libmatch
