#include "bindings.hpp"
#include "pivotplan/common/error.hpp"
#include "pivotplan/planner/pick_and_place.hpp"

namespace py = pybind11;

namespace pivotplan::bindings {

namespace {

Eigen::VectorXd vec(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Environment toEnvironment(const py::list& objects) {
  Environment env;
  for (const auto& item : objects) {
    auto t = item.cast<py::tuple>();
    if (t.size() != 3)
      throw InputError("environment entries are (name, Shape, X_WS 4x4) tuples");
    EnvironmentObject o;
    o.name = t[0].cast<std::string>();
    o.shape = t[1].cast<Shape>();
    o.X_WS = toIsometry(t[2].cast<Eigen::Matrix4d>(), "environment object '" + o.name + "'");
    env.objects.push_back(o);
  }
  return env;
}

py::list fromEnvironment(const Environment& env) {
  py::list out;
  for (const auto& o : env.objects) out.append(py::make_tuple(o.name, o.shape, toMatrix(o.X_WS)));
  return out;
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
    return std::make_shared<JointTask>(dofs, vec(targets));
  }
  throw InputError("unknown goal kind '" + kind + "' (position, orientation, axis, joint)");
}

}  // namespace

void bind_planner(py::module_& m) {
  py::enum_<PlanStatus>(m, "PlanStatus", "Outcome of a plan.")
      .value("Success", PlanStatus::Success)
      .value("Infeasible", PlanStatus::Infeasible)
      .value("Stuck", PlanStatus::Stuck)
      .value("MaxSteps", PlanStatus::MaxSteps)
      .value("SolverError", PlanStatus::SolverError)
      .value("InvalidInput", PlanStatus::InvalidInput)
      .value("VerificationFailed", PlanStatus::VerificationFailed);

  py::enum_<GripperCommand>(m, "GripperCommand", "What the gripper does at a phase start.")
      .value("None_", GripperCommand::None)
      .value("Open", GripperCommand::Open)
      .value("Close", GripperCommand::Close)
      .value("Release", GripperCommand::Release);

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
      .def_readwrite("damping", &PlannerOptions::damping, "Regularization of qd [-].")
      .def_readwrite("base_cost", &PlannerOptions::base_cost,
                     "Regularization cost of the base joints relative to the arm [-].")
      .def_readwrite("pivot_cost", &PlannerOptions::pivot_cost,
                     "Regularization cost of the pivot joint [-].")
      .def_readwrite("collisions", &PlannerOptions::collisions, "Collision avoidance on.")
      .def_readwrite("influence_distance", &PlannerOptions::influence_distance,
                     "Pairs closer than this get a damper row [m].")
      .def_readwrite("security_margin", &PlannerOptions::security_margin,
                     "Distance kept by the robot links [m].")
      .def_readwrite("object_margin", &PlannerOptions::object_margin,
                     "Distance kept by the held object from the environment [m].")
      .def_readwrite("damper_gain", &PlannerOptions::damper_gain,
                     "Fraction of (d - margin) one step may close [-].")
      .def_readwrite("stuck_steps", &PlannerOptions::stuck_steps,
                     "Steps below stuck_velocity that count as stuck.")
      .def_readwrite("stuck_velocity", &PlannerOptions::stuck_velocity,
                     "[rad/s or m/s] infinity norm.")
      .def_readwrite("acm_samples", &PlannerOptions::acm_samples,
                     "Random samples for the allowed-collision matrix.");

  py::class_<Phase>(m, "Phase", "A named interval of a trajectory with its gripper command.")
      .def_readonly("name", &Phase::name, "Phase name.")
      .def_readonly("t_start", &Phase::t_start, "[s]")
      .def_readonly("t_end", &Phase::t_end, "[s]")
      .def_readonly("gripper", &Phase::gripper, "GripperCommand sent at t_start.")
      .def_readonly("gripper_width", &Phase::gripper_width, "Target opening [m].")
      .def_readonly("holding", &Phase::holding, "True while the object is held.")
      .def("__repr__", [](const Phase& p) {
        return "Phase(" + p.name + ", " + std::to_string(p.t_start) + "-" +
               std::to_string(p.t_end) + " s)";
      });

  py::class_<Trajectory>(m, "Trajectory", "Whole-body joint trajectory: samples t, q, qd.")
      .def(py::init<>())
      .def_readonly("joint_names", &Trajectory::joint_names, "Joint names (columns).")
      .def_property_readonly("t", [](const Trajectory& tr) { return vec(tr.t); },
                             "Sample times [s].")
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

  py::class_<PickAndPlaceResult>(m, "PickAndPlaceResult", "Outcome of plan_pick_and_place.")
      .def_readonly("status", &PickAndPlaceResult::status, "PlanStatus.")
      .def_readonly("reason", &PickAndPlaceResult::reason, "Why it failed ('' on success).")
      .def_readonly("trajectory", &PickAndPlaceResult::trajectory, "Trajectory with phases.")
      .def_readonly("start_angle", &PickAndPlaceResult::start_angle, "alpha_s [rad].")
      .def_readonly("goal_angle", &PickAndPlaceResult::goal_angle, "alpha_g [rad].")
      .def_readonly("planning_time", &PickAndPlaceResult::planning_time, "[s]")
      .def_readonly("verification_time", &PickAndPlaceResult::verification_time, "[s]")
      .def_readonly("max_verticality_error", &PickAndPlaceResult::max_verticality_error,
                    "Largest pivot angle error while held [rad].")
      .def_readonly("min_distance", &PickAndPlaceResult::min_distance,
                    "Smallest verified distance [m].")
      .def_readonly("motions", &PickAndPlaceResult::motions, "MotionSummary per motion.")
      .def_readonly("timings", &PickAndPlaceResult::timings, "StepTimings.")
      .def_property_readonly("success", &PickAndPlaceResult::ok, "True on success.");

  m.def("grasp_frame",
        [](const Eigen::Vector3d& p_W, const Eigen::Vector3d& forward_W) {
          return toMatrix(graspFrame(p_W, forward_W));
        },
        py::arg("p_W"), py::arg("forward_W"),
        "Grasp frame O (4x4) at grasp point p_W [m] for a horizontal forward direction: "
        "x_O = forward x z_W (closing axis), y_O = -forward, z_O = down.");
  m.def("approach_angle",
        [](const Eigen::Matrix3d& R_WT, const Eigen::Vector3d& forward_W) {
          return approachAngle(R_WT, forward_W);
        },
        py::arg("R_WT"), py::arg("forward_W"),
        "Angle alpha [rad] between the approach axis z_T and the downward vertical, positive "
        "toward forward_W.");

  py::class_<MotionPlanner>(m, "MotionPlanner",
                            "Velocity-resolved whole-body planner over a static environment.")
      .def(py::init([](const PyRobotModel& model, const py::list& environment,
                       const PlannerOptions& options, const AllowedCollisionMatrix* acm) {
             return MotionPlanner(model.model, toEnvironment(environment), options, acm);
           }),
           py::arg("model"), py::arg("environment"), py::arg("options") = PlannerOptions{},
           py::arg("acm") = nullptr,
           "model: RobotModel (copied); environment: list of (name, Shape, X_WS 4x4); acm: an "
           "AllowedCollisionMatrix of this robot to reuse (None: computed, ~0.2 s).")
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
      .def_property_readonly("solver_name", [](const MotionPlanner& p) { return p.solver().name(); },
                             "Name of the QP backend in use.")
      .def_property_readonly("options", &MotionPlanner::options, "PlannerOptions.")
      .def_property(
          "environment", [](const MotionPlanner& p) { return fromEnvironment(p.environment()); },
          [](MotionPlanner& p, const py::list& env) {
            p.mutableEnvironment() = toEnvironment(env);
            p.refresh();
          },
          "The environment: list of (name, Shape, X_WS).")
      .def("set_solver",
           [](MotionPlanner& p, const std::string& name) { p.setSolver(makeQpSolver(name)); },
           py::arg("name"), "Switch the QP backend ('proxqp', 'ipopt').")
      .def("attach_object",
           [](MotionPlanner& p, const PyRobotModel& source) {
             p.mutableModel() = source.model;
             p.refresh();
           },
           py::arg("model"), "Replace the planner's model (e.g. with an object attached).")
      .def(
          "plan",
          [](MotionPlanner& p, const py::list& goals, const Eigen::VectorXd& q0,
             bool pivot_vertical, bool lock_pivot, const std::vector<std::string>& ignore) {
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
            // The GIL stays held: a MotionPlanner's workspace is not shared between threads.
            const MotionResult r = p.plan(motion, q, traj, t);
            return py::make_tuple(r, traj, p.timings());
          },
          py::arg("goals"), py::arg("q0"), py::arg("pivot_vertical") = true,
          py::arg("lock_pivot") = false, py::arg("ignore") = std::vector<std::string>{},
          "Plan one motion from q0 to the goals (dicts with 'kind' position/orientation/axis/"
          "joint; see pivotplan.goals). Returns (MotionResult, Trajectory, StepTimings).")
      .def(
          "plan_pick_and_place",
          [](MotionPlanner& p, const PyRobotModel& object_model, const std::string& object_name,
             const Eigen::Vector3d& p_WPick, const Eigen::Vector3d& forward_pick,
             const Eigen::Vector3d& p_WPlace, const Eigen::Vector3d& forward_place,
             std::optional<double> start_angle, std::optional<double> goal_angle,
             bool lock_pivot, const std::string& pick_support, const std::string& place_support,
             const Eigen::VectorXd& q0) {
            PickAndPlaceRequest req;
            req.object = object_model.model.object();
            req.object_name = object_name;
            req.p_WPick = p_WPick;
            req.forward_pick = forward_pick;
            req.p_WPlace = p_WPlace;
            req.forward_place = forward_place;
            req.start_angle = start_angle;
            req.goal_angle = goal_angle;
            req.lock_pivot = lock_pivot;
            req.pick_support = pick_support;
            req.place_support = place_support;
            return planPickAndPlace(p, req, q0);  // GIL held: the planner is not thread-safe
          },
          py::arg("object_model"), py::arg("object_name"), py::arg("p_WPick"),
          py::arg("forward_pick"), py::arg("p_WPlace"), py::arg("forward_place"),
          py::arg("start_angle"), py::arg("goal_angle"), py::arg("lock_pivot"),
          py::arg("pick_support"), py::arg("place_support"), py::arg("q0"),
          "Low-level pick and place (use pivotplan.Planner.plan_pick_and_place). object_model: "
          "a RobotModel with the object attached (its object is what is carried).")
      .def("minimum_distance",
           [](MotionPlanner& p, const Eigen::VectorXd& q) {
             std::string pair;
             const double d = p.minimumDistance(q, &pair);
             return py::make_tuple(d, pair);
           },
           py::arg("q"), "Smallest signed distance [m] over the checked pairs at q, and the pair.");
}

}  // namespace pivotplan::bindings
