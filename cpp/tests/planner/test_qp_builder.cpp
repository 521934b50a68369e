// The QP builder against the cost it claims to build (qp_builder.hpp):
//   c(qd) = sum_i w_i |J_i qd - v_i|^2 + damping sum_j cost_j qd_j^2
// is, for every qd, 1/2 qd' H qd + g' qd + sum_i w_i |v_i|^2; its gradient H qd + g equals
// central finite differences of c; and the QP's unconstrained minimizer -H^-1 g equals the
// least-squares solution of the stacked, square-root-weighted rows, found by a QR of its own.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include "pivotplan/model/kinematics.hpp"
#include "pivotplan/planner/qp_builder.hpp"
#include "planner_test_util.hpp"

using namespace pivotplan;

namespace {

// A task with fixed rows: J qd ~= v.
class FixedTask : public Task {
 public:
  FixedTask(Eigen::MatrixXd J, Eigen::VectorXd v, double w) : J_(std::move(J)), v_(std::move(v)) {
    weight = w;
  }
  int rows() const override { return static_cast<int>(J_.rows()); }
  void compute(const StepContext&, Eigen::Ref<Eigen::MatrixXd> J,
               Eigen::Ref<Eigen::VectorXd> v) override {
    J = J_;
    v = v_;
  }
  bool reached(const StepContext&) const override { return false; }
  double error(const StepContext&) const override { return 0.0; }
  std::string name() const override { return "fixed"; }
  const Eigen::MatrixXd& J() const { return J_; }
  const Eigen::VectorXd& v() const { return v_; }

 private:
  Eigen::MatrixXd J_;
  Eigen::VectorXd v_;
};

struct Problem {
  std::vector<FixedTask> tasks;
  Eigen::VectorXd cost;
  double damping = 0.0;

  double objective(const Eigen::VectorXd& qd) const {
    double c = damping * cost.dot(qd.cwiseAbs2());
    for (const FixedTask& t : tasks) c += t.weight * (t.J() * qd - t.v()).squaredNorm();
    return c;
  }
  double constant() const {
    double c = 0.0;
    for (const FixedTask& t : tasks) c += t.weight * t.v().squaredNorm();
    return c;
  }
};

Problem randomProblem(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), w(0.1, 10.0), pos(0.5, 2.0);
  auto mat = [&](int r, int c) {
    Eigen::MatrixXd m(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) m(i, j) = u(rng);
    return m;
  };
  Problem p;
  for (int k : {3, 6, 1}) p.tasks.emplace_back(mat(k, n), mat(k, 1).col(0), w(rng));
  p.cost.resize(n);
  for (int j = 0; j < n; ++j) p.cost[j] = pos(rng);
  p.damping = 0.05;
  return p;
}

void build(QpBuilder& b, Problem& p, const StepContext& ctx, int n) {
  b.reset(n, 4);
  for (FixedTask& t : p.tasks) b.addTask(t, ctx);
  b.addDamping(p.damping, p.cost);
}

}  // namespace

TEST(QpBuilder, BuildsTheWeightedLeastSquaresCostItsGradientAndMinimizer) {
  const RobotModel m = test::robot();
  KinematicsData d(m);
  const StepContext ctx{m, d, 0.05};
  const int n = m.dof();
  std::mt19937 rng(11);
  QpBuilder builder;  // reused across "steps", as the planner does
  for (int trial = 0; trial < 4; ++trial) {
    Problem p = randomProblem(n, rng);
    build(builder, p, ctx, n);
    const QpProblem& qp = builder.finish();
    ASSERT_EQ(qp.H.rows(), n);
    EXPECT_LT((qp.H - qp.H.transpose()).norm(), 1e-12);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int k = 0; k < 5; ++k) {
      Eigen::VectorXd qd(n);
      for (int i = 0; i < n; ++i) qd[i] = normal(rng);
      // The quadratic form is the cost up to its constant.
      const double quad = 0.5 * qd.dot(qp.H * qd) + qp.g.dot(qd) + p.constant();
      EXPECT_NEAR(quad, p.objective(qd), 1e-10 * (1.0 + p.objective(qd)));
      // Its gradient against central differences of the cost.
      const double h = 1e-6;
      Eigen::VectorXd fd(n);
      for (int i = 0; i < n; ++i) {
        Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
        e[i] = h;
        fd[i] = (p.objective(qd + e) - p.objective(qd - e)) / (2 * h);
      }
      EXPECT_LT((qp.H * qd + qp.g - fd).norm(), 1e-6 * (1.0 + fd.norm()));
    }
    // The minimizer, against the stacked rows sqrt(w_i) J_i ~= sqrt(w_i) v_i and
    // sqrt(damping cost_j) qd_j ~= 0 solved by QR.
    int rows = n;
    for (const FixedTask& t : p.tasks) rows += t.rows();
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(rows, n);
    Eigen::VectorXd r = Eigen::VectorXd::Zero(rows);
    int at = 0;
    for (const FixedTask& t : p.tasks) {
      S.middleRows(at, t.rows()) = std::sqrt(t.weight) * t.J();
      r.segment(at, t.rows()) = std::sqrt(t.weight) * t.v();
      at += t.rows();
    }
    S.bottomRows(n) = (p.damping * p.cost).cwiseSqrt().asDiagonal();
    const Eigen::VectorXd qd_ls = S.colPivHouseholderQr().solve(r);
    const Eigen::VectorXd qd_qp = qp.H.llt().solve(-qp.g);
    EXPECT_LT((qd_qp - qd_ls).norm(), 1e-9 * (1.0 + qd_ls.norm()));
  }
}

TEST(QpBuilder, RowsAreKeptInOrderTrimmedAndBoundedByCapacity) {
  const RobotModel m = test::robot();
  const int n = m.dof();
  QpBuilder builder;
  builder.reset(n, 2);
  const Eigen::RowVectorXd a1 = Eigen::RowVectorXd::LinSpaced(n, 1.0, 2.0);
  const Eigen::RowVectorXd a2 = -a1;
  EXPECT_TRUE(builder.addRow(a1, -1.0, 2.0));
  EXPECT_TRUE(builder.addRow(a2, -3.0, std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(builder.addRow(a1, 0.0, 0.0));  // capacity 2
  const QpProblem& qp = builder.finish();
  ASSERT_EQ(qp.A.rows(), 2);
  EXPECT_EQ(qp.A.row(0), a1);
  EXPECT_EQ(qp.A.row(1), a2);
  EXPECT_EQ(qp.lbA[0], -1.0);
  EXPECT_EQ(qp.ubA[0], 2.0);
  EXPECT_EQ(qp.lbA[1], -3.0);
  // A new step starts empty: no rows, zero cost, unbounded variables.
  builder.reset(n, 2);
  EXPECT_TRUE(builder.addRow(a2, 0.0, 1.0));
  const QpProblem& qp2 = builder.finish();
  ASSERT_EQ(qp2.A.rows(), 1);
  EXPECT_EQ(qp2.A.row(0), a2);
  EXPECT_EQ(qp2.H.norm(), 0.0);
  EXPECT_EQ(qp2.g.norm(), 0.0);
  EXPECT_TRUE(std::isinf(qp2.lb.maxCoeff()) && qp2.lb.maxCoeff() < 0);
  EXPECT_TRUE(std::isinf(qp2.ub.minCoeff()) && qp2.ub.minCoeff() > 0);
}
