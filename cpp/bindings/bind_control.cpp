#include "bindings.hpp"

namespace py = pybind11;

namespace pivotplan::bindings {
void bind_control(py::module_& m) { (void)m; }
}  // namespace pivotplan::bindings
