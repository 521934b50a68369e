// Grasp controller; see slip_controller.hpp.
#include "pivotplan/control/slip_controller.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "pivotplan/common/error.hpp"

namespace pivotplan {

namespace {
const SlipControllerParams& validated(const SlipControllerParams& p) {
  const auto require = [](bool ok, const char* field, const char* rule, double v) {
    requireField(ok, "SlipControllerParams", field, rule, v);
  };
  require(p.mu > 0 && std::isfinite(p.mu), "mu", "finite and > 0", p.mu);
  validatePad(p.pads[0], "SlipControllerParams.pads[0]");
  validatePad(p.pads[1], "SlipControllerParams.pads[1]");
  require(p.safety_gain >= 1 && p.safety_gain <= 10, "safety_gain", "in [1, 10]", p.safety_gain);
  require(p.pivot_gain >= 1 && p.pivot_gain <= p.safety_gain, "pivot_gain", "in [1, safety_gain]",
          p.pivot_gain);
  require(p.min_force > 0 && std::isfinite(p.min_force), "min_force", "> 0", p.min_force);
  require(p.max_force > p.min_force && std::isfinite(p.max_force), "max_force",
          "finite and > min_force", p.max_force);
  require(p.contact_force > 0 && p.contact_force < p.max_force, "contact_force",
          "in (0, max_force)", p.contact_force);
  require(p.approach_force > 0 && p.approach_force <= p.max_force, "approach_force",
          "in (0, max_force]", p.approach_force);
  require(p.ramp_rate > 0 && std::isfinite(p.ramp_rate), "ramp_rate", "> 0", p.ramp_rate);
  require(p.max_time_step > 0 && p.max_time_step <= 0.1, "max_time_step", "in (0, 0.1]",
          p.max_time_step);
  require(p.max_wrench > p.max_force && std::isfinite(p.max_wrench), "max_wrench",
          "finite and > max_force", p.max_wrench);
  require(p.kp >= 0 && std::isfinite(p.kp), "kp", ">= 0", p.kp);
  require(p.ki >= 0 && std::isfinite(p.ki), "ki", ">= 0", p.ki);
  require(p.leak_time > 0 && std::isfinite(p.leak_time), "leak_time", "> 0", p.leak_time);
  require(p.dynamic_max >= 0 && std::isfinite(p.dynamic_max), "dynamic_max", ">= 0", p.dynamic_max);
  require(p.omega_deadband >= 0 && std::isfinite(p.omega_deadband), "omega_deadband", ">= 0",
          p.omega_deadband);
  return p;
}
inline bool finite6(const Wrench& w) noexcept {
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(w[i])) return false;
  return true;
}
inline bool bounded6(const Wrench& w, double bound) noexcept {
  for (int i = 0; i < 6; ++i)
    if (std::fabs(w[i]) > bound) return false;
  return true;
}
bool allFinite(const ControlOutput& o) noexcept {
  return std::isfinite(o.force) && std::isfinite(o.fn_sa) && std::isfinite(o.fn_gp) &&
         std::isfinite(o.fn_static) && std::isfinite(o.fn_dynamic) &&
         std::isfinite(o.fn_measured) && std::isfinite(o.slip_velocity) &&
         std::isfinite(o.slip_angle);
}
}  // namespace

SlipController::SlipController(const SlipControllerParams& params)
    : p_(validated(params)),
      ls_{LimitSurface(params.pads[0].k), LimitSurface(params.pads[1].k)},
      observer_(params.observer) {}

double SlipController::fingerMinForce(int finger, const Wrench& w) const noexcept {
  const FingerContact c = contactFromWrench(w);
  const PadParams& pad = p_.pads[finger & 1];
  return ls_[finger & 1].minNormalForce(c.ft, c.tau, p_.mu, pad.delta, pad.gamma);
}

double SlipController::measuredGraspForce(const Wrench& w0, const Wrench& w1) noexcept {
  return 2.0 * std::min(std::fabs(w0[0]), std::fabs(w1[0]));
}

bool SlipController::inContact() const noexcept { return contact_ && mode_ != GraspMode::Open; }

ControlOutput SlipController::fault(ControlStatus status) noexcept {
  // The last output with its force: every field of out_ is finite (checked before storing).
  ControlOutput o = out_;
  o.force = last_force_;
  o.mode = mode_;
  o.status = status;
  out_ = o;
  return o;
}

double SlipController::dynamicPart(const Wrench& w0, const Wrench& w1, const FingerContact& c0,
                                   const FingerContact& c1, double fn_pad, double fn_static,
                                   double dt) noexcept {
  // EKF slip velocity -> proportional + leaky ("pseudo") integral, saturated, with conditional
  // integration as anti-windup. tau_c: per-finger Coulomb torsion at the measured pad force.
  SlipObserverInput in;
  in.load = Eigen::Vector2d(w0[1] + w1[1], w0[2] + w1[2]);
  const double fn = std::max(fn_pad, 1e-3);
  double tc = 0.0;
  for (int i = 0; i < 2; ++i) {
    const FingerContact& ci = i == 0 ? c0 : c1;
    const double ftn = std::min(ci.ft / (p_.mu * fn), 1.0);
    tc += 0.5 * ls_[i].maxTorque(fn, p_.mu, p_.pads[i].delta, p_.pads[i].gamma) *
          ls_[i].torqueAt(ftn);
  }
  in.tau_c = std::max(tc, 1e-6);
  observer_.update(w0[3] + w1[3], in, dt);
  const double e = std::max(0.0, std::fabs(observer_.slipVelocity()) - p_.omega_deadband);
  const double prop = p_.kp * e;
  const bool saturated =
      fn_static + prop + integral_ >= p_.max_force || prop + integral_ >= p_.dynamic_max;
  double di = -integral_ / p_.leak_time;
  if (!saturated) di += p_.ki * e;
  integral_ = std::clamp(integral_ + dt * di, 0.0, p_.dynamic_max);
  return std::min(prop + integral_, p_.dynamic_max);
}

double SlipController::modeForce(ControlOutput& o, double want_sa, double want_gp,
                                 double dt) noexcept {
  double f = last_force_;
  switch (mode_) {
    case GraspMode::Open: f = 0.0; break;
    case GraspMode::Grasping:
      if (!contact_ && o.fn_measured >= p_.contact_force) {
        contact_ = true;
        last_force_ = std::max(o.fn_measured, p_.approach_force);
      }
      if (!contact_) {
        f = p_.approach_force;
      } else {
        const double step_max = p_.ramp_rate * dt;
        f = last_force_ + std::clamp(target_ - last_force_, -step_max, step_max);
        if (f == target_) mode_ = GraspMode::Holding;
      }
      break;
    case GraspMode::Holding: f = target_; break;
    case GraspMode::SlipAvoidance:
      f = o.fn_sa;
      if (want_sa > p_.max_force) o.status = ControlStatus::Saturated;
      break;
    case GraspMode::Pivoting:
      // Ramp down from the current command; never below fn_GP, and rises at once if fn_GP does.
      if (ramping_) {
        f = std::max(o.fn_gp, last_force_ - p_.ramp_rate * dt);
        if (f <= o.fn_gp) ramping_ = false;
      } else {
        f = o.fn_gp;
      }
      if (want_gp > p_.max_force) o.status = ControlStatus::Saturated;
      break;
    case GraspMode::Releasing:
      f = std::max(0.0, last_force_ - p_.ramp_rate * dt);
      if (f <= 0.0) {
        mode_ = GraspMode::Open;
        contact_ = false;
      }
      break;
  }
  return std::clamp(f, 0.0, p_.max_force);
}

ControlOutput SlipController::step(const Wrench& w0, const Wrench& w1, double dt) noexcept {
  if (!std::isfinite(dt) || !(dt > 0)) return fault(ControlStatus::InvalidTimeStep);
  if (dt > p_.max_time_step) return fault(ControlStatus::TimeStepTooLarge);
  if (!finite6(w0) || !finite6(w1)) return fault(ControlStatus::NonFiniteInput);
  if (!bounded6(w0, p_.max_wrench) || !bounded6(w1, p_.max_wrench))
    return fault(ControlStatus::ImplausibleWrench);
  ControlOutput o = out_;
  o.status = ControlStatus::Ok;
  const FingerContact c0 = contactFromWrench(w0), c1 = contactFromWrench(w1);
  o.fn_measured = measuredGraspForce(w0, w1);
  const bool held = contact_ && (mode_ == GraspMode::Holding || mode_ == GraspMode::Pivoting ||
                                 mode_ == GraspMode::SlipAvoidance);
  if (held && o.fn_measured < p_.contact_force) {
    out_.fn_measured = o.fn_measured;
    return fault(ControlStatus::ContactLost);
  }
  // Static part: limit-surface minimum per finger (T-RO 2019) from that finger's own load; the
  // grasp force is their combination (sum convention, see the file comment).
  const bool sum = p_.combine == FingerCombination::Sum;
  const double m0 = ls_[0].minNormalForce(c0.ft, c0.tau, p_.mu, p_.pads[0].delta, p_.pads[0].gamma);
  const double m1 = ls_[1].minNormalForce(c1.ft, c1.tau, p_.mu, p_.pads[1].delta, p_.pads[1].gamma);
  const double t0 = c0.ft / p_.mu, t1 = c1.ft / p_.mu;  // torque-free minima (pivoting)
  o.fn_static = p_.safety_gain * (sum ? m0 + m1 : 2.0 * std::max(m0, m1));
  const double want_gp = p_.pivot_gain * (sum ? t0 + t1 : 2.0 * std::max(t0, t1));
  o.fn_gp = std::clamp(want_gp, p_.min_force, p_.max_force);
  o.fn_dynamic = 0.0;
  if (mode_ == GraspMode::SlipAvoidance && dynamic_) {
    o.fn_dynamic = dynamicPart(w0, w1, c0, c1, 0.5 * o.fn_measured, o.fn_static, dt);
    o.slip_velocity = observer_.slipVelocity();
    o.slip_angle = observer_.angle();
  } else {
    integral_ = 0.0;
    o.slip_velocity = 0.0;
  }
  const double want_sa = o.fn_static + o.fn_dynamic;
  o.fn_sa = std::clamp(want_sa, p_.min_force, p_.max_force);
  if (!std::isfinite(want_sa) || !std::isfinite(want_gp) || !allFinite(o)) {
    if (dynamic_) observer_.reset();
    integral_ = 0.0;
    return fault(ControlStatus::NonFiniteResult);
  }
  const double f = modeForce(o, want_sa, want_gp, dt);
  last_force_ = f;
  o.force = f;
  o.mode = mode_;
  out_ = o;
  return o;
}

bool SlipController::grasp(double target_force) noexcept {
  if (!p_.forceInRange(target_force)) return false;
  if (mode_ != GraspMode::Open && mode_ != GraspMode::Holding && mode_ != GraspMode::Releasing)
    return false;
  if (mode_ == GraspMode::Open) {
    contact_ = false;
    observer_.reset();
  }
  target_ = target_force;
  mode_ = GraspMode::Grasping;
  return true;
}

bool SlipController::hold(double force) noexcept {
  if (!inContact() || !p_.forceInRange(force)) return false;
  target_ = force;
  mode_ = GraspMode::Holding;
  return true;
}

bool SlipController::startSlipAvoidance(bool dynamic) noexcept {
  if (!inContact()) return false;
  if (mode_ != GraspMode::SlipAvoidance || dynamic != dynamic_) {
    observer_.reset();
    integral_ = 0.0;
  }
  dynamic_ = dynamic;
  mode_ = GraspMode::SlipAvoidance;
  return true;
}

bool SlipController::startPivoting() noexcept {
  if (!inContact()) return false;
  if (mode_ != GraspMode::Pivoting) ramping_ = true;
  mode_ = GraspMode::Pivoting;
  return true;
}

bool SlipController::release() noexcept {
  if (mode_ == GraspMode::Open) return true;
  mode_ = GraspMode::Releasing;
  return true;
}

void SlipController::open() noexcept {
  mode_ = GraspMode::Open;
  contact_ = false;
  ramping_ = false;
  integral_ = 0.0;
  last_force_ = 0.0;
  observer_.reset();
}

bool SlipController::apply(GraspCommand command, double value) noexcept {
  switch (command) {
    case GraspCommand::Open: open(); return true;
    case GraspCommand::Grasp: return grasp(value);
    case GraspCommand::Hold: return hold(value);
    case GraspCommand::SlipAvoidance: return startSlipAvoidance(false);
    case GraspCommand::SlipAvoidanceDynamic: return startSlipAvoidance(true);
    case GraspCommand::Pivot: return startPivoting();
    case GraspCommand::Release: return release();
  }
  return false;
}

const char* toString(GraspMode m) noexcept {
  switch (m) {
    case GraspMode::Open: return "open";
    case GraspMode::Grasping: return "grasping";
    case GraspMode::Holding: return "holding";
    case GraspMode::SlipAvoidance: return "slip_avoidance";
    case GraspMode::Pivoting: return "pivoting";
    case GraspMode::Releasing: return "releasing";
  }
  return "?";
}

const char* toString(ControlStatus s) noexcept {
  switch (s) {
    case ControlStatus::Ok: return "ok";
    case ControlStatus::Saturated: return "saturated";
    case ControlStatus::NonFiniteInput: return "non_finite_input";
    case ControlStatus::InvalidTimeStep: return "invalid_time_step";
    case ControlStatus::TimeStepTooLarge: return "time_step_too_large";
    case ControlStatus::ImplausibleWrench: return "implausible_wrench";
    case ControlStatus::ContactLost: return "contact_lost";
    case ControlStatus::NonFiniteResult: return "non_finite_result";
  }
  return "?";
}

}  // namespace pivotplan
