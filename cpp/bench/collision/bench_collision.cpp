// Collision world timings: per-query narrowphase (through CollisionWorld::pairDistance) and a
// full computeDistances of the default robot holding an object in a shelf-like scene.
// Prints one JSON object. Usage: bench_collision [repetitions]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "pivotplan/collision/collision_world.hpp"
#include "pivotplan/model/default_robot.hpp"

using namespace pivotplan;
using Clock = std::chrono::steady_clock;

namespace {

Eigen::Isometry3d pose(double x, double y, double z, double yaw = 0.0) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() << x, y, z;
  return X;
}

RobotModel oneBody(const std::string& geometry) {
  const std::string urdf = R"(<robot name="b"><link name="world"/><link name="lx"/>
  <link name="body"><collision><origin xyz="0 0 0" rpy="0.3 0.2 0.1"/><geometry>)" +
                           geometry +
                           R"(</geometry></collision></link>
  <joint name="jx" type="prismatic"><parent link="world"/><child link="lx"/>
    <axis xyz="1 0 0"/><limit lower="-5" upper="5" velocity="1" effort="1"/></joint>
  <joint name="jz" type="revolute"><parent link="lx"/><child link="body"/>
    <axis xyz="0 0 1"/><limit lower="-4" upper="4" velocity="1" effort="1"/></joint></robot>)";
  return RobotModel::fromUrdfString(urdf, "world", "body");
}

// A convex UV sphere of radius 0.1 with 10 stacks x 11 slices: 198 triangles.
std::string writeSphereObj(const std::string& path) {
  const int stacks = 10, slices = 11;
  std::ofstream f(path);
  f << "v 0 0 0.1\n";
  for (int i = 1; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const double th = M_PI * i / stacks, ph = 2 * M_PI * j / slices;
      f << "v " << 0.1 * std::sin(th) * std::cos(ph) << " " << 0.1 * std::sin(th) * std::sin(ph)
        << " " << 0.1 * std::cos(th) << "\n";
    }
  f << "v 0 0 -0.1\n";
  auto ring = [&](int i, int j) { return 2 + (i - 1) * slices + (j % slices); };
  const int bottom = 2 + (stacks - 1) * slices;
  for (int j = 0; j < slices; ++j) f << "f 1 " << ring(1, j) << " " << ring(1, j + 1) << "\n";
  for (int i = 1; i < stacks - 1; ++i)
    for (int j = 0; j < slices; ++j) {
      f << "f " << ring(i, j) << " " << ring(i + 1, j) << " " << ring(i + 1, j + 1) << "\n";
      f << "f " << ring(i, j) << " " << ring(i + 1, j + 1) << " " << ring(i, j + 1) << "\n";
    }
  for (int j = 0; j < slices; ++j)
    f << "f " << bottom << " " << ring(stacks - 1, j + 1) << " " << ring(stacks - 1, j) << "\n";
  return path;
}

// Median over `reps` batches of the time per call [us].
double medianUs(int reps, int calls, const std::function<void(int)>& fn) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    for (int i = 0; i < calls; ++i) fn(i);
    t.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / calls);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

volatile double sink = 0.0;

double pairTime(const std::string& geometry, int reps, CollisionWorldOptions o = {}) {
  RobotModel model = oneBody(geometry);
  KinematicsData data(model);
  CollisionWorld world(model, {}, o);
  const int e =
      world.addEnvironmentObject("box", Shape::box(0.3, 0.2, 0.25), pose(0.5, 0.05, 0.02, 0.4));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
  return medianUs(reps, 2000, [&](int i) {
    q[1] = 0.001 * (i % 100);  // yaw: a new configuration each call
    forwardKinematics(model, data, q);
    world.update(data);
    sink = sink + world.pairDistance(0, e).distance;
  });
}

// Per-pair narrowphase figures: the "pair" object.
void printPairs(int reps, const std::string& sphere) {
  CollisionWorldOptions bvh;
  bvh.mesh_mode = CollisionWorldOptions::MeshMode::Bvh;
  CollisionWorldOptions loose;
  loose.distance_tolerance = 1e-6;
  std::printf("  \"pair\": {\n");
  std::printf("    \"box_box\": %.3f,\n", pairTime("<box size=\"0.2 0.3 0.1\"/>", reps));
  std::printf("    \"cylinder_box\": %.3f,\n",
              pairTime("<cylinder radius=\"0.05\" length=\"0.3\"/>", reps));
  std::printf("    \"cylinder_box_tol_1e-6\": %.3f,\n",
              pairTime("<cylinder radius=\"0.05\" length=\"0.3\"/>", reps, loose));
  std::printf("    \"sphere_box\": %.3f,\n", pairTime("<sphere radius=\"0.1\"/>", reps));
  std::printf("    \"convex198_box\": %.3f,\n",
              pairTime("<mesh filename=\"" + sphere + "\"/>", reps));
  std::printf("    \"bvh198_box\": %.3f\n  },\n",
              pairTime("<mesh filename=\"" + sphere + "\"/>", reps, bvh));
}

// Capsule (not a URDF primitive): the attached object of the default robot against a box.
void printCapsule(int reps) {
  RobotModel model = DefaultRobot::load(std::string(PIVOTPLAN_DATA_DIR) + "/urdf/donbot.urdf");
  ObjectModel o;
  o.mass = 0.4;
  o.mu = 0.5;
  o.shape = Shape::capsule(0.03, 0.15);
  o.width = 0.06;
  model.attachObject(o);
  KinematicsData data(model);
  CollisionWorld world(model);
  const int e = world.addEnvironmentObject("box", Shape::box(0.3, 0.2, 0.25), pose(1.2, 0.0, 0.9));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
  q[4] = -1.2;
  const int obj = world.geometryIndex("object");
  forwardKinematics(model, data, q);
  world.update(data);
  const double t =
      medianUs(reps, 5000, [&](int) { sink = sink + world.pairDistance(obj, e).distance; });
  std::printf("  \"capsule_box_no_fk\": %.3f,\n", t);
}

// The shelf-like scene of 11 boxes: gondola (front at x = 1.05 m, 1.0 wide, 0.5 deep), a floor,
// four layers, two items and a desk.
void addShelfScene(CollisionWorld& world) {
  const double x0 = 1.05;
  world.addEnvironmentObject("floor", Shape::box(6, 6, 0.02), pose(0, 0, -0.01));
  world.addEnvironmentObject("back", Shape::box(0.02, 1.0, 1.6), pose(x0 + 0.5, 0, 0.8));
  world.addEnvironmentObject("side_l", Shape::box(0.5, 0.02, 1.6), pose(x0 + 0.25, 0.5, 0.8));
  world.addEnvironmentObject("side_r", Shape::box(0.5, 0.02, 1.6), pose(x0 + 0.25, -0.5, 0.8));
  for (double z : {0.2, 0.6, 0.93, 1.31})
    world.addEnvironmentObject("layer_" + std::to_string(z), Shape::box(0.5, 1.0, 0.02),
                               pose(x0 + 0.25, 0, z));
  world.addEnvironmentObject("item_1", Shape::box(0.08, 0.08, 0.2), pose(x0 + 0.2, 0.3, 0.71));
  world.addEnvironmentObject("item_2", Shape::cylinder(0.04, 0.22), pose(x0 + 0.2, -0.3, 0.72));
  world.addEnvironmentObject("desk", Shape::box(0.6, 0.8, 0.04), pose(0.0, 1.0, 0.72));
}

// Full step query: the default robot holding an object in the shelf scene: the "full" object.
void printFullStep(int reps) {
  RobotModel model = DefaultRobot::load(std::string(PIVOTPLAN_DATA_DIR) + "/urdf/donbot.urdf");
  const auto t_acm0 = Clock::now();
  const AllowedCollisionMatrix acm = AllowedCollisionMatrix::compute(model);
  const double acm_ms = std::chrono::duration<double, std::milli>(Clock::now() - t_acm0).count();
  ObjectModel o;
  o.mass = 0.4;
  o.mu = 0.5;
  o.shape = Shape::box(0.07, 0.06, 0.18);
  o.X_OS = pose(0, 0, -0.07);
  o.width = 0.07;
  model.attachObject(o);
  KinematicsData data(model);
  CollisionWorld world(model, acm);
  addShelfScene(world);
  Eigen::VectorXd q(model.dof());
  q << 0.1, 0.0, 0.0, 0.0, -1.3, 1.5, -1.8, -1.57, 0.0, 0.2;
  std::vector<DistancePair> out;
  out.reserve(256);
  forwardKinematics(model, data, q);
  world.update(data);
  world.computeDistances(0.3, out);
  const std::size_t pairs = out.size();
  const double t_update = medianUs(reps, 500, [&](int i) {
    q[4] = -1.3 + 1e-4 * (i % 10);
    forwardKinematics(model, data, q);
    world.update(data);
  });
  const double t_dist = medianUs(reps, 200, [&](int i) {
    q[4] = -1.3 + 1e-4 * (i % 10);
    forwardKinematics(model, data, q);
    world.update(data);
    world.computeDistances(0.3, out);
  });
  const double t_min =
      medianUs(reps, 200, [&](int) { sink = sink + world.minDistance().distance; });
  const double t_any = medianUs(reps, 200, [&](int) { sink = sink + world.anyCollision(0.0); });
  std::printf("  \"full\": {\n    \"robot_geometries\": %d,\n    \"environment_objects\": %d,\n",
              world.numRobotGeometries(), world.numEnvironmentObjects());
  std::printf("    \"influence_distance_m\": 0.3,\n    \"pairs_reported\": %zu,\n", pairs);
  std::printf("    \"fk_update_us\": %.2f,\n    \"fk_update_compute_distances_us\": %.2f,\n",
              t_update, t_dist);
  std::printf("    \"min_distance_us\": %.2f,\n    \"any_collision_us\": %.2f,\n", t_min, t_any);
  std::printf("    \"acm_compute_2000_samples_ms\": %.1f,\n    \"acm_entries\": %zu\n  }\n}\n",
              acm_ms, acm.size());
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 15;
  const std::string sphere = writeSphereObj("/tmp/pivotplan_bench_sphere198.obj");
  std::printf(
      "{\n  \"unit\": \"us per call (median of %d batches; includes FK of a 2-dof body)\",\n",
      reps);
  printPairs(reps, sphere);
  printCapsule(reps);
  printFullStep(reps);
  std::remove(sphere.c_str());
  return 0;
}
