// The grasp controller: slipping avoidance (static limit-surface part plus the dynamic part
// from the slip observer) and gripper pivoting, behind a small state machine (Costanzo, De
// Maria, Natale, T-RO 2019; Costanzo, Stelter et al., RA-L 2020, sec. III-A).
//
// Force convention (the one used everywhere in pivotplan: controller, simulator, gripper model,
// sensor model, device emulators, experiments; the authors' public controller uses it too):
//   the GRASP FORCE is the SUM of the normal forces of the two pads. Each pad carries half of it.
//   It is measured from the two finger wrenches as 2 * min(|fx0|, |fx1|) (x_T is the pad normal).
//   A finger's minimum normal force m_i comes from that finger's own tangential load and torsional
//   moment (limit surface); the slipping-avoidance force is safety_gain * (m_0 + m_1), the
//   gripper-pivoting force is the torque-free minimum ft_0 / mu + ft_1 / mu (times pivot_gain,
//   1 by default: no margin), both floored at min_force and capped at max_force.
//   Why a pivoting margin (the bundled gripper.yaml uses pivot_gain 1.1): on the limit surface
//   a pad carrying its tangential load while the object turns has its centre of rotation at
//   the distance c where the boundary force f(c) equals the load; at the torque-free minimum
//   (f = mu N) c is infinite and every turn slides the object through the pads. With the
//   margin g the load is mu N / g: c = 1.18 rho for g = 1.1 (k = 4), so the pad slides about
//   1.2 rho per radian of pivoting (8 mm at rho 6.8 mm), and a 2 rad turn stays on the face.
// A hanging object of weight m g, both pads sharing its load, thus needs a grasp force of
// m g / mu (each pad m g / (2 mu), whose friction mu m g / (2 mu) carries half the weight).
//
// Real-time contract: step() and the mode commands never allocate and never throw; step()
// returns a ControlOutput with a status (ruckig-style Result). Any status other than Ok or
// Saturated holds the last safe force command: a non-finite wrench, a time step that is not
// finite, not positive or above max_time_step, a wrench that is implausible (a component above
// max_wrench) or shows no contact while the object is held, and a non-finite intermediate
// result. Every field of the returned ControlOutput is finite.
#pragma once
#include <array>
#include <cstdint>

#include "pivotplan/control/contact_model.hpp"
#include "pivotplan/control/grasp_command.hpp"
#include "pivotplan/control/limit_surface.hpp"
#include "pivotplan/control/slip_observer.hpp"

namespace pivotplan {

/// States of the grasp state machine.
enum class GraspMode : std::uint8_t {
  Open,           ///< force command 0, the gripper opens
  Grasping,       ///< closing at approach_force until contact, then a ramp to the target force
  Holding,        ///< constant target force
  SlipAvoidance,  ///< fn_SA (static limit-surface part, plus the dynamic part if enabled)
  Pivoting,       ///< fn_GP (measured torque taken as zero, no dynamic part), entered by a ramp
  Releasing,      ///< ramp down to zero, then Open
};

/// Result of one controller step.
enum class ControlStatus : std::uint8_t {
  Ok,                 ///< nominal
  Saturated,          ///< the wanted force exceeded max_force and was capped
  NonFiniteInput,     ///< a wrench had a NaN / inf entry: last safe force held
  InvalidTimeStep,    ///< dt not finite or <= 0: last safe force held
  TimeStepTooLarge,   ///< dt > max_time_step (missed ticks): last safe force held
  ImplausibleWrench,  ///< a wrench component above max_wrench: last safe force held
  ContactLost,        ///< measured grasp force below contact_force while held: last force held
  NonFiniteResult,    ///< an intermediate result was not finite: last safe force held
};

/// How the two fingers' minimum forces combine into the grasp force (sum convention above).
/// Sum: m_0 + m_1 (the authors'; each pad gets the mean of the two minima). Max: 2 max(m_0, m_1)
/// (each pad gets the larger minimum; differs from Sum only for unequal finger loads).
enum class FingerCombination : std::uint8_t { Sum, Max };

/// Controller parameters; validated by the SlipController constructor.
struct SlipControllerParams {
  double mu = 0.5;                                     ///< friction coefficient pad/object [-], > 0
  std::array<PadParams, 2> pads{};                     ///< soft pad model per finger
  FingerCombination combine = FingerCombination::Sum;  ///< per-finger minima -> grasp force
  double safety_gain = 1.1;       ///< slipping-avoidance gain on the minimum [-], >= 1
  double pivot_gain = 1.0;        ///< gain on the torque-free minimum [-], in [1, safety_gain]
  double min_force = 1.0;         ///< floor of fn_SA / fn_GP (grasp force) [N], > 0
  double max_force = 80.0;        ///< gripper maximum grasp force [N], > min_force
  double contact_force = 0.3;     ///< measured grasp force that counts as contact [N], > 0
  double max_time_step = 0.02;    ///< dt above this is a fault [s] (10 ticks at 500 Hz), <= 0.1
  double max_wrench = 400.0;      ///< |wrench component| above this is implausible [N, N m]
  double approach_force = 0.5;    ///< force command while closing [N], > 0
  double ramp_rate = 20.0;        ///< ramp rate (grasp, pivot entry, release) [N/s], > 0
  SlipObserverParams observer{};  ///< rotational slip model (dynamic part)
  double kp = 5.0;                ///< proportional gain on |omega| [N s / rad], >= 0
  double ki = 50.0;               ///< pseudo-integral gain [N / rad], >= 0
  double leak_time = 1.0;         ///< leak time constant of the pseudo-integral [s], > 0
  double dynamic_max = 20.0;      ///< saturation of the dynamic part [N], >= 0
  double omega_deadband = 0.02;   ///< |omega| below this is ignored [rad/s], >= 0

  /// True if a commanded grasp force [N] is in [min_force, max_force] (false for NaN): the one
  /// test the controller, the real-time loop and the simulator apply to Grasp and Hold.
  bool forceInRange(double force) const noexcept {
    return force >= min_force && force <= max_force;
  }
};

/// Everything one step computes.
struct ControlOutput {
  double force = 0.0;          ///< grasp force command (sum over the pads) [N] (never NaN)
  double fn_sa = 0.0;          ///< slipping-avoidance grasp force (static + dynamic, bounded) [N]
  double fn_gp = 0.0;          ///< gripper-pivoting grasp force [N]
  double fn_static = 0.0;      ///< static part before the floor / cap [N]
  double fn_dynamic = 0.0;     ///< dynamic part [N]
  double fn_measured = 0.0;    ///< measured grasp force 2 min(|fx0|, |fx1|) [N]
  double slip_velocity = 0.0;  ///< observer's omega [rad/s] (0 while the dynamic part is off)
  double slip_angle = 0.0;     ///< observer's theta [rad]
  GraspMode mode = GraspMode::Open;          ///< mode after the step
  ControlStatus status = ControlStatus::Ok;  ///< result of the step
};

/// The grasp controller. Construct once (allocates the limit-surface tables), then step at the
/// sensor rate.
class SlipController {
 public:
  /// Throws InputError naming the parameter (mu, pads[i].delta/gamma/k, safety_gain, ...).
  explicit SlipController(const SlipControllerParams& params);

  /// One control step with the two finger wrenches (in T, see contact_model.hpp) and the time
  /// since the last step dt [s]. Never throws, never allocates.
  ControlOutput step(const Wrench& wrench0, const Wrench& wrench1, double dt) noexcept;

  /// Close until contact, then ramp to target_force [N]; accepted from Open / Holding /
  /// Releasing (returns false otherwise or if target_force is not in [min_force, max_force]).
  bool grasp(double target_force) noexcept;
  /// Hold a constant force [N] (accepted while in contact).
  bool hold(double force) noexcept;
  /// Slipping avoidance; dynamic = true adds the observer-based part. Accepted while in contact.
  bool startSlipAvoidance(bool dynamic) noexcept;
  /// Gripper pivoting, entered with a ramp from the current command. Accepted while in contact.
  bool startPivoting() noexcept;
  /// Ramp the force down to zero, then Open. Always accepted.
  bool release() noexcept;
  /// Open immediately (force 0) and reset the observer. Always accepted.
  void open() noexcept;
  /// Execute a command (value: the force [N] of Grasp / Hold); false if the current mode does
  /// not accept it (see the functions above), in which case nothing changes.
  bool apply(GraspCommand command, double value = 0.0) noexcept;

  GraspMode mode() const noexcept { return mode_; }
  bool dynamicEnabled() const noexcept { return dynamic_; }
  const ControlOutput& last() const noexcept { return out_; }
  const SlipControllerParams& params() const noexcept { return p_; }
  const LimitSurface& limitSurface(int finger) const noexcept { return ls_[finger & 1]; }
  const SlipObserver& observer() const noexcept { return observer_; }

  /// Minimum normal force of one finger (no gain, floor or cap) for a finger wrench [N]: the
  /// pad's own normal force that keeps its load inside its limit surface.
  double fingerMinForce(int finger, const Wrench& w) const noexcept;
  /// Measured grasp force of two finger wrenches, 2 min(|fx0|, |fx1|) [N].
  static double measuredGraspForce(const Wrench& w0, const Wrench& w1) noexcept;

 private:
  bool inContact() const noexcept;
  ControlOutput fault(ControlStatus status) noexcept;
  double dynamicPart(const Wrench& w0, const Wrench& w1, const FingerContact& c0,
                     const FingerContact& c1, double fn_pad, double fn_static, double dt) noexcept;
  double modeForce(ControlOutput& o, double want_sa, double want_gp, double dt) noexcept;

  SlipControllerParams p_;
  std::array<LimitSurface, 2> ls_;
  SlipObserver observer_;
  GraspMode mode_ = GraspMode::Open;
  bool dynamic_ = false;
  bool contact_ = false;
  bool ramping_ = false;
  double target_ = 0.0;
  double integral_ = 0.0;
  double last_force_ = 0.0;
  ControlOutput out_{};
};

/// Name of a mode ("open", "grasping", ...), for logs.
const char* toString(GraspMode m) noexcept;
/// Name of a status ("ok", "saturated", ...).
const char* toString(ControlStatus s) noexcept;

}  // namespace pivotplan
