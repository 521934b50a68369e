// Mirrors python/pivotplan/knowledge.py (KnowledgeBase.load, _parse_object).
#include "pivotplan/app/knowledge_base.hpp"

#include <algorithm>

#include "config_nodes.hpp"
#include "pivotplan/common/error.hpp"

namespace pivotplan {

namespace {

Eigen::Vector3d vector3(detail::YamlFields& f, const char* key, const Eigen::Vector3d* fallback) {
  const YAML::Node n = f.raw(key);
  if (!n.IsDefined()) {
    if (!fallback) f.fail(key, "missing");
    return *fallback;
  }
  if (!n.IsSequence() || n.size() != 3)
    f.fail(key, "expected a list of 3 numbers, got " + detail::describeNode(n));
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i)
    if (!detail::scalarNumber(n[i], &v[i]))
      f.fail(std::string(key) + "[" + std::to_string(i) + "]",
             "expected a finite number, got " + detail::describeNode(n[i]));
  return v;
}

double positive(detail::YamlFields& f, const char* key) {
  const double v = f.number(key);
  if (!(v > 0)) f.fail(key, "must be > 0, got " + std::to_string(v));
  return v;
}

void parseShape(detail::YamlFields& f, ObjectModel* o) {
  detail::YamlFields shape = f.mapping("shape");
  if (shape.string("type", {"box", "cylinder"}) == "box") {
    const Eigen::Vector3d size = vector3(shape, "size", nullptr);
    for (int i = 0; i < 3; ++i)
      if (!(size[i] > 0))
        shape.fail("size[" + std::to_string(i) + "]",
                   "must be > 0, got " + std::to_string(size[i]));
    o->shape = Shape::box(size.x(), size.y(), size.z());
  } else {
    const double radius = positive(shape, "radius");
    o->shape = Shape::cylinder(radius, positive(shape, "length"));
  }
  shape.checkUnknown();
}

ObjectModel parseObject(const std::string& name, detail::YamlFields& f) {
  ObjectModel o;
  o.name = name;
  o.description = f.string("description", std::string());
  parseShape(f, &o);
  o.mass = positive(f, "mass");
  o.p_OCog = vector3(f, "cog", nullptr);
  o.X_OS.translation() = vector3(f, "shape_center", &o.p_OCog);
  o.mu = positive(f, "mu");
  o.width = f.number("width", o.extent().x());
  if (!(o.width > 0)) f.fail("width", "must be > 0, got " + std::to_string(o.width));
  if (f.has("inertia")) {
    o.inertia = f.number("inertia");
    if (!(o.inertia >= 0)) f.fail("inertia", "must be >= 0, got " + std::to_string(o.inertia));
  }
  f.checkUnknown();
  // ObjectModel's own ranges (mass, mu, bounds of the shape and positions), as Python's
  // knowledge base applies them; its message "object 'E'.<field>: ..." placed in the file.
  try {
    o.validate("object");
  } catch (const InputError& e) {
    std::string rest = e.what();
    const std::string prefix = "object '" + name + "'.";
    if (rest.rfind(prefix, 0) == 0) rest = rest.substr(prefix.size());
    const std::size_t colon = rest.find(": ");
    std::string key = colon == std::string::npos ? "" : rest.substr(0, colon);
    if (key == "p_OCog") key = "cog";
    if (key == "X_OS") key = "shape_center";
    f.fail(key, colon == std::string::npos ? rest : rest.substr(colon + 2));
  }
  return o;
}

}  // namespace

namespace detail {

std::vector<ObjectModel> parseKnowledgeBase(const YAML::Node& node, const std::string& label) {
  YamlFields top(node, label, "");
  top.version();
  YamlFields objs = top.mapping("objects");
  std::vector<ObjectModel> out;
  for (const auto& kv : objs.node()) {
    const std::string name = kv.first.Scalar();
    YamlFields f = objs.mapping(name.c_str());
    out.push_back(parseObject(name, f));
  }
  top.checkUnknown();
  if (out.empty()) top.fail("objects", "no objects");
  std::sort(out.begin(), out.end(),
            [](const ObjectModel& a, const ObjectModel& b) { return a.name < b.name; });
  return out;
}

}  // namespace detail

KnowledgeBase KnowledgeBase::load(const std::string& path, const std::string& label) {
  KnowledgeBase kb;
  kb.objects_ = detail::parseKnowledgeBase(detail::loadYamlFile(path, label), label);
  kb.source_ = path;
  return kb;
}

const ObjectModel* KnowledgeBase::find(const std::string& name) const noexcept {
  for (const auto& o : objects_)
    if (o.name == name) return &o;
  return nullptr;
}

std::string KnowledgeBase::names() const {
  std::string s;
  for (const auto& o : objects_) s += (s.empty() ? "" : ", ") + o.name;
  return s;
}

}  // namespace pivotplan
