// Tasks: soft goals of a planner step. Each task returns least-squares rows J qd ~= v on the
// joint velocities qd; the QP builder stacks them, weighted, into the objective.
#pragma once
#include <string>

#include <Eigen/Core>

#include "pivotplan/model/kinematics.hpp"
#include "pivotplan/model/robot_model.hpp"

namespace pivotplan {

/// What a task may read during a step: the model and the kinematics at the current q (FK done).
struct StepContext {
  const RobotModel& model;
  const KinematicsData& data;
  double dt;  ///< Step length [s].
};

/// A soft goal: rows() least-squares rows J qd ~= v, weighted by weight() in the objective.
class Task {
 public:
  virtual ~Task() = default;
  /// Number of rows (fixed for the task's life).
  virtual int rows() const = 0;
  /// Fill J (rows() x dof) and v (rows()) for the current configuration. Must not allocate.
  virtual void compute(const StepContext& ctx, Eigen::Ref<Eigen::MatrixXd> J,
                       Eigen::Ref<Eigen::VectorXd> v) = 0;
  /// True when the goal is reached within its tolerance (tasks that only regularize: true).
  virtual bool reached(const StepContext& ctx) const = 0;
  /// A scalar error for reports [m or rad].
  virtual double error(const StepContext& ctx) const = 0;
  virtual std::string name() const = 0;

  double weight = 1.0;  ///< Relative weight in the objective [-].
};

}  // namespace pivotplan
