"""The paper's planning experiments (tables II, III and V): a grid of start and goal pivot angles.

``pivotplan experiment desk --height H``: object E from the floor onto a desk of height H.
``pivotplan experiment shelf``: objects A to D from the floor onto the shelf layers.
Each cell of the (alpha_s, alpha_g) grid over {-pi/2, -pi/4, 0, pi/4, pi/2, free} is the planning
time in seconds, or '-' when no plan was found (the reason is in the JSON); angles the planner
chose are shown in parentheses. Equal fixed angles are also planned with the pivot joint locked
(the no-pivoting baseline), reported in the JSON.
"""
from __future__ import annotations

import argparse
import importlib.util
import json
import math
from pathlib import Path

NAME = "desk/shelf"
HELP = "planning grid over start/goal pivot angles (paper tables II, III, V)"

ANGLES = [-math.pi / 2, -math.pi / 4, 0.0, math.pi / 4, math.pi / 2, None]


def angle_label(a) -> str:
    if a is None:
        return "free"
    return {-math.pi / 2: "-pi/2", -math.pi / 4: "-pi/4", 0.0: "0", math.pi / 4: "pi/4",
            math.pi / 2: "pi/2"}.get(a, f"{a:.2f}")


def add_arguments(p: argparse.ArgumentParser) -> None:
    from .._args import nonempty
    p.add_argument("--height", type=float, default=0.72, help="desk height [m] (desk only)")
    p.add_argument("--objects", default=None,
                   help="comma-separated objects (default: E for desk, A,B,C,D for shelf)")
    p.add_argument("--solver", default=None, type=nonempty,
                   help="QP backend (daqp, proxqp, ipopt; default: daqp)")
    p.add_argument("--out", default=None, help="output directory (default results/<name>)")
    p.add_argument("--no-baseline", action="store_true", help="skip the locked-pivot baseline")
    p.add_argument("--no-plots", action="store_true", help="skip the heat maps (PNG, SVG)")
    p.add_argument("--view", action="store_true",
                   help="also write the 3D replay of every planned cell (replay/<object>_<start>"
                        "_<goal>.html; failed cells show where they stopped)")


def _cell(planner, obj, a_s, a_g, baseline: bool, plans: dict | None = None) -> dict:
    plan = planner.plan_pick_and_place(obj, start_angle=a_s, goal_angle=a_g)
    if plans is not None:
        plans[(obj, angle_label(a_s), angle_label(a_g))] = plan
    cell = {"start": angle_label(a_s), "goal": angle_label(a_g),
            "success": plan.success, "status": plan.status, "reason": plan.reason,
            "planning_time_s": plan.planning_time,
            "start_angle": plan.start_angle if plan.success else None,
            "goal_angle": plan.goal_angle if plan.success else None,
            "max_verticality_error_rad": plan.max_verticality_error,
            "steps": plan.timings["steps"]}
    if baseline and a_s is not None and a_s == a_g:
        base = planner.plan_pick_and_place(obj, start_angle=a_s, goal_angle=a_g,
                                           lock_pivot=True)
        cell["no_pivoting"] = {"success": base.success, "reason": base.reason,
                               "planning_time_s": base.planning_time}
    return cell


def grid_scene(scene_name: str, height: float):
    """The grid's world before its objects stand in it: the desk of `height` [m] or the shelf."""
    import pivotplan as pp
    return pp.Scene.builtin(scene_name, height=height) if scene_name == "desk" \
        else pp.Scene.builtin("shelf")


def run_grid(scene_name: str, height: float, objects: list[str], solver: str = "",
             baseline: bool = True, stream=None, plans: dict | None = None) -> dict:
    """The grid for each object. Progress (with an ETA) on a terminal; Ctrl-C stops and the
    result holds the finished cells (None for the others) and "interrupted": true. `plans`
    (a dict) receives each cell's plan by (object, start label, goal label)."""
    import pivotplan as pp
    from pivotplan._progress import run_sweep

    robot = pp.RobotModel.default()
    scene = grid_scene(scene_name, height)
    options = pp.PlannerOptions()
    options.solver = solver
    out = {"scene": scene.name, "objects": {}, "angles": [angle_label(a) for a in ANGLES]}
    planners = {obj: pp.Planner(robot, scene, options) for obj in objects}
    for obj in objects:  # each object stands at its pick spot (planning only reads the scene)
        if obj in scene.assignments:
            scene.put(planners[obj].knowledge[obj], scene.assignments[obj][0])
    tasks = [(obj, i, j) for obj in objects for i in range(len(ANGLES)) for j in range(len(ANGLES))]
    sweep = run_sweep(tasks, lambda t: _cell(planners[t[0]], t[0], ANGLES[t[1]], ANGLES[t[2]],
                                             baseline, plans),
                      desc=f"{scene.name} grid", unit="cell", stream=stream,
                      label=lambda t: f"{t[0]} {angle_label(ANGLES[t[1]])} -> "
                                      f"{angle_label(ANGLES[t[2]])}")
    done = dict(zip(sweep.tasks, sweep.results))
    for obj in objects:
        cells = [[done.get((obj, i, j)) for j in range(len(ANGLES))] for i in range(len(ANGLES))]
        place = scene.assignments.get(obj, (None, next(iter(scene.place_spots))))[1]
        out["objects"][obj] = {"place": place, "grid": cells}
    out["interrupted"] = sweep.interrupted
    out["cells_finished"] = sweep.done
    return out


def paper_findings(result: dict, obj: str, height: float | None = None) -> list[tuple[str, bool]]:
    """The paper's findings for one object's grid, each with whether the grid reproduces it.
    Encoded (qualitatively; the paper's per-cell times come from another machine): Table III
    (desk at 1.31 m): no pair of equal fixed angles plans (the gripper must pivot), and a free
    goal angle does (from some start); Table V (shelf): free start and goal angles plan onto
    every layer. Empty for grids the paper reports no qualitative finding for (0.72 m desk)."""
    grid = result["objects"][obj]["grid"]
    labels = result["angles"]
    ok = [[bool(c and c["success"]) for c in row] for row in grid]
    free = labels.index("free")
    fixed = [i for i, lab in enumerate(labels) if lab != "free"]
    if result["scene"].startswith("desk") and height is not None and abs(height - 1.31) < 1e-6:
        return [("Table III: no pair of equal fixed angles plans",
                 not any(ok[i][i] for i in fixed)),
                ("Table III: a free goal angle plans", any(ok[i][free] for i in range(len(labels))))]
    if result["scene"] == "shelf":
        return [(f"Table V: free angles plan {obj} onto its layer", ok[free][free])]
    return []


def format_table(result: dict, height: float | None = None) -> str:
    lines = []
    labels = result["angles"]
    for obj, data in result["objects"].items():
        lines.append(f"{result['scene']}: object {obj} -> {data['place']}   "
                     "(rows alpha_s, columns alpha_g; planning time [s], '-' no plan)")
        lines.append(f"{'':>7s}" + "".join(f"{lab:>15s}" for lab in labels))
        for label, row in zip(labels, data["grid"]):
            cells = []
            for c in row:
                if c is None:
                    cells.append("n/a")
                    continue
                if not c["success"]:
                    cells.append("-")
                    continue
                txt = f"{c['planning_time_s']:.3f}"
                free = [f"{c[k]:+.2f}" for k, side in (("start_angle", "start"),
                                                       ("goal_angle", "goal"))
                        if c[side] == "free"]
                if free:
                    txt += " (" + ",".join(free) + ")"
                cells.append(txt)
            lines.append(f"{label:>7s}" + "".join(f"{c:>15s}" for c in cells))
        n_ok = sum(bool(c and c["success"]) for row in data["grid"] for c in row)
        lines.append(f"{n_ok}/{len(labels) ** 2} cells planned")
        found = paper_findings(result, obj, height)
        for text, holds in found:
            lines.append(f"  paper: {text}: {'yes' if holds else 'NO'}")
        if found:
            lines.append(f"  agreement with the paper's findings: {sum(h for _, h in found)}/"
                         f"{len(found)}")
        lines.append("")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    scene_name = args.experiment_name
    objects = (args.objects.split(",") if args.objects
               else (["E"] if scene_name == "desk" else ["A", "B", "C", "D"]))
    plans = {} if getattr(args, "view", False) else None
    result = run_grid(scene_name, args.height, objects, args.solver or "", not args.no_baseline,
                      plans=plans)
    tag = f"desk_{args.height:.2f}" if scene_name == "desk" else "shelf"
    out_dir = Path(args.out or f"results/{tag}")
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "grid.json").write_text(json.dumps(result, indent=1))
    table = format_table(result, args.height if scene_name == "desk" else None)
    (out_dir / "grid.txt").write_text(table)
    print(table)
    if result["interrupted"]:
        print(f"interrupted: {result['cells_finished']} cells finished ('n/a': not run)")
    print(f"written: {out_dir / 'grid.json'}, {out_dir / 'grid.txt'}")
    if not getattr(args, "no_plots", False) and importlib.util.find_spec("matplotlib"):
        from pivotplan.views.figures import grid_figures  # matplotlib: the 'plot' extra
        for fig in grid_figures(result, out_dir, tag):
            print("figure: " + ", ".join(str(f) for f in fig.files))
    if plans:
        _write_replays(plans, scene_name, args.height, out_dir / "replay", objects)
    return 130 if result["interrupted"] else 0


def _write_replays(plans: dict, scene_name: str, height: float, folder: Path,
                   objects: list[str] | None = None) -> None:
    """One self-contained HTML replay per cell, in the world the grid planned in: the grid's
    objects (default: those of `plans`) stand at their pick spots as in run_grid, but the
    cell's own object, which the replay draws as it moves."""
    import pivotplan as pp
    from pivotplan.views import write_replay
    robot = pp.RobotModel.default()
    world = grid_scene(scene_name, height)
    own = {obj: plan.object_info for (obj, _, _), plan in plans.items()}
    kb = None
    for obj in objects if objects is not None else list(own):
        if obj not in world.assignments:
            continue
        if obj not in own:  # no cell of it finished: the planner's (bundled) object
            kb = kb or pp.KnowledgeBase.default()
            own[obj] = kb[obj]
        world.put(own[obj], world.assignments[obj][0])
    written = 0
    for (obj, a_s, a_g), plan in plans.items():
        if len(plan.trajectory) == 0:
            continue
        scene = world.copy()
        if scene.world.has_obstacle(obj):
            scene.remove(obj)
        name = f"{obj}_{a_s}_{a_g}".replace("/", "_")
        write_replay(folder / f"{name}.html", [plan], robot, scene)
        written += 1
    print(f"replays: {written} files under {folder}")
