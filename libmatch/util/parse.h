// Strict parsing of the numbers and names that come from command lines and files.
//
// One rule for every program and reader: a number is the whole text (no trailing junk), is range
// checked and never wraps or truncates (99999999999 is refused, not read as 1215752191), and a
// floating-point value from an option is finite. Errors are InputError "WHAT: why", where WHAT
// names the option or field ("--width", "iterations.max", "mesh.off:12").
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "libmatch/util/error.h"

namespace libmatch {

// Whole-token conversions for readers that format their own errors. false on junk, an empty
// token, or (integers) a value outside long long. Doubles accept what strtod accepts ("nan",
// "inf", "1e999" → inf); callers decide about non-finite values.
bool TryParseInteger(const std::string& token, long long* value);
bool TryParseDouble(const std::string& token, double* value);

// Throwing conversions for options and config fields: an integer in [min, max]; a finite number
// in [min, max].
long long ParseInteger(const std::string& text, const std::string& what,
                       long long min = std::numeric_limits<long long>::min(),
                       long long max = std::numeric_limits<long long>::max());
int ParseInt(const std::string& text, const std::string& what,
             int min = std::numeric_limits<int>::min(), int max = std::numeric_limits<int>::max());
double ParseNumber(const std::string& text, const std::string& what,
                   double min = -std::numeric_limits<double>::max(),
                   double max = std::numeric_limits<double>::max());
// "a,b,c" → integers, each in [min, max].
std::vector<int> ParseIntList(const std::string& text, const std::string& what, int min, int max);

// A named choice: the one table that maps option text to an enum value and back, shared by the
// config reader, the programs and their help texts. Adding a value is one line in its table.
template <typename E>
struct Choice {
  const char* name;
  E value;
};

template <typename E>
std::string ChoiceList(const std::vector<Choice<E>>& choices, const char* separator = " | ") {
  std::string list;
  for (const Choice<E>& c : choices) list += (list.empty() ? "" : separator) + std::string(c.name);
  return list;
}

template <typename E>
E ParseChoice(const std::string& text, const std::string& what,
              const std::vector<Choice<E>>& choices) {
  for (const Choice<E>& c : choices)
    if (text == c.name) return c.value;
  throw InputError(what + ": must be one of " + ChoiceList(choices, ", ") + ", got '" + text + "'");
}

template <typename E>
const char* ChoiceName(E value, const std::vector<Choice<E>>& choices) {
  for (const Choice<E>& c : choices)
    if (c.value == value) return c.name;
  return "?";
}

}  // namespace libmatch
