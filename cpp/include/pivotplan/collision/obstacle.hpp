// An obstacle of the planning scene: a named collision shape at a pose in the world. The one
// obstacle type of C++ and Python (static furniture and the items standing in the world alike).
#pragma once
#include <string>

#include <Eigen/Geometry>

#include "pivotplan/model/shape.hpp"

namespace pivotplan {

struct Obstacle {
  std::string name;
  Shape shape;
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();  ///< Pose of the shape frame S in W.

  /// Height of the highest point of the shape in W [m] (its world AABB's top for a box,
  /// cylinder, capsule or sphere in any orientation; meshes: throws InputError, their extent
  /// needs the loaded mesh).
  double topZ() const;
  /// Throws InputError naming the obstacle on an empty name, a bad shape (Shape::validate), a
  /// non-finite or non-rigid pose, or a position beyond +-kMaxCoordinate (shape.hpp).
  void validate() const;
};

/// True if a and b describe the same geometry (type, dimensions, mesh file and scale).
bool sameShape(const Shape& a, const Shape& b);

}  // namespace pivotplan
