// Grasp simulator: a frictionless-torsion pendulum against its closed-form period and energy,
// the friction resolution against a brute-force minimisation, slipping avoidance through
// scripted motions, pivoting through 90 degrees, bad input.
#include <gtest/gtest.h>

#include "../common/expect_input_error.hpp"

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include "pivotplan/common/error.hpp"
#include "pivotplan/sim/grasp_sim.hpp"

using namespace pivotplan;

namespace {
constexpr double kPi = 3.14159265358979323846;

Eigen::Isometry3d topGrasp() {  // z_T pointing down: a hanging object has its CoG at +z_O
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.5, 0.0, 1.0);
  return X;
}
// Minimum-jerk motion: rotation by `angle` about the tool axis `axis_T` or translation by
// `dist` along it, between t_pre and t_pre + T; analytic accelerations.
ToolMotion scripted(const Eigen::Vector3d& axis_T, double angle, double dist, double T,
                    double t_pre, double t_post) {
  std::vector<ToolMotionSample> s;
  const Eigen::Isometry3d X0 = topGrasp();
  const Eigen::Vector3d axW = X0.linear() * axis_T;
  const int n = 600;
  const double tend = t_pre + T + t_post;
  for (int i = 0; i < n; ++i) {
    const double t = tend * i / (n - 1);
    const double u = std::clamp((t - t_pre) / T, 0.0, 1.0);
    const double p = 10 * std::pow(u, 3) - 15 * std::pow(u, 4) + 6 * std::pow(u, 5);
    const double in = u > 0 && u < 1;
    const double dp = in * (30 * u * u - 60 * u * u * u + 30 * std::pow(u, 4)) / T;
    const double ddp = in * (60 * u - 180 * u * u + 120 * u * u * u) / (T * T);
    ToolMotionSample m;
    m.t = t;
    m.X_WT = X0;
    m.X_WT.linear() = Eigen::AngleAxisd(angle * p, axW).toRotationMatrix() * X0.linear();
    m.X_WT.translation() = X0.translation() + axW * dist * p;
    m.w_WT = axW * angle * dp;
    m.dw_WT = axW * angle * ddp;
    m.a_WT = axW * dist * ddp;
    s.push_back(m);
  }
  return ToolMotion(s);
}
SlipControllerParams ctrlParams(double mu, const ObjectModel& o) {
  SlipControllerParams p;
  p.mu = mu;
  p.observer.cog = Eigen::Vector2d(o.p_OCog[1], o.p_OCog[2]);
  p.observer.inertia = o.inertia + o.mass * o.p_OCog.tail<2>().squaredNorm();
  return p;
}
}  // namespace

TEST(GraspSim, FreePendulumPeriodAndEnergyWhenFrictionTorqueIsZero) {
  GraspSimParams sp;
  sp.mu = 1.0;
  sp.pad.delta = 1e-9;         // no torsional friction
  sp.pad_shear_modulus = 0.0;  // rigid pads: the closed form of the rigid pendulum
  sp.viscous_torsion = 0.0;
  sp.viscous_translation = 0.0;
  sp.dt = 2.5e-4;
  ObjectModel o = ObjectModel::stockBox();
  o.mass = 0.4;
  o.p_OCog = Eigen::Vector3d(0, 0, 0.06);
  o.inertia = 6e-4;
  TactileSensorParams sens;
  sens.force_noise = sens.torque_noise = 0.0;
  GraspSim sim(sp, o, GripperModelParams{}, sens);
  SlipControllerParams cp = ctrlParams(1.0, o);
  SlipController ctrl(cp);
  const double th0 = 0.2;
  const GraspSimLog L = sim.run(ctrl, ToolMotion::stationary(topGrasp()),
                                {{0.0, GraspCommand::Grasp, 20.0, -1}}, 4.0, {th0, 20.0, 0.0});
  ASSERT_FALSE(L.dropped);
  // period from upward zero crossings of theta (linear interpolation)
  std::vector<double> cross;
  for (size_t i = 1; i < L.t.size(); ++i)
    if (L.theta[i - 1] < 0 && L.theta[i] >= 0)
      cross.push_back(L.t[i - 1] +
                      (L.t[i] - L.t[i - 1]) * (-L.theta[i - 1]) / (L.theta[i] - L.theta[i - 1]));
  ASSERT_GE(cross.size(), 4u);
  const double T = (cross.back() - cross.front()) / (cross.size() - 1);
  const double l = 0.06, J = o.inertia + o.mass * l * l;
  const double T0 =
      2 * kPi * std::sqrt(J / (o.mass * 9.81 * l)) * (1 + th0 * th0 / 16);  // finite amplitude
  EXPECT_NEAR(T, T0, 0.005 * T0);
  // energy: the amplitude stays (semi-implicit Euler is symplectic)
  double amp_late = 0;
  for (size_t i = L.t.size() * 3 / 4; i < L.t.size(); ++i)
    amp_late = std::max(amp_late, std::fabs(L.theta[i]));
  EXPECT_NEAR(amp_late, th0, 0.02 * th0);
  // the grasp point did not move
  EXPECT_LT(L.slip.back(), 1e-6);
}

TEST(GraspSim, FrictionResolutionIsTheClosestWrenchOfTheSet) {
  GraspSimParams sp;
  sp.mu = 0.8;
  ObjectModel o = ObjectModel::stockBox();
  GraspSim sim(sp, o, GripperModelParams{}, TactileSensorParams{});
  const LimitSurface ls(sp.pad.k);
  const double fn = 5.0;
  const double Rf = 2 * sp.mu * fn, Rt = 2 * ls.maxTorque(fn, sp.mu, sp.pad.delta, sp.pad.gamma);
  Eigen::Matrix3d M;
  M << 0.5, 0, -0.02, 0, 0.5, 0.01, -0.02, 0.01, 0.003;
  const Eigen::Matrix3d A = M.inverse();
  // inside: returned unchanged (stick)
  const Eigen::Vector3d in(0.3 * Rf, 0.1 * Rf, 0.2 * Rt);
  EXPECT_TRUE(sim.resolveFriction(in, A, fn, sp.mu).isApprox(in));
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Vector3d ls_(2 * Rf * U(rng), 2 * Rf * U(rng), 2 * Rt * U(rng));
    const Eigen::Vector3d got = sim.resolveFriction(ls_, A, fn, sp.mu);
    auto E = [&](const Eigen::Vector3d& l) { return (l - ls_).dot(A * (l - ls_)); };
    // brute force over the boundary: force direction phi, COR parameter u, torque sign
    double best = 1e300;
    for (int i = 0; i < 720; ++i)
      for (int j = 0; j <= 400; ++j)
        for (int sgn : {-1, 1}) {
          const double phi = 2 * kPi * i / 720, u = j / 400.0;
          const LsPoint p = ls.at(u >= 1 ? INFINITY : std::tan(0.5 * kPi * u));
          const Eigen::Vector3d l(Rf * p.ft * std::cos(phi), Rf * p.ft * std::sin(phi),
                                  sgn * Rt * p.tau);
          best = std::min(best, E(l));
        }
    if (E(ls_) > 0 && !ls.contains(std::hypot(ls_[0], ls_[1]) / Rf, ls_[2] / Rt)) {
      EXPECT_LE(E(got), best * (1 + 1e-3) + 1e-12) << trial;
      EXPECT_GE(E(got), best * (1 - 2e-2)) << trial;  // the grid is a close upper bound
    }
  }
}

TEST(GraspSim, SlipAvoidanceHoldsTheObjectThroughFastMotions) {
  GraspSimParams sp;
  sp.mu = 0.72;
  ObjectModel o = ObjectModel::stockBox();  // object D-like
  o.mass = 0.42;
  o.p_OCog = Eigen::Vector3d(0, 0, 0.03);
  o.inertia = 6e-4;
  o.width = 0.074;
  GraspSim sim(sp, o, GripperModelParams{}, TactileSensorParams{});
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                  Eigen::Vector3d::UnitZ()};
  for (int a = 0; a < 3; ++a)
    for (bool rotate : {false, true}) {
      if (rotate && a == 0) continue;  // rotation about the pivot axis is the pivoting case
      SlipController ctrl(ctrlParams(0.72, o));
      const ToolMotion mo =
          scripted(axes[a], rotate ? 0.8 : 0.0, rotate ? 0.0 : 0.25, 1.0, 0.6, 0.6);
      const GraspSimLog L =
          sim.run(ctrl, mo,
                  {{0.0, GraspCommand::Grasp, 4.0, -1}, {0.4, GraspCommand::SlipAvoidance, 0, -1}},
                  2.2, {0.0, 4.0, 0.0});
      EXPECT_FALSE(L.dropped) << a << rotate;
      double worst = 0;
      for (double th : L.theta) worst = std::max(worst, std::fabs(th));
      EXPECT_LT(worst, 0.05) << "axis " << a << (rotate ? " rotation" : " translation");
    }
}

TEST(GraspSim, PivotingKeepsTheObjectVerticalWhileTheGripperTurns90Degrees) {
  // A long object (CoG 0.3 m below the grasp point, pads at the low end of the identified
  // delta / gamma): the friction-limited equilibrium deviation,
  // sin(d) = 2 tau_max(fn) tau_n(ft_n) / (m g l), is 0 at the pivoting force (each pad
  // fn = m g / (2 mu), ft_n = 1), and below 0.05 rad even at 1.1 times it.
  GraspSimParams sp;
  sp.mu = 0.9;
  sp.pad = {0.0044, 0.26, 4.0};
  ObjectModel o = ObjectModel::stockBox();
  o.mass = 0.3;
  o.p_OCog = Eigen::Vector3d(0, 0, 0.3);
  o.inertia = 0.3 * 0.6 * 0.6 / 12;
  GraspSim sim(sp, o, GripperModelParams{}, TactileSensorParams{});
  SlipControllerParams cp = ctrlParams(0.9, o);
  cp.pads = {sp.pad, sp.pad};
  SlipController ctrl(cp);
  const LimitSurface& ls = ctrl.limitSurface(0);
  const double W = o.mass * 9.81, fn = 1.1 * 0.5 * W / 0.9;
  const double dev = std::asin(2 * ls.maxTorque(fn, 0.9, sp.pad.delta, sp.pad.gamma) *
                               ls.torqueAt(0.5 * W / (0.9 * fn)) / (W * 0.3));
  ASSERT_LT(dev, 0.05);
  const ToolMotion mo = scripted(Eigen::Vector3d::UnitX(), kPi / 2, 0.0, 3.0, 1.0, 1.0);
  const GraspSimLog L = sim.run(ctrl, mo,
                                {{0.0, GraspCommand::Grasp, 5.0, -1},
                                 {0.5, GraspCommand::SlipAvoidance, 0, -1},
                                 {0.9, GraspCommand::Pivot, 0, -1},
                                 {4.2, GraspCommand::SlipAvoidance, 0, -1}},
                                5.0, {0.0, 5.0, 0.0});
  ASSERT_FALSE(L.dropped);
  double worst = 0;
  for (size_t i = 0; i < L.t.size(); ++i) worst = std::max(worst, std::fabs(L.theta_vertical[i]));
  EXPECT_LT(worst, 0.05) << "closed-form equilibrium deviation " << dev;
  EXPECT_NEAR(L.tool_angle.back(), kPi / 2, 1e-6);
  EXPECT_NEAR(L.theta.back(), -kPi / 2, 0.05);  // the fingers turned, the object did not
}

TEST(GraspSim, BadInputIsNamed) {
  auto expectNamed = [](GraspSimParams sp, ObjectModel o, const std::string& name) {
    pivotplan::test::expectInputError(
        [&] { GraspSim s(sp, o, GripperModelParams{}, TactileSensorParams{}); }, name);
  };
  ObjectModel o = ObjectModel::stockBox();
  GraspSimParams sp;
  o.mass = -1;
  expectNamed(sp, o, "mass");
  o = ObjectModel::stockBox();
  o.inertia = -1;
  expectNamed(sp, o, "inertia");
  o = ObjectModel::stockBox();
  sp.mu = 0;
  expectNamed(sp, o, "mu");
  sp = GraspSimParams{};
  sp.pad.gamma = 1.5;
  expectNamed(sp, o, "pad.gamma");
  sp = GraspSimParams{};
  sp.pad.delta = -0.001;
  expectNamed(sp, o, "pad.delta");
  GripperModelParams g;
  g.stiffness = 0;
  EXPECT_THROW(GraspSim(GraspSimParams{}, ObjectModel::stockBox(), g, TactileSensorParams{}),
               InputError);
}

namespace {
TactileSensorParams quietSensor() {
  TactileSensorParams s;
  s.force_noise = s.torque_noise = 0.0;
  return s;
}
}  // namespace

TEST(GraspSim, HangingObjectSettlesAtWeightOverMuTimesGainUnderTheSumConvention) {
  GraspSimParams sp;
  sp.mu = 0.6;
  ObjectModel o = ObjectModel::stockBox();
  o.mass = 0.5;
  GraspSim sim(sp, o, GripperModelParams{}, quietSensor());
  SlipControllerParams cp = ctrlParams(0.6, o);
  SlipController ctrl(cp);
  const GraspSimLog L =
      sim.run(ctrl, ToolMotion::stationary(topGrasp()),
              {{0.0, GraspCommand::Grasp, 10.0, -1}, {0.5, GraspCommand::SlipAvoidance, 0, -1}},
              2.0, {0.0, 10.0, 0.0});
  ASSERT_FALSE(L.dropped);
  const double W = o.mass * 9.81;
  // grasp force (sum over the pads) = 1.1 m g / mu; each pad carries half
  EXPECT_NEAR(L.fn.back(), 1.1 * W / 0.6, 0.01 * W);
  EXPECT_NEAR(sim.padNormalForce(), 0.5 * sim.normalForce(), 1e-12);
  EXPECT_NEAR(L.fn_measured.back(), L.fn.back(), 1e-6);  // 2 min(|fx0|, |fx1|), no noise
  // each pad's sensor sees half the weight pulling it along +z_T (down)
  EXPECT_NEAR(L.wrench0.back()[2], 0.5 * W, 1e-6);
  EXPECT_NEAR(L.wrench1.back()[2], 0.5 * W, 1e-6);
  EXPECT_NEAR(std::fabs(L.wrench0.back()[0]), 0.5 * L.fn.back(), 1e-9);
  EXPECT_LT(L.slip.back(), 1e-4);
}

TEST(GraspSim, ViscousTorsionIsSeenByThePadSensors) {
  // No torsional friction (delta ~ 0): the pendulum swings against the pads' viscosity only.
  // Each pad's sensor measures its own viscous moment, b omega (the object turns by omega
  // relative to the pads), and the swing decays with the damping ratio of 2 b / J.
  GraspSimParams sp;
  sp.mu = 1.0;
  sp.pad.delta = 1e-9;
  sp.pad_shear_modulus = 0.0;  // rigid pads (a vanishing patch has no stiffness)
  sp.viscous_torsion = 0.004;
  sp.dt = 2.5e-4;
  ObjectModel o = ObjectModel::stockBox();
  o.mass = 0.4;
  o.p_OCog = Eigen::Vector3d(0, 0, 0.06);
  o.inertia = 6e-4;
  GraspSim sim(sp, o, GripperModelParams{}, quietSensor());
  SlipController ctrl(ctrlParams(1.0, o));
  const GraspSimLog L = sim.run(ctrl, ToolMotion::stationary(topGrasp()),
                                {{0.0, GraspCommand::Grasp, 20.0, -1}}, 3.0, {0.3, 20.0, 0.0});
  ASSERT_FALSE(L.dropped);
  double worst = 0, peak = 0;
  for (size_t i = 10; i < L.t.size(); ++i) {
    // the sensed moment lags the state by the last step: compare with that step's omega
    const double expect = sp.viscous_torsion * L.omega[i];
    worst = std::max(worst, std::fabs(L.wrench0[i][3] - expect));
    worst = std::max(worst, std::fabs(L.wrench1[i][3] - expect));
    peak = std::max(peak, std::fabs(expect));
  }
  EXPECT_GT(peak, 1e-3);
  EXPECT_LT(worst, 0.02 * peak);
  // amplitude decay: exp(-zeta w0 t) with zeta w0 = 2 b / (2 J) (both pads)
  const double J = o.inertia + o.mass * 0.06 * 0.06;
  double amp_late = 0;
  for (size_t i = 0; i < L.t.size(); ++i)
    if (L.t[i] > 2.5) amp_late = std::max(amp_late, std::fabs(L.theta[i]));
  EXPECT_NEAR(amp_late, 0.3 * std::exp(-sp.viscous_torsion / J * 2.7), 0.02);
}

TEST(GraspSim, StictionBreakawayAtStaticLimitThenKineticFriction) {
  // Held at a fixed grasp force F, the tool accelerates upward (along -z_T) ever harder: the
  // object's load m (g + a) breaks static friction when it reaches mu_s F (both pads, each
  // F / 2), and the pads then measure the kinetic friction mu F plus the viscous term.
  GraspSimParams sp;
  sp.mu = 0.5;
  sp.static_ratio = 1.3;
  sp.viscous_torsion = 0.0;
  sp.pad_shear_modulus = 0.0;  // rigid pads: no elastic pre-slip shear before the breakaway
  ObjectModel o = ObjectModel::stockBox();
  o.mass = 0.4;
  o.p_OCog = Eigen::Vector3d(0, 0, 0.0);    // no torque from the load
  o.shape = Shape::box(0.06, 0.06, 0.325);  // face z in [-0.025, 0.3] m: it slides far
  o.X_OS.translation().z() = 0.1375;
  GraspSim sim(sp, o, GripperModelParams{}, quietSensor());
  const double F = 12.0, jerk = 8.0;  // a(t) = jerk (t - 1) [m/s^2] from t = 1 s
  std::vector<ToolMotionSample> s;
  for (int i = 0; i <= 300; ++i) {
    ToolMotionSample m;
    m.t = 0.01 * i;
    m.X_WT = topGrasp();
    m.a_WT = Eigen::Vector3d(0, 0, jerk * std::max(0.0, m.t - 1.0));  // world up = -z_T
    s.push_back(m);
  }
  SlipController ctrl(ctrlParams(0.5, o));
  const GraspSimLog L =
      sim.run(ctrl, ToolMotion(s), {{0.0, GraspCommand::Grasp, F, -1}}, 3.0, {0.0, F, 0.0});
  size_t k = 0;
  while (k < L.t.size() && L.slip[k] < 1e-5) ++k;
  ASSERT_LT(k, L.t.size());
  const double t_break = 1.0 + (sp.static_ratio * sp.mu * F / o.mass - 9.81) / jerk;
  EXPECT_NEAR(L.t[k], t_break, 0.02);
  // sliding: the measured tangential force is mu F / 2 per pad plus b v
  for (size_t i = k + 20; i < std::min(k + 60, L.t.size()); ++i) {
    const double v = (L.slip[i] - L.slip[i - 1]) / (L.t[i] - L.t[i - 1]);
    EXPECT_NEAR(std::fabs(L.wrench0[i][2]), 0.5 * sp.mu * L.fn[i] + sp.viscous_translation * v,
                0.02)
        << i;
  }
}

TEST(GraspSim, ObjectLeavesWhenThePatchPassesTheFaceEdge) {
  // Too weak a grasp: the object slides down and leaves once the pad centre is a patch radius
  // beyond the face's top edge (0.025 m above the grasp point), not at a fixed distance.
  GraspSimParams sp;
  sp.mu = 0.5;
  ObjectModel o = ObjectModel::stockBox();
  o.mass = 0.5;
  GraspSim sim(sp, o, GripperModelParams{}, quietSensor());
  SlipController ctrl(ctrlParams(0.5, o));
  const GraspSimLog L = sim.run(ctrl, ToolMotion::stationary(topGrasp()),
                                {{0.0, GraspCommand::Grasp, 6.0, -1}}, 3.0, {0.0, 6.0, 0.0});
  ASSERT_TRUE(L.dropped);
  const double rho = sp.pad.delta * std::pow(3.0, sp.pad.gamma);  // pad force 3 N
  size_t k = 0;
  while (L.t[k] < L.drop_time) ++k;
  EXPECT_NEAR(L.slip[k - 1], 0.025 + rho, 0.002);
  // a slide along the face that stays on it is no drop; past its side edge it is
  EXPECT_FALSE(sim.outsideFace(Eigen::Vector2d(0.0, 0.02), 0.0, 0.0));
  EXPECT_TRUE(sim.outsideFace(Eigen::Vector2d(0.0, 0.026), 0.0, 0.0));
  EXPECT_TRUE(sim.outsideFace(Eigen::Vector2d(0.035, 0.0), 0.0, 0.004));
  EXPECT_FALSE(sim.outsideFace(Eigen::Vector2d(0.033, 0.0), 0.0, 0.004));
  // rotated by pi/2 the face's z_O extent [-0.025, 0.125] lies along -y_T: the pad centre, at
  // -s from the grasp point, stays on it for -s_y in [-0.125, 0.025]
  EXPECT_FALSE(sim.outsideFace(Eigen::Vector2d(0.1, 0.0), kPi / 2, 0.0));
  EXPECT_TRUE(sim.outsideFace(Eigen::Vector2d(-0.03, 0.0), kPi / 2, 0.0));
  EXPECT_TRUE(sim.outsideFace(Eigen::Vector2d(0.13, 0.0), kPi / 2, 0.0));
}

TEST(GraspSim, ElasticPadsRingAtTheLinearModesOfPadStiffnessAndGravity) {
  // Stuck on elastic pads (no viscous terms), an object set ringing by a short turn of the
  // fingers oscillates at the lowest mode of the linearised system: mass matrix M of
  // (s_y, theta) about the grasp point, stiffness diag(k_t, k_r + m g l) with the pads'
  // Mindlin / Lubkin stiffness k_t = 2 * 16 G a / 3, k_r = 2 * 16 G a^3 / 3 (padStiffness()
  // checked against that closed form too).
  GraspSimParams sp;
  sp.mu = 1.0;
  sp.viscous_torsion = sp.viscous_translation = 0.0;
  sp.dt = 2.5e-4;
  ObjectModel o = ObjectModel::stockBox();
  o.mass = 0.5;
  o.p_OCog = Eigen::Vector3d(0, 0, 0.05);
  o.inertia = 5e-4;
  GraspSim sim(sp, o, GripperModelParams{}, quietSensor());
  SlipController ctrl(ctrlParams(1.0, o));
  const double F = 20.0;
  const GraspSimLog L = sim.run(ctrl, scripted(Eigen::Vector3d::UnitX(), 0.02, 0.0, 0.1, 0.2, 3.0),
                                {{0.0, GraspCommand::Grasp, F, -1}}, 3.3, {0.0, F, 0.0});
  ASSERT_FALSE(L.dropped);
  const double a = sp.pad.delta * std::pow(0.5 * F, sp.pad.gamma), G = sp.pad_shear_modulus;
  const double kt = 2 * 16 * G * a / 3, kr = 2 * 16 * G * a * a * a / 3;
  EXPECT_NEAR(sim.padStiffness()[0], kt, 1e-9 * kt);
  EXPECT_NEAR(sim.padStiffness()[2], kr, 1e-9 * kr);
  const double m = o.mass, l = 0.05;
  Eigen::Matrix2d M, K;
  M << m, -m * l, -m * l, m * l * l + o.inertia;
  K << kt, 0, 0, kr + m * 9.81 * l;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> modes(K, M);
  const double T0 = 2 * kPi / std::sqrt(modes.eigenvalues()[0]);
  // period from the zero crossings of theta about its mean after the turn
  double mean = 0;
  int n = 0;
  for (size_t i = 0; i < L.t.size(); ++i)
    if (L.t[i] > 0.5) mean += L.theta[i], ++n;
  mean /= n;
  std::vector<double> cross;
  for (size_t i = 1; i < L.t.size(); ++i)
    if (L.t[i] > 0.5 && L.theta[i - 1] < mean && L.theta[i] >= mean)
      cross.push_back(L.t[i - 1] + (L.t[i] - L.t[i - 1]) * (mean - L.theta[i - 1]) /
                                       (L.theta[i] - L.theta[i - 1]));
  ASSERT_GE(cross.size(), 4u);
  const double T = (cross.back() - cross.front()) / (cross.size() - 1);
  EXPECT_NEAR(T, T0, 0.02 * T0);
  EXPECT_LT(L.slip.back(), 1e-3);  // it stuck: only the pads' elastic shear
}

TEST(GraspSim, ACommandTheControllerRefusesIsAnErrorNotADrop) {
  // A grasp force of 500 N (the controller's max_force is 80 N) was refused by the controller
  // without a word: it stayed open at force 0 and the run reported a dropped object.
  ObjectModel o = ObjectModel::stockBox();
  GraspSim sim(GraspSimParams{}, o, GripperModelParams{}, quietSensor());
  SlipController ctrl(ctrlParams(0.5, o));
  const ToolMotion still = ToolMotion::stationary(topGrasp());
  pivotplan::test::expectInputError(
      [&] {
        sim.run(ctrl, still,
                {{0.0, GraspCommand::Open, 0, -1}, {0.1, GraspCommand::Grasp, 500.0, -1}}, 1.0);
      },
      {"GraspSim.run: events[1] (grasp).value", "controller's [min_force, max_force]",
       "[1.000000, 80.000000] N", "500"});
  pivotplan::test::expectInputError(
      [&] {
        sim.run(ctrl, still, {{0.0, GraspCommand::Hold, 0.5, -1}}, 1.0);
      },
      {"events[0] (hold).value", "got 0.5"});
  pivotplan::test::expectInputError(
      [&] {
        sim.run(ctrl, still, {{std::nan(""), GraspCommand::Release, 0, -1}}, 1.0);
      },
      {"events[0] (release).t: not finite"});
  // Refused for the mode at its tick: pivoting with the fingers open.
  pivotplan::test::expectInputError(
      [&] {
        sim.run(ctrl, still,
                {{0.2, GraspCommand::Grasp, 10, -1}, {0.1, GraspCommand::Pivot, 0, -1}}, 1.0);
      },
      {"events[1] (pivot at t = 0.1", "refused it in mode 'open'"});
  // In range and in order it runs and holds.
  const GraspSimLog L =
      sim.run(ctrl, still,
              {{0.0, GraspCommand::Grasp, 10.0, -1}, {0.5, GraspCommand::SlipAvoidance, 0, -1}},
              1.0, {0.0, 10.0, 0.0});
  EXPECT_FALSE(L.dropped);
}

TEST(GraspSim, TheSensorRateAndTheRunLengthAreBounded) {
  // 1e9 Hz overflowed an int (the tick count, a vector reserve); 1e-6 Hz simulated a 23 s
  // plan in a single tick of 1e6 s.
  ObjectModel o = ObjectModel::stockBox();
  for (double rate : {1e9, 1e-6, 0.5, std::nan("")}) {
    SCOPED_TRACE(rate);
    TactileSensorParams s;
    s.rate = rate;
    pivotplan::test::expectInputError(
        [&] { GraspSim sim(GraspSimParams{}, o, GripperModelParams{}, s); },
        {"TactileSensorParams.rate", "must be in [1, 10000] Hz"});
  }
  TactileSensorParams s;
  s.rate = 10000;
  GraspSim sim(GraspSimParams{}, o, GripperModelParams{}, s);
  SlipController ctrl(ctrlParams(0.5, o));
  pivotplan::test::expectInputError(
      [&] { sim.run(ctrl, ToolMotion::stationary(topGrasp()), {}, 1e300); },
      {"GraspSim.run: duration", "more than 2000000 ticks"});
}

TEST(GraspSim, ANonFiniteStateIsAnErrorNotANormalRun) {
  // The object's mass and friction are in range now (ObjectModel::validate), but a motion can
  // still be beyond what the integrator takes: a tool turning at 1e200 rad/s (the centrifugal
  // load overflows). The run used to return thousands of NaN samples with dropped = false.
  ObjectModel o = ObjectModel::stockBox();
  std::vector<ToolMotionSample> smp(2);
  for (int i = 0; i < 2; ++i) {
    smp[i].t = i;
    smp[i].X_WT = topGrasp();
    smp[i].w_WT = Eigen::Vector3d(1e200, 0, 0);
  }
  GraspSim sim(GraspSimParams{}, o, GripperModelParams{}, quietSensor());
  SlipController ctrl(ctrlParams(0.5, o));
  pivotplan::test::expectInputError(
      [&] {
        sim.run(ctrl, ToolMotion(smp), {{0.0, GraspCommand::Grasp, 10.0, -1}}, 1.0,
                {0.0, 10.0, 0.0});
      },
      {"GraspSim.run: the simulated state became non-finite at t = ", "object 'box'"});
  // Stepping by hand (the device emulators) flags it and keeps the last finite state.
  sim.reset(ToolMotion(smp), {0.0, 10.0, 0.0});
  for (int k = 0; k < 50 && !sim.state().diverged; ++k) sim.advance(10.0, false);
  EXPECT_TRUE(sim.state().diverged);
  EXPECT_TRUE(sim.state().q.allFinite());
  Wrench w0, w1;
  sim.fingerWrenches(&w0, &w1);
  EXPECT_TRUE(w0.allFinite() && w1.allFinite());
  // An object out of range is refused when the simulator is made.
  o.mass = 1e-300;
  pivotplan::test::expectInputError(
      [&] { GraspSim s(GraspSimParams{}, o, GripperModelParams{}, quietSensor()); },
      {"GraspSim: object 'box'.mass", "[0.0001, 1000] kg"});
}
