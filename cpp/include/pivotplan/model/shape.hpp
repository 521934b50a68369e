// Collision shapes of links, of the grasped object and of the environment.
#pragma once
#include <memory>
#include <string>

#include <Eigen/Geometry>

namespace pivotplan {

/// Bounds of every length a model, a scene or an object states [m]: a position component
/// (joint, collision and visual origins, obstacle poses, an object's shape centre and CoG, a
/// prismatic joint's limits) lies within [-kMaxCoordinate, kMaxCoordinate] and a dimension
/// (box size, radius, length; a mesh's scaled vertices) within (0, kMaxCoordinate]. Larger
/// values are no robot or room; FCL's distance queries (libccd's GJK) abort on them.
inline constexpr double kMaxCoordinate = 1e3;
/// A mesh's per-axis scale lies within [kMinMeshScale, kMaxMeshScale] [-].
inline constexpr double kMinMeshScale = 1e-6;
inline constexpr double kMaxMeshScale = 1e3;

/// Throws InputError("<what>: <field> ...") unless every component of p is finite and within
/// +-kMaxCoordinate [m].
void validatePosition(const Eigen::Vector3d& p, const std::string& what, const char* field);

/// A collision primitive or mesh, expressed in its own frame S.
/// Box: centred at S, edges along S's axes. Cylinder and capsule: axis along z_S, centred at S.
/// Mesh: vertices in S (scaled by `scale`).
struct Shape {
  enum class Type { Box, Cylinder, Sphere, Capsule, Mesh };
  Type type = Type::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();   ///< Box edge lengths [m].
  double radius = 0.0;                              ///< Cylinder, sphere, capsule radius [m].
  double length = 0.0;                              ///< Cylinder, capsule length along z_S [m].
  std::string mesh_path;                            ///< Mesh file (STL, OBJ, DAE), absolute.
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  ///< Mesh scale per axis [-].

  static Shape box(double sx, double sy, double sz);
  static Shape cylinder(double radius, double length);
  static Shape sphere(double radius);
  static Shape capsule(double radius, double length);
  static Shape mesh(const std::string& path,
                    const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

  /// Radius [m] of the smallest sphere about S's origin that contains the shape (mesh: 0 until
  /// the collision world has loaded it).
  double bounding_radius() const;
  /// Throws InputError naming `what` and the field if a dimension is non-finite, not positive
  /// or above kMaxCoordinate, or a mesh scale is outside [kMinMeshScale, kMaxMeshScale].
  void validate(const std::string& what) const;
};

const char* to_string(Shape::Type type);

/// What a URDF mesh collision element becomes.
enum class MeshCollision {
  Hull,      ///< Its convex hull (one convex piece; MuJoCo's default), cached on disk.
  Exact,     ///< The mesh as is: convex sub-meshes as convex pieces, others as BVH trees.
  Decompose  ///< A convex decomposition (not available in this build: InputError).
};
const char* to_string(MeshCollision mode);

/// What became of one mesh collision element of the URDF at load time.
struct MeshReport {
  std::string geometry;  ///< CollisionGeometry name, "<link>/<k>" (the first of its pieces).
  std::string link;
  std::string source_path;  ///< The mesh file the URDF names (resolved, absolute).
  std::string used_path;    ///< The file the collision geometry reads (the hull in the cache).
  MeshCollision mode = MeshCollision::Hull;
  bool closed = false;       ///< Every edge of the source shared by two triangles.
  bool convex = false;       ///< The source was already closed and convex (hull = mesh).
  double mesh_volume = 0.0;  ///< Volume of the source mesh, scaled [m^3] (divergence theorem;
                             ///< meaningful when closed).
  double hull_volume = 0.0;  ///< Volume of the geometry used [m^3] (= mesh_volume if exact).
  int pieces = 1;            ///< Convex pieces used (hull: 1).
  bool cache_hit = false;    ///< The derived file was already in the cache.
};

/// A shape rigidly attached to a body B of the robot model, at pose X_BS.
struct CollisionGeometry {
  int body = -1;     ///< Body index in the RobotModel.
  std::string name;  ///< "<link>/<k>" for URDF geometry.
  Shape shape;
  Eigen::Isometry3d X_BS = Eigen::Isometry3d::Identity();  ///< Pose of S in the body frame B.
  /// For a URDF mesh element: what became of it (null for primitives and the object).
  std::shared_ptr<const MeshReport> mesh_report;
};

}  // namespace pivotplan
