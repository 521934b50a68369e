// The collision world: FCL objects for every robot geometry (links and the attached object) and
// for static environment objects; signed distances with witness points and normals for the
// planner's collision-avoidance rows, and exact queries for the plan verification pass.
//
// FCL stays behind a pimpl: this header needs Eigen only.
//
// Geometry indices: 0 .. numRobotGeometries()-1 are model.collisionGeometries() in order (the
// attached object's shape last); environment objects follow, in the order they were added.
//
// Distances (see DistancePair): separated convex pairs by the library's GJK
// (src/collision/convex_distance.hpp, options.narrowphase); BVH pieces and touching or
// penetrating pairs by FCL 0.7 with libccd's GJK (GST_LIBCCD), contacts for penetration.
// FCL 0.7's own GJK (GST_INDEP) was measured to err up to 17 mm on box-box and 8 mm on cylinder-box
// distances (issue 3); libccd is exact to 1e-4 m there, and the tests check it against closed
// forms.
//
// Meshes (Shape::Type::Mesh, STL/OBJ/DAE read by assimp): every sub-mesh of the file, with its
// node transform and the shape's scale applied, becomes one piece. A piece that is closed and
// convex (every vertex behind every face plane, tolerance 1e-6 of its size) is an fcl::Convex
// (GJK on its vertices: ~2 us against a box), any other piece a BVHModel<OBBRSS> of its
// triangles (~35 us; a surface: a shape wholly inside a BVH piece is not seen as penetrating).
// MeshMode::Bvh forces one BVH per mesh. A geometry's distance is the minimum over its pieces.
#pragma once
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "pivotplan/collision/allowed_collision_matrix.hpp"
#include "pivotplan/collision/obstacle.hpp"
#include "pivotplan/model/kinematics.hpp"
#include "pivotplan/model/robot_model.hpp"
#include "pivotplan/model/shape.hpp"

namespace pivotplan {

/// One pair of geometries closer than the query's influence distance.
///
/// distance [m] is signed:
/// - > 0: the separation. Convex pairs (primitives, convex mesh pieces; Narrowphase::Gjk): the
///   library's GJK, stopped at a duality gap below options.distance_tolerance (witnesses are
///   points of the shapes, so the distance is exact to that gap). Otherwise (BVH pieces, or
///   Narrowphase::Fcl) FCL's distance: closed forms for sphere-sphere, sphere-box,
///   sphere-capsule, sphere-cylinder and capsule-capsule, libccd's GJK for other convex pairs
///   (termination options.distance_tolerance, default 1e-9 m; checked to 1e-4 m against
///   closed forms), the BVH traversal for
///   mesh pieces;
/// - < 0: minus the penetration depth of FCL's collide (deepest of up to 16 contacts): exact
///   for box-box (SAT, boxBox2) and the sphere pairs, libccd's MPR estimate (depth along MPR's
///   direction) for other convex pairs, the largest per-triangle depth for BVH pieces;
/// - 0: touching within the solver tolerance.
/// Penetration is never reported as positive (for BVH pieces, as long as a triangle
/// intersects the other shape: a shape wholly inside a mesh surface is not seen).
/// FCL's signed distance (EPA) is deliberately not used: in FCL 0.7 it can abort the process
/// on an internal assertion for touching boxes.
///
/// p_WA, p_WB [m, world]: separated: the closest points, on A's and B's surfaces. Penetrating:
/// the contact point c of FCL moved by half the depth along -+n (p_WA = c + depth/2 n,
/// p_WB = c - depth/2 n), approximate locations of each body's deepest point. In both cases
/// p_WB - p_WA = distance * n_W.
///
/// n_W: unit normal from A to B: moving B along n_W (or A against it) increases the distance,
/// so d(distance)/dt = n_W . (v_B - v_A) with v the velocities of the witness points (the
/// planner's row). Separated: (p_WB - p_WA) / distance; penetrating or touching: the contact
/// normal of FCL's collide; if FCL reports no contact at touching: the direction between the
/// bounding-sphere centres.
struct DistancePair {
  int a = -1;       ///< Geometry index of A: always a robot or object geometry.
  int b = -1;       ///< Geometry index of B: robot/object geometry, or environment object.
  int body_a = -1;  ///< Body of A in the RobotModel.
  int body_b = -1;  ///< Body of B, or -1 for an environment object.
  double distance = std::numeric_limits<double>::infinity();  ///< [m], signed (see above).
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();             ///< Witness point on A in W [m].
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();             ///< Witness point on B in W [m].
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitX();             ///< Unit normal from A to B in W.
};

struct CollisionWorldOptions {
  enum class MeshMode {
    Auto,  ///< Convex pieces where a sub-mesh is convex, BVH<OBBRSS> otherwise.
    Bvh    ///< One BVH<OBBRSS> per mesh.
  };
  MeshMode mesh_mode = MeshMode::Auto;
  /// With an object attached, also allow it against the bodies touching it at pivot angle 0
  /// (AllowedCollisionMatrix::allowObjectContacts), on top of the given matrix.
  bool allow_object_contacts = true;
  double object_touch_tolerance = 2e-3;  ///< [m], see allowObjectContacts.
  /// libccd GJK termination: stop when an iteration improves the distance by less than this
  /// [m]. GJK converges slowly between curved shapes (cylinder-cylinder): at 1e-6 the normal
  /// erred 2-3e-3 rad there, too much for the planner's rate rows; see the benchmark for cost.
  double distance_tolerance = 1e-9;
  enum class Narrowphase {
    Gjk,  ///< Separated convex pairs by the library's GJK (see computeDistances), else FCL.
    Fcl   ///< Every pair by FCL as described at DistancePair (the reference of the tests).
  };
  Narrowphase narrowphase = Narrowphase::Gjk;
};

/// Robot geometry + environment, queried after update(). Build a new world after attaching or
/// detaching an object (the geometry list changes). Not copyable; movable. Not thread-safe.
class CollisionWorld {
 public:
  /// Loads every robot geometry (meshes from their files). Throws InputError naming the
  /// geometry and file if a mesh is missing or malformed, or a shape is invalid.
  explicit CollisionWorld(const RobotModel& model, const AllowedCollisionMatrix& acm = {},
                          const CollisionWorldOptions& options = {});
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  // --- environment ---------------------------------------------------------------------------
  /// Add a static object with shape pose X_WS; returns its geometry index. Throws InputError
  /// (naming `name`) on an invalid shape, a non-finite pose, a position beyond +-kMaxCoordinate
  /// (shape.hpp) or an unreadable mesh.
  int addEnvironmentObject(const std::string& name, const Shape& shape,
                           const Eigen::Isometry3d& X_WS);
  /// Remove all environment objects (robot geometry indices stay valid).
  void clearEnvironment();
  /// Remove the environment object `name` without a rebuild. Its geometry index stays
  /// reserved (inactive): adding the same name with the same shape later reuses it, so the
  /// indices, and the order of computeDistances' pairs, do not depend on the edit history.
  /// Throws InputError if no active object has that name.
  void removeEnvironmentObject(const std::string& name);
  /// Move the environment object `name` to X_WS without a rebuild (InputError if absent, the
  /// pose is not finite or its position beyond +-kMaxCoordinate).
  void setEnvironmentPose(const std::string& name, const Eigen::Isometry3d& X_WS);
  /// Make the active environment equal to `obstacles` (by name) with the fewest edits: moves,
  /// reactivations, additions, removals. Throws InputError on a bad obstacle.
  void syncEnvironment(const std::vector<Obstacle>& obstacles);
  /// True for robot geometries and active environment objects.
  bool isActive(int g) const;

  // --- queries -------------------------------------------------------------------------------
  /// Set the robot geometry poses from forward kinematics of the model this world was built
  /// from. Throws InputError if `data` belongs to a model with another number of bodies.
  void update(const KinematicsData& data);

  /// Every relevant pair closer than influence_distance [m] (> 0), sorted by (a, b):
  /// robot vs environment, robot vs robot not allowed by the ACM (pairs on one body never),
  /// the object vs environment and vs robot bodies it does not touch. Broadphase: FCL dynamic
  /// AABB tree of the environment queried with each robot piece's AABB grown by the influence
  /// distance; robot-robot pairs from a list fixed at construction; both culled by bounding
  /// spheres before the narrowphase. Reuses `out`'s capacity.
  void computeDistances(double influence_distance, std::vector<DistancePair>& out);

  /// computeDistances starts each pair's GJK from that pair's last direction (a warm start:
  /// fewer iterations between nearby poses; the result agrees to the tolerance, not bit for
  /// bit). Forgetting them makes the following results depend on the poses alone: the planner
  /// calls it at the start of every motion and verification, so a plan does not depend on
  /// earlier requests.
  void resetWarmStart();

  /// The closest relevant pair (exact, no influence limit; pairs pruned by bounding-sphere
  /// lower bounds only). distance = +inf and a = -1 if there is no relevant pair.
  DistancePair minDistance();
  /// True if some relevant pair is closer than margin [m] (>= 0; 0: penetration or touching).
  bool anyCollision(double margin = 0.0);
  /// Narrowphase of one pair of geometries regardless of the ACM (a must be a robot geometry).
  DistancePair pairDistance(int a, int b);

  // --- geometry ------------------------------------------------------------------------------
  int numGeometries() const;
  int numRobotGeometries() const;
  int numEnvironmentObjects() const { return numGeometries() - numRobotGeometries(); }
  bool isEnvironment(int g) const { return g >= numRobotGeometries(); }
  const std::string& geometryName(int g) const;
  /// Body index of a robot geometry, -1 for an environment object.
  int geometryBody(int g) const;
  const Shape& geometryShape(int g) const;
  /// Pose of the shape frame S in W (robot geometry: at the last update()).
  const Eigen::Isometry3d& geometryPose(int g) const;
  /// Index of a geometry by name; throws InputError if unknown.
  int geometryIndex(const std::string& name) const;
  /// Radius [m] of a sphere about its body frame's origin that covers robot geometry g (all
  /// its pieces, meshes by their vertices): how far its points lie from the body origin.
  double geometryReach(int g) const;
  /// Number of FCL objects (pieces) of a geometry and how many of them are BVHs.
  int numPieces(int g) const;
  int numBvhPieces(int g) const;
  /// True if the pair (robot geometry a, any geometry b) is checked by computeDistances.
  bool isPairChecked(int a, int b) const;
  /// The matrix in use (the given one plus the object's contacts, see options).
  const AllowedCollisionMatrix& allowedCollisionMatrix() const;
  const CollisionWorldOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pivotplan
