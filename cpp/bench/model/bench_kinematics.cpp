// FK of all links plus Jacobians of 10 frames for the default robot with an object (10 dofs),
// against KDL's ChainFkSolverPos_recursive + ChainJntToJacSolver per frame. Prints JSON.
#include <cstdio>
#include <string>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include "../bench_util.hpp"
#include "pivotplan/model/default_robot.hpp"
#include "pivotplan/model/kinematics.hpp"

using namespace pivotplan;

int main(int argc, char** argv) {
  const std::string urdf =
      argc > 1 ? argv[1] : std::string(PIVOTPLAN_DATA_DIR) + "/urdf/donbot.urdf";
  RobotModel model = DefaultRobot::load(urdf);
  ObjectModel o;
  o.mass = 0.5;
  o.mu = 0.5;
  o.p_OCog = Eigen::Vector3d(0, 0, 0.08);
  o.shape = Shape::box(0.06, 0.06, 0.16);
  model.attachObject(o);
  KinematicsData data(model);
  Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(model.dof(), 0.1, 1.0);
  Matrix6Xd J(6, model.dof());
  // the 10 frames of the planner's typical step: the moving links, the tool and the object
  const char* names[10] = {"base_link",    "shoulder_link", "upper_arm_link", "forearm_link",
                           "wrist_1_link", "wrist_2_link",  "wrist_3_link",   "gripper_base_link",
                           "tool_frame",   "object"};
  int frames[10];
  for (int i = 0; i < 10; ++i) frames[i] = model.bodyIndex(names[i]);

  const double fk_us = bench::medianMicros([&] {
    q[3] += 1e-9;
    forwardKinematics(model, data, q);
    bench::doNotOptimize(data.X_WB.back());
  });
  const double fk_jac_us = bench::medianMicros([&] {
    q[3] += 1e-9;
    forwardKinematics(model, data, q);
    for (int f : frames) {
      pointJacobian(model, data, f, Eigen::Vector3d::Zero(), J);
      bench::doNotOptimize(J(0, 0));
    }
  });

  // KDL reference: chain up to the tool frame plus the pivot as one more segment.
  KDL::Tree tree;
  kdl_parser::treeFromString(model.urdf(), tree);
  KDL::Chain chain;
  tree.getChain(DefaultRobot::kRoot, DefaultRobot::kTip, chain);
  chain.addSegment(KDL::Segment("object", KDL::Joint(KDL::Joint::RotX)));
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac(chain);
  KDL::JntArray qk(chain.getNrOfJoints());
  for (unsigned i = 0; i < qk.rows(); ++i) qk(i) = q[i];
  KDL::Jacobian Jk(chain.getNrOfJoints());
  KDL::Frame F;
  const int nseg = static_cast<int>(chain.getNrOfSegments());
  const double kdl_us = bench::medianMicros(
      [&] {
        qk(3) += 1e-9;
        for (int s = 0; s < nseg; ++s) fk.JntToCart(qk, F, s + 1);  // every link
        // Jacobians of 10 frames along the chain
        for (int k = 0; k < 10; ++k) jac.JntToJac(qk, Jk, nseg - k * nseg / 10);
        bench::doNotOptimize(Jk(0, 0));
      },
      300, 9);

  std::printf(
      "{\"benchmark\": \"kinematics\", \"dof\": %d, \"bodies\": %d, "
      "\"fk_all_links_us\": %.3f, \"fk_all_links_plus_10_jacobians_us\": %.3f, "
      "\"kdl_fk_all_links_plus_10_jacobians_us\": %.3f, \"target_us\": 5.0}\n",
      model.dof(), model.numBodies(), fk_us, fk_jac_us, kdl_us);
  return 0;
}
