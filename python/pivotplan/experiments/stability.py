"""The paper's Table I by its protocol: object E hand-placed in the fingers at an initial angle
drawn in [-0.028, 0.060] rad, the gripper moved along and about the three tool axes, slow and
fast, with the grasp controller in gripper pivoting (the object free to keep hanging); the
deviation of one repetition is the largest angle of the object from the vertical during it.
Mean and maximum over the repetitions, printed beside the paper's real-robot figures.

Physics sweeps (the README's fidelity table): ``--shear-modulus`` (pad stiffness), ``--true-mu``
(the object's true friction above the assumed), ``--ramp`` (tool motions trapezoidal in
velocity instead of minimum jerk).

``--modality switch`` runs the earlier variant instead: slipping avoidance except while rotating
about the pivot axis (deviation relative to the fingers there)."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

NAME = "stability"
HELP = "Table I: angle deviation through slow and fast tool motions (object E, paper protocol)"
PAPER = {"slow": (0.104, 0.181), "fast": (0.112, 0.194)}  # mean, max [rad] on the real robot
INITIAL_ANGLE = (-0.028, 0.060)  # [rad] the paper's hand-placed initial angles
TARGET = {"mean": (0.05, 0.15), "max": 0.20}  # agreement band used for the per-cell count
SPEEDS = {"slow": 3.0, "fast": 1.2}  # motion durations [s]
MAX_RAMP = min(SPEEDS.values()) / 2  # longest --ramp that fits the fast motion [s]


def add_arguments(parser) -> None:
    from .._args import integer, number
    parser.add_argument("--object", default="E", help="knowledge-base object (default E, the paper's)")
    parser.add_argument("--out", default=None, help="output directory (default results/stability)")
    parser.add_argument("--repetitions", type=integer(1), default=3,
                        help="repetitions per motion and speed (>= 1)")
    parser.add_argument("--modality", choices=("pivoting", "switch"), default="pivoting")
    parser.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    parser.add_argument("--seed", type=integer(0), default=1)
    parser.add_argument("--shear-modulus", type=number(0.0, 1e9), default=None,
                        help="override the pads' shear modulus [Pa] (0: rigid pads; physics sweep)")
    parser.add_argument("--true-mu", type=number(0.0, 10.0, lo_open=True), default=None,
                        help="the object's true friction coefficient [-] (default: the knowledge "
                             "base's, which the controller assumes); a higher one raises the "
                             "pads' torsional friction at the pivoting force (physics sweep)")
    parser.add_argument("--ramp", type=number(0.0, MAX_RAMP, lo_open=True), default=None,
                        help="tool motions trapezoidal in velocity, accelerating for RAMP seconds "
                             f"at either end, 0 < RAMP <= {MAX_RAMP:g} (default: "
                             "minimum jerk; a velocity-step-like command, physics sweep)")


MOTIONS = [("x", "rotate"), ("y", "rotate"), ("z", "rotate"),
           ("x", "translate"), ("y", "translate"), ("z", "translate")]


def run_motion(obj, cfg, axis: str, kind: str, duration: float, theta0: float = 0.0,
               modality: str = "pivoting", seed: int = 1, ramp: float | None = None,
               **true_overrides):
    """One repetition (keyword arguments override GraspSimParams fields of the true contact);
    ramp [s]: a trapezoidal velocity profile instead of minimum jerk (scripted_motion); returns
    (log, deviation [rad], pivoting: bool)."""
    from ..grasping import scripted_motion
    ax = {"x": [1, 0, 0], "y": [0, 1, 0], "z": [0, 0, 1]}[axis]
    about_pivot = kind == "rotate" and axis == "x"
    angle = (np.pi / 2 if about_pivot else 0.6) if kind == "rotate" else 0.0
    dist = 0.25 if kind == "translate" else 0.0
    t_pre, t_post = 1.0, 1.0
    motion = scripted_motion(ax, angle, dist, duration, t_pre, t_post, ramp=ramp)
    f0 = cfg.controller["grasp_force"]
    pivot = modality == "pivoting" or about_pivot
    ev = [(0.0, "grasp", f0), (0.5, "slip_avoidance", 0.0)]
    if pivot:
        ev.append((t_pre - 0.1, "pivot", 0.0))
    log = cfg.make_sim(obj, seed=seed, **true_overrides).run(cfg.make_controller(obj), motion, ev,
                                           t_pre + duration + t_post, theta0, f0)
    m = log["t"] >= t_pre
    dev = np.abs(log["theta_vertical"] if pivot else log["theta"] - theta0)[m]
    return log, float(dev.max()), pivot


def _agree(speed, mean, mx):
    lo, hi = TARGET["mean"]
    return int(lo <= mean <= hi) + int(mx < TARGET["max"])


def run(args) -> int:
    from ..grasping import GripperConfig, plot_run
    from ..knowledge import KnowledgeBase
    if not (isinstance(args.repetitions, int) and args.repetitions >= 1):
        raise ValueError(f"--repetitions: must be an integer >= 1 (got {args.repetitions})")
    true_mu = getattr(args, "true_mu", None)
    if true_mu is not None and not (0 < true_mu <= 10):
        raise ValueError(f"--true-mu: must be in (0, 10] (got {true_mu})")
    ramp = getattr(args, "ramp", None)
    if ramp is not None and not (0 < ramp <= MAX_RAMP):
        raise ValueError(f"--ramp: must be in (0, {MAX_RAMP:g}] s (got {ramp})")
    obj = KnowledgeBase.default()[args.object]
    cfg = GripperConfig.default()
    out = Path(args.out or f"results/{NAME}")
    out.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(args.seed)
    ov = {} if getattr(args, "shear_modulus", None) is None else {"pad_shear_modulus": args.shear_modulus}
    if true_mu is not None:
        ov["mu"] = true_mu
    rows, summary, agree = [], {}, 0
    G = ov.get("pad_shear_modulus", cfg.contact["shear_modulus"])
    mu_true = ov.get("mu", obj.mu)
    print(f"object {obj.name} (mu {obj.mu}, true mu {mu_true}), modality {args.modality}, "
          f"{args.repetitions} repetitions, initial angle in {INITIAL_ANGLE} rad, "
          f"pad shear modulus {G:g} Pa, "
          f"{'minimum-jerk' if ramp is None else f'trapezoidal ({ramp:g} s ramps)'} tool motions")
    print(f"{'speed':6s} {'motion':12s} {'deviation per repetition [rad]':34s} {'dropped':>8s}")
    for speed, T in SPEEDS.items():
        devs = []
        for axis, kind in MOTIONS:
            rep = []
            for r in range(args.repetitions):
                th0 = float(rng.uniform(*INITIAL_ANGLE))
                log, dev, pivot = run_motion(obj, cfg, axis, kind, T, th0, args.modality,
                                             args.seed + r, ramp, **ov)
                rep.append(dev)
                rows.append({"speed": speed, "motion": f"{kind} {axis}", "repetition": r,
                             "theta0": th0, "deviation": dev, "pivoting": pivot,
                             "dropped": bool(log["dropped"])})
                if not args.no_plots and r == 0:
                    plot_run(log, out / f"{speed}_{kind}_{axis}.png", f"{speed}: {kind} {axis}")
            devs += rep
            dropped = any(x["dropped"] for x in rows[-args.repetitions:])
            print(f"{speed:6s} {kind + ' ' + axis:12s} {' '.join(f'{d:.3f}' for d in rep):34s} "
                  f"{str(dropped):>8s}")
        d = np.array(devs)
        summary[speed] = {"mean": float(d.mean()), "max": float(d.max()),
                          "paper_mean": PAPER[speed][0], "paper_max": PAPER[speed][1]}
        agree += _agree(speed, d.mean(), d.max())
    print(f"\n{'':6s} {'mean (sim / paper)':>22s} {'agree':>6s} {'max (sim / paper)':>22s} "
          f"{'agree':>6s}")
    lo, hi = TARGET["mean"]
    for speed, s in summary.items():
        ok_mean, ok_max = lo <= s["mean"] <= hi, s["max"] < TARGET["max"]
        print(f"{speed:6s} {s['mean']:10.3f} / {s['paper_mean']:.3f}  {'yes' if ok_mean else 'NO':>6s} "
              f"{s['max']:12.3f} / {s['paper_max']:.3f}  {'yes' if ok_max else 'NO':>6s}")
    n_drop = sum(r["dropped"] for r in rows)
    print(f"agreement: {agree}/4 cells in the target band (mean {TARGET['mean'][0]}-"
          f"{TARGET['mean'][1]} rad, max < {TARGET['max']} rad); drops: {n_drop}")
    result = {"object": obj.name, "modality": args.modality, "shear_modulus": G,
              "true_mu": mu_true, "ramp": ramp, "rows": rows,
              "summary": summary,
              "agreement": agree, "cells": 4, "drops": n_drop}
    (out / "stability.json").write_text(json.dumps(result, indent=2))
    print(f"wrote {out / 'stability.json'}")
    if not args.no_plots:
        from ..views.figures import stability_figure
        print("figure: " + ", ".join(str(f) for f in stability_figure(result, out).files))
    return 1 if n_drop else 0
