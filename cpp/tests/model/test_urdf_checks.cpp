// The URDF loader lets nothing pass silently: deep trees, bad collision elements, floating
// joints on the chain and links with two parents are errors naming what is wrong.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "../common/expect_input_error.hpp"
#include "pivotplan/model/robot_model.hpp"
#include "test_util.hpp"

using namespace pivotplan;
using pivotplan::test::expectInputError;

namespace {

std::string chainUrdf(int links) {
  std::string s = "<robot name='deep'><link name='l0'/>";
  for (int i = 1; i < links; ++i) {
    s += "<link name='l" + std::to_string(i) + "'/>";
    s += "<joint name='j" + std::to_string(i) + "' type='revolute'><parent link='l" +
         std::to_string(i - 1) + "'/><child link='l" + std::to_string(i) +
         "'/><axis xyz='0 0 1'/><limit lower='-1' upper='1' velocity='1' effort='1'/></joint>";
  }
  return s + "</robot>";
}

std::string oneLink(const std::string& collision) {
  return "<robot name='r'><link name='base'/><link name='arm'>" + collision +
         "</link><joint name='j' type='revolute'><parent link='base'/><child link='arm'/>"
         "<axis xyz='0 0 1'/><limit lower='-1' upper='1' velocity='1' effort='1'/></joint>"
         "</robot>";
}

}  // namespace

TEST(UrdfChecks, AnEightThousandLinkChainIsAClearErrorNotACrash) {
  const std::string urdf = chainUrdf(8000);
  expectInputError([&] { RobotModel::fromUrdfString(urdf, "l0", "l7999", {}, "deep.urdf"); },
                   {"deep.urdf", "deeper than ModelOptions.max_depth = 1000", "l1000"});
  ModelOptions few;
  few.max_links = 500;
  expectInputError([&] { RobotModel::fromUrdfString(urdf, "l0", "l7999", few); },
                   {"8000 links", "max_links = 500"});
  // Within the limits it loads: 200 links, 199 dofs.
  EXPECT_EQ(RobotModel::fromUrdfString(chainUrdf(200), "l0", "l199").dof(), 199);
}

TEST(UrdfChecks, BadCollisionElementsNameTheLinkAndElement) {
  const std::string box_nan = "<collision><geometry><box size='nan 1 1'/></geometry></collision>";
  expectInputError([&] { RobotModel::fromUrdfString(oneLink(box_nan), "base", "arm"); },
                   {"not read", "[nan]", "Link [arm]"});
  const std::string origin_nan =
      "<collision><origin xyz='0 nan 0'/><geometry><box size='1 1 1'/></geometry></collision>";
  expectInputError([&] { RobotModel::fromUrdfString(oneLink(origin_nan), "base", "arm"); },
                   {"not read", "Link [arm]"});
  const std::string ok_then_inf =
      "<collision><geometry><box size='1 1 1'/></geometry></collision>"
      "<collision><geometry><sphere radius='inf'/></geometry></collision>";
  expectInputError([&] { RobotModel::fromUrdfString(oneLink(ok_then_inf), "base", "arm"); },
                   {"not read", "[inf]", "Link [arm]"});
  const std::string empty = "<collision><geometry></geometry></collision>";
  expectInputError([&] { RobotModel::fromUrdfString(oneLink(empty), "base", "arm"); }, {"arm"});
  const std::string garbage = "<collision><geometry><box size='1 x 1'/></geometry></collision>";
  expectInputError([&] { RobotModel::fromUrdfString(oneLink(garbage), "base", "arm"); }, {"arm"});
  // urdfdom stops reading a link's <collision> elements after a bad <visual>: an error too.
  const std::string bad_visual =
      "<visual><geometry></geometry></visual>"
      "<collision><geometry><box size='1 1 1'/></geometry></collision>";
  expectInputError([&] { RobotModel::fromUrdfString(oneLink(bad_visual), "base", "arm"); },
                   {"not read", "visual", "Link [arm]"});
}

TEST(UrdfChecks, FloatingJointOnTheChainAndTwoParentsAreErrors) {
  const std::string floating =
      "<robot name='f'><link name='w'/><link name='b'/><link name='t'/>"
      "<joint name='free' type='floating'><parent link='w'/><child link='b'/></joint>"
      "<joint name='j' type='revolute'><parent link='b'/><child link='t'/><axis xyz='0 0 1'/>"
      "<limit lower='-1' upper='1' velocity='1' effort='1'/></joint></robot>";
  expectInputError([&] { RobotModel::fromUrdfString(floating, "w", "t"); },
                   {"joint 'free'", "not supported on the chain"});
  std::string p = floating;
  p.replace(p.find("floating"), 8, "planar");
  expectInputError([&] { RobotModel::fromUrdfString(p, "w", "t"); }, {"joint 'free'"});
  const std::string two_parents =
      "<robot name='t'><link name='a'/><link name='b'/><link name='c'/>"
      "<joint name='ab' type='fixed'><parent link='a'/><child link='b'/></joint>"
      "<joint name='ac' type='fixed'><parent link='a'/><child link='c'/></joint>"
      "<joint name='cb' type='fixed'><parent link='c'/><child link='b'/></joint></robot>";
  expectInputError([&] { RobotModel::fromUrdfString(two_parents, "a", "c"); },
                   {"link 'b' has two parents"});
}

TEST(UrdfChecks, ACycleOfJointsIsAnErrorNotAHang) {
  // l1 -> l2 -> l3 -> l1 beside the root l0 (found by the input fuzz: the tip's walk up to the
  // root never ended). Every link has one parent, so only reachability shows the cycle.
  std::string urdf =
      "<robot name='c'><link name='l0'/><link name='l1'/><link name='l2'/>"
      "<link name='l3'/>";
  for (auto [j, p, c] : {std::tuple{"a", "l1", "l2"}, {"b", "l2", "l3"}, {"c", "l3", "l1"}})
    urdf += std::string("<joint name='") + j + "' type='fixed'><parent link='" + p +
            "'/><child link='" + c + "'/></joint>";
  urdf += "</robot>";
  expectInputError([&] { RobotModel::fromUrdfString(urdf, "l0", "l3", {}, "cycle.urdf"); },
                   {"cycle.urdf", "not below the root link 'l0'", "cycle"});
}

namespace {

// base -> arm (revolute) with the given joint body and arm link body.
std::string armUrdf(const std::string& joint_body, const std::string& link_body = "") {
  return "<robot name='r'><link name='base'/><link name='arm'>" + link_body +
         "</link><joint name='j' type='revolute'><parent link='base'/><child link='arm'/>" +
         joint_body + "</joint></robot>";
}
const std::string kAxisLimit =
    "<axis xyz='0 0 1'/><limit lower='-1' upper='1' velocity='1' effort='1'/>";
const std::string kBox = "<collision><geometry><box size='1 1 1'/></geometry></collision>";

}  // namespace

TEST(UrdfChecks, MisspeltOrRepeatedElementsAreErrorsNotSilentDefaults) {
  // Each of these loaded before, with a default in place of what the file meant (input fuzz).
  const std::pair<std::string, std::vector<std::string>> cases[] = {
      {armUrdf("<axis xyz='0 0 1'/><limit lowr='-1' upper='1' velocity='1' effort='1'/>"),
       {"joint 'j'", "needs both lower and upper", "[0.000000, 1.000000]", "continuous"}},
      {armUrdf("<origin xyz='0 0 1' rpyy='0 0 1'/>" + kAxisLimit),
       {"line 1", "<origin> in <joint name='j'>", "unknown attribute 'rpyy'", "xyz, rpy"}},
      {armUrdf("<orgin xyz='0 0 1'/>" + kAxisLimit),
       {"<joint name='j'> has an unknown element <orgin>"}},
      {armUrdf("<origin xyz='0 0 1'/><origin xyz='0 0 2'/>" + kAxisLimit),
       {"a second <origin>", "only the first"}},
      {armUrdf("<axis xyz='0 0 1'/><axis xyz='1 0 0'/><limit lower='-1' upper='1' velocity='1' "
               "effort='1'/>"),
       {"a second <axis>"}},
      {armUrdf(kAxisLimit, "<colision><geometry><box size='1 1 1'/></geometry></colision>"),
       {"<link name='arm'>", "<colision>: did you mean <collision>?"}},
      {armUrdf(kAxisLimit,
               "<collision><geometry><box size='1 1 1'/><sphere radius='1'/></geometry>"
               "</collision>"),
       {"exactly one shape"}},
      {armUrdf(kAxisLimit,
               "<collision><geometry><cylinder radius='1' length='1' lenght='2'/></geometry>"
               "</collision>"),
       {"<cylinder> in the <collision> of <link name='arm'>", "unknown attribute 'lenght'"}},
      {armUrdf(kAxisLimit,
               "<collision><orign xyz='1 0 0'/><geometry><box size='1 1 1'/></geometry>"
               "</collision>"),
       {"unknown element <orign>"}},
  };
  for (const auto& [urdf, needles] : cases) {
    SCOPED_TRACE(urdf);
    try {
      RobotModel::fromUrdfString(urdf, "base", "arm", {}, "e.urdf");
      ADD_FAILURE() << "loaded";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("URDF 'e.urdf'"), std::string::npos) << what;
      for (const auto& n : needles) EXPECT_NE(what.find(n), std::string::npos) << what;
    }
  }
}

TEST(UrdfChecks, KnownExtensionsStillLoad) {
  // <contact> in a link (pybullet), extra <limit> attributes, <material> in a collision, a
  // <gazebo> element: seen in example-robot-data's URDFs; the model is the file's.
  const std::string urdf = armUrdf(
      "<origin xyz='0 0 0.5'/><axis xyz='0 0 1'/><limit lower='-1' upper='2' velocity='3' "
      "effort='1' current='2'/><dynamics damping='0.1' friction='0'/>",
      "<contact><lateral_friction value='1'/></contact><collision><material name='m'/>"
      "<geometry><box size='1 2 3'/></geometry></collision>");
  const RobotModel m = RobotModel::fromUrdfString(urdf, "base", "arm");
  ASSERT_EQ(m.dof(), 1);
  EXPECT_EQ(m.lowerLimits()[0], -1.0);
  EXPECT_EQ(m.upperLimits()[0], 2.0);
  ASSERT_EQ(m.collisionGeometries().size(), 1u);
  EXPECT_EQ(m.collisionGeometries()[0].shape.size, Eigen::Vector3d(1, 2, 3));
}

namespace {

// The default robot's URDF with the first `from` at or after `after` replaced by `to`.
std::string donbotWith(const std::string& from, const std::string& to,
                       const std::string& after = "") {
  std::ifstream in(test::dataFile("urdf/donbot.urdf"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::size_t at = text.find(from, after.empty() ? 0 : text.find(after));
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

RobotModel loadDonbot(const std::string& text, const ModelOptions& o = DefaultRobot::options()) {
  return RobotModel::fromUrdfString(text, DefaultRobot::kRoot, DefaultRobot::kTip, o, "donbot.urdf",
                                    test::dataFile("urdf"));
}

}  // namespace

TEST(UrdfChecks, AstronomicOriginsSizesAndLimitsAreErrorsNotAnFclAbort) {
  // tool0's origin at 1e308 m loaded, and planning then aborted in libccd's GJK (SIGABRT).
  const std::string tool0 = "<origin xyz=\"0 0 0.0823\" rpy=\"0 0 0\"/>";
  expectInputError(
      [&] { loadDonbot(donbotWith(tool0, "<origin xyz=\"0 0 1e308\" rpy=\"0 0 0\"/>")); },
      {"donbot.urdf", "joint 'tool0_joint'", "<origin> xyz z", "within +-1000 m", "1e+308"});
  expectInputError(
      [&] { loadDonbot(donbotWith(tool0, "<origin xyz=\"-1e10 0 0\" rpy=\"0 0 0\"/>")); },
      {"joint 'tool0_joint'", "<origin> xyz x", "-1e+10"});
  const std::pair<std::string, std::vector<std::string>> cases[] = {
      {"<collision><origin xyz='0 1e5 0'/><geometry><box size='1 1 1'/></geometry></collision>",
       {"link 'arm' <collision> 0", "<origin> xyz y", "100000"}},
      {"<visual><origin xyz='0 0 2e3'/><geometry><box size='1 1 1'/></geometry></visual>",
       {"link 'arm' <visual> 0", "<origin> xyz z", "2000"}},
      {"<collision><geometry><box size='1 1 1e300'/></geometry></collision>",
       {"<collision> 0", "box size z must be at most 1000 m", "1e+300"}},
      {"<collision><geometry><cylinder radius='2e3' length='1'/></geometry></collision>",
       {"<collision> 0", "cylinder radius must be at most 1000 m"}},
      {"<visual><geometry><sphere radius='1e300'/></geometry></visual>",
       {"<visual> 0", "sphere radius must be at most 1000 m"}},
      {"<visual><geometry><box size='0 1 1'/></geometry></visual>",
       {"<visual> 0", "box size x must be positive"}},
      {"<collision><geometry><mesh filename='" + test::dataFile("meshes/unit_cube.obj") +
           "' scale='1e300 1e300 1e300'/></geometry></collision>",
       {"<collision> 0", "mesh scale x", "[1e-06, 1000]", "1e+300"}},
      {"<collision><geometry><mesh filename='" + test::dataFile("meshes/unit_cube.obj") +
           "' scale='1 1e-300 1'/></geometry></collision>",
       {"<collision> 0", "mesh scale y", "1e-300"}},
      {"<visual><geometry><mesh filename='nowhere.stl' scale='1 1 1e9'/></geometry></visual>",
       {"<visual> 0", "mesh scale z"}},
  };
  for (const auto& [body, needles] : cases) {
    SCOPED_TRACE(body);
    try {
      RobotModel::fromUrdfString(armUrdf(kAxisLimit, body), "base", "arm");
      ADD_FAILURE() << "loaded";
    } catch (const InputError& e) {
      const std::string what = e.what();
      for (const auto& n : needles) EXPECT_NE(what.find(n), std::string::npos) << what;
    }
  }
  // A prismatic chain joint's position is a length too (the kinematics place links with it).
  std::string far = donbotWith("lower=\"-20\" upper=\"20\"", "lower=\"-1e308\" upper=\"20\"");
  expectInputError([&] { loadDonbot(far); },
                   {"joint 'odom_x_joint'", "prismatic joint must be within +-1000 m", "-1e+308"});
  // At the bounds it loads: a 1000 m origin, a 1000 m box, a 1000 m prismatic range.
  const std::string edge = armUrdf(
      "<origin xyz='1000 -1000 0'/><axis xyz='0 0 1'/>"
      "<limit lower='-1000' upper='1000' velocity='1' effort='1'/>",
      "<collision><origin xyz='0 0 -1000'/><geometry><box size='1000 1 1'/></geometry>"
      "</collision>");
  std::string prismatic = edge;
  prismatic.replace(prismatic.find("revolute"), 8, "prismatic");
  const RobotModel m = RobotModel::fromUrdfString(prismatic, "base", "arm");
  EXPECT_EQ(m.upperLimits()[0], 1000.0);
  EXPECT_EQ(m.collisionGeometries().at(0).shape.size.x(), 1000.0);
}

TEST(UrdfChecks, AnAxisIsADirectionNormalizedWithoutOverflow) {
  // 1e300 1e300 1e300 overflowed the norm: normalized() gave a zero axis, a zero Jacobian
  // column. Now the axis is scaled by its largest component first, and outside [1e-6, 1e6]
  // it is refused naming the joint and the field.
  const std::string wrist3 = "<axis xyz=\"0 0 1\"/>";
  for (const char* bad : {"1e300 1e300 1e300", "1e7 0 0", "1e-300 0 0", "0 0 0"}) {
    SCOPED_TRACE(bad);
    expectInputError(
        [&] {
          loadDonbot(donbotWith(wrist3, std::string("<axis xyz=\"") + bad + "\"/>",
                                "name=\"wrist_3_joint\""));
        },
        {"donbot.urdf", "joint 'wrist_3_joint'", "<axis xyz>", "is not a direction"});
  }
  // Off the chain too (a finger).
  expectInputError(
      [&] { loadDonbot(donbotWith("<axis xyz=\"-1 0 0\"/>", "<axis xyz=\"1e300 1e300 0\"/>")); },
      {"joint 'gripper_right_finger_joint'", "<axis xyz>"});
  // Within the bounds any length is a direction: 1e6 1e6 1e6 and 1e-6 0 1e-6 normalize.
  for (const char* ok : {"1e6 1e6 1e6", "-1e-6 0 1e-6"}) {
    SCOPED_TRACE(ok);
    const RobotModel m = loadDonbot(
        donbotWith(wrist3, std::string("<axis xyz=\"") + ok + "\"/>", "name=\"wrist_3_joint\""));
    const Eigen::Vector3d a = m.body(m.joints()[m.jointIndex("wrist_3_joint")].body).axis_J;
    EXPECT_NEAR(a.norm(), 1.0, 1e-15);
    EXPECT_NEAR(std::abs(a.x()), std::abs(a.z()), 1e-15);
  }
}

TEST(UrdfChecks, ThePivotJointNeedsANameOfItsOwn) {
  // A pivot joint named like a URDF joint was accepted: the trajectory named it twice.
  ModelOptions o = DefaultRobot::options();
  for (const char* name : {"wrist_3_joint", "tool_frame_joint", "gripper_left_finger_joint"}) {
    SCOPED_TRACE(name);
    o.pivot_joint = name;
    expectInputError([&] { loadDonbot(donbotWith("", ""), o); },
                     {"donbot.urdf", "ModelOptions.pivot_joint '" + std::string(name) + "'",
                      "is the name of a joint of the URDF"});
  }
  // ... also when the URDF's joint takes the default name.
  expectInputError([&] { loadDonbot(donbotWith("name=\"tool0_joint\"", "name=\"pivot_joint\"")); },
                   {"ModelOptions.pivot_joint 'pivot_joint'"});
  o.pivot_joint = "";
  expectInputError([&] { loadDonbot(donbotWith("", ""), o); }, "ModelOptions.pivot_joint: empty");
  o.pivot_joint = "grasp_pivot";
  EXPECT_EQ(loadDonbot(donbotWith("", ""), o).options().pivot_joint, "grasp_pivot");
}

TEST(UrdfChecks, FingerJointsArePrismaticDistinctAndHoldHalfTheOpening) {
  const std::string right_limit = "<limit lower=\"0\" upper=\"0.055\"";
  const std::string right = "name=\"gripper_right_finger_joint\"";
  // lower > upper loaded (a finger is not a chain joint, whose limits were checked).
  expectInputError(
      [&] { loadDonbot(donbotWith(right_limit, "<limit lower=\"0.05\" upper=\"0.0\"", right)); },
      {"donbot.urdf", "finger joint 'gripper_right_finger_joint'", "lower 0.05 > upper 0"});
  // upper 0.01 with an opening of 0.11 put the finger at 0.055 without a word.
  expectInputError(
      [&] { loadDonbot(donbotWith(right_limit, "<limit lower=\"0\" upper=\"0.01\"", right)); },
      {"finger joint 'gripper_right_finger_joint'", "[0, 0.01] m do not hold", "[0, 0.055] m",
       "max_gripper_opening = 0.11"});
  expectInputError(
      [&] { loadDonbot(donbotWith(right_limit, "<limit lower=\"0.01\" upper=\"0.055\"", right)); },
      {"[0.01, 0.055] m do not hold"});
  // A smaller maximum opening fits the small range.
  ModelOptions small = DefaultRobot::options();
  small.max_gripper_opening = small.gripper_opening = 0.02;
  EXPECT_NO_THROW(
      loadDonbot(donbotWith(right_limit, "<limit lower=\"0\" upper=\"0.01\"", right), small));
  // A fixed or revolute joint as a finger.
  ModelOptions o = DefaultRobot::options();
  o.finger_joints = {"gripper_left_finger_joint", "tool_frame_joint"};
  expectInputError([&] { loadDonbot(donbotWith("", ""), o); },
                   {"finger joint 'tool_frame_joint' is fixed", "must be prismatic"});
  expectInputError(
      [&] {
        loadDonbot(donbotWith("type=\"prismatic\"", "type=\"revolute\"",
                              "name=\"gripper_left_finger_joint\""));
      },
      {"finger joint 'gripper_left_finger_joint' is revolute", "must be prismatic"});
  // The same joint twice, as a finger or as a base joint.
  o = DefaultRobot::options();
  o.finger_joints = {"gripper_left_finger_joint", "gripper_left_finger_joint"};
  expectInputError([&] { loadDonbot(donbotWith("", ""), o); },
                   {"ModelOptions.finger_joints lists joint 'gripper_left_finger_joint' twice"});
  o = DefaultRobot::options();
  o.base_joints = {"odom_x_joint", "odom_x_joint", "odom_z_joint"};
  expectInputError([&] { loadDonbot(donbotWith("", ""), o); },
                   {"ModelOptions.base_joints lists joint 'odom_x_joint' twice"});
  // The default robot loads as before.
  EXPECT_EQ(loadDonbot(donbotWith("", "")).fingerBodies().size(), 2u);
}

TEST(UrdfChecks, MimicJointsTheModelWouldIgnoreAreRefused) {
  // <mimic> was ignored: a chain joint that mimics another became an independent dof.
  const auto mimic = [&](const std::string& after, const std::string& attrs) {
    return donbotWith("</joint>", "<mimic " + attrs + "/></joint>", after);
  };
  expectInputError(
      [&] {
        loadDonbot(mimic("name=\"wrist_3_joint\"", "joint=\"wrist_2_joint\" multiplier=\"2\""));
      },
      {"donbot.urdf", "joint 'wrist_3_joint' <mimic joint='wrist_2_joint'>",
       "mimic joints are not supported on the planned chain"});
  // A finger following the other finger at -3 times its travel (frozen at half the opening).
  expectInputError(
      [&] {
        loadDonbot(mimic("name=\"gripper_right_finger_joint\"",
                         "joint=\"gripper_left_finger_joint\" multiplier=\"-3\""));
      },
      {"joint 'gripper_right_finger_joint' <mimic joint='gripper_left_finger_joint'>",
       "multiplier -3", "mimic joints are not supported"});
  // A finger following a chain joint; a finger following a fixed joint.
  expectInputError(
      [&] { loadDonbot(mimic("name=\"gripper_right_finger_joint\"", "joint=\"wrist_3_joint\"")); },
      {"follows the chain joint 'wrist_3_joint'"});
  expectInputError(
      [&] { loadDonbot(mimic("name=\"gripper_right_finger_joint\"", "joint=\"tool0_joint\"")); },
      {"mimic joints are not supported"});
  expectInputError(
      [&] { loadDonbot(mimic("name=\"gripper_right_finger_joint\"", "joint=\"no_such_joint\"")); },
      {"<mimic joint='no_such_joint'>: no such joint"});
  // What the freezing does anyway passes: the right finger following the left one 1:1.
  const RobotModel m = loadDonbot(mimic("name=\"gripper_right_finger_joint\"",
                                        "joint=\"gripper_left_finger_joint\" multiplier=\"1\""));
  EXPECT_EQ(m.dof(), 9);
}
