// Error types shared by the library and the programs.
//
// InputError: the user's files or options are wrong (programs exit with kExitBadInput).
// SolveError: the input was fine but an optimisation failed (programs exit with kExitSolveFailed).
#pragma once

#include <stdexcept>
#include <string>

namespace libmatch {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitSolveFailed = 3;

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SolveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace libmatch
