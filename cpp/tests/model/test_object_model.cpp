// ObjectModel: its derived geometry (extent, bounds, the gripped face), its inertia (the
// uniform solid's by default) and its validation, against references computed here from the
// shape's corners and by numerical integration.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "../common/expect_input_error.hpp"
#include "pivotplan/common/error.hpp"
#include "pivotplan/model/object_model.hpp"

using namespace pivotplan;
using pivotplan::test::expectInputError;

namespace {

ObjectModel boxObject(const Eigen::Vector3d& size, const Eigen::Isometry3d& X_OS) {
  ObjectModel o;
  o.name = "E";
  o.mass = 0.4;
  o.mu = 0.5;
  o.p_OCog = X_OS.translation();
  o.shape = Shape::box(size.x(), size.y(), size.z());
  o.X_OS = X_OS;
  o.width = size.x();
  return o;
}

// Reference: the axis-aligned bounds in O of the box's 8 corners.
void cornerBounds(const ObjectModel& o, Eigen::Vector3d* lo, Eigen::Vector3d* hi) {
  *lo = Eigen::Vector3d::Constant(1e9);
  *hi = Eigen::Vector3d::Constant(-1e9);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c((i & 1 ? 0.5 : -0.5) * o.shape.size.x(),
                            (i & 2 ? 0.5 : -0.5) * o.shape.size.y(),
                            (i & 4 ? 0.5 : -0.5) * o.shape.size.z());
    const Eigen::Vector3d p = o.X_OS * c;
    *lo = lo->cwiseMin(p);
    *hi = hi->cwiseMax(p);
  }
}

// Reference: the inertia about the axis along x_O through the point a (in O) of a uniform box
// (axis-aligned in O, centre c, edges s, mass m), by the midpoint rule on an n^3 grid.
double gridInertia(double m, const Eigen::Vector3d& c, const Eigen::Vector3d& s,
                   const Eigen::Vector3d& a, int n) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector3d p =
            c + Eigen::Vector3d((i + 0.5) / n - 0.5, (j + 0.5) / n - 0.5, (k + 0.5) / n - 0.5)
                    .cwiseProduct(s);
        sum += (p - a).tail<2>().squaredNorm();
      }
  return m * sum / (static_cast<double>(n) * n * n);
}

}  // namespace

TEST(ObjectModel, ExtentOfARotatedBoxIsTheBoundsOfItsCorners) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.01, -0.02, 0.07);
  const ObjectModel o = boxObject(Eigen::Vector3d(0.06, 0.08, 0.16), X);
  Eigen::Vector3d lo, hi;
  cornerBounds(o, &lo, &hi);
  EXPECT_LT((o.boundsLo() - lo).norm(), 1e-14);
  EXPECT_LT((o.boundsHi() - hi).norm(), 1e-14);
  EXPECT_LT((o.extent() - (hi - lo)).norm(), 1e-14);
}

TEST(ObjectModel, CylinderExtentFollowsItsAxis) {
  ObjectModel o;
  o.shape = Shape::cylinder(0.03, 0.2);
  EXPECT_EQ(o.extent(), Eigen::Vector3d(0.06, 0.06, 0.2));  // axis along z_O
  o.X_OS.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_LT((o.extent() - Eigen::Vector3d(0.06, 0.2, 0.06)).norm(), 1e-15);  // axis along y_O
}

TEST(ObjectModel, FaceIsTheYzExtentGrownToTheGraspPoint) {
  const ObjectModel s = ObjectModel::stockBox();
  EXPECT_NEAR(s.faceLo().x(), -0.03, 1e-15);
  EXPECT_NEAR(s.faceLo().y(), -0.025, 1e-15);
  EXPECT_NEAR(s.faceHi().x(), 0.03, 1e-15);
  EXPECT_NEAR(s.faceHi().y(), 0.125, 1e-15);
  // A box entirely on one side of the grasp point: the face still contains it.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0, 0.2, 0.3);
  const ObjectModel far = boxObject(Eigen::Vector3d(0.05, 0.1, 0.1), X);
  EXPECT_EQ(far.faceLo(), Eigen::Vector2d(0.0, 0.0));
  EXPECT_NEAR(far.faceHi().x(), 0.25, 1e-15);
  EXPECT_NEAR(far.faceHi().y(), 0.35, 1e-15);
  // A mesh's face is unknown: NaN, which the simulator refuses.
  ObjectModel mesh = far;
  mesh.shape = Shape::mesh("/some/mesh.stl");
  EXPECT_FALSE(mesh.faceLo().allFinite());
  EXPECT_FALSE(mesh.faceHi().allFinite());
}

TEST(ObjectModel, DefaultInertiaIsTheUniformSolidsByIntegration) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.0, 0.01, 0.06);
  ObjectModel o = boxObject(Eigen::Vector3d(0.06, 0.07, 0.16), X);
  ASSERT_TRUE(std::isnan(o.inertia));
  const Eigen::Vector3d c = X.translation(), s = o.shape.size;
  // About the CoG (the box's centre here) and about the grasp point (parallel axis); the
  // midpoint rule underestimates by 1 / n^2 = 1e-4 relative at n = 100.
  const double ref_cog = gridInertia(o.mass, c, s, c, 100);
  const double ref_grasp = gridInertia(o.mass, c, s, Eigen::Vector3d::Zero(), 100);
  EXPECT_NEAR(o.inertiaCog(), ref_cog, 2e-4 * ref_cog);
  EXPECT_NEAR(o.inertiaGraspPoint(), ref_grasp, 2e-4 * ref_grasp);
  o.inertia = 2e-3;  // a given inertia is used as is
  EXPECT_EQ(o.inertiaCog(), 2e-3);
  EXPECT_DOUBLE_EQ(o.inertiaGraspPoint(), 2e-3 + o.mass * (0.01 * 0.01 + 0.06 * 0.06));
}

TEST(ObjectModel, ValidateNamesTheField) {
  const ObjectModel good =
      boxObject(Eigen::Vector3d(0.06, 0.06, 0.1), Eigen::Isometry3d::Identity());
  EXPECT_NO_THROW(good.validate());
  ObjectModel o = good;
  o.mass = -1.0;
  expectInputError([&] { o.validate("kb"); }, {"kb 'E'.mass", "-1"});
  o = good;
  o.width = std::numeric_limits<double>::infinity();
  expectInputError([&] { o.validate(); }, "'E'.width");
  o = good;
  o.mu = std::nan("");
  expectInputError([&] { o.validate(); }, "'E'.mu");
  o = good;
  o.inertia = -1e-3;
  expectInputError([&] { o.validate(); }, "'E'.inertia");
  o = good;
  o.p_OCog.y() = std::nan("");
  expectInputError([&] { o.validate(); }, "'E'.p_OCog");
  o = good;
  o.X_OS.matrix()(0, 1) = 0.5;  // not a rotation
  expectInputError([&] { o.validate(); }, "'E'.X_OS");
  o = good;
  o.shape = Shape::box(0.06, 0.0, 0.1);
  expectInputError([&] { o.validate(); }, {"'E'.shape", "size y"});
  o = good;
  o.name.clear();
  expectInputError([&] { o.validate(); }, "object.name");
}

TEST(ObjectModel, ValidateRefusesUnphysicalMassFrictionInertiaAndFarPositions) {
  // Mass 0, 1e-300 or 1e308 kg and mu 0 planned "Success", and the simulator then ran on
  // NaN samples; a shape centre at 1e154 m reached FCL.
  const ObjectModel good =
      boxObject(Eigen::Vector3d(0.06, 0.06, 0.1), Eigen::Isometry3d::Identity());
  ObjectModel o = good;
  for (double m : {0.0, 1e-300, 9e-5, 1001.0, 1e308}) {
    SCOPED_TRACE(m);
    o.mass = m;
    expectInputError([&] { o.validate("kb"); }, {"kb 'E'.mass", "must be in [0.0001, 1000] kg"});
  }
  o.mass = 1e-4;
  EXPECT_NO_THROW(o.validate());
  o.mass = 1e3;
  EXPECT_NO_THROW(o.validate());
  o = good;
  for (double mu : {0.0, -0.5, 10.5, std::numeric_limits<double>::infinity()}) {
    SCOPED_TRACE(mu);
    o.mu = mu;
    expectInputError([&] { o.validate(); }, {"'E'.mu", "must be in (0, 10]"});
  }
  o.mu = 10.0;
  EXPECT_NO_THROW(o.validate());
  o = good;
  o.inertia = 1e308;
  expectInputError([&] { o.validate(); }, {"'E'.inertia", "[0, 1000] kg m^2"});
  o = good;
  o.X_OS.translation() = Eigen::Vector3d(0, 0, 1e154);
  expectInputError([&] { o.validate(); }, {"'E'.X_OS", "within +-1000 m", "1e+154"});
  o = good;
  o.p_OCog = Eigen::Vector3d(0, -2e3, 0.05);
  expectInputError([&] { o.validate(); }, {"'E'.p_OCog", "within +-1000 m", "-2000"});
  o = good;
  o.shape = Shape::box(0.06, 0.09, 1e300);
  expectInputError([&] { o.validate(); }, {"'E'.shape", "size z must be at most 1000 m"});
  EXPECT_ANY_THROW(ObjectModel().validate());  // mass and mu not set
}
