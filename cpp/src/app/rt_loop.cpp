#include "pivotplan/app/rt_loop.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <ctime>

namespace pivotplan {

namespace {

long long monoNs() noexcept {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

bool finite6(const Wrench& w) noexcept {
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(w[i])) return false;
  return true;
}

double maxAbs(const Wrench& w) noexcept {
  double m = 0;
  for (int i = 0; i < 6; ++i) m = std::max(m, std::fabs(w[i]));
  return m;
}

bool heldMode(GraspMode m) noexcept {
  return m == GraspMode::Holding || m == GraspMode::SlipAvoidance || m == GraspMode::Pivoting;
}

bool holdingStatus(ControlStatus s) noexcept {
  return s == ControlStatus::NonFiniteInput || s == ControlStatus::NonFiniteResult ||
         s == ControlStatus::ImplausibleWrench || s == ControlStatus::InvalidTimeStep;
}

constexpr std::uint8_t kNone = 255;

}  // namespace

const char* toString(FireMode m) noexcept {
  switch (m) {
    case FireMode::Off: return "off";
    case FireMode::Joints: return "joints";
    case FireMode::Time: return "time";
  }
  return "?";
}

struct RtLoop::Sensor {
  TactileReading reading;
  Wrench last = Wrench::Zero();  // the last good wrench in T [N, N m]
  IoStatus status = IoStatus::Ok;
  std::uint32_t silent = 0;
  std::uint64_t valid = 0;
  bool bad = false;  // a cause of safe hold
  int reopen_wait = 0;
  RtEventCode cause = RtEventCode::SensorSilent;
  std::uint16_t cause_status = 0;
  double cause_value = 0.0;
};

RtLoop::RtLoop(const RtLoopOptions& options, std::unique_ptr<RtGrasp> grasp,
               const std::array<RtSensorPort, 2>& sensors, GripperClient& gripper, LogWriter* log,
               CommandQueue& queue)
    : opt_(options),
      period_s_(1.0 / options.rate),
      grasp_(std::move(grasp)),
      ports_(sensors),
      sensors_(std::make_unique<Sensor[]>(2)),
      gripper_(gripper),
      log_(log),
      queue_(queue),
      events_(256) {
  out_ = grasp_->controller.last();
  t0_ns_ = monoNs();
}

RtLoop::~RtLoop() = default;

double RtLoop::now() const noexcept { return (monoNs() - t0_ns_) * 1e-9; }

RtState RtLoop::state() const noexcept {
  if (fault_) return RtState::Fault;
  if (sensor_hold_ || controller_hold_ || force_hold_) return RtState::SafeHold;
  return RtState::Running;
}

RtEvent RtLoop::post(RtEventCode code, std::uint8_t index, std::uint16_t status,
                     double value) noexcept {
  RtEvent e;
  e.code = code;
  e.index = index;
  e.status = status;
  e.state = state();
  e.period = periods_;
  e.t = t_;
  e.value = value;
  events_.push(e);  // a full ring drops the line, never the loop
  const bool hold_cause = code == RtEventCode::SensorSilent || code == RtEventCode::SensorError ||
                          code == RtEventCode::SensorOutOfRange ||
                          code == RtEventCode::ControllerFault ||
                          code == RtEventCode::ForceRejected;
  if (hold_cause) {
    last_hold_ = e;
    has_hold_ = true;
  }
  return e;
}

// --- one period ------------------------------------------------------------------------------
void RtLoop::period(double lateness_us, bool resynced) noexcept {
  const long long start_ns = monoNs();
  t_ = (start_ns - t0_ns_) * 1e-9;
  // Measured when paced; after a blocking gripper motion (or unpaced) the nominal period.
  const double dt = opt_.pace && t_prev_ >= 0 && !resynced ? t_ - t_prev_ : period_s_;
  t_prev_ = t_;
  rec_ = LogRecord{};
  rec_.t = t_;
  rec_.period = periods_;
  rec_.lateness_us = lateness_us;
  handleRequests();
  fireTimedEvents();
  readSensors();
  const GraspMode before = grasp_->controller.mode();
  stepController(dt);
  updateHold();
  const double force = chooseForce();
  streamGripper(force);
  if (before == GraspMode::Releasing && grasp_->controller.mode() == GraspMode::Open)
    gripperRelease();
  if (gripper_.faulted() && !fault_)
    enterFault(RtEventCode::GripperFaultState, static_cast<std::uint16_t>(gripper_.lastStatus()),
               0.0);
  rec_.state = static_cast<std::uint8_t>(state());
  rec_.mode = static_cast<std::uint8_t>(grasp_->controller.mode());
  rec_.control_status = static_cast<std::uint8_t>(out_.status);
  for (int i = 0; i < 2; ++i) {
    rec_.sensor_status[i] = static_cast<std::uint8_t>(sensors_[i].status);
    for (int k = 0; k < 6; ++k) rec_.w[i][k] = sensors_[i].last[k];
  }
  rec_.grasp_state = static_cast<std::uint8_t>(gripper_state_.grasp);
  rec_.fn_sa = out_.fn_sa;
  rec_.fn_gp = out_.fn_gp;
  rec_.fn_measured = out_.fn_measured;
  rec_.fn_dynamic = out_.fn_dynamic;
  rec_.slip_velocity = out_.slip_velocity;
  rec_.gripper_force = gripper_state_.force_n;
  rec_.gripper_width = gripper_state_.width_mm;
  rec_.busy_us = (monoNs() - start_ns) * 1e-3;
  if (log_) log_->push(rec_);
  ++periods_;
}

void RtLoop::run(const std::atomic<bool>& stop) noexcept {
  const long long period_ns = static_cast<long long>(std::llround(1e9 / opt_.rate));
  long long next = monoNs();
  while (!stop.load(std::memory_order_acquire)) {
    next += period_ns;
    if (opt_.pace) {
      timespec ts{static_cast<time_t>(next / 1000000000LL), static_cast<long>(next % 1000000000LL)};
      while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
      }
    }
    const long long t = monoNs();
    long long late = t - next;
    const bool resynced = resync_;
    if (resynced || !opt_.pace) {  // after a blocking gripper motion: a new schedule
      resync_ = false;
      next = t;
      late = 0;
    } else if (late >= period_ns) {
      const long long skipped = late / period_ns;
      missed_ += static_cast<std::uint64_t>(skipped);
      next += skipped * period_ns;
    }
    if (opt_.pace && !resynced) lateness_.add(late * 1e-3);
    period(late * 1e-3, resynced);
  }
  safeStop();
}

void RtLoop::safeStop() noexcept {
  if (!fault_ && gripper_.connected()) {
    WsgStreamState gs;
    gripper_.streamForce(
        static_cast<float>(state() == RtState::SafeHold ? hold_force_ : last_sent_), &gs);
  }
  if (gripper_.connected()) gripper_.disconnect();
  post(RtEventCode::Stopped, 0, 0, 0.0);
}

// --- sensors ---------------------------------------------------------------------------------
void RtLoop::readSensor(int i) noexcept {
  Sensor& s = sensors_[i];
  RtSensorPort& p = ports_[i];
  bool error = false;
  if (p.port && !p.port->isOpen() && --s.reopen_wait <= 0) {
    s.reopen_wait = opt_.reopen_periods;
    if (p.port->open(p.device, p.baud) == IoStatus::Ok)
      post(RtEventCode::SensorReopened, static_cast<std::uint8_t>(i), 0, 0.0);
  }
  const IoStatus st = p.port && !p.port->isOpen() ? IoStatus::Closed : p.sensor->read(&s.reading);
  s.status = st;
  if (st == IoStatus::Ok) {
    const Wrench& w = s.reading.wrench_T;
    if (!finite6(w)) {
      error = true;
      s.cause = RtEventCode::SensorError;
      s.cause_status = static_cast<std::uint16_t>(IoStatus::DeviceError);
    } else if (maxAbs(w) > grasp_->controller.params().max_wrench) {
      error = true;
      s.cause = RtEventCode::SensorOutOfRange;
      s.cause_value = maxAbs(w);
    } else {
      s.last = w;
      s.silent = 0;
      ++s.valid;
    }
  } else if (st == IoStatus::DeviceError) {
    error = true;
    s.cause = RtEventCode::SensorError;
    s.cause_status = static_cast<std::uint16_t>(st);
  } else {
    // Saturates: a wrap (after 99 days at 500 Hz) would read as a live sensor.
    if (s.silent < UINT32_MAX) ++s.silent;
    s.cause = RtEventCode::SensorSilent;
    s.cause_status = static_cast<std::uint16_t>(st);
    s.cause_value = s.silent;
    if (st == IoStatus::Closed && p.port) {
      p.port->close();
      s.reopen_wait = opt_.reopen_periods;
    }
  }
  s.bad = error || s.silent > static_cast<std::uint32_t>(opt_.sensor_silent_periods);
}

void RtLoop::readSensors() noexcept {
  const bool was[2] = {sensors_[0].bad, sensors_[1].bad};
  readSensor(0);
  readSensor(1);
  sensor_hold_ = sensors_[0].bad || sensors_[1].bad;
  for (int i = 0; i < 2; ++i)
    if (sensors_[i].bad && !was[i])
      post(sensors_[i].cause, static_cast<std::uint8_t>(i), sensors_[i].cause_status,
           sensors_[i].cause_value);
}

// --- controller and safe hold ----------------------------------------------------------------
void RtLoop::stepController(double dt) noexcept {
  if (sensor_hold_) return;  // no valid data: the controller waits (its output is held)
  const long long start_ns = monoNs();
  out_ = grasp_->controller.step(sensors_[0].last, sensors_[1].last, dt);
  rec_.controller_us = (monoNs() - start_ns) * 1e-3;
  rec_.dt = dt;
  const bool bad = holdingStatus(out_.status);
  if (bad && !controller_hold_) {
    controller_hold_ = true;
    post(RtEventCode::ControllerFault, 0, static_cast<std::uint16_t>(out_.status), 0.0);
  } else if (!bad) {
    controller_hold_ = false;
  }
  const double f = out_.force;
  const bool valid = std::isfinite(f) && f >= 0 && f <= grasp_->controller.params().max_force;
  if (!valid && !force_hold_) {
    force_hold_ = true;
    post(RtEventCode::ForceRejected, 0, 0, f);
  } else if (valid) {
    force_hold_ = false;
  }
  if (!bad && valid) last_good_sa_ = out_.fn_sa;
}

void RtLoop::updateHold() noexcept {
  const bool hold = inHold();
  if (hold && !was_hold_) {
    // The last safe force, never below the slipping-avoidance force of the last good sample
    // while the object is held.
    double f = last_sent_;
    if (heldMode(grasp_->controller.mode())) f = std::max(f, last_good_sa_);
    hold_force_ = std::clamp(f, 0.0, grasp_->controller.params().max_force);
  }
  if (!hold && was_hold_) {
    post(RtEventCode::SensorsBack, 0, 0, 0.0);
    was_hold_ = false;
    if (pending_ != kNone) {
      const auto c = static_cast<GraspCommand>(pending_);
      pending_ = kNone;
      applyCommand(c, pending_value_, nullptr);
    }
  }
  was_hold_ = hold;
}

// After the gripper's grasp motion it holds the object at the target force: until the
// controller has seen the contact and finished its grasp ramp, no less than that is sent
// (sensor replies that lag the motion would otherwise stream the approach force).
double RtLoop::chooseForce() noexcept {
  if (inHold()) return hold_force_;
  if (grasp_floor_ > 0 && grasp_->controller.mode() != GraspMode::Grasping) grasp_floor_ = 0.0;
  return std::max(out_.force, grasp_floor_);
}

// --- gripper ---------------------------------------------------------------------------------
void RtLoop::streamGripper(double force) noexcept {
  rec_.gripper_status = kNone;
  if (fault_) return;  // no gripper commands until ack
  const double max_force = grasp_->controller.params().max_force;
  if (!(std::isfinite(force) && force >= 0 && force <= max_force)) {
    // The last line of defence: what was sent before was checked here too.
    post(RtEventCode::ForceRejected, 0, 0, force);
    force_hold_ = true;
    force = last_sent_;
  }
  rec_.force_cmd = force;
  WsgStreamState gs;
  const IoStatus st = gripper_.streamForce(static_cast<float>(force), &gs);
  last_sent_ = force;
  gripper_status_ = st;
  rec_.gripper_status = static_cast<std::uint8_t>(st);
  if (st != IoStatus::Ok) {
    streamFailed(st);
    return;
  }
  last_reply_t_ = t_;
  const WsgGraspState before = gripper_state_.grasp;
  gripper_state_ = gs;
  // Part lost while releasing (or open) is the object let go, not a fault.
  const GraspMode m = grasp_->controller.mode();
  const bool letting_go = m == GraspMode::Releasing || m == GraspMode::Open;
  if (gs.grasp == WsgGraspState::PartLost && before != WsgGraspState::PartLost && !letting_go)
    enterFault(RtEventCode::GripperPartLost, 0, 0.0);
  else if (gs.grasp == WsgGraspState::Error)
    enterFault(RtEventCode::GripperFaultState, 0, 0.0);
}

void RtLoop::streamFailed(IoStatus st) noexcept {
  switch (st) {
    case IoStatus::Timeout:
    case IoStatus::BadFrame:
    case IoStatus::BadCrc:
    case IoStatus::TooLong:
    case IoStatus::Dropped: {
      // A reply to an earlier period that came late (skipped by the client) is an answer:
      // a gripper slower than the per-period wait but within the deadline is alive. Only
      // replies newer than the last such one count (late_replies): one old reply replayed
      // over and over is not an answer.
      const std::uint64_t late = gripper_.stats().late_replies;
      if (late != stale_seen_) {
        stale_seen_ = late;
        last_reply_t_ = t_;
      }
      const double silent_ms = (t_ - last_reply_t_) * 1e3;
      if (silent_ms > opt_.gripper_deadline_ms)
        enterFault(RtEventCode::GripperSilent, static_cast<std::uint16_t>(st), silent_ms);
      break;
    }
    case IoStatus::DeviceError:
      enterFault(RtEventCode::GripperError, static_cast<std::uint16_t>(gripper_.lastStatus()), 0.0);
      break;
    default: enterFault(RtEventCode::GripperLinkLost, static_cast<std::uint16_t>(st), 0.0);
  }
}

void RtLoop::enterFault(RtEventCode code, std::uint16_t status, double value) noexcept {
  if (fault_) return;
  fault_ = true;
  last_fault_ = post(code, 0, status, value);
  has_fault_ = true;
}

void RtLoop::acknowledge(RtReply* reply) noexcept {
  if (!fault_ && !gripper_.faulted()) return;  // nothing to acknowledge
  resync_ = true;
  // A reply left from before the fault answers the first AckFault (bad_frame): its own reply
  // then answers the next one.
  IoStatus st = gripper_.acknowledge();
  for (int k = 0; k < 3 && st == IoStatus::BadFrame; ++k) st = gripper_.acknowledge();
  if (st != IoStatus::Ok) {
    reply->ok = false;
    reply->error = RtError::AckFailed;
    reply->detail = static_cast<std::uint16_t>(st);
    reply->detail2 = static_cast<std::uint16_t>(gripper_.lastStatus());
    post(RtEventCode::AckFailed, 0, static_cast<std::uint16_t>(st), 0.0);
    return;
  }
  fault_ = false;
  t_ = now();
  last_reply_t_ = t_;
  post(RtEventCode::Acknowledged, 0, 0, 0.0);
}

// A motion command that found the gripper silent or the link gone is a fault; true if so.
bool RtLoop::motionFailed(IoStatus st) noexcept {
  if (st == IoStatus::Timeout) {
    enterFault(RtEventCode::GripperSilent, static_cast<std::uint16_t>(st), (now() - t_) * 1e3);
    return true;
  }
  if (st == IoStatus::Closed || st == IoStatus::IoError || st == IoStatus::OpenFailed) {
    enterFault(RtEventCode::GripperLinkLost, static_cast<std::uint16_t>(st), 0.0);
    return true;
  }
  return false;
}

// After a streaming exchange that got no reply, that reply may still be on its way and would
// answer the next command: one streaming exchange with the command deadline skips it (the
// client drops streaming replies of other sequence numbers) and leaves the line clean.
void RtLoop::syncGripper() noexcept {
  if (gripper_status_ == IoStatus::Ok) return;
  WsgReply r;
  const auto seq = static_cast<std::uint16_t>(gripper_state_.seq + 0x8000u);
  const IoStatus st = gripper_.command(WsgRequest::streamForce(seq, static_cast<float>(last_sent_)),
                                       &r, gripper_.options().command_timeout_us);
  gripper_status_ = st;
  if (st == IoStatus::Ok) last_reply_t_ = now();
}

bool RtLoop::gripperGrasp(double force, RtReply* reply) noexcept {
  const double width_mm = grasp_->object.width * 1000.0;
  if (!(width_mm > 0)) return true;  // an object without a width: force streaming only
  resync_ = true;
  syncGripper();
  WsgReply r;
  const float speed = static_cast<float>(opt_.speed_mm_s);
  IoStatus st = gripper_.command(WsgRequest::setForceLimit(static_cast<float>(force)), &r);
  if (st == IoStatus::Ok)
    st = gripper_.command(WsgRequest::grasp(static_cast<float>(width_mm), speed), &r);
  const auto wsg = static_cast<std::uint16_t>(gripper_.lastStatus());
  if (st == IoStatus::Ok || st == IoStatus::DeviceError) {
    const float max_force = static_cast<float>(grasp_->controller.params().max_force);
    const IoStatus lim = gripper_.command(WsgRequest::setForceLimit(max_force), &r);
    if (st == IoStatus::Ok) st = lim;
  }
  if (st == IoStatus::Ok) {
    last_reply_t_ = now();  // it answered: the streaming deadline starts again
    return true;
  }
  post(RtEventCode::GripperCommandFailed, 0, static_cast<std::uint16_t>(st), wsg);
  if (reply) {
    reply->ok = false;
    reply->error = RtError::GripperFailed;
    reply->detail = static_cast<std::uint16_t>(st);
    reply->detail2 = wsg;
  }
  motionFailed(st);
  return false;
}

void RtLoop::gripperRelease() noexcept {
  double width_mm = opt_.open_width_mm;
  if (!(width_mm > 0) && grasp_->object.width > 0) width_mm = grasp_->object.width * 1000.0 + 20.0;
  if (!(width_mm > 0) || fault_) return;
  resync_ = true;
  syncGripper();
  WsgReply r;
  const IoStatus st = gripper_.command(
      WsgRequest::release(static_cast<float>(width_mm), static_cast<float>(opt_.speed_mm_s)), &r);
  if (st == IoStatus::Ok) {
    last_reply_t_ = now();
    return;
  }
  post(RtEventCode::GripperCommandFailed, 1, static_cast<std::uint16_t>(st),
       static_cast<double>(gripper_.lastStatus()));
  motionFailed(st);
}

// --- requests --------------------------------------------------------------------------------
void RtLoop::handleRequests() noexcept {
  RtRequest req;
  for (int k = 0; k < 4 && queue_.requests.pop(&req); ++k) {
    RtReply reply = handle(req);
    queue_.replies.push(reply);
  }
}

RtReply RtLoop::handle(const RtRequest& req) noexcept {
  RtReply reply;
  reply.id = req.id;
  switch (req.kind) {
    case RtRequestKind::Command: handleCommand(req, &reply); break;
    case RtRequestKind::Ack: acknowledge(&reply); break;
    case RtRequestKind::Rebias:
      if (grasp_->controller.mode() != GraspMode::Open) {
        reply.ok = false;
        reply.error = RtError::NotOpen;
        break;
      }
      for (auto& p : ports_) p.sensor->rebias();
      break;
    case RtRequestKind::Status: break;
    case RtRequestKind::SetObject:
      if (grasp_->controller.mode() != GraspMode::Open) {
        reply.ok = false;
        reply.error = RtError::NotOpen;
        reply.grasp = req.grasp;  // refused: the server deletes the new one
        break;
      }
      reply.grasp = grasp_.release();
      grasp_.reset(req.grasp);
      out_ = grasp_->controller.last();
      last_good_sa_ = 0.0;
      break;
    case RtRequestKind::LoadEvents:
    case RtRequestKind::Fire:
    case RtRequestKind::JointState: handleEvents(req, &reply); break;
  }
  reply.status = status();
  return reply;
}

void RtLoop::handleCommand(const RtRequest& req, RtReply* reply) noexcept {
  double value = req.value;
  if (req.command == GraspCommand::Grasp && !req.has_value) value = opt_.grasp_force;
  applyCommand(req.command, value, reply);
}

// Shared by the socket's commands (reply set) and the switch events (reply null).
bool RtLoop::applyCommand(GraspCommand c, double value, RtReply* reply) noexcept {
  auto refuse = [&](RtError e) {
    if (reply) {
      reply->ok = false;
      reply->error = e;
    }
    return false;
  };
  if (fault_) return refuse(RtError::InFault);
  SlipController& ctrl = grasp_->controller;
  if ((c == GraspCommand::Grasp || c == GraspCommand::Hold) && !ctrl.params().forceInRange(value))
    return refuse(RtError::ForceOutOfRange);
  if (c == GraspCommand::Open) {
    ctrl.open();
    hold_force_ = 0.0;
    grasp_floor_ = 0.0;
    pending_ = kNone;
  } else if (inHold()) {
    if (c == GraspCommand::Grasp) return refuse(RtError::SensorsNotReady);
    pending_ = static_cast<std::uint8_t>(c);  // followed when the sensors are back
    pending_value_ = value;
    if (reply) reply->deferred = true;
    return true;
  } else if (c == GraspCommand::Grasp) {
    // A grasp while a bias is being taken (after rebias) would fold the grasp load into it.
    if (!ports_[0].sensor->biased() || !ports_[1].sensor->biased()) return refuse(RtError::Biasing);
    const GraspMode before = ctrl.mode();
    if (!ctrl.grasp(value)) return refuse(RtError::NotAccepted);
    if (before == GraspMode::Open) {
      if (!gripperGrasp(value, reply)) {
        ctrl.open();
        return false;
      }
      if (grasp_->object.width > 0) grasp_floor_ = value;  // the motion closed on the object
    }
  } else if (!ctrl.apply(c, value)) {
    return refuse(RtError::NotAccepted);
  }
  rec_.command = static_cast<std::uint8_t>(c);
  rec_.command_value = value;
  if (c == GraspCommand::Open) gripperRelease();
  return true;
}

void RtLoop::fireEvent(const GraspCommandEvent& e) noexcept {
  rec_.event = static_cast<std::uint8_t>(e.command);
  ++fired_;
  if (!applyCommand(e.command, e.value, nullptr)) ++rejected_;
}

void RtLoop::fireTimedEvents() noexcept {
  if (fire_ != FireMode::Time || !runtime_) return;
  const auto& ev = runtime_->events();
  // At most one event per period, in order (as SwitchRuntime fires them).
  if (time_next_ < static_cast<int>(ev.size()) && ev[time_next_].t <= t_ - fire_t0_)
    fireEvent(ev[time_next_++]);
}

void RtLoop::handleEvents(const RtRequest& req, RtReply* reply) noexcept {
  auto refuse = [&](RtError e) {
    reply->ok = false;
    reply->error = e;
  };
  if (req.kind == RtRequestKind::LoadEvents) {
    reply->runtime = runtime_.release();
    runtime_.reset(req.runtime);
    fire_ = FireMode::Off;
    time_next_ = 0;
    fired_ = rejected_ = 0;
  } else if (req.kind == RtRequestKind::Fire) {
    if (req.fire != FireMode::Off && !runtime_) return refuse(RtError::NoEvents);
    fire_ = req.fire;
    fire_t0_ = t_;
    time_next_ = 0;
    fired_ = rejected_ = 0;
    if (runtime_) runtime_->reset();
  } else if (fire_ == FireMode::Joints) {
    if (!runtime_) return refuse(RtError::NoEvents);
    if (req.n_joints < 0 || req.n_joints > kRtMaxJoints) return refuse(RtError::WrongJointCount);
    bool finite = std::isfinite(req.t);
    for (int i = 0; i < req.n_joints; ++i) finite = finite && std::isfinite(req.q[i]);
    if (!finite) return refuse(RtError::BadJointState);
    const Eigen::Map<const Eigen::VectorXd> q(req.q, req.n_joints);
    const SwitchRuntimeOutput o = runtime_->update(req.t, q);
    if (o.status == SwitchRuntimeStatus::BadInput) return refuse(RtError::WrongJointCount);
    if (o.fired) {
      fireEvent(o.event);
      reply->fired = true;
      reply->event = o.event;
    }
  }
}

RtStatus RtLoop::status() const noexcept {
  RtStatus s;
  s.state = state();
  s.mode = grasp_->controller.mode();
  s.control_status = out_.status;
  s.dynamic = grasp_->controller.dynamicEnabled();
  s.t = t_;
  s.force = last_sent_;
  s.fn_measured = out_.fn_measured;
  s.fn_sa = out_.fn_sa;
  s.fn_gp = out_.fn_gp;
  s.hold_force = hold_force_;
  s.periods = periods_;
  s.missed = missed_;
  s.lateness_p50 = lateness_.quantile(0.5);
  s.lateness_p99 = lateness_.quantile(0.99);
  s.lateness_max = lateness_.max();
  for (int i = 0; i < 2; ++i) {
    s.sensors[i].status = static_cast<std::uint8_t>(sensors_[i].status);
    s.sensors[i].ok = !sensors_[i].bad;
    s.sensors[i].silent_periods = sensors_[i].silent;
    s.sensors[i].valid = sensors_[i].valid;
    s.sensors[i].biased = ports_[i].sensor->biased();
  }
  s.gripper_status = static_cast<std::uint8_t>(gripper_status_);
  s.gripper_faulted = fault_;
  s.grasp_state = static_cast<std::uint8_t>(gripper_state_.grasp);
  s.gripper_force = gripper_state_.force_n;
  s.gripper_width = gripper_state_.width_mm;
  s.events_loaded = runtime_ ? static_cast<std::uint32_t>(runtime_->events().size()) : 0;
  s.events_fired = fired_;
  s.events_rejected = rejected_;
  s.events_next = !runtime_ ? 0 : fire_ == FireMode::Time ? time_next_ : runtime_->nextEvent();
  s.fire = fire_;
  s.pending = pending_;
  s.has_fault = has_fault_;
  s.last_fault = last_fault_;
  s.has_hold = has_hold_;
  s.last_hold = last_hold_;
  s.mu = grasp_->controller.params().mu;
  s.min_force = grasp_->controller.params().min_force;
  s.max_force = grasp_->controller.params().max_force;
  s.log_dropped = log_ ? log_->dropped() : 0;
  return s;
}

}  // namespace pivotplan
