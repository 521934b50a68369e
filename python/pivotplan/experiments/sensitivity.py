"""Section IV-D: sensitivity to the friction coefficient. Object B (true mu 0.9) pivoted with an
assumed mu swept low (the paper: 0.25 still failed); object D (true mu 0.72) held through a fast
motion with an assumed mu swept high (the paper: 0.85 made it slip out). Reports where each task
starts to fail."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

NAME = "sensitivity"
HELP = "Section IV-D: sweep the assumed mu for pivoting (B) and holding (D)"


def add_arguments(parser) -> None:
    parser.add_argument("--out", default=None, help="output directory (default results/sensitivity)")
    parser.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    parser.add_argument("--pivot-tolerance", type=float, default=0.35,
                        help="pivoting fails if the object leaves the vertical by more [rad]")
    parser.add_argument("--hold-tolerance", type=float, default=0.1,
                        help="holding fails on a drop or a rotation in the fingers above [rad]")


def pivot_trial(obj, cfg, mu):
    from ..grasping import scripted_motion
    motion = scripted_motion([1, 0, 0], np.pi / 2, 0.0, 2.0, 1.0, 1.0)
    ctrl = cfg.make_controller(obj, mu=mu)
    ev = [(0.0, "grasp", 5.0), (0.5, "slip_avoidance", 0), (0.9, "pivot", 0),
          (3.2, "slip_avoidance", 0)]
    log = cfg.make_sim(obj).run(ctrl, motion, ev, 4.0, 0.0, 5.0)
    m = (log["t"] > 1.0) & (log["t"] < 3.2)
    return log, float(np.abs(log["theta_vertical"][m]).max())


def hold_trial(obj, cfg, mu):
    from ..grasping import scripted_motion
    motion = scripted_motion([0, 0, 1], 0.0, -0.3, 0.8, 1.0, 1.0)  # fast lift (along -z_T)
    ctrl = cfg.make_controller(obj, mu=mu)
    ev = [(0.0, "grasp", 5.0), (0.5, "slip_avoidance", 0)]
    log = cfg.make_sim(obj).run(ctrl, motion, ev, 2.8, 0.0, 5.0)
    return log, float(np.abs(log["theta"]).max())


def run(args) -> int:
    from ..grasping import GripperConfig, plot_run
    from ..knowledge import KnowledgeBase
    kb, cfg = KnowledgeBase.default(), GripperConfig.default()
    out = Path(args.out or f"results/{NAME}")
    out.mkdir(parents=True, exist_ok=True)
    B, D = kb["B"], kb["D"]
    res = {"pivot_B": [], "hold_D": []}
    print(f"pivoting B (true mu {B.mu}): assumed mu, max deviation from vertical, ok")
    for mu in [0.15, 0.2, 0.25, 0.3, 0.4, 0.5, 0.7, 0.9]:
        log, dev = pivot_trial(B, cfg, mu)
        ok = dev <= args.pivot_tolerance and not log["dropped"]
        res["pivot_B"].append({"mu": mu, "max_dev": dev, "dropped": bool(log["dropped"]), "ok": ok})
        print(f"  mu {mu:4.2f}  dev {dev:6.3f} rad  {'ok' if ok else 'FAIL'}")
        if not args.no_plots and mu in (0.25, 0.9):
            plot_run(log, out / f"pivot_B_mu{mu:.2f}.png", f"B pivoted, assumed mu {mu}")
    print(f"holding D (true mu {D.mu}): assumed mu, max rotation in the fingers, dropped, ok")
    for mu in [0.72, 0.85, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0]:
        log, dev = hold_trial(D, cfg, mu)
        ok = dev <= args.hold_tolerance and not log["dropped"]
        res["hold_D"].append({"mu": mu, "max_rot": dev, "dropped": bool(log["dropped"]), "ok": ok})
        print(f"  mu {mu:4.2f}  rot {dev:6.3f} rad  dropped {str(log['dropped']):5s}  {'ok' if ok else 'FAIL'}")
        if not args.no_plots and mu in (0.85, 2.0):
            plot_run(log, out / f"hold_D_mu{mu:.2f}.png", f"D held, assumed mu {mu}")
    fail_b = [r["mu"] for r in res["pivot_B"] if not r["ok"]]
    fail_d = [r["mu"] for r in res["hold_D"] if not r["ok"]]
    res["pivot_fails_at_or_below"] = max(fail_b) if fail_b else None
    res["hold_fails_at_or_above"] = min(fail_d) if fail_d else None
    print(f"pivoting B fails for assumed mu <= {res['pivot_fails_at_or_below']} (paper: 0.25 failed)")
    print(f"holding D fails for assumed mu >= {res['hold_fails_at_or_above']} (paper: 0.85 slipped)")
    (out / "sensitivity.json").write_text(json.dumps(res, indent=2))
    print(f"wrote {out / 'sensitivity.json'}")
    return 0
