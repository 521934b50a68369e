// Library version (taken from pyproject.toml at configure time).
#pragma once

namespace pivotplan {
/// The version string of the library, e.g. "0.1.0".
const char* version();
}  // namespace pivotplan
