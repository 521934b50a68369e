// The pivot constraint: the held object hangs vertical (grasp-point-to-CoG along gravity).
#pragma once
#include <Eigen/Core>

#include "pivotplan/model/kinematics.hpp"
#include "pivotplan/model/robot_model.hpp"
#include "pivotplan/planner/axis_align_task.hpp"

namespace pivotplan {

/// The pivot constraint: while an object is held, keep c = R_WO p_OCog (grasp point -> CoG)
/// aligned with gravity, i.e. drive acos(c.g / |c||g|) to 0. An AxisAlignTask on the object
/// frame with a_F = p_OCog / |p_OCog| and d_W = g / |g|, meant with a high weight.
AxisAlignTask makePivotVerticalTask(const RobotModel& model, const CartesianGains& gains,
                                    const Eigen::Vector3d& g_W = Eigen::Vector3d(0, 0, -9.81));

/// The angle between c = R_WO p_OCog and gravity at the current kinematics [rad].
double pivotVerticalityError(const RobotModel& model, const KinematicsData& data,
                             const Eigen::Vector3d& g_W = Eigen::Vector3d(0, 0, -9.81));

}  // namespace pivotplan
