"""The paper's Table I: an object in the fingers moved along and about the three tool axes,
slow and fast, with the modality switch on (pivoting only while rotating about the pivot axis);
mean and maximum angle deviation (relative to the fingers while slipping avoidance holds it,
from the vertical while pivoting)."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

NAME = "stability"
HELP = "Table I: angle deviation through 6 slow and 6 fast tool motions"
PAPER = {"slow": (0.104, 0.181), "fast": (0.112, 0.194)}  # mean, max [rad] on the real robot


def add_arguments(parser) -> None:
    parser.add_argument("--object", default="B", help="knowledge-base object (default B)")
    parser.add_argument("--out", default=None, help="output directory (default results/stability)")
    parser.add_argument("--dynamic", action="store_true", help="slipping avoidance with the dynamic part")
    parser.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    parser.add_argument("--seed", type=int, default=1)


MOTIONS = [("x", "rotate"), ("y", "rotate"), ("z", "rotate"),
           ("x", "translate"), ("y", "translate"), ("z", "translate")]
SPEEDS = {"slow": 3.0, "fast": 1.2}  # motion durations [s]


def run_motion(obj, cfg, axis: str, kind: str, duration: float, dynamic=False, seed=1):
    """One motion; returns (log, deviation array over the motion)."""
    from ..grasping import scripted_motion
    ax = {"x": [1, 0, 0], "y": [0, 1, 0], "z": [0, 0, 1]}[axis]
    pivot = kind == "rotate" and axis == "x"
    angle = (np.pi / 2 if pivot else 0.6) if kind == "rotate" else 0.0
    dist = 0.25 if kind == "translate" else 0.0
    t_pre, t_post = 1.0, 1.0
    motion = scripted_motion(ax, angle, dist, duration, t_pre, t_post)
    sim = cfg.make_sim(obj, seed=seed)
    ctrl = cfg.make_controller(obj)
    sa = "slip_avoidance_dynamic" if dynamic else "slip_avoidance"
    ev = [(0.0, "grasp", cfg.controller["grasp_force"]), (0.5, sa, 0.0)]
    if pivot:  # the modality switch: GP during the rotation about the pivot axis
        ev += [(t_pre - 0.1, "pivot", 0.0), (t_pre + duration + 0.2, sa, 0.0)]
    log = sim.run(ctrl, motion, ev, t_pre + duration + t_post, 0.0, cfg.controller["grasp_force"])
    m = (log["t"] >= t_pre) & (log["t"] <= t_pre + duration + t_post)
    dev = np.abs(log["theta_vertical"] if pivot else log["theta"])[m]
    return log, dev, pivot


def run(args) -> int:
    from ..grasping import GripperConfig, plot_run
    from ..knowledge import KnowledgeBase
    obj = KnowledgeBase.default()[args.object]
    cfg = GripperConfig.default()
    out = Path(args.out or f"results/{NAME}")
    out.mkdir(parents=True, exist_ok=True)
    rows, summary = [], {}
    print(f"object {obj.name} (mu {obj.mu}), {'dynamic' if args.dynamic else 'static'} slipping avoidance")
    print(f"{'speed':6s} {'motion':14s} {'mean dev':>9s} {'max dev':>9s} {'dropped':>8s}")
    for speed, T in SPEEDS.items():
        devs = []
        for axis, kind in MOTIONS:
            log, dev, pivot = run_motion(obj, cfg, axis, kind, T, args.dynamic, args.seed)
            devs.append(dev)
            name = f"{kind} {axis}" + (" (GP)" if pivot else "")
            rows.append({"speed": speed, "motion": name, "mean": float(dev.mean()),
                         "max": float(dev.max()), "dropped": bool(log["dropped"])})
            print(f"{speed:6s} {name:14s} {dev.mean():9.4f} {dev.max():9.4f} {str(log['dropped']):>8s}")
            if not args.no_plots:
                plot_run(log, out / f"{speed}_{kind}_{axis}.png", f"{speed}: {name}")
        alld = np.concatenate(devs)
        summary[speed] = {"mean": float(alld.mean()), "max": float(alld.max()),
                          "paper_mean": PAPER[speed][0], "paper_max": PAPER[speed][1]}
        print(f"{speed:6s} {'ALL':14s} {alld.mean():9.4f} {alld.max():9.4f}   "
              f"(paper: {PAPER[speed][0]:.3f} / {PAPER[speed][1]:.3f})")
    (out / "stability.json").write_text(json.dumps({"object": obj.name, "rows": rows,
                                                    "summary": summary}, indent=2))
    print(f"wrote {out / 'stability.json'}")
    return 1 if any(r["dropped"] for r in rows) else 0
