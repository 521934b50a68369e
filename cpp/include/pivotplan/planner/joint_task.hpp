// Joint-position goals.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pivotplan/planner/task.hpp"

namespace pivotplan {

/// Drives joint positions toward targets (rows: one per listed dof), v = gain * error, capped.
class JointTask : public Task {
 public:
  /// dofs and targets [rad or m] of equal length; gain [1/s]; max_velocity [rad/s or m/s].
  JointTask(std::vector<int> dofs, Eigen::VectorXd targets, double gain = 4.0,
            double max_velocity = 1.0, double tolerance = 1e-3);
  int rows() const override { return static_cast<int>(dofs_.size()); }
  void compute(const StepContext& ctx, Eigen::Ref<Eigen::MatrixXd> J,
               Eigen::Ref<Eigen::VectorXd> v) override;
  bool reached(const StepContext& ctx) const override;
  double error(const StepContext& ctx) const override;
  std::string name() const override { return "joint"; }

 private:
  std::vector<int> dofs_;
  Eigen::VectorXd targets_;
  double gain_, max_velocity_, tolerance_;
};

class RobotModel;

/// A JointTask toward targets [rad or m] of the model's dofs, checked against the joint limits:
/// a target outside [lower, upper] is an InputError naming the joint; one within `margin`
/// [rad or m] of a limit (JointLimitsOptions::position_margin: the planner keeps every joint
/// that far inside) is moved to the margin, where the task can reach it.
std::shared_ptr<JointTask> makeJointGoal(const RobotModel& model, const std::vector<int>& dofs,
                                         const Eigen::VectorXd& targets, double margin);

}  // namespace pivotplan
