// Joint limits of a planner step as box bounds lb <= qd <= ub on the joint velocities [rad/s
// or m/s]. Three limits, each intersecting the bounds in turn:
//  - JointVelocityLimit: |qd| <= velocity_scale * URDF velocity limit;
//  - AccelerationLimit: |qd - qd_prev| <= a dt around the previous step's velocity, braking
//    included (base joints, ModelOptions.base_joints, have their own a). Only for a step whose
//    QP is infeasible with it (an obstacle demanding a harder stop) does the planner let the
//    braking use 2, 4, 8 times the limit, then any slowing down toward 0 (braking_scale), the
//    first that is feasible, and count the step (MotionResult::hard_stops);
//  - JointPositionLimit: a damper qd <= gain (upper - margin - q) / dt (and the lower side),
//    so a joint slows down before its limit and a step never crosses it; with the acceleration
//    limit also a speed from which the joint stops before the limit at that deceleration. It
//    wins where it disagrees with the others (the joint brakes harder).
//    Continuous joints have none.
// jointVelocityBounds() applies the three in that order; `locked` dofs get lb = ub = 0.
#pragma once
#include <Eigen/Core>

#include "pivotplan/planner/task.hpp"

namespace pivotplan {

struct JointLimitsOptions {
  double velocity_scale = 1.0;    ///< Fraction of the URDF velocity limits [-].
  double position_gain = 0.5;     ///< Fraction of the remaining range one step may use [-].
  double position_margin = 1e-3;  ///< Distance kept from the position limits [rad or m].
  /// Arm (and pivot) joints [rad/s^2], speeding up and braking, > 0; inf disables. A step
  /// may brake harder only where its QP is infeasible otherwise (MotionResult::hard_stops).
  double max_acceleration = 3.0;
  /// Base joints (ModelOptions.base_joints) [m/s^2 or rad/s^2].
  double max_base_acceleration = 1.0;
};

struct JointVelocityLimit {
  double velocity_scale = 1.0;
  void apply(const StepContext& ctx, Eigen::Ref<Eigen::VectorXd> lb,
             Eigen::Ref<Eigen::VectorXd> ub) const;
};

struct AccelerationLimit {
  double max_acceleration = 3.0;       ///< [rad/s^2 or m/s^2]; inf (or <= 0): none
  double max_base_acceleration = 1.0;  ///< [rad/s^2 or m/s^2]; inf (or <= 0): none
  /// No-op unless qd_prev has dof entries. braking_scale > 1: slowing down toward 0 may take up
  /// to braking_scale times a dt (inf: any slowing down toward 0), never past 0 beyond a dt.
  void apply(const StepContext& ctx, const Eigen::VectorXd& qd_prev, Eigen::Ref<Eigen::VectorXd> lb,
             Eigen::Ref<Eigen::VectorXd> ub, double braking_scale = 1.0) const;
  /// The limit of one dof [rad/s^2 or m/s^2]; inf where none is set (<= 0, NaN or inf).
  double acceleration(const RobotModel& model, int dof) const;
  /// True if every joint's velocity qd [rad/s or m/s] can become 0 within one step of dt [s].
  bool canStop(const StepContext& ctx, const Eigen::VectorXd& qd) const;
};

/// The speed bound toward a limit `room` [rad or m] away that lets a dof brake at `a`
/// [rad/s^2 or m/s^2] in steps of dt [s], together with a damper that may close `gain` of the
/// room per step: +inf within the damper's own zone (where its braking is within a), and for a
/// = inf or gain <= 0.
double brakingBound(double room, double a, double dt, double gain);

struct JointPositionLimit {
  double position_gain = 0.5;
  double position_margin = 1e-3;
  double velocity_scale = 1.0;  ///< for moving back inside from outside the limits
  /// braking: also slow enough to stop before the limit at its deceleration (null: not).
  void apply(const StepContext& ctx, Eigen::Ref<Eigen::VectorXd> lb, Eigen::Ref<Eigen::VectorXd> ub,
             const AccelerationLimit* braking = nullptr) const;
};

/// The three limits in order, then `locked` (size dof or empty; nonzero = locked). Without
/// qd_prev (empty) no acceleration limit; braking_scale: see AccelerationLimit.
void jointVelocityBounds(const StepContext& ctx, const JointLimitsOptions& options,
                         const Eigen::VectorXi& locked, Eigen::Ref<Eigen::VectorXd> lb,
                         Eigen::Ref<Eigen::VectorXd> ub,
                         const Eigen::VectorXd& qd_prev = Eigen::VectorXd(),
                         double braking_scale = 1.0);

}  // namespace pivotplan
