// The whole-body kinematic model: URDF (urdfdom) -> KDL tree (kdl_parser) -> chain root..tip,
// plus the virtual pivot joint between the fingertips and a grasped object.
//
// Frames (monogram notation): W is the model root (world/map); B a body (link) frame; T the
// tool frame between the fingertips (the chain tip); O the grasped object's frame, which turns
// about the pivot axis relative to T by the pivot joint angle.
//
// Degrees of freedom are the movable joints on the chain root..tip, in chain order, followed by
// the pivot joint while an object is attached. Joints of the tree off the chain (fingers, say)
// are frozen: finger joints at half the gripper opening, all others at zero.
#pragma once
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "pivotplan/model/object_model.hpp"
#include "pivotplan/model/shape.hpp"

namespace pivotplan {

enum class JointType { Fixed, Revolute, Continuous, Prismatic };
const char* to_string(JointType type);

/// A degree of freedom.
struct JointInfo {
  std::string name;
  JointType type = JointType::Revolute;
  double lower = 0.0;           ///< Position limit [rad or m]; -inf for continuous joints.
  double upper = 0.0;           ///< Position limit [rad or m]; +inf for continuous joints.
  double velocity_limit = 0.0;  ///< [rad/s or m/s], > 0.
  int body = -1;                ///< The body this joint moves (its child link).
};

/// A rigid frame of the model (one per URDF link, plus "object" while an object is attached).
/// Its pose is X_WB = X_WP * X_PJ * M(axis_J, q), P the parent body, M the joint motion
/// (rotation about or translation along axis_J, a unit vector in the joint frame J).
struct Body {
  std::string name;
  int parent = -1;  ///< Parent body index, -1 for the root.
  JointType joint_type = JointType::Fixed;
  std::string joint_name;  ///< URDF joint from the parent (empty for the root).
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< Joint origin in the parent.
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitZ();       ///< Joint axis in J (unit).
  int dof = -1;               ///< Index into q, or -1 for a fixed or frozen joint.
  double frozen_value = 0.0;  ///< Position of a frozen (non-chain) joint [rad or m].
};

/// Options of the model that are not in the URDF: the robot's metadata (which joints are the
/// base, the fingers, what the pivot joint is called). Generic code reads robot roles from
/// here, never from joint names.
struct ModelOptions {
  /// The mobile base's joints on the chain (planar x, y, yaw; any names), each named once:
  /// they get the base's regularization cost and acceleration limit in the planner. Empty: a
  /// fixed-base robot.
  std::vector<std::string> base_joints;
  /// Name of the virtual pivot joint between the fingertips and a held object: non-empty and
  /// no joint name of the URDF.
  std::string pivot_joint = "pivot_joint";
  /// Prismatic finger joints off the chain, each named once; each is frozen at half the
  /// gripper opening, so its URDF limits must hold [0, max_gripper_opening / 2].
  std::vector<std::string> finger_joints;
  double gripper_opening = 0.0;       ///< Distance between the finger pads [m].
  double max_gripper_opening = 0.11;  ///< [m]
  /// Pivot (closing) axis in T: any unit vector perpendicular to z_T, the approach axis
  /// (+-x_T, +-y_T, ...; many hands close along y).
  Eigen::Vector3d pivot_axis_T = Eigen::Vector3d::UnitX();
  double pivot_velocity_limit = 1.0;  ///< [rad/s]

  // --- URDF loading ---------------------------------------------------------------------------
  /// Directories for package://<pkg>/... mesh paths, searched first: each is either a package
  /// root (its name, or the <name> in its package.xml, is the package) or a directory holding
  /// packages (<dir>/<pkg>). After them: ROS_PACKAGE_PATH (colon-separated, same rules) and
  /// AMENT_PREFIX_PATH (colon-separated prefixes, <prefix>/share/<pkg>).
  std::vector<std::string> package_dirs;
  /// What a link's mesh collision geometry becomes (see MeshCollision); per link name,
  /// overriding mesh_collision.
  MeshCollision mesh_collision = MeshCollision::Hull;
  std::map<std::string, MeshCollision> link_mesh_collision;
  /// Folder of derived mesh files (hulls), keyed by the mesh file's content hash. Empty:
  /// $PIVOTPLAN_CACHE_DIR, else $XDG_CACHE_HOME/pivotplan, else ~/.cache/pivotplan.
  std::string cache_dir;
  /// Limits of the URDF tree checked before KDL recurses over it: links in the whole file
  /// and depth (links on the longest root-to-leaf path).
  int max_links = 10000;
  int max_depth = 1000;

  // --- margins (robot metadata for the planner; NaN: the planner's own default) --------------
  double security_margin = std::numeric_limits<double>::quiet_NaN();  ///< Links [m].
  double object_margin = std::numeric_limits<double>::quiet_NaN();    ///< Held object [m].
};

/// R_TC: the closing frame C of a tool frame T whose closing axis is `pivot_axis_T` (in T):
/// x_C the closing axis, z_C = z_T the approach axis, y_C = z_C x x_C. The identity for the
/// x axis, Rz(+90 deg) for y. The grasp conventions (approach angle, grasp frame O, the object
/// frame at pivot angle 0) are stated in C, so any closing axis plans alike. Throws InputError
/// unless the axis is finite, non-zero and perpendicular to z_T (|a . z_T| <= 1e-6 |a|).
Eigen::Matrix3d closingFrame(const Eigen::Vector3d& pivot_axis_T);

/// Immutable kinematic model apart from its explicit edit operations (attach/detach an object,
/// set the opening); after an edit, make a new KinematicsData. Copyable (a value type).
struct UrdfBuilder;

class RobotModel {
 public:
  /// Mesh collision elements of the URDF and what became of them, in geometry order.
  static std::vector<MeshReport> meshReport(const RobotModel& model);
  /// The cache folder `options` resolve to (see ModelOptions::cache_dir); not created here.
  static std::string cacheDir(const ModelOptions& options);
  /// Absolute path of the file of a package:// URL, searched as ModelOptions::package_dirs
  /// says. Throws InputError naming the package and every place looked at.
  static std::string resolvePackageUrl(const std::string& url, const ModelOptions& options);

  /// Mesh collision elements (STL, OBJ, DAE; relative, file:// or package:// paths) become
  /// their convex hull unless options say otherwise (see ModelOptions, meshReport). Checked
  /// before KDL sees the tree: its size and depth, links with two parents, floating or
  /// planar joints on the chain, every collision element (none is dropped).
  /// Bounds (shape.hpp): every joint, collision and visual <origin xyz> component and every
  /// prismatic chain joint's limits within +-kMaxCoordinate = 1e3 m; box sizes, radii and
  /// lengths in (0, 1e3] m; mesh scales in [1e-6, 1e3] (a mesh's scaled vertices are bounded
  /// like origins when the collision world loads it); a joint <axis xyz> is a direction whose
  /// largest component lies in [1e-6, 1e6] in magnitude (it is normalized).
  /// Not supported: <mimic> (every chain joint is an independent dof and every other joint is
  /// frozen), so a mimic joint on the chain, one following a chain joint, and any other mimic
  /// the freezing disagrees with are errors ("mimic joints are not supported"); a finger
  /// following a finger with multiplier 1 and offset 0, or a frozen joint following a frozen
  /// one with offset 0, passes.
  /// The options are checked against the model: finger joints (ModelOptions::finger_joints)
  /// prismatic, off the chain, with limits holding [0, max_gripper_opening / 2]; base joints on
  /// the chain; no joint named twice in either list; the pivot joint's name not a URDF joint's.
  /// Parse a URDF file. Throws InputError naming the file, or the link, on any problem.
  static RobotModel fromUrdfFile(const std::string& path, const std::string& root,
                                 const std::string& tip, const ModelOptions& options = {});
  /// Parse URDF text; `source` names it in error messages; relative mesh paths resolve
  /// against `base_dir`.
  static RobotModel fromUrdfString(const std::string& urdf, const std::string& root,
                                   const std::string& tip, const ModelOptions& options = {},
                                   const std::string& source = "<string>",
                                   const std::string& base_dir = ".");

  // --- structure ---------------------------------------------------------------------------
  int dof() const { return static_cast<int>(joints_.size()); }
  int numBodies() const { return static_cast<int>(bodies_.size()); }
  const std::vector<JointInfo>& joints() const { return joints_; }
  const std::vector<Body>& bodies() const { return bodies_; }
  const Body& body(int index) const { return bodies_.at(index); }
  /// Body index of a frame name; throws InputError listing close names if unknown.
  int bodyIndex(const std::string& name) const;
  bool hasBody(const std::string& name) const { return body_index_.count(name) > 0; }
  /// Index of a dof by joint name; throws InputError if unknown.
  int jointIndex(const std::string& name) const;
  const std::string& rootName() const { return bodies_[0].name; }
  int tipBody() const { return tip_body_; }
  const std::string& sourceName() const { return source_; }
  /// Chain joints in order as KDL extracted them (movable ones are the dofs before the pivot).
  const std::vector<std::string>& chainSegments() const { return chain_segments_; }
  /// The URDF text this model was built from (for reference solvers in tests).
  const std::string& urdf() const { return urdf_; }

  /// Number of dofs on the robot (the pivot joint excluded).
  int robotDof() const { return robot_dof_; }
  /// Collision geometry of the links (from the URDF) and of the attached object.
  const std::vector<CollisionGeometry>& collisionGeometries() const { return geometries_; }
  /// The body indices on the path root..b that carry a dof (b's supporting joints).
  const std::vector<int>& supportingBodies(int b) const { return supports_.at(b); }
  /// True if the dof moves body b.
  bool dofMovesBody(int dof, int b) const;
  /// True if dof i is one of options().base_joints.
  bool isBaseDof(int i) const;

  Eigen::VectorXd lowerLimits() const;
  Eigen::VectorXd upperLimits() const;
  Eigen::VectorXd velocityLimits() const;

  // --- the grasp -----------------------------------------------------------------------------
  const ModelOptions& options() const { return options_; }
  /// R_TC of the model's pivot axis (closingFrame(options().pivot_axis_T)).
  Eigen::Matrix3d closingFrame() const { return pivotplan::closingFrame(options_.pivot_axis_T); }
  /// Bodies moved by the finger joints of the options (the finger links).
  std::vector<int> fingerBodies() const;
  /// Opening between the finger pads [m], 0 <= opening <= max_gripper_opening.
  void setGripperOpening(double opening);
  double gripperOpening() const { return options_.gripper_opening; }
  /// Attach an object at the tool frame through the pivot joint (dof() grows by one): the joint
  /// frame is the closing frame C (X_TJ = [R_TC, 0]), the joint turns about x_C, and the object
  /// frame O (object_model.hpp) is X_TO = [R_TC Rx(theta), 0] at pivot angle theta. A width
  /// > 0 sets the gripper opening. Throws InputError as ObjectModel::validate does, or if the
  /// width exceeds max_gripper_opening or the name is a link's.
  void attachObject(const ObjectModel& object);
  /// Remove the object and the pivot joint; no-op if none is attached.
  void detachObject();
  bool hasObject() const { return object_body_ >= 0; }
  const ObjectModel& object() const;
  /// Body index of the object frame O, -1 if none.
  int objectBody() const { return object_body_; }
  /// Dof index of the pivot joint, -1 if none.
  int pivotDof() const { return hasObject() ? robot_dof_ : -1; }

 private:
  friend struct UrdfBuilder;  // the URDF loader's steps (urdf_loader.cpp)
  RobotModel() = default;
  void finalize();  // recompute supports_, frozen values, base flags and geometry lists

  std::string source_;
  std::string urdf_;
  std::vector<Body> bodies_;
  std::vector<JointInfo> joints_;
  std::unordered_map<std::string, int> body_index_;
  std::vector<std::vector<int>> supports_;
  std::vector<char> base_dof_;  // per dof: one of options_.base_joints (the planner asks per step)
  std::vector<CollisionGeometry> link_geometries_;
  std::vector<CollisionGeometry> geometries_;
  std::vector<std::string> chain_segments_;
  ModelOptions options_;
  ObjectModel object_;
  int tip_body_ = -1;
  int object_body_ = -1;
  int robot_dof_ = 0;
};

}  // namespace pivotplan
