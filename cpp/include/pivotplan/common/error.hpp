// Errors thrown at the API edge (never on the real-time path).
#pragma once
#include <stdexcept>
#include <string>

namespace pivotplan {

/// Bad input: a file, field, link, index or value that the caller got wrong. The message names
/// it. Derives from std::invalid_argument, so the Python bindings raise ValueError.
class InputError : public std::invalid_argument {
 public:
  explicit InputError(const std::string& what) : std::invalid_argument(what) {}
};

}  // namespace pivotplan
