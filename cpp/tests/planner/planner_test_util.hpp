#pragma once
#include <string>

#include "pivotplan/model/default_robot.hpp"
#include "pivotplan/planner/motion_planner.hpp"

namespace pivotplan::test {

inline RobotModel robot() {
  return DefaultRobot::load(std::string(PIVOTPLAN_DATA_DIR) + "/urdf/donbot.urdf");
}

/// Base at the origin, the arm folded with the gripper pointing down in front of the robot.
inline Eigen::VectorXd startQ(const RobotModel& m) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.dof());
  q.segment(3, 6) << 0.0, -1.9, 1.9, -M_PI / 2, -M_PI / 2, 0.0;  // z_T points down
  return q;
}

inline ObjectModel bottle() {
  ObjectModel o;
  o.name = "bottle";
  o.mass = 0.5;
  o.mu = 0.5;
  o.p_OCog = Eigen::Vector3d(0, 0, 0.08);
  o.shape = Shape::cylinder(0.03, 0.2);
  o.X_OS.translation() = Eigen::Vector3d(0, 0, 0.07);
  o.width = 0.06;
  return o;
}

inline Obstacle box(const std::string& name, Eigen::Vector3d size, Eigen::Vector3d center) {
  Obstacle o;
  o.name = name;
  o.shape = Shape::box(size.x(), size.y(), size.z());
  o.X_WS.translation() = center;
  return o;
}

inline PlanningScene floorOnly() {
  return PlanningScene({box("floor", {10, 10, 0.02}, {0, 0, -0.01})});
}

inline Trajectory emptyTrajectory(const RobotModel& m) {
  Trajectory t;
  for (const auto& j : m.joints()) t.joint_names.push_back(j.name);
  return t;
}

}  // namespace pivotplan::test
