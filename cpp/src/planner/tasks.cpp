#include "pivotplan/planner/axis_align_task.hpp"
#include "pivotplan/planner/joint_task.hpp"
#include "pivotplan/planner/orientation_task.hpp"
#include "pivotplan/planner/pivot_task.hpp"
#include "pivotplan/planner/position_task.hpp"

#include <algorithm>
#include <cmath>

#include "pivotplan/common/error.hpp"
#include "pivotplan/model/robot_model.hpp"

namespace pivotplan {

namespace {
// Scale v so that its norm is at most cap.
inline Eigen::Vector3d capped(const Eigen::Vector3d& v, double cap) {
  const double n = v.norm();
  return n > cap ? Eigen::Vector3d(v * (cap / n)) : v;
}
// Rotation vector of R (axis * angle), robust near 0 and pi.
inline Eigen::Vector3d logMap(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}
void checkFinite(const Eigen::Ref<const Eigen::MatrixXd>& m, const char* what) {
  if (!m.allFinite()) throw InputError(std::string(what) + " is not finite");
}
// Two unit vectors spanning the plane normal to a (unit).
inline void normalBasis(const Eigen::Vector3d& a, Eigen::Vector3d& u, Eigen::Vector3d& w) {
  const Eigen::Vector3d t =
      std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  u = a.cross(t).normalized();
  w = a.cross(u);
}
}  // namespace

PositionTask::PositionTask(int frame, const Eigen::Vector3d& p_WGoal, const CartesianGains& gains,
                           const Eigen::Vector3d& p_FP)
    : frame_(frame), p_WGoal_(p_WGoal), p_FP_(p_FP), gains_(gains) {
  checkFinite(p_WGoal, "position goal");
  checkFinite(p_FP, "position task point");
}

void PositionTask::compute(const StepContext& ctx, Eigen::Ref<Eigen::MatrixXd> J,
                           Eigen::Ref<Eigen::VectorXd> v) {
  if (Jbuf_.cols() != ctx.model.dof()) Jbuf_.resize(6, ctx.model.dof());
  const Eigen::Vector3d p = ctx.data.X_WB[frame_] * p_FP_;
  pointJacobianWorld(ctx.model, ctx.data, frame_, p, Jbuf_);
  J = Jbuf_.topRows<3>();
  v = capped(gains_.gain * (p_WGoal_ - p), gains_.max_linear_velocity);
}

double PositionTask::error(const StepContext& ctx) const {
  return (p_WGoal_ - ctx.data.X_WB[frame_] * p_FP_).norm();
}
bool PositionTask::reached(const StepContext& ctx) const {
  return error(ctx) < gains_.position_tolerance;
}

OrientationTask::OrientationTask(int frame, const Eigen::Matrix3d& R_WGoal,
                                 const CartesianGains& gains)
    : frame_(frame), R_WGoal_(R_WGoal), gains_(gains) {
  checkFinite(R_WGoal, "orientation goal");
  if (!(R_WGoal.transpose() * R_WGoal).isApprox(Eigen::Matrix3d::Identity(), 1e-6))
    throw InputError("orientation goal is not a rotation matrix");
}

void OrientationTask::compute(const StepContext& ctx, Eigen::Ref<Eigen::MatrixXd> J,
                              Eigen::Ref<Eigen::VectorXd> v) {
  if (Jbuf_.cols() != ctx.model.dof()) Jbuf_.resize(6, ctx.model.dof());
  pointJacobianWorld(ctx.model, ctx.data, frame_, ctx.data.X_WB[frame_].translation(), Jbuf_);
  J = Jbuf_.bottomRows<3>();
  const Eigen::Matrix3d& R = ctx.data.X_WB[frame_].linear();
  v = capped(gains_.gain * logMap(R_WGoal_ * R.transpose()), gains_.max_angular_velocity);
}

double OrientationTask::error(const StepContext& ctx) const {
  return Eigen::AngleAxisd(R_WGoal_ * ctx.data.X_WB[frame_].linear().transpose()).angle();
}
bool OrientationTask::reached(const StepContext& ctx) const {
  return error(ctx) < gains_.angle_tolerance;
}

AxisAlignTask::AxisAlignTask(int frame, const Eigen::Vector3d& a_F, const Eigen::Vector3d& d_W,
                             const CartesianGains& gains, std::string label)
    : frame_(frame), gains_(gains), label_(std::move(label)) {
  checkFinite(a_F, "axis");
  checkFinite(d_W, "axis goal direction");
  if (!(a_F.norm() > 1e-9) || !(d_W.norm() > 1e-9))
    throw InputError("axis alignment: zero axis or direction");
  a_F_ = a_F.normalized();
  d_W_ = d_W.normalized();
}

void AxisAlignTask::compute(const StepContext& ctx, Eigen::Ref<Eigen::MatrixXd> J,
                            Eigen::Ref<Eigen::VectorXd> v) {
  if (Jbuf_.cols() != ctx.model.dof()) Jbuf_.resize(6, ctx.model.dof());
  pointJacobianWorld(ctx.model, ctx.data, frame_, ctx.data.X_WB[frame_].translation(), Jbuf_);
  const Eigen::Vector3d a = ctx.data.X_WB[frame_].linear() * a_F_;
  Eigen::Vector3d u, w;
  normalBasis(a, u, w);
  // d a / dt = omega x a; the rotation that takes a to d is about a x d, by the angle between.
  const double angle = std::atan2(a.cross(d_W_).norm(), a.dot(d_W_));
  Eigen::Vector3d axis = a.cross(d_W_);
  // Exactly opposite: any axis normal to a turns it; pick u.
  axis = axis.norm() > 1e-12 ? Eigen::Vector3d(axis.normalized()) : u;
  const Eigen::Vector3d omega = capped(gains_.gain * angle * axis, gains_.max_angular_velocity);
  J.row(0) = u.transpose() * Jbuf_.bottomRows<3>();
  J.row(1) = w.transpose() * Jbuf_.bottomRows<3>();
  v << u.dot(omega), w.dot(omega);
}

double AxisAlignTask::error(const StepContext& ctx) const {
  const Eigen::Vector3d a = ctx.data.X_WB[frame_].linear() * a_F_;
  return std::atan2(a.cross(d_W_).norm(), a.dot(d_W_));
}
bool AxisAlignTask::reached(const StepContext& ctx) const {
  return error(ctx) < gains_.angle_tolerance;
}

JointTask::JointTask(std::vector<int> dofs, Eigen::VectorXd targets, double gain,
                     double max_velocity, double tolerance)
    : dofs_(std::move(dofs)),
      targets_(std::move(targets)),
      gain_(gain),
      max_velocity_(max_velocity),
      tolerance_(tolerance) {
  if (static_cast<Eigen::Index>(dofs_.size()) != targets_.size())
    throw InputError("joint task: dofs and targets differ in length");
  checkFinite(targets_, "joint task targets");
  if (!(gain > 0) || !(max_velocity > 0) || !(tolerance > 0))
    throw InputError("joint task: gain, max_velocity and tolerance must be positive");
}

void JointTask::compute(const StepContext& ctx, Eigen::Ref<Eigen::MatrixXd> J,
                        Eigen::Ref<Eigen::VectorXd> v) {
  J.setZero();
  for (std::size_t i = 0; i < dofs_.size(); ++i) {
    J(i, dofs_[i]) = 1.0;
    const double e = targets_[i] - ctx.data.q[dofs_[i]];
    v[i] = std::clamp(gain_ * e, -max_velocity_, max_velocity_);
  }
}

std::shared_ptr<JointTask> makeJointGoal(const RobotModel& model, const std::vector<int>& dofs,
                                         const Eigen::VectorXd& targets, double margin) {
  if (static_cast<Eigen::Index>(dofs.size()) != targets.size())
    throw InputError("joint goal: dofs and targets differ in length");
  Eigen::VectorXd reachable = targets;
  for (std::size_t i = 0; i < dofs.size(); ++i) {
    if (dofs[i] < 0 || dofs[i] >= model.dof()) throw InputError("joint goal: dof out of range");
    const JointInfo& j = model.joints()[dofs[i]];
    const double x = targets[static_cast<Eigen::Index>(i)];
    if (!std::isfinite(x))
      throw InputError("joint goal: joint '" + j.name + "': target is not finite");
    if (!std::isfinite(j.lower) && !std::isfinite(j.upper)) continue;  // continuous
    if (x < j.lower || x > j.upper)
      throw InputError("joint goal: joint '" + j.name + "': target " + formatNumber(x) +
                       " is outside its limits [" + formatNumber(j.lower) + ", " +
                       formatNumber(j.upper) + "]");
    const double lo = j.lower + margin, hi = j.upper - margin;
    reachable[static_cast<Eigen::Index>(i)] = lo <= hi ? std::clamp(x, lo, hi) : 0.5 * (lo + hi);
  }
  return std::make_shared<JointTask>(dofs, reachable);
}

double JointTask::error(const StepContext& ctx) const {
  double e = 0.0;
  for (std::size_t i = 0; i < dofs_.size(); ++i)
    e = std::max(e, std::abs(targets_[i] - ctx.data.q[dofs_[i]]));
  return e;
}
bool JointTask::reached(const StepContext& ctx) const { return error(ctx) < tolerance_; }

AxisAlignTask makePivotVerticalTask(const RobotModel& model, const CartesianGains& gains,
                                    const Eigen::Vector3d& g_W) {
  const ObjectModel& o = model.object();
  if (!(o.p_OCog.norm() > 1e-6))
    throw InputError("pivot constraint: the object's CoG coincides with the grasp point");
  return AxisAlignTask(model.objectBody(), o.p_OCog, g_W, gains, "pivot_vertical");
}

double pivotVerticalityError(const RobotModel& model, const KinematicsData& data,
                             const Eigen::Vector3d& g_W) {
  if (!model.hasObject()) return 0.0;
  const Eigen::Vector3d c = data.X_WB[model.objectBody()].linear() * model.object().p_OCog;
  return std::atan2(c.cross(g_W).norm(), c.dot(g_W));
}

}  // namespace pivotplan
