#include "pivotplan/planner/qp_builder.hpp"

namespace pivotplan {

void QpBuilder::reset(int n, int max_rows) {
  if (n_ != n || A_full_.rows() < max_rows) {
    A_full_.resize(max_rows, n);
    lo_full_.resize(max_rows);
    hi_full_.resize(max_rows);
  }
  n_ = n;
  rows_ = 0;
  qp_.H.setZero(n, n);
  qp_.g.setZero(n);
  qp_.lb.setConstant(n, -std::numeric_limits<double>::infinity());
  qp_.ub.setConstant(n, std::numeric_limits<double>::infinity());
}

void QpBuilder::addTask(Task& task, const StepContext& ctx) {
  const int k = task.rows();
  if (Jbuf_.rows() < k || Jbuf_.cols() != n_) Jbuf_.resize(std::max<int>(k, 6), n_);
  if (vbuf_.size() < k) vbuf_.resize(std::max(k, 6));
  auto J = Jbuf_.topRows(k);
  auto v = vbuf_.head(k);
  task.compute(ctx, J, v);
  const double w = 2.0 * task.weight;
  qp_.H.noalias() += w * J.transpose() * J;
  qp_.g.noalias() -= w * J.transpose() * v;
}

void QpBuilder::addDamping(double damping, const Eigen::VectorXd& cost) {
  qp_.H.diagonal() += 2.0 * damping * cost;
}

bool QpBuilder::addRow(const Eigen::Ref<const Eigen::RowVectorXd>& a, double lo, double hi) {
  if (rows_ >= A_full_.rows()) return false;
  A_full_.row(rows_) = a;
  lo_full_[rows_] = lo;
  hi_full_[rows_] = hi;
  ++rows_;
  return true;
}

QpProblem& QpBuilder::finish() {
  qp_.A = A_full_.topRows(rows_);
  qp_.lbA = lo_full_.head(rows_);
  qp_.ubA = hi_full_.head(rows_);
  return qp_;
}

}  // namespace pivotplan
