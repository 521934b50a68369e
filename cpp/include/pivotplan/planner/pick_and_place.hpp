// The task executive: pick an object, carry it hanging from the pivot joint, place it.
//
// Angles (the paper's Fig. 1): alpha is the angle between the finger approach axis z_T and the
// downward vertical, measured about the closing axis x_T; alpha = 0 is a vertical gripper
// (fingers down), alpha = +pi/2 a horizontal gripper pointing along `forward` (into the shelf),
// alpha = -pi/2 pointing back. With grasp frame O (x_O closing axis, y_O = -forward,
// z_O = down) the tool frame is R_WT = R_WO Rx(alpha) and the pivot angle is -alpha.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "pivotplan/planner/motion_planner.hpp"

namespace pivotplan {

/// The grasp frame O at a grasp point p_W [m] for a horizontal `forward_W` direction:
/// x_O = forward x z_W (the closing axis), y_O = -forward, z_O = -z_W.
Eigen::Isometry3d graspFrame(const Eigen::Vector3d& p_W, const Eigen::Vector3d& forward_W);

/// The angle alpha of a tool orientation R_WT relative to `forward_W` [rad].
double approachAngle(const Eigen::Matrix3d& R_WT, const Eigen::Vector3d& forward_W);

struct PickAndPlaceRequest {
  AttachedObject object;            ///< The object as held (grasp frame O, CoG, shape, width).
  std::string object_name;          ///< Its entry in the environment at the pick ("" = none).
  Eigen::Vector3d p_WPick = Eigen::Vector3d::Zero();   ///< Grasp point at the pick [m].
  Eigen::Vector3d forward_pick = Eigen::Vector3d::UnitX();   ///< Horizontal, unit.
  Eigen::Vector3d p_WPlace = Eigen::Vector3d::Zero();  ///< Grasp point at the place [m].
  Eigen::Vector3d forward_place = Eigen::Vector3d::UnitX();  ///< Into the shelf, unit.
  std::optional<double> start_angle;  ///< alpha_s [rad]; empty = free (chosen by the planner).
  std::optional<double> goal_angle;   ///< alpha_g [rad]; empty = free.
  bool lock_pivot = false;          ///< No pivoting (the baseline): needs equal fixed angles.
  std::string pick_support;         ///< Environment object the object stands on at the pick.
  std::string place_support;        ///< ... and at the place.
  double pregrasp_distance = 0.10;  ///< Approach distance along z_T [m].
  double lift_height = 0.04;        ///< Lift after the grasp, and above the place [m].
  double preplace_distance = 0.30;  ///< Stand-off in front of the place along -forward [m].
  double retreat_distance = 0.20;   ///< Retreat along -z_T (backing out) after release [m].
  double grasp_time = 0.5;          ///< Duration of closing / opening the gripper [s].
  double open_margin = 0.03;        ///< Opening beyond the object's width when open [m].
  double verify_step = 0.005;       ///< Verification resolution [m].
};

/// One motion of the plan, for reports.
struct MotionSummary {
  std::string name;
  PlanStatus status = PlanStatus::Success;
  int steps = 0;
  double final_error = 0.0;
  double min_distance = 0.0;
};

struct PickAndPlaceResult {
  PlanStatus status = PlanStatus::Success;
  std::string reason;
  Trajectory trajectory;            ///< Robot joints + pivot_joint; phases with gripper commands.
  double start_angle = 0.0;         ///< alpha_s used (the chosen one if free) [rad].
  double goal_angle = 0.0;          ///< alpha_g used [rad].
  double planning_time = 0.0;       ///< Wall time of planning and verification [s].
  double verification_time = 0.0;   ///< Of which the verification pass [s].
  double max_verticality_error = 0.0;  ///< Largest pivot angle error while held [rad].
  double min_distance = 0.0;        ///< Smallest verified distance [m].
  std::vector<MotionSummary> motions;
  StepTimings timings;
  bool ok() const { return status == PlanStatus::Success; }
};

/// Plans the whole pick-and-place from robot configuration q0 (model.robotDof() entries; no
/// object attached). The planner's model and environment are restored on return. Failures are
/// results with a reason; InputError only for malformed requests (NaN, non-unit directions).
PickAndPlaceResult planPickAndPlace(MotionPlanner& planner, const PickAndPlaceRequest& request,
                                    const Eigen::VectorXd& q0);

}  // namespace pivotplan
