"""``pivotplan view PLAN.json``: the 3D replay of a trajectories file as an HTML page."""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

HELP = "write the 3D replay (a self-contained HTML page) of a trajectories JSON file"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("plan", help="trajectories JSON (e.g. results/demo/trajectories.json): a "
                                "list of plans, or one plan")
    p.add_argument("--scene", default=None,
                   help="scene of the plans: a bundled scene name (data/scenes/NAME.yaml), a "
                        "builtin (shelf, desk) or a scene YAML path (default: the file's "
                        "'scene' field, else shelf, as the demo)")
    p.add_argument("--robot", default=None,
                   help="URDF laid out like the bundled robot (default: the file's 'robot' "
                        "field, else the bundled robot)")
    p.add_argument("--out", default=None,
                   help="output HTML (default: replay.html next to PLAN.json; with --each a "
                        "directory, default the file's directory)")
    p.add_argument("--each", action="store_true",
                   help="one page per plan (replay_<i>_<object>.html, i: the plan's index "
                        "in the file) instead of one for all")


def load_scene(spec: str):
    """A Scene from a name or a YAML path."""
    import pivotplan as pp
    from pivotplan.scene import bundled_scene
    if spec.endswith((".yaml", ".yml")):
        return pp.Scene.load(spec)
    try:
        return bundled_scene(spec)
    except FileNotFoundError:
        if spec.startswith("desk_"):
            return pp.Scene.builtin("desk", height=float(spec[5:]))
        return pp.Scene.builtin(spec)


def load_robot(spec: str | None):
    import pivotplan as pp
    if not spec:
        return pp.RobotModel.default()
    if not Path(spec).is_file():
        raise FileNotFoundError(f"--robot: no URDF file {spec}")
    return pp.RobotModel._load_default(str(Path(spec).resolve()))


def read_plans(path: Path) -> tuple[list[dict], dict]:
    """(plans, context): a list of plans, {"plans": [...], "scene": ..., "robot": ...} or one
    plan; context holds "scene" and "robot" from the top level or the first plan."""
    from ._data import record_from_json
    try:
        raw = json.loads(path.read_bytes().decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise ValueError(f"{path}: not a text file (byte {exc.start} is not UTF-8)") from None
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path}: not JSON ({exc})") from None
    except RecursionError:
        raise ValueError(f"{path}: nested too deeply") from None
    top = raw if isinstance(raw, dict) and "plans" in raw else {}
    plans = raw if isinstance(raw, list) else raw.get("plans", [raw]) if isinstance(raw, dict) \
        else None
    if not plans or not isinstance(plans, list) or not all(isinstance(p, dict) for p in plans):
        raise ValueError(f"{path}: expected a list of plans (objects with 'trajectory')")
    for i, p in enumerate(plans):  # every entry checked here, errors naming the file and plan
        record_from_json(p, f"{path}[{i}]")
    context = {k: top.get(k) or plans[0].get(k) for k in ("scene", "robot")}
    return plans, context


def run(args: argparse.Namespace) -> int:
    from .replay import meshcat_bundle, write_replay

    try:
        meshcat_bundle()
    except ImportError as exc:
        print(f"pivotplan: error: {exc}", file=sys.stderr)
        return 2

    path = Path(args.plan)
    if not path.is_file():
        raise FileNotFoundError(f"no plan file {path}")
    plans, context = read_plans(path)
    scene = load_scene(args.scene or context["scene"] or "shelf")
    robot = load_robot(args.robot or context["robot"])
    written = []
    if args.each:
        out_dir = Path(args.out) if args.out else path.parent
        for i, p in enumerate(plans):
            written.append(write_replay(out_dir / f"replay_{i}_{p.get('object', 'plan')}.html",
                                        [p], robot, scene))
    else:
        out = Path(args.out) if args.out else path.with_name("replay.html")
        written.append(write_replay(out, plans, robot, scene))
    for w in written:
        print(f"replay: {w}")
    return 0
