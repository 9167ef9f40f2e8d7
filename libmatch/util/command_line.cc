#include "libmatch/util/command_line.h"

#include "libmatch/util/error.h"
#include "libmatch/util/parse.h"

namespace libmatch {

std::string CommandLine::Value() {
  if (index_ + 1 >= argc_) throw InputError("option " + arg() + " needs a value");
  return argv_[++index_];
}

int CommandLine::IntValue(int min, int max) { return ParseInt(Value(), arg(), min, max); }

double CommandLine::NumberValue(double min, double max) {
  return ParseNumber(Value(), arg(), min, max);
}

}  // namespace libmatch
