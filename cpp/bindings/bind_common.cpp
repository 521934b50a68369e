#include "bindings.hpp"

#include "pivotplan/common/version.hpp"

namespace py = pybind11;

namespace pivotplan::bindings {
void bind_common(py::module_& m) {
  m.def("version", &pivotplan::version, "The version of the C++ core, e.g. '0.1.0'.");
}
}  // namespace pivotplan::bindings
