#include "libmatch/util/parse.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace libmatch {

bool TryParseInteger(const std::string& token, long long* value) {
  if (token.empty()) return false;
  const char* s = token.c_str();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s, &end, 10);
  if (end == s || *end != '\0' || errno == ERANGE) return false;
  *value = v;
  return true;
}

bool TryParseDouble(const std::string& token, double* value) {
  if (token.empty()) return false;
  const char* s = token.c_str();
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  if (end == s || *end != '\0') return false;
  *value = v;
  return true;
}

long long ParseInteger(const std::string& text, const std::string& what, long long min,
                       long long max) {
  long long v = 0;
  const bool ok = TryParseInteger(text, &v);
  if (!ok || v < min || v > max) {
    std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
    if (max == std::numeric_limits<long long>::max()) range = "≥ " + std::to_string(min);
    throw InputError(what + ": expected an integer " + range + ", got '" + text + "'");
  }
  return v;
}

int ParseInt(const std::string& text, const std::string& what, int min, int max) {
  return static_cast<int>(ParseInteger(text, what, min, max));
}

double ParseNumber(const std::string& text, const std::string& what, double min, double max) {
  double v = 0;
  if (!TryParseDouble(text, &v) || !std::isfinite(v))
    throw InputError(what + ": expected a finite number, got '" + text + "'");
  if (v < min || v > max) {
    std::ostringstream m;
    m << what << ": " << text << " is outside [" << min << ", " << max << "]";
    throw InputError(m.str());
  }
  return v;
}

std::vector<int> ParseIntList(const std::string& text, const std::string& what, int min, int max) {
  std::vector<int> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(ParseInt(item, what, min, max));
  if (out.empty() || (!text.empty() && text.back() == ','))
    throw InputError(what + ": expected a comma-separated list of integers, got '" + text + "'");
  return out;
}

}  // namespace libmatch
