// Pick and place as data: a request, the list of phase specs the executive runs (approach,
// move in, grasp, lift, transport, insert, lower, release, retreat), and the plan it returns as
// a complete value: trajectory, phases, switch events, the controller's command schedule, the
// verification report, timings and the scene change its execution causes.
//
// Angles (the paper's Fig. 1 and sign): alpha is the angle between the finger approach axis
// z_T and the downward vertical, measured about the closing axis; alpha = 0 is a vertical
// gripper (fingers down), alpha = -pi/2 a horizontal gripper pointing along `forward` (into the
// shelf), alpha = +pi/2 pointing back. With grasp frame O (x_O closing axis, y_O = -forward,
// z_O = down) the tool's closing frame C (closingFrame: x_C the closing axis, z_C = z_T) is
// R_WC = R_WO Rx(-alpha), the tool frame R_WT = R_WC R_TC^T, and the pivot angle is alpha.
// R_TC = I for a tool frame closing along x; any closing axis perpendicular to z_T works.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "pivotplan/collision/planning_scene.hpp"
#include "pivotplan/control/grasp_command.hpp"
#include "pivotplan/planner/motion_planner.hpp"
#include "pivotplan/switching/modality_switch.hpp"

namespace pivotplan {

/// The grasp frame O at a grasp point p_W [m] for a horizontal `forward_W` direction:
/// x_O = forward x z_W (the closing axis), y_O = -forward, z_O = -z_W.
Eigen::Isometry3d graspFrame(const Eigen::Vector3d& p_W, const Eigen::Vector3d& forward_W);

/// The angle alpha of a tool orientation R_WT relative to `forward_W` [rad] (sign above).
double approachAngle(const Eigen::Matrix3d& R_WT, const Eigen::Vector3d& forward_W);

/// The tool orientation R_WT with approach angle alpha [rad] at grasp frame R_WO (closing axis
/// x_O) for a tool whose closing frame is R_TC (RobotModel::closingFrame; I: closing along x_T).
Eigen::Matrix3d toolOrientation(const Eigen::Matrix3d& R_WO, double alpha,
                                const Eigen::Matrix3d& R_TC = Eigen::Matrix3d::Identity());

/// Largest angle between the object's z axis and its CoG seen from the grasp point [rad] that a
/// request may have: beyond it, hanging vertical and standing upright contradict each other.
constexpr double kMaxCogTilt = 0.5 * 3.14159265358979323846 / 180.0;

struct PickAndPlaceRequest {
  ObjectModel object;       ///< The object as held (grasp frame O, CoG, shape, width).
  std::string object_name;  ///< Its obstacle in the scene at the pick ("" = none).
  Eigen::Vector3d p_WPick = Eigen::Vector3d::Zero();         ///< Grasp point at the pick [m].
  Eigen::Vector3d forward_pick = Eigen::Vector3d::UnitX();   ///< Horizontal, unit.
  Eigen::Vector3d p_WPlace = Eigen::Vector3d::Zero();        ///< Grasp point at the place [m].
  Eigen::Vector3d forward_place = Eigen::Vector3d::UnitX();  ///< Into the shelf, unit.
  std::optional<double> start_angle;  ///< alpha_s [rad]; empty = free (chosen by the planner).
  std::optional<double> goal_angle;   ///< alpha_g [rad]; empty = free.
  bool lock_pivot = false;            ///< No pivoting (the baseline): needs equal fixed angles.
  /// Keep the grasp angle through the lift and (with a free goal angle) the transport, so the
  /// gripper pivots only where it must; a phase that cannot reach its goal that way is planned
  /// pivoting freely and then, where that works, as a turn on the spot to the angle it ends at
  /// followed by the phase keeping that angle (one concentrated pivoting window); a plan that
  /// then fails is planned again with free pivoting.
  bool hold_angle = true;
  std::string pick_support;   ///< Obstacle the object stands on at the pick.
  std::string place_support;  ///< ... and at the place.
  /// Start configuration (robot dofs); empty: the scene's robot state.
  Eigen::VectorXd q0;
  double pregrasp_distance = 0.10;  ///< Approach distance along z_T [m].
  double lift_height = 0.04;        ///< Lift after the grasp, and above the place [m].
  double preplace_distance = 0.30;  ///< Stand-off in front of the place along -forward [m].
  double retreat_distance = 0.20;   ///< Retreat along -z_T (backing out) after release [m].
  double grasp_time = 0.5;          ///< Duration of closing / opening the gripper [s].
  double open_margin = 0.03;        ///< Opening beyond the object's width when open [m].
  double verify_step = 0.005;       ///< Verification resolution [m], >= kMinVerifyStep.
  double grasp_force = 10.0;        ///< Force of the plan's Grasp command [N] (sum over the pads).
  /// Threshold [rad/s], debounce [s] and the smallest turn worth a pivoting window [rad].
  ModalitySwitchOptions switching{0.01, 0.25, 0.03};
  /// The place must be supported: an obstacle's flat upward face under the object's centre of
  /// gravity, the object's bottom at most support_tolerance above it (findSupport in
  /// collision/support_surface.hpp). False: place anywhere (e.g. hand it over in mid-air).
  bool require_support = true;
  double support_tolerance = 0.01;  ///< Largest gap between the bottom and the support [m].
};

/// Throws InputError naming the first field of the request that is out of range.
void validateRequest(const PickAndPlaceRequest& request, int robot_dof);

/// Throws InputError if the request does not fit `scene`: an obstacle is named like the object
/// (object.name) but is not the object standing at the pick (object_name, same shape, centre
/// within kObjectAtPickTolerance); object_name, pick_support or place_support name no obstacle;
/// with require_support, no obstacle supports the object at the place (the message names the
/// place and the nearest surface) or place_support is not the one that does.
void validateRequestInScene(const PickAndPlaceRequest& request, const PlanningScene& scene);
/// How far the scene's obstacle of the object may stand from the pose the pick implies [m].
inline constexpr double kObjectAtPickTolerance = 0.01;

// --- the executive as data ---------------------------------------------------------------------
/// Where a phase goal points (resolved against the request and the state when the phase starts).
enum class GoalTarget : std::uint8_t {
  PickPregrasp,      ///< tool point pregrasp_distance ahead along z_T at the pick grasp point
  PickGrasp,         ///< the pick grasp point
  PickAngle,         ///< tool orientation: the start angle if fixed, else the closing axis only
  HoldOrientation,   ///< the orientation the frame has when the phase starts
  Lift,              ///< the pick grasp point raised by lift_height (object orientation kept)
  Standoff,          ///< in front of the place: above it by lift_height, back by preplace_distance
  PlaceOrientation,  ///< the object's orientation at the place
  GoalAngle,         ///< tool orientation at the goal angle (only if the goal angle is fixed)
  AbovePlace,        ///< the place grasp point raised by lift_height
  Place,             ///< the place grasp point
  Retreat,           ///< back along -z_T by retreat_distance from where the phase starts
};
enum class GoalFrame : std::uint8_t { Tool, Object };
struct GoalSpec {
  GoalFrame frame = GoalFrame::Tool;
  GoalTarget target = GoalTarget::PickGrasp;
  bool orientation = false;  ///< an orientation goal (else a position goal)
};
/// Who may touch what in a phase (the verification still rejects penetration beyond 2 mm).
enum class IgnoreSpec : std::uint8_t {
  None,
  FingersPickedObject,  ///< the fingers around the object being grasped
  ObjectPickSupport,    ///< the object leaving its support
  ObjectPlaceSupport,   ///< the object set down on its support
  FingersPlacedObject,  ///< the fingers leaving the released object
};
struct PhaseSpec {
  std::string name;
  std::optional<GraspCommand> gripper;  ///< Open, Grasp or Release: the robot holds still
  std::vector<GoalSpec> goals;          ///< a motion's goals (empty for gripper phases)
  IgnoreSpec ignore = IgnoreSpec::None;
  bool holding = false;     ///< the object hangs from the pivot joint during the phase
  bool hold_angle = false;  ///< pivoting costs more here (Motion::hold_angle)
};
/// The phases of a pick and place for `request` (the goal-angle goals only when it is fixed).
std::vector<PhaseSpec> pickAndPlacePhases(const PickAndPlaceRequest& request);

/// One motion of the plan, for reports.
struct MotionSummary {
  std::string name;
  PlanStatus status = PlanStatus::Success;
  int steps = 0;
  double final_error = 0.0;
  double min_distance = 0.0;
};

/// The plan: a complete value. Executing it needs nothing else.
struct PickAndPlacePlan {
  PlanStatus status = PlanStatus::Success;
  std::string reason;
  Trajectory trajectory;  ///< Robot joints + the pivot joint; phases.
  /// Slipping avoidance <-> gripper pivoting while held (GraspCommand SlipAvoidance / Pivot),
  /// from the planned pivot velocity (request.switching).
  std::vector<GraspCommandEvent> switch_events;
  /// The controller's whole schedule: Open, Grasp (request.grasp_force), the switch events,
  /// Release, each at its time and trajectory sample.
  std::vector<GraspCommandEvent> commands;
  ObjectModel object;  ///< The object as held.
  std::string object_name;
  Eigen::Isometry3d X_WO_pick = Eigen::Isometry3d::Identity();   ///< Grasp frame at the pick.
  Eigen::Isometry3d X_WO_place = Eigen::Isometry3d::Identity();  ///< Grasp frame at the place.
  double start_angle = 0.0;  ///< alpha_s used (the chosen one if free) [rad].
  double goal_angle = 0.0;   ///< alpha_g used [rad].
  bool start_angle_free = true, goal_angle_free = true;
  double planning_time = 0.0;          ///< Wall time of planning and verification [s].
  double verification_time = 0.0;      ///< Of which the verification pass [s].
  double max_verticality_error = 0.0;  ///< Largest pivot angle error while held [rad].
  double min_distance = 0.0;           ///< Smallest verified distance [m].
  int hard_stops = 0;  ///< Steps braking beyond the acceleration limits (MotionResult::hard_stops).
  std::vector<MotionSummary> motions;
  StepTimings timings;
  /// What executing the plan does to the world: the object leaves its pick obstacle and
  /// stands at its place; the robot ends at the trajectory's last configuration.
  SceneDiff scene_diff;
  bool ok() const { return status == PlanStatus::Success; }
};

/// Plans the whole pick and place in `scene` (read only; q0 from the request or the scene).
/// The same request on the same scene gives the same plan, whatever was planned before.
/// Failures are plans with a status and a reason; InputError for malformed requests.
PickAndPlacePlan planPickAndPlace(MotionPlanner& planner, const PlanningScene& scene,
                                  const PickAndPlaceRequest& request);

}  // namespace pivotplan
