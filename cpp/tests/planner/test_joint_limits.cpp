// The joint limits' box bounds (joint_limits.hpp) driven step by step: a joint pushed toward its
// upper limit as fast as the bounds allow (qd = ub every step) never changes its velocity by more
// than a dt, braking included, and stops before upper - margin; the stopping speed against its
// closed form; braking_scale lets a step brake harder, but never reverse further.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>

#include "pivotplan/model/kinematics.hpp"
#include "pivotplan/planner/joint_limits.hpp"
#include "planner_test_util.hpp"

using namespace pivotplan;

namespace {

struct Arm {
  RobotModel model = test::robot();
  KinematicsData data{model};
  JointLimitsOptions options;
  int dof = -1;  // the first arm joint with finite limits
  Arm() {
    for (int i = 0; i < model.dof(); ++i)
      if (!model.isBaseDof(i) && std::isfinite(model.joints()[i].upper)) {
        dof = i;
        break;
      }
  }
  StepContext ctx(double dt) const { return {model, data, dt}; }
};

TEST(JointLimits, ATopSpeedRunIntoTheLimitBrakesWithinTheAcceleration) {
  Arm arm;
  ASSERT_GE(arm.dof, 0);
  const JointInfo& j = arm.model.joints()[arm.dof];
  const double dt = 0.05, a = arm.options.max_acceleration;
  Eigen::VectorXd q = test::startQ(arm.model), qd = Eigen::VectorXd::Zero(arm.model.dof());
  q[arm.dof] = j.upper - 1.0;  // one rad of room
  const int n = arm.model.dof();
  Eigen::VectorXd lb(n), ub(n);
  double top = 0.0;
  for (int step = 0; step < 400; ++step) {
    arm.data.q = q;
    jointVelocityBounds(arm.ctx(dt), arm.options, Eigen::VectorXi(), lb, ub, qd);
    ASSERT_LE(lb[arm.dof], ub[arm.dof]);
    const double next = ub[arm.dof];  // as fast toward the limit as allowed
    EXPECT_LE(std::abs(next - qd[arm.dof]), a * dt * (1 + 1e-9)) << "step " << step;
    qd[arm.dof] = next;
    top = std::max(top, next);
    q += qd * dt;
    ASSERT_LE(q[arm.dof], j.upper - arm.options.position_margin + 1e-12) << "step " << step;
  }
  EXPECT_GT(top, 0.5);                                                   // it did get going
  EXPECT_NEAR(q[arm.dof], j.upper - arm.options.position_margin, 1e-3);  // and came to the end
  EXPECT_LT(qd[arm.dof], 1e-3);
}

TEST(JointLimits, TheStoppingSpeedStopsInTheRoomLeft) {
  // From the bound v the joint can still stop within the room r: steps v, v - a dt, ..., whose
  // distance is the closed form v^2 / (2 a) + v dt / 2 when v is a multiple of a dt.
  Arm arm;
  const JointInfo& j = arm.model.joints()[arm.dof];
  const double dt = 0.05, a = arm.options.max_acceleration;
  const int n = arm.model.dof();
  Eigen::VectorXd lb(n), ub(n), q = test::startQ(arm.model);
  arm.options.position_gain = 1e9;  // the damper out of the way: the braking bound alone
  for (int k : {2, 5, 9}) {
    const double v = k * a * dt, room = v * v / (2 * a) + v * dt / 2;
    q[arm.dof] = j.upper - arm.options.position_margin - room;
    arm.data.q = q;
    Eigen::VectorXd qd = Eigen::VectorXd::Zero(n);
    qd[arm.dof] = v;
    jointVelocityBounds(arm.ctx(dt), arm.options, Eigen::VectorXi(), lb, ub, qd);
    EXPECT_NEAR(ub[arm.dof], v, 1e-9) << "k " << k;
  }
}

TEST(JointLimits, ABrakingScaleBrakesHarderButReversesNoFurther) {
  Arm arm;
  const double dt = 0.05, a = arm.options.max_acceleration;
  const int n = arm.model.dof();
  Eigen::VectorXd lb(n), ub(n), qd = Eigen::VectorXd::Zero(n);
  arm.data.q = test::startQ(arm.model);
  qd[arm.dof] = 0.6;  // far from the limit: only the acceleration bound binds (a dt = 0.15)
  jointVelocityBounds(arm.ctx(dt), arm.options, Eigen::VectorXi(), lb, ub, qd);
  EXPECT_NEAR(lb[arm.dof], 0.6 - a * dt, 1e-12);
  EXPECT_NEAR(ub[arm.dof], 0.6 + a * dt, 1e-12);
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& [scale, lo] : {std::pair{2.0, 0.6 - 2 * a * dt}, {4.0, 0.0}, {inf, 0.0}}) {
    jointVelocityBounds(arm.ctx(dt), arm.options, Eigen::VectorXi(), lb, ub, qd, scale);
    EXPECT_NEAR(lb[arm.dof], lo, 1e-12) << "scale " << scale;
    EXPECT_NEAR(ub[arm.dof], 0.6 + a * dt, 1e-12) << "speeding up is never relaxed";
  }
  qd[arm.dof] = 0.1;  // slower than a dt: the normal bound already reverses to -0.05
  jointVelocityBounds(arm.ctx(dt), arm.options, Eigen::VectorXi(), lb, ub, qd, inf);
  EXPECT_NEAR(lb[arm.dof], 0.1 - a * dt, 1e-12);
}

}  // namespace
