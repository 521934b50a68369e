#include "pivotplan/planner/collision_limit.hpp"

#include <cmath>
#include <limits>

#include "pivotplan/model/kinematics.hpp"
#include "pivotplan/planner/joint_limits.hpp"

namespace pivotplan {

CollisionLimit::CollisionLimit(const RobotModel& model, const CollisionLimitOptions& options)
    : options_(options),
      object_body_(model.objectBody()),
      Ja_(3, model.dof()),
      Jb_(3, model.dof()),
      row_(model.dof()) {}

double CollisionLimit::nominalMargin(const DistancePair& p) const {
  const bool object_pair =
      object_body_ >= 0 && (p.body_a == object_body_ || p.body_b == object_body_);
  return object_pair && p.body_b < 0 ? options_.object_margin : options_.security_margin;
}

void CollisionLimit::beginMotion(const std::vector<DistancePair>& pairs,
                                 const std::vector<char>& skip) {
  relaxed_.clear();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const DistancePair& p = pairs[k];
    if ((skip.empty() || !skip[k]) && p.distance > 0.0 && p.distance < nominalMargin(p))
      relaxed_.push_back({{p.a, p.b}, std::max(0.0, p.distance - 1e-3)});
  }
}

double CollisionLimit::margin(const DistancePair& p) const {
  const double m = nominalMargin(p);
  for (const auto& [key, r] : relaxed_)
    if (key.first == p.a && key.second == p.b) return std::min(m, std::max(r, 0.0));
  return m;
}

int CollisionLimit::addRows(const StepContext& ctx, const std::vector<DistancePair>& pairs,
                            const std::vector<char>& skip, const Eigen::VectorXi& locked,
                            QpBuilder& builder, std::vector<CollisionRow>* rows,
                            const Eigen::VectorXd* max_acceleration) {
  const int n = ctx.model.dof();
  int added = 0;
  if (rows) rows->clear();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (!skip.empty() && skip[k]) continue;
    const DistancePair& p = pairs[k];
    linearJacobianWorld(ctx.model, ctx.data, p.body_a, p.p_WA, Ja_);
    row_ = -(p.n_W.transpose() * Ja_);
    if (p.body_b >= 0) {
      linearJacobianWorld(ctx.model, ctx.data, p.body_b, p.p_WB, Jb_);
      row_ += p.n_W.transpose() * Jb_;
    }
    for (int i = 0; i < n; ++i)
      if (locked.size() == n && locked[i]) row_[i] = 0.0;  // a locked dof cannot help
    if (row_.squaredNorm() < 1e-18) continue;              // no free dof moves this pair
    for (auto& [key, r] : relaxed_)  // a relaxed pair's margin rises as it separates
      if (key.first == p.a && key.second == p.b) r = std::max(r, p.distance - 1e-3);
    const double m = margin(p);
    double lo = -options_.damper_gain / ctx.dt * (p.distance - m);
    if (max_acceleration) {  // the most this pair's dofs can slow its approach [m/s^2]
      double a = 0.0;        // sum |row_i| a_i over the dofs that move the pair (0 * inf is not 0)
      for (int i = 0; i < n; ++i)
        if (row_[i] != 0.0) a += std::abs(row_[i]) * (*max_acceleration)[i];
      lo = std::max(lo, -brakingBound(p.distance - m, a, ctx.dt, options_.damper_gain));
    }
    if (!builder.addRow(row_, lo, std::numeric_limits<double>::infinity())) break;
    if (rows) rows->push_back({static_cast<int>(k), m});
    ++added;
  }
  return added;
}

}  // namespace pivotplan
