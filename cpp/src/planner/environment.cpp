#include "pivotplan/planner/environment.hpp"

#include "pivotplan/common/error.hpp"

namespace pivotplan {

int Environment::find(const std::string& name) const {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].name == name) return static_cast<int>(i);
  return -1;
}

void Environment::validate() const {
  for (const auto& o : objects) {
    o.shape.validate("environment object '" + o.name + "'");
    if (!o.X_WS.matrix().allFinite())
      throw InputError("environment object '" + o.name + "': pose is not finite");
  }
}

}  // namespace pivotplan
