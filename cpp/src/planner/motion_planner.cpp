#include "pivotplan/planner/motion_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <unordered_set>
#include <utility>

#include "pivotplan/collision/collision_world.hpp"
#include "pivotplan/common/error.hpp"
#include "pivotplan/model/kinematics.hpp"
#include "pivotplan/planner/proxqp_solver.hpp"
#include "pivotplan/planner/qp_builder.hpp"

namespace pivotplan {

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Success: return "success";
    case PlanStatus::Infeasible: return "infeasible";
    case PlanStatus::Stuck: return "stuck";
    case PlanStatus::MaxSteps: return "max_steps";
    case PlanStatus::SolverError: return "solver_error";
    case PlanStatus::InvalidInput: return "invalid_input";
    case PlanStatus::VerificationFailed: return "verification_failed";
    case PlanStatus::NotVertical: return "not_vertical";
  }
  return "?";
}

namespace {
using Clock = std::chrono::steady_clock;
inline double micros(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}
}  // namespace

namespace {
// How deep an ignored pair may penetrate in the verification pass [m].
constexpr double kIgnoredPenetration = 2e-3;
// The multiples of the acceleration limits a step infeasible within them may brake with, in turn.
constexpr double kHardStopScales[] = {2.0, 4.0, 8.0, std::numeric_limits<double>::infinity()};
// Most sub-samples the verification puts between two plan samples.
constexpr int kMaxSubsteps = 10000000;

// Which environment objects a motion ignores, and for which links.
class IgnoreRule {
 public:
  IgnoreRule(const PlanningWorkspace& ws, const Motion& motion)
      : env_(ws.world().numGeometries(), 0),
        link_(ws.model().numBodies(), motion.ignore_links.empty() ? 1 : 0) {
    const CollisionWorld& w = ws.world();
    for (int g = w.numRobotGeometries(); g < w.numGeometries(); ++g)
      for (const auto& name : motion.ignore)
        if (w.isActive(g) && w.geometryName(g) == name) env_[g] = 1;
    for (const auto& name : motion.ignore_links)
      if (ws.model().hasBody(name)) link_[ws.model().bodyIndex(name)] = 1;
  }
  bool operator()(const DistancePair& p) const {
    return p.body_b < 0 && env_[p.b] && link_[p.body_a];
  }

 private:
  std::vector<char> env_, link_;
};

std::string mm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f mm", 1e3 * v);
  return buf;
}

// "a - b at d (margin m)" for the pairs whose rows bind at qd (closest first, at most 3).
std::string bindingPairs(const PlanningWorkspace& ws, const std::vector<DistancePair>& pairs,
                         const std::vector<CollisionRow>& rows, const QpProblem& qp,
                         const Eigen::VectorXd* qd) {
  std::vector<std::pair<double, int>> bind;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const bool active = !qd || qd->size() != qp.A.cols() ||
                        qp.A.row(static_cast<Eigen::Index>(r)).dot(*qd) <= qp.lbA[r] + 1e-6;
    if (active) bind.emplace_back(pairs[rows[r].pair].distance, static_cast<int>(r));
  }
  std::sort(bind.begin(), bind.end());
  std::string out;
  for (std::size_t k = 0; k < bind.size() && k < 3; ++k) {
    const CollisionRow& row = rows[bind[k].second];
    const DistancePair& p = pairs[row.pair];
    out += (out.empty() ? "" : "; ") + ws.world().geometryName(p.a) + " - " +
           ws.world().geometryName(p.b) + " at " + mm(p.distance) + " (margin " + mm(row.margin) +
           ")";
  }
  return out.empty() ? "no collision row binds" : "binding pairs: " + out;
}
}  // namespace

// Per-motion scratch of the step loop (sized once per motion, reused by every step).
struct MotionPlanner::Stepper {
  QpBuilder builder;
  Eigen::VectorXd qd, qd_prev, cost;
  Eigen::VectorXd max_acceleration;  // per dof, AccelerationLimit::acceleration, set per motion
  Eigen::VectorXi locked;
  std::vector<char> skip;
  std::vector<CollisionRow> rows;
  std::optional<IgnoreRule> ignore;  // the motion's, set once per motion
};

namespace {
// Maps model dofs onto the trajectory's joints and appends samples.
class SampleWriter {
 public:
  SampleWriter(const RobotModel& model, Trajectory& out) : out_(out), to_out_(model.dof(), -1) {
    for (int i = 0; i < model.dof(); ++i)
      for (std::size_t k = 0; k < out.joint_names.size(); ++k)
        if (out.joint_names[k] == model.joints()[i].name) to_out_[i] = static_cast<int>(k);
    q_out_ = out.q.empty() ? Eigen::VectorXd::Zero(out.joint_names.size()) : out.q.back();
  }
  // Sample k carries q_k and the velocity commanded from t_k on (q_{k+1} = q_k + qd_k dt), so a
  // switch event derived at the first pivoting sample is sent when the pivoting starts.
  void push(double t, const Eigen::VectorXd& q) {
    for (std::size_t i = 0; i < to_out_.size(); ++i)
      if (to_out_[i] >= 0) q_out_[to_out_[i]] = q[i];
    out_.push(t, q_out_, Eigen::VectorXd::Zero(q_out_.size()));
  }
  // The velocity of the step into the last sample so far, per model dof [rad/s or m/s] (0 for
  // joints the trajectory does not have, and after a standstill): where the next motion starts.
  void lastStepVelocity(Eigen::VectorXd& qd) const {
    qd.setZero(static_cast<Eigen::Index>(to_out_.size()));
    if (out_.qd.size() < 2) return;
    const Eigen::VectorXd& v = out_.qd[out_.qd.size() - 2];
    for (std::size_t i = 0; i < to_out_.size(); ++i)
      if (to_out_[i] >= 0) qd[static_cast<Eigen::Index>(i)] = v[to_out_[i]];
  }
  void setLastVelocity(const Eigen::VectorXd& qd) {
    Eigen::VectorXd& last = out_.qd.back();
    for (std::size_t i = 0; i < to_out_.size(); ++i)
      if (to_out_[i] >= 0) last[to_out_[i]] = qd[i];
  }

 private:
  Trajectory& out_;
  std::vector<int> to_out_;
  Eigen::VectorXd q_out_;
};
}  // namespace

void validatePlannerOptions(const PlannerOptions& o) {
  auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  auto need = [](bool ok, const char* field, const char* rule, double v) {
    requireField(ok, "PlannerOptions", field, rule, v);
  };
  need(positive(o.dt), "dt", "> 0 and finite", o.dt);
  need(o.max_steps > 0, "max_steps", "> 0", o.max_steps);
  need(o.max_steps <= 1000000, "max_steps", "<= 1e6", o.max_steps);
  need(positive(o.qp_tolerance), "qp_tolerance", "> 0 and finite", o.qp_tolerance);
  need(positive(o.influence_distance), "influence_distance", "> 0", o.influence_distance);
  need(std::isnan(o.security_margin) ||
           (o.security_margin >= 0 && o.security_margin < o.influence_distance),
       "security_margin", "in [0, influence_distance) or NaN (unset)", o.security_margin);
  need(std::isnan(o.object_margin) ||
           (o.object_margin >= 0 && o.object_margin < o.influence_distance),
       "object_margin", "in [0, influence_distance) or NaN (unset)", o.object_margin);
  need(o.damper_gain > 0 && o.damper_gain <= 1, "damper_gain", "in (0, 1]", o.damper_gain);
  need(positive(o.damping), "damping", "> 0", o.damping);
  need(positive(o.goal_weight), "goal_weight", "> 0", o.goal_weight);
  need(o.pivot_weight >= 0 && std::isfinite(o.pivot_weight), "pivot_weight", ">= 0",
       o.pivot_weight);
  need(o.max_verticality_error > 0 && !std::isnan(o.max_verticality_error), "max_verticality_error",
       "> 0 (inf: no check)", o.max_verticality_error);
  need(positive(o.base_cost), "base_cost", "> 0", o.base_cost);
  need(positive(o.pivot_cost), "pivot_cost", "> 0", o.pivot_cost);
  need(positive(o.pivot_hold_cost), "pivot_hold_cost", "> 0", o.pivot_hold_cost);
  need(o.stuck_steps > 0, "stuck_steps", "> 0", o.stuck_steps);
  need(o.stuck_velocity >= 0 && std::isfinite(o.stuck_velocity), "stuck_velocity",
       ">= 0 and finite", o.stuck_velocity);
  need(o.acm_samples > 0, "acm_samples", "> 0", o.acm_samples);
  need(positive(o.gains.gain), "gains.gain", "> 0", o.gains.gain);
  need(positive(o.gains.max_linear_velocity), "gains.max_linear_velocity", "> 0",
       o.gains.max_linear_velocity);
  need(positive(o.gains.max_angular_velocity), "gains.max_angular_velocity", "> 0",
       o.gains.max_angular_velocity);
  need(positive(o.gains.position_tolerance), "gains.position_tolerance", "> 0",
       o.gains.position_tolerance);
  need(positive(o.gains.angle_tolerance), "gains.angle_tolerance", "> 0", o.gains.angle_tolerance);
  const JointLimitsOptions& l = o.limits;
  need(l.velocity_scale > 0 && l.velocity_scale <= 1, "limits.velocity_scale", "in (0, 1]",
       l.velocity_scale);
  need(l.position_gain > 0 && l.position_gain <= 1, "limits.position_gain", "in (0, 1]",
       l.position_gain);
  need(l.position_margin >= 0 && std::isfinite(l.position_margin), "limits.position_margin", ">= 0",
       l.position_margin);
  need(l.max_acceleration > 0 && !std::isnan(l.max_acceleration), "limits.max_acceleration",
       "> 0 (inf: none)", l.max_acceleration);
  need(l.max_base_acceleration > 0 && !std::isnan(l.max_base_acceleration),
       "limits.max_base_acceleration", "> 0 (inf: none)", l.max_base_acceleration);
}

std::unique_ptr<QpSolver> makeTunedQpSolver(const std::string& name, const PlannerOptions& o) {
  const std::string solver_name = name.empty() ? defaultQpSolverName() : name;
  if (solver_name == "proxqp") {
    // Joint velocities to qp_tolerance are plenty for a 0.05 s step; the scaling of these
    // small QPs changes little between steps, so it is kept (measured: half the solve time).
    ProxqpSolver::Options po;
    po.eps_abs = o.qp_tolerance;
    po.update_preconditioner = false;
    return std::make_unique<ProxqpSolver>(po);
  }
  return makeQpSolver(solver_name);
}

namespace {
// Unset (NaN) planner margins: the robot's metadata (its config), else the defaults.
PlannerOptions withMargins(PlannerOptions o, const ModelOptions& m) {
  auto pick = [](double planner, double robot, double fallback) {
    return !std::isnan(planner) ? planner : !std::isnan(robot) ? robot : fallback;
  };
  o.security_margin = pick(o.security_margin, m.security_margin, kDefaultSecurityMargin);
  o.object_margin = pick(o.object_margin, m.object_margin, kDefaultObjectMargin);
  return o;
}
}  // namespace

MotionPlanner::MotionPlanner(RobotModel model, PlannerOptions options,
                             const AllowedCollisionMatrix* acm)
    : options_(withMargins(options, model.options())) {
  validatePlannerOptions(options_);
  solver_ = makeTunedQpSolver(options_.solver, options_);
  if (acm) {
    acm_ = *acm;
  } else {
    AcmOptions acm_options;
    acm_options.samples = options_.acm_samples;
    acm_ = AllowedCollisionMatrix::compute(model, acm_options);
  }
  base_ = std::make_unique<PlanningWorkspace>(model, acm_);
  stepper_ = std::make_unique<Stepper>();
}

MotionPlanner::~MotionPlanner() = default;
MotionPlanner::MotionPlanner(MotionPlanner&&) noexcept = default;

void MotionPlanner::setSolver(std::unique_ptr<QpSolver> solver) {
  if (!solver) throw InputError("setSolver: null solver");
  solver_ = std::move(solver);
}

void MotionPlanner::setSolver(const std::string& name) {
  solver_ = makeTunedQpSolver(name, options_);
  options_.solver = name;
}

double MotionPlanner::minimumDistance(const PlanningScene& scene, const Eigen::VectorXd& q,
                                      std::string* pair) {
  PlanningWorkspace& ws = *base_;
  checkConfiguration(ws.model(), q);
  ws.syncObstacles(scene.obstacles());
  forwardKinematics(ws.model(), ws.data(), q);
  ws.world().update(ws.data());
  const DistancePair p = ws.world().minDistance();
  if (pair && p.a >= 0) *pair = ws.world().geometryName(p.a) + " - " + ws.world().geometryName(p.b);
  return p.distance;
}

MotionResult MotionPlanner::plan(const PlanningScene& scene, const Motion& motion,
                                 Eigen::VectorXd& q, Trajectory& out, double& t) {
  return plan(*base_, scene.obstacles(), motion, q, out, t);
}

namespace {
// The motion's costs, locks and the pivot task; sizes the scratch.
std::unique_ptr<AxisAlignTask> setupMotion(const RobotModel& model, const PlannerOptions& opt,
                                           const Motion& motion, Eigen::VectorXd& cost,
                                           Eigen::VectorXi& locked, Eigen::VectorXd& qd) {
  const int n = model.dof();
  const bool held = model.hasObject();
  std::unique_ptr<AxisAlignTask> pivot_task;
  if (held && motion.pivot_vertical) {
    pivot_task = std::make_unique<AxisAlignTask>(makePivotVerticalTask(model, opt.gains));
    pivot_task->weight = opt.pivot_weight;
  }
  locked.setZero(n);
  if (held && motion.lock_pivot) locked[model.pivotDof()] = 1;
  cost.setOnes(n);
  for (int i = 0; i < model.robotDof(); ++i)
    if (model.isBaseDof(i)) cost[i] = opt.base_cost;
  if (held) cost[model.pivotDof()] = motion.hold_angle ? opt.pivot_hold_cost : opt.pivot_cost;
  // Locked dofs: a prohibitive cost instead of lb = ub = 0 (a degenerate box slows the
  // solvers down); the step then zeroes them exactly.
  for (int i = 0; i < n; ++i)
    if (locked[i]) cost[i] = 1e8;
  qd.setZero(n);
  for (const auto& g : motion.goals) g->weight = opt.goal_weight;
  return pivot_task;
}
}  // namespace

namespace {
// The largest goal error [m or rad]; *reached: every goal within its tolerance.
double goalError(const Motion& motion, const StepContext& ctx, bool* reached) {
  *reached = true;
  double err = 0.0;
  for (const auto& g : motion.goals) {
    *reached = *reached && g->reached(ctx);
    err = std::max(err, g->error(ctx));
  }
  return err;
}

// Stuck detection: no progress toward the goals for a while (blocked by a limit or an
// obstacle), or the robot has stopped. update() returns what happened, or null.
class ProgressMonitor {
 public:
  explicit ProgressMonitor(const PlannerOptions& o) : steps_(o.stuck_steps), v_(o.stuck_velocity) {}
  const char* update(int step, double err, const Eigen::VectorXd& qd) {
    const char* stuck = nullptr;
    if (!std::isfinite(best_error_) || err < best_error_ - std::max(1e-4, 1e-3 * best_error_)) {
      best_error_ = err;
      best_step_ = step;
    } else if (step - best_step_ > 4 * steps_) {
      stuck = "no progress";
    }
    if (qd.lpNorm<Eigen::Infinity>() < v_) {
      if (++slow_steps_ >= steps_) stuck = "stopped";
    } else {
      slow_steps_ = 0;
    }
    return stuck;
  }

 private:
  int steps_;
  double v_;
  int slow_steps_ = 0, best_step_ = 0;
  double best_error_ = std::numeric_limits<double>::infinity();
};

// Adds one step's phase times [us] (c: before kinematics, distances, build, solve, and after) and
// its QP size to the running timings.
void addStepTimings(StepTimings& T, const Clock::time_point (&c)[5], int rows, int used_pairs) {
  T.kinematics_us += micros(c[0], c[1]);
  T.distances_us += micros(c[1], c[2]);
  T.build_us += micros(c[2], c[3]);
  T.solve_us += micros(c[3], c[4]);
  T.steps += 1;
  T.rows += rows;
  T.pairs += used_pairs;
}

// One Euler step q += qd dt [rad or m], t += dt [s], locked dofs exactly still whatever the
// solver's tolerance; the sample goes to the writer (its velocity is set by the next step, 0 at
// the end).
void integrateStep(const Eigen::VectorXi& locked, double dt, Eigen::VectorXd& qd,
                   SampleWriter& writer, Eigen::VectorXd& q, double& t) {
  for (int i = 0; i < qd.size(); ++i)
    if (locked[i]) qd[i] = 0.0;
  writer.setLastVelocity(qd);
  q += qd * dt;
  t += dt;
  writer.push(t, q);
}

// "; the start had joint 'j' at v, outside its limits [lo, hi] (...)" for the first joint of q
// outside its position limits; empty if none. A motion brings such a joint back (the position
// damper), which a start far outside cannot finish: its failure then names the joint.
std::string startOutsideLimits(const RobotModel& model, const Eigen::VectorXd& q) {
  const int i = firstOutsideLimits(model, q);
  if (i < 0) return {};
  const JointInfo& j = model.joints()[i];
  return "; the start had joint '" + j.name + "' at " + formatNumber(q[i]) +
         ", outside its limits [" + formatNumber(j.lower) + ", " + formatNumber(j.upper) +
         "], which the motion first brings back inside";
}

// The held object's tilt off vertical at the current kinematics [rad], kept in
// result.max_verticality_error. True, with the reason written, if a motion keeping the object
// vertical tilts it beyond `limit` [rad], which step 0 raises to the start's tilt (a start
// already further off is the caller's: the motion may not tilt it further).
bool tiltedTooFar(const RobotModel& model, const KinematicsData& data, const Motion& motion,
                  int step, double option, double& limit, MotionResult& result) {
  const double tilt = pivotVerticalityError(model, data);
  if (step == 0) limit = std::max(limit, tilt);
  result.max_verticality_error = std::max(result.max_verticality_error, tilt);
  if (!motion.pivot_vertical || tilt <= limit) return false;
  result.reason =
      motion.name + ": the held object hangs " + formatNumber(tilt) + " rad off vertical at step " +
      std::to_string(step) + ", more than " +
      (limit > option ? "at the motion's start (" + formatNumber(limit) + " rad)"
                      : "PlannerOptions.max_verticality_error (" + formatNumber(option) + " rad)") +
      ": the pivot constraint gave way to a goal, a limit or an obstacle";
  return true;
}

// The result with its status set (its reason is already written), moved out (its step pairs
// are not copied).
MotionResult fail(MotionResult&& result, PlanStatus status) {
  result.status = status;
  return std::move(result);
}

// "name: the start is in collision: a - b penetrate by d" for the first pair the motion does not
// ignore that penetrates deeper than the tolerance; empty if none.
std::string startPenetration(const PlanningWorkspace& ws, const std::vector<DistancePair>& pairs,
                             const std::vector<char>& skip, const std::string& name) {
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (!skip[k] && pairs[k].distance < -kIgnoredPenetration)
      return name + ": the start is in collision: " + ws.world().geometryName(pairs[k].a) + " - " +
             ws.world().geometryName(pairs[k].b) + " penetrate by " + mm(-pairs[k].distance);
  return {};
}
}  // namespace

void MotionPlanner::stepDistances(PlanningWorkspace& ws, MotionResult& result) {
  Stepper& S = *stepper_;
  std::vector<DistancePair>& pairs = ws.pairs();
  pairs.clear();
  if (options_.collisions) {
    ws.world().update(ws.data());
    ws.world().computeDistances(options_.influence_distance, pairs);
    result.step_pairs.push_back(pairs);
  }
  S.skip.assign(pairs.size(), 0);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    S.skip[k] = (*S.ignore)(pairs[k]);
    if (!S.skip[k]) result.min_distance = std::min(result.min_distance, pairs[k].distance);
  }
}

QpProblem& MotionPlanner::buildStep(const Motion& motion, AxisAlignTask* pivot_task,
                                    const StepContext& ctx, const std::vector<DistancePair>& pairs,
                                    CollisionLimit& collision, int* used) {
  Stepper& S = *stepper_;
  S.builder.reset(ctx.model.dof(), static_cast<int>(pairs.size()));
  for (const auto& g : motion.goals) S.builder.addTask(*g, ctx);
  for (const auto& x : motion.extra) S.builder.addTask(*x, ctx);
  if (pivot_task) S.builder.addTask(*pivot_task, ctx);
  S.builder.addDamping(options_.damping, S.cost);
  QpProblem& qp = S.builder.problem();
  jointVelocityBounds(ctx, options_.limits, Eigen::VectorXi(), qp.lb, qp.ub, S.qd);
  *used = collision.addRows(ctx, pairs, S.skip, S.locked, S.builder, &S.rows, &S.max_acceleration);
  return S.builder.finish();
}

QpInfo MotionPlanner::solveStep(const StepContext& ctx, QpProblem& problem, bool warm,
                                MotionResult& result) {
  Stepper& S = *stepper_;
  S.qd_prev = S.qd;
  QpInfo info = solver_->solve(problem, S.qd, warm);
  // An obstacle demanding a harder stop than the acceleration limits allow: the braking may
  // use 2, 4, 8 times them, then any slowing down toward 0 (a stop stays feasible), the first
  // that is feasible; the step is counted.
  for (const double scale : kHardStopScales) {
    if (info.status != QpStatus::Infeasible) break;
    jointVelocityBounds(ctx, options_.limits, Eigen::VectorXi(), problem.lb, problem.ub, S.qd_prev,
                        scale);
    S.qd = S.qd_prev;
    info = solver_->solve(problem, S.qd, false);
    if (info.status == QpStatus::Solved) ++result.hard_stops;
  }
  return info;
}

MotionResult MotionPlanner::plan(PlanningWorkspace& ws, const std::vector<Obstacle>& obstacles,
                                 const Motion& motion, Eigen::VectorXd& q, Trajectory& out,
                                 double& t) {
  MotionResult result;
  const RobotModel& model = ws.model();
  const int n = model.dof();
  if (q.size() != n || !q.allFinite()) {
    result.reason = motion.name + ": start configuration has " + std::to_string(q.size()) +
                    " entries or a non-finite value (the model has " + std::to_string(n) + " dofs)";
    return fail(std::move(result), PlanStatus::InvalidInput);
  }
  const std::string outside = startOutsideLimits(model, q);
  ws.syncObstacles(obstacles);
  ws.world().resetWarmStart();  // the plan depends on this request alone
  Stepper& S = *stepper_;
  const std::unique_ptr<AxisAlignTask> pivot_task =
      setupMotion(model, options_, motion, S.cost, S.locked, S.qd);
  SampleWriter writer(model, out);
  // The motion goes on from the velocity the trajectory has reached (the acceleration limit
  // holds across motions); locked dofs are still.
  writer.lastStepVelocity(S.qd);
  for (int i = 0; i < n; ++i)
    if (S.locked[i]) S.qd[i] = 0.0;
  S.ignore.emplace(ws, motion);
  const StepContext ctx{model, ws.data(), options_.dt};
  const AccelerationLimit accel{options_.limits.max_acceleration,
                                options_.limits.max_base_acceleration};
  S.max_acceleration.resize(n);
  for (int i = 0; i < n; ++i) S.max_acceleration[i] = accel.acceleration(model, i);
  const bool held = model.hasObject();
  CollisionLimit collision(
      model, {options_.security_margin, options_.object_margin, options_.damper_gain});
  ProgressMonitor progress(options_);
  result.min_distance = std::numeric_limits<double>::infinity();
  double max_tilt = options_.max_verticality_error;  // [rad], raised to the start's tilt
  if (out.empty()) writer.push(t, q);

  for (int step = 0; step <= options_.max_steps; ++step) {
    Clock::time_point c[5];
    c[0] = Clock::now();
    forwardKinematics(model, ws.data(), q);
    c[1] = Clock::now();
    if (held && tiltedTooFar(model, ws.data(), motion, step, options_.max_verticality_error,
                             max_tilt, result))
      return fail(std::move(result), PlanStatus::NotVertical);
    bool all_reached = false;
    const double err = goalError(motion, ctx, &all_reached);
    result.final_error = err;
    result.steps = step;
    // Done when the goals are reached and the joints can stop within one step's deceleration
    // (the motion ends at rest: its last velocity is 0).
    if (all_reached && accel.canStop(ctx, S.qd)) return result;
    if (step == options_.max_steps) {
      result.reason = motion.name + ": goal not reached in " + std::to_string(step) +
                      " steps (error " + std::to_string(err) + ")" + outside;
      return fail(std::move(result), PlanStatus::MaxSteps);
    }
    stepDistances(ws, result);
    const std::vector<DistancePair>& pairs = ws.pairs();
    if (step == 0) {
      collision.beginMotion(pairs, S.skip);
      result.reason = startPenetration(ws, pairs, S.skip, motion.name);
      if (!result.reason.empty()) return fail(std::move(result), PlanStatus::InvalidInput);
    }
    c[2] = Clock::now();
    int used = 0;
    QpProblem& problem = buildStep(motion, pivot_task.get(), ctx, pairs, collision, &used);
    c[3] = Clock::now();
    const QpInfo info = solveStep(ctx, problem, step > 0, result);
    c[4] = Clock::now();
    addStepTimings(timings_, c, problem.numRows(), used);
    if (info.status != QpStatus::Solved) {
      result.reason = motion.name + ": step " + std::to_string(step) + " QP " +
                      to_string(info.status) + " (" + std::to_string(problem.numRows()) +
                      " collision rows; " + bindingPairs(ws, pairs, S.rows, problem, nullptr) + ")";
      return fail(std::move(result), info.status == QpStatus::Infeasible ? PlanStatus::Infeasible
                                                                         : PlanStatus::SolverError);
    }
    integrateStep(S.locked, options_.dt, S.qd, writer, q, t);
    if (const char* stuck = progress.update(step, err, S.qd)) {
      result.reason = motion.name + ": " + stuck + " " + std::to_string(err) +
                      " short of the goal at step " + std::to_string(step) +
                      " (blocked by a limit or an obstacle; " +
                      bindingPairs(ws, pairs, S.rows, problem, &S.qd) + ")" + outside;
      return fail(std::move(result), PlanStatus::Stuck);
    }
  }
  return result;
}

bool MotionPlanner::verify(const PlanningScene& scene, const Motion& motion,
                           const std::vector<Eigen::VectorXd>& samples, double max_step,
                           double* min_distance, std::string* reason,
                           const std::vector<std::vector<DistancePair>>* known) {
  base_->syncObstacles(scene.obstacles());
  return verify(*base_, motion, samples, max_step, min_distance, reason, known);
}

namespace {
// The verification pass over a motion's samples (MotionPlanner::verify): exact distances at
// every sample; between two samples conservative advancement, and where that cannot rule out a
// contact, checks no more than max_step of motion apart.
class Verifier {
 public:
  Verifier(PlanningWorkspace& ws, const Motion& motion, double influence, double max_step,
           const std::vector<std::vector<DistancePair>>* known, std::string* reason)
      : ws_(ws),
        motion_(motion),
        ignore_(ws, motion),
        influence_(influence),
        max_step_(max_step),
        known_(known),
        reason_(reason),
        a_(ws.model()),
        b_(ws.model()),
        radius_(ws.model().numBodies(), 0.0),
        moved_(ws.model().numBodies(), 0.0),
        has_geometry_(ws.model().numBodies(), 0) {
    const CollisionWorld& w = ws.world();
    for (int g = 0; g < w.numRobotGeometries(); ++g) {  // meshes by their vertices
      const int body = w.geometryBody(g);
      radius_[body] = std::max(radius_[body], w.geometryReach(g));
      has_geometry_[body] = 1;
    }
  }

  bool run(const std::vector<Eigen::VectorXd>& samples) {
    if (samples.empty()) return true;
    if (!exact(samples[0], 0, true)) return false;
    for (std::size_t k = 1; k < samples.size(); ++k)
      if (!segment(samples[k - 1], samples[k], k) || !exact(samples[k], k, true)) return false;
    return true;
  }
  double dmin = std::numeric_limits<double>::infinity();  // +inf: nothing came within reach

 private:
  // A pair closer than the influence distance at the segment's start and its clearance (an
  // ignored pair - fingers around the object being grasped, the object on its support - may
  // touch but not penetrate deeper than the tolerance, so its clearance counts it too).
  struct Near {
    int a, b, body_a, body_b;
    double clearance;
    bool ignored;
  };

  bool fail(const DistancePair& p, std::size_t k) {
    if (reason_)
      *reason_ = motion_.name + ": verification found " + ws_.world().geometryName(p.a) +
                 " penetrating " + ws_.world().geometryName(p.b) + " by " +
                 std::to_string(-p.distance) + " m near sample " + std::to_string(k);
    return false;
  }

  // Every relevant pair at q (sample k's known pairs if given); keep: as the next segment's.
  bool exact(const Eigen::VectorXd& q, std::size_t k, bool keep) {
    const bool reuse = keep && known_ && k < known_->size();
    std::vector<DistancePair>& pairs = ws_.pairs();
    if (!reuse) {
      place(q);
      pairs.clear();
      ws_.world().computeDistances(influence_, pairs);
    }
    if (keep) near_.clear();
    for (const DistancePair& p : reuse ? (*known_)[k] : pairs) {
      const bool ignored = ignore_(p);
      if (p.distance < (ignored ? -kIgnoredPenetration : 0.0)) return fail(p, k);
      if (!ignored) dmin = std::min(dmin, p.distance);
      if (keep)
        near_.push_back({p.a, p.b, p.body_a, p.body_b,
                         p.distance + (ignored ? kIgnoredPenetration : 0.0), ignored});
    }
    return true;
  }

  void place(const Eigen::VectorXd& q) {
    forwardKinematics(ws_.model(), ws_.data(), q);
    ws_.world().update(ws_.data());
  }

  // Over the segment body i's points move at most moved_[i] in W; returns the largest.
  double bodyMotions() {
    constexpr double kSafety = 1.1;  // the chord underestimates arcs slightly
    double most = 0.0;
    for (std::size_t i = 0; i < moved_.size(); ++i) {
      moved_[i] = 0.0;
      if (!has_geometry_[i]) continue;
      const double dp = (b_.X_WB[i].translation() - a_.X_WB[i].translation()).norm();
      const double dth =
          Eigen::AngleAxisd(b_.X_WB[i].linear() * a_.X_WB[i].linear().transpose()).angle();
      moved_[i] = kSafety * (dp + radius_[i] * dth);
      most = std::max(most, moved_[i]);
    }
    return most;
  }

  // How much pair p's distance can change over the segment [m]: the bodies' motions in W, and
  // for two robot bodies at most the motion of one seen from the other (a distance does not
  // change when both move together, as a forearm and its wrist do).
  double pairMotion(const Near& p) const {
    if (p.body_b < 0) return moved_[p.body_a];
    constexpr double kSafety = 1.1;
    const Eigen::Isometry3d X0 = a_.X_WB[p.body_a].inverse() * a_.X_WB[p.body_b];
    const Eigen::Isometry3d X1 = b_.X_WB[p.body_a].inverse() * b_.X_WB[p.body_b];
    const double dp = (X1.translation() - X0.translation()).norm();
    const double dth = Eigen::AngleAxisd(X1.linear() * X0.linear().transpose()).angle();
    return std::min(moved_[p.body_a] + moved_[p.body_b], kSafety * (dp + radius_[p.body_b] * dth));
  }

  // Between samples q0 and q1 (segment k). A pair near q0 whose clearance exceeds its motion
  // cannot touch inside, nor can pairs beyond the influence distance while no body moves half
  // of it. The pairs left open are checked alone, max_step of their motion apart; when bodies
  // move too far for that, every pair is (the boolean query first, exact distances on contact).
  bool segment(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, std::size_t k) {
    forwardKinematics(ws_.model(), a_, q0);
    forwardKinematics(ws_.model(), b_, q1);
    const double most = bodyMotions();
    const bool all = 2.0 * most >= influence_;
    open_.clear();
    double worst = 0.0;
    for (std::size_t i = 0; i < near_.size() && !all; ++i) {
      const double m = pairMotion(near_[i]);
      if (near_[i].clearance > m) continue;
      open_.push_back(static_cast<int>(i));
      worst = std::max(worst, m);
    }
    if (!all && open_.empty()) return true;
    // In double before the conversion: a tiny max_step_ must not overflow the int (undefined,
    // INT_MIN on x86: no sub-sampling at all). The request bounds verify_step from below.
    const double wanted = std::ceil((all ? most : worst) / max_step_);
    const int sub = wanted >= kMaxSubsteps ? kMaxSubsteps : std::max(1, static_cast<int>(wanted));
    for (int s = 1; s < sub; ++s) {
      const double u = static_cast<double>(s) / sub;
      const Eigen::VectorXd q = (1 - u) * q0 + u * q1;
      place(q);
      bool contact = all && ws_.world().anyCollision(0.0);
      for (std::size_t i = 0; i < open_.size() && !contact; ++i)
        contact = ws_.world().pairDistance(near_[open_[i]].a, near_[open_[i]].b).distance < 0.0;
      if (contact && !exact(q, k, false)) return false;
    }
    return true;
  }

  PlanningWorkspace& ws_;
  const Motion& motion_;
  const IgnoreRule ignore_;
  const double influence_, max_step_;
  const std::vector<std::vector<DistancePair>>* known_;
  std::string* reason_;
  KinematicsData a_, b_;                // FK at the segment's ends
  std::vector<double> radius_, moved_;  // per body: reach about its origin, segment motion [m]
  std::vector<char> has_geometry_;
  std::vector<Near> near_;
  std::vector<int> open_;
};
}  // namespace

bool MotionPlanner::verify(PlanningWorkspace& ws, const Motion& motion,
                           const std::vector<Eigen::VectorXd>& samples, double max_step,
                           double* min_distance, std::string* reason,
                           const std::vector<std::vector<DistancePair>>* known) {
  if (!(max_step >= kMinVerifyStep) || !std::isfinite(max_step))
    throw InputError(motion.name + ": verification step " + formatNumber(max_step) +
                     " m: must be finite and >= " + formatNumber(kMinVerifyStep) + " m");
  ws.world().resetWarmStart();
  Verifier v(ws, motion, options_.influence_distance, max_step, known, reason);
  const bool ok = v.run(samples);
  if (ok && min_distance) *min_distance = v.dmin;
  return ok;
}

}  // namespace pivotplan
