#include "pivotplan/model/robot_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pivotplan/common/constants.hpp"
#include "pivotplan/common/error.hpp"

namespace pivotplan {

const char* to_string(JointType type) {
  switch (type) {
    case JointType::Fixed: return "fixed";
    case JointType::Revolute: return "revolute";
    case JointType::Continuous: return "continuous";
    case JointType::Prismatic: return "prismatic";
  }
  return "?";
}

namespace {

std::string closeNames(const std::unordered_map<std::string, int>& index) {
  std::vector<std::string> names;
  for (const auto& kv : index) names.push_back(kv.first);
  std::sort(names.begin(), names.end());
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < 40; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > 40) out += ", ...";
  return out;
}

}  // namespace

Eigen::Matrix3d closingFrame(const Eigen::Vector3d& pivot_axis_T) {
  const double n = pivot_axis_T.norm();
  if (!pivot_axis_T.allFinite() || !(n > 0.0))
    throw InputError(
        "ModelOptions.pivot_axis_T (the closing axis) must be a non-zero finite "
        "vector");
  const Eigen::Vector3d x = pivot_axis_T / n, z = Eigen::Vector3d::UnitZ();
  if (std::abs(x.dot(z)) > 1e-6)
    throw InputError(
        "ModelOptions.pivot_axis_T (the closing axis) must be perpendicular to the "
        "tool frame's approach axis z_T, got [" +
        std::to_string(x.x()) + ", " + std::to_string(x.y()) + ", " + std::to_string(x.z()) + "]");
  Eigen::Matrix3d R;
  R.col(0) = (x - x.dot(z) * z).normalized();
  R.col(2) = z;
  R.col(1) = z.cross(R.col(0));
  return R;
}

int RobotModel::bodyIndex(const std::string& name) const {
  auto it = body_index_.find(name);
  if (it == body_index_.end())
    throw InputError("unknown frame '" + name + "' in model '" + source_ +
                     "'; frames are: " + closeNames(body_index_));
  return it->second;
}

int RobotModel::jointIndex(const std::string& name) const {
  for (int i = 0; i < dof(); ++i)
    if (joints_[i].name == name) return i;
  std::string names;
  for (const auto& j : joints_) names += (names.empty() ? "" : ", ") + j.name;
  throw InputError("unknown joint '" + name + "'; joints are: " + names);
}

bool RobotModel::dofMovesBody(int dof_index, int b) const {
  for (int k : supports_.at(b))
    if (bodies_[k].dof == dof_index) return true;
  return false;
}

Eigen::VectorXd RobotModel::lowerLimits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[i].lower;
  return v;
}
Eigen::VectorXd RobotModel::upperLimits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[i].upper;
  return v;
}
Eigen::VectorXd RobotModel::velocityLimits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[i].velocity_limit;
  return v;
}

std::vector<int> RobotModel::fingerBodies() const {
  std::vector<int> out;
  for (int b = 0; b < numBodies(); ++b)
    for (const std::string& fj : options_.finger_joints)
      if (bodies_[b].joint_name == fj) out.push_back(b);
  return out;
}

void RobotModel::setGripperOpening(double opening) {
  if (!std::isfinite(opening) || opening < 0.0 || opening > options_.max_gripper_opening)
    throw InputError("gripper opening " + std::to_string(opening) + " m is outside [0, " +
                     std::to_string(options_.max_gripper_opening) + "]");
  options_.gripper_opening = opening;
  finalize();
}

void RobotModel::attachObject(const ObjectModel& object) {
  object.validate("attached object");
  if (object.width > options_.max_gripper_opening)
    throw InputError("attached object '" + object.name + "'.width: must be in [0, " +
                     std::to_string(options_.max_gripper_opening) + "] m, got " +
                     std::to_string(object.width));
  if (hasBody(object.name) && bodyIndex(object.name) != object_body_)
    throw InputError("attached object name '" + object.name + "' is already a link name");
  detachObject();
  object_ = object;
  Body b;
  b.name = object.name;
  b.parent = tip_body_;
  b.joint_name = options_.pivot_joint;
  b.joint_type = JointType::Continuous;
  b.X_PJ = Eigen::Isometry3d::Identity();
  b.X_PJ.linear() = closingFrame();  // O's x axis is the closing axis, for any tool frame
  b.axis_J = Eigen::Vector3d::UnitX();
  b.dof = robot_dof_;
  object_body_ = static_cast<int>(bodies_.size());
  body_index_[b.name] = object_body_;
  bodies_.push_back(b);
  JointInfo j;
  j.name = options_.pivot_joint;
  j.type = JointType::Continuous;
  j.lower = -kInf;
  j.upper = kInf;
  j.velocity_limit = options_.pivot_velocity_limit;
  j.body = object_body_;
  joints_.push_back(j);
  if (object.width > 0.0) options_.gripper_opening = object.width;
  finalize();
}

void RobotModel::detachObject() {
  if (object_body_ < 0) return;
  body_index_.erase(bodies_[object_body_].name);
  bodies_.erase(bodies_.begin() + object_body_);
  joints_.resize(robot_dof_);
  object_body_ = -1;
  object_ = ObjectModel{};
  finalize();
}

const ObjectModel& RobotModel::object() const {
  if (object_body_ < 0) throw InputError("no object is attached");
  return object_;
}

void RobotModel::finalize() {
  const double half = 0.5 * options_.gripper_opening;
  for (Body& b : bodies_) {
    b.frozen_value = 0.0;
    for (const std::string& fj : options_.finger_joints)
      if (b.joint_name == fj) b.frozen_value = half;
  }
  base_dof_.assign(joints_.size(), 0);
  for (std::size_t i = 0; i < joints_.size(); ++i)
    for (const auto& name : options_.base_joints)
      if (joints_[i].name == name) base_dof_[i] = 1;
  supports_.assign(bodies_.size(), {});
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    for (int k = static_cast<int>(i); k >= 0; k = bodies_[k].parent)
      if (bodies_[k].dof >= 0) supports_[i].push_back(k);
    std::reverse(supports_[i].begin(), supports_[i].end());
  }
  geometries_ = link_geometries_;
  if (object_body_ >= 0) {
    CollisionGeometry g;
    g.body = object_body_;
    g.name = object_.name;
    g.shape = object_.shape;
    g.X_BS = object_.X_OS;
    geometries_.push_back(g);
  }
}

}  // namespace pivotplan

namespace pivotplan {
bool RobotModel::isBaseDof(int i) const { return i >= 0 && i < dof() && base_dof_[i]; }
}  // namespace pivotplan
