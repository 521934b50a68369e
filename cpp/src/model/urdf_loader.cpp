// RobotModel::fromUrdfFile / fromUrdfString: URDF text -> urdfdom model -> structure checks ->
// KDL tree -> chain root..tip -> dofs, bodies and collision geometry, as named steps.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include <console_bridge/console.h>
#include <kdl/chain.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <urdf_parser/urdf_parser.h>

#include "pivotplan/collision/mesh_cache.hpp"
#include "pivotplan/common/constants.hpp"
#include "pivotplan/common/error.hpp"
#include "pivotplan/model/robot_model.hpp"
#include "urdf_elements.hpp"

namespace pivotplan {
namespace fs = std::filesystem;

const char* to_string(MeshCollision mode) {
  switch (mode) {
    case MeshCollision::Hull: return "hull";
    case MeshCollision::Exact: return "exact";
    case MeshCollision::Decompose: return "decompose";
  }
  return "?";
}

namespace {

// Collects what urdfdom and kdl_parser log while parsing, so errors can carry it.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!messages.empty()) messages += "; ";
      messages += text;
    }
  }
  std::string messages;
};

std::mutex& parseMutex() {
  static std::mutex m;
  return m;
}

// Run f with console_bridge's output captured (urdfdom and kdl_parser are not thread-safe
// through it); returns what was logged at warning level or above, and any exception text.
template <class F>
std::string captured(F&& f) {
  std::lock_guard<std::mutex> lock(parseMutex());
  CapturingHandler handler;
  console_bridge::useOutputHandler(&handler);
  try {
    f();
  } catch (const std::exception& e) {
    handler.messages += std::string(handler.messages.empty() ? "" : "; ") + e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  return handler.messages;
}

std::string suffix(const std::string& log) { return log.empty() ? "" : ": " + log; }

// Bounds of the largest component of a joint <axis xyz>: a direction, normalized here; outside
// them the numbers are a typo (and squaring them would overflow or underflow).
constexpr double kMinAxisComponent = 1e-6, kMaxAxisComponent = 1e6;

Eigen::Isometry3d toIsometry(const urdf::Pose& p, const std::string& what) {
  const Eigen::Vector3d t(p.position.x, p.position.y, p.position.z);
  const Eigen::Vector4d r(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  if (!t.allFinite() || !r.allFinite() || !(r.norm() > 0.0))
    throw InputError(what + ": <origin> is not finite (xyz or rpy)");
  validatePosition(t, what, "<origin> xyz");  // FCL's GJK aborts on astronomic poses
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(r[0], r[1], r[2], r[3]).normalized().toRotationMatrix();
  X.translation() = t;
  return X;
}

// --- step 1: urdfdom ---------------------------------------------------------------------------
urdf::ModelInterfaceSharedPtr parseUrdf(const std::string& text, const std::string& where) {
  urdf::ModelInterfaceSharedPtr model;
  const std::string log = captured([&] { model = urdf::parseURDF(text); });
  if (!model) throw InputError(where + " is malformed" + suffix(log));
  // urdfdom's links own their children (shared_ptr) and see their parents weakly, so the links
  // of a cycle of joints (refused in checkStructure) would keep each other alive after the model
  // is gone (LeakSanitizer found it): the model handed out drops every link's children first.
  model =
      urdf::ModelInterfaceSharedPtr(model.get(), [owner = model](urdf::ModelInterface*) mutable {
        for (auto& [name, link] : owner->links_) link->child_links.clear();
        owner.reset();
      });
  // urdfdom skips a <collision> or <visual> element it cannot read and only logs it ("Could
  // not parse collision element for Link [name]"); after a bad <visual> it also stops reading
  // the link's <collision> elements, so both are errors.
  for (const char* what : {"collision", "visual", "eometry"})
    if (log.find(what) != std::string::npos)
      throw InputError(where + ": an element was not read (urdfdom: " + log + ")");
  return model;
}

// --- step 2: structure checks before anything recurses over the tree -----------------------
void checkStructure(const urdf::ModelInterface& urdf, const ModelOptions& options,
                    const std::string& where) {
  if (static_cast<int>(urdf.links_.size()) > options.max_links)
    throw InputError(
        where + ": " + std::to_string(urdf.links_.size()) +
        " links, more than ModelOptions.max_links = " + std::to_string(options.max_links));
  std::unordered_map<std::string, std::string> parent_joint;  // child link -> joint
  for (const auto& [name, joint] : urdf.joints_) {
    auto [it, fresh] = parent_joint.emplace(joint->child_link_name, name);
    if (!fresh)
      throw InputError(where + ": link '" + joint->child_link_name + "' has two parents (joints '" +
                       it->second + "' and '" + name + "')");
  }
  // Depth by an explicit stack (never the call stack). With one parent per link, the walk from
  // the root cannot loop; links it does not reach hang in a cycle of joints (urdfdom takes the
  // one link without a parent as the root and leaves the cycle beside it).
  std::unordered_set<std::string> reached;
  std::vector<std::pair<urdf::LinkConstSharedPtr, int>> stack{{urdf.getRoot(), 1}};
  while (!stack.empty()) {
    auto [link, depth] = stack.back();
    stack.pop_back();
    if (!link) continue;
    reached.insert(link->name);
    if (depth > options.max_depth)
      throw InputError(where + ": the link tree is deeper than ModelOptions.max_depth = " +
                       std::to_string(options.max_depth) + " links (at link '" + link->name + "')");
    for (const auto& c : link->child_links) stack.emplace_back(c, depth + 1);
  }
  for (const auto& [name, link] : urdf.links_) {
    if (reached.count(name)) continue;
    // Walk up from the unreached link until a link repeats: that one lies on the cycle.
    urdf::LinkConstSharedPtr l = link;
    std::unordered_set<std::string> seen;
    while (l && seen.insert(l->name).second) l = l->getParent();
    std::string cycle = l ? l->name : name;
    for (auto k = l ? l->getParent() : nullptr; k && k != l; k = k->getParent())
      cycle += " <- " + k->name;
    throw InputError(where + ": link '" + name + "' is not below the root link '" +
                     (urdf.getRoot() ? urdf.getRoot()->name : std::string("?")) +
                     "': the joints form a cycle (" + cycle + ")");
  }
}

// --- step 3: KDL tree and chain ---------------------------------------------------------------
KDL::Chain extractChain(const urdf::ModelInterface& urdf, const std::string& root,
                        const std::string& tip, const std::string& where) {
  if (!urdf.getLink(root)) throw InputError(where + ": unknown root link '" + root + "'");
  if (!urdf.getLink(tip)) throw InputError(where + ": unknown tip link '" + tip + "'");
  KDL::Tree tree;
  bool ok = false;
  const std::string log = captured([&] { ok = kdl_parser::treeFromUrdfModel(urdf, tree); });
  if (!ok) throw InputError(where + ": kdl_parser could not build a tree" + suffix(log));
  // The tip must lie below the root (KDL would also build a chain upwards, through reversed
  // segments, which is not a kinematic chain of this robot).
  bool below = false;
  for (auto l = urdf.getLink(tip); l && !below; l = l->getParent()) below = l->name == root;
  KDL::Chain chain;
  if (!below || !tree.getChain(root, tip, chain))
    throw InputError(where + ": no chain from root link '" + root + "' to tip link '" + tip +
                     "' (is the tip below the root?)");
  return chain;
}

JointType jointType(const urdf::Joint& j) {
  switch (j.type) {
    case urdf::Joint::REVOLUTE: return JointType::Revolute;
    case urdf::Joint::CONTINUOUS: return JointType::Continuous;
    case urdf::Joint::PRISMATIC: return JointType::Prismatic;
    default: return JointType::Fixed;
  }
}

// --- step 4: the dofs (movable chain joints, in chain order) -----------------------------------
JointInfo chainJoint(const urdf::Joint& j, const std::string& where, bool has_range) {
  const std::string jwhere = where + ": joint '" + j.name + "'";
  if (j.type == urdf::Joint::FLOATING || j.type == urdf::Joint::PLANAR ||
      j.type == urdf::Joint::UNKNOWN)
    throw InputError(jwhere +
                     ": type not supported on the chain (only revolute, continuous, "
                     "prismatic, fixed); model a mobile base as prismatic x, y and a "
                     "continuous yaw joint");
  JointInfo info;
  info.name = j.name;
  info.type = jointType(j);
  if (info.type == JointType::Continuous) {
    info.lower = -kInf;
    info.upper = kInf;
  } else {
    if (!j.limits) throw InputError(jwhere + ": <limit> is missing");
    if (!has_range)
      throw InputError(jwhere +
                       ": <limit> needs both lower and upper (URDF reads a missing one as "
                       "0, which would fix the joint's range to [" +
                       std::to_string(j.limits->lower) + ", " + std::to_string(j.limits->upper) +
                       "]); a joint without limits is 'continuous'");
    info.lower = j.limits->lower;
    info.upper = j.limits->upper;
    if (!(info.lower <= info.upper)) throw InputError(jwhere + ": limit lower > upper");
    // A prismatic joint's position is a length that reaches the collision world (kinematics).
    if (info.type == JointType::Prismatic &&
        !(std::abs(info.lower) <= kMaxCoordinate && std::abs(info.upper) <= kMaxCoordinate))
      throw InputError(jwhere + ": <limit> lower and upper of a prismatic joint must be within +-" +
                       formatNumber(kMaxCoordinate) + " m (got [" + formatNumber(info.lower) +
                       ", " + formatNumber(info.upper) + "])");
  }
  if (!j.limits || !(j.limits->velocity > 0.0) || !std::isfinite(j.limits->velocity))
    throw InputError(jwhere + ": <limit velocity> must be positive");
  info.velocity_limit = j.limits->velocity;
  return info;
}

}  // namespace

// Steps 5-8 fill the model's members (UrdfBuilder is RobotModel's friend).
struct UrdfBuilder {
  RobotModel& model;
  const urdf::ModelInterface& urdf;
  const ModelOptions& options;
  const std::string& where;
  const std::string& base_dir;
  const UrdfElementFacts& facts;
  std::unordered_map<std::string, int> dof_of_link;

  void addChainJoints(const KDL::Chain& chain);
  void addBodies(const std::string& root);
  Body makeBody(const urdf::Link& link, int parent);
  void addGeometries(const urdf::Link& link, int body);
  Shape collisionShape(const urdf::Collision& col, const std::string& link,
                       const std::string& gwhere, std::shared_ptr<MeshReport>* report);
  Shape meshShape(const urdf::Mesh& mesh, const std::string& link, const std::string& gwhere,
                  std::shared_ptr<MeshReport>* report);
  void checkOptions();
  void checkMimics();
};

void UrdfBuilder::addChainJoints(const KDL::Chain& chain) {
  for (unsigned i = 0; i < chain.getNrOfSegments(); ++i) {
    const KDL::Segment& seg = chain.getSegment(i);
    model.chain_segments_.push_back(seg.getName());
    const auto link = urdf.getLink(seg.getName());
    if (!link || !link->parent_joint) continue;  // the root segment
    const urdf::Joint& j = *link->parent_joint;
    // kdl_parser turns floating and planar joints into fixed segments with a warning: check
    // the URDF's type, not KDL's.
    if (j.type == urdf::Joint::FIXED) continue;
    dof_of_link[seg.getName()] = static_cast<int>(model.joints_.size());
    model.joints_.push_back(chainJoint(j, where, !facts.joints_without_range.count(j.name)));
  }
  model.robot_dof_ = static_cast<int>(model.joints_.size());
}

// --- step 5: the bodies: the root and all its descendants, parents before children -----------
void UrdfBuilder::addBodies(const std::string& root) {
  // Pre-order depth-first by an explicit stack (children in URDF order).
  std::vector<std::pair<urdf::LinkConstSharedPtr, int>> stack{{urdf.getLink(root), -1}};
  while (!stack.empty()) {
    auto [link, parent] = stack.back();
    stack.pop_back();
    const int index = static_cast<int>(model.bodies_.size());
    Body b = makeBody(*link, parent);
    model.body_index_[b.name] = index;
    model.bodies_.push_back(b);
    if (b.dof >= 0) model.joints_[b.dof].body = index;
    addGeometries(*link, index);
    for (auto it = link->child_links.rbegin(); it != link->child_links.rend(); ++it)
      stack.emplace_back(*it, index);
  }
}

Body UrdfBuilder::makeBody(const urdf::Link& link, int parent) {
  Body b;
  b.name = link.name;
  b.parent = parent;
  if (parent < 0) return b;
  const urdf::Joint& j = *link.parent_joint;
  const std::string jwhere = where + ": joint '" + j.name + "'";
  b.joint_name = j.name;
  b.X_PJ = toIsometry(j.parent_to_joint_origin_transform, jwhere);
  b.joint_type = jointType(j);  // floating/planar off the chain: frozen (fixed)
  if (b.joint_type != JointType::Fixed) {
    const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
    // Scaled by its largest component before normalizing: the norm of 1e300 1e300 1e300
    // overflows (normalized() then gives zero) and that of 1e-300 0 0 underflows.
    const double largest = axis.cwiseAbs().maxCoeff();
    if (!(largest >= kMinAxisComponent && largest <= kMaxAxisComponent))
      throw InputError(jwhere + ": <axis xyz> [" + formatNumber(axis.x()) + " " +
                       formatNumber(axis.y()) + " " + formatNumber(axis.z()) +
                       "] is not a direction: zero, non-finite, or its largest component "
                       "outside [" +
                       formatNumber(kMinAxisComponent) + ", " + formatNumber(kMaxAxisComponent) +
                       "] in magnitude");
    b.axis_J = (axis / largest).normalized();
  }
  const auto it = dof_of_link.find(link.name);
  if (it != dof_of_link.end()) b.dof = it->second;
  return b;
}

// --- step 6: collision geometry (never dropped: a bad element is an error) --------------------
void UrdfBuilder::addGeometries(const urdf::Link& link, int body) {
  int k = 0;
  for (const auto& col : link.collision_array) {
    const std::string gwhere =
        where + ": link '" + link.name + "' <collision> " + std::to_string(k);
    if (!col) throw InputError(gwhere + " could not be read");
    CollisionGeometry g;
    g.body = body;
    g.name = link.name + "/" + std::to_string(k++);
    g.X_BS = toIsometry(col->origin, gwhere);
    std::shared_ptr<MeshReport> report;
    g.shape = collisionShape(*col, link.name, gwhere, &report);
    g.shape.validate(gwhere);
    if (report) {
      report->geometry = g.name;
      g.mesh_report = report;
    }
    model.link_geometries_.push_back(g);
  }
  // Visual elements are not used here, but their numbers are checked as collision ones are
  // (a viewer reads them): a finite origin within +-kMaxCoordinate, valid dimensions.
  k = 0;
  for (const auto& vis : link.visual_array) {
    const std::string vwhere = where + ": link '" + link.name + "' <visual> " + std::to_string(k++);
    if (!vis) throw InputError(vwhere + " could not be read");
    toIsometry(vis->origin, vwhere);
    if (!vis->geometry) continue;  // urdfdom requires a geometry; nothing to check
    const urdf::Geometry& geo = *vis->geometry;
    switch (geo.type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(geo);
        Shape::box(box.dim.x, box.dim.y, box.dim.z).validate(vwhere);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(geo);
        Shape::cylinder(c.radius, c.length).validate(vwhere);
        break;
      }
      case urdf::Geometry::SPHERE:
        Shape::sphere(static_cast<const urdf::Sphere&>(geo).radius).validate(vwhere);
        break;
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(geo);
        Shape::mesh(mesh.filename, Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z))
            .validate(vwhere);
        break;
      }
    }
  }
}

Shape UrdfBuilder::collisionShape(const urdf::Collision& col, const std::string& link,
                                  const std::string& gwhere, std::shared_ptr<MeshReport>* report) {
  if (!col.geometry) throw InputError(gwhere + ": <geometry> is empty or unreadable");
  switch (col.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*col.geometry);
      return Shape::box(box.dim.x, box.dim.y, box.dim.z);
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(*col.geometry);
      return Shape::cylinder(c.radius, c.length);
    }
    case urdf::Geometry::SPHERE:
      return Shape::sphere(static_cast<const urdf::Sphere&>(*col.geometry).radius);
    case urdf::Geometry::MESH:
      return meshShape(static_cast<const urdf::Mesh&>(*col.geometry), link, gwhere, report);
  }
  throw InputError(gwhere + ": unknown geometry type");
}

namespace {

std::string resolveMesh(const std::string& filename, const std::string& base_dir,
                        const ModelOptions& options, const std::string& where) {
  std::string path = filename;
  const std::string file_prefix = "file://";
  if (path.rfind(file_prefix, 0) == 0) path = path.substr(file_prefix.size());
  if (path.rfind("package://", 0) == 0) {
    try {
      return RobotModel::resolvePackageUrl(path, options);
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());
    }
  }
  fs::path p(path);
  if (p.is_relative()) p = fs::path(base_dir) / p;
  if (!fs::exists(p)) throw InputError(where + ": mesh file '" + p.string() + "' does not exist");
  return fs::absolute(p).lexically_normal().string();
}

}  // namespace

Shape UrdfBuilder::meshShape(const urdf::Mesh& mesh, const std::string& link,
                             const std::string& gwhere, std::shared_ptr<MeshReport>* report) {
  const std::string path = resolveMesh(mesh.filename, base_dir, options, gwhere);
  const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
  if (!scale.allFinite()) throw InputError(gwhere + ": mesh scale is not finite");
  Shape::mesh(path, scale).validate(gwhere);  // the scale's bounds, before the hull is made
  MeshCollision mode = options.mesh_collision;
  const auto it = options.link_mesh_collision.find(link);
  if (it != options.link_mesh_collision.end()) mode = it->second;
  if (mode == MeshCollision::Decompose)
    throw InputError(gwhere +
                     ": mesh mode 'decompose' (convex decomposition) is not available "
                     "in this build; use 'hull' or 'exact' for link '" +
                     link + "'");
  const HullInfo info = mode == MeshCollision::Hull
                            ? MeshCache(RobotModel::cacheDir(options)).hull(path, gwhere)
                            : MeshCache::inspect(path, gwhere);
  auto r = std::make_shared<MeshReport>();
  const double s = std::abs(scale.x() * scale.y() * scale.z());
  r->link = link;
  r->source_path = path;
  r->used_path = info.path;
  r->mode = mode;
  r->closed = info.closed;
  r->convex = info.convex;
  r->mesh_volume = s * info.mesh_volume;
  r->hull_volume = s * info.hull_volume;
  r->cache_hit = info.cache_hit;
  *report = r;
  return Shape::mesh(info.path, scale);
}

namespace {

const char* urdfTypeName(const urdf::Joint& j) {
  switch (j.type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "of unknown type";
  }
}

}  // namespace

// --- step 7: the options against the model ----------------------------------------------------
namespace {

// A list of joint names of the options must not name a joint twice.
void requireDistinct(const std::vector<std::string>& names, const std::string& where,
                     const char* option) {
  std::unordered_set<std::string> seen;
  for (const std::string& n : names)
    if (!seen.insert(n).second)
      throw InputError(where + ": ModelOptions." + option + " lists joint '" + n + "' twice");
}

}  // namespace

void UrdfBuilder::checkOptions() {
  if (!(options.max_gripper_opening > 0.0) || !std::isfinite(options.max_gripper_opening))
    throw InputError("ModelOptions.max_gripper_opening must be positive and finite");
  requireDistinct(options.finger_joints, where, "finger_joints");
  requireDistinct(options.base_joints, where, "base_joints");
  const double half = 0.5 * options.max_gripper_opening;
  for (const std::string& fj : options.finger_joints) {
    bool found = false;
    for (const Body& b : model.bodies_)
      if (b.joint_name == fj) {
        found = true;
        if (b.dof >= 0)
          throw InputError(where + ": finger joint '" + fj +
                           "' lies on the chain; fingers must branch off it");
      }
    if (!found) throw InputError(where + ": unknown finger joint '" + fj + "'");
    // Each finger is frozen at half the opening, a length in [0, max_gripper_opening / 2]: the
    // joint must be prismatic and its limits must hold that range.
    const urdf::JointConstSharedPtr j = urdf.getJoint(fj);
    const std::string fwhere = where + ": finger joint '" + fj + "'";
    if (j->type != urdf::Joint::PRISMATIC)
      throw InputError(fwhere + " is " + urdfTypeName(*j) +
                       "; finger joints must be prismatic (each is set to half the gripper "
                       "opening [m])");
    if (!j->limits || facts.joints_without_range.count(fj))
      throw InputError(fwhere + ": <limit> needs both lower and upper");
    const double lo = j->limits->lower, hi = j->limits->upper;
    if (!(lo <= hi))
      throw InputError(fwhere + ": limit lower " + formatNumber(lo) + " > upper " +
                       formatNumber(hi));
    constexpr double kTol = 1e-9;  // [m]: "0.055" for half of "0.11"
    if (!(lo <= kTol && hi >= half - kTol))
      throw InputError(fwhere + ": its limits [" + formatNumber(lo) + ", " + formatNumber(hi) +
                       "] m do not hold the finger positions [0, " + formatNumber(half) +
                       "] m (half of ModelOptions.max_gripper_opening = " +
                       formatNumber(options.max_gripper_opening) +
                       " m; pivotplan sets each finger to half the opening)");
  }
  for (const std::string& bj : options.base_joints) {
    bool found = false;
    for (const JointInfo& j : model.joints_) found = found || j.name == bj;
    if (!found) throw InputError(where + ": base joint '" + bj + "' is not a joint of the chain");
  }
  if (options.pivot_joint.empty())
    throw InputError(where + ": ModelOptions.pivot_joint: empty name");
  if (urdf.getJoint(options.pivot_joint))
    throw InputError(where + ": ModelOptions.pivot_joint '" + options.pivot_joint +
                     "' is the name of a joint of the URDF; the virtual pivot joint needs a "
                     "name of its own (a trajectory names each joint once)");
  checkMimics();
  for (const auto& [link, mode] : options.link_mesh_collision)
    if (!urdf.getLink(link))
      throw InputError(where + ": ModelOptions.link_mesh_collision names unknown link '" + link +
                       "'");
  if (!(options.pivot_velocity_limit > 0.0) || !std::isfinite(options.pivot_velocity_limit))
    throw InputError("ModelOptions.pivot_velocity_limit must be positive and finite");
  closingFrame(options.pivot_axis_T);  // a closing axis perpendicular to the approach z_T
  for (double m : {options.security_margin, options.object_margin})
    if (!std::isnan(m) && !(m >= 0.0 && std::isfinite(m)))
      throw InputError("ModelOptions margins must be >= 0 and finite, or NaN (unset)");
}

// <mimic> is not modelled: every chain joint is an independent dof, every other joint frozen
// (fingers at half the opening, the rest at 0). A mimic joint is accepted only where the
// freezing gives what the mimic says: both it and the joint it follows are finger joints with
// multiplier 1 and offset 0, or both are frozen at 0 and the offset is 0.
void UrdfBuilder::checkMimics() {
  enum class Role { Dof, Finger, Zero };
  auto role = [&](const std::string& joint) {
    for (const JointInfo& j : model.joints_)
      if (j.name == joint) return Role::Dof;
    for (const std::string& fj : options.finger_joints)
      if (fj == joint) return Role::Finger;
    return Role::Zero;  // fixed, off the chain, or outside the model (below no root)
  };
  for (const Body& b : model.bodies_) {
    if (b.joint_name.empty()) continue;
    const urdf::JointConstSharedPtr j = urdf.getJoint(b.joint_name);
    if (!j || !j->mimic) continue;
    const urdf::JointMimic& m = *j->mimic;
    const std::string jwhere =
        where + ": joint '" + j->name + "' <mimic joint='" + m.joint_name + "'>";
    if (!urdf.getJoint(m.joint_name)) throw InputError(jwhere + ": no such joint");
    const Role self = role(j->name), master = role(m.joint_name);
    if (self == Role::Dof)
      throw InputError(jwhere +
                       ": mimic joints are not supported on the planned chain (it would be "
                       "planned as an independent joint)");
    if (master == Role::Dof)
      throw InputError(jwhere + ": mimic joints are not supported: it follows the chain joint '" +
                       m.joint_name + "', which is planned, while it would stay frozen");
    const bool same =
        self == master && m.offset == 0.0 && (self == Role::Zero || m.multiplier == 1.0);
    if (!same)
      throw InputError(jwhere + " (multiplier " + formatNumber(m.multiplier) + ", offset " +
                       formatNumber(m.offset) +
                       "): mimic joints are not supported (pivotplan freezes finger joints at "
                       "half the opening and other joints off the chain at 0; only a finger "
                       "following a finger with multiplier 1 and offset 0, or a frozen joint "
                       "following a frozen one with offset 0, agrees with that)");
  }
}

RobotModel RobotModel::fromUrdfFile(const std::string& path, const std::string& root,
                                    const std::string& tip, const ModelOptions& options) {
  std::ifstream in(path);
  if (!in) throw InputError("URDF file '" + path + "' cannot be opened");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string base = fs::absolute(fs::path(path)).parent_path().string();
  return fromUrdfString(ss.str(), root, tip, options, path, base);
}

RobotModel RobotModel::fromUrdfString(const std::string& urdf_text, const std::string& root,
                                      const std::string& tip, const ModelOptions& options,
                                      const std::string& source, const std::string& base_dir) {
  const std::string where = "URDF '" + source + "'";
  const urdf::ModelInterfaceSharedPtr urdf = parseUrdf(urdf_text, where);
  const UrdfElementFacts facts = checkUrdfElements(urdf_text, where);
  checkStructure(*urdf, options, where);
  const KDL::Chain chain = extractChain(*urdf, root, tip, where);
  RobotModel model;
  model.source_ = source;
  model.urdf_ = urdf_text;
  model.options_ = options;
  UrdfBuilder builder{model, *urdf, options, where, base_dir, facts, {}};
  builder.addChainJoints(chain);
  builder.addBodies(root);
  model.tip_body_ = model.body_index_.at(tip);
  builder.checkOptions();
  model.options_.pivot_axis_T.normalize();
  model.setGripperOpening(options.gripper_opening);
  return model;
}

std::vector<MeshReport> RobotModel::meshReport(const RobotModel& model) {
  std::vector<MeshReport> out;
  for (const auto& g : model.collisionGeometries())
    if (g.mesh_report) out.push_back(*g.mesh_report);
  return out;
}

std::string RobotModel::cacheDir(const ModelOptions& options) {
  return options.cache_dir.empty() ? MeshCache::defaultDir() : options.cache_dir;
}

}  // namespace pivotplan
