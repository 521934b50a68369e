// The collision limit: one velocity-damper row per pair of geometries closer than the
// influence distance (Faverjon and Tournassoud, ICRA 1987):
//   d(distance)/dt = n_W . (v_B - v_A) >= -gain / dt * (d - margin),
// v_A, v_B the velocities of the witness points (linear Jacobians at p_WA, p_WB). With the
// joints' acceleration limits a_i also no faster than the pair can still stop before its margin:
//   d(distance)/dt >= -brakingBound(d - margin, A, dt, gain),  A = sum_i |row_i| a_i [m/s^2],
// the most its dofs can slow the approach (joint_limits.hpp; the same bound keeps the joints
// off their position limits). This removes most hard stops (MotionResult::hard_stops), not all:
// a pair may come within the influence distance faster than the bound there, and A counts a
// rotation's lever at the witness point as braking, which a face-on contact does not get whole
// (the closest point moves along the face instead). A pair that
// starts a motion inside its margin but not in contact keeps the distance it had as its margin
// (it may not get closer), raised as it separates, until it leaves the margin.
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pivotplan/collision/collision_world.hpp"
#include "pivotplan/planner/qp_builder.hpp"
#include "pivotplan/planner/task.hpp"

namespace pivotplan {

struct CollisionLimitOptions {
  double security_margin = 0.015;  ///< Robot links vs the environment and each other [m].
  double object_margin = 0.005;    ///< The held object vs the environment [m].
  double damper_gain = 0.5;        ///< Fraction of (d - margin) one step may close [-].
};

/// One row the limit added, for reports (which pair binds).
struct CollisionRow {
  int pair = -1;        ///< Index into the pairs given to addRows.
  double margin = 0.0;  ///< [m]
};

class CollisionLimit {
 public:
  CollisionLimit(const RobotModel& model, const CollisionLimitOptions& options);
  /// Adds a row per pair (skipping those `skip` marks, pairs no free dof moves, and locked
  /// columns zeroed). Returns the number of rows added; `rows` (if given) gets what each is.
  /// `max_acceleration` (null: no braking bound): per dof, the acceleration limit a_i the
  /// approach speed is bounded by [rad/s^2 or m/s^2], inf where none.
  int addRows(const StepContext& ctx, const std::vector<DistancePair>& pairs,
              const std::vector<char>& skip, const Eigen::VectorXi& locked, QpBuilder& builder,
              std::vector<CollisionRow>* rows = nullptr,
              const Eigen::VectorXd* max_acceleration = nullptr);
  /// At the first step of a motion: pairs already inside their margin (0 < d < margin) get
  /// their current distance as margin (minus 1 mm of slack).
  void beginMotion(const std::vector<DistancePair>& pairs, const std::vector<char>& skip);
  /// The margin that applies to a pair [m] (the relaxed one of a pair that started inside).
  double margin(const DistancePair& p) const;

 private:
  double nominalMargin(const DistancePair& p) const;
  std::vector<std::pair<std::pair<int, int>, double>> relaxed_;  // (a, b) -> margin [m]
  CollisionLimitOptions options_;
  int object_body_ = -1;
  Eigen::Matrix<double, 3, Eigen::Dynamic> Ja_, Jb_;
  Eigen::RowVectorXd row_;
};

}  // namespace pivotplan
