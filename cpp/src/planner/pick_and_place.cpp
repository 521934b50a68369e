#include "pivotplan/planner/pick_and_place.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "pivotplan/common/error.hpp"
#include "pivotplan/model/kinematics.hpp"
#include "pivotplan/planner/joint_task.hpp"

namespace pivotplan {

Eigen::Isometry3d graspFrame(const Eigen::Vector3d& p_W, const Eigen::Vector3d& forward_W) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d f = forward_W - forward_W.dot(z) * z;
  if (!(f.norm() > 1e-9) || !f.allFinite() || !p_W.allFinite())
    throw InputError("grasp frame: forward direction must be finite and not vertical");
  f.normalize();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = f.cross(z);
  X.linear().col(1) = -f;
  X.linear().col(2) = -z;
  X.translation() = p_W;
  return X;
}

double approachAngle(const Eigen::Matrix3d& R_WT, const Eigen::Vector3d& forward_W) {
  const Eigen::Vector3d z_T = R_WT.col(2);
  Eigen::Vector3d f = forward_W;
  f.z() = 0.0;
  f.normalize();
  return -std::atan2(z_T.dot(f), -z_T.z());
}

Eigen::Matrix3d toolOrientation(const Eigen::Matrix3d& R_WO, double alpha,
                                const Eigen::Matrix3d& R_TC) {
  // R_WC = R_WO Rx(-alpha): the closing frame turned by -alpha about the closing axis x_O.
  return R_WO * Eigen::AngleAxisd(-alpha, Eigen::Vector3d::UnitX()).toRotationMatrix() *
         R_TC.transpose();
}

void validateRequest(const PickAndPlaceRequest& r, int robot_dof) {
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw InputError("PickAndPlaceRequest." + what);
  };
  auto horizontal = [](const Eigen::Vector3d& f) {
    return f.allFinite() && std::hypot(f.x(), f.y()) > 1e-6;
  };
  need(r.p_WPick.allFinite(), "p_WPick: not finite");
  need(r.p_WPlace.allFinite(), "p_WPlace: not finite");
  need(horizontal(r.forward_pick), "forward_pick: must be finite with a horizontal component");
  need(horizontal(r.forward_place), "forward_place: must be finite with a horizontal component");
  for (const auto* a : {&r.start_angle, &r.goal_angle})
    need(!*a || std::isfinite(**a),
         std::string(a == &r.start_angle ? "start" : "goal") + "_angle: not finite");
  need(!r.lock_pivot ||
           (r.start_angle && r.goal_angle && std::abs(*r.start_angle - *r.goal_angle) <= 1e-9),
       "lock_pivot: the no-pivoting baseline needs fixed and equal start and goal angles");
  need(r.object.p_OCog.norm() > 1e-6 && r.object.p_OCog.allFinite(),
       "object.p_OCog: the CoG coincides with the grasp point (the pivot constraint has no "
       "direction) or is not finite");
  if (r.object.p_OCog.allFinite()) {
    // Hanging vertical (the pivot constraint) and standing upright at the pick and place (the
    // orientation goals on O) agree only while the CoG lies on z_O: 1 mm off on E (0.95 deg)
    // already left the lift stuck, 0.5 mm (0.48 deg) planned.
    const Eigen::Vector3d& c = r.object.p_OCog;
    const double off = std::hypot(c.x(), c.y()), tilt = std::atan2(off, c.z());  // z_O: down
    need(tilt <= kMaxCogTilt,
         "object.p_OCog: the CoG is " + formatNumber(off * 1e3) + " mm off the object's z axis (" +
             formatNumber(tilt * 180.0 / M_PI) +
             " deg from it seen from the grasp point); "
             "hanging vertical, the object could not stand upright at the pick and the place. "
             "Grasp it above its CoG (an object frame O whose z axis passes through it); "
             "plannable: within " +
             formatNumber(kMaxCogTilt * 180.0 / M_PI) + " deg");
  }
  need(r.q0.size() == 0 || (r.q0.size() == robot_dof && r.q0.allFinite()),
       "q0: must be empty or have " + std::to_string(robot_dof) + " finite entries");
  const std::pair<const char*, double> positive[] = {{"pregrasp_distance", r.pregrasp_distance},
                                                     {"preplace_distance", r.preplace_distance},
                                                     {"retreat_distance", r.retreat_distance},
                                                     {"grasp_time", r.grasp_time},
                                                     {"verify_step", r.verify_step},
                                                     {"grasp_force", r.grasp_force}};
  for (const auto& [name, v] : positive)
    need(v > 0 && std::isfinite(v), std::string(name) + ": must be > 0, got " + std::to_string(v));
  // Verification work grows as 1 / verify_step: 1e-8 m took 1.7 s, 1e-11 m did not finish.
  need(!(r.verify_step < kMinVerifyStep),
       "verify_step: must be >= " + formatNumber(kMinVerifyStep) + " m, got " +
           formatNumber(r.verify_step));
  need(r.lift_height >= 0 && std::isfinite(r.lift_height), "lift_height: must be >= 0");
  need(r.open_margin >= 0 && std::isfinite(r.open_margin), "open_margin: must be >= 0");
  need(r.switching.threshold >= 0 && std::isfinite(r.switching.threshold),
       "switching.threshold: must be >= 0");
  need(r.switching.min_duration >= 0 && std::isfinite(r.switching.min_duration),
       "switching.min_duration: must be >= 0");
  need(r.support_tolerance >= 0 && std::isfinite(r.support_tolerance),
       "support_tolerance: must be >= 0 and finite");
}

std::vector<PhaseSpec> pickAndPlacePhases(const PickAndPlaceRequest& r) {
  using T = GoalTarget;
  const GoalFrame tool = GoalFrame::Tool, obj = GoalFrame::Object;
  auto pos = [](GoalFrame f, GoalTarget t) { return GoalSpec{f, t, false}; };
  auto rot = [](GoalFrame f, GoalTarget t) { return GoalSpec{f, t, true}; };
  std::vector<PhaseSpec> p;
  p.push_back({"open", GraspCommand::Open, {}, IgnoreSpec::None, false});
  p.push_back({"approach",
               {},
               {pos(tool, T::PickPregrasp), rot(tool, T::PickAngle)},
               IgnoreSpec::None,
               false});
  p.push_back({"move_in",
               {},
               {pos(tool, T::PickGrasp), rot(tool, T::HoldOrientation)},
               IgnoreSpec::FingersPickedObject,
               false});
  p.push_back({"grasp", GraspCommand::Grasp, {}, IgnoreSpec::None, false});
  // The grasp angle holds through the lift and (unless a fixed goal angle asks for the turn)
  // the transport: the gripper pivots where the place demands it, not all along.
  p.push_back({"lift",
               {},
               {pos(obj, T::Lift), rot(obj, T::HoldOrientation)},
               IgnoreSpec::ObjectPickSupport,
               true,
               r.hold_angle});
  PhaseSpec transport{
      "transport",      {},   {pos(obj, T::Standoff), rot(obj, T::PlaceOrientation)},
      IgnoreSpec::None, true, r.hold_angle && !r.goal_angle};
  if (r.goal_angle) transport.goals.push_back(rot(tool, T::GoalAngle));
  p.push_back(transport);
  // Insert straight into the place, above it; lower onto the support. With a fixed goal angle
  // the tool keeps it; with a free one the gripper may still turn about the closing axis
  // (collision avoidance tilts it under a low layer) while the pivot keeps the object hanging.
  for (const auto& [name, target, ignore] :
       {std::tuple{"insert", T::AbovePlace, IgnoreSpec::None},
        std::tuple{"lower", T::Place, IgnoreSpec::ObjectPlaceSupport}}) {
    PhaseSpec s{name, {}, {pos(obj, target), rot(obj, T::PlaceOrientation)}, ignore, true};
    if (r.goal_angle) s.goals.push_back(rot(tool, T::HoldOrientation));
    p.push_back(s);
  }
  p.push_back({"release", GraspCommand::Release, {}, IgnoreSpec::None, false});
  // Back out along the approach axis (-z_T), the way the fingers came in.
  p.push_back({"retreat",
               {},
               {pos(tool, T::Retreat), rot(tool, T::HoldOrientation)},
               IgnoreSpec::FingersPlacedObject,
               false});
  return p;
}

namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a) {
  return std::chrono::duration<double>(Clock::now() - a).count();
}
template <class T>
std::shared_ptr<Task> shared(T task) {
  return std::make_shared<T>(std::move(task));
}

class Executive {
 public:
  Executive(MotionPlanner& planner, const PlanningScene& scene, const PickAndPlaceRequest& req,
            PickAndPlacePlan& plan);
  void run();

 private:
  const RobotModel& model() const { return held_ ? held_ws_->model() : free_ws_->model(); }
  PlanningWorkspace& ws() { return held_ ? *held_ws_ : *free_ws_; }
  Eigen::Isometry3d pose(int body) {
    forwardKinematics(model(), ws().data(), q_);
    return ws().data().X_WB[body];
  }
  bool runMotion(const PhaseSpec& spec);
  bool resumePivoting(const Motion& m, std::size_t first, double t_first, MotionResult& r,
                      Eigen::VectorXd& q);
  void runGripper(const PhaseSpec& spec);
  Motion makeMotion(const PhaseSpec& spec);
  std::shared_ptr<Task> makeGoal(const GoalSpec& g);
  void setIgnore(IgnoreSpec spec, Motion& m) const;
  bool verifyMotion(const Motion& m, std::size_t first, const MotionResult& r);
  void grasp();
  void release();
  void beginPhase(const PhaseSpec& spec);
  bool fail(PlanStatus s, const std::string& why) {
    plan_.status = s;
    plan_.reason = why;
    return false;
  }
  void finish();

  MotionPlanner& planner_;
  const PickAndPlaceRequest& req_;
  PickAndPlacePlan& plan_;
  std::vector<Obstacle> obstacles_;  // the world as the plan goes (the scene is never edited)
  std::unique_ptr<PlanningWorkspace> free_ws_, held_ws_;
  std::vector<std::string> fingers_;
  Eigen::VectorXd q_;
  double t_ = 0.0, open_ = 0.0, verify_s_ = 0.0;
  bool held_ = false;
  int pivot_col_ = -1;
  Eigen::Matrix3d R_TC_ = Eigen::Matrix3d::Identity();  // closing frame C in the tool frame T
  std::string placed_name_;
};

Executive::Executive(MotionPlanner& planner, const PlanningScene& scene,
                     const PickAndPlaceRequest& req, PickAndPlacePlan& plan)
    : planner_(planner), req_(req), plan_(plan), obstacles_(scene.obstacles()) {
  const RobotModel& base = planner.model();
  if (base.hasObject())
    throw InputError("pick and place: the planner's robot model must not hold an object");
  R_TC_ = base.closingFrame();  // the grasp conventions hold in C, whatever T's closing axis
  if (base.fingerBodies().empty())
    throw InputError("pick and place needs the finger links: give ModelOptions.finger_joints");
  validateRequest(req, base.robotDof());
  validateRequestInScene(req, scene);
  q_ = req.q0.size() ? req.q0 : scene.robotState();
  if (q_.size() != base.robotDof())
    throw InputError("pick and place: the scene's robot state has " + std::to_string(q_.size()) +
                     " entries, the robot " + std::to_string(base.robotDof()) +
                     " dofs (set it, or give PickAndPlaceRequest.q0)");
  // The start reaches the collision world through the kinematics: within the joint limits
  // (a prismatic base at 1e10 m would make FCL's distance queries abort).
  if (const int i = firstOutsideLimits(base, q_, 1e-6); i >= 0) {
    const JointInfo& j = base.joints()[i];
    throw InputError(std::string("pick and place: the start configuration (") +
                     (req.q0.size() ? "PickAndPlaceRequest.q0" : "the scene's robot state") +
                     ") has joint '" + j.name + "' at " + std::to_string(q_[i]) +
                     ", outside its limits [" + std::to_string(j.lower) + ", " +
                     std::to_string(j.upper) + "]");
  }
  open_ = std::min(req.object.width + req.open_margin, base.options().max_gripper_opening);
  RobotModel free_model = base;
  free_model.setGripperOpening(open_);
  RobotModel held_model = free_model;
  held_model.attachObject(req.object);
  free_ws_ = std::make_unique<PlanningWorkspace>(free_model, planner.allowedCollisions());
  held_ws_ = std::make_unique<PlanningWorkspace>(held_model, planner.allowedCollisions());
  // The finger links and everything fixed below them (pads, sensors).
  const std::vector<int> finger_bodies = base.fingerBodies();
  for (int b = 0; b < base.numBodies(); ++b)
    for (int k = b; k >= 0; k = base.body(k).parent)
      if (std::find(finger_bodies.begin(), finger_bodies.end(), k) != finger_bodies.end()) {
        fingers_.push_back(base.body(b).name);
        break;
      }
  plan_.object = req.object;
  plan_.object_name = req.object_name.empty() ? req.object.name : req.object_name;
  plan_.X_WO_pick = graspFrame(req.p_WPick, req.forward_pick);
  plan_.X_WO_place = graspFrame(req.p_WPlace, req.forward_place);
  plan_.start_angle_free = !req.start_angle;
  plan_.goal_angle_free = !req.goal_angle;
  plan_.min_distance = std::numeric_limits<double>::infinity();
}

void Executive::beginPhase(const PhaseSpec& spec) {
  Trajectory& traj = plan_.trajectory;
  if (!traj.phases.empty()) traj.phases.back().t_end = t_;
  Phase p;
  p.name = spec.name;
  p.t_start = t_;
  p.gripper_action = spec.gripper.has_value();
  if (spec.gripper) p.command = *spec.gripper;
  p.gripper_width = spec.gripper == GraspCommand::Grasp ? req_.object.width : open_;
  p.holding = spec.holding;
  traj.phases.push_back(p);
}

std::shared_ptr<Task> Executive::makeGoal(const GoalSpec& g) {
  const CartesianGains& gains = planner_.options().gains;
  const int F = g.frame == GoalFrame::Tool ? model().tipBody() : model().objectBody();
  const Eigen::Isometry3d X = pose(F);
  const Eigen::Vector3d up(0, 0, req_.lift_height);
  const Eigen::Isometry3d &pick = plan_.X_WO_pick, &place = plan_.X_WO_place;
  const Eigen::Vector3d f_place = -place.linear().col(1);
  switch (g.target) {
    case GoalTarget::PickPregrasp:
      return shared(PositionTask(F, pick.translation(), gains,
                                 Eigen::Vector3d(0, 0, req_.pregrasp_distance)));
    case GoalTarget::PickGrasp: return shared(PositionTask(F, pick.translation(), gains));
    case GoalTarget::PickAngle:
      if (req_.start_angle)
        return shared(
            OrientationTask(F, toolOrientation(pick.linear(), *req_.start_angle, R_TC_), gains));
      return shared(AxisAlignTask(F, model().options().pivot_axis_T, pick.linear().col(0), gains,
                                  "closing_axis"));
    case GoalTarget::HoldOrientation: return shared(OrientationTask(F, X.linear(), gains));
    case GoalTarget::Lift: return shared(PositionTask(F, pick.translation() + up, gains));
    case GoalTarget::Standoff:
      return shared(
          PositionTask(F, place.translation() + up - req_.preplace_distance * f_place, gains));
    case GoalTarget::PlaceOrientation: return shared(OrientationTask(F, place.linear(), gains));
    case GoalTarget::GoalAngle:
      return shared(
          OrientationTask(F, toolOrientation(place.linear(), *req_.goal_angle, R_TC_), gains));
    case GoalTarget::AbovePlace: return shared(PositionTask(F, place.translation() + up, gains));
    case GoalTarget::Place: return shared(PositionTask(F, place.translation(), gains));
    case GoalTarget::Retreat:
      return shared(
          PositionTask(F, X.translation() - req_.retreat_distance * X.linear().col(2), gains));
  }
  throw InputError("pick and place: unknown goal target");
}

void Executive::setIgnore(IgnoreSpec spec, Motion& m) const {
  const std::string obj = held_ws_->model().body(held_ws_->model().objectBody()).name;
  switch (spec) {
    case IgnoreSpec::None: return;
    case IgnoreSpec::FingersPickedObject:
      if (!req_.object_name.empty()) m.ignore = {req_.object_name};
      m.ignore_links = fingers_;
      return;
    case IgnoreSpec::ObjectPickSupport:
      if (!req_.pick_support.empty()) m.ignore = {req_.pick_support};
      m.ignore_links = {obj};
      return;
    case IgnoreSpec::ObjectPlaceSupport:
      if (!req_.place_support.empty()) m.ignore = {req_.place_support};
      m.ignore_links = {obj};
      return;
    case IgnoreSpec::FingersPlacedObject:
      m.ignore = {placed_name_};
      m.ignore_links = fingers_;
      return;
  }
}

Motion Executive::makeMotion(const PhaseSpec& spec) {
  Motion m;
  m.name = spec.name;
  for (const GoalSpec& g : spec.goals) m.goals.push_back(makeGoal(g));
  setIgnore(spec.ignore, m);
  if (m.ignore.empty()) m.ignore_links.clear();  // nothing ignored: every link avoids all
  m.lock_pivot = spec.holding && req_.lock_pivot;
  m.hold_angle = spec.hold_angle;
  return m;
}

bool Executive::verifyMotion(const Motion& m, std::size_t first, const MotionResult& r) {
  const auto a = Clock::now();
  const Trajectory& traj = plan_.trajectory;
  std::vector<int> col(model().dof());
  for (int i = 0; i < model().dof(); ++i)
    for (std::size_t k = 0; k < traj.joint_names.size(); ++k)
      if (traj.joint_names[k] == model().joints()[i].name) col[i] = static_cast<int>(k);
  std::vector<Eigen::VectorXd> samples;
  for (std::size_t k = first == 0 ? 0 : first - 1; k < traj.q.size(); ++k) {
    Eigen::VectorXd qq(model().dof());
    for (int i = 0; i < model().dof(); ++i) qq[i] = traj.q[k][col[i]];
    samples.push_back(qq);
  }
  double dmin = 0.0;
  std::string why;
  ws().syncObstacles(obstacles_);
  // A motion that starts a trajectory pushed its own first sample; one that continues it
  // starts at the previous motion's last sample: either way step k's pairs are samples[k]'s.
  const bool ok = planner_.verify(ws(), m, samples, req_.verify_step, &dmin, &why, &r.step_pairs);
  verify_s_ += seconds(a);
  plan_.min_distance = std::min(plan_.min_distance, dmin);
  return ok || fail(PlanStatus::VerificationFailed, why);
}

// Keeping the grasp angle did not get the motion to its goal. Plan it pivoting freely; then,
// where the object is held (lift, transport), try to concentrate that pivoting: first turn
// the gripper on the spot (the object kept where it is, hanging) to the pivot angle the free
// motion ends at, then the motion again keeping that angle. The turn-then-hold version is
// kept when both parts reach their goals; otherwise the free one. False if the free motion
// does not reach the goal either.
bool Executive::resumePivoting(const Motion& m, std::size_t first, double t_first, MotionResult& r,
                               Eigen::VectorXd& q) {
  Trajectory& traj = plan_.trajectory;
  auto truncate = [&](std::size_t size, double t) {
    traj.t.resize(size);
    traj.q.resize(size);
    traj.qd.resize(size);
    traj.qd.back().setZero();
    t_ = t;
  };
  Motion pivoting = m;
  pivoting.hold_angle = false;
  truncate(first, t_first);
  q = q_;
  r = planner_.plan(ws(), obstacles_, pivoting, q, traj, t_);
  if (!r.ok() || !held_) return r.ok();
  // keep the free motion to restore it if turning first does not work
  const Trajectory free_traj = traj;
  const MotionResult free_r = r;
  const Eigen::VectorXd free_q = q;
  const double free_t = t_;
  const int pivot = model().pivotDof();
  Motion turn = pivoting;
  turn.name = m.name + " (turn)";
  turn.goals = {shared(PositionTask(model().objectBody(), pose(model().objectBody()).translation(),
                                    planner_.options().gains)),
                shared(JointTask({pivot}, Eigen::VectorXd::Constant(1, free_q[pivot])))};
  truncate(first, t_first);
  q = q_;
  MotionResult a = planner_.plan(ws(), obstacles_, turn, q, traj, t_);
  MotionResult b;
  if (a.ok()) b = planner_.plan(ws(), obstacles_, m, q, traj, t_);
  if (a.ok() && b.ok()) {
    // the verification reuses step k's distances at the motion's sample k
    if (!a.step_pairs.empty() && a.step_pairs.size() == static_cast<std::size_t>(a.steps))
      b.step_pairs.insert(b.step_pairs.begin(), a.step_pairs.begin(), a.step_pairs.end());
    else
      b.step_pairs.clear();
    b.steps += a.steps;
    b.min_distance = std::min(a.min_distance, b.min_distance);
    b.max_verticality_error = std::max(a.max_verticality_error, b.max_verticality_error);
    b.hard_stops += a.hard_stops;
    r = std::move(b);
    return true;
  }
  traj = free_traj;  // turning first failed: the free motion
  r = free_r;
  q = free_q;
  t_ = free_t;
  return true;
}

bool Executive::runMotion(const PhaseSpec& spec) {
  const Motion m = makeMotion(spec);
  const std::size_t first = plan_.trajectory.q.size();
  const double t_first = t_;
  beginPhase(spec);
  Eigen::VectorXd q = q_;
  MotionResult r = planner_.plan(ws(), obstacles_, m, q, plan_.trajectory, t_);
  if (!r.ok() && m.hold_angle) resumePivoting(m, first, t_first, r, q);
  plan_.motions.push_back({m.name, r.status, r.steps, r.final_error, r.min_distance});
  if (held_)
    plan_.max_verticality_error = std::max(plan_.max_verticality_error, r.max_verticality_error);
  plan_.min_distance = std::min(plan_.min_distance, r.min_distance);
  plan_.hard_stops += r.hard_stops;
  if (!r.ok()) return fail(r.status, r.reason);
  if (!verifyMotion(m, first, r)) return false;
  q_ = q;
  return true;
}

void Executive::runGripper(const PhaseSpec& spec) {
  beginPhase(spec);
  const double dt = planner_.options().dt;
  const int steps = std::max(1, static_cast<int>(std::ceil(req_.grasp_time / dt)));
  Trajectory& traj = plan_.trajectory;
  const Eigen::VectorXd last = traj.q.back();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(last.size());
  for (int k = 0; k < steps; ++k) {
    t_ += dt;
    traj.push(t_, last, zero);
  }
}

// Close on the object: the pivot joint appears at the angle that keeps O as it stands, and the
// object leaves the world's obstacles (it moves with the robot now).
void Executive::grasp() {
  const Eigen::Isometry3d X_WT = pose(model().tipBody());
  plan_.start_angle = approachAngle(X_WT.linear(), req_.forward_pick);
  // R_CO = R_TC^T R_TO = Rx(theta0): the object's turn about the closing axis x_C.
  const Eigen::Matrix3d R_CO = (X_WT.linear() * R_TC_).transpose() * plan_.X_WO_pick.linear();
  const double theta0 = std::atan2(R_CO(2, 1), R_CO(1, 1));
  for (auto& qs : plan_.trajectory.q) qs[pivot_col_] = theta0;
  obstacles_.erase(std::remove_if(obstacles_.begin(), obstacles_.end(),
                                  [&](const Obstacle& o) { return o.name == req_.object_name; }),
                   obstacles_.end());
  Eigen::VectorXd q(q_.size() + 1);
  q << q_, theta0;
  q_ = q;
  held_ = true;
}

// Open: the object stays where it is, an obstacle again.
void Executive::release() {
  const Eigen::Isometry3d X_WO = pose(model().objectBody());
  plan_.goal_angle = approachAngle(pose(model().tipBody()).linear(), req_.forward_place);
  placed_name_ = plan_.object_name;
  Obstacle placed{placed_name_, req_.object.shape, X_WO * req_.object.X_OS};
  obstacles_.push_back(placed);
  plan_.scene_diff.added.push_back(placed);
  held_ = false;
  q_ = Eigen::VectorXd(q_.head(model().dof()));
}

void Executive::run() {
  Trajectory& traj = plan_.trajectory;
  for (const auto& j : free_ws_->model().joints()) traj.joint_names.push_back(j.name);
  traj.joint_names.push_back(free_ws_->model().options().pivot_joint);
  pivot_col_ = static_cast<int>(traj.joint_names.size()) - 1;
  Eigen::VectorXd first = Eigen::VectorXd::Zero(traj.joint_names.size());
  first.head(q_.size()) = q_;
  traj.push(0.0, first, Eigen::VectorXd::Zero(first.size()));
  for (const PhaseSpec& spec : pickAndPlacePhases(req_)) {
    if (spec.gripper) {
      runGripper(spec);
      if (*spec.gripper == GraspCommand::Grasp) grasp();
      if (*spec.gripper == GraspCommand::Release) release();
    } else if (!runMotion(spec)) {
      break;
    }
  }
  if (!traj.phases.empty()) traj.phases.back().t_end = traj.t.back();
  plan_.verification_time = verify_s_;
  if (plan_.ok()) finish();
}

// The plan's outputs that follow from the trajectory: switch events, the command schedule and
// the scene change.
void Executive::finish() {
  const Trajectory& traj = plan_.trajectory;
  const int n = traj.size();
  std::vector<double> v(n);
  std::vector<char> held(n, 0);
  for (int i = 0; i < n; ++i) {
    v[i] = traj.qd[i][pivot_col_];
    for (const Phase& p : traj.phases)  // a boundary sample starts the next phase
      if (p.holding && traj.t[i] >= p.t_start - 1e-9 && traj.t[i] < p.t_end - 1e-9) held[i] = 1;
  }
  plan_.switch_events = deriveSwitchEvents(traj.t, v, held, req_.switching);
  auto sampleAt = [&](double t) {
    return static_cast<int>(std::lower_bound(traj.t.begin(), traj.t.end(), t - 1e-9) -
                            traj.t.begin());
  };
  for (const Phase& p : traj.phases)
    if (p.gripper_action)
      plan_.commands.push_back({p.t_start, p.command,
                                p.command == GraspCommand::Grasp ? req_.grasp_force : 0.0,
                                sampleAt(p.t_start)});
  plan_.commands.insert(plan_.commands.end(), plan_.switch_events.begin(),
                        plan_.switch_events.end());
  std::stable_sort(
      plan_.commands.begin(), plan_.commands.end(),
      [](const GraspCommandEvent& a, const GraspCommandEvent& b) { return a.t < b.t; });
  if (!req_.object_name.empty()) plan_.scene_diff.removed.push_back(req_.object_name);
  plan_.scene_diff.robot_state = q_;
}

}  // namespace

namespace {
PickAndPlacePlan planOnce(MotionPlanner& planner, const PlanningScene& scene,
                          const PickAndPlaceRequest& request) {
  PickAndPlacePlan plan;
  Executive exec(planner, scene, request, plan);
  exec.run();
  return plan;
}
}  // namespace

PickAndPlacePlan planPickAndPlace(MotionPlanner& planner, const PlanningScene& scene,
                                  const PickAndPlaceRequest& request) {
  const auto start = Clock::now();
  planner.resetTimings();
  PickAndPlacePlan plan = planOnce(planner, scene, request);
  if (!plan.ok() && request.hold_angle && plan.status != PlanStatus::InvalidInput) {
    PickAndPlaceRequest free = request;  // holding the angle found no way: pivot freely
    free.hold_angle = false;
    const double first_verification = plan.verification_time;
    plan = planOnce(planner, scene, free);
    plan.verification_time += first_verification;
  }
  plan.timings = planner.timings();
  plan.planning_time = seconds(start);
  if (!plan.ok()) plan.scene_diff = SceneDiff{};
  return plan;
}

}  // namespace pivotplan
