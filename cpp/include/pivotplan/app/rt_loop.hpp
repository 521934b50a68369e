// The real-time loop of pivotplan-rt. Each period [1 / rate s]:
//   requests from the command queue -> switch events due by time -> read both finger sensors
//   -> SlipController::step -> safety check -> GripperClient::streamForce -> one log record.
//
// States (rt_event.hpp), each change posted as an RtEvent:
//  - Running: the controller's force goes to the gripper.
//  - SafeHold: a sensor silent for more than sensor_silent_periods periods, or delivering an
//    error (frozen, non-finite calibration), or a wrench component above max_wrench, or the
//    controller reporting a non-finite input / result, or a force failing the check before the
//    gripper: the force held is the last safe one, never below the slipping-avoidance force of
//    the last good sample (while the object is held). Mode commands (switch events included)
//    are recorded, not followed (`open` excepted, `grasp` refused); when the sensors deliver
//    again the last recorded one is applied and the state is Running.
//  - Fault: the gripper gave no streaming reply (a late one counts) for deadline_ms, answered
//    with an error status, reported part lost or its own fault state, or the link was lost.
//    No gripper command is sent until `ack` (AckFault), which leaves it.
// A non-finite, negative or above-max_force force is never sent: the last sent one is sent
// instead and the state is SafeHold. After the gripper's grasp motion (which closes on the
// object at the target force) the force sent while the controller is still Grasping is at
// least that target.
//
// Real-time contract: period() never allocates and never throws. Requests that move the
// fingers (grasp from open, release / open, ack) call blocking gripper commands with their
// own deadline (command_timeout); the period after them is not counted as late.
#pragma once
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "pivotplan/app/command_queue.hpp"
#include "pivotplan/app/knowledge_base.hpp"
#include "pivotplan/app/lateness_stats.hpp"
#include "pivotplan/app/log_ring.hpp"
#include "pivotplan/app/rt_event.hpp"
#include "pivotplan/control/slip_controller.hpp"
#include "pivotplan/io/gripper_client.hpp"
#include "pivotplan/io/serial_port.hpp"
#include "pivotplan/io/tactile_sensor.hpp"
#include "pivotplan/switching/switch_runtime.hpp"

namespace pivotplan {

/// The controller of one object with the object (built off the real-time thread).
struct RtGrasp {
  RtGrasp(const SlipControllerParams& params, const ObjectModel& object_)
      : controller(params), object(object_) {}
  SlipController controller;
  ObjectModel object;  ///< width [m] for the gripper's grasp motion (0: no motion)
};

struct RtLoopOptions {
  double rate = 500.0;                ///< [Hz]
  int sensor_silent_periods = 3;      ///< a sensor silent longer than this: safe hold
  double gripper_deadline_ms = 20.0;  ///< no valid streaming reply for longer: fault [ms]
  double grasp_force = 10.0;          ///< grasp without a force [N]
  double speed_mm_s = 50.0;           ///< gripper grasp / release motion speed [mm/s]
  double open_width_mm = 0.0;         ///< release opening [mm] (0: object width + 20 mm)
  int reopen_periods = 250;           ///< a closed sensor line is opened again this often
  /// false: period() is called back to back (tests with a lockstep gripper emulator) and
  /// the controller's dt is 1 / rate; true: run() paces at the rate, dt is measured.
  bool pace = true;
};

/// One finger sensor: the driver and, to reopen a closed line, its port and device.
struct RtSensorPort {
  TactileSensor* sensor = nullptr;
  SerialPort* port = nullptr;  ///< may be null (no reopening)
  std::string device;
  int baud = 1000000;
};

class RtLoop {
 public:
  /// grasp: the initial controller (owned). The sensors (biased), the gripper (connected),
  /// the log writer (may be null) and the queue must outlive the loop. Allocates.
  RtLoop(const RtLoopOptions& options, std::unique_ptr<RtGrasp> grasp,
         const std::array<RtSensorPort, 2>& sensors, GripperClient& gripper, LogWriter* log,
         CommandQueue& queue);
  ~RtLoop();
  RtLoop(const RtLoop&) = delete;
  RtLoop& operator=(const RtLoop&) = delete;

  /// One period now (no waiting). lateness_us: how late it started [us]; resynced: the one
  /// before blocked on a gripper motion (the controller's dt is then the nominal period).
  void period(double lateness_us = 0.0, bool resynced = false) noexcept;
  /// Periods at the rate until `stop` is set, then safeStop(). Never throws.
  void run(const std::atomic<bool>& stop) noexcept;
  /// The release-free safe stop: the last safe force once more (unless in Fault), then the
  /// gripper's Disconnect announcement; posts Stopped.
  void safeStop() noexcept;

  /// State transitions for the reporting thread (consumer side).
  SpscRing<RtEvent>& events() noexcept { return events_; }
  /// The state as `status` reports it (call from the loop's thread, or when it is idle).
  RtStatus status() const noexcept;
  RtState state() const noexcept;
  const ControlOutput& output() const noexcept { return out_; }
  const SlipController& controller() const noexcept { return grasp_->controller; }
  std::uint64_t periods() const noexcept { return periods_; }
  const LatenessStats& lateness() const noexcept { return lateness_; }

 private:
  struct Sensor;
  void handleRequests() noexcept;
  RtReply handle(const RtRequest& request) noexcept;
  void handleCommand(const RtRequest& request, RtReply* reply) noexcept;
  void handleEvents(const RtRequest& request, RtReply* reply) noexcept;
  bool applyCommand(GraspCommand command, double value, RtReply* reply) noexcept;
  void fireEvent(const GraspCommandEvent& event) noexcept;
  void fireTimedEvents() noexcept;
  void readSensors() noexcept;
  void readSensor(int i) noexcept;
  void stepController(double dt) noexcept;
  void updateHold() noexcept;
  double chooseForce() noexcept;
  void streamGripper(double force) noexcept;
  void streamFailed(IoStatus status) noexcept;
  void enterFault(RtEventCode code, std::uint16_t status, double value) noexcept;
  void acknowledge(RtReply* reply) noexcept;
  bool inHold() const noexcept { return sensor_hold_ || controller_hold_ || force_hold_; }
  void syncGripper() noexcept;
  bool gripperGrasp(double force, RtReply* reply) noexcept;
  void gripperRelease() noexcept;
  bool motionFailed(IoStatus status) noexcept;
  RtEvent post(RtEventCode code, std::uint8_t index, std::uint16_t status, double value) noexcept;
  double now() const noexcept;  // [s] since the start

  RtLoopOptions opt_;
  double period_s_;
  std::unique_ptr<RtGrasp> grasp_;
  std::unique_ptr<SwitchRuntime> runtime_;
  std::array<RtSensorPort, 2> ports_;
  std::unique_ptr<Sensor[]> sensors_;
  GripperClient& gripper_;
  LogWriter* log_;
  CommandQueue& queue_;
  SpscRing<RtEvent> events_;
  LatenessStats lateness_;
  LogRecord rec_;
  ControlOutput out_;
  long long t0_ns_ = 0;
  double t_ = 0.0, t_prev_ = -1.0;
  std::uint64_t periods_ = 0, missed_ = 0;
  // safe hold
  bool sensor_hold_ = false, controller_hold_ = false, force_hold_ = false, was_hold_ = false;
  double hold_force_ = 0.0, last_good_sa_ = 0.0;
  double grasp_floor_ = 0.0;  // [N] while grasping after the gripper's grasp motion
  std::uint8_t pending_ = 255;
  double pending_value_ = 0.0;
  bool has_hold_ = false;
  RtEvent last_hold_;
  // gripper
  bool fault_ = false, has_fault_ = false;
  RtEvent last_fault_;
  double last_sent_ = 0.0, last_reply_t_ = 0.0;
  std::uint64_t stale_seen_ = 0;  // the client's count of late (live) streaming replies
  IoStatus gripper_status_ = IoStatus::Ok;
  WsgStreamState gripper_state_;
  bool resync_ = false;
  GraspMode mode_before_ = GraspMode::Open;
  // switch events
  FireMode fire_ = FireMode::Off;
  double fire_t0_ = 0.0;
  int time_next_ = 0;
  std::uint32_t fired_ = 0, rejected_ = 0;
};

}  // namespace pivotplan
