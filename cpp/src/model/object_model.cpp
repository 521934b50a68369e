#include "pivotplan/model/object_model.hpp"

#include <algorithm>
#include <cmath>

#include "pivotplan/common/error.hpp"

namespace pivotplan {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The shape's own axis-aligned box in S (edge lengths [m]); NaN for a mesh.
Eigen::Vector3d ownBox(const Shape& s) noexcept {
  const double d = 2.0 * s.radius;
  switch (s.type) {
    case Shape::Type::Box: return s.size;
    case Shape::Type::Cylinder: return {d, d, s.length};
    case Shape::Type::Sphere: return {d, d, d};
    case Shape::Type::Capsule: return {d, d, s.length + d};
    case Shape::Type::Mesh: break;
  }
  return Eigen::Vector3d::Constant(kNaN);
}

}  // namespace

void ObjectModel::validate(const std::string& what) const {
  const std::string where = what + " '" + name + "'.";
  auto fail = [&](const std::string& field, const std::string& msg) {
    throw InputError(where + field + ": " + msg);
  };
  if (name.empty()) throw InputError(what + ".name: must not be empty");
  auto nonnegative = [&](double v, const char* field) {
    if (!(v >= 0.0) || !std::isfinite(v))
      fail(field, "must be >= 0 and finite, got " + std::to_string(v));
  };
  auto within = [&](double v, double lo, double hi, const char* field, const char* unit) {
    if (!(v >= lo && v <= hi))
      fail(field, "must be in [" + formatNumber(lo) + ", " + formatNumber(hi) + "] " + unit +
                      ", got " + formatNumber(v));
  };
  // A physical range: the simulator's dynamics divide by the mass (1e-300 kg overflows) and
  // multiply by it (1e308 kg overflows).
  within(mass, kMinMass, kMaxMass, "mass", "kg");
  nonnegative(width, "width");
  if (!std::isnan(inertia)) within(inertia, 0.0, kMaxInertia, "inertia", "kg m^2");
  auto bounded = [&](const Eigen::Vector3d& p, const char* field) {
    if (!(p.cwiseAbs().maxCoeff() <= kMaxCoordinate))
      fail(field, "components must be within +-" + formatNumber(kMaxCoordinate) + " m, got [" +
                      formatNumber(p.x()) + ", " + formatNumber(p.y()) + ", " +
                      formatNumber(p.z()) + "]");
  };
  if (!p_OCog.allFinite()) fail("p_OCog", "not finite");
  bounded(p_OCog, "p_OCog");
  if (!X_OS.matrix().allFinite()) fail("X_OS", "not finite");
  bounded(X_OS.translation(), "X_OS");
  const Eigen::Matrix3d R = X_OS.linear();
  if (!(R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-6) || R.determinant() < 0 ||
      !X_OS.matrix().row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1)))
    fail("X_OS", "not a rigid transform (orthonormal rotation)");
  shape.validate(where + "shape");
  if (!(mu > 0.0 && mu <= kMaxMu))
    fail("mu", "must be in (0, " + formatNumber(kMaxMu) +
                   "] (the nominal pad/object friction), got " + formatNumber(mu));
}

Eigen::Vector3d ObjectModel::extent() const noexcept {
  return X_OS.linear().cwiseAbs() * ownBox(shape);
}

Eigen::Vector3d ObjectModel::boundsLo() const noexcept {
  return X_OS.translation() - 0.5 * extent();
}

Eigen::Vector3d ObjectModel::boundsHi() const noexcept {
  return X_OS.translation() + 0.5 * extent();
}

// std::min / std::max keep a NaN bound NaN (a mesh's face is unknown, not the grasp point).
Eigen::Vector2d ObjectModel::faceLo() const noexcept {
  const Eigen::Vector3d lo = boundsLo();
  return {std::min(lo.y(), 0.0), std::min(lo.z(), 0.0)};
}

Eigen::Vector2d ObjectModel::faceHi() const noexcept {
  const Eigen::Vector3d hi = boundsHi();
  return {std::max(hi.y(), 0.0), std::max(hi.z(), 0.0)};
}

double ObjectModel::inertiaCog() const noexcept {
  if (!std::isnan(inertia)) return inertia;
  const Eigen::Vector3d e = extent();
  return mass * (e.y() * e.y() + e.z() * e.z()) / 12.0;
}

double ObjectModel::inertiaGraspPoint() const noexcept {
  return inertiaCog() + mass * p_OCog.tail<2>().squaredNorm();
}

ObjectModel ObjectModel::stockBox() {
  ObjectModel o;
  o.name = "box";
  o.description = "the simulator's stock box";
  o.mass = 0.5;
  o.p_OCog = Eigen::Vector3d(0.0, 0.0, 0.05);
  o.shape = Shape::box(0.06, 0.06, 0.15);
  o.X_OS.translation() = Eigen::Vector3d(0.0, 0.0, 0.05);
  o.width = 0.06;
  o.mu = 0.5;
  o.inertia = 5e-4;
  return o;
}

}  // namespace pivotplan
