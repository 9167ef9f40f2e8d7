// SIGINT/SIGTERM as a request to stop: the programs that run for long (match, match-batch) finish
// their current step, leave a checkpoint and end.
#pragma once

#include <csignal>

namespace libmatch {

// Installs handlers for SIGINT and SIGTERM and returns the flag they set (0 until a signal).
const volatile std::sig_atomic_t* StopOnSignals();

// The signal that set the flag (0 when none).
int StopSignal();

}  // namespace libmatch
