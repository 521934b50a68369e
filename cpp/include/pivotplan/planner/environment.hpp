// The static environment the planner avoids: named collision shapes in the world.
#pragma once
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "pivotplan/model/shape.hpp"

namespace pivotplan {

/// A static obstacle: shape S at pose X_WS in the world.
struct EnvironmentObject {
  std::string name;
  Shape shape;
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
};

struct Environment {
  std::vector<EnvironmentObject> objects;
  /// Index of an object by name, -1 if absent.
  int find(const std::string& name) const;
  /// Throws InputError naming the object on a bad shape or non-finite pose.
  void validate() const;
};

}  // namespace pivotplan
