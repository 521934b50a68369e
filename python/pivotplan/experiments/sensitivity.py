"""Section IV-D: sensitivity to the friction coefficient, with the configured grasp parameters.
Object B (true mu 0.9) pivoted through 90 degrees with an assumed mu swept low (the paper: it
pivots for every assumed mu >= 0.35 and fails at 0.25); object D (true mu 0.72) held through a
fast lift and a still hold with an assumed mu swept high (the paper: it holds at 0.72 and at a
5 % overestimate, and slips out at 0.85). Each cell is printed beside the paper's finding with
a per-cell agreement count.

Pivoting fails when the object does not end hanging: its angle from the vertical at the end of
the pivoting window (the friction-limited residual; the viscous lag has decayed) exceeds
--pivot-tolerance. Holding fails when the object leaves the fingers."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

NAME = "sensitivity"
HELP = "Section IV-D: sweep the assumed mu for pivoting (B) and holding (D)"
PIVOT_MU = [0.25, 0.3, 0.35, 0.4, 0.5, 0.7, 0.9]
HOLD_MU = [0.72, 0.756, 0.8, 0.85, 1.0]
# the paper's findings per cell: True works, False fails, None not reported
PAPER_PIVOT = {0.25: False, 0.35: True, 0.4: True, 0.5: True, 0.7: True, 0.9: True}
PAPER_HOLD = {0.72: True, 0.756: True, 0.85: False}


def add_arguments(parser) -> None:
    from .._args import number
    parser.add_argument("--out", default=None, help="output directory (default results/sensitivity)")
    parser.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    parser.add_argument("--pivot-tolerance", type=number(0.0, lo_open=True), default=0.3,
                        help="pivoting fails if the object ends farther from the vertical [rad]")
    parser.add_argument("--viscous-translation", type=number(0.0), default=None,
                        help="override the pads' translational viscosity [N s/m] (physics sweep)")
    parser.add_argument("--static-ratio", type=number(1.0, 2.0), default=None,
                        help="override the static / kinetic friction ratio [-], in [1, 2]")
    parser.add_argument("--shear-modulus", type=number(0.0, 1e9), default=None,
                        help="override the pads' shear modulus [Pa] (0: rigid pads)")


def _overrides(args) -> dict:
    o = {}
    if getattr(args, "viscous_translation", None) is not None:
        o["viscous_translation"] = args.viscous_translation
    if getattr(args, "static_ratio", None) is not None:
        o["static_ratio"] = args.static_ratio
    if getattr(args, "shear_modulus", None) is not None:
        o["pad_shear_modulus"] = args.shear_modulus
    return o


def pivot_trial(obj, cfg, mu, **true_overrides):
    """90 degree pivot in 2 s; returns (log, max deviation, residual deviation [rad])."""
    from ..grasping import scripted_motion
    motion = scripted_motion([1, 0, 0], np.pi / 2, 0.0, 2.0, 1.0, 1.0)
    f0 = cfg.controller["grasp_force"]
    ev = [(0.0, "grasp", f0), (0.5, "slip_avoidance", 0), (0.9, "pivot", 0),
          (3.8, "slip_avoidance", 0)]
    log = cfg.make_sim(obj, **true_overrides).run(cfg.make_controller(obj, mu=mu), motion, ev,
                                                  4.0, 0.0, f0)
    m = (log["t"] > 1.0) & (log["t"] < 3.8)
    end = int(np.searchsorted(log["t"], 3.75))
    return log, float(np.abs(log["theta_vertical"][m]).max()), float(abs(log["theta_vertical"][end]))


def hold_trial(obj, cfg, mu, **true_overrides):
    """Fast lift (0.3 m along -z_T in 0.8 s) and 2 s still; returns (log, max slide [m])."""
    from ..grasping import scripted_motion
    motion = scripted_motion([0, 0, 1], 0.0, -0.3, 0.8, 1.0, 2.0)
    f0 = cfg.controller["grasp_force"]
    ev = [(0.0, "grasp", f0), (0.5, "slip_avoidance", 0)]
    log = cfg.make_sim(obj, **true_overrides).run(cfg.make_controller(obj, mu=mu), motion, ev,
                                                  3.8, 0.0, f0)
    return log, float(log["slip"].max())


def _mark(paper, ok):
    if paper is None:
        return "-", 0, 0
    return ("works" if paper else "fails"), int(paper == ok), 1


def run(args) -> int:
    from ..grasping import GripperConfig, plot_run
    from ..knowledge import KnowledgeBase
    tol = args.pivot_tolerance
    if not (tol > 0 and math.isfinite(tol)):
        raise ValueError(f"--pivot-tolerance: must be > 0 and finite (got {tol})")
    kb, cfg = KnowledgeBase.default(), GripperConfig.default()
    out = Path(args.out or f"results/{NAME}")
    out.mkdir(parents=True, exist_ok=True)
    ov = _overrides(args)
    B, D = kb["B"], kb["D"]
    res = {"grasp_force": cfg.controller["grasp_force"], "overrides": ov, "pivot_B": [],
           "hold_D": []}
    agree = cells = 0
    print(f"pivoting B (true mu {B.mu}), grasp force {cfg.controller['grasp_force']} N")
    print(f"  {'mu':>5s} {'max dev':>8s} {'end dev':>8s} {'slide':>7s}  {'sim':5s} {'paper':5s} agree")
    for mu in PIVOT_MU:
        log, dev, end = pivot_trial(B, cfg, mu, **ov)
        ok = end <= args.pivot_tolerance and not log["dropped"]
        paper, a, c = _mark(PAPER_PIVOT.get(mu), ok)
        agree, cells = agree + a, cells + c
        res["pivot_B"].append({"mu": mu, "max_dev": dev, "end_dev": end,
                               "max_slide": float(log["slip"].max()),
                               "dropped": bool(log["dropped"]), "ok": ok, "paper": paper})
        print(f"  {mu:5.3f} {dev:8.3f} {end:8.3f} {1000 * log['slip'].max():5.1f}mm  "
              f"{'works' if ok else 'fails':5s} {paper:5s} {'yes' if a else ('' if not c else 'NO')}")
        if not args.no_plots and mu in (0.25, 0.9):
            plot_run(log, out / f"pivot_B_mu{mu:.2f}.png", f"B pivoted, assumed mu {mu}")
    print(f"holding D (true mu {D.mu}) through a fast lift")
    print(f"  {'mu':>5s} {'slide':>7s} {'dropped':>8s}  {'sim':5s} {'paper':5s} agree")
    for mu in HOLD_MU:
        log, slide = hold_trial(D, cfg, mu, **ov)
        ok = not log["dropped"]
        paper, a, c = _mark(PAPER_HOLD.get(mu), ok)
        agree, cells = agree + a, cells + c
        res["hold_D"].append({"mu": mu, "max_slide": slide, "dropped": bool(log["dropped"]),
                              "ok": ok, "paper": paper})
        print(f"  {mu:5.3f} {1000 * slide:5.1f}mm {str(log['dropped']):>8s}  "
              f"{'holds' if ok else 'slips':5s} {paper:5s} {'yes' if a else ('' if not c else 'NO')}")
        if not args.no_plots and mu in (0.756, 0.85):
            plot_run(log, out / f"hold_D_mu{mu:.3f}.png", f"D held, assumed mu {mu}")
    res["agreement"], res["cells"] = agree, cells
    print(f"agreement with the paper: {agree}/{cells} cells")
    (out / "sensitivity.json").write_text(json.dumps(res, indent=2))
    print(f"wrote {out / 'sensitivity.json'}")
    if not args.no_plots:
        from ..views.figures import sensitivity_figure
        print("figure: " + ", ".join(str(f) for f in sensitivity_figure(res, out).files))
    return 0
