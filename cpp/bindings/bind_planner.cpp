#include "bindings.hpp"
#include "pivotplan/common/error.hpp"
#include <chrono>

#include "pivotplan/planner/pick_and_place.hpp"

namespace py = pybind11;

namespace pivotplan::bindings {

namespace {

Eigen::VectorXd vec(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// A goal given from Python: kind + fields, turned into a Task against the planner's model.
std::shared_ptr<Task> makeGoal(const RobotModel& model, const PlannerOptions& opt,
                               const py::dict& spec) {
  const std::string kind = spec["kind"].cast<std::string>();
  auto frame = [&] { return model.bodyIndex(spec["frame"].cast<std::string>()); };
  auto v3 = [&](const char* key, const char* what) {
    const Eigen::Vector3d v = spec[key].cast<Eigen::Vector3d>();
    if (!v.allFinite()) throw InputError(std::string(what) + ": '" + key + "' is not finite");
    return v;
  };
  if (kind == "position") {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    if (spec.contains("point") && !spec["point"].is_none()) point = v3("point", "position goal");
    return std::make_shared<PositionTask>(frame(), v3("target", "position goal"), opt.gains, point);
  }
  if (kind == "orientation") {
    const Eigen::Matrix3d R = spec["target"].cast<Eigen::Matrix3d>();
    return std::make_shared<OrientationTask>(frame(), R, opt.gains);
  }
  if (kind == "axis")
    return std::make_shared<AxisAlignTask>(frame(), v3("axis", "axis goal"),
                                           v3("direction", "axis goal"), opt.gains);
  if (kind == "joint") {
    std::vector<int> dofs;
    std::vector<double> targets;
    for (const auto& kv : spec["targets"].cast<py::dict>()) {
      dofs.push_back(model.jointIndex(kv.first.cast<std::string>()));
      targets.push_back(kv.second.cast<double>());
    }
    return makeJointGoal(model, dofs, vec(targets), opt.limits.position_margin);
  }
  throw InputError("unknown goal kind '" + kind + "' (position, orientation, axis, joint)");
}

// MotionPlanner.plan: one motion to Python goal dicts, verified unless options.verify is off;
// returns (MotionResult, Trajectory, StepTimings, planning_time [s], verification_time [s]).
py::tuple planOneMotion(MotionPlanner& p, const PlanningScene& scene, const py::list& goals,
                        const Eigen::VectorXd& q0, bool pivot_vertical, bool lock_pivot,
                        const std::vector<std::string>& ignore) {
  Motion motion;
  motion.name = "motion";
  for (const auto& g : goals)
    motion.goals.push_back(makeGoal(p.model(), p.options(), g.cast<py::dict>()));
  motion.pivot_vertical = pivot_vertical;
  motion.lock_pivot = lock_pivot;
  motion.ignore = ignore;
  checkConfiguration(p.model(), q0);
  Trajectory traj;
  for (const auto& j : p.model().joints()) traj.joint_names.push_back(j.name);
  Eigen::VectorXd q = q0;
  double t = 0.0;
  p.resetTimings();
  const auto start = std::chrono::steady_clock::now();
  // The GIL stays held: a MotionPlanner's workspace is not shared between threads.
  MotionResult r = p.plan(scene, motion, q, traj, t);
  double verification_time = 0.0;
  if (r.ok() && p.options().verify) {
    std::vector<Eigen::VectorXd> samples;
    for (const auto& s : traj.q) samples.push_back(s);
    const auto a = std::chrono::steady_clock::now();
    double dmin = 0.0;
    std::string why;
    // The planning steps' distances are the samples' (traj starts with q0).
    if (!p.verify(scene, motion, samples, 0.005, &dmin, &why, &r.step_pairs)) {
      r.status = PlanStatus::VerificationFailed;
      r.reason = why;
    }
    verification_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
  }
  const double planning_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return py::make_tuple(r, traj, p.timings(), planning_time, verification_time);
}

namespace {

void bindPickAndPlaceRequest(py::module_& m) {
  py::class_<PickAndPlaceRequest>(m, "PickAndPlaceRequest",
                                  "Everything a pick and place needs (SI units, angles in rad).")
      .def(py::init<>(), "Defaults.")
      .def_readwrite("object", &PickAndPlaceRequest::object, "ObjectModel: the object as held.")
      .def_readwrite("object_name", &PickAndPlaceRequest::object_name,
                     "Its obstacle in the scene at the pick ('' = none).")
      .def_readwrite("p_WPick", &PickAndPlaceRequest::p_WPick, "Grasp point at the pick [m].")
      .def_readwrite("forward_pick", &PickAndPlaceRequest::forward_pick,
                     "Horizontal direction at the pick.")
      .def_readwrite("p_WPlace", &PickAndPlaceRequest::p_WPlace, "Grasp point at the place [m].")
      .def_readwrite("forward_place", &PickAndPlaceRequest::forward_place,
                     "Horizontal direction into the place.")
      .def_readwrite("start_angle", &PickAndPlaceRequest::start_angle,
                     "alpha_s [rad]; None = free.")
      .def_readwrite("goal_angle", &PickAndPlaceRequest::goal_angle, "alpha_g [rad]; None = free.")
      .def_readwrite("lock_pivot", &PickAndPlaceRequest::lock_pivot,
                     "No pivoting (needs equal fixed angles).")
      .def_readwrite("hold_angle", &PickAndPlaceRequest::hold_angle,
                     "Keep the grasp angle where it need not change (default True; falls back to "
                     "free pivoting where that finds no way).")
      .def_readwrite("pick_support", &PickAndPlaceRequest::pick_support,
                     "Obstacle the object stands on at the pick.")
      .def_readwrite("place_support", &PickAndPlaceRequest::place_support,
                     "Obstacle it stands on at the place.")
      .def_readwrite("q0", &PickAndPlaceRequest::q0,
                     "Start configuration (robot dofs); empty: the scene's.")
      .def_readwrite("pregrasp_distance", &PickAndPlaceRequest::pregrasp_distance,
                     "Approach distance along z_T [m].")
      .def_readwrite("lift_height", &PickAndPlaceRequest::lift_height,
                     "Lift after the grasp and above the place [m].")
      .def_readwrite("preplace_distance", &PickAndPlaceRequest::preplace_distance,
                     "Stand-off in front of the place [m].")
      .def_readwrite("retreat_distance", &PickAndPlaceRequest::retreat_distance,
                     "Retreat along -z_T after release [m].")
      .def_readwrite("grasp_time", &PickAndPlaceRequest::grasp_time,
                     "Closing / opening duration [s].")
      .def_readwrite("open_margin", &PickAndPlaceRequest::open_margin,
                     "Opening beyond the object's width [m].")
      .def_readwrite("verify_step", &PickAndPlaceRequest::verify_step,
                     "Verification resolution [m].")
      .def_readwrite("grasp_force", &PickAndPlaceRequest::grasp_force,
                     "Force of the plan's Grasp command [N].")
      .def_readwrite("switching", &PickAndPlaceRequest::switching,
                     "ModalitySwitchOptions (threshold [rad/s], debounce [s]).")
      .def_readwrite("require_support", &PickAndPlaceRequest::require_support,
                     "The place must be supported (default True).")
      .def_readwrite("support_tolerance", &PickAndPlaceRequest::support_tolerance,
                     "Largest gap between the placed bottom and its support [m].");
  m.def("validate_request", &validateRequest, py::arg("request"), py::arg("robot_dof"),
        "ValueError naming the first field of the PickAndPlaceRequest out of range.");
  m.def("validate_request_in_scene", &validateRequestInScene, py::arg("request"), py::arg("scene"),
        "ValueError if the request does not fit the PlanningScene: an obstacle named like the "
        "object that is not the object at the pick, unknown support names, or (require_support) "
        "nothing supporting the object at the place (the message names the nearest surface).");
}

void bindPickAndPlacePlan(py::module_& m) {
  py::class_<PickAndPlacePlan>(m, "PickAndPlacePlan",
                               "A pick-and-place plan: a complete value (planPickAndPlace).")
      .def_readonly("status", &PickAndPlacePlan::status, "PlanStatus.")
      .def_readonly("reason", &PickAndPlacePlan::reason, "Why it failed ('' on success).")
      .def_readonly("trajectory", &PickAndPlacePlan::trajectory,
                    "Trajectory (robot joints + pivot joint) with phases.")
      .def_readonly("switch_events", &PickAndPlacePlan::switch_events,
                    "GraspCommandEvents SlipAvoidance / Pivot while held.")
      .def_readonly("commands", &PickAndPlacePlan::commands,
                    "The controller's whole GraspCommandEvent schedule.")
      .def_readonly("object", &PickAndPlacePlan::object, "ObjectModel carried.")
      .def_readonly("object_name", &PickAndPlacePlan::object_name, "Its name.")
      .def_property_readonly(
          "X_WO_pick", [](const PickAndPlacePlan& p) { return toMatrix(p.X_WO_pick); },
          "Grasp frame at the pick (4x4).")
      .def_property_readonly(
          "X_WO_place", [](const PickAndPlacePlan& p) { return toMatrix(p.X_WO_place); },
          "Grasp frame at the place (4x4).")
      .def_readonly("start_angle", &PickAndPlacePlan::start_angle, "alpha_s used [rad].")
      .def_readonly("goal_angle", &PickAndPlacePlan::goal_angle, "alpha_g used [rad].")
      .def_readonly("start_angle_free", &PickAndPlacePlan::start_angle_free,
                    "True if the planner chose alpha_s.")
      .def_readonly("goal_angle_free", &PickAndPlacePlan::goal_angle_free,
                    "True if the planner chose alpha_g.")
      .def_readonly("planning_time", &PickAndPlacePlan::planning_time,
                    "[s] (measured on failures too)")
      .def_readonly("verification_time", &PickAndPlacePlan::verification_time, "[s]")
      .def_readonly("max_verticality_error", &PickAndPlacePlan::max_verticality_error,
                    "Largest pivot angle error while held [rad].")
      .def_readonly("min_distance", &PickAndPlacePlan::min_distance,
                    "Smallest verified distance [m].")
      .def_readonly("hard_stops", &PickAndPlacePlan::hard_stops,
                    "Steps that braked beyond the acceleration limits (their QP was infeasible "
                    "within them).")
      .def_readonly("motions", &PickAndPlacePlan::motions, "MotionSummary per motion.")
      .def_readonly("timings", &PickAndPlacePlan::timings, "StepTimings.")
      .def_readonly("scene_diff", &PickAndPlacePlan::scene_diff,
                    "SceneDiff its execution causes (PlanningScene.apply).")
      .def_property_readonly("success", &PickAndPlacePlan::ok, "True on success.");
}

}  // namespace

void bind_pick_and_place(py::module_& m) {
  bindPickAndPlaceRequest(m);
  bindPickAndPlacePlan(m);
}

void bind_motion_planner(py::module_& m) {
  py::class_<MotionPlanner>(m, "MotionPlanner",
                            "Velocity-resolved whole-body planner; plans over a PlanningScene "
                            "it only reads.")
      .def(py::init([](const PyRobotModel& model, const PlannerOptions& options,
                       const AllowedCollisionMatrix* acm) {
             return MotionPlanner(model.model, options, acm);
           }),
           py::arg("model"), py::arg("options") = PlannerOptions{}, py::arg("acm") = nullptr,
           "model: RobotModel (copied); acm: an AllowedCollisionMatrix of this robot to reuse "
           "(None: computed, ~0.2 s).")
      .def_property_readonly("allowed_collisions", &MotionPlanner::allowedCollisions,
                             "The allowed-collision matrix of the robot links.")
      .def_property_readonly(
          "joint_names",
          [](const MotionPlanner& p) {
            std::vector<std::string> n;
            for (const auto& j : p.model().joints()) n.push_back(j.name);
            return n;
          },
          "Joint names of the planner's model.")
      .def_property_readonly(
          "solver_name", [](const MotionPlanner& p) { return p.solver().name(); },
          "Name of the QP backend in use.")
      .def_property_readonly(
          "options", [](const MotionPlanner& p) { return p.options(); },
          "A copy of the PlannerOptions in use (unset margins resolved to the robot's).")
      .def("set_solver", py::overload_cast<const std::string&>(&MotionPlanner::setSolver),
           py::arg("name"), "Switch the QP backend by name, with the planner's tuning of it.")
      .def("plan", &planOneMotion, py::arg("scene"), py::arg("goals"), py::arg("q0"),
           py::arg("pivot_vertical") = true, py::arg("lock_pivot") = false,
           py::arg("ignore") = std::vector<std::string>{},
           "Plan one motion from q0 to the goals (dicts with 'kind' position/orientation/axis/"
           "joint; see pivotplan.planner) among the scene's obstacles, verified unless "
           "options.verify is False. Returns (MotionResult, Trajectory, StepTimings, "
           "planning_time [s], verification_time [s]).")
      .def(
          "plan_pick_and_place",
          [](MotionPlanner& p, const PlanningScene& scene, const PickAndPlaceRequest& request) {
            return planPickAndPlace(p, scene, request);  // GIL held: not thread-safe
          },
          py::arg("scene"), py::arg("request"),
          "Plan a pick and place in the scene (read only): a PickAndPlacePlan.")
      .def(
          "minimum_distance",
          [](MotionPlanner& p, const PlanningScene& scene, const Eigen::VectorXd& q) {
            std::string pair;
            const double d = p.minimumDistance(scene, q, &pair);
            return py::make_tuple(d, pair);
          },
          py::arg("scene"), py::arg("q"),
          "Smallest signed distance [m] over the checked pairs at q, and the pair.");
}

}  // namespace

namespace {

void bindPlannerEnumsAndGains(py::module_& m) {
  py::enum_<PlanStatus>(m, "PlanStatus", "Outcome of a plan.")
      .value("Success", PlanStatus::Success)
      .value("Infeasible", PlanStatus::Infeasible)
      .value("Stuck", PlanStatus::Stuck)
      .value("MaxSteps", PlanStatus::MaxSteps)
      .value("SolverError", PlanStatus::SolverError)
      .value("InvalidInput", PlanStatus::InvalidInput)
      .value("VerificationFailed", PlanStatus::VerificationFailed)
      .value("NotVertical", PlanStatus::NotVertical);

  py::class_<CartesianGains>(m, "CartesianGains", "Gain, caps and tolerances of Cartesian goals.")
      .def(py::init<>())
      .def_readwrite("gain", &CartesianGains::gain, "Error -> velocity gain [1/s].")
      .def_readwrite("max_linear_velocity", &CartesianGains::max_linear_velocity, "[m/s]")
      .def_readwrite("max_angular_velocity", &CartesianGains::max_angular_velocity, "[rad/s]")
      .def_readwrite("position_tolerance", &CartesianGains::position_tolerance, "[m]")
      .def_readwrite("angle_tolerance", &CartesianGains::angle_tolerance, "[rad]");

  py::class_<JointLimitsOptions>(m, "JointLimitsOptions", "Joint limits as velocity bounds.")
      .def(py::init<>())
      .def_readwrite("velocity_scale", &JointLimitsOptions::velocity_scale,
                     "Fraction of the URDF velocity limits [-].")
      .def_readwrite("position_gain", &JointLimitsOptions::position_gain,
                     "Fraction of the remaining range one step may use [-].")
      .def_readwrite("position_margin", &JointLimitsOptions::position_margin,
                     "Distance kept from the position limits [rad or m].")
      .def_readwrite("max_acceleration", &JointLimitsOptions::max_acceleration,
                     "Arm and pivot joint acceleration limit [rad/s^2] (<= 0: none).")
      .def_readwrite("max_base_acceleration", &JointLimitsOptions::max_base_acceleration,
                     "Base joint acceleration limit [m/s^2, rad/s^2] (<= 0: none).");
}

void bindPlannerOptions(py::module_& m) {
  py::class_<PlannerOptions>(m, "PlannerOptions", "Options of the velocity-resolved planner.")
      .def(py::init<>())
      .def_readwrite("dt", &PlannerOptions::dt, "Step length [s].")
      .def_readwrite("max_steps", &PlannerOptions::max_steps, "Step budget per motion.")
      .def_readwrite("solver", &PlannerOptions::solver, "QP backend name ('' = default).")
      .def_readwrite("qp_tolerance", &PlannerOptions::qp_tolerance,
                     "ProxQP's absolute tolerance on the joint velocities [rad/s, m/s].")
      .def_readwrite("gains", &PlannerOptions::gains, "CartesianGains.")
      .def_readwrite("limits", &PlannerOptions::limits, "JointLimitsOptions.")
      .def_readwrite("goal_weight", &PlannerOptions::goal_weight, "Weight of the goals [-].")
      .def_readwrite("pivot_weight", &PlannerOptions::pivot_weight,
                     "Weight of the pivot verticality constraint [-].")
      .def_readwrite("max_verticality_error", &PlannerOptions::max_verticality_error,
                     "Largest angle of the held object off vertical in a motion keeping it "
                     "vertical (or the start's, if larger); beyond it the motion fails "
                     "NotVertical [rad], > 0 (inf: no check).")
      .def_readwrite("damping", &PlannerOptions::damping, "Regularization of qd [-].")
      .def_readwrite("base_cost", &PlannerOptions::base_cost,
                     "Regularization cost of the base joints relative to the arm [-].")
      .def_readwrite("pivot_cost", &PlannerOptions::pivot_cost,
                     "Regularization cost of the pivot joint [-].")
      .def_readwrite("pivot_hold_cost", &PlannerOptions::pivot_hold_cost,
                     "Cost of pivot motion where the grasp angle should hold (lift, transport "
                     "with a free goal angle) [-].")
      .def_readwrite("collisions", &PlannerOptions::collisions, "Collision avoidance on.")
      .def_readwrite("influence_distance", &PlannerOptions::influence_distance,
                     "Pairs closer than this get a damper row [m].")
      .def_readwrite("security_margin", &PlannerOptions::security_margin,
                     "Distance kept by the robot links [m]; NaN (default): the robot's "
                     "(its config's margins.security), else 0.015.")
      .def_readwrite("object_margin", &PlannerOptions::object_margin,
                     "Distance kept by the held object from the environment [m]; NaN "
                     "(default): the robot's (margins.object), else 0.005.")
      .def_readwrite("damper_gain", &PlannerOptions::damper_gain,
                     "Fraction of (d - margin) one step may close [-].")
      .def_readwrite("stuck_steps", &PlannerOptions::stuck_steps,
                     "Steps below stuck_velocity that count as stuck.")
      .def_readwrite("stuck_velocity", &PlannerOptions::stuck_velocity,
                     "[rad/s or m/s] infinity norm.")
      .def_readwrite("acm_samples", &PlannerOptions::acm_samples,
                     "Random samples for the allowed-collision matrix.")
      .def_readwrite("verify", &PlannerOptions::verify,
                     "Verify single motions like pick and place (default True).");
}

void bindPlannerResults(py::module_& m) {
  py::class_<Phase>(m, "Phase", "A named interval of a trajectory with its gripper command.")
      .def_readonly("name", &Phase::name, "Phase name.")
      .def_readonly("t_start", &Phase::t_start, "[s]")
      .def_readonly("t_end", &Phase::t_end, "[s]")
      .def_readonly("gripper_action", &Phase::gripper_action,
                    "True if the phase starts with a gripper command.")
      .def_readonly("command", &Phase::command, "That GraspCommand (Open, Grasp or Release).")
      .def_readonly("gripper_width", &Phase::gripper_width, "Target opening [m].")
      .def_readonly("holding", &Phase::holding, "True while the object is held.")
      .def("__repr__", [](const Phase& p) {
        return "Phase(" + p.name + ", " + std::to_string(p.t_start) + "-" +
               std::to_string(p.t_end) + " s)";
      });

  py::class_<Trajectory>(m, "Trajectory", "Whole-body joint trajectory: samples t, q, qd.")
      .def(py::init<>())
      .def_readonly("joint_names", &Trajectory::joint_names, "Joint names (columns).")
      .def_property_readonly(
          "t", [](const Trajectory& tr) { return vec(tr.t); }, "Sample times [s].")
      .def_property_readonly("q", &Trajectory::positions, "Positions (samples x joints).")
      .def_property_readonly("qd", &Trajectory::velocities, "Velocities (samples x joints).")
      .def_readonly("phases", &Trajectory::phases, "Named phases.")
      .def("__len__", &Trajectory::size, "Number of samples.");

  py::class_<MotionResult>(m, "MotionResult", "Outcome of one planned motion.")
      .def_readonly("status", &MotionResult::status, "PlanStatus.")
      .def_readonly("reason", &MotionResult::reason, "Why it failed ('' on success).")
      .def_readonly("steps", &MotionResult::steps, "Steps taken.")
      .def_readonly("final_error", &MotionResult::final_error, "Largest goal error [m or rad].")
      .def_readonly("max_verticality_error", &MotionResult::max_verticality_error,
                    "Largest pivot angle error while held [rad].")
      .def_readonly("min_distance", &MotionResult::min_distance, "Smallest distance seen [m].")
      .def_readonly("hard_stops", &MotionResult::hard_stops,
                    "Steps that braked beyond the acceleration limits (their QP was infeasible "
                    "within them).")
      .def_property_readonly("success", &MotionResult::ok, "True on success.");

  py::class_<MotionSummary>(m, "MotionSummary", "One motion of a pick-and-place plan.")
      .def_readonly("name", &MotionSummary::name, "Motion name.")
      .def_readonly("status", &MotionSummary::status, "PlanStatus.")
      .def_readonly("steps", &MotionSummary::steps, "Steps taken.")
      .def_readonly("final_error", &MotionSummary::final_error, "[m or rad]")
      .def_readonly("min_distance", &MotionSummary::min_distance, "[m]");

  py::class_<StepTimings>(m, "StepTimings", "Time spent per part of the steps [us], summed.")
      .def_readonly("kinematics_us", &StepTimings::kinematics_us, "[us]")
      .def_readonly("distances_us", &StepTimings::distances_us, "[us]")
      .def_readonly("build_us", &StepTimings::build_us, "[us]")
      .def_readonly("solve_us", &StepTimings::solve_us, "[us]")
      .def_readonly("steps", &StepTimings::steps, "Steps.")
      .def_readonly("rows", &StepTimings::rows, "Inequality rows, summed over steps.")
      .def_readonly("pairs", &StepTimings::pairs, "Distance pairs used, summed over steps.");

  bind_pick_and_place(m);
  m.def("validate_planner_options", &validatePlannerOptions, py::arg("options"),
        "ValueError naming the first PlannerOptions field out of range (MotionPlanner checks "
        "the same).");

  m.def(
      "grasp_frame",
      [](const Eigen::Vector3d& p_W, const Eigen::Vector3d& forward_W) {
        return toMatrix(graspFrame(p_W, forward_W));
      },
      py::arg("p_W"), py::arg("forward_W"),
      "Grasp frame O (4x4) at grasp point p_W [m] for a horizontal forward direction: "
      "x_O = forward x z_W (closing axis), y_O = -forward, z_O = down.");
  m.def(
      "approach_angle",
      [](const Eigen::Matrix3d& R_WT, const Eigen::Vector3d& forward_W) {
        return approachAngle(R_WT, forward_W);
      },
      py::arg("R_WT"), py::arg("forward_W"),
      "Angle alpha [rad] between the approach axis z_T and the downward vertical, negative "
      "toward forward_W (the paper's sign: -pi/2 points into the shelf).");

  bind_motion_planner(m);
}

}  // namespace

void bind_planner(py::module_& m) {
  bindPlannerEnumsAndGains(m);
  bindPlannerOptions(m);
  bindPlannerResults(m);
}

}  // namespace pivotplan::bindings
