#include "pivotplan/collision/allowed_collision_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>

#include "mesh_loader.hpp"
#include "pivotplan/collision/collision_world.hpp"
#include "pivotplan/collision/mesh_cache.hpp"
#include "pivotplan/common/constants.hpp"
#include "pivotplan/common/error.hpp"
#include "pivotplan/model/kinematics.hpp"
#include "pivotplan/model/robot_model.hpp"

namespace pivotplan {

using Reason = AllowedCollisionMatrix::Reason;

const char* to_string(Reason reason) {
  switch (reason) {
    case Reason::Adjacent: return "adjacent";
    case Reason::Never: return "never";
    case Reason::Always: return "always";
    case Reason::Object: return "object";
    case Reason::User: return "user";
    case Reason::Disallowed: return "disallowed";
  }
  return "?";
}

namespace {

bool parseReason(const std::string& s, Reason* out) {
  for (Reason r : {Reason::Adjacent, Reason::Never, Reason::Always, Reason::Object, Reason::User,
                   Reason::Disallowed})
    if (s == to_string(r)) {
      *out = r;
      return true;
    }
  return false;
}

void checkName(const std::string& name) {
  if (name.empty()) throw InputError("allowed collision matrix: empty body name");
  for (char c : name)
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == '[' || c == ']' ||
        c == '#' || c == ':' || c == '\'' || c == '"')
      throw InputError("allowed collision matrix: body name '" + name +
                       "' contains a character not allowed (space , [ ] # : quotes)");
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// Uniform double in [0, 1) from the top 53 bits: std::mt19937_64's sequence is fixed by the
// standard, std::uniform_real_distribution's mapping is not, so this is portable.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

struct UnionFind {
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) { return parent[i] == i ? i : parent[i] = find(parent[i]); }
  void unite(int a, int b) { parent[find(a)] = find(b); }
  std::vector<int> parent;
};

}  // namespace

std::pair<std::string, std::string> AllowedCollisionMatrix::key(const std::string& a,
                                                                const std::string& b) {
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

void AllowedCollisionMatrix::set(const std::string& a, const std::string& b, Reason reason) {
  checkName(a);
  checkName(b);
  if (a == b) return;  // a body against itself is never checked
  entries_[key(a, b)] = reason;
}
void AllowedCollisionMatrix::allow(const std::string& a, const std::string& b) {
  set(a, b, Reason::User);
}
void AllowedCollisionMatrix::disallow(const std::string& a, const std::string& b) {
  set(a, b, Reason::Disallowed);
}
void AllowedCollisionMatrix::erase(const std::string& a, const std::string& b) {
  entries_.erase(key(a, b));
}

bool AllowedCollisionMatrix::find(const std::string& a, const std::string& b,
                                  Reason* reason) const {
  const auto it = entries_.find(key(a, b));
  if (it == entries_.end()) return false;
  if (reason) *reason = it->second;
  return true;
}

bool AllowedCollisionMatrix::isAllowed(const std::string& a, const std::string& b) const {
  if (a == b) return true;
  Reason r;
  return find(a, b, &r) && r != Reason::Disallowed;
}

std::vector<AllowedCollisionMatrix::Entry> AllowedCollisionMatrix::entries() const {
  std::vector<Entry> out;
  out.reserve(entries_.size());
  for (const auto& [k, r] : entries_) out.push_back({k.first, k.second, r});
  return out;
}

namespace {

// Bounding sphere of a geometry in its shape frame S: centre c_S [m], radius [m].
struct Sphere {
  Eigen::Vector3d c_S = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

Sphere boundingSphere(const Shape& shape, const std::string& what) {
  Sphere s;
  if (shape.type != Shape::Type::Mesh) {
    s.radius = shape.bounding_radius();
    return s;
  }
  const auto pieces =
      collision_detail::loadMeshPieces(shape.mesh_path, shape.scale, what, kMaxCoordinate);
  Eigen::Vector3d lo = pieces.front().vertices.front(), hi = lo;
  for (const auto& p : pieces)
    for (const auto& v : p.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  s.c_S = 0.5 * (lo + hi);
  for (const auto& p : pieces)
    for (const auto& v : p.vertices) s.radius = std::max(s.radius, (v - s.c_S).norm());
  return s;
}

// The rigid-group rule of compute(): adjacent pairs.
void allowAdjacent(const RobotModel& model, const std::vector<char>& has_geometry,
                   AllowedCollisionMatrix& acm) {
  const int nb = model.numBodies();
  const int object = model.objectBody();
  UnionFind groups(nb);
  for (int b = 0; b < nb; ++b) {
    const Body& body = model.body(b);
    if (b != object && body.parent >= 0 && body.dof < 0) groups.unite(b, body.parent);
  }
  auto allowGroups = [&](int ga, int gb) {
    for (int i = 0; i < nb; ++i) {
      if (!has_geometry[i] || groups.find(i) != ga) continue;
      for (int j = 0; j < nb; ++j)
        if (has_geometry[j] && j != i && groups.find(j) == gb)
          acm.set(model.body(i).name, model.body(j).name, Reason::Adjacent);
    }
  };
  for (int b = 0; b < nb; ++b) {
    if (b == object) continue;
    allowGroups(groups.find(b), groups.find(b));  // inside a rigid group
    const Body& body = model.body(b);
    if (body.parent >= 0 && body.dof >= 0)  // one joint between two rigid groups
      allowGroups(groups.find(b), groups.find(body.parent));
  }
}

// Geometry pairs left to sampling, grouped by body pair.
struct SamplingPairs {
  std::vector<std::pair<int, int>> geom;  // robot geometry pairs
  std::vector<int> slot;                  // body pair index per geometry pair
  std::vector<std::pair<int, int>> body;
};

SamplingPairs samplingPairs(const RobotModel& model, const std::vector<char>& has_geometry,
                            const AllowedCollisionMatrix& acm) {
  const auto& geoms = model.collisionGeometries();
  const int nb = model.numBodies();
  SamplingPairs out;
  std::vector<int> slot_of(static_cast<std::size_t>(nb) * nb, -1);
  for (std::size_t i = 0; i < geoms.size(); ++i)
    for (std::size_t j = i + 1; j < geoms.size(); ++j) {
      int bi = geoms[i].body, bj = geoms[j].body;
      if (bi == bj || !has_geometry[bi] || !has_geometry[bj]) continue;
      if (acm.isAllowed(model.body(bi).name, model.body(bj).name)) continue;
      if (bi > bj) std::swap(bi, bj);
      int& slot = slot_of[bi * nb + bj];
      if (slot < 0) {
        slot = static_cast<int>(out.body.size());
        out.body.emplace_back(bi, bj);
      }
      out.geom.emplace_back(static_cast<int>(i), static_cast<int>(j));
      out.slot.push_back(slot);
    }
  return out;
}

void sampleConfiguration(const RobotModel& model, std::mt19937_64& rng, Eigen::VectorXd& q) {
  const auto& joints = model.joints();
  for (int k = 0; k < model.robotDof(); ++k) {
    double lo = joints[k].lower, hi = joints[k].upper;
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
      lo = -kPi;
      hi = kPi;
    }
    q[k] = lo + (hi - lo) * uniform01(rng);
  }
}

}  // namespace

AllowedCollisionMatrix AllowedCollisionMatrix::compute(const RobotModel& model,
                                                       const AcmOptions& options) {
  return compute(model, options, nullptr);
}

AllowedCollisionMatrix AllowedCollisionMatrix::compute(const RobotModel& model,
                                                       const AcmOptions& options, AcmStats* stats) {
  if (options.samples < 1)
    throw InputError("AcmOptions.samples must be >= 1 (got " + std::to_string(options.samples) +
                     ")");
  if (!(options.always_fraction > 0.0 && options.always_fraction <= 1.0))
    throw InputError("AcmOptions.always_fraction must be in (0, 1]");
  AcmStats st;
  AllowedCollisionMatrix acm;
  const int object = model.objectBody();
  const auto& geoms = model.collisionGeometries();
  std::vector<char> has_geometry(model.numBodies(), 0);
  for (const auto& g : geoms) has_geometry[g.body] = 1;
  if (object >= 0) has_geometry[object] = 0;  // the object is handled separately
  allowAdjacent(model, has_geometry, acm);

  // Sampling: count collisions per body pair not yet allowed.
  CollisionWorldOptions wo;
  wo.allow_object_contacts = false;
  CollisionWorld world(model, {}, wo);
  const SamplingPairs pairs = samplingPairs(model, has_geometry, acm);
  std::vector<Sphere> spheres(geoms.size());
  std::vector<char> sphere_done(geoms.size(), 0);
  for (const auto& [i, j] : pairs.geom)
    for (int g : {i, j})
      if (!sphere_done[g]) {
        spheres[g] = boundingSphere(geoms[g].shape, geoms[g].name);
        sphere_done[g] = 1;
      }
  const std::size_t nbp = pairs.body.size();
  std::vector<int> hits(nbp, 0), misses(nbp, 0);
  std::vector<char> hit_now(nbp, 0), decided(nbp, 0);
  const double max_misses = options.samples * (1.0 - options.always_fraction);
  KinematicsData data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
  std::mt19937_64 rng(options.seed);
  std::vector<Eigen::Vector3d> c_W(geoms.size());
  for (int s = 0; s < options.samples; ++s) {
    sampleConfiguration(model, rng, q);
    forwardKinematics(model, data, q);
    world.update(data);
    for (std::size_t g = 0; g < geoms.size(); ++g)
      c_W[g] = world.geometryPose(static_cast<int>(g)) * spheres[g].c_S;
    std::fill(hit_now.begin(), hit_now.end(), 0);
    for (std::size_t p = 0; p < pairs.geom.size(); ++p) {
      const int k = pairs.slot[p];
      if (decided[k] || hit_now[k]) {
        st.decided_skips += decided[k];
        continue;
      }
      const auto [a, b] = pairs.geom[p];
      if ((c_W[a] - c_W[b]).norm() > spheres[a].radius + spheres[b].radius) {
        ++st.bounding_culls;
        continue;
      }
      ++st.narrowphase_calls;
      if (world.pairDistance(a, b).distance <= 0.0) hit_now[k] = 1;
    }
    for (std::size_t k = 0; k < nbp; ++k) {
      if (decided[k]) continue;
      hits[k] += hit_now[k];
      misses[k] += 1 - hit_now[k];
      // Neither never (it hit) nor always (too many misses): no further sample changes it.
      decided[k] = hits[k] > 0 && misses[k] > max_misses;
    }
  }
  for (std::size_t k = 0; k < nbp; ++k) {
    const auto& a = model.body(pairs.body[k].first).name;
    const auto& b = model.body(pairs.body[k].second).name;
    if (hits[k] == 0)
      acm.set(a, b, Reason::Never);
    else if (!decided[k] && hits[k] >= options.always_fraction * options.samples)
      acm.set(a, b, Reason::Always);
  }
  if (object >= 0) acm.allowObjectContacts(model, options.object_touch_tolerance);
  st.samples = options.samples;
  st.sampled_geometry_pairs = static_cast<int>(pairs.geom.size());
  if (stats) *stats = st;
  return acm;
}

void AllowedCollisionMatrix::allowObjectContacts(const RobotModel& model, double tolerance) {
  if (!model.hasObject()) return;
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
    throw InputError("allowObjectContacts: tolerance must be >= 0 and finite");
  CollisionWorldOptions wo;
  wo.allow_object_contacts = false;
  CollisionWorld world(model, {}, wo);
  KinematicsData data(model);
  // Any robot configuration: the object's pose relative to the gripper depends on the pivot
  // angle alone; 0 (clamped into the limits) for every dof.
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof())
                                .cwiseMax(model.lowerLimits())
                                .cwiseMin(model.upperLimits());
  forwardKinematics(model, data, q);
  world.update(data);
  const int object = model.objectBody();
  const std::string& oname = model.body(object).name;
  for (int g = 0; g < world.numRobotGeometries(); ++g) {
    if (world.geometryBody(g) != object) continue;
    for (int h = 0; h < world.numRobotGeometries(); ++h) {
      const int b = world.geometryBody(h);
      if (b == object) continue;
      const std::string& bname = model.body(b).name;
      Reason existing;
      if (find(oname, bname, &existing) && existing == Reason::Disallowed) continue;
      if (world.pairDistance(h, g).distance <= tolerance) set(oname, bname, Reason::Object);
    }
  }
}

std::string AllowedCollisionMatrix::toString() const {
  std::ostringstream os;
  os << "# pivotplan allowed collision matrix: body pairs not checked for collision\n"
     << "version: 1\n";
  if (entries_.empty()) {
    os << "pairs: []\n";
    return os.str();
  }
  os << "pairs:\n";
  for (const auto& [k, r] : entries_)
    os << "  - [" << k.first << ", " << k.second << ", " << to_string(r) << "]\n";
  return os.str();
}

AllowedCollisionMatrix AllowedCollisionMatrix::fromString(const std::string& text,
                                                          const std::string& source) {
  AllowedCollisionMatrix acm;
  std::istringstream is(text);
  std::string raw;
  int line = 0;
  bool have_version = false, in_pairs = false, have_pairs = false;
  auto fail = [&](const std::string& what) {
    throw InputError(source + ":" + std::to_string(line) + ": " + what);
  };
  while (std::getline(is, raw)) {
    ++line;
    std::string s = raw;
    const auto hash = s.find('#');
    if (hash != std::string::npos) s = s.substr(0, hash);
    s = trim(s);
    if (s.empty()) continue;
    if (s.rfind("version:", 0) == 0) {
      if (trim(s.substr(8)) != "1") fail("unsupported version '" + trim(s.substr(8)) + "'");
      have_version = true;
      in_pairs = false;
    } else if (s == "pairs:" || s == "pairs: []") {
      have_pairs = true;
      in_pairs = (s == "pairs:");
    } else if (s.rfind("- ", 0) == 0 && in_pairs) {
      const std::string item = trim(s.substr(2));
      if (item.size() < 2 || item.front() != '[' || item.back() != ']')
        fail("pair must be [body_a, body_b, reason], got '" + item + "'");
      std::vector<std::string> fields;
      std::istringstream fs(item.substr(1, item.size() - 2));
      std::string f;
      while (std::getline(fs, f, ',')) fields.push_back(trim(f));
      if (fields.size() != 3) fail("pair must have 3 fields [body_a, body_b, reason]");
      Reason r;
      if (!parseReason(fields[2], &r))
        fail("unknown reason '" + fields[2] +
             "' (adjacent, never, always, object, user, disallowed)");
      try {
        acm.set(fields[0], fields[1], r);
      } catch (const InputError& e) {
        fail(e.what());
      }
    } else {
      fail("unexpected line '" + s + "' (expected version:, pairs: or '- [a, b, reason]')");
    }
  }
  if (!have_version) throw InputError(source + ": missing field 'version'");
  if (!have_pairs) throw InputError(source + ": missing field 'pairs'");
  return acm;
}

void AllowedCollisionMatrix::save(const std::string& path) const {
  std::ofstream f(path);
  if (!f) throw InputError("allowed collision matrix: cannot write '" + path + "'");
  f << toString();
  if (!f) throw InputError("allowed collision matrix: error writing '" + path + "'");
}

AllowedCollisionMatrix AllowedCollisionMatrix::load(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError("allowed collision matrix: cannot read '" + path + "'");
  std::stringstream ss;
  ss << f.rdbuf();
  return fromString(ss.str(), path);
}

std::string AllowedCollisionMatrix::cacheKey(const RobotModel& model, const AcmOptions& options) {
  std::ostringstream os;
  os.precision(17);
  os << "pivotplan-acm-2\n"
     << model.urdf() << "\nroot " << model.rootName() << " tip " << model.body(model.tipBody()).name
     << "\n";
  for (int i = 0; i < model.robotDof(); ++i) {
    const auto& j = model.joints()[i];
    os << "dof " << j.name << " " << j.lower << " " << j.upper << "\n";
  }
  for (int b = 0; b < model.numBodies(); ++b)
    if (b != model.objectBody())
      os << "body " << model.body(b).name << " " << model.body(b).frozen_value << "\n";
  for (const auto& g : model.collisionGeometries()) {
    if (g.body == model.objectBody()) continue;
    const Shape& s = g.shape;
    os << "geom " << g.name << " " << to_string(s.type) << " " << s.size.transpose() << " "
       << s.radius << " " << s.length << " " << s.scale.transpose() << "\n"
       << g.X_BS.matrix() << "\n";
    if (s.type == Shape::Type::Mesh) os << MeshCache::fileHash(s.mesh_path, g.name) << "\n";
  }
  os << "options " << options.samples << " " << options.seed << " " << options.always_fraction
     << "\n";
  return MeshCache::textHash(os.str());
}

AllowedCollisionMatrix AllowedCollisionMatrix::cached(const RobotModel& model,
                                                      const AcmOptions& options,
                                                      const std::string& cache_dir, bool* hit) {
  namespace fs = std::filesystem;
  const fs::path dir = cache_dir.empty() ? RobotModel::cacheDir(model.options()) : cache_dir;
  const fs::path file = dir / ("acm-" + cacheKey(model, options) + ".yaml");
  AllowedCollisionMatrix acm;
  std::error_code ec;
  const bool found = fs::exists(file, ec);
  if (hit) *hit = found;
  if (found) {
    acm = load(file.string());
  } else {
    const AllowedCollisionMatrix full = compute(model, options);
    const std::string object = model.hasObject() ? model.object().name : std::string();
    for (const Entry& e : full.entries())  // the robot's part: the object's contacts vary
      if (e.a != object && e.b != object) acm.set(e.a, e.b, e.reason);
    fs::create_directories(dir, ec);
    if (ec)
      throw InputError("allowed collision matrix: cannot create the cache folder '" + dir.string() +
                       "': " + ec.message());
    const fs::path tmp = file.string() + ".tmp" + std::to_string(std::random_device{}());
    acm.save(tmp.string());
    fs::rename(tmp, file, ec);  // atomic: concurrent readers see no half-written file
    if (ec) throw InputError("allowed collision matrix: cannot write '" + file.string() + "'");
  }
  if (model.hasObject()) acm.allowObjectContacts(model, options.object_touch_tolerance);
  return acm;
}

}  // namespace pivotplan
