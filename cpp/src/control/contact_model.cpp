#include "pivotplan/control/contact_model.hpp"

#include <string>

#include "pivotplan/common/error.hpp"

namespace pivotplan {

void validatePad(const PadParams& pad, const char* where) {
  const std::string w(where);
  if (!(pad.delta > 0) || !std::isfinite(pad.delta))
    throw InputError(w + ".delta: must be finite and > 0, got " + std::to_string(pad.delta));
  if (!(pad.gamma > 0 && pad.gamma < 1))
    throw InputError(w + ".gamma: must be in (0, 1), got " + std::to_string(pad.gamma));
  if (!(pad.k > 0))
    throw InputError(w + ".k: must be > 0 (or inf), got " + std::to_string(pad.k));
}

}  // namespace pivotplan
