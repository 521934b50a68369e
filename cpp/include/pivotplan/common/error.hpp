// Errors thrown at the API edge (never on the real-time path).
#pragma once
#include <cstdio>
#include <stdexcept>
#include <string>

namespace pivotplan {

/// Bad input: a file, field, link, index or value that the caller got wrong. The message names
/// it. Derives from std::invalid_argument, so the Python bindings raise ValueError.
class InputError : public std::invalid_argument {
 public:
  explicit InputError(const std::string& what) : std::invalid_argument(what) {}
};

/// A number for a message, as "%g" writes it: 1e+308 rather than std::to_string's 309 digits.
inline std::string formatNumber(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

/// Throws InputError("<owner>.<field>: must be <rule>, got <value>") unless `ok`: the one shape of
/// a parameter-struct check at the API edge.
inline void requireField(bool ok, const char* owner, const char* field, const char* rule,
                         double value) {
  if (!ok)
    throw InputError(std::string(owner) + "." + field + ": must be " + rule + ", got " +
                     std::to_string(value));
}

}  // namespace pivotplan
