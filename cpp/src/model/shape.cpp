#include "pivotplan/model/shape.hpp"

#include <cmath>

#include "pivotplan/common/error.hpp"

namespace pivotplan {

const char* to_string(Shape::Type type) {
  switch (type) {
    case Shape::Type::Box: return "box";
    case Shape::Type::Cylinder: return "cylinder";
    case Shape::Type::Sphere: return "sphere";
    case Shape::Type::Capsule: return "capsule";
    case Shape::Type::Mesh: return "mesh";
  }
  return "?";
}

Shape Shape::box(double sx, double sy, double sz) {
  Shape s;
  s.type = Type::Box;
  s.size << sx, sy, sz;
  return s;
}
Shape Shape::cylinder(double radius, double length) {
  Shape s;
  s.type = Type::Cylinder;
  s.radius = radius;
  s.length = length;
  return s;
}
Shape Shape::sphere(double radius) {
  Shape s;
  s.type = Type::Sphere;
  s.radius = radius;
  return s;
}
Shape Shape::capsule(double radius, double length) {
  Shape s;
  s.type = Type::Capsule;
  s.radius = radius;
  s.length = length;
  return s;
}
Shape Shape::mesh(const std::string& path, const Eigen::Vector3d& scale) {
  Shape s;
  s.type = Type::Mesh;
  s.mesh_path = path;
  s.scale = scale;
  return s;
}

double Shape::bounding_radius() const {
  switch (type) {
    case Type::Box: return 0.5 * size.norm();
    case Type::Cylinder: return std::hypot(radius, 0.5 * length);
    case Type::Sphere: return radius;
    case Type::Capsule: return radius + 0.5 * length;
    case Type::Mesh: return 0.0;
  }
  return 0.0;
}

void validatePosition(const Eigen::Vector3d& p, const std::string& what, const char* field) {
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(p[i]) <= kMaxCoordinate))
      throw InputError(what + ": " + field + " " + "xyz"[i] + " must be finite and within +-" +
                       formatNumber(kMaxCoordinate) + " m (got " + formatNumber(p[i]) + ")");
}

void Shape::validate(const std::string& what) const {
  auto positive = [&](double v, const char* field) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw InputError(what + ": " + to_string(type) + " " + field +
                       " must be positive and finite (got " + std::to_string(v) + ")");
    if (v > kMaxCoordinate)
      throw InputError(what + ": " + to_string(type) + " " + field + " must be at most " +
                       formatNumber(kMaxCoordinate) + " m (got " + formatNumber(v) + ")");
  };
  auto scaleOk = [&](double v, const char* field) {
    if (!(v >= kMinMeshScale && v <= kMaxMeshScale))
      throw InputError(what + ": mesh " + field + " must be positive and finite, in [" +
                       formatNumber(kMinMeshScale) + ", " + formatNumber(kMaxMeshScale) +
                       "] (got " + formatNumber(v) + ")");
  };
  switch (type) {
    case Type::Box:
      positive(size.x(), "size x");
      positive(size.y(), "size y");
      positive(size.z(), "size z");
      break;
    case Type::Cylinder:
    case Type::Capsule:
      positive(radius, "radius");
      positive(length, "length");
      break;
    case Type::Sphere: positive(radius, "radius"); break;
    case Type::Mesh:
      if (mesh_path.empty()) throw InputError(what + ": mesh path is empty");
      scaleOk(scale.x(), "scale x");
      scaleOk(scale.y(), "scale y");
      scaleOk(scale.z(), "scale z");
      break;
  }
}

}  // namespace pivotplan
