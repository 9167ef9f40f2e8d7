// The programs' argument loop: options are taken one at a time, an option's value is the argument
// after it, and a missing or malformed value is an InputError that names the option.
//
//   for (CommandLine args(argc, argv); args.Next();) {
//     if (args.Is("--output")) output = args.Value();
//     else if (args.Is("--threads")) threads = args.IntValue(1, kMaxThreads);
//     else throw InputError("unknown option " + args.arg());
//   }
#pragma once

#include <limits>
#include <string>

namespace libmatch {

class CommandLine {
 public:
  CommandLine(int argc, char** argv) : argc_(argc), argv_(argv) {}

  // Moves to the next argument; false after the last one.
  bool Next() {
    option_ = ++index_;
    return index_ < argc_;
  }
  // The current argument (an option name, or a positional argument).
  std::string arg() const { return argv_[option_]; }
  bool Is(const char* name) const { return arg() == name; }

  // Consumes the next argument as a value of the current option (an option may take several);
  // throws "option --x needs a value" when there is none.
  std::string Value();
  // The same, parsed strictly (util/parse.h) with the option's name in any error.
  int IntValue(int min = std::numeric_limits<int>::min(),
               int max = std::numeric_limits<int>::max());
  double NumberValue(double min = -std::numeric_limits<double>::max(),
                     double max = std::numeric_limits<double>::max());

 private:
  const int argc_;
  char** const argv_;
  int index_ = 0;   // the last argument consumed; argv_[0] is the program
  int option_ = 0;  // the current option
};

}  // namespace libmatch
