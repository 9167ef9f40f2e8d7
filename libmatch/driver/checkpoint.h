// Checkpoints of a matcher run: the MatchState plus a fingerprint of the resolved configuration,
// in a text file with round-trip precision, written atomically.
#pragma once

#include <cstdint>
#include <string>

#include "libmatch/driver/matcher.h"

namespace libmatch {

// A stable 64-bit hash (FNV-1a) of a text, e.g. the resolved config.
uint64_t Fingerprint(const std::string& text);

// level: the multiscale level the state lives on (0 = the coarsest, or a single-level run). A
// level above 0 is written as format 3 (format 2 plus a `level` line); level 0 as format 2.
void SaveCheckpoint(const std::string& path, const MatchState& state, uint64_t config_fingerprint,
                    int level = 0);

// The level a checkpoint was written at (0 for format 2), from its header; throws InputError as
// LoadCheckpoint does for a missing file, another configuration or an unknown format.
int CheckpointLevel(const std::string& path, uint64_t config_fingerprint);

// Reads a checkpoint; throws InputError when it is malformed, was written for another
// configuration (fingerprint differs) or for meshes with other vertex counts, or holds a value
// no run can produce (non-finite positions, map rows off their faces, negative counters).
// target_vertices is the expected number of Ỹ and Q rows: 0 for the injective model; P rows lie on
// the target's faces, Q rows on the source's.
MatchState LoadCheckpoint(const std::string& path, uint64_t config_fingerprint, int source_vertices,
                          int source_faces, int target_vertices, int target_faces);

}  // namespace libmatch
