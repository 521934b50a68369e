#include "pivotplan/collision/collision_world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include "convex_distance.hpp"
#include "mesh_loader.hpp"
#include "pivotplan/common/error.hpp"

namespace pivotplan {
namespace {

using Solver = fcl::detail::GJKSolver_libccdd;
using MeshMode = CollisionWorldOptions::MeshMode;
using collision_detail::ConvexDistance;
using collision_detail::ConvexShape;

// A CollisionObject whose world AABB we may grow: the broadphase query inflates the robot
// piece's AABB by the influence distance (FCL keeps `aabb` protected).
class Object : public fcl::CollisionObjectd {
 public:
  using fcl::CollisionObjectd::CollisionObjectd;
  void setAabb(const fcl::AABBd& box) const { aabb = box; }
};

// One FCL geometry of a shape: a primitive, a convex piece or a BVH piece of a mesh.
struct PieceGeometry {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  bool bvh = false;
  ConvexShape convex;  // the GJK shape of a primitive or convex piece (not of a BVH)
  Eigen::Vector3d c_S = Eigen::Vector3d::Zero();  // bounding-sphere centre in S
  double radius = 0.0;                            // bounding-sphere radius [m]
};

struct Piece {
  std::unique_ptr<Object> obj;
  int geom = -1;
  bool bvh = false;
  ConvexShape convex;
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  Eigen::Vector3d c_S = Eigen::Vector3d::Zero();
  double radius = 0.0;
  Eigen::Vector3d c_W = Eigen::Vector3d::Zero();
  fcl::AABBd tight;
};

struct Geom {
  std::string name;
  int body = -1;
  Shape shape;
  Eigen::Isometry3d X_BS = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  int first = 0, count = 0, bvh_count = 0;  // pieces [first, first + count) of its list
  bool active = true;                       // environment objects: registered and checked
};

PieceGeometry boundingOf(std::shared_ptr<fcl::CollisionGeometryd> g, const Shape& s) {
  PieceGeometry p;
  p.geometry = std::move(g);
  p.radius = s.bounding_radius();
  ConvexShape& c = p.convex;
  switch (s.type) {
    case Shape::Type::Box:
      c.kind = ConvexShape::Kind::Box;
      c.half = 0.5 * s.size;
      break;
    case Shape::Type::Sphere:
      c.kind = ConvexShape::Kind::Point;
      c.margin = s.radius;
      break;
    case Shape::Type::Cylinder:
      c.kind = ConvexShape::Kind::Cylinder;
      c.half = Eigen::Vector3d(s.radius, 0.0, 0.5 * s.length);
      break;
    case Shape::Type::Capsule:
      c.kind = ConvexShape::Kind::Segment;
      c.half = Eigen::Vector3d(0.0, 0.0, 0.5 * s.length);
      c.margin = s.radius;
      break;
    case Shape::Type::Mesh: break;  // not a primitive
  }
  return p;
}

PieceGeometry meshPieceGeometry(const collision_detail::MeshPiece& m, bool as_bvh) {
  PieceGeometry p;
  Eigen::Vector3d lo = m.vertices.front(), hi = lo;
  for (const auto& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  p.c_S = 0.5 * (lo + hi);
  for (const auto& v : m.vertices) p.radius = std::max(p.radius, (v - p.c_S).norm());
  if (as_bvh) {
    auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    std::vector<fcl::Vector3d> verts(m.vertices.begin(), m.vertices.end());
    std::vector<fcl::Triangle> tris;
    tris.reserve(m.triangles.size());
    for (const auto& t : m.triangles) tris.emplace_back(t[0], t[1], t[2]);
    model->beginModel(static_cast<int>(tris.size()), static_cast<int>(verts.size()));
    model->addSubModel(verts, tris);
    model->endModel();
    p.geometry = model;
    p.bvh = true;
  } else {
    auto verts = std::make_shared<std::vector<fcl::Vector3d>>(m.vertices.begin(), m.vertices.end());
    auto faces = std::make_shared<std::vector<int>>();
    faces->reserve(4 * m.triangles.size());
    for (const auto& t : m.triangles) {
      faces->push_back(3);
      faces->push_back(t[0]);
      faces->push_back(t[1]);
      faces->push_back(t[2]);
    }
    p.geometry = std::make_shared<fcl::Convexd>(verts, static_cast<int>(m.triangles.size()), faces);
    p.convex = collision_detail::verticesShape(m.vertices, m.triangles);
  }
  p.geometry->computeLocalAABB();
  return p;
}

bool lessPair(const DistancePair& x, const DistancePair& y) {
  if (x.a != y.a) return x.a < y.a;
  if (x.b != y.b) return x.b < y.b;
  return x.distance < y.distance;
}

}  // namespace

struct CollisionWorld::Impl {
  CollisionWorldOptions options;
  AllowedCollisionMatrix acm;
  int num_bodies = 0;
  std::vector<std::string> body_names;
  std::vector<Geom> robot_geoms, env_geoms;
  std::vector<Piece> robot_pieces, env_pieces;
  std::vector<std::pair<int, int>> robot_pairs;  // robot piece pairs checked, fixed
  std::vector<char> body_allowed;                // num_bodies^2
  fcl::DynamicAABBTreeCollisionManagerd env_manager;
  bool env_dirty = false;
  bool multi_piece = false;  // some geometry has more than one piece: dedupe results
  Solver solver;
  struct Candidate {
    double lower_bound;
    int a, b;
    bool env;
  };
  std::vector<Candidate> candidates;  // minDistance scratch
  // computeDistances' warm starts: the last GJK direction (and hull vertices) of each robot
  // pair and of each (robot piece, environment piece) pair; v = 0: none.
  struct Warm {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    int hint_a = -1, hint_b = -1;
  };
  std::vector<Warm> warm_robot, warm_env;  // robot_pairs order; robot piece * env_stride + e
  std::size_t env_stride = 0;

  // Broadphase query context.
  struct Query {
    Impl* self = nullptr;
    int robot_piece = -1;
    double influence = 0.0;
    std::vector<DistancePair>* out = nullptr;  // null: anyCollision mode
    bool hit = false;
  };

  const Geom& geom(int g) const {
    const int nr = static_cast<int>(robot_geoms.size());
    if (g < 0 || g >= nr + static_cast<int>(env_geoms.size()))
      throw InputError("CollisionWorld: geometry index " + std::to_string(g) + " out of range");
    return g < nr ? robot_geoms[g] : env_geoms[g - nr];
  }
  const Piece& piece(int g, int k) const {
    const int nr = static_cast<int>(robot_geoms.size());
    const Geom& G = geom(g);
    return g < nr ? robot_pieces[G.first + k] : env_pieces[G.first + k];
  }

  std::vector<PieceGeometry> makeGeometry(const Shape& s, const std::string& what) {
    s.validate(what);
    switch (s.type) {
      case Shape::Type::Box:
        return {boundingOf(std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z()), s)};
      case Shape::Type::Sphere: return {boundingOf(std::make_shared<fcl::Sphered>(s.radius), s)};
      case Shape::Type::Cylinder:
        return {boundingOf(std::make_shared<fcl::Cylinderd>(s.radius, s.length), s)};
      case Shape::Type::Capsule:
        return {boundingOf(std::make_shared<fcl::Capsuled>(s.radius, s.length), s)};
      case Shape::Type::Mesh: {
        // Loaded meshes are kept for the process (FCL geometry is immutable once built, and
        // shared between worlds): a planner builds a world per model variant of a request.
        // The key holds the file's size and time, so an edited file is read again.
        std::error_code ec;
        const auto size = std::filesystem::file_size(s.mesh_path, ec);
        const auto time = std::filesystem::last_write_time(s.mesh_path, ec);
        const std::string key = s.mesh_path + "|" + std::to_string(s.scale.x()) + "," +
                                std::to_string(s.scale.y()) + "," + std::to_string(s.scale.z()) +
                                "|" + std::to_string(options.mesh_mode == MeshMode::Bvh) + "|" +
                                std::to_string(size) + "|" +
                                std::to_string(time.time_since_epoch().count());
        static std::mutex mutex;
        static std::map<std::string, std::vector<PieceGeometry>> loaded;
        {
          std::lock_guard<std::mutex> lock(mutex);
          auto it = loaded.find(key);
          if (it != loaded.end()) return it->second;
        }
        auto pieces = collision_detail::loadMeshPieces(s.mesh_path, s.scale, what, kMaxCoordinate);
        std::vector<PieceGeometry> out;
        if (options.mesh_mode == MeshMode::Bvh) {
          collision_detail::MeshPiece all;
          for (const auto& p : pieces) {
            const int off = static_cast<int>(all.vertices.size());
            all.vertices.insert(all.vertices.end(), p.vertices.begin(), p.vertices.end());
            for (const auto& t : p.triangles)
              all.triangles.push_back(t + Eigen::Vector3i::Constant(off));
          }
          out.push_back(meshPieceGeometry(all, true));
        } else {
          for (const auto& p : pieces) out.push_back(meshPieceGeometry(p, !p.convex));
        }
        std::lock_guard<std::mutex> lock(mutex);
        loaded.emplace(key, out);
        return out;
      }
    }
    throw InputError(what + ": unknown shape type");
  }

  void addPieces(Geom& G, const std::vector<PieceGeometry>& parts, std::vector<Piece>& list,
                 int geom_index, bool env) {
    G.first = static_cast<int>(list.size());
    G.count = static_cast<int>(parts.size());
    if (G.count > 1) multi_piece = true;
    for (const auto& part : parts) {
      Piece p;
      p.obj = std::make_unique<Object>(part.geometry);
      p.geom = geom_index;
      p.bvh = part.bvh;
      p.convex = part.convex;
      p.X_WS = G.X_WS;
      p.c_S = part.c_S;
      p.radius = part.radius;
      G.bvh_count += part.bvh ? 1 : 0;
      p.obj->setTransform(G.X_WS);
      p.obj->computeAABB();
      p.tight = p.obj->getAABB();
      p.c_W = G.X_WS * p.c_S;
      if (env) p.obj->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(list.size())));
      list.push_back(std::move(p));
    }
  }

  // Narrowphase of one pair of pieces; fills distance, witness points and normal of r.
  //
  // Separated pairs: FCL's unsigned distance (closed forms for sphere-sphere, sphere-box,
  // sphere-capsule, sphere-cylinder, capsule-capsule; libccd GJK otherwise, BVH traversal for
  // meshes). Penetrating or touching pairs: FCL's collide with contacts (box-box: SAT of
  // boxBox2; sphere pairs: closed forms; other convex pairs: libccd's MPR, whose depth is an
  // estimate along its portal direction; BVH pieces: per-triangle contacts) and the deepest
  // contact. FCL's signed distance (EPA) is not used: in FCL 0.7 it aborts the process on an
  // assertion in ComputeVisiblePatch for touching boxes (met here: a base box on the floor).
  //
  // Separated convex pairs (primitives and convex mesh pieces) are first tried with the GJK of
  // convex_distance.hpp, which stops early once the pair is known to be at least `far` apart
  // (r.distance is then a lower bound >= far); what it cannot settle goes to FCL as above.
  void narrow(const Piece& A, const Piece& B, DistancePair& r,
              double far = std::numeric_limits<double>::infinity(), Warm* warm = nullptr) const {
    if (!A.bvh && !B.bvh && options.narrowphase == CollisionWorldOptions::Narrowphase::Gjk) {
      Warm none;
      Warm& w = warm ? *warm : none;
      const ConvexDistance c = collision_detail::convexDistance(A.convex, A.X_WS, B.convex, B.X_WS,
                                                                solver.distance_tolerance, far, w.v,
                                                                &w.hint_a, &w.hint_b);
      w.v = c.status == ConvexDistance::Status::Separated || c.status == ConvexDistance::Status::Far
                ? c.v_W
                : Eigen::Vector3d::Zero();
      if (c.status == ConvexDistance::Status::Far) {
        r.distance = c.distance;
        return;
      }
      if (c.status == ConvexDistance::Status::Separated && c.distance > 1e-9) {
        const Eigen::Vector3d diff = c.p_WB - c.p_WA;
        const double len = diff.norm();
        if (len > 1e-9) {
          r.distance = c.distance;
          r.p_WA = c.p_WA;
          r.p_WB = c.p_WB;
          r.n_W = diff / len;
          return;
        }
      }
    }
    narrowFcl(A, B, r);
  }

  void narrowFcl(const Piece& A, const Piece& B, DistancePair& r) const {
    // FCL swaps a (shape, BVH) pair internally and reports its points and contacts in the
    // swapped order (fcl/narrowphase/distance-inl.h, collision-inl.h of 0.7).
    const bool swapped = !A.bvh && B.bvh;
    fcl::DistanceRequestd req(true, false, 0.0, 0.0, solver.distance_tolerance, fcl::GST_LIBCCD);
    fcl::DistanceResultd res;
    bool ok = true;
    double d = 0.0;
    Eigen::Vector3d pA = Eigen::Vector3d::Zero(), pB = Eigen::Vector3d::Zero();
    try {
      fcl::distance(static_cast<const fcl::CollisionObjectd*>(A.obj.get()),
                    static_cast<const fcl::CollisionObjectd*>(B.obj.get()), &solver, req, res);
      d = res.min_distance;
      pA = res.nearest_points[swapped ? 1 : 0];
      pB = res.nearest_points[swapped ? 0 : 1];
      ok = std::isfinite(d) && pA.allFinite() && pB.allFinite();
    } catch (const std::exception&) {
      ok = false;
    }
    const Eigen::Vector3d diff = pB - pA;
    const double len = diff.norm();
    if (ok && d > 1e-9 && len > 1e-9) {
      r.distance = d;
      r.p_WA = pA;
      r.p_WB = pB;
      r.n_W = diff / len;
      return;
    }
    // Touching or penetrating: FCL's collide gives contact normals ("pointing from o1 to o2",
    // fcl/narrowphase/contact.h) and depths.
    fcl::CollisionRequestd creq(16, true);
    creq.gjk_solver_type = fcl::GST_LIBCCD;
    fcl::CollisionResultd cres;
    try {
      fcl::collide(static_cast<const fcl::CollisionObjectd*>(A.obj.get()),
                   static_cast<const fcl::CollisionObjectd*>(B.obj.get()), &solver, creq, cres);
    } catch (const std::exception&) {
      cres.clear();
    }
    if (cres.numContacts() > 0) {
      std::size_t best = 0;
      for (std::size_t i = 1; i < cres.numContacts(); ++i)
        if (cres.getContact(i).penetration_depth > cres.getContact(best).penetration_depth)
          best = i;
      const auto& c = cres.getContact(best);
      const double depth = std::max(0.0, c.penetration_depth);
      Eigen::Vector3d n = swapped ? Eigen::Vector3d(-c.normal) : Eigen::Vector3d(c.normal);
      if (n.norm() > 1e-12 && n.allFinite()) {
        n.normalize();
        r.distance = -depth;
        r.n_W = n;
        r.p_WA = c.pos + 0.5 * depth * n;
        r.p_WB = c.pos - 0.5 * depth * n;
        return;
      }
    }
    // No usable contact: touching within the solver tolerance (or a solver failure); the
    // normal between the bounding-sphere centres.
    const Eigen::Vector3d n = B.c_W - A.c_W;
    r.n_W = n.norm() > 1e-12 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
    const double dist = ok ? std::max(0.0, d) : 0.0;
    const Eigen::Vector3d mid =
        ok ? Eigen::Vector3d(0.5 * (pA + pB)) : Eigen::Vector3d(0.5 * (A.c_W + B.c_W));
    r.distance = dist;
    r.p_WA = mid - 0.5 * dist * r.n_W;
    r.p_WB = mid + 0.5 * dist * r.n_W;
  }

  // A lower bound of the pair's distance: bounding spheres, and where one piece is a box, the
  // other's bounding sphere against the box itself (tighter for long boxes: desk tops, links).
  static double lowerBound(const Piece& A, const Piece& B) {
    double lb = (A.c_W - B.c_W).norm() - A.radius - B.radius;
    if (B.convex.kind == ConvexShape::Kind::Box && !B.bvh)
      lb = std::max(lb, sphereBoxGap(A.c_W, B) - A.radius);
    if (A.convex.kind == ConvexShape::Kind::Box && !A.bvh)
      lb = std::max(lb, sphereBoxGap(B.c_W, A) - B.radius);
    return lb;
  }
  // Distance [m] of point p_W to box piece B (0 inside).
  static double sphereBoxGap(const Eigen::Vector3d& p_W, const Piece& B) {
    const Eigen::Vector3d p_S = B.X_WS.linear().transpose() * (p_W - B.X_WS.translation());
    return (p_S.cwiseAbs() - B.convex.half).cwiseMax(0.0).norm();
  }

  void fill(DistancePair& r, const Piece& A, const Piece& B, bool b_env) const {
    r.a = A.geom;
    r.b = b_env ? B.geom + static_cast<int>(robot_geoms.size()) : B.geom;
    r.body_a = robot_geoms[A.geom].body;
    r.body_b = b_env ? -1 : robot_geoms[B.geom].body;
  }

  int findEnv(const std::string& name, bool active) const {
    for (std::size_t e = 0; e < env_geoms.size(); ++e)
      if (env_geoms[e].active == active && env_geoms[e].name == name) return static_cast<int>(e);
    return -1;
  }

  void setEnvPose(Geom& G, const Eigen::Isometry3d& X_WS) {
    G.X_BS = G.X_WS = X_WS;
    for (int k = 0; k < G.count; ++k) {
      Piece& p = env_pieces[G.first + k];
      p.obj->setTransform(X_WS);
      p.X_WS = X_WS;
      p.obj->computeAABB();
      p.tight = p.obj->getAABB();
      p.c_W = X_WS * p.c_S;
      if (G.active) env_manager.update(p.obj.get());
    }
    env_dirty = true;
  }

  void setEnvActive(Geom& G, bool on) {
    if (G.active == on) return;
    for (int k = 0; k < G.count; ++k) {
      auto* o = env_pieces[G.first + k].obj.get();
      if (on)
        env_manager.registerObject(o);
      else
        env_manager.unregisterObject(o);
    }
    G.active = on;
    env_dirty = true;
  }

  void ensureEnv() {
    if (env_dirty) {
      env_manager.setup();
      env_dirty = false;
    }
  }

  // The warm start of robot piece i against environment piece e (the table grows with the
  // environment, forgetting the directions then).
  Warm& warmEnv(int i, std::intptr_t e) {
    if (env_stride < env_pieces.size() || warm_env.size() != robot_pieces.size() * env_stride) {
      env_stride = std::max<std::size_t>(env_pieces.size(), 2 * env_stride);
      warm_env.assign(robot_pieces.size() * env_stride, Warm{});
    }
    return warm_env[static_cast<std::size_t>(i) * env_stride + static_cast<std::size_t>(e)];
  }

  static bool envCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
    auto* q = static_cast<Query*>(data);
    Impl& self = *q->self;
    const Piece& A = self.robot_pieces[q->robot_piece];
    const fcl::CollisionObjectd* other = (o1 == A.obj.get()) ? o2 : o1;
    const auto e = reinterpret_cast<std::intptr_t>(other->getUserData());
    const Piece& B = self.env_pieces[static_cast<std::size_t>(e)];
    if (lowerBound(A, B) >= q->influence) return false;
    DistancePair r;
    self.narrow(A, B, r, q->influence, q->out ? &self.warmEnv(q->robot_piece, e) : nullptr);
    if (q->out) {
      if (r.distance < q->influence) {
        self.fill(r, A, B, true);
        q->out->push_back(r);
      }
      return false;
    }
    if (r.distance < q->influence || r.distance <= 0.0) q->hit = true;
    return q->hit;  // true stops the traversal
  }

  // All candidate pairs within `influence`: into out, or (out == null) stop at the first one.
  bool query(double influence, std::vector<DistancePair>* out) {
    ensureEnv();
    Query q;
    q.self = this;
    q.influence = influence;
    q.out = out;
    const Eigen::Vector3d grow = Eigen::Vector3d::Constant(std::max(influence, 1e-9));
    if (!env_pieces.empty()) {
      for (std::size_t i = 0; i < robot_pieces.size(); ++i) {
        const Piece& p = robot_pieces[i];
        fcl::AABBd box = p.tight;
        box.min_ -= grow;
        box.max_ += grow;
        p.obj->setAabb(box);
        q.robot_piece = static_cast<int>(i);
        env_manager.collide(p.obj.get(), &q, &Impl::envCallback);
        p.obj->setAabb(p.tight);
        if (q.hit) return true;
      }
    }
    if (warm_robot.size() != robot_pairs.size()) warm_robot.assign(robot_pairs.size(), Warm{});
    for (std::size_t k = 0; k < robot_pairs.size(); ++k) {
      const auto [i, j] = robot_pairs[k];
      const Piece& A = robot_pieces[i];
      const Piece& B = robot_pieces[j];
      if (lowerBound(A, B) >= influence) continue;
      DistancePair r;
      narrow(A, B, r, influence, out ? &warm_robot[k] : nullptr);
      if (out) {
        if (r.distance < influence) {
          fill(r, A, B, false);
          out->push_back(r);
        }
      } else if (r.distance < influence || r.distance <= 0.0) {
        return true;
      }
    }
    return false;
  }
};

CollisionWorld::CollisionWorld(const RobotModel& model, const AllowedCollisionMatrix& acm,
                               const CollisionWorldOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = options;
  if (!(options.distance_tolerance > 0.0) || !(options.distance_tolerance < 1e-2))
    throw InputError("CollisionWorldOptions.distance_tolerance must be in (0, 0.01) m");
  m.solver.distance_tolerance = options.distance_tolerance;
  m.acm = acm;
  if (model.hasObject() && options.allow_object_contacts)
    m.acm.allowObjectContacts(model, options.object_touch_tolerance);
  m.num_bodies = model.numBodies();
  for (const auto& b : model.bodies()) m.body_names.push_back(b.name);
  const auto& geoms = model.collisionGeometries();
  m.robot_geoms.reserve(geoms.size());
  for (std::size_t g = 0; g < geoms.size(); ++g) {
    const CollisionGeometry& cg = geoms[g];
    Geom G;
    G.name = cg.name;
    G.body = cg.body;
    G.shape = cg.shape;
    G.X_BS = cg.X_BS;
    const std::string what =
        "collision geometry '" + cg.name + "' of body '" + model.body(cg.body).name + "'";
    const auto parts = m.makeGeometry(cg.shape, what);
    m.robot_geoms.push_back(G);
    m.addPieces(m.robot_geoms.back(), parts, m.robot_pieces, static_cast<int>(g), false);
  }
  const int nb = m.num_bodies;
  m.body_allowed.assign(static_cast<std::size_t>(nb) * nb, 0);
  for (int i = 0; i < nb; ++i)
    for (int j = 0; j < nb; ++j)
      m.body_allowed[i * nb + j] = (i == j || m.acm.isAllowed(m.body_names[i], m.body_names[j]));
  for (std::size_t i = 0; i < m.robot_pieces.size(); ++i)
    for (std::size_t j = i + 1; j < m.robot_pieces.size(); ++j) {
      const int bi = m.robot_geoms[m.robot_pieces[i].geom].body;
      const int bj = m.robot_geoms[m.robot_pieces[j].geom].body;
      if (!m.body_allowed[bi * nb + bj])
        m.robot_pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

int CollisionWorld::addEnvironmentObject(const std::string& name, const Shape& shape,
                                         const Eigen::Isometry3d& X_WS) {
  Impl& m = *impl_;
  const std::string what = "environment object '" + name + "'";
  if (!X_WS.matrix().allFinite()) throw InputError(what + ": pose has a non-finite entry");
  validatePosition(X_WS.translation(), what, "pose position");
  if (m.findEnv(name, true) >= 0) throw InputError(what + ": the name is taken");
  const int nr = static_cast<int>(m.robot_geoms.size());
  const int old = m.findEnv(name, false);
  if (old >= 0 && sameShape(m.env_geoms[old].shape, shape)) {  // reuse the reserved index
    m.setEnvActive(m.env_geoms[old], true);
    m.setEnvPose(m.env_geoms[old], X_WS);
    return nr + old;
  }
  if (old >= 0) m.env_geoms[old].name += "\x1f(replaced)";  // a new shape: a new index
  const auto parts = m.makeGeometry(shape, what);
  Geom G;
  G.name = name;
  G.body = -1;
  G.shape = shape;
  G.X_BS = X_WS;
  G.X_WS = X_WS;
  const int index = static_cast<int>(m.env_geoms.size());
  m.env_geoms.push_back(G);
  m.addPieces(m.env_geoms.back(), parts, m.env_pieces, index, true);
  for (int k = 0; k < m.env_geoms.back().count; ++k)
    m.env_manager.registerObject(m.env_pieces[m.env_geoms.back().first + k].obj.get());
  m.env_dirty = true;
  return nr + index;
}

void CollisionWorld::removeEnvironmentObject(const std::string& name) {
  Impl& m = *impl_;
  const int e = m.findEnv(name, true);
  if (e < 0) throw InputError("collision world: no environment object '" + name + "' to remove");
  m.setEnvActive(m.env_geoms[e], false);
}

void CollisionWorld::setEnvironmentPose(const std::string& name, const Eigen::Isometry3d& X_WS) {
  Impl& m = *impl_;
  const int e = m.findEnv(name, true);
  if (e < 0) throw InputError("collision world: no environment object '" + name + "' to move");
  if (!X_WS.matrix().allFinite())
    throw InputError("environment object '" + name + "': pose has a non-finite entry");
  validatePosition(X_WS.translation(), "environment object '" + name + "'", "pose position");
  m.setEnvPose(m.env_geoms[e], X_WS);
}

void CollisionWorld::syncEnvironment(const std::vector<Obstacle>& obstacles) {
  Impl& m = *impl_;
  std::vector<char> wanted(m.env_geoms.size(), 0);
  for (const Obstacle& o : obstacles) {
    int e = m.findEnv(o.name, true);
    if (e >= 0 && !sameShape(m.env_geoms[e].shape, o.shape)) {
      m.setEnvActive(m.env_geoms[e], false);
      e = -1;
    }
    if (e >= 0) {
      if (m.env_geoms[e].X_WS.matrix() != o.X_WS.matrix()) setEnvironmentPose(o.name, o.X_WS);
    } else {
      e = addEnvironmentObject(o.name, o.shape, o.X_WS) - static_cast<int>(m.robot_geoms.size());
      wanted.resize(m.env_geoms.size(), 0);
    }
    wanted[e] = 1;
  }
  for (std::size_t e = 0; e < m.env_geoms.size(); ++e)
    if (m.env_geoms[e].active && !wanted[e]) m.setEnvActive(m.env_geoms[e], false);
}

bool CollisionWorld::isActive(int g) const { return !isEnvironment(g) || impl_->geom(g).active; }

void CollisionWorld::resetWarmStart() {
  for (auto& w : impl_->warm_robot) w = Impl::Warm{};
  for (auto& w : impl_->warm_env) w = Impl::Warm{};
}

void CollisionWorld::clearEnvironment() {
  Impl& m = *impl_;
  m.warm_env.clear();
  m.env_stride = 0;
  m.env_manager.clear();
  m.env_pieces.clear();
  m.env_geoms.clear();
  m.env_dirty = false;
  m.multi_piece = false;
  for (const auto& g : m.robot_geoms) m.multi_piece = m.multi_piece || g.count > 1;
}

void CollisionWorld::update(const KinematicsData& data) {
  Impl& m = *impl_;
  if (static_cast<int>(data.X_WB.size()) != m.num_bodies)
    throw InputError("CollisionWorld::update: kinematics data has " +
                     std::to_string(data.X_WB.size()) + " bodies, the world's model " +
                     std::to_string(m.num_bodies) +
                     " (build a new CollisionWorld after attaching or detaching an object)");
  for (auto& G : m.robot_geoms) {
    G.X_WS = data.X_WB[G.body] * G.X_BS;
    for (int k = 0; k < G.count; ++k) {
      Piece& p = m.robot_pieces[G.first + k];
      p.obj->setTransform(G.X_WS);
      p.X_WS = G.X_WS;
      p.obj->computeAABB();
      p.tight = p.obj->getAABB();
      p.c_W = G.X_WS * p.c_S;
    }
  }
}

void CollisionWorld::computeDistances(double influence_distance, std::vector<DistancePair>& out) {
  if (!(influence_distance > 0.0) || !std::isfinite(influence_distance))
    throw InputError("computeDistances: influence_distance must be positive and finite (got " +
                     std::to_string(influence_distance) + ")");
  out.clear();
  impl_->query(influence_distance, &out);
  std::sort(out.begin(), out.end(), lessPair);
  if (impl_->multi_piece) {
    // Keep the closest piece pair per geometry pair (sorted by distance within (a, b)).
    auto last = std::unique(
        out.begin(), out.end(),
        [](const DistancePair& x, const DistancePair& y) { return x.a == y.a && x.b == y.b; });
    out.erase(last, out.end());
  }
}

bool CollisionWorld::anyCollision(double margin) {
  if (!(margin >= 0.0) || !std::isfinite(margin))
    throw InputError("anyCollision: margin must be >= 0 and finite");
  return impl_->query(margin, nullptr);
}

DistancePair CollisionWorld::minDistance() {
  Impl& m = *impl_;
  m.candidates.clear();
  for (std::size_t i = 0; i < m.robot_pieces.size(); ++i)
    for (std::size_t j = 0; j < m.env_pieces.size(); ++j)
      if (m.env_geoms[m.env_pieces[j].geom].active)
        m.candidates.push_back({Impl::lowerBound(m.robot_pieces[i], m.env_pieces[j]),
                                static_cast<int>(i), static_cast<int>(j), true});
  for (const auto& [i, j] : m.robot_pairs)
    m.candidates.push_back({Impl::lowerBound(m.robot_pieces[i], m.robot_pieces[j]), i, j, false});
  std::sort(m.candidates.begin(), m.candidates.end(),
            [](const Impl::Candidate& x, const Impl::Candidate& y) {
              return x.lower_bound < y.lower_bound;
            });
  DistancePair best;
  for (const auto& c : m.candidates) {
    if (c.lower_bound >= best.distance) break;
    const Piece& A = m.robot_pieces[c.a];
    const Piece& B = c.env ? m.env_pieces[c.b] : m.robot_pieces[c.b];
    DistancePair r;
    m.narrow(A, B, r, best.distance);
    if (r.distance < best.distance) {
      m.fill(r, A, B, c.env);
      best = r;
    }
  }
  return best;
}

DistancePair CollisionWorld::pairDistance(int a, int b) {
  Impl& m = *impl_;
  if (isEnvironment(a) || a < 0)
    throw InputError("pairDistance: geometry " + std::to_string(a) + " is not a robot geometry");
  const Geom& GA = m.geom(a);
  const Geom& GB = m.geom(b);
  const bool env = isEnvironment(b);
  DistancePair best;
  for (int i = 0; i < GA.count; ++i)
    for (int j = 0; j < GB.count; ++j) {
      const Piece& A = m.piece(a, i);
      const Piece& B = m.piece(b, j);
      DistancePair r;
      m.narrow(A, B, r);
      if (r.distance < best.distance) {
        m.fill(r, A, B, env);
        best = r;
      }
    }
  return best;
}

int CollisionWorld::numGeometries() const {
  return static_cast<int>(impl_->robot_geoms.size() + impl_->env_geoms.size());
}
int CollisionWorld::numRobotGeometries() const {
  return static_cast<int>(impl_->robot_geoms.size());
}
const std::string& CollisionWorld::geometryName(int g) const { return impl_->geom(g).name; }
int CollisionWorld::geometryBody(int g) const { return impl_->geom(g).body; }
const Shape& CollisionWorld::geometryShape(int g) const { return impl_->geom(g).shape; }
const Eigen::Isometry3d& CollisionWorld::geometryPose(int g) const { return impl_->geom(g).X_WS; }
int CollisionWorld::geometryIndex(const std::string& name) const {
  for (int g = 0; g < numGeometries(); ++g)
    if (impl_->geom(g).name == name && isActive(g)) return g;
  throw InputError("CollisionWorld: no geometry named '" + name + "'");
}
double CollisionWorld::geometryReach(int g) const {
  if (g < 0 || g >= numRobotGeometries())
    throw InputError("geometryReach: " + std::to_string(g) + " is not a robot geometry");
  const Geom& G = impl_->robot_geoms[g];
  double r = 0.0;
  for (int k = G.first; k < G.first + G.count; ++k) {
    const Piece& p = impl_->robot_pieces[k];
    r = std::max(r, (G.X_BS * p.c_S).norm() + p.radius);
  }
  return r;
}
int CollisionWorld::numPieces(int g) const { return impl_->geom(g).count; }
int CollisionWorld::numBvhPieces(int g) const { return impl_->geom(g).bvh_count; }
bool CollisionWorld::isPairChecked(int a, int b) const {
  const Geom& GA = impl_->geom(a);
  const Geom& GB = impl_->geom(b);
  if (isEnvironment(a)) return false;
  if (isEnvironment(b)) return true;
  const int nb = impl_->num_bodies;
  return !impl_->body_allowed[GA.body * nb + GB.body];
}
const AllowedCollisionMatrix& CollisionWorld::allowedCollisionMatrix() const { return impl_->acm; }
const CollisionWorldOptions& CollisionWorld::options() const { return impl_->options; }

}  // namespace pivotplan
