// A gripper (tool frame T) motion as a time series: poses X_WT with the linear acceleration of
// T's origin and T's angular velocity and acceleration, all in W. Built from scripted profiles
// or from any pose sequence (e.g. a planned trajectory through the robot's forward kinematics)
// by finite differences.
#pragma once
#include <vector>

#include <Eigen/Geometry>

namespace pivotplan {

/// One sample of the tool motion.
struct ToolMotionSample {
  double t = 0.0;                                          ///< time [s]
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();  ///< pose of T in W [m]
  Eigen::Vector3d a_WT = Eigen::Vector3d::Zero();   ///< acceleration of T's origin in W [m/s^2]
  Eigen::Vector3d w_WT = Eigen::Vector3d::Zero();   ///< angular velocity of T in W [rad/s]
  Eigen::Vector3d dw_WT = Eigen::Vector3d::Zero();  ///< angular acceleration of T in W [rad/s^2]
};

/// Piecewise-linear (slerp for the rotation) interpolation of samples; held constant outside
/// [t_first, t_last].
class ToolMotion {
 public:
  /// Samples with strictly increasing t (throws InputError naming samples[i].t otherwise, or
  /// a non-finite entry).
  explicit ToolMotion(std::vector<ToolMotionSample> samples);
  /// Poses only: velocities and accelerations by central finite differences, zero at the end
  /// samples: the tool is at rest there, as it is before and after the motion (sample() holds
  /// the ends). Poses that start or end moving therefore make a velocity step, which shows as
  /// an acceleration of about +-v / h at the samples next to the ends.
  static ToolMotion fromPoses(const std::vector<double>& t,
                              const std::vector<Eigen::Isometry3d>& X_WT);
  /// The motion held still at one pose.
  static ToolMotion stationary(const Eigen::Isometry3d& X_WT);

  ToolMotionSample sample(double t) const noexcept;
  double startTime() const noexcept { return s_.front().t; }
  double endTime() const noexcept { return s_.back().t; }
  const std::vector<ToolMotionSample>& samples() const noexcept { return s_; }

 private:
  std::vector<ToolMotionSample> s_;
};

}  // namespace pivotplan
