// Simulation of an object held between two soft pads, closed around the SlipController.
//
// The object is a rigid body with generalized coordinates q = (s_y, s_z, theta) relative to the
// fingers: translational slip of the grasp point in the pad plane (y_T, z_T) and rotation about
// the pivot axis x_T. Its loads are gravity and the inertial forces of the moving tool frame T
// (translation, Euler, centrifugal and Coriolis terms).
//
// Force convention (slip_controller.hpp): the gripper applies a GRASP FORCE F, the sum over the
// two pads; each pad presses with N = F / 2. The contact of each pad is a soft patch of radius
// rho = delta N^gamma (at most pad_radius) at the pad centre; its friction set is the limit
// surface at N (translational limit mu N, torsional 2 mu xi delta N^(1+gamma)); the object sees
// both pads. Pad physics:
//   - stiction: while the object sticks, the set has the static coefficient static_ratio * mu;
//     sliding, the kinetic one mu; the object sticks again when the stick wrench fits the
//     kinetic set;
//   - viscous terms of each pad on the sliding velocity at the contact, translational
//     viscous_translation [N s/m] and torsional viscous_torsion [N m s/rad];
//   - elastic pads (pad_shear_modulus > 0): each pad deflects like an elastic half-space under
//     a circular patch of radius a = rho in full stick (Mindlin 1949; Lubkin 1951; Johnson,
//     "Contact Mechanics", 1985, ch. 7), Poisson ratio 1/2 (an incompressible elastomer):
//     tangential stiffness 8 G a / (2 - nu) = 16 G a / 3 [N/m], torsional 16 G a^3 / 3
//     [N m/rad] per pad. The friction acts between the deflected pad surface and the object
//     (in series): while it sticks the object moves with the pad surface and the pads' elastic
//     wrench changes by -K du (incremental, so a change of the normal force does not jump it);
//     when it would leave the friction set the object slides, the slip velocity (object minus
//     pad surface) in the set's negative normal cone (maximum dissipation), solved implicitly
//     per step as the point of the set closest to the stick wrench in the metric
//     h A + K^-1 / h (A the inverse mass matrix); K -> inf is the rigid step.
//     pad_shear_modulus = 0: rigid pads (the object sticks rigidly);
//   - what the pad sensors measure is the whole tangential wrench on the pads: friction (the
//     elastic wrench) plus the viscous terms.
// Time stepping is velocity-level (Moreau / Stewart-Trinkle style) in the contact coordinates
// (the object's velocity at the pad centre and its rotation rate): the friction impulse makes
// the velocity zero when that needs a wrench inside the set (stick); otherwise it is the wrench
// of the set closest in the metric of the inverse mass matrix (maximum dissipation). Viscous
// terms are implicit. The object leaves the fingers when the contact patch no longer overlaps
// the object's face: the pad centre, in O, lies farther than the patch radius outside
// [faceLo(), faceHi()] (ObjectModel: the y-z extent of its shape in O). The object's
// rotational inertia is ObjectModel::inertiaCog(); its friction is GraspSimParams::mu (the
// object's mu is the controller's nominal value).
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "pivotplan/control/contact_model.hpp"
#include "pivotplan/control/grasp_command.hpp"
#include "pivotplan/control/limit_surface.hpp"
#include "pivotplan/control/slip_controller.hpp"
#include "pivotplan/model/object_model.hpp"
#include "pivotplan/sim/gripper_model.hpp"
#include "pivotplan/sim/tactile_sensor_model.hpp"
#include "pivotplan/sim/tool_motion.hpp"
#include "pivotplan/switching/pivot_correction.hpp"

namespace pivotplan {

/// Simulation parameters (the true contact; the controller may assume other values). The
/// defaults equal the contact section of python/pivotplan/data/gripper.yaml (a test checks it
/// field by field); mu and pad are the object's and pad 0's there.
struct GraspSimParams {
  double mu = 0.5;                    ///< true (kinetic, Coulomb) friction coefficient [-], > 0
  double static_ratio = 1.25;         ///< static / kinetic friction coefficient [-], in [1, 2]
  PadParams pad{};                    ///< true pad model (both fingers)
  double pad_radius = 0.012;          ///< pad half-size: bound of the patch radius [m], > 0
  double dt = 2e-3;                   ///< internal step [s], in (0, 0.01] (one per tick at 500 Hz)
  double viscous_translation = 10.0;  ///< per pad, on the sliding velocity [N s/m], >= 0
  double viscous_torsion = 0.005;     ///< per pad, on the rotation rate [N m s/rad], >= 0
  /// Shear modulus G of the pad elastomer [Pa], in [0, 1e9]; 0: rigid pads.
  double pad_shear_modulus = 0.19e6;
  Eigen::Vector3d gravity_W{0.0, 0.0, -9.81};  ///< gravity in W [m/s^2]
};

/// Time series at the sensor rate.
struct GraspSimLog {
  std::vector<double> t;               ///< [s]
  std::vector<double> theta;           ///< object angle relative to the fingers [rad]
  std::vector<double> theta_vertical;  ///< angle of the CoG direction from gravity, pad plane [rad]
  std::vector<double> omega;           ///< pivot (slip) velocity dtheta/dt [rad/s]
  std::vector<double> slip;            ///< translational slip |s| [m]
  std::vector<double> fn;              ///< true grasp force (sum over the pads) [N]
  std::vector<double> fn_measured;     ///< measured grasp force 2 min(|fx0|, |fx1|) [N]
  std::vector<double> fn_sa;           ///< controller's fn_SA [N]
  std::vector<double> fn_gp;           ///< controller's fn_GP [N]
  std::vector<double> force_cmd;       ///< commanded force [N]
  std::vector<double> omega_est;       ///< observer's slip velocity [rad/s]
  std::vector<double> tool_angle;      ///< tool rotation about x_T since the start [rad]
  std::vector<int> mode;               ///< GraspMode as int
  std::vector<Wrench> wrench0, wrench1;  ///< measured finger wrenches (T) [N, N m]
  /// With a pivot correction (run's second form; empty otherwise): the estimated object angle
  /// [rad], the plan's pivot angle [rad] and 1 while a corrective window is open.
  std::vector<double> theta_est, theta_planned;
  std::vector<int> correcting;
  int corrections = 0;      ///< corrective windows opened
  bool dropped = false;     ///< the object fell
  double drop_time = -1.0;  ///< when [s] (-1: never)
};

/// The plan's pivot angle over time, for the closed-loop pivot correction in run().
struct PlannedPivotAngle {
  std::vector<double> t;      ///< times on the motion's clock [s], increasing
  std::vector<double> angle;  ///< the plan's pivot angle at those times [rad]
  /// Linear interpolation at time t [s] (held constant outside); 0 if empty.
  double at(double t) const noexcept;
};

/// Initial state of a run.
struct GraspSimInit {
  double theta = 0.0;  ///< object angle relative to the fingers [rad]
  double force = 0.0;  ///< initial grasp force (sum over the pads) [N] (0: gap `gap`)
  double gap = 0.0;    ///< initial gap if force = 0 [m] (0: the object width, touching)
};

/// The state of a run between controller ticks (GraspSim::reset / advance).
struct GraspSimState {
  double t = 0.0;                                ///< time on the motion's clock [s]
  Eigen::Vector3d q = Eigen::Vector3d::Zero();   ///< (s_y, s_z, theta) [m, m, rad]
  Eigen::Vector3d qd = Eigen::Vector3d::Zero();  ///< their rates [m/s, m/s, rad/s]
  /// Tangential wrench of both pads on the object, last step: friction plus viscous terms
  /// (f_y, f_z [N] at the pad centre, torque about x_T [N m]) in T.
  Eigen::Vector3d lambda = Eigen::Vector3d::Zero();
  /// Elastic wrench of both pads' deflection on the object (the friction part of lambda with
  /// elastic pads; zero with rigid ones) [N, N, N m] in T.
  Eigen::Vector3d elastic = Eigen::Vector3d::Zero();
  bool sticking = true;     ///< the contact stuck in the last step
  bool dropped = false;     ///< the object fell
  double drop_time = -1.0;  ///< when [s] (-1: never)
  /// The integration broke down (a non-finite state): the object is no longer stepped, q and
  /// qd keep their last finite values, the pads feel nothing. run() throws InputError then.
  bool diverged = false;
  double diverge_time = -1.0;  ///< when [s] (-1: never)
};

/// The most controller ticks one run() takes (duration * sensor rate): its log is ~300 bytes
/// a tick.
inline constexpr double kMaxRunTicks = 2e6;

class GraspSim {
 public:
  /// Throws InputError naming the parameter (the object as ObjectModel::validate checks it,
  /// its width > 0 and its face; mu, pad.*, dt, ...; TactileSensorParams as validateSensor).
  GraspSim(const GraspSimParams& params, const ObjectModel& object,
           const GripperModelParams& gripper, const TactileSensorParams& sensor);

  /// Run for `duration` [s] from the motion's start time, closing the loop around `controller`
  /// at the sensor rate; events are applied at the first controller tick at or after their time.
  /// Throws InputError (no log) for: a duration not in (0, kMaxRunTicks / rate]; an event
  /// with a non-finite time, or a Grasp / Hold value outside the controller's [min_force,
  /// max_force] (checked before the run); an event the controller refuses in its mode at that
  /// tick (SlipController::apply false); and a state that turns non-finite during the run
  /// (GraspSimState::diverged). A returned log is a normal run: every sample finite.
  GraspSimLog run(SlipController& controller, const ToolMotion& motion,
                  const std::vector<GraspCommandEvent>& events, double duration,
                  const GraspSimInit& init = {});
  /// The same with the closed-loop pivot correction in the loop: every tick, `correction`
  /// hears the measured wrenches, the plan's angle `planned` at the tick and the events'
  /// current modality command; the commands it issues go to the controller. Throws
  /// InputError if `planned` is empty, its sizes differ or its times decrease.
  GraspSimLog run(SlipController& controller, const ToolMotion& motion,
                  const std::vector<GraspCommandEvent>& events, double duration,
                  const GraspSimInit& init, PivotCorrection& correction,
                  const PlannedPivotAngle& planned);

  // --- stepping (what run() does, for device emulators and external loops) ----------------
  /// Start a run at the motion's start time (keeps a copy of the motion; allocates).
  void reset(const ToolMotion& motion, const GraspSimInit& init = {});
  /// Advance one controller period (1 / sensor.rate) with the grasp force command (sum over
  /// the pads) [N]; `open`
  /// drives the fingers open. The command reaches the gripper after gripper.delay. Never
  /// allocates, never throws.
  void advance(double force_cmd, bool open) noexcept;
  /// The true wrenches the object applies to each finger's pad now, in T (contact_model.hpp).
  void fingerWrenches(Wrench* wrench0, Wrench* wrench1) const noexcept;
  /// The grasp force the gripper applies now: the sum over the two pads [N] (the quantity of
  /// advance()'s command and of the controller's measurement).
  double normalForce() const noexcept;
  /// The normal force of one pad now, half the grasp force [N].
  double padNormalForce() const noexcept;
  /// The contact patch radius now, min(delta N^gamma, pad_radius) [m].
  double patchRadius() const noexcept;
  /// Stiffness of both pads together now (tangential y, z [N/m], torsional [N m/rad]) at the
  /// current patch radius; zero with rigid pads (pad_shear_modulus = 0) or no contact.
  Eigen::Vector3d padStiffness() const noexcept;
  /// True if the pad centre at slide s = (s_y, s_z) [m] in T and object angle theta [rad] lies
  /// outside the object's face grown by the patch radius r [m] (the object has left the pads).
  bool outsideFace(const Eigen::Vector2d& s, double theta, double r) const noexcept;
  /// The gap between the pads now [m].
  double gap() const noexcept;
  /// The angle of the object's CoG direction (from the grasp point) from gravity, in the pad
  /// plane, now [rad] (0: hanging straight down; 0 if either direction is undefined).
  double verticalAngle() const noexcept;
  /// The controller period 1 / sensor.rate [s].
  double period() const noexcept { return 1.0 / sp_.rate; }
  const GraspSimState& state() const noexcept { return st_; }
  const ToolMotion& motion() const noexcept { return motion_; }

  const GraspSimParams& params() const noexcept { return p_; }
  const ObjectModel& object() const noexcept { return obj_; }
  const TactileSensorParams& sensorParams() const noexcept { return sp_; }

  /// Friction resolution (exposed for tests): the total friction (f_y, f_z, torque) of both
  /// pads on the object for one step, given the stick wrench lambda_s = -M v*/dt, the inverse
  /// mass matrix A, the pad normal force fn [N] (each pad) and the friction coefficient mu.
  Eigen::Vector3d resolveFriction(const Eigen::Vector3d& lambda_stick, const Eigen::Matrix3d& A,
                                  double fn, double mu) const noexcept;
  /// True if the wrench (f_y, f_z, torque) of both pads lies inside the friction set of pad
  /// normal force fn [N] and coefficient mu.
  bool insideFrictionSet(const Eigen::Vector3d& lambda, double fn, double mu) const noexcept;

 private:
  /// The object's dynamics in contact coordinates now: qd = T u, mass matrix Mu, load Qu
  /// (gravity, inertial forces) at the motion time ts [s].
  struct ContactDynamics {
    Eigen::Matrix3d T, Mu;
    Eigen::Vector3d Qu, u;
  };
  ContactDynamics contactDynamics(double ts) const noexcept;
  void physicsStep(double t, double h) noexcept;
  /// One step of the contact with rigid pads (arguments as elasticContactStep's).
  Eigen::Vector3d rigidContactStep(const Eigen::Matrix3d& Mu, const Eigen::Vector3d& u,
                                   const Eigen::Vector3d& Qu, const Eigen::Vector3d& b, double fn,
                                   double h) noexcept;
  /// One step of the contact with elastic pads: returns the new contact velocity u+ given the
  /// contact-space mass Mu, velocity u, load Qu, viscous terms b and pad normal force fn [N].
  Eigen::Vector3d elasticContactStep(const Eigen::Matrix3d& Mu, const Eigen::Vector3d& u,
                                     const Eigen::Vector3d& Qu, const Eigen::Vector3d& b, double fn,
                                     double h) noexcept;
  void logTick(GraspSimLog& log, const ControlOutput& out, const Wrench& mw0,
               const Wrench& mw1) const;
  GraspSimLog runLoop(SlipController& controller, const ToolMotion& motion,
                      const std::vector<GraspCommandEvent>& events, double duration,
                      const GraspSimInit& init, PivotCorrection* correction,
                      const PlannedPivotAngle* planned);

  GraspSimParams p_;
  ObjectModel obj_;
  GripperModelParams gp_;
  TactileSensorParams sp_;
  LimitSurface ls_;
  // run state
  ToolMotion motion_;
  GripperModel grip_;
  GraspSimState st_;
  Eigen::Matrix3d R_WT0_ = Eigen::Matrix3d::Identity();
  std::vector<std::pair<double, bool>> delay_;  // ring buffer of delayed commands
  std::size_t delay_head_ = 0;
  int sub_ = 1;      // internal steps per controller period
  double h_ = 1e-3;  // internal step [s]
};

}  // namespace pivotplan
