// A Cartesian position goal of a point on a frame (a link, the tool, the held object).
#pragma once
#include <string>

#include <Eigen/Core>

#include "pivotplan/planner/cartesian_gains.hpp"
#include "pivotplan/planner/task.hpp"

namespace pivotplan {

/// Drives point P of frame F (p_FP in F) to p_WGoal: 3 rows, v = gain * error, capped.
class PositionTask : public Task {
 public:
  PositionTask(int frame, const Eigen::Vector3d& p_WGoal, const CartesianGains& gains = {},
               const Eigen::Vector3d& p_FP = Eigen::Vector3d::Zero());
  int rows() const override { return 3; }
  void compute(const StepContext& ctx, Eigen::Ref<Eigen::MatrixXd> J,
               Eigen::Ref<Eigen::VectorXd> v) override;
  bool reached(const StepContext& ctx) const override;
  double error(const StepContext& ctx) const override;
  std::string name() const override { return "position"; }
  void setGoal(const Eigen::Vector3d& p_WGoal) { p_WGoal_ = p_WGoal; }
  const Eigen::Vector3d& goal() const { return p_WGoal_; }

 private:
  int frame_;
  Eigen::Vector3d p_WGoal_, p_FP_;
  CartesianGains gains_;
  Matrix6Xd Jbuf_;
};

}  // namespace pivotplan
