// Object-in-fingers simulation; model in grasp_sim.hpp.
#include "pivotplan/sim/grasp_sim.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "pivotplan/common/error.hpp"

namespace pivotplan {

namespace {
inline double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a[0] * b[1] - a[1] * b[0];
}
inline Eigen::Vector2d rot(double th, const Eigen::Vector2d& v) {
  const double c = std::cos(th), s = std::sin(th);
  return {c * v[0] - s * v[1], s * v[0] + c * v[1]};
}
}  // namespace

GraspSim::GraspSim(const GraspSimParams& p, const ObjectModel& o, const GripperModelParams& g,
                   const TactileSensorParams& s)
    : p_(p),
      obj_(o),
      gp_(g),
      sp_(s),
      ls_(p.pad.k),
      motion_(ToolMotion::stationary(Eigen::Isometry3d::Identity())),
      grip_(g) {
  auto req = [](bool ok, const std::string& f, double v) {
    if (!ok) throw InputError(f + ": out of range, got " + std::to_string(v));
  };
  o.validate("GraspSim: object");  // mass, mu, inertia, p_OCog in their physical ranges, ...
  req(o.inertiaCog() >= 0 && std::isfinite(o.inertiaCog()), "ObjectModel.inertia (must be >= 0)",
      o.inertiaCog());
  req(o.width > 0 && std::isfinite(o.width), "ObjectModel.width (must be > 0)", o.width);
  if (!o.faceLo().allFinite() || !o.faceHi().allFinite() || !(o.faceLo().array() <= 0).all() ||
      !(o.faceHi().array() >= 0).all())
    throw InputError(
        "ObjectModel.shape: its face (the y-z extent in O, faceLo / faceHi) must be finite with "
        "faceLo <= 0 <= faceHi (the grasp point lies on the face; a mesh's face is unknown)");
  req(p.mu > 0 && p.mu <= 10, "GraspSimParams.mu (must be in (0, 10])", p.mu);
  req(p.static_ratio >= 1 && p.static_ratio <= 2, "GraspSimParams.static_ratio (must be in [1, 2])",
      p.static_ratio);
  validatePad(p.pad, "GraspSimParams.pad");
  req(p.pad_radius > 0 && p.pad_radius <= 0.1, "GraspSimParams.pad_radius (must be in (0, 0.1])",
      p.pad_radius);
  req(p.dt > 0 && p.dt <= 0.01, "GraspSimParams.dt (must be in (0, 0.01])", p.dt);
  req(p.viscous_translation >= 0 && std::isfinite(p.viscous_translation),
      "GraspSimParams.viscous_translation (must be >= 0)", p.viscous_translation);
  req(p.viscous_torsion >= 0 && std::isfinite(p.viscous_torsion),
      "GraspSimParams.viscous_torsion (must be >= 0)", p.viscous_torsion);
  req(p.pad_shear_modulus >= 0 && p.pad_shear_modulus <= 1e9,
      "GraspSimParams.pad_shear_modulus (must be in [0, 1e9] Pa)", p.pad_shear_modulus);
  if (!p.gravity_W.allFinite()) throw InputError("GraspSimParams.gravity_W: not finite");
  validateGripper(g);
  validateSensor(s);
}

bool GraspSim::insideFrictionSet(const Eigen::Vector3d& l, double fn, double mu) const noexcept {
  if (!(fn > 0)) return l.isZero(0.0);
  const double Rf = 2.0 * mu * fn;
  const double Rt = 2.0 * ls_.maxTorque(fn, mu, p_.pad.delta, p_.pad.gamma);
  return std::fabs(l[2]) <= Rt && l.head<2>().norm() <= Rf * ls_.forceAt(std::fabs(l[2]) / Rt);
}

Eigen::Vector3d GraspSim::resolveFriction(const Eigen::Vector3d& ls, const Eigen::Matrix3d& A,
                                          double fn, double mu) const noexcept {
  if (!(fn > 0)) return Eigen::Vector3d::Zero();
  const double Rf = 2.0 * mu * fn;
  const double Rt = 2.0 * ls_.maxTorque(fn, mu, p_.pad.delta, p_.pad.gamma);
  const Eigen::Vector2d fs = ls.head<2>();
  const double ts = ls[2];
  // Stick if the wrench that stops the relative motion lies in the friction set.
  if (std::fabs(ts) <= Rt && fs.norm() <= Rf * ls_.forceAt(std::fabs(ts) / Rt)) return ls;
  // Otherwise minimise E(l) = (l - ls)^T A (l - ls) over the set: for fixed torque t the force
  // lies in a disc of radius r(t) (a trust-region problem in 2D), and the partial minimum is
  // convex in t, so a golden-section search over t in [-Rt, Rt] finds the optimum.
  const Eigen::Matrix2d Aff = A.topLeftCorner<2, 2>();
  const Eigen::Vector2d aft = A.topRightCorner<2, 1>();
  const double att = A(2, 2);
  const Eigen::Matrix2d Affi = Aff.inverse();
  // Aff = V diag(l) V^T: for the trust-region step f(nu) = (Aff + nu I)^-1 Aff f0 the norm is
  // |f(nu)|^2 = sum_i (l_i c_i / (l_i + nu))^2 with c = V^T f0 (a scalar secular equation).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(Aff);
  const Eigen::Vector2d lam = eig.eigenvalues();
  const Eigen::Matrix2d V = eig.eigenvectors();
  auto bestForce = [&](double t, Eigen::Vector2d& f) {
    const double r = Rf * ls_.forceAt(std::fabs(t) / Rt);
    const Eigen::Vector2d f0 = fs - Affi * aft * (t - ts);
    const double n0 = f0.norm();
    if (n0 <= r) {
      f = f0;
    } else if (r <= 0) {
      f.setZero();
    } else {
      const Eigen::Vector2d cc = V.transpose() * f0;
      double lo = 0.0, hi = lam[1] * n0 / r + 1e-12;
      for (int it = 0; it < 50 && hi - lo > 1e-8 * hi; ++it) {
        const double nu = 0.5 * (lo + hi);
        const double a0 = lam[0] * cc[0] / (lam[0] + nu), a1 = lam[1] * cc[1] / (lam[1] + nu);
        if (a0 * a0 + a1 * a1 > r * r)
          lo = nu;
        else
          hi = nu;
      }
      const Eigen::Vector2d fc(lam[0] * cc[0] / (lam[0] + hi), lam[1] * cc[1] / (lam[1] + hi));
      f = V * fc;
    }
    const Eigen::Vector2d df = f - fs;
    const double dtq = t - ts;
    return df.dot(Aff * df) + 2.0 * dtq * df.dot(aft) + att * dtq * dtq;
  };
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = -Rt, b = Rt;
  Eigen::Vector2d f1, f2;
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double e1 = bestForce(x1, f1), e2 = bestForce(x2, f2);
  for (int it = 0; it < 45 && b - a > 1e-7 * (Rt + 1e-12); ++it) {
    if (e1 < e2) {
      b = x2;
      x2 = x1;
      e2 = e1;
      x1 = b - g * (b - a);
      e1 = bestForce(x1, f1);
    } else {
      a = x1;
      x1 = x2;
      e1 = e2;
      x2 = a + g * (b - a);
      e2 = bestForce(x2, f2);
    }
  }
  const double t = 0.5 * (a + b);
  Eigen::Vector2d f;
  bestForce(t, f);
  return {f[0], f[1], t};
}

void GraspSim::reset(const ToolMotion& motion, const GraspSimInit& init) {
  motion_ = motion;
  grip_ = GripperModel(gp_);
  const double w = obj_.width;
  if (init.force > 0)
    grip_.reset(w - 0.5 * init.force / gp_.stiffness, w);
  else
    grip_.reset(init.gap > 0 ? init.gap : w, w);
  st_ = GraspSimState{};
  st_.t = motion_.startTime();
  st_.q = Eigen::Vector3d(0.0, 0.0, init.theta);
  sub_ = std::max(1, static_cast<int>(std::lround(1.0 / (sp_.rate * p_.dt))));
  h_ = 1.0 / (sp_.rate * sub_);  // internal step so that sub_ steps make a tick
  const int n_delay = static_cast<int>(std::lround(gp_.delay * sp_.rate));
  delay_.assign(static_cast<std::size_t>(n_delay) + 1, {init.force, false});
  delay_head_ = 0;
  R_WT0_ = motion_.sample(st_.t).X_WT.linear();
  // Elastic pads: the object was placed at rest at init.theta and the pads took its load
  // gradually (no drop-in transient): they start deflected by the static load, if it sticks.
  if (p_.pad_shear_modulus > 0) {
    const Eigen::Vector3d l0 = -contactDynamics(st_.t).Qu;
    if (insideFrictionSet(l0, grip_.padForce(), p_.static_ratio * p_.mu)) {
      st_.elastic = l0;
      st_.lambda = l0;
    }
  }
}

double GraspSim::normalForce() const noexcept { return grip_.graspForce(); }
double GraspSim::padNormalForce() const noexcept { return grip_.padForce(); }
double GraspSim::gap() const noexcept { return grip_.gap(); }

double GraspSim::patchRadius() const noexcept {
  const double fn = grip_.padForce();
  if (!(fn > 0)) return 0.0;
  return std::min(p_.pad.delta * std::pow(fn, p_.pad.gamma), p_.pad_radius);
}

Eigen::Vector3d GraspSim::padStiffness() const noexcept {
  const double a = patchRadius(), G = p_.pad_shear_modulus;
  if (!(a > 0) || !(G > 0)) return Eigen::Vector3d::Zero();
  // Both pads; per pad 8 G a / (2 - nu) and 16 G a^3 / 3 with nu = 1/2 (grasp_sim.hpp).
  const double kt = 2.0 * 16.0 * G * a / 3.0;
  return {kt, kt, 2.0 * 16.0 * G * a * a * a / 3.0};
}

bool GraspSim::outsideFace(const Eigen::Vector2d& s, double theta, double r) const noexcept {
  const Eigen::Vector2d c_O = rot(-theta, -s);  // pad centre relative to the grasp point, in O
  return (c_O.array() < obj_.faceLo().array() - r).any() ||
         (c_O.array() > obj_.faceHi().array() + r).any();
}

void GraspSim::fingerWrenches(Wrench* w0, Wrench* w1) const noexcept {
  const bool gone = st_.dropped || st_.diverged;
  const double fn = gone ? 0.0 : grip_.padForce();
  Eigen::Vector3d lambda = gone ? Eigen::Vector3d::Zero() : st_.lambda;
  // The pads feel the negative of their wrench on the object, half each.
  if (w0) *w0 << -fn, -0.5 * lambda[0], -0.5 * lambda[1], -0.5 * lambda[2], 0, 0;
  if (w1) *w1 << fn, -0.5 * lambda[0], -0.5 * lambda[1], -0.5 * lambda[2], 0, 0;
}

void GraspSim::advance(double force_cmd, bool open) noexcept {
  // The delay line: the command written now comes out delay_.size() - 1 ticks later.
  delay_[delay_head_] = {force_cmd, open};
  delay_head_ = (delay_head_ + 1) % delay_.size();
  const auto [f, o] = delay_[delay_head_];
  const double t = st_.t;
  for (int j = 0; j < sub_; ++j) {
    grip_.step(f, o, h_);
    if (!st_.dropped && !st_.diverged) physicsStep(t + j * h_, h_);
  }
  st_.t = t + period();
}

GraspSim::ContactDynamics GraspSim::contactDynamics(double ts) const noexcept {
  const double m = obj_.mass, Ic = obj_.inertiaCog();
  const Eigen::Vector2d c(obj_.p_OCog[1], obj_.p_OCog[2]);
  const Eigen::Vector3d& q = st_.q;
  const Eigen::Vector3d& qd = st_.qd;
  const ToolMotionSample smp = motion_.sample(ts);
  const Eigen::Matrix3d RT = smp.X_WT.linear().transpose();
  const Eigen::Vector3d g_T = RT * p_.gravity_W, a_T = RT * smp.a_WT, w_T = RT * smp.w_WT,
                        dw_T = RT * smp.dw_WT;
  const Eigen::Vector2d Rc = rot(q[2], c), dRc(-Rc[1], Rc[0]);
  const Eigen::Vector3d p(obj_.p_OCog[0], q[0] + Rc[0], q[1] + Rc[1]);
  const Eigen::Vector3d v_rel(0.0, qd[0] + qd[2] * dRc[0], qd[1] + qd[2] * dRc[1]);
  // load at the CoG in T: gravity and the inertial forces of the moving frame
  const Eigen::Vector3d F =
      m * (g_T - a_T - dw_T.cross(p) - w_T.cross(w_T.cross(p)) - 2.0 * w_T.cross(v_rel));
  const Eigen::Vector2d F2(F[1], F[2]);
  const Eigen::Vector3d Q(F2[0] + m * qd[2] * qd[2] * Rc[0], F2[1] + m * qd[2] * qd[2] * Rc[1],
                          cross2(Rc, F2) - Ic * dw_T[0]);
  Eigen::Matrix3d M;
  M << m, 0, m * dRc[0], 0, m, m * dRc[1], m * dRc[0], m * dRc[1], m * c.squaredNorm() + Ic;
  // Contact coordinates u = (velocity of the object's point at the pad centre, rotation rate):
  // qd = T u; the pads' wrench (f, tau at the pad centre) is the generalized force in u.
  ContactDynamics d;
  d.T.setIdentity();
  d.T(0, 2) = -q[1];
  d.T(1, 2) = q[0];
  const Eigen::Vector3d Tdu(-qd[2] * qd[1], qd[2] * qd[0], 0.0);  // dT/dt u
  d.u = Eigen::Vector3d(qd[0] + qd[2] * q[1], qd[1] - qd[2] * q[0], qd[2]);
  d.Mu = d.T.transpose() * M * d.T;
  d.Qu = d.T.transpose() * (Q - M * Tdu);
  return d;
}

void GraspSim::physicsStep(double ts, double h) noexcept {
  const Eigen::Vector3d q_before = st_.q, qd_before = st_.qd;
  const ContactDynamics d = contactDynamics(ts);
  const double fn = grip_.padForce();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();  // viscous terms of both pads
  if (fn > 0)
    b << 2.0 * p_.viscous_translation, 2.0 * p_.viscous_translation, 2.0 * p_.viscous_torsion;
  const Eigen::Vector3d unew = p_.pad_shear_modulus > 0
                                   ? elasticContactStep(d.Mu, d.u, d.Qu, b, fn, h)
                                   : rigidContactStep(d.Mu, d.u, d.Qu, b, fn, h);
  st_.qd = d.T * unew;
  st_.q += h * st_.qd;
  if (!st_.q.allFinite() || !st_.qd.allFinite() || !st_.lambda.allFinite() ||
      !st_.elastic.allFinite()) {
    // The integration broke down: keep the last finite state and stop stepping the object
    // (run() turns this into an error; see GraspSimState::diverged).
    st_.q = q_before;
    st_.qd = qd_before;
    st_.lambda.setZero();
    st_.elastic.setZero();
    st_.diverged = true;
    st_.diverge_time = ts;
    return;
  }
  if (outsideFace(st_.q.head<2>(), st_.q[2], patchRadius())) {
    st_.dropped = true;
    st_.drop_time = ts;
  }
}

Eigen::Vector3d GraspSim::rigidContactStep(const Eigen::Matrix3d& Mu, const Eigen::Vector3d& u,
                                           const Eigen::Vector3d& Qu, const Eigen::Vector3d& b,
                                           double fn, double h) noexcept {
  Eigen::Matrix3d Mv = Mu;
  Mv.diagonal() += h * b;
  const Eigen::Matrix3d A = Mv.inverse();
  const Eigen::Vector3d ustar = A * (Mu * u + h * Qu);
  const Eigen::Vector3d l_stick = -(Mv * ustar) / h;
  Eigen::Vector3d lambda;
  const double mu_k = p_.mu;
  if (st_.sticking && insideFrictionSet(l_stick, fn, p_.static_ratio * p_.mu)) {
    lambda = l_stick;  // static friction holds
  } else {
    st_.sticking = insideFrictionSet(l_stick, fn, mu_k);
    lambda = st_.sticking ? l_stick : resolveFriction(l_stick, A, fn, mu_k);
  }
  const Eigen::Vector3d unew =
      st_.sticking ? Eigen::Vector3d::Zero().eval() : (ustar + h * (A * lambda)).eval();
  st_.lambda = lambda - b.cwiseProduct(unew);
  return unew;
}

Eigen::Vector3d GraspSim::elasticContactStep(const Eigen::Matrix3d& Mu, const Eigen::Vector3d& u,
                                             const Eigen::Vector3d& Qu, const Eigen::Vector3d& b,
                                             double fn, double h) noexcept {
  const Eigen::Vector3d k = padStiffness();
  Eigen::Vector3d& le = st_.elastic;
  Eigen::Matrix3d Mv = Mu;
  Mv.diagonal() += h * b;
  const Eigen::Matrix3d Ai = Mv.inverse();
  const Eigen::Vector3d rhs = Mu * u + h * Qu;
  // With the new pad wrench l: the object's contact velocity u+ = Ai (rhs + h l), the pad
  // surface's ((le - l) / (h K)) and the slip velocity their difference, W (l - l*), with
  // W = h Ai + K^-1 / h. Stick (zero slip) is l = l*; otherwise the slip velocity must lie in
  // the set's negative normal cone at l (maximum dissipation), i.e. l is the point of the set
  // closest to l* in the metric W. K -> inf gives the rigid step (W = h Ai, l* = -rhs / h).
  Eigen::Vector3d kinv;
  for (int i = 0; i < 3; ++i) kinv[i] = 1.0 / std::max(k[i], 1e-12);
  Eigen::Matrix3d W = h * Ai;
  W.diagonal() += kinv / h;
  const Eigen::Vector3d l_star = -W.ldlt().solve(Ai * rhs - kinv.cwiseProduct(le) / h);
  const double mu_k = p_.mu;
  if ((st_.sticking && insideFrictionSet(l_star, fn, p_.static_ratio * mu_k)) ||
      insideFrictionSet(l_star, fn, mu_k)) {
    st_.sticking = true;
    le = l_star;
  } else {
    st_.sticking = false;
    le = resolveFriction(l_star, W, fn, mu_k);
  }
  const Eigen::Vector3d unew = Ai * (rhs + h * le);
  st_.lambda = le - b.cwiseProduct(unew);
  return unew;
}

double GraspSim::verticalAngle() const noexcept {
  const Eigen::Vector2d c(obj_.p_OCog[1], obj_.p_OCog[2]);
  const Eigen::Vector3d gT = motion_.sample(st_.t).X_WT.linear().transpose() * p_.gravity_W;
  const Eigen::Vector2d rc = rot(st_.q[2], c);
  const Eigen::Vector2d g2(gT[1], gT[2]);
  return g2.norm() > 1e-9 && rc.norm() > 1e-12 ? std::atan2(cross2(g2, rc), g2.dot(rc)) : 0.0;
}

void GraspSim::logTick(GraspSimLog& log, const ControlOutput& out, const Wrench& mw0,
                       const Wrench& mw1) const {
  const Eigen::Matrix3d R = motion_.sample(st_.t).X_WT.linear();
  const Eigen::Matrix3d dR = R_WT0_.transpose() * R;
  log.t.push_back(st_.t);
  log.theta.push_back(st_.q[2]);
  log.theta_vertical.push_back(verticalAngle());
  log.omega.push_back(st_.qd[2]);
  log.slip.push_back(st_.q.head<2>().norm());
  log.fn.push_back(grip_.graspForce());
  log.fn_measured.push_back(out.fn_measured);
  log.fn_sa.push_back(out.fn_sa);
  log.fn_gp.push_back(out.fn_gp);
  log.force_cmd.push_back(out.force);
  log.omega_est.push_back(out.slip_velocity);
  log.tool_angle.push_back(std::atan2(dR(2, 1), dR(1, 1)));
  log.mode.push_back(static_cast<int>(out.mode));
  log.wrench0.push_back(mw0);
  log.wrench1.push_back(mw1);
}

double PlannedPivotAngle::at(double ts) const noexcept {
  if (t.empty() || angle.size() != t.size()) return 0.0;
  if (ts <= t.front()) return angle.front();
  if (ts >= t.back()) return angle.back();
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), ts) - t.begin());
  const double h = t[k] - t[k - 1];
  const double s = h > 0 ? (ts - t[k - 1]) / h : 1.0;
  return angle[k - 1] + s * (angle[k] - angle[k - 1]);
}

GraspSimLog GraspSim::run(SlipController& ctrl, const ToolMotion& motion,
                          const std::vector<GraspCommandEvent>& events, double duration,
                          const GraspSimInit& init) {
  return runLoop(ctrl, motion, events, duration, init, nullptr, nullptr);
}

GraspSimLog GraspSim::run(SlipController& ctrl, const ToolMotion& motion,
                          const std::vector<GraspCommandEvent>& events, double duration,
                          const GraspSimInit& init, PivotCorrection& correction,
                          const PlannedPivotAngle& planned) {
  if (planned.t.empty() || planned.t.size() != planned.angle.size())
    throw InputError(
        "GraspSim.run: planned pivot angle: t and angle must be non-empty and of "
        "equal length, got " +
        std::to_string(planned.t.size()) + " and " + std::to_string(planned.angle.size()));
  for (std::size_t i = 0; i < planned.t.size(); ++i) {
    if (!std::isfinite(planned.t[i]) || !std::isfinite(planned.angle[i]))
      throw InputError("GraspSim.run: planned pivot angle sample " + std::to_string(i) +
                       " is not finite");
    if (i > 0 && planned.t[i] < planned.t[i - 1])
      throw InputError("GraspSim.run: planned pivot angle times decrease at sample " +
                       std::to_string(i));
  }
  return runLoop(ctrl, motion, events, duration, init, &correction, &planned);
}

GraspSimLog GraspSim::runLoop(SlipController& ctrl, const ToolMotion& motion,
                              const std::vector<GraspCommandEvent>& events_in, double duration,
                              const GraspSimInit& init, PivotCorrection* corr,
                              const PlannedPivotAngle* planned) {
  if (!(duration > 0) || !std::isfinite(duration))
    throw InputError("GraspSim.run: duration must be > 0, got " + std::to_string(duration));
  if (!(duration * sp_.rate <= kMaxRunTicks))
    throw InputError("GraspSim.run: duration " + std::to_string(duration) +
                     " s at the sensor rate " + std::to_string(sp_.rate) + " Hz is more than " +
                     std::to_string(static_cast<long>(kMaxRunTicks)) + " ticks");
  // A command the controller would refuse for its value (a grasp force outside [min_force,
  // max_force] leaves it open, force 0: the object falls) is bad input, not a simulated drop.
  const SlipControllerParams& cp = ctrl.params();
  for (std::size_t i = 0; i < events_in.size(); ++i) {
    const GraspCommandEvent& e = events_in[i];
    const std::string name =
        "GraspSim.run: events[" + std::to_string(i) + "] (" + toString(e.command) + ")";
    if (!std::isfinite(e.t)) throw InputError(name + ".t: not finite");
    if ((e.command == GraspCommand::Grasp || e.command == GraspCommand::Hold) &&
        !cp.forceInRange(e.value))
      throw InputError(name + ".value: must be in the controller's [min_force, max_force] = [" +
                       std::to_string(cp.min_force) + ", " + std::to_string(cp.max_force) +
                       "] N, got " + std::to_string(e.value));
  }
  std::vector<std::pair<GraspCommandEvent, std::size_t>> events;  // with the index given
  events.reserve(events_in.size());
  for (std::size_t i = 0; i < events_in.size(); ++i) events.emplace_back(events_in[i], i);
  std::stable_sort(events.begin(), events.end(),
                   [](const auto& x, const auto& y) { return x.first.t < y.first.t; });
  reset(motion, init);
  TactileSensorModel sensor(sp_);
  const int n_ticks = static_cast<int>(std::ceil(duration * sp_.rate));
  GraspSimLog log;
  log.t.reserve(n_ticks);
  std::size_t ev = 0;
  GraspCommand plan_mode = GraspCommand::Open;  // the events' current command
  if (corr) corr->reset();
  for (int k = 0; k < n_ticks; ++k) {
    st_.t = motion_.startTime() + k * period();  // no drift from summing periods
    Wrench tw0, tw1;
    fingerWrenches(&tw0, &tw1);
    const Wrench mw0 = sensor.measure(tw0), mw1 = sensor.measure(tw1);
    while (ev < events.size() && events[ev].first.t <= st_.t + 1e-12) {
      const GraspCommandEvent& e = events[ev].first;
      const GraspMode before = ctrl.mode();
      if (!ctrl.apply(e.command, e.value))
        throw InputError("GraspSim.run: events[" + std::to_string(events[ev].second) + "] (" +
                         toString(e.command) + " at t = " + std::to_string(e.t) +
                         " s): the controller refused it in mode '" + toString(before) +
                         "' (the schedule does not fit its modes; see SlipController)");
      plan_mode = e.command;
      ++ev;
    }
    if (corr) {
      const double want = planned->at(st_.t);
      const PivotCorrectionOutput c = corr->update(mw0, mw1, want, plan_mode, period());
      if (c.issue) ctrl.apply(c.command, 0.0);
      log.theta_est.push_back(c.angle);
      log.theta_planned.push_back(want);
      log.correcting.push_back(c.correcting ? 1 : 0);
      log.corrections = c.windows;
    }
    const ControlOutput out = ctrl.step(mw0, mw1, period());
    logTick(log, out, mw0, mw1);
    advance(out.force, out.mode == GraspMode::Open);
    if (st_.diverged)
      throw InputError("GraspSim.run: the simulated state became non-finite at t = " +
                       std::to_string(st_.diverge_time) + " s (object '" + obj_.name + "', mass " +
                       std::to_string(obj_.mass) + " kg, inertia " +
                       std::to_string(obj_.inertiaCog()) + " kg m^2, mu " + std::to_string(p_.mu) +
                       "): the object, contact or motion is outside what the simulator integrates");
  }
  log.dropped = st_.dropped;
  log.drop_time = st_.drop_time;
  return log;
}

}  // namespace pivotplan
