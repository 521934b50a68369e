// The velocity-resolved planner: convergence, collision avoidance, the pivot constraint, the
// locked pivot, and failures reported as statuses (with a fake QP solver).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include "pivotplan/model/kinematics.hpp"
#include "pivotplan/planner/motion_planner.hpp"
#include "planner_test_util.hpp"

using namespace pivotplan;

namespace {

// A solver that records the problem and answers with a fixed status (or zero velocity).
class FakeSolver : public QpSolver {
 public:
  explicit FakeSolver(QpStatus status) : status_(status) {}
  std::string name() const override { return "fake"; }
  QpInfo solve(const QpProblem& p, Eigen::VectorXd& x, bool) override {
    last = p;
    ++calls;
    x = Eigen::VectorXd::Zero(p.numVariables());
    QpInfo info;
    info.status = status_;
    return info;
  }
  QpProblem last;
  int calls = 0;

 private:
  QpStatus status_;
};

PlannerOptions fastOptions() {
  PlannerOptions o;
  o.acm_samples = 300;
  return o;
}

double maxVerticality(MotionPlanner& planner, const Trajectory& tr) {
  const RobotModel& m = planner.model();
  KinematicsData d(m);
  double worst = 0.0;
  for (const auto& q : tr.q) {
    forwardKinematics(m, d, q);
    worst = std::max(worst, pivotVerticalityError(m, d));
  }
  return worst;
}

}  // namespace

TEST(MotionPlanner, ReachableGoalConverges) {
  const PlanningScene scene = test::floorOnly();
  MotionPlanner planner(test::robot(), fastOptions());
  const RobotModel& m = planner.model();
  Eigen::VectorXd q = test::startQ(m);
  const Eigen::Vector3d goal(0.9, 0.3, 0.55);
  Motion motion;
  motion.goals.push_back(std::make_shared<PositionTask>(m.tipBody(), goal));
  motion.goals.push_back(std::make_shared<AxisAlignTask>(m.tipBody(), Eigen::Vector3d::UnitZ(),
                                                         Eigen::Vector3d(0, 0, -1)));
  Trajectory tr = test::emptyTrajectory(m);
  double t = 0.0;
  const MotionResult r = planner.plan(scene, motion, q, tr, t);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_GT(r.steps, 5);
  // the final configuration's FK (independently computed) is at the goal within tolerance
  KinematicsData d(m);
  forwardKinematics(m, d, tr.q.back());
  EXPECT_LT((d.X_WB[m.tipBody()].translation() - goal).norm(), 2e-3);
  EXPECT_NEAR(t, tr.t.back(), 1e-12);
  // the samples integrate the velocities: q_{k+1} = q_k + qd_k dt (qd_k holds from t_k on)
  for (int k = 0; k + 1 < tr.size(); ++k)
    ASSERT_LT((tr.q[k + 1] - tr.q[k] - tr.qd[k] * planner.options().dt).norm(), 1e-12);
  // and respect the velocity limits
  const Eigen::VectorXd vmax = m.velocityLimits();
  for (const auto& qd : tr.qd) ASSERT_TRUE((qd.cwiseAbs().array() <= vmax.array() + 1e-6).all());
}

TEST(MotionPlanner, CollisionConstraintKeepsTheGripperOutOfABox) {
  PlanningScene scene = test::floorOnly();
  // top at 0.60, under the tool
  scene.addObstacle(test::box("box", {0.4, 0.4, 0.3}, {0.7, 0.1, 0.45}));
  PlannerOptions opt = fastOptions();
  MotionPlanner planner(test::robot(), opt);
  const RobotModel& m = planner.model();
  Eigen::VectorXd q = test::startQ(m);
  Motion motion;
  // drive the tool straight down into the box
  motion.goals.push_back(
      std::make_shared<PositionTask>(m.tipBody(), Eigen::Vector3d(0.6, 0.1, 0.40)));
  Trajectory tr = test::emptyTrajectory(m);
  double t = 0.0;
  const MotionResult r = planner.plan(scene, motion, q, tr, t);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.status == PlanStatus::Stuck || r.status == PlanStatus::MaxSteps) << r.reason;
  // the planner got close, and never closer than the margin (checked by exact distances)
  double closest = 1e9;
  for (const auto& qs : tr.q) closest = std::min(closest, planner.minimumDistance(scene, qs));
  EXPECT_GT(closest, 0.0);
  EXPECT_GT(closest, planner.options().security_margin - 3e-3);
  KinematicsData d(m);
  forwardKinematics(m, d, test::startQ(m));
  const double z_start = d.X_WB[m.tipBody()].translation().z();
  forwardKinematics(m, d, tr.q.back());
  EXPECT_LT(d.X_WB[m.tipBody()].translation().z(), z_start - 0.05);  // it did move down
  // Without collision avoidance the same motion goes through the box.
  opt.collisions = false;
  MotionPlanner blind(test::robot(), opt);
  Eigen::VectorXd q2 = test::startQ(m);
  Trajectory tr2 = test::emptyTrajectory(m);
  t = 0.0;
  EXPECT_TRUE(blind.plan(scene, motion, q2, tr2, t).ok());
  EXPECT_LT(blind.minimumDistance(scene, tr2.q.back()), 0.0);
}

TEST(MotionPlanner, PivotKeepsTheObjectVerticalWhileTheGripperTurns) {
  RobotModel m = test::robot();
  m.attachObject(test::bottle());
  const PlanningScene scene = test::floorOnly();
  MotionPlanner planner(m, fastOptions());
  Eigen::VectorXd q = test::startQ(planner.model());
  KinematicsData d(planner.model());
  forwardKinematics(planner.model(), d, q);
  const Eigen::Isometry3d X_WT = d.X_WB[planner.model().tipBody()];
  // turn the gripper by 90 degrees about its closing axis (vertical -> horizontal)
  const Eigen::Matrix3d R_goal =
      X_WT.linear() * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).matrix();
  Motion motion;
  motion.goals.push_back(std::make_shared<OrientationTask>(planner.model().tipBody(), R_goal));
  motion.goals.push_back(std::make_shared<PositionTask>(
      planner.model().tipBody(), X_WT.translation() + Eigen::Vector3d(0, 0, 0.1)));
  Trajectory tr = test::emptyTrajectory(planner.model());
  double t = 0.0;
  const MotionResult r = planner.plan(scene, motion, q, tr, t);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_LT(maxVerticality(planner, tr), 0.02);
  EXPECT_NEAR(r.max_verticality_error, maxVerticality(planner, tr), 1e-9);
  // the pivot took up the whole turn, in the opposite sense
  EXPECT_NEAR(tr.q.back()[planner.model().pivotDof()], -M_PI / 2, 0.02);
}

TEST(MotionPlanner, LockedPivotHoldsItsAngle) {
  RobotModel m = test::robot();
  m.attachObject(test::bottle());
  const PlanningScene scene = test::floorOnly();
  MotionPlanner planner(m, fastOptions());
  Eigen::VectorXd q = test::startQ(planner.model());
  q[planner.model().pivotDof()] = 0.25;
  Motion motion;
  motion.lock_pivot = true;
  motion.goals.push_back(
      std::make_shared<PositionTask>(planner.model().tipBody(), Eigen::Vector3d(0.8, -0.2, 0.7)));
  Trajectory tr = test::emptyTrajectory(planner.model());
  double t = 0.0;
  const MotionResult r = planner.plan(scene, motion, q, tr, t);
  ASSERT_TRUE(r.ok()) << r.reason;
  for (const auto& qs : tr.q) ASSERT_DOUBLE_EQ(qs[planner.model().pivotDof()], 0.25);
}

TEST(MotionPlanner, DrivingAtAWallBrakesWithinTheAccelerationLimits) {
  // A goal beyond a wall, approached fast: the collision rows bound the approach speed by what
  // the pair's joints can brake at their acceleration limits (collision_limit.hpp), so no step
  // needs a hard stop and no sample changes a joint's velocity by more than a dt. Before, the
  // damper alone let the base run at the wall until its QP was infeasible.
  PlanningScene scene = test::floorOnly();
  scene.addObstacle(test::box("wall", {0.05, 3.0, 2.0}, {1.6, 0.0, 1.0}));
  PlannerOptions o = fastOptions();
  o.max_steps = 200;
  MotionPlanner planner(test::robot(), o);
  const RobotModel& m = planner.model();
  Motion motion;  // the base at full speed through the wall, the arm held as it is
  Eigen::VectorXd target = test::startQ(m);
  target[0] = 3.0;
  std::vector<int> dofs(m.dof());
  for (int i = 0; i < m.dof(); ++i) dofs[i] = i;
  motion.goals.push_back(std::make_shared<JointTask>(dofs, target, 4.0, 2.0));
  Eigen::VectorXd q = test::startQ(m);
  Trajectory tr = test::emptyTrajectory(m);
  double t = 0.0;
  const MotionResult r = planner.plan(scene, motion, q, tr, t);
  EXPECT_FALSE(r.ok());  // blocked by the wall
  EXPECT_EQ(r.hard_stops, 0) << r.reason;
  EXPECT_GE(r.min_distance, planner.options().security_margin - 1e-3);
  const AccelerationLimit accel{o.limits.max_acceleration, o.limits.max_base_acceleration};
  double top = 0.0;
  for (int k = 1; k + 1 < tr.size(); ++k)
    for (int i = 0; i < m.dof(); ++i) {
      const double v0 = (tr.q[k][i] - tr.q[k - 1][i]) / o.dt,
                   v1 = (tr.q[k + 1][i] - tr.q[k][i]) / o.dt;
      top = std::max(top, std::abs(v1));
      EXPECT_LE(std::abs(v1 - v0), accel.acceleration(m, i) * o.dt * (1 + 1e-6))
          << m.joints()[i].name << " at sample " << k;
    }
  EXPECT_GT(top, 0.4);  // it did drive fast at the wall
}

TEST(MotionPlanner, FailuresComeBackAsStatusesWithReasons) {
  const PlanningScene scene = test::floorOnly();
  MotionPlanner planner(test::robot(), fastOptions());
  const RobotModel& m = planner.model();
  auto fake = std::make_unique<FakeSolver>(QpStatus::Infeasible);
  FakeSolver* f = fake.get();
  planner.setSolver(std::move(fake));
  Motion motion;
  motion.name = "reach";
  motion.goals.push_back(std::make_shared<PositionTask>(m.tipBody(), Eigen::Vector3d(0.9, 0, 0.6)));
  Eigen::VectorXd q = test::startQ(m);
  Trajectory tr = test::emptyTrajectory(m);
  double t = 0.0;
  MotionResult r = planner.plan(scene, motion, q, tr, t);
  EXPECT_EQ(r.status, PlanStatus::Infeasible);
  EXPECT_NE(r.reason.find("reach"), std::string::npos);
  // the step, then again with braking at 2, 4 and 8 times the limits and with any braking
  EXPECT_EQ(f->calls, 5);
  // the problem it was given: H symmetric positive definite, bounds = the velocity limits
  const QpProblem& p = f->last;
  EXPECT_LT((p.H - p.H.transpose()).norm(), 1e-12);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(p.H).eigenvalues().minCoeff(), 0.0);
  const Eigen::VectorXd vmax = m.velocityLimits();
  for (int i = 0; i < m.dof(); ++i) {
    EXPECT_LE(p.ub[i], vmax[i] + 1e-12);
    EXPECT_GE(p.lb[i], -vmax[i] - 1e-12);
  }
  // A solver that returns zero velocity: the planner notices it is stuck.
  planner.setSolver(std::make_unique<FakeSolver>(QpStatus::Solved));
  q = test::startQ(m);
  tr = test::emptyTrajectory(m);
  r = planner.plan(scene, motion, q, tr, t);
  EXPECT_EQ(r.status, PlanStatus::Stuck);
  EXPECT_EQ(r.steps + 1, planner.options().stuck_steps);
  // Bad start configurations.
  Eigen::VectorXd bad = test::startQ(m);
  bad[2] = std::nan("");
  EXPECT_EQ(planner.plan(scene, motion, bad, tr, t).status, PlanStatus::InvalidInput);
  Eigen::VectorXd short_q = Eigen::VectorXd::Zero(3);
  EXPECT_EQ(planner.plan(scene, motion, short_q, tr, t).status, PlanStatus::InvalidInput);
}

TEST(MotionPlanner, UnreachableGoalFailsWithoutThrowing) {
  PlannerOptions opt = fastOptions();
  opt.max_steps = 200;
  RobotModel m = test::robot();
  const PlanningScene scene = test::floorOnly();
  MotionPlanner planner(m, opt);
  // a joint goal beyond the elbow's limit: the limit holds, the goal is never reached
  Motion motion;
  motion.goals.push_back(std::make_shared<JointTask>(std::vector<int>{m.jointIndex("elbow_joint")},
                                                     Eigen::VectorXd::Constant(1, 3.5)));
  Eigen::VectorXd q = test::startQ(m);
  Trajectory tr = test::emptyTrajectory(m);
  double t = 0.0;
  const MotionResult r = planner.plan(scene, motion, q, tr, t);
  EXPECT_FALSE(r.ok());
  for (const auto& qs : tr.q) ASSERT_LE(qs[m.jointIndex("elbow_joint")], M_PI);
}

// The verification pass interpolates: two samples both clear of a thin wall, with the gripper
// passing through it in between, are rejected; the same jump far from the wall is accepted.
TEST(MotionPlanner, VerificationCatchesAContactBetweenSamples) {
  PlanningScene scene = test::floorOnly();
  // across the tool's path
  scene.addObstacle(test::box("wall", {0.01, 1.0, 0.4}, {0.75, 0.1, 0.85}));
  MotionPlanner planner(test::robot(), fastOptions());
  const RobotModel& m = planner.model();
  Eigen::VectorXd q0 = test::startQ(m), q1 = q0;       // the tool at x = 0.60
  q1[0] += 0.30;                                       // base 0.3 m forward: the tool at x = 0.90
  ASSERT_GT(planner.minimumDistance(scene, q0), 0.0);  // both ends are clear
  ASSERT_GT(planner.minimumDistance(scene, q1), 0.0);
  Motion motion;
  motion.name = "jump";
  double dmin = 0.0;
  std::string why;
  EXPECT_FALSE(planner.verify(scene, motion, {q0, q1}, 0.005, &dmin, &why));
  EXPECT_NE(why.find("wall"), std::string::npos) << why;
  EXPECT_NE(why.find("jump"), std::string::npos) << why;
  // Ignoring the wall lets the robot touch it, not pass through it.
  motion.ignore = {"wall"};
  EXPECT_FALSE(planner.verify(scene, motion, {q0, q1}, 0.005, &dmin, &why));
  motion.ignore.clear();
  // The same jump away from the wall is fine.
  Eigen::VectorXd q2 = q0, q3 = q1;
  q2[1] = q3[1] = 2.0;  // 2 m to the side of the wall
  EXPECT_TRUE(planner.verify(scene, motion, {q2, q3}, 0.005, &dmin, &why)) << why;
  EXPECT_GT(dmin, 0.0);
}

// The pairs near a segment's start that its motion could close are checked alone between the
// samples: with an influence distance larger than the jump, the wall is such a pair, and the
// gripper passing through it is still caught.
TEST(MotionPlanner, VerificationChecksTheOpenPairsBetweenSamples) {
  PlanningScene scene = test::floorOnly();
  scene.addObstacle(test::box("wall", {0.01, 1.0, 0.4}, {0.75, 0.1, 0.85}));
  PlannerOptions opt = fastOptions();
  opt.influence_distance = 1.0;  // every body moves less than half of it: no full check
  MotionPlanner planner(test::robot(), opt);
  Eigen::VectorXd q0 = test::startQ(planner.model()), q1 = q0;
  q1[0] += 0.30;
  ASSERT_GT(planner.minimumDistance(scene, q0), 0.0);
  ASSERT_GT(planner.minimumDistance(scene, q1), 0.0);
  Motion motion;
  double dmin = 0.0;
  std::string why;
  EXPECT_FALSE(planner.verify(scene, motion, {q0, q1}, 0.005, &dmin, &why));
  EXPECT_NE(why.find("wall"), std::string::npos) << why;
}

// Against a dense reference: random segments of the arm whose ends are clear. Segments through
// a random configuration in penetration (self pairs included: the wrist folded into the arm),
// extended both ways until clear, must be rejected; random short ones that verify accepts
// penetrate nowhere deeper than the verification step at the reference's points.
TEST(MotionPlanner, VerificationAgreesWithADenseCheckOnRandomSegments) {
  PlannerOptions opt = fastOptions();
  opt.influence_distance = 3.0;  // every pair is near and no body moves half of it: only the
                                 // open pairs are checked between the samples
  MotionPlanner planner(test::robot(), opt);
  const PlanningScene scene = test::floorOnly();
  const RobotModel& m = planner.model();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto clear = [&](const Eigen::VectorXd& q) { return planner.minimumDistance(scene, q) > 0.0; };
  auto dense = [&](const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) {
    double worst = 1e9;
    for (int s = 1; s < 200; ++s)
      worst = std::min(worst, planner.minimumDistance(scene, q0 + (s / 200.0) * (q1 - q0)));
    return worst;
  };
  auto verified = [&](const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) {
    Motion motion;
    double dmin = 0.0;
    std::string why;
    return planner.verify(scene, motion, {q0, q1}, 0.005, &dmin, &why);
  };
  int through = 0, accepted = 0;
  for (int trial = 0; trial < 3000 && (through < 10 || accepted < 10); ++trial) {
    Eigen::VectorXd q = test::startQ(m), d = Eigen::VectorXd::Zero(m.dof());
    for (int i = 3; i < m.dof(); ++i) {
      q[i] += 2.5 * u(rng);
      d[i] = 0.03 * u(rng);
    }
    if (through < 10 && planner.minimumDistance(scene, q) < -0.01) {  // through a penetration
      Eigen::VectorXd q0 = q, q1 = q;
      for (int k = 0; k < 30 && !clear(q0); ++k) q0 -= d;
      for (int k = 0; k < 30 && !clear(q1); ++k) q1 += d;
      if (!clear(q0) || !clear(q1)) continue;
      EXPECT_LT(dense(q0, q1), -0.01);
      EXPECT_FALSE(verified(q0, q1)) << "trial " << trial;
      ++through;
    } else if (accepted < 10 && clear(q) && clear(q + 5.0 * d)) {
      if (!verified(q, q + 5.0 * d)) continue;
      EXPECT_GT(dense(q, q + 5.0 * d), -0.005) << "trial " << trial;
      ++accepted;
    }
  }
  EXPECT_GE(through, 10);  // both verdicts are exercised
  EXPECT_GE(accepted, 10);
}

// The verification pass reuses the planning steps' distances at the samples: the verdict and
// the smallest distance are the same as when it recomputes every one of them.
TEST(MotionPlanner, VerificationWithThePlanningDistancesEqualsRecomputing) {
  PlanningScene scene = test::floorOnly();
  scene.addObstacle(test::box("box", {0.4, 0.4, 0.3}, {0.75, -0.35, 0.45}));
  MotionPlanner planner(test::robot(), fastOptions());
  const RobotModel& m = planner.model();
  Eigen::VectorXd q = test::startQ(m);
  Motion motion;
  motion.goals.push_back(
      std::make_shared<PositionTask>(m.tipBody(), Eigen::Vector3d(0.8, -0.3, 0.75)));
  Trajectory tr = test::emptyTrajectory(m);
  double t = 0.0;
  const MotionResult r = planner.plan(scene, motion, q, tr, t);
  ASSERT_TRUE(r.ok()) << r.reason;
  ASSERT_EQ(r.step_pairs.size() + 1, tr.q.size());  // every sample but the last
  bool near_box = false;
  for (const auto& pairs : r.step_pairs)
    for (const auto& p : pairs) near_box = near_box || p.body_b < 0;
  EXPECT_TRUE(near_box);  // the reused data is not trivially empty
  double d_reuse = 0, d_fresh = 0;
  std::string why_reuse, why_fresh;
  planner.workspace().syncObstacles(scene.obstacles());
  const bool a =
      planner.verify(planner.workspace(), motion, tr.q, 0.005, &d_reuse, &why_reuse, &r.step_pairs);
  const bool b = planner.verify(scene, motion, tr.q, 0.005, &d_fresh, &why_fresh);
  EXPECT_EQ(a, b);
  EXPECT_TRUE(a) << why_reuse;
  EXPECT_DOUBLE_EQ(d_reuse, d_fresh);
}

// A start in penetration is refused with the pair and the depth; a start inside the margin but
// not in contact plans, and the pair does not get closer than where it started.
TEST(MotionPlanner, StartInPenetrationNamesThePairAndTheDepth) {
  const RobotModel m = test::robot();
  const Eigen::VectorXd q = test::startQ(m);
  KinematicsData d(m);
  forwardKinematics(m, d, q);
  const Eigen::Vector3d p_tool = d.X_WB[m.tipBody()].translation();
  MotionPlanner planner(m, fastOptions());
  Motion motion;
  motion.name = "reach";
  motion.goals.push_back(
      std::make_shared<PositionTask>(m.tipBody(), p_tool + Eigen::Vector3d(0.1, 0, 0.1)));
  // a box whose top face is 20 mm above the tool frame: the fingers are inside it
  PlanningScene inside = test::floorOnly();
  inside.addObstacle(test::box("block", {0.3, 0.3, 0.2}, p_tool + Eigen::Vector3d(0, 0, -0.08)));
  Eigen::VectorXd q1 = q;
  Trajectory tr = test::emptyTrajectory(m);
  double t = 0.0;
  const MotionResult r = planner.plan(inside, motion, q1, tr, t);
  EXPECT_EQ(r.status, PlanStatus::InvalidInput);
  EXPECT_NE(r.reason.find("block"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("penetrate by"), std::string::npos) << r.reason;
  // a slab 10 mm below the robot's lowest point near the tool (inside the 15 mm margin)
  auto slabDistance = [&](const PlanningScene& sc, const KinematicsData& kd) {
    CollisionWorld w(m);  // an own world: robot vs slab
    const Obstacle& o = sc.obstacle("slab");
    const int e = w.addEnvironmentObject(o.name, o.shape, o.X_WS);
    w.update(kd);
    double best = 1e9;
    for (int g = 0; g < w.numRobotGeometries(); ++g)
      best = std::min(best, w.pairDistance(g, e).distance);
    return best;
  };
  PlanningScene near;
  near.addObstacle(test::box("slab", {0.3, 0.3, 0.02}, p_tool + Eigen::Vector3d(0, 0, -0.5)));
  for (int it = 0; it < 20 && std::abs(slabDistance(near, d) - 0.010) > 1e-5; ++it)
    near.moveObstacle("slab",  // raise it by the gap to the closest geometry, less 10 mm
                      Eigen::Isometry3d(Eigen::Translation3d(0, 0, slabDistance(near, d) - 0.010)) *
                          near.obstacle("slab").X_WS);
  ASSERT_NEAR(slabDistance(near, d), 0.010, 1e-4);
  Eigen::VectorXd q2 = q;
  Trajectory tr2 = test::emptyTrajectory(m);
  t = 0.0;
  const MotionResult r2 = planner.plan(near, motion, q2, tr2, t);
  EXPECT_TRUE(r2.ok()) << r2.reason;
  double closest = 1e9;
  KinematicsData d2(m);
  for (const auto& qs : tr2.q) {
    forwardKinematics(m, d2, qs);
    closest = std::min(closest, slabDistance(near, d2));
  }
  EXPECT_GT(closest, 0.010 - 1.5e-3);  // never closer than where it started (1 mm slack)
}
