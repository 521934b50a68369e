"""The main job: replenish the bundled shelf with objects A to D picked from the floor.

Free start and goal angles: the planner chooses how to hold each object. For each placement it
prints the result, the angles it chose and the control-modality switch events; it writes the
trajectories as JSON (JointTrajectory-shaped) under --out.
"""
from __future__ import annotations

import argparse
import math
from pathlib import Path

HELP = "replenish the bundled shelf with objects A-D from the floor (the main job)"


def add_arguments(p: argparse.ArgumentParser) -> None:
    from ._args import nonempty
    p.add_argument("--scene", default="shelf",
                   help="a bundled scene name (data/scenes/NAME.yaml) or a scene YAML path")
    p.add_argument("--objects", default="A,B,C,D", help="comma-separated objects, in order")
    p.add_argument("--solver", default=None, type=nonempty,
                   help="QP backend (daqp, proxqp, ipopt; default: daqp)")
    p.add_argument("--out", default="results/demo", help="output directory")
    p.add_argument("--no-sim", action="store_true",
                   help="skip executing each plan with the grasp controller in the simulator")
    p.add_argument("--no-view", action="store_true",
                   help="skip the 3D replay (HTML), the figures and the ROS exports")
    p.add_argument("--through-rt", action="store_true",
                   help="also execute each placement through pivotplan-rt on the device "
                        "emulators (as `pivotplan execute --emulate`) and print its verdict")
    p.add_argument("--rt", default=None,
                   help="the pivotplan-rt executable for --through-rt (default: $PIVOTPLAN_RT, "
                        "PATH, the dev build)")
    p.add_argument("--pivot-correction", action="store_true",
                   help="execute with the closed-loop pivot correction (corrective pivoting "
                        "windows from the wrench-estimated object angle)")


def run(args: argparse.Namespace) -> int:
    import pivotplan as pp
    from pivotplan.planner import write_trajectories
    from pivotplan.execute import simulate_plan
    from pivotplan.scene import bundled_scene

    scene = (pp.Scene.load(args.scene) if args.scene.endswith((".yaml", ".yml"))
             else bundled_scene(args.scene))
    robot = pp.RobotModel.default()
    options = pp.PlannerOptions()
    options.solver = args.solver or ""  # "": the default backend
    planner = pp.Planner(robot, scene, options)
    furniture = scene.copy()  # the world before the items: what the replay draws as static
    for name in args.objects.split(","):
        if name in scene.assignments:
            scene.put(planner.knowledge[name], scene.assignments[name][0])
    print(f"pivotplan demo: scene {scene.name} ({scene.source}), robot {robot.source}, "
          f"QP backend {planner.solver}")
    plans = []
    sims: dict[str, dict] = {}
    reports = {}
    rt_runs: dict[str, dict] = {}
    for name in args.objects.split(","):
        plan = planner.plan_pick_and_place(name)
        plans.append(plan)
        if plan.success:
            scene.apply(plan)  # the world moves on: the object stands on its shelf
        state = "ok" if plan.success else f"FAILED ({plan.status}: {plan.reason})"
        print(f"\n{name}: {plan.pick} -> {plan.place}: {state}")
        if plan.success:
            _print_plan(plan)
            if not args.no_sim:
                rep = simulate_plan(plan, robot, pivot_correction=args.pivot_correction)
                reports[name] = rep
                sims[name] = rep.summary()
                _print_execution(rep, args.pivot_correction)
            if args.through_rt:
                rt_runs[name] = _through_rt(plan, robot, args)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_trajectories(out / "trajectories.json", plans, scene=args.scene, robot=robot.source)
    if sims:
        import json
        (out / "execution.json").write_text(json.dumps(sims, indent=1))
    if rt_runs:
        import json
        (out / "execution_rt.json").write_text(json.dumps(rt_runs, indent=1, default=float))
    if not args.no_view:
        from pivotplan.views import write_views
        views = write_views(out, plans, robot, furniture, reports=reports)
        print(f"\n3D replay (open in a browser): {views['replay'][0]}")
        if views["figures"]:
            print(f"figures: {len(views['figures'])} files under {out / 'figures'}")
        if views["ros"]:
            print(f"ROS 2 trajectories: {len(views['ros'])} files under {out / 'ros'}")
    n_ok = sum(p.success for p in plans)
    n_drop = sum(s["dropped"] for s in sims.values())
    print(f"\n{n_ok}/{len(plans)} placements planned"
          + (f", {len(sims) - n_drop}/{len(sims)} held in simulation" if sims else "")
          + (f", {sum(not v['dropped'] for v in rt_runs.values())}/{len(rt_runs)} held "
             "through pivotplan-rt" if rt_runs else "")
          + f"; trajectories: {out / 'trajectories.json'}")
    # The exit status is the planning's: a drop in the simulated execution is reported above.
    return 0 if n_ok == len(plans) else 1


def _print_plan(plan) -> None:
    print(f"  angles chosen: start {math.degrees(plan.start_angle):+6.1f} deg, "
          f"goal {math.degrees(plan.goal_angle):+6.1f} deg")
    print(f"  planning {plan.planning_time * 1e3:.1f} ms "
          f"(verification {plan.verification_time * 1e3:.1f} ms), "
          f"{plan.timings['steps']} steps, motion {plan.trajectory.t[-1]:.1f} s, "
          f"max verticality error {plan.max_verticality_error:.4f} rad, "
          f"min distance {plan.min_distance * 1e3:.1f} mm")
    print("  phases: " + ", ".join(f"{p['name']} {p['t_start']:.1f}s" for p in plan.phases))
    print("  switch events: " + (", ".join(
        f"{e.t:.2f}s {e.command.name}" for e in plan.switch_events) or "none"))


def _print_execution(rep, pivot_correction: bool) -> None:
    held = "DROPPED at %.2f s" % rep.drop_time if rep.dropped else "held"
    print(f"  executed in the grasp simulator: {held}; max deviation from vertical "
          f"while pivoting {rep.max_vertical_error:.3f} rad, from the plan while "
          f"holding {rep.max_relative_error:.3f} rad, max slip "
          f"{rep.max_slip * 1e3:.1f} mm")
    print(f"  pivoting {100 * rep.pivot_share:.0f} % of the held time"
          + (f" ({rep.corrections} corrective windows)" if pivot_correction else "")
          + ("" if rep.dropped else
             f"; angle at release {rep.release_angle_error:+.3f} rad off the plan"))


def _through_rt(plan, robot, args) -> dict:
    """Execute one placement through pivotplan-rt on the emulators; print and return the
    verdict (ExecutionReport.summary() plus the rt's last status)."""
    from pivotplan.rt.execute_rt import execute_plan_rt, rt_line, verdict_line
    rep, run = execute_plan_rt(plan, robot, executable=args.rt)
    print(f"  executed through pivotplan-rt on the emulators: {verdict_line(rep)}")
    print(f"    {rt_line(run)}")
    return {**rep.summary(), "rt_status": run.status}
