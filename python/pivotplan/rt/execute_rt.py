"""A plan executed end to end through ``pivotplan-rt``, the real-time grasp executable, on the
device emulators: the path a robot takes, with the robot replaced by the plan's own motion.

    report = execute_plan_rt(plan)          # an execute.ExecutionReport, as simulate_plan's

What happens (all on this machine, nothing opened on the network):
  1. the emulators start (pivotplan.io.emulate.Emulation, lockstep): a GripperPlant plays the
     plan's tool motion (execute.held_motion: forward kinematics of the held part, after a
     still grasp of `settle` seconds) and the two tactile sensor emulators report its finger
     wrenches through the pad model;
  2. an rt config names them, the object and a calibration fitted on the emulated pad
     (quadratic least squares on a recording of the contacts the simulator makes,
     emulator_calibration), and ``pivotplan-rt`` starts on it;
  3. the plan's switch events are loaded (``events``) and fired from the joint states
     (``fire joints``); the driver streams the planned joint state of the plant's clock (plan
     time = t0 + plant time - settle) at `stream_rate`, sends the grasp, slipping avoidance
     after half the settle (as simulate_plan) and the release at the end of the held motion;
  4. the verdict comes from the plant's trace (what physically happened: held or dropped, the
     object's angles, the slip) with the pivoting windows opened by the events as the rt
     fired them (the plant's time when the reply to a joint state says one fired), through
     execute.execution_report, the same definitions as simulate_plan.

Lockstep makes the physics a function of the command sequence: every force the loop streams
advances the plant one sensor period, so the plant's clock is the loop's. What is not
deterministic is which period a request lands in (the driver polls the plant's clock, the loop
takes requests at the start of its periods): a period or two, i.e. a few milliseconds.
"""
from __future__ import annotations

import contextlib
import json
import os
import subprocess
import tempfile
import threading
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .client import Client, RtError

ENV_EXECUTABLE = "PIVOTPLAN_RT"
# An execution on the emulators waits for the devices rather than failing safe when this
# (shared, loaded) machine is slow to schedule them: with the plant in lockstep a late reply
# only stalls the plant's clock with the loop's, while the rt's defaults (0.4 / rate per reply,
# 20 ms of gripper silence) would turn a scheduling hiccup into a safe hold or a fault, which
# is the robot's behaviour and not the plan's verdict.
EMULATED_REPLY_TIMEOUT_MS = 50.0
EMULATED_DEADLINE_MS = 1000.0


# -- finding and configuring the executable ----------------------------------------------------
def find_executable(explicit: str | None = None) -> str:
    """The pivotplan-rt to run: `explicit` if given, else pivotplan.rt.find_executable's
    ($PIVOTPLAN_RT, PATH, the dev build). FileNotFoundError naming what is missing."""
    if explicit:
        if not (Path(explicit).is_file() and os.access(explicit, os.X_OK)):
            raise FileNotFoundError(f"pivotplan-rt: {explicit} is not an executable")
        return str(explicit)
    from . import find_executable as _find
    return _find()


_CALIBRATIONS: dict[tuple, object] = {}


def emulator_calibration(pad=None, samples: int = 4000, seed: int = 3, cop: float = 0.0):
    """A quadratic calibration of the emulated pad (``TactilePadModel`` with `pad`'s noise)
    fitted on an emulator recording of the contacts the grasp simulator makes; cached per
    process. cop: the recording's spread of the centre of pressure [m]. The simulator's
    contact patch sits at the pad centre (its finger wrenches have no my, mz), and so does the
    recording's by default: with the general recording's 1.5 mm spread
    (calibrate.make_emulator_recording) the pad's shear signal at low loads is confounded with
    the pressure centre, and the quadratic model underestimates the tangential force by ~25 %
    at 1 N per pad, more than the controller's 10 % safety gain (docs_rt_exec.md). The
    recording also holds unloaded samples (5 %): without them the fit extrapolates to a
    phantom normal force with the fingers open (0.3-2 N per pad), which the controller takes
    for contact, starting its grasp ramp from there."""
    from .. import _core, calibrate
    pad = pad if pad is not None else _core.TactilePadParams()
    key = (samples, seed, float(pad.noise), float(cop))
    if key not in _CALIBRATIONS:
        params = _core.TactilePadParams()
        params.noise = float(pad.noise)
        params.seed = seed
        model = _core.TactilePadModel(params)
        # the bias as the driver takes it: the mean of 100 unloaded samples after 10 skipped
        bias = model.sample_rows(np.zeros((110, 6)), True)[10:].mean(axis=0)
        W = np.vstack([calibrate.sample_wrenches(samples, np.random.default_rng(seed),
                                                 fn_range=(0.1, 15.0), cop=cop),
                       np.zeros((samples // 20, 6))])  # and unloaded: open fingers read 0
        _CALIBRATIONS[key] = calibrate.fit(model.sample_rows(W, True) - bias, W, "quadratic")
    return _CALIBRATIONS[key]


def write_emulator_config(path: Path, specs: dict, calibration: str, *, obj: str,
                          controller: str | None, socket_path: str, log_path: str,
                          rate: float = 500.0, fifo_priority: int = 0, mlockall: bool = False,
                          reply_timeout_ms: float | None = None,
                          deadline_ms: float | None = None) -> Path:
    """A pivotplan-rt config (pivotplan.rt.write_config) for the emulators' device specs
    (Emulation.specs), one calibration file for both fingers. reply_timeout_ms: the sensors'
    and the gripper's reply wait per period (None: the rt's default, 0.4 / rate); deadline_ms:
    the gripper's silence before a fault (None: the rt's default, 20 ms)."""
    import yaml

    from . import write_config
    extra = {"rate": float(rate),
             "realtime": {"fifo_priority": int(fifo_priority), "mlockall": bool(mlockall),
                          "cpu_dma_latency": False}}
    if controller:
        extra["controller"] = str(controller)
    gripper = {}
    if reply_timeout_ms is not None:
        gripper["reply_timeout_ms"] = float(reply_timeout_ms)
    if deadline_ms is not None:
        gripper["deadline_ms"] = float(deadline_ms)
    path = write_config(path, sensors=[specs["sensor0"], specs["sensor1"]],
                        gripper=specs["gripper"], calibrations=[calibration, calibration],
                        object=obj, socket=socket_path, log=log_path, gripper_options=gripper,
                        **extra)
    if reply_timeout_ms is not None:  # write_config has no per-sensor options
        cfg = yaml.safe_load(path.read_text())
        for sensor in cfg["sensors"]:
            sensor["reply_timeout_ms"] = float(reply_timeout_ms)
        path.write_text(yaml.safe_dump(cfg, sort_keys=False))
    return path


def _num(v: float) -> str:
    return repr(float(v))


# -- the process --------------------------------------------------------------------------------
class RtProcess:
    """pivotplan-rt running on a config. Its output is read by a thread (so that it never
    blocks on a full pipe) into ``output``; the constructor waits for the ready line (RtError
    with what it printed if it exits or stays silent); stop() is the SIGTERM safe stop."""

    def __init__(self, exe: str, config: Path, ready_timeout: float = 30.0):
        self.proc = subprocess.Popen([exe, str(config)], stdout=subprocess.PIPE,
                                     stderr=subprocess.STDOUT, text=True)
        self.output: list[str] = []
        self._ready = threading.Event()
        self.socket_path = ""
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()
        end = time.monotonic() + ready_timeout
        while not self._ready.wait(0.05):
            if self.proc.poll() is not None or time.monotonic() > end:
                self._reader.join(1.0)
                if self._ready.is_set():
                    break
                code = self.proc.poll()
                self.kill()
                why = f"exited with {code}" if code is not None else \
                    f"not ready within {ready_timeout:.0f} s"
                raise RtError(f"pivotplan-rt {why}: " + " | ".join(self.output[-5:]))

    def _read(self) -> None:
        for line in self.proc.stdout:
            line = line.rstrip()
            self.output.append(line)
            if line.startswith("pivotplan-rt: ready") and "socket=" in line:
                self.socket_path = line.split("socket=", 1)[1].strip()
                self._ready.set()

    def stop(self, timeout: float = 10.0) -> int:
        if self.proc.poll() is None:
            self.proc.terminate()  # SIGTERM: the safe stop
            try:
                self.proc.wait(timeout)
            except subprocess.TimeoutExpired:
                self.kill()
        self._close()
        return self.proc.returncode

    def kill(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()
        self._close()

    def _close(self) -> None:
        self._reader.join(2.0)
        if self.proc.stdout and not self._reader.is_alive():
            self.proc.stdout.close()


# -- the execution ------------------------------------------------------------------------------
@dataclass
class RtRun:
    """What the run produced besides the verdict: the events' fire times [s, plant clock],
    the last status, the rt log (numpy structured array or None) and the paths."""

    fired: list
    status: dict
    log: object
    workdir: str
    config: str


def _grasp_force(plan) -> float:
    from .. import _core
    return float(next(e for e in plan.commands if e.command == _core.GraspCommand.Grasp).value)


def _read_rt_log(path: Path):
    """The rt log as a numpy structured array (pivotplan.rt.read_log), None if there is none."""
    from . import read_log
    return read_log(str(path)) if path.exists() else None


def _wait(cond, what: str, timeout: float, proc: RtProcess, poll: float = 0.001) -> None:
    end = time.monotonic() + timeout
    while not cond():
        if proc.proc.poll() is not None:
            raise RtError(f"pivotplan-rt exited ({proc.proc.returncode}) while waiting for {what}")
        if time.monotonic() > end:
            raise RtError(f"pivotplan-rt: {what} did not happen within {timeout:.0f} s")
        time.sleep(poll)


class _Driver:
    """One run: stream joint states on the plant's clock, send the commands, note the fires."""

    def __init__(self, client, plant, proc: RtProcess):
        self.client, self.plant, self.proc = client, plant, proc
        self.fired: list[float] = []  # plant time [s] when each event's firing was replied
        self.status: dict = {}

    def poll_status(self) -> dict:
        self.status = self.client.status()
        return self.status

    def stream(self, t_plan: float, q: np.ndarray) -> None:
        """One joint state; the rt handles it in its next period and, if the switch fires an
        event, applies it in that period (before the controller's step)."""
        r = self.client.joint_state(t_plan, q)
        if r.get("fired"):
            self.fired.append(self.plant.time)

    def until(self, t_plant: float, timeout: float) -> None:
        _wait(lambda: self.plant.time >= t_plant - 1e-9 or not self.plant.holding,
              f"plant time {t_plant:.3f} s", timeout, self.proc)


def _switch_events(plan, dynamic: bool) -> list:
    """The plan's switch events, slipping avoidance made dynamic if asked (as simulate_plan)."""
    from .. import _core
    out = []
    for e in plan.switch_events:
        cmd = e.command
        if dynamic and cmd == _core.GraspCommand.SlipAvoidance:
            cmd = _core.GraspCommand.SlipAvoidanceDynamic
        out.append(_core.GraspCommandEvent(float(e.t), cmd, float(e.value), int(e.sample)))
    return out


def _approach_samples(tr, n: int, events: list, t0: float) -> list[int]:
    """The planned samples before the grasp (t < t0) that the switch may hear before the
    fingers hold: up to, not including, the first at which it would fire an event (found
    with a SwitchRuntime of the same plan; a standstill before an event makes the switch jump
    to it). simulate_plan applies such events when the motion starts; so does the rt when the
    streaming goes on at t0."""
    from .. import _core
    if not events:
        return list(np.flatnonzero(tr.t < t0 - 1e-9))
    sw = _core.SwitchRuntime(np.ascontiguousarray(tr.q[:, :n]), list(events))
    out = []
    for k in np.flatnonzero(tr.t < t0 - 1e-9):
        if sw.update(float(tr.t[k]), np.ascontiguousarray(tr.q[k, :n])).fired:
            break
        out.append(int(k))
    return out


def _drive(plan, robot, d: _Driver, events: list, *, t0: float, settle: float,
           duration: float, force: float, dynamic: bool, stream_rate: float,
           stall: float = 10.0) -> float:
    """The run's requests; returns the plant time at which slipping avoidance was sent."""
    from ..execute import _hermite
    tr = plan.trajectory
    n = robot.robot_dof
    d.client.load_events(tr.q[:, :n], events)
    d.client.fire("joints")
    # The approach, before the grasp: the switch follows the plan from its start (its search
    # window moves a few samples per update). It stops short of the first event's sample, so
    # that no event fires before the fingers hold (simulate_plan applies those at `settle`).
    for k in _approach_samples(tr, n, events, t0):
        d.stream(float(tr.t[k]), tr.q[k, :n])
    d.client.grasp(force)
    _wait(lambda: d.plant.holding, "the grasp (the gripper holding the object)", stall, d.proc)
    d.until(0.5 * settle, stall)
    d.client.slip_avoidance(dynamic)
    t_sa = d.plant.time
    # The held motion on the plant's clock: plan time t0 + (plant time - settle).
    ticks = settle + np.arange(0.0, duration - settle + 1e-9, 1.0 / stream_rate)
    for tk, q in zip(ticks, _hermite(tr.t, tr.q, t0 + ticks - settle)[:, :n]):
        d.until(tk, stall)
        d.stream(t0 + tk - settle, q)
    d.until(duration, stall)
    if d.poll_status().get("state") != "fault":  # e.g. "part lost" after a drop: no release
        d.client.release()
        d.poll_status()
    return t_sa


def _plant_log(trace: dict, plant, fired: list, events: list, t_sa: float, duration: float,
               dynamic: bool):
    """The plant's trace as execute_report's log (up to `duration` on the plant's clock) and the
    mode commands [(plant time [s], name)] in the order they took effect."""
    from .. import _core
    sel = np.asarray(trace["t"]) <= duration + 1e-9
    log = {k: np.asarray(v)[sel] for k, v in trace.items()}
    log["fn"] = log.pop("force")
    log["force_cmd"] = log.pop("reference")
    drop = float(plant.drop_time)
    log["dropped"] = bool(plant.lost and 0.0 <= drop <= duration + 1e-9)
    log["drop_time"] = drop if log["dropped"] else -1.0
    sa = "slip_avoidance_dynamic" if dynamic else "slip_avoidance"
    mode_t = [(t_sa, sa)] + [(tf, "pivot" if e.command == _core.GraspCommand.Pivot else sa)
                             for tf, e in zip(fired, events)]
    mode = np.full(len(log["t"]), int(_core.GraspMode.Grasping))
    for te, cmd in mode_t:
        mode[log["t"] >= te] = int(_core.GraspMode.Pivoting if cmd == "pivot"
                                   else _core.GraspMode.SlipAvoidance)
    log["mode"] = mode
    return log, mode_t


def execute_plan_rt(plan, robot=None, config=None, *, rate: float = 200.0, settle: float = 1.0,
                    seed: int = 1, dynamic: bool = False, loop_rate: float = 500.0,
                    stream_rate: float = 200.0, executable: str | None = None,
                    workdir: str | None = None, fifo_priority: int = 0):
    """Execute the held part of `plan` (a PickAndPlacePlan or a planner.LoadedPlan) through
    pivotplan-rt on the emulators; returns (ExecutionReport, RtRun). robot, config, rate,
    settle, seed, dynamic: as simulate_plan; loop_rate: the rt loop [Hz] (the plant advances
    one sensor period per loop period: keep it at the sensor rate, 500 Hz, for real time);
    stream_rate: joint states per second of plant time; executable: pivotplan-rt
    (find_executable's search if None); workdir: where the config, calibration, socket and
    log go (a temporary directory, removed afterwards, if None); fifo_priority: the loop's
    SCHED_FIFO priority (0: SCHED_OTHER)."""
    from .. import RobotModel
    from ..execute import execution_report, held_motion
    from ..grasping import GripperConfig

    if not plan.success:
        raise ValueError("execute_plan_rt: the plan failed, there is nothing to execute")
    robot = robot or RobotModel.default()
    config = config or GripperConfig.default()
    n = robot.robot_dof
    heard = list(plan.trajectory.joint_names[:n])
    if heard != list(robot.joint_names)[:n]:
        raise ValueError(f"execute_plan_rt: the plan's joints {heard} are not the robot's "
                         f"{list(robot.joint_names)[:n]} ({robot.source})")
    exe = find_executable(executable)
    times, motion, t0, pivot0 = held_motion(plan, robot, rate, settle)
    duration = float(times[-1])
    events = _switch_events(plan, dynamic)
    with tempfile.TemporaryDirectory(prefix="pivotplan-rt-") as tmp:
        work = Path(workdir) if workdir is not None else Path(tmp)
        work.mkdir(parents=True, exist_ok=True)
        plant, d, t_sa, rt_log, cfg = _run(plan, robot, config, exe, work, motion, events,
                                            t0=t0, pivot0=pivot0, settle=settle,
                                            duration=duration, seed=seed, dynamic=dynamic,
                                            loop_rate=loop_rate, stream_rate=stream_rate,
                                            fifo_priority=fifo_priority)
    log, mode_t = _plant_log(plant.trace(), plant, d.fired, events, t_sa, duration, dynamic)
    log["rt_log"] = rt_log
    report = execution_report(log, plan, robot, t0, settle, mode_t, duration)
    return report, RtRun(fired=list(d.fired), status=d.status, log=rt_log, workdir=str(work),
                         config=str(cfg))


@dataclass
class RtSession:
    """A running pivotplan-rt on the emulators (rt_session): its process, a connected client,
    the config it runs and the log it writes."""
    proc: RtProcess | None
    client: Client | None
    config: Path
    log_path: Path

    def finish(self) -> int:
        """Ends the rt cleanly: a shutdown request, the client closed, the process waited for;
        returns its exit code (0: a clean stop)."""
        self.client.shutdown()
        self.client.close()
        self.client = None
        code = self.proc.stop()
        self.proc = None
        return code


@contextlib.contextmanager
def rt_session(exe: str, emu, work: Path, *, obj: str, controller: str | None = None,
               calibration_note: str = "", **config):
    """pivotplan-rt on the emulation `emu` (pivotplan.io.emulate.Emulation, owned from here
    on): writes the emulator calibration (emulator_calibration) and an rt config
    (write_emulator_config; `config`: its keyword options) into `work`, starts the rt and a
    Client on its socket, and yields an RtSession. On leaving, whatever happened inside: the
    client is closed, the rt stopped (SIGTERM, the safe stop) unless session.finish() ended it,
    and the emulators stopped."""
    from .. import calibrate
    session = None
    try:
        cal = work / "calibration.txt"
        calibrate.write_calibration(cal, emulator_calibration(), calibration_note)
        cfg = write_emulator_config(work / "rt.yaml", emu.specs, str(cal), obj=obj,
                                    controller=controller, socket_path=str(work / "rt.sock"),
                                    log_path=str(work / "rt.log"), **config)
        session = RtSession(None, None, cfg, work / "rt.log")
        session.proc = RtProcess(exe, cfg)
        session.client = Client(session.proc.socket_path)
        yield session
    finally:
        if session is not None and session.client is not None:
            session.client.close()
        if session is not None and session.proc is not None:
            session.proc.stop()
        emu.stop()


def _run(plan, robot, config, exe: str, work: Path, motion, events: list, *, t0, pivot0,
         settle, duration, seed, dynamic, loop_rate, stream_rate, fifo_priority):
    """Emulators up, pivotplan-rt up, the run driven, everything stopped again."""
    from ..io.emulate import Emulation
    force = _grasp_force(plan)
    params, obj, gripper, sensor = config.sim_parts(plan.object_info, seed=seed)
    emu = Emulation(lockstep=True, motion=motion, params=params, obj=obj, gripper=gripper,
                    sensor=sensor, force_limit_n=force)
    plant = emu.plant
    try:
        plant.set_grasp_angle(pivot0)
        plant.record(int((duration + 2.0) / plant.period) + 100)
    except BaseException:  # rt_session owns the emulators only once it is entered
        emu.stop()
        raise
    source = Path(getattr(config, "source", "") or "")
    with rt_session(exe, emu, work, obj=plan.object,
                    controller=str(source) if source.is_file() else None,
                    calibration_note="pivotplan execute --emulate", rate=loop_rate,
                    fifo_priority=fifo_priority, reply_timeout_ms=EMULATED_REPLY_TIMEOUT_MS,
                    deadline_ms=EMULATED_DEADLINE_MS) as session:
        d = _Driver(session.client, plant, session.proc)
        t_sa = _drive(plan, robot, d, events, t0=t0, settle=settle, duration=duration,
                      force=force, dynamic=dynamic, stream_rate=stream_rate)
        output = session.proc.output
        code = session.finish()
        if code != 0:
            raise RtError(f"pivotplan-rt exited with {code}: " + " | ".join(output[-5:]))
        rt_log = _read_rt_log(session.log_path)
    return plant, d, t_sa, rt_log, session.config


# -- pivotplan execute ----------------------------------------------------------------------------
HELP = ("execute a trajectories file's plans: in the grasp simulator, or (--emulate) through "
        "pivotplan-rt on the device emulators")


def add_arguments(p) -> None:
    p.add_argument("plan", help="trajectories JSON written by `pivotplan demo` "
                                "(results/demo/trajectories.json) or write_trajectories")
    p.add_argument("--emulate", action="store_true",
                   help="through pivotplan-rt on the gripper and tactile sensor emulators "
                        "(default: the offline grasp simulator, simulate_plan)")
    p.add_argument("--object", default=None, help="only the plans of this object")
    p.add_argument("--robot", default=None,
                   help="URDF laid out like the bundled robot (default: the file's 'robot' "
                        "field, else the bundled robot)")
    p.add_argument("--rt", default=None, help=f"the pivotplan-rt executable (default: "
                                              f"${ENV_EXECUTABLE}, PATH, the dev build)")
    from .._args import integer, number
    p.add_argument("--rate", type=number(0.0, lo_open=True), default=500.0,
                   help="the rt loop rate [Hz]")
    p.add_argument("--fifo", type=integer(0, 99), default=0,
                   help="SCHED_FIFO priority of the rt loop (0: SCHED_OTHER)")
    p.add_argument("--dynamic", action="store_true",
                   help="slipping avoidance with the dynamic (slip observer) part")
    p.add_argument("--workdir", default=None,
                   help="keep the rt config, calibration and log here (default: a temporary "
                        "directory)")
    p.add_argument("--out", default=None, help="write the verdicts as JSON to this file")


def verdict_line(rep) -> str:
    held = f"DROPPED at {rep.drop_time:.2f} s" if rep.dropped else "held"
    return (f"{held}; max deviation from vertical while pivoting {rep.max_vertical_error:.3f} "
            f"rad, from the plan while holding {rep.max_relative_error:.3f} rad, max slip "
            f"{rep.max_slip * 1e3:.1f} mm")


def rt_line(run: RtRun) -> str:
    st = run.status or {}
    lat = st.get("lateness_us", {})
    ev = st.get("events", {})
    return (f"pivotplan-rt: {st.get('periods', '?')} periods, {st.get('missed', '?')} missed, "
            f"lateness p50/p99/max {lat.get('p50', '?')}/{lat.get('p99', '?')}/"
            f"{lat.get('max', '?')} us, events fired {ev.get('fired', '?')}/"
            f"{ev.get('loaded', '?')}")


def run(args) -> int:
    from ..execute import simulate_plan
    from ..planner import read_trajectories
    from ..views.command import load_robot

    plans = read_trajectories(args.plan)
    if args.object is not None:
        plans = [p for p in plans if p.object == args.object]
        if not plans:
            raise ValueError(f"{args.plan}: no plan of object {args.object!r}")
    if not args.rate > 0:
        raise ValueError(f"--rate must be > 0, got {args.rate}")
    robot = load_robot(args.robot or next((p.robot for p in plans if p.robot), None))
    out, n_drop = {}, 0
    for i, plan in enumerate(plans):
        name = f"{plan.object}" if plan.object not in out else f"{plan.object}#{i}"
        if not plan.success:
            print(f"{name}: not executed (the plan failed: {plan.status})")
            continue
        if args.emulate:
            work = None if args.workdir is None else str(Path(args.workdir) / name)
            rep, rt = execute_plan_rt(plan, robot, dynamic=args.dynamic, loop_rate=args.rate,
                                      executable=args.rt, workdir=work, fifo_priority=args.fifo)
            print(f"{name}: through pivotplan-rt: {verdict_line(rep)}")
            print(f"  {rt_line(rt)}")
            out[name] = {**rep.summary(), "rt_status": rt.status, "fired_s": rt.fired}
        else:
            rep = simulate_plan(plan, robot, dynamic=args.dynamic)
            print(f"{name}: in the grasp simulator: {verdict_line(rep)}")
            out[name] = rep.summary()
        n_drop += rep.dropped
    if args.out:
        Path(args.out).write_text(json.dumps(out, indent=1, default=float))
    print(f"{len(out) - n_drop}/{len(out)} held")
    return 1 if n_drop else 0
