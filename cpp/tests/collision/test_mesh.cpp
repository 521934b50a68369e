// Mesh geometry: convex pieces and the BVH fallback against the box primitive and closed forms;
// bad mesh files.
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "../common/expect_input_error.hpp"

#include "pivotplan/collision/collision_world.hpp"
#include "pivotplan/common/error.hpp"
#include "test_util.hpp"

using namespace pivotplan;
using namespace pivotplan::test;
using Eigen::Vector3d;

namespace {
const std::string kCube = std::string(PIVOTPLAN_DATA_DIR) + "/meshes/unit_cube.obj";

struct World {
  World(const std::string& geometry, CollisionWorldOptions::MeshMode mode,
        MeshCollision mesh = MeshCollision::Exact)
      : model(oneBodyRobot(geometry, "0 0 0", "0 0 0", mesh)),
        data(model),
        world(model, {}, options(mode)) {
    forwardKinematics(model, data, Eigen::VectorXd::Zero(model.dof()));
    world.update(data);
  }
  static CollisionWorldOptions options(CollisionWorldOptions::MeshMode mode) {
    CollisionWorldOptions o;
    o.mesh_mode = mode;
    return o;
  }
  double distanceTo(const Shape& s, const Eigen::Isometry3d& X, DistancePair* pair = nullptr) {
    world.clearEnvironment();
    const int e = world.addEnvironmentObject("env", s, X);
    const DistancePair r = world.pairDistance(0, e);
    if (pair) *pair = r;
    return r.distance;
  }
  RobotModel model;
  KinematicsData data;
  CollisionWorld world;
};

std::string tmp() {
  std::string d = ::testing::TempDir();
  if (d.empty() || d.back() != '/') d += '/';
  return d;
}

std::string meshXml(const std::string& path, const std::string& scale = "0.4 0.6 0.2") {
  return "<mesh filename=\"" + path + "\" scale=\"" + scale + "\"/>";
}

std::vector<Eigen::Isometry3d> envPoses() {
  return {pose(Vector3d(0.6, 0.5, 0.0)), pose(Vector3d(0.35, 0.0, 0.02)),
          pose(Vector3d(-0.3, 0.1, 0.5), rot(0.6, Vector3d(1, 1, 0))),
          pose(Vector3d(0.1, -0.6, -0.3), rot(2.0, Vector3d(0.2, -1, 0.4)))};
}
}  // namespace

TEST(Mesh, UnitCubeIsConvexAndMatchesBoxPrimitive) {
  World mesh(meshXml(kCube), CollisionWorldOptions::MeshMode::Auto);
  World box("<box size=\"0.4 0.6 0.2\"/>", CollisionWorldOptions::MeshMode::Auto);
  EXPECT_EQ(mesh.world.numPieces(0), 1);
  EXPECT_EQ(mesh.world.numBvhPieces(0), 0);  // convex piece
  for (const auto& X : envPoses()) {
    DistancePair pm, pb;
    const double dm = mesh.distanceTo(Shape::box(0.2, 0.2, 0.2), X, &pm);
    const double db = box.distanceTo(Shape::box(0.2, 0.2, 0.2), X, &pb);
    EXPECT_GT(db, 0.0);
    EXPECT_NEAR(dm, db, 1e-6);
    EXPECT_LT((pm.n_W - pb.n_W).norm(), 1e-4);
    EXPECT_NEAR(sdfBox(pm.p_WA, Vector3d(0.2, 0.3, 0.1)), 0.0, 1e-5);
  }
  // Penetration through the convex piece is negative, as for the primitive.
  const Eigen::Isometry3d X = pose(Vector3d(0.27, 0.05, 0.0));
  EXPECT_NEAR(mesh.distanceTo(Shape::box(0.2, 0.2, 0.2), X), -0.03, 1e-4);
}

TEST(Mesh, BvhFallbackMatchesBoxPrimitive) {
  World mesh(meshXml(kCube), CollisionWorldOptions::MeshMode::Bvh);
  World box("<box size=\"0.4 0.6 0.2\"/>", CollisionWorldOptions::MeshMode::Auto);
  EXPECT_EQ(mesh.world.numBvhPieces(0), 1);
  for (const auto& X : envPoses()) {
    DistancePair pm;
    const double dm = mesh.distanceTo(Shape::box(0.2, 0.2, 0.2), X, &pm);
    EXPECT_NEAR(dm, box.distanceTo(Shape::box(0.2, 0.2, 0.2), X), 1e-5);
    EXPECT_LT((pm.p_WB - pm.p_WA - pm.distance * pm.n_W).norm(), 1e-5);
    EXPECT_NEAR(sdfBox(pm.p_WA, Vector3d(0.2, 0.3, 0.1)), 0.0, 1e-5);  // points in the world
  }
  // Intersecting the surface: negative with a unit normal from A (mesh) to B.
  DistancePair p;
  const double d = mesh.distanceTo(Shape::box(0.2, 0.2, 0.2), pose(Vector3d(0.27, 0.05, 0.0)), &p);
  EXPECT_LT(d, 0.0);
  EXPECT_NEAR(p.n_W.norm(), 1.0, 1e-9);
  EXPECT_GT(p.n_W.x(), 0.7);
  // Mesh on the environment side (the pair swapped inside FCL): the same.
  World box2("<box size=\"0.4 0.6 0.2\"/>", CollisionWorldOptions::MeshMode::Bvh);
  DistancePair q;
  const double d2 = box2.distanceTo(Shape::mesh(kCube, Vector3d(0.2, 0.2, 0.2)),
                                    pose(Vector3d(0.6, 0.5, 0.0)), &q);
  EXPECT_NEAR(d2, std::hypot(0.3, 0.1), 1e-5);
  EXPECT_NEAR(sdfBox(q.p_WA, Vector3d(0.2, 0.3, 0.1)), 0.0, 1e-5);
  EXPECT_GT(q.n_W.x(), 0.0);
  const double d3 = box2.distanceTo(Shape::mesh(kCube, Vector3d(0.2, 0.2, 0.2)),
                                    pose(Vector3d(0.27, 0.05, 0.0)), &q);
  EXPECT_LT(d3, 0.0);
  EXPECT_GT(q.n_W.x(), 0.7);
}

TEST(Mesh, NonConvexStlBecomesBvhWithCorrectDistance) {
  // An L-shaped prism (union of boxes [0,2]x[0,1] and [0,1]x[1,2] in x-y, z in [0,1]) as an
  // ASCII STL: not convex, so a BVH. A small cube in the notch: its distance is the minimum of
  // its axis-aligned distances to the two boxes.
  const std::string path = tmp() + "l_shape.stl";
  {
    const double P[][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    std::ofstream f(path);
    f << "solid l\n";
    auto tri = [&](Vector3d a, Vector3d b, Vector3d c) {
      f << "facet normal 0 0 0\nouter loop\n";
      for (const Vector3d& v : {a, b, c})
        f << "vertex " << v.x() << " " << v.y() << " " << v.z() << "\n";
      f << "endloop\nendfacet\n";
    };
    // Bottom and top: fan from vertex 0 is wrong for the concave corner; split into 2 rects.
    auto rect = [&](Vector3d a, Vector3d b, Vector3d c, Vector3d d) {
      tri(a, b, c);
      tri(a, c, d);
    };
    for (double z : {0.0, 1.0}) {
      rect({0, 0, z}, {2, 0, z}, {2, 1, z}, {0, 1, z});
      rect({0, 1, z}, {1, 1, z}, {1, 2, z}, {0, 2, z});
    }
    for (int i = 0; i < 6; ++i) {
      const auto& a = P[i];
      const auto& b = P[(i + 1) % 6];
      rect({a[0], a[1], 0}, {b[0], b[1], 0}, {b[0], b[1], 1}, {a[0], a[1], 1});
    }
    f << "endsolid l\n";
  }
  World w(meshXml(path, "1 1 1"), CollisionWorldOptions::MeshMode::Auto);
  EXPECT_EQ(w.world.numBvhPieces(0), 1);
  const Vector3d c(1.4, 1.5, 0.5), h(0.1, 0.1, 0.1);
  auto aabbDist = [&](Vector3d lo, Vector3d hi) {
    const Vector3d ctr = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    return ((c - ctr).cwiseAbs() - half - h).cwiseMax(0.0).norm();
  };
  const double ref = std::min(aabbDist({0, 0, 0}, {2, 1, 1}), aabbDist({0, 1, 0}, {1, 2, 1}));
  EXPECT_NEAR(w.distanceTo(Shape::box(0.2, 0.2, 0.2), pose(c)), ref, 1e-5);

  // Hulled (the URDF default): one convex piece, the prism over the pentagon (0,0) (2,0)
  // (2,1) (1,2) (0,2); its notch facet is the plane x + y = 3. A cube at (1.7, 1.7) is
  // sqrt(2) (3.2 - 3) / 2 from it and 0.6 from the exact L.
  World hull(meshXml(path, "1 1 1"), CollisionWorldOptions::MeshMode::Auto, MeshCollision::Hull);
  EXPECT_EQ(hull.world.numPieces(0), 1);
  EXPECT_EQ(hull.world.numBvhPieces(0), 0);
  const auto report = RobotModel::meshReport(hull.model);
  ASSERT_EQ(report.size(), 1u);
  EXPECT_NEAR(report[0].mesh_volume, 3.0, 1e-9);  // three unit cubes
  EXPECT_NEAR(report[0].hull_volume, 3.5, 1e-9);  // plus the notch's half cube
  EXPECT_FALSE(report[0].convex);
  const Vector3d far(1.7, 1.7, 0.5);
  EXPECT_NEAR(hull.distanceTo(Shape::box(0.2, 0.2, 0.2), pose(far)), 0.1 * std::sqrt(2.0), 1e-5);
  EXPECT_NEAR(w.distanceTo(Shape::box(0.2, 0.2, 0.2), pose(far)), 0.6, 1e-5);
  std::remove(path.c_str());
}

TEST(Mesh, MissingOrMalformedFileNamesTheFile) {
  const std::string missing = "/nonexistent/dir/gone.stl";
  pivotplan::test::expectInputError(
      [&] { World w(meshXml(missing), CollisionWorldOptions::MeshMode::Auto); },
      {missing, "'body'"});
  const std::string bad = tmp() + "garbage.stl";
  {
    std::ofstream f(bad);
    f << "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 zz\n";
  }
  pivotplan::test::expectInputError(
      [&] { World w(meshXml(bad), CollisionWorldOptions::MeshMode::Auto); }, bad);
  // Environment meshes too.
  World w("<box size=\"0.4 0.6 0.2\"/>", CollisionWorldOptions::MeshMode::Auto);
  pivotplan::test::expectInputError(
      [&] { w.world.addEnvironmentObject("shelf_mesh", Shape::mesh(bad), pose(Vector3d::Zero())); },
      {"shelf_mesh", bad});
  std::remove(bad.c_str());
}

TEST(Mesh, AScaledMeshBeyondTheBoundsIsRefusedNamingTheFile) {
  // A mesh's vertices reach the collision world scaled: a file in millimetres read as metres
  // (a 600 m cube) scaled by 2 spans +-1200 m, beyond kMaxCoordinate (libccd's GJK aborts on
  // astronomic coordinates); a scale beyond [1e-6, 1e3] is refused before the file is read.
  const std::string path = tmp() + "mm_cube.obj";
  {
    std::ofstream f(path);
    for (int i = 0; i < 8; ++i)
      f << "v " << (i & 1 ? 600 : -600) << " " << (i & 2 ? 600 : -600) << " "
        << (i & 4 ? 600 : -600) << "\n";
    f << "f 1 3 2\nf 2 3 4\nf 5 6 7\nf 6 8 7\nf 1 2 5\nf 2 6 5\nf 3 7 4\nf 4 7 8\n"
         "f 1 5 3\nf 3 5 7\nf 2 4 6\nf 4 8 6\n";
  }
  World w("<box size=\"0.4 0.6 0.2\"/>", CollisionWorldOptions::MeshMode::Auto);
  pivotplan::test::expectInputError(
      [&] {
        w.world.addEnvironmentObject("wall", Shape::mesh(path, Vector3d(2, 1, 1)),
                                     pose(Vector3d::Zero()));
      },
      {"'wall'", path, "(scale 2 1 1) has a vertex beyond +-1000 m"});
  pivotplan::test::expectInputError(
      [&] {
        w.world.addEnvironmentObject("wall", Shape::mesh(path, Vector3d(1e300, 1, 1)),
                                     pose(Vector3d::Zero()));
      },
      {"'wall'", "mesh scale x", "[1e-06, 1000]", "1e+300"});
  // Scaled to millimetres it is a 1.2 m cube.
  EXPECT_NO_THROW(w.world.addEnvironmentObject("crate", Shape::mesh(path, Vector3d::Constant(1e-3)),
                                               pose(Vector3d(3, 0, 0))));
  std::remove(path.c_str());
}
