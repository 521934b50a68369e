"""``pivotplan emulate``: the robot's devices without the robot. It starts the gripper emulator
(the WSG protocol on TCP, or a pty) and one tactile sensor emulator per finger (each on its own
pseudo-terminal), all driven by one grasp simulation: the gripper emulator runs the gripper's
force loop on the GraspSim, and the sensors report the simulated contact wrench of their finger
through the pad model, read from the simulation at each request. It prints the device specs to
open, then runs until the duration is over or Ctrl-C."""
from __future__ import annotations

import argparse
import time

from .._args import integer, number

HELP = "start the gripper and tactile sensor emulators (device specs printed)"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--port", type=integer(0, 65535), default=0,
                   help="TCP port of the gripper, 0-65535 (0: a free one)")
    p.add_argument("--serial", action="store_true", help="the gripper on a pty instead of TCP")
    p.add_argument("--framed", action="store_true",
                   help="the sensors speak the framed protocol (default: the raw one)")
    p.add_argument("--duration", type=number(0.0), default=0.0,
                   help="seconds to run, >= 0 and finite (0: until Ctrl-C)")
    p.add_argument("--rate", type=number(0.0, lo_open=True), default=500.0,
                   help="the simulation's sensor rate: one plant step per 1/rate [s]")


class Emulation:
    """The running emulators: ``gripper`` (a GripperEmulatorHandle), its ``plant`` (the
    GripperPlant: a GraspSim playing ``motion``) and ``sensors`` (one EmulatedTactileSensor per
    finger, ``sensors[i].path`` the pty to open at 1 Mbit/s). The sensors report the plant's
    finger wrenches at each request (no copy in between). lockstep: each streamed gripper
    command advances the plant one sensor period (else the wall clock does), so a run driven
    by one host is deterministic. motion, params, obj, gripper, sensor: the plant's ToolMotion
    and GraspSim parameter objects (see start_gripper_emulator); pad: the sensors'
    TactilePadParams; force_limit_n: the gripper's initial force limit [N]."""

    def __init__(self, port: int = 0, serial: bool = False, framed: bool = False,
                 lockstep: bool = False, *, motion=None, params=None, obj=None, gripper=None,
                 sensor=None, pad=None, force_limit_n: float = 40.0):
        from .. import _core
        from .gripper import start_gripper_emulator
        self.gripper = start_gripper_emulator(port, serial=serial, lockstep=lockstep,
                                              motion=motion, params=params, obj=obj,
                                              gripper=gripper, sensor=sensor,
                                              force_limit_n=force_limit_n)
        mode = _core.TactileMode.Framed if framed else _core.TactileMode.Raw
        pad = pad if pad is not None else _core.TactilePadParams()
        try:
            self.sensors = [_core.EmulatedTactileSensor(i, self.gripper.plant, pad, mode)
                            for i in (0, 1)]
        except Exception:
            self.gripper.stop()
            raise

    @property
    def plant(self):
        return self.gripper.plant

    @property
    def specs(self) -> dict:
        return {"gripper": self.gripper.spec,
                **{f"sensor{i}": f"serial://{s.path}?baud=1000000"
                   for i, s in enumerate(self.sensors)}}

    def update(self) -> None:
        """Nothing to do: the sensors read the plant's finger wrenches at each request (kept
        for callers that copied them here before)."""

    def stop(self) -> None:
        for s in self.sensors:
            s.stop()
        self.gripper.stop()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()


def run(args: argparse.Namespace) -> int:
    import math
    if not (args.rate > 0 and math.isfinite(args.rate)):
        raise ValueError(f"--rate must be > 0 and finite, got {args.rate}")
    if not (args.duration >= 0 and math.isfinite(args.duration)):
        raise ValueError(f"--duration must be >= 0 and finite (0: until Ctrl-C), "
                         f"got {args.duration}")
    if not (isinstance(args.port, int) and 0 <= args.port <= 65535):
        raise ValueError(f"--port must be in 0-65535, got {args.port}")
    from .. import _core
    sensor = _core.TactileSensorParams()
    sensor.rate = args.rate
    emu = Emulation(args.port, args.serial, args.framed, sensor=sensor)
    try:
        for name, spec in emu.specs.items():
            print(f"{name}: {spec}", flush=True)
        t_end = time.monotonic() + args.duration if args.duration > 0 else float("inf")
        while time.monotonic() < t_end:
            time.sleep(min(0.1, max(0.0, t_end - time.monotonic())))
    except KeyboardInterrupt:
        pass
    finally:
        emu.stop()
    return 0
