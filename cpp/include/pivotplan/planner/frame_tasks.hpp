// Cartesian goals of a frame F (a link, the tool frame, the grasped object): position,
// orientation, pose, and axis alignment (orientation free about one axis).
#pragma once
#include <string>

#include <Eigen/Geometry>

#include "pivotplan/planner/task.hpp"

namespace pivotplan {

/// Proportional gain and velocity caps shared by the Cartesian goals.
struct CartesianGains {
  double gain = 6.0;                 ///< Error -> velocity gain [1/s].
  double max_linear_velocity = 0.25; ///< Cap on the commanded speed of the point [m/s].
  double max_angular_velocity = 0.6; ///< Cap on the commanded angular speed [rad/s].
  double position_tolerance = 2e-3;  ///< Reached when the position error is below [m].
  double angle_tolerance = 1e-2;     ///< Reached when the angle error is below [rad].
};

/// Drives point P of frame F (p_FP in F) to p_WGoal: 3 rows, v = gain * error, capped.
class PositionTask : public Task {
 public:
  PositionTask(int frame, const Eigen::Vector3d& p_WGoal, const CartesianGains& gains = {},
               const Eigen::Vector3d& p_FP = Eigen::Vector3d::Zero());
  int rows() const override { return 3; }
  void compute(const StepContext& ctx, Eigen::Ref<Eigen::MatrixXd> J,
               Eigen::Ref<Eigen::VectorXd> v) override;
  bool reached(const StepContext& ctx) const override;
  double error(const StepContext& ctx) const override;
  std::string name() const override { return "position"; }
  void setGoal(const Eigen::Vector3d& p_WGoal) { p_WGoal_ = p_WGoal; }
  const Eigen::Vector3d& goal() const { return p_WGoal_; }

 private:
  int frame_;
  Eigen::Vector3d p_WGoal_, p_FP_;
  CartesianGains gains_;
  Matrix6Xd Jbuf_;
};

/// Drives the orientation of F to R_WGoal: 3 rows on the angular velocity,
/// v = gain * log(R_WGoal R_WF^T), capped.
class OrientationTask : public Task {
 public:
  OrientationTask(int frame, const Eigen::Matrix3d& R_WGoal, const CartesianGains& gains = {});
  int rows() const override { return 3; }
  void compute(const StepContext& ctx, Eigen::Ref<Eigen::MatrixXd> J,
               Eigen::Ref<Eigen::VectorXd> v) override;
  bool reached(const StepContext& ctx) const override;
  double error(const StepContext& ctx) const override;
  std::string name() const override { return "orientation"; }

 private:
  int frame_;
  Eigen::Matrix3d R_WGoal_;
  CartesianGains gains_;
  Matrix6Xd Jbuf_;
};

/// Aligns axis a_F of frame F with the world direction d_W (2 rows: the angular velocity
/// normal to the axis, v = gain * a_W x d_W, capped); the rotation about the axis stays free.
/// Used for free pivot angles (the closing axis is constrained, the angle about it is not) and
/// for the pivot's verticality (the grasp-point-to-CoG direction aligned with gravity).
class AxisAlignTask : public Task {
 public:
  AxisAlignTask(int frame, const Eigen::Vector3d& a_F, const Eigen::Vector3d& d_W,
                const CartesianGains& gains = {}, std::string label = "axis");
  int rows() const override { return 2; }
  void compute(const StepContext& ctx, Eigen::Ref<Eigen::MatrixXd> J,
               Eigen::Ref<Eigen::VectorXd> v) override;
  bool reached(const StepContext& ctx) const override;
  /// The angle between the axis and the direction [rad].
  double error(const StepContext& ctx) const override;
  std::string name() const override { return label_; }

 private:
  int frame_;
  Eigen::Vector3d a_F_, d_W_;
  CartesianGains gains_;
  std::string label_;
  Matrix6Xd Jbuf_;
};

/// Drives joint positions toward targets (rows: one per listed dof), v = gain * error, capped.
class JointTask : public Task {
 public:
  /// dofs and targets [rad or m] of equal length; gain [1/s]; max_velocity [rad/s or m/s].
  JointTask(std::vector<int> dofs, Eigen::VectorXd targets, double gain = 4.0,
            double max_velocity = 1.0, double tolerance = 1e-3);
  int rows() const override { return static_cast<int>(dofs_.size()); }
  void compute(const StepContext& ctx, Eigen::Ref<Eigen::MatrixXd> J,
               Eigen::Ref<Eigen::VectorXd> v) override;
  bool reached(const StepContext& ctx) const override;
  double error(const StepContext& ctx) const override;
  std::string name() const override { return "joint"; }

 private:
  std::vector<int> dofs_;
  Eigen::VectorXd targets_;
  double gain_, max_velocity_, tolerance_;
};

/// The pivot constraint: while an object is held, keep c = R_WO p_OCog (grasp point -> CoG)
/// aligned with gravity, i.e. drive acos(c.g / |c||g|) to 0. An AxisAlignTask on the object
/// frame with a_F = p_OCog / |p_OCog| and d_W = g / |g|, meant with a high weight.
AxisAlignTask makePivotVerticalTask(const RobotModel& model, const CartesianGains& gains,
                                    const Eigen::Vector3d& g_W = Eigen::Vector3d(0, 0, -9.81));

/// The angle between c = R_WO p_OCog and gravity at the current kinematics [rad].
double pivotVerticalityError(const RobotModel& model, const KinematicsData& data,
                             const Eigen::Vector3d& g_W = Eigen::Vector3d(0, 0, -9.81));

}  // namespace pivotplan
