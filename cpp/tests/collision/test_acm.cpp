// The allowed-collision matrix of the default robot.
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "../common/expect_input_error.hpp"

#include "pivotplan/collision/allowed_collision_matrix.hpp"
#include "pivotplan/collision/collision_world.hpp"
#include "pivotplan/common/error.hpp"
#include "pivotplan/model/default_robot.hpp"
#include "test_util.hpp"

using namespace pivotplan;
using namespace pivotplan::test;
using Reason = AllowedCollisionMatrix::Reason;

namespace {
RobotModel donbot() {
  return DefaultRobot::load(std::string(PIVOTPLAN_DATA_DIR) + "/urdf/donbot.urdf");
}
AcmOptions fewSamples(std::uint64_t seed = 3) {
  AcmOptions o;
  o.samples = 400;
  o.seed = seed;
  return o;
}
Reason reasonOf(const AllowedCollisionMatrix& acm, const std::string& a, const std::string& b) {
  Reason r = Reason::Disallowed;
  EXPECT_TRUE(acm.find(a, b, &r)) << a << " " << b;
  return r;
}
}  // namespace

TEST(Acm, AdjacentAllowedCollidingPairsChecked) {
  const RobotModel model = donbot();
  const auto acm = AllowedCollisionMatrix::compute(model, fewSamples());
  // One joint between them.
  EXPECT_EQ(reasonOf(acm, "shoulder_link", "upper_arm_link"), Reason::Adjacent);
  EXPECT_EQ(reasonOf(acm, "forearm_link", "upper_arm_link"), Reason::Adjacent);
  EXPECT_EQ(reasonOf(acm, "wrist_3_link", "gripper_base_link"), Reason::Adjacent);  // via tool0
  // Through geometry-less fixed links: arm mount -> ur_base_link -(shoulder_pan)-> shoulder.
  EXPECT_EQ(reasonOf(acm, "arm_mount_link", "shoulder_link"), Reason::Adjacent);
  // Rigidly connected (frozen finger joints, fixed mount joint).
  EXPECT_EQ(reasonOf(acm, "gripper_base_link", "gripper_left_finger_link"), Reason::Adjacent);
  EXPECT_EQ(reasonOf(acm, "base_link", "arm_mount_link"), Reason::Adjacent);
  EXPECT_TRUE(acm.isAllowed("gripper_left_finger_link", "gripper_right_finger_link"));
  // Pairs that can collide are checked.
  EXPECT_FALSE(acm.isAllowed("forearm_link", "base_link"));
  EXPECT_FALSE(acm.isAllowed("gripper_base_link", "base_link"));
  EXPECT_FALSE(acm.isAllowed("gripper_left_finger_link", "base_link"));
  EXPECT_FALSE(acm.isAllowed("wrist_2_link", "upper_arm_link") &&
               acm.isAllowed("wrist_3_link", "upper_arm_link") &&
               acm.isAllowed("gripper_base_link", "upper_arm_link"));
  // ... and the world checks them.
  CollisionWorld world(model, acm);
  const int forearm = world.geometryIndex("forearm_link/1");
  const int base = world.geometryIndex("base_link/0");
  const int shoulder = world.geometryIndex("shoulder_link/0");
  const int upper = world.geometryIndex("upper_arm_link/0");
  EXPECT_TRUE(world.isPairChecked(forearm, base));
  EXPECT_FALSE(world.isPairChecked(shoulder, upper));

  // The forearm-base pair is reported within an influence distance covering it.
  KinematicsData data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
  forwardKinematics(model, data, q);
  world.update(data);
  const DistancePair fp = world.pairDistance(forearm, base);
  std::vector<DistancePair> pairs;
  world.computeDistances(std::max(0.05, fp.distance + 0.05), pairs);
  bool found = false;
  for (const auto& p : pairs)
    found |= (p.a == std::min(forearm, base) && p.b == std::max(forearm, base));
  EXPECT_TRUE(found);
  for (const auto& p : pairs) EXPECT_TRUE(world.isPairChecked(p.a, p.b));
  for (const auto& p : pairs)
    EXPECT_FALSE(acm.isAllowed(model.body(p.body_a).name, model.body(p.body_b).name));
}

TEST(Acm, NeverPairsNeverCollideOnFreshSamples) {
  // The "never" entries hold on samples other than those they were computed from (seed 3 vs
  // 11): a sanity check of the sampling, not a proof.
  const RobotModel model = donbot();
  const auto acm = AllowedCollisionMatrix::compute(model, fewSamples(3));
  const auto other = AllowedCollisionMatrix::compute(model, fewSamples(11));
  int never = 0;
  for (const auto& e : acm.entries()) {
    if (e.reason != Reason::Never) continue;
    ++never;
  }
  EXPECT_GT(never, 0);
  EXPECT_GT(acm.size(), 10u);
  int disagree = 0;
  for (const auto& e : acm.entries())
    if (e.reason == Reason::Never && !other.isAllowed(e.a, e.b)) ++disagree;
  EXPECT_LE(disagree, 2);  // rare pairs may differ between sample sets
}

TEST(Acm, DeterministicAndRoundTrip) {
  const RobotModel model = donbot();
  const auto a = AllowedCollisionMatrix::compute(model, fewSamples(5));
  const auto b = AllowedCollisionMatrix::compute(model, fewSamples(5));
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.toString(), b.toString());
  const auto c = AllowedCollisionMatrix::fromString(a.toString());
  EXPECT_EQ(a, c);
  const std::string path = ::testing::TempDir() + "/acm.yaml";
  a.save(path);
  EXPECT_EQ(AllowedCollisionMatrix::load(path), a);
  std::remove(path.c_str());
}

TEST(Acm, UserOverrides) {
  const RobotModel model = donbot();
  auto acm = AllowedCollisionMatrix::compute(model, fewSamples());
  acm.allow("forearm_link", "base_link");
  EXPECT_TRUE(acm.isAllowed("base_link", "forearm_link"));
  EXPECT_EQ(reasonOf(acm, "base_link", "forearm_link"), Reason::User);
  acm.disallow("shoulder_link", "upper_arm_link");
  EXPECT_FALSE(acm.isAllowed("shoulder_link", "upper_arm_link"));
  CollisionWorld world(model, acm);
  EXPECT_TRUE(world.isPairChecked(world.geometryIndex("shoulder_link/0"),
                                  world.geometryIndex("upper_arm_link/0")));
  EXPECT_FALSE(world.isPairChecked(world.geometryIndex("forearm_link/1"),
                                   world.geometryIndex("base_link/0")));
  // Overrides survive the text form.
  EXPECT_EQ(AllowedCollisionMatrix::fromString(acm.toString()), acm);
}

TEST(Acm, ObjectAllowedAgainstFingersNotBase) {
  RobotModel model = donbot();
  const auto robot_acm = AllowedCollisionMatrix::compute(model, fewSamples());
  ObjectModel o;
  o.mass = 0.3;
  o.mu = 0.5;
  o.shape = Shape::box(0.07, 0.06, 0.16);  // 0.07 along the closing axis = the width
  o.X_OS = pose(Eigen::Vector3d(0, 0, -0.06));
  o.width = 0.07;
  model.attachObject(o);
  CollisionWorld world(model, robot_acm);  // adds the object's contacts
  const auto& acm = world.allowedCollisionMatrix();
  EXPECT_EQ(reasonOf(acm, "object", "gripper_left_finger_link"), Reason::Object);
  EXPECT_EQ(reasonOf(acm, "object", "gripper_right_finger_link"), Reason::Object);
  EXPECT_FALSE(acm.isAllowed("object", "base_link"));
  EXPECT_FALSE(acm.isAllowed("object", "forearm_link"));
  EXPECT_FALSE(robot_acm.isAllowed("object", "gripper_left_finger_link"));  // given one unchanged
  const int obj = world.geometryIndex("object");
  EXPECT_TRUE(world.isPairChecked(world.geometryIndex("base_link/0"), obj));
  EXPECT_FALSE(world.isPairChecked(world.geometryIndex("gripper_left_finger_link/0"), obj));
  // The fingers touch it (distance ~0), yet no finger-object pair is reported.
  KinematicsData data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
  q[4] = -1.2;
  forwardKinematics(model, data, q);
  world.update(data);
  EXPECT_LT(world.pairDistance(world.geometryIndex("gripper_left_finger_link/0"), obj).distance,
            1e-3);
  std::vector<DistancePair> pairs;
  world.computeDistances(0.3, pairs);
  for (const auto& p : pairs) {
    const int other = p.body_a == model.objectBody() ? p.body_b : p.body_a;
    if (p.body_a == model.objectBody() || p.body_b == model.objectBody())
      EXPECT_EQ(model.body(other).name.find("gripper_"), std::string::npos)
          << model.body(other).name;
  }
  // compute() on the model with the object does the same.
  const auto with_object = AllowedCollisionMatrix::compute(model, fewSamples());
  EXPECT_TRUE(with_object.isAllowed("object", "gripper_left_finger_link"));
  EXPECT_FALSE(with_object.isAllowed("object", "base_link"));
}

TEST(Acm, BadInput) {
  EXPECT_THROW(AllowedCollisionMatrix::fromString("version: 2\npairs: []\n", "f.yaml"), InputError);
  pivotplan::test::expectInputError(
      [] {
        AllowedCollisionMatrix::fromString("version: 1\npairs:\n  - [a, b, sometimes]\n", "f.yaml");
      },
      "f.yaml:3");
  EXPECT_THROW(AllowedCollisionMatrix::fromString("version: 1\npairs:\n  - [a, b]\n"), InputError);
  EXPECT_THROW(AllowedCollisionMatrix::fromString("pairs: []\n"), InputError);
  EXPECT_THROW(AllowedCollisionMatrix::load("/nonexistent/acm.yaml"), InputError);
  AllowedCollisionMatrix acm;
  EXPECT_THROW(acm.allow("a b", "c"), InputError);
  AcmOptions o;
  o.samples = 0;
  EXPECT_THROW(AllowedCollisionMatrix::compute(donbot(), o), InputError);
}
