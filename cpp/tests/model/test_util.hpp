#pragma once
#include <random>
#include <string>

#include <Eigen/Core>

#include "pivotplan/model/default_robot.hpp"
#include "pivotplan/model/robot_model.hpp"

namespace pivotplan::test {

inline std::string dataFile(const std::string& name) {
  return std::string(PIVOTPLAN_DATA_DIR) + "/" + name;
}
inline RobotModel defaultRobot() { return DefaultRobot::load(dataFile("urdf/donbot.urdf")); }

/// A random configuration within the limits (continuous joints in [-pi, pi], wide prismatic
/// base joints in [-2, 2] m).
inline Eigen::VectorXd randomQ(const RobotModel& model, std::mt19937& rng) {
  Eigen::VectorXd q(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    double lo = model.joints()[i].lower, hi = model.joints()[i].upper;
    if (!std::isfinite(lo)) lo = -M_PI;
    if (!std::isfinite(hi)) hi = M_PI;
    lo = std::max(lo, -2.0 * M_PI);
    hi = std::min(hi, 2.0 * M_PI);
    if (model.joints()[i].type == JointType::Prismatic) {
      lo = std::max(lo, -2.0);
      hi = std::min(hi, 2.0);
    }
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

inline ObjectModel testObject() {
  ObjectModel o;
  o.mass = 0.5;
  o.mu = 0.5;
  o.p_OCog = Eigen::Vector3d(0.0, 0.01, 0.08);
  o.shape = Shape::box(0.06, 0.06, 0.16);
  o.X_OS.translation() = Eigen::Vector3d(0, 0, 0.06);
  o.width = 0.06;
  return o;
}

}  // namespace pivotplan::test
