// Requests from the command server (socket thread) to the real-time loop, and the loop's
// replies, over two lock-free SPSC rings. Everything here is plain data: objects that must be
// built with allocation (a new controller for another object, a SwitchRuntime for a plan) are
// built by the server and handed over by pointer; the loop hands back the one it no longer
// uses, and the server deletes it.
#pragma once
#include <cstdint>

#include "pivotplan/app/rt_event.hpp"
#include "pivotplan/app/spsc_ring.hpp"
#include "pivotplan/control/grasp_command.hpp"
#include "pivotplan/control/slip_controller.hpp"

namespace pivotplan {

struct RtGrasp;  // rt_loop.hpp
class SwitchRuntime;

enum class RtRequestKind : std::uint8_t {
  Command,     ///< a GraspCommand (command, value, has_value)
  Ack,         ///< acknowledge the gripper fault
  Rebias,      ///< take the sensor bias again
  Status,      ///< reply with the status
  SetObject,   ///< grasp: the new controller and object
  LoadEvents,  ///< runtime: the new switch events
  Fire,        ///< fire: the firing mode
  JointState,  ///< t, q[0..n_joints)
};

/// Where the loaded switch events fire from.
enum class FireMode : std::uint8_t { Off = 0, Joints = 1, Time = 2 };
/// "off", "joints", "time".
const char* toString(FireMode mode) noexcept;

constexpr int kRtMaxJoints = 64;  ///< joints of a `q` request at most

struct RtRequest {
  std::uint32_t id = 0;
  RtRequestKind kind = RtRequestKind::Status;
  GraspCommand command = GraspCommand::Open;
  double value = 0.0;  ///< force [N] of grasp / hold
  bool has_value = false;
  FireMode fire = FireMode::Off;
  double t = 0.0;  ///< joint state time [s]
  int n_joints = 0;
  double q[kRtMaxJoints] = {};       ///< [rad or m]
  RtGrasp* grasp = nullptr;          ///< SetObject (ownership passes to the loop if accepted)
  SwitchRuntime* runtime = nullptr;  ///< LoadEvents (ownership passes to the loop)
};

/// Why a request was refused.
enum class RtError : std::uint8_t {
  None = 0,
  NotAccepted,      ///< the controller does not accept the command in its mode
  InFault,          ///< the gripper is in fault: ack first
  SensorsNotReady,  ///< safe hold (a sensor failed): grasp refused
  NotOpen,          ///< object / rebias need the fingers open (mode open)
  NoEvents,         ///< fire / q without loaded events
  WrongJointCount,  ///< q with another number of joints than the loaded plan
  BadJointState,    ///< q not finite
  GripperFailed,    ///< a gripper command failed (detail: IoStatus, detail2: WsgStatus)
  AckFailed,        ///< AckFault failed (detail: IoStatus)
  ForceOutOfRange,  ///< grasp / hold force outside [min_force, max_force]
  Biasing,          ///< the sensors are still taking their bias (after rebias): grasp refused
};

struct RtSensorStatus {
  std::uint8_t status = 0;           ///< IoStatus of the last read
  bool ok = true;                    ///< delivering (not the cause of a safe hold)
  std::uint32_t silent_periods = 0;  ///< reads in a row without a valid sample
  std::uint64_t valid = 0;           ///< valid samples since start
  bool biased = true;                ///< the bias is taken (false for a while after rebias)
};

/// The loop's state for `status` (and the tests).
struct RtStatus {
  RtState state = RtState::Running;
  GraspMode mode = GraspMode::Open;
  ControlStatus control_status = ControlStatus::Ok;
  bool dynamic = false;
  double t = 0.0;            ///< [s] since the loop started
  double force = 0.0;        ///< last force command sent [N]
  double fn_measured = 0.0;  ///< [N]
  double fn_sa = 0.0;        ///< [N]
  double fn_gp = 0.0;        ///< [N]
  double hold_force = 0.0;   ///< force held in safe hold [N]
  std::uint64_t periods = 0, missed = 0;
  double lateness_p50 = 0.0, lateness_p99 = 0.0, lateness_max = 0.0;  ///< [us]
  RtSensorStatus sensors[2];
  std::uint8_t gripper_status = 0;  ///< IoStatus of the last exchange
  bool gripper_faulted = false;     ///< the loop is in Fault for the gripper
  std::uint8_t grasp_state = 0;     ///< WsgGraspState
  double gripper_force = 0.0;       ///< [N]
  double gripper_width = 0.0;       ///< [mm]
  std::uint32_t events_loaded = 0, events_fired = 0, events_rejected = 0;
  std::int32_t events_next = 0;
  FireMode fire = FireMode::Off;
  std::uint8_t pending = 255;  ///< GraspCommand deferred by safe hold (255: none)
  bool has_fault = false;      ///< last_fault holds the last gripper fault
  RtEvent last_fault;
  bool has_hold = false;  ///< last_hold holds the last safe-hold cause
  RtEvent last_hold;
  double mu = 0.0;                          ///< the controller's friction coefficient [-]
  double min_force = 0.0, max_force = 0.0;  ///< the controller's limits [N]
  std::uint64_t log_dropped = 0;
};

struct RtReply {
  std::uint32_t id = 0;
  bool ok = true;
  RtError error = RtError::None;
  std::uint16_t detail = 0, detail2 = 0;
  bool deferred = false;  ///< a command recorded in safe hold, applied when the sensors are back
  bool fired = false;     ///< JointState: an event fired
  GraspCommandEvent event;
  RtStatus status;                   ///< always filled
  RtGrasp* grasp = nullptr;          ///< the controller the loop gives back (the server deletes it)
  SwitchRuntime* runtime = nullptr;  ///< the runtime the loop gives back
};

/// The two rings (one request in flight at a time is the server's rule).
struct CommandQueue {
  SpscRing<RtRequest> requests{16};
  SpscRing<RtReply> replies{16};
};

}  // namespace pivotplan
