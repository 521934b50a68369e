#include "pivotplan/collision/planning_scene.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "pivotplan/common/error.hpp"

namespace pivotplan {

bool sameShape(const Shape& a, const Shape& b) {
  return a.type == b.type && a.size == b.size && a.radius == b.radius && a.length == b.length &&
         a.mesh_path == b.mesh_path && a.scale == b.scale;
}

double Obstacle::topZ() const {
  const Eigen::Matrix3d& R = X_WS.linear();
  const double z = X_WS.translation().z();
  switch (shape.type) {
    case Shape::Type::Box:  // half extent of the world AABB along z
      return z + 0.5 * (std::abs(R(2, 0)) * shape.size.x() + std::abs(R(2, 1)) * shape.size.y() +
                        std::abs(R(2, 2)) * shape.size.z());
    case Shape::Type::Sphere: return z + shape.radius;
    case Shape::Type::Cylinder: {  // axis z_S: disc rims and the axis' extent
      const double c = std::abs(R(2, 2));
      return z + 0.5 * shape.length * c + shape.radius * std::sqrt(std::max(0.0, 1.0 - c * c));
    }
    case Shape::Type::Capsule: return z + 0.5 * shape.length * std::abs(R(2, 2)) + shape.radius;
    case Shape::Type::Mesh: break;
  }
  throw InputError("obstacle '" + name +
                   "': the top of a mesh obstacle is not known before the "
                   "mesh is loaded");
}

void Obstacle::validate() const {
  if (name.empty()) throw InputError("obstacle: empty name");
  shape.validate("obstacle '" + name + "'");
  if (!X_WS.matrix().allFinite())
    throw InputError("obstacle '" + name + "': pose X_WS has a non-finite entry");
  validatePosition(X_WS.translation(), "obstacle '" + name + "'", "pose X_WS position");
  const Eigen::Matrix3d R = X_WS.linear();
  if (!(R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-6) || R.determinant() < 0)
    throw InputError("obstacle '" + name +
                     "': pose X_WS is not a rigid transform (its rotation "
                     "is not orthonormal with determinant +1)");
}

PlanningScene::PlanningScene(std::vector<Obstacle> obstacles, Eigen::VectorXd robot_state) {
  std::set<std::string> seen;
  for (const Obstacle& o : obstacles) {
    o.validate();
    if (!seen.insert(o.name).second)
      throw InputError("planning scene: duplicate obstacle name '" + o.name + "'");
  }
  obstacles_ = std::move(obstacles);
  if (robot_state.size() > 0) setRobotState(robot_state);
}

int PlanningScene::find(const std::string& name) const {
  for (std::size_t i = 0; i < obstacles_.size(); ++i)
    if (obstacles_[i].name == name) return static_cast<int>(i);
  return -1;
}

const Obstacle& PlanningScene::obstacle(const std::string& name) const {
  const int i = find(name);
  if (i < 0) {
    std::string names;
    for (const auto& o : obstacles_) names += (names.empty() ? "" : ", ") + o.name;
    throw InputError("planning scene has no obstacle '" + name + "'; obstacles: " + names);
  }
  return obstacles_[i];
}

void PlanningScene::addObstacle(const Obstacle& o) {
  o.validate();
  if (hasObstacle(o.name))
    throw InputError("planning scene: an obstacle named '" + o.name + "' exists already");
  obstacles_.push_back(o);
  ++version_;
}

void PlanningScene::moveObstacle(const std::string& name, const Eigen::Isometry3d& X_WS) {
  Obstacle moved = obstacle(name);
  moved.X_WS = X_WS;
  moved.validate();
  obstacles_[find(name)] = moved;
  ++version_;
}

void PlanningScene::removeObstacle(const std::string& name) {
  obstacle(name);  // throws naming the obstacles if absent
  obstacles_.erase(obstacles_.begin() + find(name));
  ++version_;
}

void PlanningScene::setRobotState(const Eigen::VectorXd& q) {
  for (Eigen::Index i = 0; i < q.size(); ++i)
    if (!std::isfinite(q[i]))
      throw InputError("planning scene: robot state q[" + std::to_string(i) + "] is not finite");
  robot_state_ = q;
  ++version_;
}

void PlanningScene::apply(const SceneDiff& diff) {
  PlanningScene next = *this;  // all or nothing
  for (const std::string& name : diff.removed) next.removeObstacle(name);
  for (const Obstacle& o : diff.added) next.addObstacle(o);
  if (diff.robot_state.size() > 0) next.setRobotState(diff.robot_state);
  next.version_ = version_ + 1;
  *this = std::move(next);
}

}  // namespace pivotplan
