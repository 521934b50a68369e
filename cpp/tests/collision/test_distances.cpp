// Distances of the collision world against closed forms (no FCL in the references).
#include <gtest/gtest.h>

#include "../common/expect_input_error.hpp"

#include "pivotplan/collision/collision_world.hpp"
#include "pivotplan/collision/planning_scene.hpp"
#include "pivotplan/common/error.hpp"
#include "test_util.hpp"

using namespace pivotplan;
using namespace pivotplan::test;
using Eigen::Vector3d;

namespace {

constexpr double kTol = 1e-4;  // the accuracy requirement [m]

// A world whose robot is one body at the origin (q = 0) carrying `geometry`.
struct OneBody {
  explicit OneBody(const std::string& geometry, const std::string& xyz = "0 0 0",
                   const std::string& rpy = "0 0 0")
      : model(oneBodyRobot(geometry, xyz, rpy)), data(model), world(model) {
    forwardKinematics(model, data, Eigen::VectorXd::Zero(model.dof()));
    world.update(data);
  }
  DistancePair query(const Shape& env, const Eigen::Isometry3d& X_WS) {
    world.clearEnvironment();
    const int e = world.addEnvironmentObject("env", env, X_WS);
    std::vector<DistancePair> out;
    world.computeDistances(10.0, out);
    EXPECT_EQ(out.size(), 1u);
    if (out.empty()) return {};
    EXPECT_EQ(out[0].a, 0);
    EXPECT_EQ(out[0].b, e);
    EXPECT_EQ(out[0].body_b, -1);
    EXPECT_EQ(out[0].body_a, model.bodyIndex("body"));
    return out[0];
  }
  RobotModel model;
  KinematicsData data;
  CollisionWorld world;
};

// p_WB - p_WA = distance * n_W, |n_W| = 1.
void expectConsistent(const DistancePair& r) {
  EXPECT_NEAR(r.n_W.norm(), 1.0, 1e-9);
  EXPECT_LT((r.p_WB - r.p_WA - r.distance * r.n_W).norm(), 1e-5)
      << "p_WA " << r.p_WA.transpose() << " p_WB " << r.p_WB.transpose() << " d " << r.distance
      << " n " << r.n_W.transpose();
}

}  // namespace

TEST(Distances, SphereSphere) {
  OneBody w("<sphere radius=\"0.1\"/>");
  const Vector3d c(0.5, 0.3, -0.2);
  const DistancePair r = w.query(Shape::sphere(0.2), pose(c));
  EXPECT_NEAR(r.distance, c.norm() - 0.3, kTol);
  expectConsistent(r);
  EXPECT_NEAR(sdfSphere(r.p_WA, 0.1), 0.0, kTol);
  EXPECT_NEAR(sdfSphere(r.p_WB - c, 0.2), 0.0, kTol);
  EXPECT_LT((r.n_W - c.normalized()).norm(), 1e-4);
}

TEST(Distances, SphereBoxFaceAndCorner) {
  OneBody w("<box size=\"0.4 0.6 0.2\"/>");
  const Vector3d h(0.2, 0.3, 0.1);
  for (const Vector3d c :
       {Vector3d(0.5, 0.1, 0.05), Vector3d(0.5, 0.6, 0.3), Vector3d(-0.1, -0.45, -0.3)}) {
    const DistancePair r = w.query(Shape::sphere(0.1), pose(c));
    EXPECT_NEAR(r.distance, sdfBox(c, h) - 0.1, kTol) << c.transpose();
    expectConsistent(r);
    EXPECT_NEAR(sdfBox(r.p_WA, h), 0.0, kTol);
    EXPECT_NEAR(sdfSphere(r.p_WB - c, 0.1), 0.0, kTol);
  }
}

TEST(Distances, BoxBoxAxisAligned) {
  OneBody w("<box size=\"0.4 0.6 0.2\"/>");
  const Vector3d h1(0.2, 0.3, 0.1), h2(0.1, 0.1, 0.1);
  for (const Vector3d c :
       {Vector3d(0.6, 0.5, 0.0), Vector3d(0.35, 0.0, 0.0), Vector3d(-0.5, 0.7, 0.45)}) {
    const DistancePair r = w.query(Shape::box(0.2, 0.2, 0.2), pose(c));
    // Gap per axis between two axis-aligned boxes.
    const Vector3d gap = (c.cwiseAbs() - h1 - h2).cwiseMax(0.0);
    EXPECT_NEAR(r.distance, gap.norm(), kTol) << c.transpose();
    expectConsistent(r);
    EXPECT_NEAR(sdfBox(r.p_WA, h1), 0.0, kTol);
    EXPECT_NEAR(sdfBox(r.p_WB - c, h2), 0.0, kTol);
  }
}

TEST(Distances, BoxBoxRotated) {
  // Env cube (side 0.2) turned 45 deg about z: its vertical edge at x_c - 0.1 sqrt 2 faces the
  // robot box's +x face (x = 0.2) across a gap g.
  OneBody w("<box size=\"0.4 0.6 0.2\"/>");
  for (double g : {0.01, 0.137}) {
    const Vector3d c(0.2 + g + 0.1 * std::sqrt(2.0), 0.05, 0.02);
    const DistancePair r =
        w.query(Shape::box(0.2, 0.2, 0.2), pose(c, rot(M_PI / 4, Vector3d::UnitZ())));
    EXPECT_NEAR(r.distance, g, kTol);
    EXPECT_LT((r.n_W - Vector3d::UnitX()).norm(), 1e-3);
    expectConsistent(r);
  }
  // Both boxes under one arbitrary rotation R, separated along R's axes: the distance is the
  // axis-aligned one in R's frame.
  const Eigen::Matrix3d R = rot(0.7, Vector3d(0.3, -1.0, 0.5));
  // The robot box gets R through its URDF origin rpy.
  const Vector3d rpy = R.eulerAngles(2, 1, 0).reverse();  // roll pitch yaw (URDF: R = Rz Ry Rx)
  OneBody wb(
      "<box size=\"0.4 0.6 0.2\"/>", "0 0 0",
      std::to_string(rpy.x()) + " " + std::to_string(rpy.y()) + " " + std::to_string(rpy.z()));
  const Eigen::Matrix3d R_used = wb.world.geometryPose(0).linear();
  const Vector3d c_local(0.45, -0.52, 0.31);
  const DistancePair r = wb.query(Shape::box(0.2, 0.2, 0.2), pose(R_used * c_local, R_used));
  const Vector3d gap = (c_local.cwiseAbs() - Vector3d(0.3, 0.4, 0.2)).cwiseMax(0.0);
  EXPECT_NEAR(r.distance, gap.norm(), kTol);
  expectConsistent(r);
}

TEST(Distances, CylinderBox) {
  OneBody w("<cylinder radius=\"0.05\" length=\"0.3\"/>");
  // Beside the mantle.
  DistancePair r = w.query(Shape::box(0.2, 0.2, 0.2), pose(Vector3d(0.35, 0, 0)));
  EXPECT_NEAR(r.distance, 0.25 - 0.05, kTol);
  expectConsistent(r);
  // Above the cap.
  r = w.query(Shape::box(0.2, 0.2, 0.2), pose(Vector3d(0.02, 0.01, 0.4)));
  EXPECT_NEAR(r.distance, 0.3 - 0.15, kTol);
  expectConsistent(r);
  // Rim against a box edge: rim point (0.05, 0, 0.15), edge point (0.2, 0, 0.3).
  r = w.query(Shape::box(0.2, 0.2, 0.2), pose(Vector3d(0.3, 0, 0.4)));
  EXPECT_NEAR(r.distance, std::hypot(0.15, 0.15), kTol);
  expectConsistent(r);
  EXPECT_NEAR(sdfCylinder(r.p_WA, 0.05, 0.3), 0.0, kTol);
  EXPECT_NEAR(sdfBox(r.p_WB - Vector3d(0.3, 0, 0.4), Vector3d::Constant(0.1)), 0.0, kTol);
  // A tilted cylinder against an env box (distance by the point-to-box SDF, minimised along
  // the cylinder's rim is not closed form; use a box under the cylinder lying on its side).
  OneBody side("<cylinder radius=\"0.05\" length=\"0.3\"/>", "0 0 0.5", "0 1.5707963267948966 0");
  r = side.query(Shape::box(1.0, 1.0, 0.2), pose(Vector3d(0, 0, 0)));
  EXPECT_NEAR(r.distance, 0.5 - 0.05 - 0.1, kTol);
  expectConsistent(r);
}

TEST(Distances, CapsuleBox) {
  OneBody w("<box size=\"0.4 0.6 0.2\"/>");
  const Vector3d h(0.2, 0.3, 0.1);
  DistancePair r = w.query(Shape::capsule(0.05, 0.3), pose(Vector3d(0.5, 0, 0)));
  EXPECT_NEAR(r.distance, 0.5 - 0.05 - 0.2, kTol);
  expectConsistent(r);
  // Tilted capsules: the reference minimises the box SDF along the segment (convex in t).
  for (const Eigen::Matrix3d R :
       {rot(M_PI / 4, Vector3d::UnitY()), rot(1.1, Vector3d(1.0, 2.0, -0.5))}) {
    const Vector3d c(0.45, 0.2, 0.4);
    const Vector3d axis = R.col(2);
    const double ref =
        minimizeConvex([&](double t) { return sdfBox(c + t * axis, h); }, -0.15, 0.15) - 0.05;
    r = w.query(Shape::capsule(0.05, 0.3), pose(c, R));
    EXPECT_NEAR(r.distance, ref, kTol);
    expectConsistent(r);
    EXPECT_NEAR(sdfBox(r.p_WA, h), 0.0, kTol);
    const Vector3d pB = R.transpose() * (r.p_WB - c);
    EXPECT_NEAR(sdfCapsule(pB, 0.05, 0.3), 0.0, kTol);
  }
}

TEST(Distances, PenetrationIsNegative) {
  // Sphere-sphere overlapping by 0.05.
  OneBody s("<sphere radius=\"0.1\"/>");
  const Vector3d c(0.15, 0.1, 0.0);
  const double c_norm = c.norm();
  DistancePair r = s.query(Shape::sphere(0.2), pose(c));
  EXPECT_LT(r.distance, 0.0);
  EXPECT_NEAR(r.distance, c_norm - 0.3, 1e-3);
  EXPECT_LT((r.n_W - c.normalized()).norm(), 1e-2);  // from A towards B
  expectConsistent(r);

  // Box-box overlapping 0.03 along x (smallest overlap): depth 0.03, normal +x.
  OneBody b("<box size=\"0.4 0.6 0.2\"/>");
  r = b.query(Shape::box(0.2, 0.2, 0.2), pose(Vector3d(0.27, 0.05, 0.0)));
  EXPECT_NEAR(r.distance, -0.03, kTol);
  EXPECT_LT((r.n_W - Vector3d::UnitX()).norm(), 1e-3);
  expectConsistent(r);
  // Sphere centre inside the box: depth = distance to the nearest face + radius.
  r = b.query(Shape::sphere(0.05), pose(Vector3d(0.0, 0.25, 0.0)));
  EXPECT_NEAR(r.distance, -(0.05 + 0.05), 1e-3);
  EXPECT_LT((r.n_W - Vector3d::UnitY()).norm(), 1e-2);
  // Capsule crossing the box.
  r = b.query(Shape::capsule(0.05, 0.3), pose(Vector3d(0.1, 0.0, 0.0)));
  EXPECT_LT(r.distance, 0.0);
  expectConsistent(r);

  // minDistance and anyCollision agree.
  EXPECT_TRUE(b.world.anyCollision());
  EXPECT_LT(b.world.minDistance().distance, 0.0);
}

TEST(Distances, TouchingHasUnitNormal) {
  OneBody b("<box size=\"0.4 0.6 0.2\"/>");
  const DistancePair r = b.query(Shape::box(0.2, 0.2, 0.2), pose(Vector3d(0.3, 0.0, 0.0)));
  EXPECT_NEAR(r.distance, 0.0, 1e-6);
  EXPECT_NEAR(r.n_W.norm(), 1.0, 1e-9);
  EXPECT_GT(r.n_W.x(), 0.9);  // separating direction +x
}

TEST(Distances, InfluenceCullingAndQueries) {
  OneBody w("<box size=\"0.4 0.6 0.2\"/>");
  const int near =
      w.world.addEnvironmentObject("near", Shape::box(0.2, 0.2, 0.2), pose(Vector3d(0.4, 0, 0)));
  w.world.addEnvironmentObject("far", Shape::sphere(0.1), pose(Vector3d(2.0, 0, 0)));
  std::vector<DistancePair> out;
  w.world.computeDistances(0.2, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].b, near);
  EXPECT_NEAR(out[0].distance, 0.1, kTol);
  w.world.computeDistances(5.0, out);
  EXPECT_EQ(out.size(), 2u);
  // Influence is strict: a pair at exactly 0.1 is not closer than 0.1 - 1e-3.
  w.world.computeDistances(0.099, out);
  EXPECT_TRUE(out.empty());
  const DistancePair m = w.world.minDistance();
  EXPECT_EQ(m.b, near);
  EXPECT_NEAR(m.distance, 0.1, kTol);
  EXPECT_FALSE(w.world.anyCollision(0.0));
  EXPECT_FALSE(w.world.anyCollision(0.09));
  EXPECT_TRUE(w.world.anyCollision(0.11));
  EXPECT_EQ(w.world.geometryName(near), "near");
  EXPECT_EQ(w.world.geometryIndex("near"), near);
  EXPECT_EQ(w.world.geometryBody(near), -1);
  EXPECT_EQ(w.world.geometryName(0), "body/0");
  EXPECT_NEAR((w.world.geometryPose(near).translation() - Vector3d(0.4, 0, 0)).norm(), 0.0, 1e-12);
  // Moving the robot (q) moves its geometry.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(3);
  q[0] = -0.05;  // jx
  forwardKinematics(w.model, w.data, q);
  w.world.update(w.data);
  EXPECT_NEAR(w.world.minDistance().distance, 0.15, kTol);
  w.world.clearEnvironment();
  EXPECT_EQ(w.world.numEnvironmentObjects(), 0);
  EXPECT_EQ(w.world.minDistance().a, -1);
}

TEST(Distances, BadInput) {
  OneBody w("<box size=\"0.4 0.6 0.2\"/>");
  std::vector<DistancePair> out;
  EXPECT_THROW(w.world.computeDistances(0.0, out), InputError);
  EXPECT_THROW(w.world.computeDistances(std::nan(""), out), InputError);
  EXPECT_THROW(
      w.world.addEnvironmentObject("bad", Shape::box(0.1, -1, 0.1), pose(Vector3d::Zero())),
      InputError);
  Eigen::Isometry3d X = pose(Vector3d::Zero());
  X.translation().x() = std::nan("");
  pivotplan::test::expectInputError(
      [&] { w.world.addEnvironmentObject("nanpose", Shape::sphere(0.1), X); }, "nanpose");
  EXPECT_THROW(w.world.geometryName(99), InputError);
  EXPECT_THROW(w.world.geometryIndex("nope"), InputError);
}

TEST(Distances, AstronomicPosesAndSizesAreRefusedBeforeFcl) {
  // An obstacle 1e10 m away (a scene file) or a 1e300 m box reached libccd's GJK, which
  // aborts on such numbers (SIGABRT); both are refused where they enter, naming the object.
  OneBody w("<box size=\"0.4 0.6 0.2\"/>");
  pivotplan::test::expectInputError(
      [&] { w.world.addEnvironmentObject("far", Shape::box(1, 1, 1), pose(Vector3d(1e10, 0, 0))); },
      {"environment object 'far'", "pose position x", "within +-1000 m", "1e+10"});
  pivotplan::test::expectInputError(
      [&] { w.world.addEnvironmentObject("big", Shape::box(1, 1, 1e300), pose(Vector3d::Zero())); },
      {"environment object 'big'", "size z must be at most 1000 m"});
  w.world.addEnvironmentObject("near", Shape::sphere(0.1), pose(Vector3d(1000, 0, 0)));
  pivotplan::test::expectInputError(
      [&] { w.world.setEnvironmentPose("near", pose(Vector3d(0, -1e20, 0))); },
      {"environment object 'near'", "pose position y"});
  Obstacle o;
  o.name = "far";
  o.shape = Shape::box(1, 1, 1);
  o.X_WS = pose(Vector3d(0, 0, 1e154));
  pivotplan::test::expectInputError([&] { PlanningScene scene({o}); },
                                    {"obstacle 'far'", "pose X_WS position z", "1e+154"});
  pivotplan::test::expectInputError([&] { w.world.syncEnvironment({o}); }, {"'far'"});
  o.X_WS = pose(Vector3d(0, 0, 999));
  EXPECT_NO_THROW(PlanningScene scene({o}));
}
