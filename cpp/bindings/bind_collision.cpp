#include "bindings.hpp"

namespace py = pybind11;

namespace pivotplan::bindings {
void bind_collision(py::module_& m) { (void)m; }
}  // namespace pivotplan::bindings
