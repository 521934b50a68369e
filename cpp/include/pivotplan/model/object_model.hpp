// The one object type: what the knowledge base knows of an object, what a plan carries, what
// the robot model hangs from the pivot joint, what the grasp simulator holds and what
// pivotplan-rt configures its controller with.
//
// Frame O (the object frame): its origin is the grasp point (the pivot, between the fingertips),
// x_O is the closing (pivot) axis, z_O the approach direction into the object. The collision
// shape's own frame S sits at X_OS in O. SI units throughout.
#pragma once
#include <limits>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "pivotplan/model/shape.hpp"

namespace pivotplan {

/// Bounds of ObjectModel::validate: mass [kg], mu [-] (as GraspSimParams::mu), inertia [kg m^2].
inline constexpr double kMinMass = 1e-4, kMaxMass = 1e3;
inline constexpr double kMaxMu = 10.0;
inline constexpr double kMaxInertia = 1e3;

struct ObjectModel {
  std::string name = "object";  ///< Its name (its obstacle's name in a scene), non-empty.
  std::string description;      ///< Free text (the knowledge base's).
  double mass = 0.0;            ///< [kg], in [kMinMass, kMaxMass] (0 here: not set).
  Eigen::Vector3d p_OCog = Eigen::Vector3d::Zero();  ///< CoG offset from the grasp point, in O [m].
  Shape shape;                                       ///< Collision shape, in its frame S.
  Eigen::Isometry3d X_OS = Eigen::Isometry3d::Identity();  ///< Pose of S in O (rigid).
  double width = 0.0;  ///< Between the finger pads when grasped [m], >= 0 (0: keep the opening).
  double mu = 0.0;  ///< Nominal friction coefficient pad/object [-], in (0, kMaxMu] (0: not set).
  /// Inertia about the axis through the CoG parallel to x_O [kg m^2], >= 0. NaN: that of a
  /// uniform solid filling the shape's extent in O, mass (ey^2 + ez^2) / 12 (see extent()).
  double inertia = std::numeric_limits<double>::quiet_NaN();

  /// Throws InputError naming `what`, the object and the bad field ("<what> 'E'.mass: ...")
  /// unless: the name is non-empty; mass in [kMinMass, kMaxMass]; mu in (0, kMaxMu]; width
  /// >= 0 and finite; p_OCog and X_OS's position finite and within +-kMaxCoordinate; the shape
  /// valid (Shape::validate); X_OS rigid; inertia NaN or in [0, kMaxInertia]. A default
  /// ObjectModel (mass and mu 0: not set) does not validate.
  void validate(const std::string& what = "object") const;

  /// Edge lengths [m] of the axis-aligned box in O around the shape: |R_OS| d, d the shape's
  /// own box (box: its size; cylinder (2r, 2r, l); sphere (2r, 2r, 2r); capsule (2r, 2r,
  /// l + 2r)). NaN for a mesh (its vertices are not loaded here).
  Eigen::Vector3d extent() const noexcept;
  /// Corners of that box in O [m]: p_OS -+ extent() / 2.
  Eigen::Vector3d boundsLo() const noexcept;
  Eigen::Vector3d boundsHi() const noexcept;
  /// The gripped face in the pad plane: the (y, z) extent of the box in O, grown to contain
  /// the grasp point (faceLo <= 0 <= faceHi) [m]. A cylinder grasped across its diameter
  /// touches the pads along its length; its y extent is its diameter. NaN for a mesh.
  Eigen::Vector2d faceLo() const noexcept;
  Eigen::Vector2d faceHi() const noexcept;
  /// The inertia in use about the axis through the CoG parallel to x_O [kg m^2]: `inertia`,
  /// or the uniform-solid value when it is NaN.
  double inertiaCog() const noexcept;
  /// The inertia about the pivot axis (x_O through the grasp point) [kg m^2]:
  /// inertiaCog() + mass (cog_y^2 + cog_z^2) (parallel axis theorem).
  double inertiaGraspPoint() const noexcept;

  /// The simulator's and the device emulators' stock object: a 0.5 kg box 0.06 x 0.06 x
  /// 0.15 m grasped across its 0.06 m width 0.025 m below its top edge (face y in [-0.03,
  /// 0.03], z in [-0.025, 0.125] m), CoG 0.05 m along z_O, inertia 5e-4 kg m^2, mu 0.5.
  static ObjectModel stockBox();
};

}  // namespace pivotplan
