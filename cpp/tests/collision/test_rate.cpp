// The planner's collision row: the row CollisionLimit::addRows emits (d(distance)/dt =
// n_W . (v_B - v_A), v the velocities of the witness points), dotted with random joint
// velocities, against central finite differences of the distance when the default robot (with an
// object) moves along them; with locked dofs, against the motion of the free dofs only. Its lower
// bound is the velocity damper of collision_limit.hpp with the margin of the pair's kind.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "pivotplan/collision/collision_world.hpp"
#include "pivotplan/model/default_robot.hpp"
#include "pivotplan/planner/collision_limit.hpp"
#include "pivotplan/planner/qp_builder.hpp"
#include "test_util.hpp"

using namespace pivotplan;
using namespace pivotplan::test;
using Eigen::Vector3d;

namespace {
RobotModel robotWithObject() {
  RobotModel model = DefaultRobot::load(std::string(PIVOTPLAN_DATA_DIR) + "/urdf/donbot.urdf");
  ObjectModel o;
  o.mass = 0.5;
  o.mu = 0.5;
  o.p_OCog = Vector3d(0, 0, -0.06);
  o.shape = Shape::box(0.07, 0.06, 0.16);
  o.X_OS = pose(Vector3d(0, 0, -0.06));
  o.width = 0.07;
  model.attachObject(o);
  return model;
}
}  // namespace

// The robot with an object in a shelf-like scene around the arm's workspace, and the limit.
struct RateRig {
  RobotModel model = robotWithObject();
  KinematicsData data{model};
  CollisionWorld world{model};
  CollisionLimitOptions options{};
  CollisionLimit limit{model, options};
  static constexpr double kH = 5e-4;   // GJK distances carry ~1e-7 m noise (cylinders): FD above
  static constexpr double kDt = 0.05;  // step length [s] of the damper bound
  RateRig() {
    world.addEnvironmentObject("floor", Shape::box(4, 4, 0.02), pose(Vector3d(0, 0, -0.01)));
    world.addEnvironmentObject("board", Shape::box(0.5, 1.0, 0.03), pose(Vector3d(0.9, 0, 0.9)));
    world.addEnvironmentObject("wall", Shape::box(0.03, 1.0, 1.4), pose(Vector3d(1.2, 0, 0.7)));
    world.addEnvironmentObject("post", Shape::cylinder(0.04, 1.2),
                               pose(Vector3d(0.8, 0.45, 0.6), rot(0.3, Vector3d::UnitX())));
  }
};

enum class PairOutcome { Checked, NoRow, Kink };

// Pair k of `pairs` (distances at q): the row CollisionLimit emits for it alone, dotted with qd,
// against central differences of its distance along qd with the `locked` dofs held. Checks the
// locked columns are zero and the damper bound; a kink (the closest features switch within
// +-h: one-sided slopes disagree) is counted, not compared.
PairOutcome checkPair(RateRig& r, const std::vector<DistancePair>& pairs, std::size_t k,
                      const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                      const Eigen::VectorXi& locked) {
  const DistancePair& p = pairs[k];
  const std::string names = r.world.geometryName(p.a) + " vs " + r.world.geometryName(p.b);
  const Eigen::VectorXd qd_free = (locked.array() == 0).cast<double>().matrix().cwiseProduct(qd);
  auto dist = [&](double s) {
    forwardKinematics(r.model, r.data, q + s * qd_free);
    r.world.update(r.data);
    return r.world.pairDistance(p.a, p.b).distance;
  };
  const double h = RateRig::kH;
  const double d0 = dist(0.0), dp = dist(h), dm = dist(-h);
  const double fd = (dp - dm) / (2 * h);
  const double fwd = (dp - d0) / h, bwd = (d0 - dm) / h;
  const double scale = std::max(0.1, std::abs(fd));  // relative, floor 0.1 m/s
  // The planner's row, as CollisionLimit emits it for this pair alone, at q.
  forwardKinematics(r.model, r.data, q);
  std::vector<char> skip(pairs.size(), 1);
  skip[k] = 0;
  QpBuilder builder;
  builder.reset(r.model.dof(), 1);
  const StepContext ctx{r.model, r.data, RateRig::kDt};
  const int added = r.limit.addRows(ctx, pairs, skip, locked, builder);
  if (added == 0) {  // no free dof moves the pair (the base against the floor): no rate
    EXPECT_NEAR(fd, 0.0, 1e-6) << names;
    return PairOutcome::NoRow;
  }
  EXPECT_EQ(added, 1);
  const QpProblem& qp = builder.finish();
  const double rate = qp.A.row(0).dot(qd);
  for (int i = 0; i < r.model.dof(); ++i)
    if (locked[i]) EXPECT_EQ(qp.A(0, i), 0.0) << names << ": locked dof " << i;
  // The damper bound with the nominal margin of the pair's kind (no motion began inside).
  const bool object_env = p.body_b < 0 && p.body_a == r.model.objectBody();
  const double margin = object_env ? r.options.object_margin : r.options.security_margin;
  EXPECT_NEAR(qp.lbA[0], -r.options.damper_gain / RateRig::kDt * (p.distance - margin), 1e-12);
  EXPECT_EQ(qp.ubA[0], std::numeric_limits<double>::infinity());
  if (std::abs(fwd - bwd) > 2e-3 * scale) return PairOutcome::Kink;
  EXPECT_NEAR(rate, fd, 1e-3 * scale)
      << names << " d=" << p.distance << " fwd " << fwd << " bwd " << bwd;
  return PairOutcome::Checked;
}

TEST(DistanceRate, MatchesFiniteDifferencesOnDefaultRobot) {
  RateRig r;
  const int n = r.model.dof();
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd q0(n);
  q0 << 0.1, -0.05, 0.05, 0.0, -1.2, 1.4, -1.8, -1.57, 0.0, 0.3;
  std::vector<DistancePair> pairs;
  int checked = 0, env_pairs = 0, self_pairs = 0, penetrating = 0, kinks = 0, no_row = 0;
  int locked_checked = 0, object_env_pairs = 0;
  for (int trial = 0; trial < 12; ++trial) {
    Eigen::VectorXd q = q0;
    for (int i = 3; i < n; ++i) q[i] += 0.4 * normal(rng);
    Eigen::VectorXd qd(n);
    for (int i = 0; i < n; ++i) qd[i] = normal(rng);
    qd.normalize();
    // Every third trial locks the base (x, y, yaw).
    const bool lock_base = trial % 3 == 2;
    Eigen::VectorXi locked = Eigen::VectorXi::Zero(n);
    if (lock_base) locked.head(3).setOnes();
    forwardKinematics(r.model, r.data, q);
    r.world.update(r.data);
    r.world.computeDistances(0.5, pairs);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const DistancePair& p = pairs[k];
      // Separated pairs: the distance is smooth there. (Penetration depths from contacts are
      // not differentiable estimates; the planner only needs their sign and normal.)
      if (p.distance < 1e-3) {
        ++penetrating;
        continue;
      }
      switch (checkPair(r, pairs, k, q, qd, locked)) {
        case PairOutcome::NoRow: ++no_row; break;
        case PairOutcome::Kink: ++kinks; break;
        case PairOutcome::Checked:
          ++checked;
          (p.body_b < 0 ? env_pairs : self_pairs)++;
          if (lock_base) ++locked_checked;
          if (p.body_b < 0 && p.body_a == r.model.objectBody()) ++object_env_pairs;
          break;
      }
    }
  }
  EXPECT_LT(kinks, checked / 10);  // ~5 % here: face-parallel boxes, GJK noise ~1e-7 m
  EXPECT_GT(env_pairs, 10);
  EXPECT_GT(self_pairs, 10);
  EXPECT_GT(locked_checked, 5);
  EXPECT_GT(object_env_pairs, 0);
  std::cout << "checked " << checked << " pairs (" << env_pairs << " env, " << self_pairs
            << " self, " << locked_checked << " with the base locked, " << object_env_pairs
            << " object-environment), skipped " << penetrating << " touching or penetrating, "
            << kinks << " at kinks, " << no_row << " with no free dof\n";
}

// The braking bound of the rows (collision_limit.hpp): with per-dof acceleration limits a, a
// pair approaches no faster than the speed from which slowing by A dt per step (A = sum |row_i|
// a_i) stops it before its margin; a dof that does not move the pair leaves its bound alone even
// with no limit (inf), and a dof that moves it without a limit lifts the bound.
TEST(DistanceRate, TheBrakingBoundStopsThePairBeforeItsMargin) {
  RateRig r;
  const int n = r.model.dof();
  Eigen::VectorXd q(n);
  q << 0.1, -0.05, 0.05, 0.0, -1.2, 1.4, -1.8, -1.57, 0.0, 0.3;
  forwardKinematics(r.model, r.data, q);
  r.world.update(r.data);
  std::vector<DistancePair> pairs;
  r.world.computeDistances(0.5, pairs);
  const StepContext ctx{r.model, r.data, RateRig::kDt};
  const Eigen::VectorXi locked = Eigen::VectorXi::Zero(n);
  Eigen::VectorXd a(n);
  for (int i = 0; i < n; ++i) a[i] = r.model.isBaseDof(i) ? 1.0 : 3.0;
  // Row k alone, with the given limits (null: none); its lower bound and coefficients.
  auto row = [&](std::size_t k, const Eigen::VectorXd* limits,
                 Eigen::RowVectorXd* coeffs) -> double {
    std::vector<char> skip(pairs.size(), 1);
    skip[k] = 0;
    QpBuilder builder;
    builder.reset(n, 1);
    if (r.limit.addRows(ctx, pairs, skip, locked, builder, nullptr, limits) == 0)
      return std::numeric_limits<double>::quiet_NaN();
    const QpProblem& qp = builder.finish();
    if (coeffs) *coeffs = qp.A.row(0);
    return qp.lbA[0];
  };
  const double inf = std::numeric_limits<double>::infinity();
  int braked = 0, untouched = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const DistancePair& p = pairs[k];
    Eigen::RowVectorXd c;
    const double damper = row(k, nullptr, &c);
    if (std::isnan(damper) || p.distance < 0.05) continue;
    const double lo = row(k, &a, nullptr);
    EXPECT_GE(lo, damper - 1e-12) << "the bound only tightens";
    const double A = c.cwiseAbs().dot(a);
    const double m = r.limit.margin(p);
    if (lo > damper + 1e-9) {  // the braking bound binds: simulate the stop
      ++braked;
      double room = p.distance - m, v = -lo;
      while (v > 0) {
        room -= v * RateRig::kDt;
        v -= A * RateRig::kDt;
      }
      EXPECT_GE(room, -1e-9) << "pair " << k << " overshoots its margin";
      // Left over: what the damper's zone keeps (a dt^2 / (2 gain^2)), plus one step's rounding.
      const double g = r.options.damper_gain, dt2 = RateRig::kDt * RateRig::kDt;
      EXPECT_LT(room, A * dt2 / (2 * g * g) + A * dt2 + 1e-9) << "pair " << k << ": not tight";
    }
    Eigen::VectorXd loose = a;  // no limit on the dofs that do not move the pair
    int moving = -1;
    for (int i = 0; i < n; ++i) {
      if (c[i] == 0.0)
        loose[i] = inf;
      else
        moving = i;
    }
    if (loose.array().isInf().any()) {
      ++untouched;
      EXPECT_EQ(row(k, &loose, nullptr), lo) << "pair " << k;
    }
    loose[moving] = inf;  // one that moves it, unlimited: any approach can still stop
    EXPECT_EQ(row(k, &loose, nullptr), damper) << "pair " << k;
  }
  EXPECT_GT(braked, 3);
  EXPECT_GT(untouched, 3);
}
