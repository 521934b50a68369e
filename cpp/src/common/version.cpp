#include "pivotplan/common/version.hpp"

#ifndef PIVOTPLAN_VERSION
#define PIVOTPLAN_VERSION "unknown"
#endif

namespace pivotplan {
const char* version() { return PIVOTPLAN_VERSION; }
}  // namespace pivotplan
