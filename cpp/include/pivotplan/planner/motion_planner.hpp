// The velocity-resolved planner: each step builds a QP in the joint velocities from tasks
// (soft, weighted) and limits (hard: joint limits, collision avoidance), solves it and
// integrates q <- q + qd dt, until the goals are reached or a failure is detected.
#pragma once
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pivotplan/collision/allowed_collision_matrix.hpp"
#include "pivotplan/collision/planning_scene.hpp"
#include "pivotplan/model/robot_model.hpp"
#include "pivotplan/planner/axis_align_task.hpp"
#include "pivotplan/planner/collision_limit.hpp"
#include "pivotplan/planner/joint_task.hpp"
#include "pivotplan/planner/orientation_task.hpp"
#include "pivotplan/planner/pivot_task.hpp"
#include "pivotplan/planner/position_task.hpp"
#include "pivotplan/planner/joint_limits.hpp"
#include "pivotplan/planner/planning_workspace.hpp"
#include "pivotplan/planner/qp_solver.hpp"
#include "pivotplan/planner/task.hpp"
#include "pivotplan/planner/trajectory.hpp"

namespace pivotplan {

enum class PlanStatus {
  Success = 0,
  Infeasible,          ///< A step's QP had no solution.
  Stuck,               ///< The robot stopped short of the goal (local minimum, blocked).
  MaxSteps,            ///< The step budget ran out before the goal was reached.
  SolverError,         ///< The QP solver failed numerically.
  InvalidInput,        ///< A goal or the start state was unusable (NaN, out of limits, ...).
  VerificationFailed,  ///< The independent check of the finished plan found a collision.
  /// A held object came further off vertical than PlannerOptions::max_verticality_error and
  /// than at the motion's start (the pivot constraint lost to a goal, a limit or an
  /// obstacle): it would swing in the fingers (with the pivot locked: be carried tilted).
  NotVertical,
};
const char* to_string(PlanStatus status);

constexpr double kDefaultSecurityMargin = 0.015;  ///< [m] links, when neither sets one
constexpr double kDefaultObjectMargin = 0.005;    ///< [m] held object, when neither sets one

struct PlannerOptions {
  double dt = 0.05;             ///< Step length [s].
  int max_steps = 800;          ///< Per motion.
  std::string solver = "";      ///< QP backend ("" = default, see makeQpSolver).
  double qp_tolerance = 1e-7;   ///< ProxQP's absolute tolerance [rad/s, m/s].
  CartesianGains gains;         ///< Cartesian goals' gain, caps and tolerances.
  JointLimitsOptions limits;    ///< Joint limits as velocity bounds.
  bool verify = true;           ///< Verify single motions (pick and place always does).
  double goal_weight = 1.0;     ///< Weight of the goals [-].
  double pivot_weight = 100.0;  ///< Weight of the pivot verticality constraint [-].
  /// Largest angle between the held object's grasp-point-to-CoG vector and gravity that a
  /// motion keeping it vertical (Motion::pivot_vertical) may reach, or its start's angle if
  /// larger; beyond it the motion fails NotVertical [rad], > 0 (inf: no check). The bundled
  /// grids' plans reach at most 0.0132 (shelf D, free angles). With Motion::lock_pivot the
  /// object is held rigidly, so it is carried tilted rather than swinging.
  double max_verticality_error = 0.05;
  double damping = 1e-3;    ///< Regularization of qd [-] (keeps H positive definite).
  double base_cost = 3.0;   ///< Regularization cost of the base joints relative to the arm.
  double pivot_cost = 0.1;  ///< Regularization cost of the pivot joint.
  /// Cost of pivot-joint motion in motions that should keep the grasp angle (Motion::
  /// hold_angle: the pick-and-place lift and, with a free goal angle, the transport): the
  /// gripper then pivots only where it must (insertion), not all along [-].
  double pivot_hold_cost = 100.0;
  bool collisions = true;            ///< Collision avoidance on.
  double influence_distance = 0.10;  ///< Pairs closer than this get a damper row [m].
  /// Robot links vs environment and vs each other [m]. NaN: the robot's (ModelOptions::
  /// security_margin, from its config), else kDefaultSecurityMargin.
  double security_margin = std::numeric_limits<double>::quiet_NaN();
  /// The held object vs the environment [m]. NaN: the robot's (ModelOptions::object_margin),
  /// else kDefaultObjectMargin.
  double object_margin = std::numeric_limits<double>::quiet_NaN();
  double damper_gain = 0.5;      ///< Fraction of (d - margin) a step may close [-].
  int stuck_steps = 15;          ///< Steps with |qd| below stuck_velocity = stuck.
  double stuck_velocity = 2e-3;  ///< [rad/s or m/s], infinity norm.
  int acm_samples = 2000;        ///< Random samples for the allowed-collision matrix.
};

/// One motion: goals that end it when all are reached, and what holds during it.
struct Motion {
  std::string name = "motion";
  std::vector<std::shared_ptr<Task>> goals;  ///< All reached -> done.
  std::vector<std::shared_ptr<Task>> extra;  ///< Further soft tasks (not checked for reached).
  bool pivot_vertical = true;                ///< Keep a held object vertical (if one is attached).
  bool lock_pivot = false;  ///< Hold the pivot joint still (the no-pivoting baseline).
  /// Pivot motion costs PlannerOptions::pivot_hold_cost instead of pivot_cost: the grasp
  /// angle changes only where the goals or the obstacles demand it.
  bool hold_angle = false;
  /// Environment objects not avoided in this motion (the verification pass still rejects a
  /// penetration deeper than 2 mm).
  std::vector<std::string> ignore;
  /// The links (or the object) that may touch the `ignore`d objects; the others still avoid
  /// them. Empty: every link may (the whole robot ignores them).
  std::vector<std::string> ignore_links;
};

/// Time per step spent in each part [us], accumulated over a plan.
struct StepTimings {
  double kinematics_us = 0.0, distances_us = 0.0, build_us = 0.0, solve_us = 0.0;
  long steps = 0;
  long rows = 0;   ///< Inequality rows, summed over steps.
  long pairs = 0;  ///< Distance pairs within the influence distance, summed over steps.
};

struct MotionResult {
  PlanStatus status = PlanStatus::Success;
  std::string reason;
  int steps = 0;
  double final_error = 0.0;  ///< Largest goal error at the end [m or rad].
  /// Largest pivot angle error while held (pivotVerticalityError at the samples) [rad].
  double max_verticality_error = 0.0;
  double min_distance = 0.0;  ///< Smallest distance seen over the motion [m].
  /// Steps whose QP was infeasible within the acceleration limits and that were solved with
  /// braking at 2, 4, 8 times them or unbounded (JointLimitsOptions::max_acceleration); 0 when
  /// the plan keeps them.
  int hard_stops = 0;
  /// Per step k: the distance pairs computed at its sample q_k (within the influence
  /// distance, ignored ones included), which the verification pass reuses instead of
  /// recomputing them. Empty with collision avoidance off.
  std::vector<std::vector<DistancePair>> step_pairs;
  bool ok() const { return status == PlanStatus::Success; }
};

/// Smallest verification resolution a request may ask for [m] (the work grows as its inverse).
constexpr double kMinVerifyStep = 1e-5;

class MotionPlanner {
 public:
  /// Throws InputError naming the option that is out of range. Unset (NaN) margins become the
  /// model's, else the defaults (options() holds the values used). The allowed-collision matrix of
  /// the robot links is computed from `options.acm_samples` random samples unless `acm` is
  /// given (one computed before for the same robot, e.g. cached by the caller). `model` may
  /// carry an attached object (then its single motions hold it).
  MotionPlanner(RobotModel model, PlannerOptions options = {},
                const AllowedCollisionMatrix* acm = nullptr);
  ~MotionPlanner();
  MotionPlanner(MotionPlanner&&) noexcept;

  const RobotModel& model() const { return base_->model(); }
  const PlannerOptions& options() const { return options_; }
  /// Swap the QP backend.
  void setSolver(std::unique_ptr<QpSolver> solver);
  /// Swap the QP backend by name, with the planner's tuning of it (tolerance, scaling).
  void setSolver(const std::string& name);
  const QpSolver& solver() const { return *solver_; }

  /// Plans one motion from q (model().dof() entries) among the scene's obstacles; appends
  /// samples to `out` mapped onto its joint names (dofs of the model not in out.joint_names
  /// are dropped; out's joints missing from the model keep their last value). On return q
  /// holds the final configuration. The scene is only read. Never throws for planning
  /// failures: they come back as a status with a reason.
  MotionResult plan(const PlanningScene& scene, const Motion& motion, Eigen::VectorXd& q,
                    Trajectory& out, double& t);
  /// The same on a given workspace (a model variant; its obstacles synced from `obstacles`).
  MotionResult plan(PlanningWorkspace& ws, const std::vector<Obstacle>& obstacles,
                    const Motion& motion, Eigen::VectorXd& q, Trajectory& out, double& t);

  /// Timings accumulated since the last reset.
  const StepTimings& timings() const { return timings_; }
  void resetTimings() { timings_ = StepTimings{}; }

  /// Smallest signed distance over all checked pairs at q among the scene's obstacles (no
  /// influence cut) [m]; names the pair in `pair` if given.
  double minimumDistance(const PlanningScene& scene, const Eigen::VectorXd& q,
                         std::string* pair = nullptr);

  /// The verification pass for samples planned by one motion (same ignore rules): exact
  /// distances at every sample; between two samples, where neither end is clear by more than
  /// twice the largest displacement of any point of any link or of the object, also at
  /// interpolated points no more than `max_step` [m] of motion apart (conservative advancement:
  /// elsewhere nothing can touch). Returns true if nothing that the motion does not ignore
  /// touches or penetrates (ignored pairs may touch, not penetrate deeper than 2 mm); otherwise
  /// `reason` names the pair and the sample. `min_distance` gets the smallest distance seen
  /// over the pairs that must not touch [m] (+inf if none came within the influence distance).
  /// `known` (optional): the pairs already computed at samples[0..known.size()) (a motion's
  /// MotionResult::step_pairs, with the same obstacles), used instead of recomputing them.
  /// Throws InputError unless max_step is finite and >= kMinVerifyStep.
  bool verify(PlanningWorkspace& ws, const Motion& motion,
              const std::vector<Eigen::VectorXd>& samples, double max_step, double* min_distance,
              std::string* reason, const std::vector<std::vector<DistancePair>>* known = nullptr);
  bool verify(const PlanningScene& scene, const Motion& motion,
              const std::vector<Eigen::VectorXd>& samples, double max_step, double* min_distance,
              std::string* reason, const std::vector<std::vector<DistancePair>>* known = nullptr);

  /// The allowed-collision matrix of the robot links (computed once at construction).
  const AllowedCollisionMatrix& allowedCollisions() const { return acm_; }
  /// The planner's workspace of its own model.
  PlanningWorkspace& workspace() { return *base_; }

 private:
  struct Stepper;
  // Step parts of plan(): the distance pairs at the step's configuration (and which the motion
  // ignores), and the step's QP from the tasks and limits.
  void stepDistances(PlanningWorkspace& ws, MotionResult& result);
  QpProblem& buildStep(const Motion& motion, AxisAlignTask* pivot_task, const StepContext& ctx,
                       const std::vector<DistancePair>& pairs, CollisionLimit& collision,
                       int* used);
  // The step's QP solved into the stepper's qd (warm: from the last solution); an infeasible
  // one again with the braking relaxed (kHardStopScales), counted in result.hard_stops.
  QpInfo solveStep(const StepContext& ctx, QpProblem& problem, bool warm, MotionResult& result);
  PlannerOptions options_;
  AllowedCollisionMatrix acm_;
  std::unique_ptr<QpSolver> solver_;
  std::unique_ptr<PlanningWorkspace> base_;
  std::unique_ptr<Stepper> stepper_;
  StepTimings timings_;
};

/// The planner's QP backend by name with its tuning (ProxQP: the tolerance and kept scaling).
std::unique_ptr<QpSolver> makeTunedQpSolver(const std::string& name, const PlannerOptions& options);
/// Throws InputError naming the first PlannerOptions field that is out of range.
void validatePlannerOptions(const PlannerOptions& options);

}  // namespace pivotplan
