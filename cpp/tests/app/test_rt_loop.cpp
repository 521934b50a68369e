// The real-time loop against the in-process emulators (rt_fixture.hpp), one period at a time:
// the nominal grasp -> slipping avoidance -> pivoting -> release sequence reproduced exactly by
// an independent SlipController fed the logged wrenches; sensor faults -> safe hold with the
// force never below the last slipping-avoidance force, deferred pivoting, recovery; gripper
// faults -> Fault with no command sent until ack; a calibration gone non-finite never reaches
// the gripper; switch events fired from joint states and by time.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "rt_fixture.hpp"

namespace pivotplan {
namespace {

using test::Rig;
using test::RigOptions;

constexpr std::uint8_t kStreamForce = static_cast<std::uint8_t>(WsgCommand::StreamForce);

int count(const std::vector<std::uint8_t>& ids, WsgCommand c) {
  return static_cast<int>(std::count(ids.begin(), ids.end(), static_cast<std::uint8_t>(c)));
}

// Grasp, wait for Holding, then slipping avoidance for `sa_periods`.
void graspAndAvoidSlip(Rig& rig, int sa_periods = 150) {
  ASSERT_TRUE(rig.command(GraspCommand::Grasp, 10.0).ok);
  rig.periodsUntil(1000, [&] { return rig.loop->controller().mode() == GraspMode::Holding; });
  ASSERT_EQ(rig.loop->controller().mode(), GraspMode::Holding);
  ASSERT_TRUE(rig.command(GraspCommand::SlipAvoidance).ok);
  rig.periods(sa_periods);
  ASSERT_EQ(rig.loop->state(), RtState::Running);
  ASSERT_TRUE(rig.plant->holding());
}

TEST(RtLoop, NominalSequenceEqualsAnIndependentControllerOnTheLoggedWrenches) {
  Rig rig;
  rig.start();
  graspAndAvoidSlip(rig);
  ASSERT_TRUE(rig.command(GraspCommand::Pivot).ok);
  rig.periods(200);
  ASSERT_TRUE(rig.command(GraspCommand::SlipAvoidanceDynamic).ok);
  rig.periods(100);
  ASSERT_TRUE(rig.command(GraspCommand::Release).ok);
  rig.periodsUntil(2000, [&] { return rig.loop->controller().mode() == GraspMode::Open; });
  rig.periods(5);
  ASSERT_EQ(rig.loop->controller().mode(), GraspMode::Open);

  const std::vector<LogRecord> log = rig.records();
  ASSERT_EQ(log.size(), rig.loop->periods());
  SlipController ref(rig.params());
  int stepped = 0;
  double sa_force = 0, gp_force = 0, grasp_target = 0;
  for (const LogRecord& r : log) {
    ASSERT_EQ(r.state, static_cast<std::uint8_t>(RtState::Running)) << "period " << r.period;
    if (r.command != 255) ref.apply(static_cast<GraspCommand>(r.command), r.command_value);
    if (r.command == static_cast<std::uint8_t>(GraspCommand::Grasp)) grasp_target = r.command_value;
    if (r.dt <= 0) continue;
    Wrench w0, w1;
    for (int k = 0; k < 6; ++k) w0[k] = r.w[0][k], w1[k] = r.w[1][k];
    const ControlOutput o = ref.step(w0, w1, r.dt);
    // While grasping after the gripper's grasp motion: at least the grasp target.
    const bool grasping = o.mode == GraspMode::Grasping;
    ASSERT_EQ(grasping ? std::max(o.force, grasp_target) : o.force, r.force_cmd)
        << "period " << r.period;
    ASSERT_EQ(static_cast<std::uint8_t>(o.mode), r.mode) << "period " << r.period;
    ASSERT_EQ(o.fn_sa, r.fn_sa);
    if (o.mode == GraspMode::SlipAvoidance && !ref.dynamicEnabled()) sa_force = o.force;
    if (o.mode == GraspMode::Pivoting) gp_force = o.force;
    ++stepped;
  }
  EXPECT_EQ(stepped, static_cast<int>(log.size()));
  // The busy times: the controller step lies inside the period's work, and the next period
  // starts only after this one's work ended (same clock, us vs s).
  for (std::size_t i = 0; i < log.size(); ++i) {
    ASSERT_TRUE(std::isfinite(log[i].busy_us) && log[i].controller_us > 0.0) << "period " << i;
    ASSERT_GE(log[i].busy_us, log[i].controller_us) << "period " << i;
    if (i + 1 < log.size()) ASSERT_GE(log[i + 1].t, log[i].t + 1e-6 * log[i].busy_us - 1e-9);
  }
  // What the gripper received is what was logged, period by period.
  ASSERT_EQ(rig.recorder->forces.size(), log.size());
  for (std::size_t i = 0; i < log.size(); ++i)
    EXPECT_EQ(rig.recorder->forces[i], static_cast<float>(log[i].force_cmd));
  // The physics behind it: the hanging object's weight needs m g / mu; pivoting asks for less
  // than slipping avoidance (no torsion margin, no safety gain).
  EXPECT_GT(sa_force, 0.5 * 9.81 / 0.5);
  EXPECT_LT(gp_force, sa_force);
  EXPECT_GT(gp_force, 0.0);
  EXPECT_EQ(count(rig.recorder->ids, WsgCommand::Grasp), 1);
  EXPECT_EQ(count(rig.recorder->ids, WsgCommand::Release), 1);  // after the ramp reached 0
  EXPECT_FALSE(rig.plant->holding());
}

struct SensorFaultCase {
  const char* name;
  TactileFault fault;
  int replies;      // faulted replies (0: permanent)
  int max_periods;  // periods to safe hold at most
};

class RtSensorFault : public ::testing::TestWithParam<SensorFaultCase> {};

TEST_P(RtSensorFault, SafeHoldKeepsTheSlipAvoidanceForceDefersPivotingAndRecovers) {
  const SensorFaultCase c = GetParam();
  Rig rig;
  rig.start();
  graspAndAvoidSlip(rig);
  rig.temu[1]->injectFault(c.fault, c.replies > 0 ? c.replies : 1);
  const std::size_t sent_before = rig.recorder->forces.size();
  const int k = rig.periodsUntil(50, [&] { return rig.loop->state() == RtState::SafeHold; });
  EXPECT_LE(k, c.max_periods) << c.name;
  ASSERT_EQ(rig.loop->state(), RtState::SafeHold) << c.name;
  // A pivot command now is recorded, not followed.
  const RtReply piv = rig.command(GraspCommand::Pivot);
  EXPECT_TRUE(piv.ok);
  EXPECT_TRUE(piv.deferred);
  EXPECT_EQ(rig.loop->controller().mode(), GraspMode::SlipAvoidance);
  const double hold = rig.loop->status().hold_force;
  const std::uint64_t hold_period = rig.loop->periods();
  if (c.replies > 0) {
    rig.periodsUntil(200, [&] { return rig.loop->state() == RtState::Running; });
    EXPECT_EQ(rig.loop->state(), RtState::Running) << c.name;
    EXPECT_EQ(rig.loop->controller().mode(), GraspMode::Pivoting) << "the deferred command";
  } else {
    rig.periods(100);
    EXPECT_EQ(rig.loop->state(), RtState::SafeHold);
  }
  // The hold force: the last force sent, never below the slipping-avoidance force of the
  // last good sample; and every force sent in safe hold was it.
  const std::vector<LogRecord> log = rig.records();
  const auto held_at = [&](std::size_t i) {
    return log[i].state == static_cast<std::uint8_t>(RtState::SafeHold);
  };
  std::size_t h = hold_period - 1;  // the safe hold the status reported: back to its start
  ASSERT_TRUE(h < log.size() && held_at(h));
  while (h > 0 && held_at(h - 1)) --h;
  ASSERT_GT(h, 0u);
  EXPECT_EQ(log[h - 1].state, static_cast<std::uint8_t>(RtState::Running));
  EXPECT_EQ(hold, std::max(log[h - 1].force_cmd, log[h - 1].fn_sa));
  EXPECT_GE(hold, log[h - 1].fn_sa);
  int held = 0;
  for (std::size_t i = h; i < log.size() && held_at(i); ++i, ++held)
    EXPECT_EQ(log[i].force_cmd, hold);
  EXPECT_GT(held, 0);
  for (std::size_t i = sent_before; i < rig.recorder->forces.size(); ++i)
    EXPECT_TRUE(std::isfinite(rig.recorder->forces[i]));
  EXPECT_TRUE(rig.plant->holding()) << "the object is still held";
  const std::vector<RtEvent> ev = rig.events();
  const bool reported = std::any_of(ev.begin(), ev.end(), [](const RtEvent& e) {
    return e.state == RtState::SafeHold && e.index == 1;
  });
  EXPECT_TRUE(reported) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Faults, RtSensorFault,
                         ::testing::Values(SensorFaultCase{"silence", TactileFault::Silence, 20, 4},
                                           SensorFaultCase{"garbage", TactileFault::Garbage, 20, 4},
                                           SensorFaultCase{"truncate", TactileFault::Truncate, 20,
                                                           4},
                                           SensorFaultCase{"frozen", TactileFault::Freeze, 20, 4},
                                           SensorFaultCase{"unplugged", TactileFault::Close, 0, 4}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(RtLoop, ShortSilenceIsRiddenThroughOnTheLastSample) {
  Rig rig;
  rig.start();
  graspAndAvoidSlip(rig);
  rig.temu[0]->injectFault(TactileFault::Silence, 3);  // = sensor_silent_periods
  rig.periods(20);
  for (const LogRecord& r : rig.records())
    EXPECT_EQ(r.state, static_cast<std::uint8_t>(RtState::Running));
  EXPECT_TRUE(rig.events().empty());
}

TEST(RtLoop, NonFiniteCalibrationNeverReachesTheGripper) {
  Rig rig;
  rig.start();
  graspAndAvoidSlip(rig);
  const double last_sa = rig.loop->output().fn_sa;
  const std::string good = test::fitLinearCalibrationText(rig.pad);
  const std::string broken = test::overflowingCalibrationText();
  ASSERT_EQ(rig.cal[0].parse(broken.data(), broken.size()), IoStatus::Ok);
  rig.periods(1);
  EXPECT_EQ(rig.loop->state(), RtState::SafeHold);
  rig.periods(50);
  EXPECT_GE(rig.loop->status().hold_force, last_sa);
  ASSERT_EQ(rig.cal[0].parse(good.data(), good.size()), IoStatus::Ok);
  rig.periods(2);
  EXPECT_EQ(rig.loop->state(), RtState::Running);
  for (float f : rig.recorder->forces) {
    ASSERT_TRUE(std::isfinite(f));
    ASSERT_GE(f, 0.0f);
    ASSERT_LE(f, 80.0f);
  }
  const std::vector<RtEvent> ev = rig.events();
  const auto err = std::find_if(ev.begin(), ev.end(), [](const RtEvent& e) {
    return e.code == RtEventCode::SensorError && e.index == 0;
  });
  ASSERT_NE(err, ev.end());
  EXPECT_EQ(err->status, static_cast<std::uint16_t>(IoStatus::DeviceError));
  const auto back = std::find_if(
      err, ev.end(), [](const RtEvent& e) { return e.code == RtEventCode::SensorsBack; });
  EXPECT_NE(back, ev.end());
  EXPECT_TRUE(rig.plant->holding());
}

TEST(RtLoop, WrenchOutOfRangeHolds) {
  Rig rig;
  rig.start();
  graspAndAvoidSlip(rig);
  // The same fit with every output scaled by 1000: the wrenches exceed max_wrench (400).
  std::string scaled = test::fitLinearCalibrationText(rig.pad);
  const std::string from = "output_scale 1 1 1 1 1 1";
  scaled.replace(scaled.find(from), from.size(), "output_scale 1000 1000 1000 1000 1000 1000");
  ASSERT_EQ(rig.cal[1].parse(scaled.data(), scaled.size()), IoStatus::Ok);
  rig.periods(1);
  EXPECT_EQ(rig.loop->state(), RtState::SafeHold);
  const std::vector<RtEvent> ev = rig.events();
  ASSERT_FALSE(ev.empty());
  EXPECT_EQ(ev[0].code, RtEventCode::SensorOutOfRange);
  EXPECT_GT(ev[0].value, 400.0);
}

// --- the gripper ---------------------------------------------------------------------------
void expectNoCommandsUntilAck(Rig& rig) {
  ASSERT_EQ(rig.loop->state(), RtState::Fault);
  const std::size_t sent = rig.recorder->ids.size();
  const std::uint64_t served = rig.emulator->commandsServed();
  rig.periods(50);
  EXPECT_FALSE(rig.command(GraspCommand::Pivot).ok);
  EXPECT_EQ(rig.command(GraspCommand::Hold, 12.0).error, RtError::InFault);
  EXPECT_EQ(rig.recorder->ids.size(), sent) << "no gripper command in Fault";
  EXPECT_EQ(rig.emulator->commandsServed(), served);
  RtRequest ack;
  ack.kind = RtRequestKind::Ack;
  const RtReply r = rig.request(ack);
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(rig.recorder->ids[sent], static_cast<std::uint8_t>(WsgCommand::AckFault));
  EXPECT_EQ(rig.loop->state(), RtState::Running);
  rig.periods(5);
  EXPECT_EQ(rig.loop->state(), RtState::Running);
  EXPECT_EQ(rig.recorder->ids.back(), kStreamForce) << "streaming again";
}

// Holds the object, then injects `fault` into the gripper before every period until the loop
// faults (at most 500 periods). Checks the fault is GripperSilent after the 120 ms deadline and
// that nothing is sent until ack; returns the periods it took and the client's counters before
// and after.
struct SilentRun {
  int periods = 0;
  GripperClientStats before, after;
};
SilentRun runUntilSilentFault(const GripperFaults& fault) {
  RigOptions o;
  o.gripper_reply_timeout_us = 50000;
  o.gripper_deadline_ms = 120.0;
  Rig rig(o);
  rig.start();
  graspAndAvoidSlip(rig);
  SilentRun r;
  r.before = rig.gripper->stats();
  for (; r.periods < 500 && rig.loop->state() != RtState::Fault; ++r.periods) {
    rig.emulator->inject(fault);
    rig.periods(1);
  }
  r.after = rig.gripper->stats();
  EXPECT_EQ(rig.loop->state(), RtState::Fault);
  const RtStatus s = rig.loop->status();
  EXPECT_TRUE(s.has_fault);
  EXPECT_EQ(s.last_fault.code, RtEventCode::GripperSilent) << describeEvent(s.last_fault);
  EXPECT_GT(s.last_fault.value, 120.0);
  EXPECT_NE(describeEvent(s.last_fault).find("fault: gripper silent for "), std::string::npos);
  expectNoCommandsUntilAck(rig);
  return r;
}

TEST(RtLoop, GripperSilenceFaultsAfterTheDeadline) {
  GripperFaults f;
  f.silent = true;
  EXPECT_GE(runUntilSilentFault(f).periods, 2) << "one silent period is not a fault";
}

TEST(RtLoop, AGripperReplayingOneOldReplyIsSilent) {
  // Each streaming request is answered with the last streaming reply again (an old sequence
  // number): the client skips them as stale, and since none is newer than the last request
  // answered, none is an answer. The deadline runs out as if the gripper were silent.
  GripperFaults f;
  f.replay = true;
  const SilentRun r = runUntilSilentFault(f);
  EXPECT_GE(r.periods, 2) << "one unanswered period is not a fault";
  EXPECT_GE(r.after.stale_replies - r.before.stale_replies, static_cast<std::uint64_t>(r.periods));
  EXPECT_EQ(r.after.late_replies, r.before.late_replies);
}

TEST(RtLoop, AGripperSlowerThanThePeriodsWaitIsNotSilent) {
  // The loop paced at 200 Hz waits 1 ms per period for the gripper; every reply comes 2 ms
  // after its request: each exchange times out and its reply arrives before the next one
  // (which skips it as late). Late replies are answers: no fault while they keep coming.
  RigOptions o;
  o.gripper_delay_us = 2000;
  o.gripper_reply_timeout_us = 1000;
  o.gripper_deadline_ms = 100.0;
  Rig rig(o);
  RtLoopOptions lo;
  lo.rate = 200.0;
  rig.start(lo, true);
  std::atomic<bool> stop{false};
  std::thread t([&] { rig.loop->run(stop); });
  std::vector<RtEvent> ev;  // this thread is the consumer of the log and the event rings
  std::size_t at_change = 0;
  for (int k = 0; k < 6000 && at_change == 0; ++k) {  // generous: periods, not time
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (rig.records().size() >= 300) at_change = rig.records().size();
  }
  ASSERT_GT(at_change, 0u);
  rig.delayed->delay_us = 300000;  // now later than the deadline
  for (int k = 0; k < 6000; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    for (const RtEvent& e : rig.events()) ev.push_back(e);
    if (!ev.empty() && ev.back().code == RtEventCode::GripperSilent) break;
  }
  stop = true;
  t.join();
  ASSERT_FALSE(ev.empty());
  EXPECT_EQ(ev.back().code, RtEventCode::GripperSilent) << describeEvent(ev.back());
  for (const RtEvent& e : ev)
    if (e.state == RtState::Fault)
      EXPECT_GE(e.period, at_change) << "no fault while the late replies came";
  EXPECT_GT(rig.gripper->stats().stale_replies, 100u);
  EXPECT_GT(rig.gripper->stats().timeouts, 100u);
}

TEST(RtLoop, GripperErrorStatusFaults) {
  Rig rig;
  rig.start();
  graspAndAvoidSlip(rig);
  GripperFaults f;
  f.error_status = static_cast<std::uint16_t>(WsgStatus::Overrun);
  rig.emulator->inject(f);
  rig.periods(1);
  ASSERT_EQ(rig.loop->state(), RtState::Fault);
  const RtStatus s = rig.loop->status();
  ASSERT_TRUE(s.has_fault);
  EXPECT_EQ(describeEvent(s.last_fault), "fault: gripper error status: overrun");
  expectNoCommandsUntilAck(rig);
  EXPECT_TRUE(rig.plant->holding());
}

TEST(RtLoop, PartLostFaultsOnceAndAckLeavesIt) {
  Rig rig;
  rig.start();
  graspAndAvoidSlip(rig);
  GripperFaults f;
  f.part_lost = true;
  rig.emulator->inject(f);
  rig.periods(1);
  ASSERT_EQ(rig.loop->state(), RtState::Fault);
  EXPECT_EQ(rig.loop->status().last_fault.code, RtEventCode::GripperPartLost);
  EXPECT_FALSE(rig.plant->holding());
  expectNoCommandsUntilAck(rig);
  ASSERT_TRUE(rig.command(GraspCommand::Open).ok);
  EXPECT_EQ(rig.loop->controller().mode(), GraspMode::Open);
}

// --- requests ------------------------------------------------------------------------------
TEST(RtLoop, RefusedRequestsChangeNothing) {
  Rig rig;
  rig.start();
  rig.periods(3);
  RtReply r = rig.command(GraspCommand::Pivot);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, RtError::NotAccepted);
  EXPECT_EQ(rig.loop->controller().mode(), GraspMode::Open);
  r = rig.command(GraspCommand::Grasp, 500.0);
  EXPECT_EQ(r.error, RtError::ForceOutOfRange);
  EXPECT_EQ(rig.loop->controller().mode(), GraspMode::Open);
  EXPECT_EQ(count(rig.recorder->ids, WsgCommand::Grasp), 0);
  RtRequest fire;
  fire.kind = RtRequestKind::Fire;
  fire.fire = FireMode::Joints;
  EXPECT_EQ(rig.request(fire).error, RtError::NoEvents);
  graspAndAvoidSlip(rig, 10);
  RtRequest obj;
  obj.kind = RtRequestKind::SetObject;
  ObjectModel o;
  o.width = 0.05;
  obj.grasp = new RtGrasp(rig.params(), o);
  r = rig.request(obj);
  EXPECT_EQ(r.error, RtError::NotOpen);
  EXPECT_EQ(r.grasp, obj.grasp) << "handed back for deletion";
  delete r.grasp;
  RtRequest rebias;
  rebias.kind = RtRequestKind::Rebias;
  EXPECT_EQ(rig.request(rebias).error, RtError::NotOpen);
  EXPECT_EQ(rig.loop->controller().mode(), GraspMode::SlipAvoidance);
}

TEST(RtLoop, AGraspWaitsForTheBiasARebiasTakes) {
  // rebias (fingers open) restarts both sensors' bias; a grasp before it is taken would fold
  // the grasp load into the bias, so the sensors would read about zero on a held object.
  Rig rig;
  rig.start();
  RtRequest rebias;
  rebias.kind = RtRequestKind::Rebias;
  ASSERT_TRUE(rig.request(rebias).ok);
  EXPECT_FALSE(rig.loop->status().sensors[0].biased);
  const RtReply early = rig.command(GraspCommand::Grasp, 10.0);
  EXPECT_FALSE(early.ok);
  EXPECT_EQ(early.error, RtError::Biasing);
  EXPECT_EQ(rig.loop->controller().mode(), GraspMode::Open);
  EXPECT_EQ(count(rig.recorder->ids, WsgCommand::Grasp), 0) << "no gripper motion";
  rig.periodsUntil(1000, [&] {
    const RtStatus s = rig.loop->status();
    return s.sensors[0].biased && s.sensors[1].biased;
  });
  ASSERT_TRUE(rig.loop->status().sensors[1].biased);
  graspAndAvoidSlip(rig);
  // The sensors see the grasp: the measured grasp force (sum over the pads) is the plant's.
  Wrench w0, w1;
  rig.plant->fingerWrench(0, &w0);
  rig.plant->fingerWrench(1, &w1);
  const double plant_fn = std::abs(w0[0]) + std::abs(w1[0]);
  EXPECT_NEAR(rig.loop->output().fn_measured, plant_fn, 0.15 * plant_fn);
}

TEST(RtLoop, SwitchEventsFireFromJointStatesAndAreDeferredInSafeHold) {
  Rig rig;
  rig.start();
  graspAndAvoidSlip(rig, 10);
  Eigen::MatrixXd planned(10, 2);
  for (int i = 0; i < 10; ++i) planned.row(i) << 0.1 * i, -0.05 * i;
  std::vector<GraspCommandEvent> events = {{0.2, GraspCommand::Pivot, 0.0, 3},
                                           {0.6, GraspCommand::SlipAvoidance, 0.0, 7}};
  RtRequest load;
  load.kind = RtRequestKind::LoadEvents;
  load.runtime = new SwitchRuntime(planned, events);
  RtReply r = rig.request(load);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.runtime, nullptr);
  EXPECT_EQ(r.status.events_loaded, 2u);
  RtRequest fire;
  fire.kind = RtRequestKind::Fire;
  fire.fire = FireMode::Joints;
  ASSERT_TRUE(rig.request(fire).ok);
  auto q = [&](int i) {
    RtRequest j;
    j.kind = RtRequestKind::JointState;
    j.t = 0.1 * i;
    j.n_joints = 2;
    j.q[0] = planned(i, 0);
    j.q[1] = planned(i, 1);
    return rig.request(j);
  };
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(q(i).fired);
  r = q(3);
  ASSERT_TRUE(r.fired);
  EXPECT_EQ(r.event.command, GraspCommand::Pivot);
  EXPECT_EQ(rig.loop->controller().mode(), GraspMode::Pivoting);
  // The sensors fail; the next event (slipping avoidance) comes in safe hold and waits.
  rig.temu[0]->injectFault(TactileFault::Silence, 10);
  rig.periods(4);
  ASSERT_EQ(rig.loop->state(), RtState::SafeHold);
  for (int i = 4; i < 7; ++i) q(i);
  r = q(7);
  ASSERT_TRUE(r.fired);
  EXPECT_EQ(rig.loop->controller().mode(), GraspMode::Pivoting) << "deferred";
  EXPECT_EQ(r.status.pending, static_cast<std::uint8_t>(GraspCommand::SlipAvoidance));
  rig.periodsUntil(100, [&] { return rig.loop->state() == RtState::Running; });
  EXPECT_EQ(rig.loop->controller().mode(), GraspMode::SlipAvoidance);
  RtRequest bad;
  bad.kind = RtRequestKind::JointState;
  bad.n_joints = 3;
  EXPECT_EQ(rig.request(bad).error, RtError::WrongJointCount);
  const std::vector<LogRecord> log = rig.records();
  const int fired = static_cast<int>(
      std::count_if(log.begin(), log.end(), [](const LogRecord& x) { return x.event != 255; }));
  EXPECT_EQ(fired, 2);
}

TEST(RtLoop, TimedEventsFireInOrderOnePerPeriod) {
  Rig rig;
  rig.start();
  graspAndAvoidSlip(rig, 10);
  Eigen::MatrixXd planned = Eigen::MatrixXd::Zero(4, 1);
  std::vector<GraspCommandEvent> events = {{0.0, GraspCommand::Pivot, 0.0, 0},
                                           {0.0, GraspCommand::SlipAvoidance, 0.0, 1}};
  RtRequest load;
  load.kind = RtRequestKind::LoadEvents;
  load.runtime = new SwitchRuntime(planned, events);
  ASSERT_TRUE(rig.request(load).ok);
  RtRequest fire;
  fire.kind = RtRequestKind::Fire;
  fire.fire = FireMode::Time;
  ASSERT_TRUE(rig.request(fire).ok);
  rig.periods(3);
  const std::vector<LogRecord> log = rig.records();
  std::vector<std::uint8_t> fired;
  for (const LogRecord& r : log)
    if (r.event != 255) fired.push_back(r.event);
  ASSERT_EQ(fired.size(), 2u);
  EXPECT_EQ(fired[0], static_cast<std::uint8_t>(GraspCommand::Pivot));
  EXPECT_EQ(fired[1], static_cast<std::uint8_t>(GraspCommand::SlipAvoidance));
  EXPECT_EQ(rig.loop->controller().mode(), GraspMode::SlipAvoidance);
}

TEST(RtLoop, SafeStopSendsTheLastForceThenAnnouncesTheDisconnect) {
  Rig rig;
  rig.start();
  graspAndAvoidSlip(rig, 20);
  const float last = rig.recorder->forces.back();
  rig.loop->safeStop();
  ASSERT_GE(rig.recorder->ids.size(), 2u);
  EXPECT_EQ(rig.recorder->ids.back(), static_cast<std::uint8_t>(WsgCommand::Disconnect));
  EXPECT_EQ(rig.recorder->ids[rig.recorder->ids.size() - 2], kStreamForce);
  EXPECT_EQ(rig.recorder->forces.back(), last);
  EXPECT_FALSE(rig.emulator->faulted());
  EXPECT_TRUE(rig.plant->holding());
}

}  // namespace
}  // namespace pivotplan
