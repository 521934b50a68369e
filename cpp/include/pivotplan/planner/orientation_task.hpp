// A Cartesian orientation goal of a frame.
#pragma once
#include <string>

#include <Eigen/Core>

#include "pivotplan/planner/cartesian_gains.hpp"
#include "pivotplan/planner/task.hpp"

namespace pivotplan {

/// Drives the orientation of F to R_WGoal: 3 rows on the angular velocity,
/// v = gain * log(R_WGoal R_WF^T), capped.
class OrientationTask : public Task {
 public:
  OrientationTask(int frame, const Eigen::Matrix3d& R_WGoal, const CartesianGains& gains = {});
  int rows() const override { return 3; }
  void compute(const StepContext& ctx, Eigen::Ref<Eigen::MatrixXd> J,
               Eigen::Ref<Eigen::VectorXd> v) override;
  bool reached(const StepContext& ctx) const override;
  double error(const StepContext& ctx) const override;
  std::string name() const override { return "orientation"; }

 private:
  int frame_;
  Eigen::Matrix3d R_WGoal_;
  CartesianGains gains_;
  Matrix6Xd Jbuf_;
};

}  // namespace pivotplan
