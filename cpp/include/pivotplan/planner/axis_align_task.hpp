// Aligning an axis of a frame with a world direction, free about the axis.
#pragma once
#include <string>

#include <Eigen/Core>

#include "pivotplan/planner/cartesian_gains.hpp"
#include "pivotplan/planner/task.hpp"

namespace pivotplan {

/// Aligns axis a_F of frame F with the world direction d_W (2 rows: the angular velocity
/// normal to the axis, v = gain * a_W x d_W, capped); the rotation about the axis stays free.
/// Used for free pivot angles (the closing axis is constrained, the angle about it is not) and
/// for the pivot's verticality (the grasp-point-to-CoG direction aligned with gravity).
class AxisAlignTask : public Task {
 public:
  AxisAlignTask(int frame, const Eigen::Vector3d& a_F, const Eigen::Vector3d& d_W,
                const CartesianGains& gains = {}, std::string label = "axis");
  int rows() const override { return 2; }
  void compute(const StepContext& ctx, Eigen::Ref<Eigen::MatrixXd> J,
               Eigen::Ref<Eigen::VectorXd> v) override;
  bool reached(const StepContext& ctx) const override;
  /// The angle between the axis and the direction [rad].
  double error(const StepContext& ctx) const override;
  std::string name() const override { return label_; }

 private:
  int frame_;
  Eigen::Vector3d a_F_, d_W_;
  CartesianGains gains_;
  std::string label_;
  Matrix6Xd Jbuf_;
};

}  // namespace pivotplan
