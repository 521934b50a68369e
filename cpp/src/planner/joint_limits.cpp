#include "pivotplan/planner/joint_limits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pivotplan {

void JointVelocityLimit::apply(const StepContext& ctx, Eigen::Ref<Eigen::VectorXd> lb,
                               Eigen::Ref<Eigen::VectorXd> ub) const {
  const auto& joints = ctx.model.joints();
  for (int i = 0; i < ctx.model.dof(); ++i) {
    const double vmax = velocity_scale * joints[i].velocity_limit;
    lb[i] = std::max(lb[i], -vmax);
    ub[i] = std::min(ub[i], vmax);
  }
}

void AccelerationLimit::apply(const StepContext& ctx, const Eigen::VectorXd& qd_prev,
                              Eigen::Ref<Eigen::VectorXd> lb, Eigen::Ref<Eigen::VectorXd> ub,
                              double braking_scale) const {
  if (qd_prev.size() != ctx.model.dof()) return;
  for (int i = 0; i < ctx.model.dof(); ++i) {
    const double a = acceleration(ctx.model, i);
    if (!std::isfinite(a)) continue;
    // within reach of the previous velocity
    const double v = qd_prev[i], step = a * ctx.dt;
    double lo = v - step, hi = v + step;
    if (braking_scale > 1.0) {  // slowing toward 0 by up to braking_scale steps, no further
      lo = std::min(lo, std::max(v - braking_scale * step, 0.0));
      hi = std::max(hi, std::min(v + braking_scale * step, 0.0));
    }
    lb[i] = std::max(lb[i], lo);
    ub[i] = std::min(ub[i], hi);
  }
}

double AccelerationLimit::acceleration(const RobotModel& model, int dof) const {
  const double a = model.isBaseDof(dof) ? max_base_acceleration : max_acceleration;
  return a > 0 && std::isfinite(a) ? a : std::numeric_limits<double>::infinity();
}

bool AccelerationLimit::canStop(const StepContext& ctx, const Eigen::VectorXd& qd) const {
  for (int i = 0; i < qd.size(); ++i)
    if (std::abs(qd[i]) > acceleration(ctx.model, i) * ctx.dt * (1 + 1e-9)) return false;
  return true;
}

namespace {
// The largest speed [rad/s or m/s] from which steps of dt [s], each slowing by a dt, stop
// within `room` [rad or m]: v^2 / (2 a) + v dt / 2 = room. One step from v = stoppingSpeed(x)
// leaves x - v dt, whose stopping speed is exactly v - a dt.
double stoppingSpeed(double room, double a, double dt) {
  if (!(room > 0)) return 0.0;
  return a * (std::sqrt(0.25 * dt * dt + 2.0 * room / a) - 0.5 * dt);
}
}  // namespace

// The speed bound toward a limit `room` [rad or m] away that lets the joint brake at a
// [rad/s^2 or m/s^2] at most, together with the damper gain room / dt. The damper slows by
// gain v per step, within a dt below v* = a dt / gain, where room r* = v* dt / gain. Above r*
// the bound is the stopping speed of room - r* + v*^2 / (2a): the joint brakes at a and enters
// r* below v* (0.78 v* at gain 0.5), where the damper alone binds. (Checked by stepping: at
// the bound, braking within a dt is always feasible, for gains 0.01-1; test_joint_limits.)
double brakingBound(double room, double a, double dt, double gain) {
  if (!std::isfinite(a) || !(gain > 0)) return std::numeric_limits<double>::infinity();
  const double v_star = a * dt / gain, r_star = v_star * dt / gain;
  if (room <= r_star) return std::numeric_limits<double>::infinity();
  return stoppingSpeed(room - r_star + v_star * v_star / (2.0 * a), a, dt);
}

void JointPositionLimit::apply(const StepContext& ctx, Eigen::Ref<Eigen::VectorXd> lb,
                               Eigen::Ref<Eigen::VectorXd> ub,
                               const AccelerationLimit* braking) const {
  const auto& joints = ctx.model.joints();
  for (int i = 0; i < ctx.model.dof(); ++i) {
    const JointInfo& j = joints[i];
    if (!std::isfinite(j.lower)) continue;
    const double q = ctx.data.q[i];
    const double vmax = velocity_scale * j.velocity_limit;
    const double room_lo = q - (j.lower + position_margin), room_hi = j.upper - position_margin - q;
    double dlo = -position_gain * room_lo / ctx.dt, dhi = position_gain * room_hi / ctx.dt;
    if (braking) {  // slow enough to stop before the limit at the allowed deceleration
      const double a = braking->acceleration(ctx.model, i);
      dlo = std::max(dlo, -brakingBound(room_lo, a, ctx.dt, position_gain));
      dhi = std::min(dhi, brakingBound(room_hi, a, ctx.dt, position_gain));
    }
    // Outside the limits the damper moves the joint back inside, at most at the velocity limit.
    dlo = std::clamp(dlo, -vmax, vmax);
    dhi = std::clamp(dhi, -vmax, vmax);
    if (dlo > dhi) {  // a range narrower than the margins: its middle
      lb[i] = ub[i] = 0.5 * (dlo + dhi);
      continue;
    }
    // The damper wins where it disagrees with the other bounds: the joint brakes harder.
    if (lb[i] > dhi) {
      lb[i] = ub[i] = dhi;
    } else if (ub[i] < dlo) {
      lb[i] = ub[i] = dlo;
    } else {
      lb[i] = std::max(lb[i], dlo);
      ub[i] = std::min(ub[i], dhi);
    }
  }
}

void jointVelocityBounds(const StepContext& ctx, const JointLimitsOptions& options,
                         const Eigen::VectorXi& locked, Eigen::Ref<Eigen::VectorXd> lb,
                         Eigen::Ref<Eigen::VectorXd> ub, const Eigen::VectorXd& qd_prev,
                         double braking_scale) {
  const double inf = std::numeric_limits<double>::infinity();
  lb.setConstant(-inf);
  ub.setConstant(inf);
  JointVelocityLimit{options.velocity_scale}.apply(ctx, lb, ub);
  const AccelerationLimit accel{options.max_acceleration, options.max_base_acceleration};
  accel.apply(ctx, qd_prev, lb, ub, braking_scale);
  JointPositionLimit{options.position_gain, options.position_margin, options.velocity_scale}.apply(
      ctx, lb, ub, qd_prev.size() == ctx.model.dof() ? &accel : nullptr);
  if (locked.size() == ctx.model.dof())
    for (int i = 0; i < ctx.model.dof(); ++i)
      if (locked[i]) lb[i] = ub[i] = 0.0;
}

}  // namespace pivotplan
