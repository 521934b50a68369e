#include "pivotplan/model/kinematics.hpp"

#include <cmath>
#include <string>

#include "pivotplan/common/error.hpp"

namespace pivotplan {

KinematicsData::KinematicsData(const RobotModel& model)
    : dof(model.dof()),
      X_WB(model.numBodies(), Eigen::Isometry3d::Identity()),
      axis_W(model.dof(), Eigen::Vector3d::UnitZ()),
      p_WJ(model.dof(), Eigen::Vector3d::Zero()),
      dof_type(model.dof(), JointType::Revolute),
      q(Eigen::VectorXd::Zero(model.dof())) {
  for (const Body& b : model.bodies())
    if (b.dof >= 0) dof_type[b.dof] = b.joint_type;
}

void checkConfiguration(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (q.size() != model.dof())
    throw InputError("q has " + std::to_string(q.size()) + " entries, the model has " +
                     std::to_string(model.dof()) + " dofs");
  for (Eigen::Index i = 0; i < q.size(); ++i)
    if (!std::isfinite(q[i]))
      throw InputError("q[" + std::to_string(i) + "] (joint '" + model.joints()[i].name +
                       "') is not finite");
}

int firstOutsideLimits(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                       double tolerance) {
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const JointInfo& j = model.joints()[i];
    if (!(q[i] >= j.lower - tolerance && q[i] <= j.upper + tolerance)) return static_cast<int>(i);
  }
  return -1;
}

namespace {
// Motion of a joint about/along a unit axis, composed on the right of X (in place).
inline void applyJoint(Eigen::Isometry3d& X, JointType type, const Eigen::Vector3d& axis,
                       double value) {
  switch (type) {
    case JointType::Revolute:
    case JointType::Continuous:
      X.linear() = X.linear() * Eigen::AngleAxisd(value, axis).toRotationMatrix();
      break;
    case JointType::Prismatic: X.translation() += X.linear() * (axis * value); break;
    case JointType::Fixed: break;
  }
}
}  // namespace

void forwardKinematics(const RobotModel& model, KinematicsData& data,
                       const Eigen::Ref<const Eigen::VectorXd>& q) {
  const auto& bodies = model.bodies();
  data.q = q;
  data.X_WB[0] = bodies[0].X_PJ;
  for (std::size_t i = 1; i < bodies.size(); ++i) {
    const Body& b = bodies[i];
    Eigen::Isometry3d& X = data.X_WB[i];
    X = data.X_WB[b.parent] * b.X_PJ;  // joint frame J in W
    if (b.dof >= 0) {
      data.axis_W[b.dof] = X.linear() * b.axis_J;
      data.p_WJ[b.dof] = X.translation();
      applyJoint(X, b.joint_type, b.axis_J, q[b.dof]);
    } else if (b.joint_type != JointType::Fixed) {
      applyJoint(X, b.joint_type, b.axis_J, b.frozen_value);
    }
  }
}

void linearJacobianWorld(const RobotModel& model, const KinematicsData& data, int b,
                         const Eigen::Vector3d& p_WP,
                         Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> Jv) {
  Jv.setZero();
  for (int k : model.supportingBodies(b)) {
    const int j = model.bodies()[k].dof;
    const Eigen::Vector3d& z = data.axis_W[j];
    if (data.dof_type[j] == JointType::Prismatic)
      Jv.col(j) = z;
    else
      Jv.col(j) = z.cross(p_WP - data.p_WJ[j]);
  }
}

void pointJacobianWorld(const RobotModel& model, const KinematicsData& data, int b,
                        const Eigen::Vector3d& p_WP, Eigen::Ref<Matrix6Xd> J) {
  J.setZero();
  for (int k : model.supportingBodies(b)) {
    const int j = model.bodies()[k].dof;
    const Eigen::Vector3d& z = data.axis_W[j];
    if (data.dof_type[j] == JointType::Prismatic) {
      J.col(j).head<3>() = z;
    } else {
      J.col(j).head<3>() = z.cross(p_WP - data.p_WJ[j]);
      J.col(j).tail<3>() = z;
    }
  }
}

void pointJacobian(const RobotModel& model, const KinematicsData& data, int b,
                   const Eigen::Vector3d& p_BP, Eigen::Ref<Matrix6Xd> J) {
  pointJacobianWorld(model, data, b, data.X_WB[b] * p_BP, J);
}

}  // namespace pivotplan
