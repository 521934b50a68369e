// forwardKinematics and the Jacobians must not allocate once the KinematicsData exists.
#include <gtest/gtest.h>

#include "../common/allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

#include "pivotplan/model/kinematics.hpp"
#include "test_util.hpp"

using namespace pivotplan;

TEST(KinematicsNoAlloc, ForwardKinematicsAndJacobians) {
  RobotModel model = test::defaultRobot();
  model.attachObject(test::testObject());
  KinematicsData data(model);
  Matrix6Xd J(6, model.dof());
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jv(3, model.dof());
  Eigen::VectorXd q = Eigen::VectorXd::Constant(model.dof(), 0.3);
  forwardKinematics(model, data, q);  // warm up
  const long before = test::g_allocations.load();
  for (int i = 0; i < 100; ++i) {
    q[0] += 0.01;
    forwardKinematics(model, data, q);
    for (int b = 0; b < model.numBodies(); ++b) {
      pointJacobian(model, data, b, Eigen::Vector3d(0.1, 0, 0), J);
      linearJacobianWorld(model, data, b, Eigen::Vector3d(1, 0, 0), Jv);
    }
  }
  EXPECT_EQ(test::g_allocations.load() - before, 0);
}
