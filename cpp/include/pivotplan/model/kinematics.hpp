// Forward kinematics and geometric Jacobians (pinocchio-style: model, data, q).
//
// One forward pass computes the pose of every body and, per dof, the joint axis and origin in
// the world; every Jacobian afterwards reuses them, so FK of all links plus the Jacobians of
// many frames costs one pass plus a few cross products per column. No call here allocates once
// the KinematicsData exists.
#pragma once
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "pivotplan/model/robot_model.hpp"

namespace pivotplan {

using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// Preallocated workspace for one RobotModel (sized at construction; make a new one after
/// attaching or detaching an object).
struct KinematicsData {
  explicit KinematicsData(const RobotModel& model);
  int dof = 0;
  std::vector<Eigen::Isometry3d> X_WB;  ///< Pose of every body in the world W.
  std::vector<Eigen::Vector3d> axis_W;  ///< Per dof: joint axis in W (unit).
  std::vector<Eigen::Vector3d> p_WJ;    ///< Per dof: a point on the joint axis in W [m].
  std::vector<JointType> dof_type;      ///< Per dof: joint type.
  Eigen::VectorXd q;                    ///< The configuration of the last forwardKinematics.
};

/// Checks that q has model.dof() finite entries; throws InputError naming the bad index.
void checkConfiguration(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q);

/// The first dof i < q.size() (<= model.dof()) whose q[i] lies outside its position limits by
/// more than `tolerance` [rad or m] (NaN counts as outside), or -1 if none.
int firstOutsideLimits(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                       double tolerance = 0.0);

/// Poses of all bodies for configuration q [rad, m]. Does not check q (see checkConfiguration).
void forwardKinematics(const RobotModel& model, KinematicsData& data,
                       const Eigen::Ref<const Eigen::VectorXd>& q);

/// Geometric Jacobian of point P fixed on body b, given in b's frame as p_BP [m], at the
/// configuration of the last forwardKinematics. Rows 0-2: linear velocity of P in W [m/s per
/// unit qd]; rows 3-5: angular velocity of b in W. J must be 6 x dof.
void pointJacobian(const RobotModel& model, const KinematicsData& data, int b,
                   const Eigen::Vector3d& p_BP, Eigen::Ref<Matrix6Xd> J);

/// As pointJacobian, with the point given in the world, p_WP [m] (witness points).
void pointJacobianWorld(const RobotModel& model, const KinematicsData& data, int b,
                        const Eigen::Vector3d& p_WP, Eigen::Ref<Matrix6Xd> J);

/// Linear part only (3 x dof) for a point given in the world; cheaper for distance rows.
void linearJacobianWorld(const RobotModel& model, const KinematicsData& data, int b,
                         const Eigen::Vector3d& p_WP,
                         Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> Jv);

}  // namespace pivotplan
