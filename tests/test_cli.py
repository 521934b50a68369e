"""The ``pivotplan`` command line, run as the console script would be (pivotplan.cli:main) in a
subprocess."""
from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest

import pivotplan as pp

PYTHON_DIR = str(Path(pp.__file__).resolve().parent.parent)
JOINTS = ["odom_x_joint", "odom_y_joint", "odom_z_joint", "shoulder_pan_joint",
          "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"]


def run_cli(*args, timeout=120):
    env = dict(os.environ)
    env["PYTHONPATH"] = PYTHON_DIR + os.pathsep + env.get("PYTHONPATH", "")
    code = "import sys; from pivotplan.cli import main; sys.argv[0] = 'pivotplan'; sys.exit(main())"
    return subprocess.run([sys.executable, "-c", code, *args], capture_output=True, text=True,
                          env=env, timeout=timeout)


def test_help():
    r = run_cli("--help")
    assert r.returncode == 0, r.stderr
    assert "usage: pivotplan" in r.stdout
    for cmd in ("model", "demo", "experiment"):
        assert cmd in r.stdout


def test_no_command_prints_help_and_fails():
    r = run_cli()
    assert r.returncode == 2
    assert "usage: pivotplan" in r.stdout


def test_model():
    r = run_cli("model")
    assert r.returncode == 0, r.stderr
    rows = {line.split()[0]: line.split() for line in r.stdout.splitlines() if line.strip()}
    for j in JOINTS:
        assert j in rows, f"{j} missing from:\n{r.stdout}"
    assert "9 dofs" in r.stdout
    # the base joints are prismatic (x, y) and continuous/revolute (yaw); arm joints revolute
    assert rows["odom_x_joint"][1] == "prismatic"
    assert rows["shoulder_pan_joint"][1] in ("revolute", "continuous")


def test_model_bad_urdf_is_an_error_not_a_traceback(tmp_path):
    r = run_cli("model", "--urdf", str(tmp_path / "missing.urdf"))
    assert r.returncode == 2
    assert "pivotplan: error" in r.stderr and "missing.urdf" in r.stderr
    assert "Traceback" not in r.stderr


def test_experiment_desk_grid(tmp_path):
    out = tmp_path / "grid"
    r = run_cli("experiment", "desk", "--height", "0.72", "--objects", "E", "--no-baseline",
                "--out", str(out))
    assert r.returncode == 0, r.stderr
    data = json.loads((out / "grid.json").read_text())
    assert (out / "grid.txt").read_text().strip() in r.stdout
    assert data["scene"] == "desk_0.72"
    assert data["angles"] == ["-pi/2", "-pi/4", "0", "pi/4", "pi/2", "free"]
    grid = data["objects"]["E"]["grid"]
    cells = [c for row in grid for c in row]
    assert len(grid) == 6 and all(len(row) == 6 for row in grid) and len(cells) == 36
    labels = data["angles"]
    for i, row in enumerate(grid):
        for j, c in enumerate(row):
            assert (c["start"], c["goal"]) == (labels[i], labels[j])
            assert "no_pivoting" not in c  # --no-baseline
            if not c["success"]:
                assert c["reason"], c
                continue
            assert c["planning_time_s"] > 0
            for side, key in (("start", "start_angle"), ("goal", "goal_angle")):
                assert isinstance(c[key], float) and math.isfinite(c[key]), c
                if c[side] != "free":  # fixed angles are held
                    fixed = {"-pi/2": -math.pi / 2, "-pi/4": -math.pi / 4, "0": 0.0,
                             "pi/4": math.pi / 4, "pi/2": math.pi / 2}[c[side]]
                    assert c[key] == pytest.approx(fixed, abs=0.02), c
    free = grid[5][5]
    assert free["success"], free
    free_cells = [c for c in cells if "free" in (c["start"], c["goal"])]
    assert len(free_cells) == 11
    assert sum(c["success"] for c in free_cells) >= 6
    n_ok = sum(c["success"] for c in cells)
    assert n_ok >= 6
    assert f"{n_ok}/36 cells planned" in r.stdout


@pytest.mark.parametrize("args, needle", [
    (["demo", "--objects", "Z", "--no-sim", "--no-view"], "'Z'"),     # a KeyError
    (["demo", "--scene", "/nonexistent/scene.yaml"], "scene.yaml"),   # a missing file
])
def test_errors_are_one_line_without_traceback_unless_debug(tmp_path, args, needle):
    r = run_cli(*args, "--out", str(tmp_path))
    assert r.returncode == 2, r.stdout + r.stderr
    lines = [line for line in r.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("pivotplan: error: ") and needle in lines[0]
    assert "Traceback" not in r.stderr
    debug = run_cli("--debug", *args, "--out", str(tmp_path))
    assert debug.returncode != 0 and "Traceback" in debug.stderr


def test_emulate_prints_the_device_specs_it_serves():
    r = run_cli("emulate", "--duration", "0.3")
    assert r.returncode == 0, r.stderr
    specs = dict(line.split(": ", 1) for line in r.stdout.splitlines() if ": " in line)
    assert specs["gripper"].startswith("tcp://127.0.0.1:")
    for i in (0, 1):
        assert specs[f"sensor{i}"].startswith("serial:///dev/pts/")


def test_emulate_serves_a_gripper_at_the_printed_spec():
    """The printed gripper spec is live: the project's client opens it, homes the fingers
    and reads the width back; Ctrl-C then ends the emulation cleanly."""
    import signal
    import threading

    from pivotplan import _core
    from pivotplan.io import open_gripper

    env = dict(os.environ)
    env["PYTHONPATH"] = PYTHON_DIR + os.pathsep + env.get("PYTHONPATH", "")
    code = "import sys; from pivotplan.cli import main; sys.argv[0] = 'pivotplan'; sys.exit(main())"
    with subprocess.Popen([sys.executable, "-c", code, "emulate", "--duration", "120"],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          env=env) as proc:
        watchdog = threading.Timer(120.0, proc.kill)  # never left running if the test hangs
        watchdog.start()
        try:
            specs = {}
            while len(specs) < 3:
                line = proc.stdout.readline()
                assert line, proc.stderr.read()
                name, spec = line.strip().split(": ", 1)
                specs[name] = spec
            # emulate builds its plant from the defaults: the gripper's stroke is
            # GripperModelParams().max_opening, where homing (direction 0: opening) ends.
            stroke_mm = 1e3 * _core.GripperModelParams().max_opening
            with open_gripper(specs["gripper"]) as g:
                assert g.home() == _core.IoStatus.Ok, g.last_status
                assert g.width() == pytest.approx(stroke_mm, rel=1e-6)  # a float32 on the wire
                assert g.grasp_state() == _core.WsgGraspState.Idle
                status, echo = g.command(_core.WsgCommand.Loop, b"pivotplan")
                assert status == _core.IoStatus.Ok and bytes(echo) == b"pivotplan"
            proc.send_signal(signal.SIGINT)
            assert proc.wait(timeout=30) == 0, proc.stderr.read()
        finally:
            watchdog.cancel()
            if proc.poll() is None:
                proc.kill()
