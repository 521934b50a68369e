"""pivotplan-rt, the executable, against the Python emulators (pivotplan.io.emulate.Emulation:
the gripper emulator on TCP and both tactile sensor emulators on ptys, one grasp simulation),
driven through pivotplan.rt.Client: config checks, the controller mapping against the Python
loader, the grasp sequence with the log read back against the statuses, faults injected into
the emulators, the socket's manners, switch events, the safe stop. No wall-clock bounds:
waits are generous deadlines only."""
from __future__ import annotations

import json
import os
import select
import signal
import socket
import stat
import subprocess
import threading
import time

import numpy as np
import pytest

from pivotplan import _core, calibrate, rt
from pivotplan.grasping import GripperConfig
from pivotplan.io.emulate import Emulation
from pivotplan.knowledge import KnowledgeBase

DEADLINE = 30.0  # [s] generous: the machine is shared
SILENT = 10  # faults.sensor_silent_periods: a loaded shared machine delays the emulators' threads
# Generous per-period waits too (the loop then misses periods rather than calling a late
# reply silence); the fault tests inject faults far longer than these.
TOLERANT = {"faults": {"sensor_silent_periods": SILENT},
            "gripper_options": {"deadline_ms": 500, "reply_timeout_ms": 10}}


@pytest.fixture(scope="session")
def exe():
    return rt.find_executable()


@pytest.fixture(scope="session")
def calibration(tmp_path_factory):
    """A quadratic fit of the emulated pad (with unloaded rows, so zero load reads zero)."""
    V, W = calibrate.make_emulator_recording(1500, seed=3)
    V = np.vstack([V, np.zeros((150, 25))])
    W = np.vstack([W, np.zeros((150, 6))])
    path = tmp_path_factory.mktemp("cal") / "cal.txt"
    calibrate.write_calibration(path, calibrate.fit(V, W, "quadratic"))
    return path


class _Pump:
    """Copies the simulated finger wrenches into the sensor emulators (Emulation.update)."""

    def __init__(self, emu):
        self.emu, self.run = emu, True
        self.thread = threading.Thread(target=self._loop, daemon=True)
        self.thread.start()

    def _loop(self):
        while self.run:
            self.emu.update()
            time.sleep(0.0005)

    def stop(self):
        self.run = False
        self.thread.join()


@pytest.fixture
def emulation():
    emu = Emulation()
    pump = _Pump(emu)
    yield emu
    pump.stop()
    emu.stop()


def _config(tmp_path, emu, cal, fmt="binary"):
    s = emu.specs
    path = rt.write_config(tmp_path / "rt.yaml", sensors=[s["sensor0"], s["sensor1"]],
                           gripper=s["gripper"], calibrations=[cal, cal], object="E",
                           socket=tmp_path / "rt.sock", log=tmp_path / f"rt.{fmt}",
                           log_format=fmt, **TOLERANT)
    text = path.read_text().replace(f"calibration: {cal}\n",
                                    f"calibration: {cal}\n  reply_timeout_ms: 5\n")
    path.write_text(text)
    return path


class Running:
    """A started pivotplan-rt: proc, client, the log path; stderr collected."""

    def __init__(self, exe, config, log):
        self.log = log
        self.stopped = None
        self.proc = subprocess.Popen([exe, str(config)], stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, text=True)
        ready, _, _ = select.select([self.proc.stdout], [], [], DEADLINE)
        line = self.proc.stdout.readline() if ready else ""
        if not line.startswith("pivotplan-rt: ready socket="):
            self.proc.kill()
            raise AssertionError(f"not ready: {line!r} {self.proc.stderr.read()}")
        self.socket = line.strip().split("socket=", 1)[1]
        self.client = rt.Client(self.socket)

    def wait_status(self, pred, what):
        end = time.monotonic() + DEADLINE
        while time.monotonic() < end:
            s = self.client.status()
            if pred(s):
                return s
            time.sleep(0.01)
        raise AssertionError(f"not reached: {what}; last status {s}")

    def stop(self) -> tuple[int, str]:
        if self.stopped is not None:
            return self.stopped
        if self.proc.poll() is None:
            try:
                self.client.shutdown()
            except (OSError, rt.RtError):
                self.proc.send_signal(signal.SIGTERM)
        try:
            self.proc.wait(timeout=DEADLINE)
        finally:
            if self.proc.poll() is None:
                self.proc.kill()
        self.client.close()
        err = self.proc.stderr.read()
        self.proc.stdout.close()
        self.proc.stderr.close()
        self.stopped = (self.proc.returncode, err)
        return self.stopped


@pytest.fixture
def running(exe, tmp_path, emulation, calibration):
    r = Running(exe, _config(tmp_path, emulation, calibration), tmp_path / "rt.binary")
    yield r
    r.stop()


def _hold_then_avoid_slip(r: Running):
    r.client.grasp(10.0)
    r.wait_status(lambda s: s["mode"] == "holding", "holding")
    r.client.slip_avoidance()
    time.sleep(0.3)


# --- the config ----------------------------------------------------------------------------
def test_check_names_the_bad_field(exe, tmp_path, emulation, calibration):
    good = _config(tmp_path, emulation, calibration)
    ok = subprocess.run([exe, str(good), "--check"], capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    assert ok.stdout.strip() == f"pivotplan-rt: {good}: ok"
    cases = [(str(calibration), "nope.txt", "sensors[1].calibration: file not found: nope.txt"),
             ("object: E", "object: Q", "object: unknown object 'Q'"),
             ("version: 1", "version: 1\nspeed: 3", "speed: unknown field")]
    for old, new, want in cases:
        text = good.read_text()
        i = text.rfind(old) if old == str(calibration) else text.find(old)
        assert i >= 0
        bad = tmp_path / "bad.yaml"
        bad.write_text(text[:i] + new + text[i + len(old):])
        p = subprocess.run([exe, str(bad), "--check"], capture_output=True, text=True)
        assert p.returncode == 2
        lines = p.stderr.strip().splitlines()
        assert len(lines) == 1
        assert lines[0].startswith(f"pivotplan-rt: {bad}: {want}"), lines[0]


@pytest.mark.parametrize("name", KnowledgeBase.default().names())
def test_controller_params_equal_the_python_loader(exe, tmp_path, emulation, calibration, name):
    cfg = _config(tmp_path, emulation, calibration)
    cfg.write_text(cfg.read_text().replace("object: E", f"object: {name}"))
    out = subprocess.run([exe, str(cfg), "--print-config"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    got = json.loads(out.stdout)["controller"]
    want = GripperConfig.default().controller_params(KnowledgeBase.default()[name])
    for k in ("mu", "safety_gain", "pivot_gain", "min_force", "max_force", "ramp_rate",
              "contact_force", "kp", "ki", "leak_time", "dynamic_max", "omega_deadband"):
        assert got[k] == getattr(want, k), k
    for i in (0, 1):
        for k in ("delta", "gamma", "k"):
            assert got["pads"][i][k] == getattr(want.pads[i], k)
    assert got["observer"]["inertia"] == pytest.approx(want.observer.inertia, rel=1e-15)
    np.testing.assert_allclose(got["observer"]["cog"], want.observer.cog, rtol=1e-15)
    assert got["grasp_force"] == GripperConfig.default().controller["grasp_force"]


# --- running -------------------------------------------------------------------------------
def test_grasp_sequence_and_the_log_agrees_with_the_statuses(running):
    c = running.client
    s0 = c.status()
    assert (s0["state"], s0["mode"], s0["force"]) == ("running", "open", 0)
    assert abs(s0["fn_measured"]) < 0.5  # biased, nothing touching
    _hold_then_avoid_slip(running)
    seen = []
    for _ in range(20):
        s = c.status()
        seen.append(s)
        assert s["state"] == "running" and s["mode"] == "slip_avoidance", s
        time.sleep(0.01)
    # The object (E: 0.51 kg, mu 0.5) hangs in the emulator: at least m g / mu.
    assert s["force"] > 0.51 * 9.81 / 0.5
    assert s["gripper"]["grasp_state"] == "holding"
    assert c.pivot()["mode"] == "pivoting"
    time.sleep(0.3)
    assert c.slip_avoidance(dynamic=True)["mode"] == "slip_avoidance"
    time.sleep(0.2)
    c.release()
    running.wait_status(lambda s: s["mode"] == "open", "open after release")
    code, err = running.stop()
    assert code == 0
    assert "stopped" in err
    log = rt.read_log(running.log)
    assert len(log) > 0 and np.all(np.diff(log["period"].astype(np.int64)) == 1)
    assert np.all(log["state"] == 0)
    # status k was answered in period p = periods: the force it reports was sent in p - 1.
    by_period = {int(p): i for i, p in enumerate(log["period"])}
    for s in seen:
        r = log[by_period[s["periods"] - 1]]
        assert r["force_cmd"] == pytest.approx(s["force"], rel=1e-8)
        assert rt.MODES[r["mode"]] == s["mode"]
    modes = [rt.MODES[m] for m in log["mode"][np.r_[True, np.diff(log["mode"]) != 0]]]
    assert modes == ["open", "grasping", "holding", "slip_avoidance", "pivoting",
                     "slip_avoidance", "releasing", "open"]
    sa = log[log["mode"] == rt.MODES.index("slip_avoidance")]
    assert np.all(sa["force_cmd"] == sa["fn_sa"])  # slipping avoidance sends fn_SA itself


def test_rebias_waits_for_the_bias_and_a_grasp_before_it_is_refused(running):
    c = running.client
    c.rebias(wait=None)
    s = c.status()
    assert [x["biased"] for x in s["sensors"]] == [False, False]
    # A grasp now would close on the pads while the bias is averaged: refused, nothing moves.
    with pytest.raises(rt.RtError, match="still taking their bias"):
        c.grasp()
    assert c.status()["mode"] == "open"
    # rebias(wait) returns once both are biased; then the grasp goes through and the sensors
    # see it: the measured grasp force is the commanded one within the calibration's error (a
    # bias taken under load would read about zero instead).
    s = c.rebias(wait=DEADLINE)
    assert [x["biased"] for x in s["sensors"]] == [True, True]
    assert abs(s["fn_measured"]) < 0.5
    _hold_then_avoid_slip(running)
    s = c.status()
    assert s["force"] > 0.51 * 9.81 / 0.5  # E hangs: at least m g / mu
    assert s["fn_measured"] == pytest.approx(s["force"], rel=0.2)


def test_gripper_error_faults_until_ack(running, emulation):
    _hold_then_avoid_slip(running)
    f = _core.GripperFaults()
    f.error_status = int(_core.WsgStatus.Overrun)
    emulation.gripper.emulator.inject(f)
    s = running.wait_status(lambda s: s["state"] == "fault", "fault")
    assert s["fault"] == "fault: gripper error status: overrun"
    assert s["gripper"]["faulted"]
    served = emulation.gripper.emulator.commands_served
    time.sleep(0.2)
    assert emulation.gripper.emulator.commands_served == served  # nothing sent in Fault
    with pytest.raises(rt.RtError, match="send ack first"):
        running.client.pivot()
    assert running.client.ack()["state"] == "running"
    running.wait_status(lambda s: s["gripper"]["status"] == "ok" and s["state"] == "running",
                        "streaming again")
    code, err = running.stop()
    assert "pivotplan-rt: fault: gripper error status: overrun" in err
    assert "running: gripper fault acknowledged" in err
    log = rt.read_log(running.log)
    fault = log["state"] == 2
    assert fault.any() and log["state"][-1] == 0
    first = np.flatnonzero(fault)[0]
    assert log["gripper_status"][first] == int(_core.IoStatus.DeviceError)  # the error reply
    assert np.all(log["gripper_status"][first + 1:][fault[first + 1:]] == 255)  # then nothing


def test_sensor_silence_holds_the_safe_force_and_recovers(running, emulation):
    _hold_then_avoid_slip(running)
    emulation.sensors[0].inject_fault(_core.TactileFault.Silence, 6 * SILENT)
    s = running.wait_status(lambda s: s["state"] == "safe_hold", "safe hold")
    assert s["safe_hold"].startswith(f"safe_hold: sensors[0] silent for {SILENT + 1} periods")
    deferred = running.client.pivot()
    assert deferred.get("deferred") is True and deferred["mode"] == "slip_avoidance"
    running.wait_status(lambda s: s["state"] == "running", "running again")
    assert running.client.status()["mode"] == "pivoting"  # the deferred command
    running.stop()
    log = rt.read_log(running.log)
    held = np.flatnonzero(log["state"] == 1)
    assert held.size >= 1
    first = held[0]
    before = log[first - 1]
    assert before["state"] == 0
    hold = max(before["force_cmd"], before["fn_sa"])
    assert np.all(log["force_cmd"][held] == hold)
    assert emulation.gripper.plant.holding


def test_socket_is_owner_only_and_refuses_malformed_requests(running):
    mode = os.stat(running.socket).st_mode
    assert stat.S_ISSOCK(mode) and stat.S_IMODE(mode) == 0o600
    raw = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    raw.connect(running.socket)
    raw.sendall(b"graps 10\n")
    reply = json.loads(raw.makefile().readline())
    assert reply["ok"] is False and reply["error"].startswith("unknown command 'graps'")
    raw.close()
    half = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    half.connect(running.socket)
    half.sendall(b"grasp 10")  # and gone before the newline
    half.close()
    with pytest.raises(rt.RtError, match="grasp: force 'x' is not a number"):
        running.client.request("grasp x")
    with pytest.raises(rt.RtError, match="not accepted in mode open"):
        running.client.slip_avoidance()
    s = running.client.status()
    assert s["mode"] == "open" and s["state"] == "running"


def test_switch_events_fire_from_streamed_joint_states(running):
    _hold_then_avoid_slip(running)
    q = np.column_stack([np.linspace(0, 1, 21), np.linspace(0, -0.5, 21)])
    events = [_core.GraspCommandEvent(0.5, _core.GraspCommand.Pivot, 0.0, 5),
              (1.5, "slip_avoidance", 0.0, 15)]
    c = running.client
    assert c.load_events(q, events)["ok"]
    c.fire("joints")
    fired = []
    for i, qi in enumerate(q):
        r = c.joint_state(0.1 * i, qi)
        if r["fired"]:
            fired.append((i, r["event"]["command"]))
    assert fired == [(5, "pivot"), (15, "slip_avoidance")]
    s = c.status()
    assert s["events"]["fired"] == 2 and s["mode"] == "slip_avoidance"
    with pytest.raises(rt.RtError, match="wrong number of joint positions"):
        c.joint_state(3.0, [0.0])
    running.stop()
    log = rt.read_log(running.log)
    codes = log["event"][log["event"] != 255]
    assert [_core.command_name(_core.GraspCommand(int(x))) for x in codes] == \
        ["pivot", "slip_avoidance"]


def test_sigterm_stops_safely_without_faulting_the_gripper(running, emulation):
    _hold_then_avoid_slip(running)
    running.proc.send_signal(signal.SIGTERM)
    assert running.proc.wait(timeout=DEADLINE) == 0
    assert not emulation.gripper.emulator.faulted  # the disconnect was announced
    assert emulation.gripper.plant.holding  # release-free
    assert "stopped" in running.stop()[1]


def test_csv_log_and_the_figure(exe, tmp_path, emulation, calibration):
    r = Running(exe, _config(tmp_path, emulation, calibration, fmt="csv"), tmp_path / "rt.csv")
    try:
        _hold_then_avoid_slip(r)
        r.client.pivot()
        time.sleep(0.2)
    finally:
        r.stop()
    log = rt.read_log(r.log)
    assert log.dtype.names[:4] == ("t", "period", "lateness_us", "dt")
    assert log["mode"].dtype == np.uint8 and len(log) > 100
    assert (log["mode"] == rt.MODES.index("pivoting")).any()
    pytest.importorskip("matplotlib")
    png = tmp_path / "rt.png"
    rt.plot_log(log, png)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
