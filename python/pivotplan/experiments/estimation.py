"""Estimation procedures the paper assumes, validated in the simulator:
- friction coefficient by rubbing: a known, held normal force and a tool acceleration along the
  CoG line (no torque) that grows until the object slips; mu = the peak of ft/fn per finger
  (smoothed) at slip onset;
- CoG offset from the grasp point: firm grasp, the tool held at several angles about the pivot
  axis; the measured torsional moment is c x F for the measured tangential load F, a linear
  least-squares problem in (c_y, c_z); the mass is |F| / g."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

NAME = "estimation"
HELP = "estimate mu (rubbing) and the CoG (orientations) in the simulator"


def add_arguments(parser) -> None:
    parser.add_argument("--object", default="B")
    parser.add_argument("--out", default=None, help="output directory (default results/estimation)")
    from .._args import integer
    parser.add_argument("--seed", type=integer(0), default=1)


def estimate_mu(obj, cfg, seed=1, hold_force=None):
    """Returns (mu_est, log). The grasp force (sum over the pads) is held at hold_force [N]
    (default 3 m g: the object sticks at rest for mu >= 1/3); the tangential load grows until
    the object breaks away. The Coulomb (kinetic) mu is the pad ratio ft / fn just after the
    break: where the ratio drops from its static peak (the pads' stiction; or, without one, where
    the simulator's slide passes 0.2 mm, which with elastic pads includes their shear), a line
    through the next 8 samples (16 ms at 500 Hz) is evaluated at the break. The line takes out
    the pads' viscous share, which grows with the sliding speed after the break."""
    hold_force = 3.0 * obj.mass * 9.81 if hold_force is None else hold_force
    from .. import _core
    from ..grasping import top_grasp_pose
    X0 = top_grasp_pose()
    t = np.linspace(0.0, 4.0, 801)
    # acceleration along +z_T (down, away from the grasp) grows linearly from t = 1 s: the
    # tangential load m (g - a) ... upward motion along -z_T loads the pads with m (g + a)
    a_mag = np.clip(t - 1.0, 0, None) * 8.0  # [m/s^2]
    ax_W = X0[:3, :3] @ np.array([0, 0, -1.0])
    vel = np.cumsum(a_mag) * (t[1] - t[0])
    pos = np.cumsum(vel) * (t[1] - t[0])
    X = []
    for p in pos:
        M = X0.copy()
        M[:3, 3] = X0[:3, 3] + ax_W * p
        X.append(M)
    motion = _core.ToolMotion(list(t), X, np.outer(a_mag, ax_W), np.zeros((len(t), 3)),
                              np.zeros((len(t), 3)))
    ctrl = cfg.make_controller(obj)
    log = cfg.make_sim(obj, seed=seed).run(ctrl, motion, [(0.0, "grasp", hold_force)], 4.0, 0.0,
                                           hold_force)
    ratios = [np.hypot(w[:, 1], w[:, 2]) / np.maximum(np.abs(w[:, 0]), 1e-6)
              for w in (log["wrench0"], log["wrench1"])]
    mean = 0.5 * (ratios[0] + ratios[1])
    # the drop is searched up to a gross slide of 2 mm (the elastic pads shear by a fraction of
    # a millimetre before the break, so the slide alone does not mark it)
    slide = int(np.argmax(log["slip"] > 2e-3))
    peak = np.maximum.accumulate(mean[:slide + 1])
    drop = np.flatnonzero(mean[1:slide + 1] < 0.95 * peak[:-1])
    brk = int(drop[0]) + 1 if drop.size else int(np.argmax(log["slip"] > 2e-4))  # after the break
    k = np.arange(brk, brk + 8)
    est = [np.polyval(np.polyfit(k, r[k], 1), brk - 0.5) for r in ratios]
    return float(np.median(est)), log


def estimate_cog(obj, cfg, seed=1, angles=(-0.3, -0.15, 0.15, 0.3), hold=30.0):
    """Returns ((c_y, c_z), mass_est)."""
    from .. import _core
    from ..grasping import top_grasp_pose
    X0 = top_grasp_pose()
    rows, rhs, masses = [], [], []
    for ang in angles:
        M = X0.copy()
        c, s = np.cos(ang), np.sin(ang)
        M[:3, :3] = X0[:3, :3] @ np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
        ctrl = cfg.make_controller(obj)
        log = cfg.make_sim(obj, seed=seed).run(ctrl, _core.ToolMotion([0.0], [M]),
                                               [(0.0, "grasp", hold)], 2.0, 0.0, hold)
        m = log["t"] > 1.0
        W = log["wrench0"][m] + log["wrench1"][m]
        Fy, Fz, tau = W[:, 1].mean(), W[:, 2].mean(), W[:, 3].mean()
        rows.append([Fz, -Fy])      # tau = c_y F_z - c_z F_y
        rhs.append(tau)
        masses.append(np.hypot(Fy, Fz) / 9.81)
    sol, *_ = np.linalg.lstsq(np.array(rows), np.array(rhs), rcond=None)
    return sol, float(np.mean(masses))


def run(args) -> int:
    from ..grasping import GripperConfig
    from ..knowledge import KnowledgeBase
    obj = KnowledgeBase.default()[args.object]
    cfg = GripperConfig.default()
    out = Path(args.out or f"results/{NAME}")
    out.mkdir(parents=True, exist_ok=True)
    mu_est, _ = estimate_mu(obj, cfg, args.seed)
    cog_est, mass_est = estimate_cog(obj, cfg, args.seed)
    cy, cz = float(obj.p_OCog[1]), float(obj.p_OCog[2])
    res = {"object": obj.name, "mu_true": obj.mu, "mu_est": mu_est,
           "mu_err": abs(mu_est - obj.mu) / obj.mu,
           "cog_true": [cy, cz], "cog_est": [float(cog_est[0]), float(cog_est[1])],
           "cog_err": float(np.hypot(cog_est[0] - cy, cog_est[1] - cz) / np.linalg.norm(obj.p_OCog)),
           "mass_true": obj.mass, "mass_est": mass_est}
    print(f"{'quantity':10s} {'true':>10s} {'estimate':>10s} {'error':>8s}")
    print(f"{'mu':10s} {obj.mu:10.4f} {mu_est:10.4f} {100 * res['mu_err']:7.2f}%")
    print(f"{'cog z [m]':10s} {cz:10.4f} {cog_est[1]:10.4f} {100 * res['cog_err']:7.2f}%")
    print(f"{'mass [kg]':10s} {obj.mass:10.4f} {mass_est:10.4f} "
          f"{100 * abs(mass_est - obj.mass) / obj.mass:7.2f}%")
    (out / "estimation.json").write_text(json.dumps(res, indent=2))
    print(f"wrote {out / 'estimation.json'}")
    return 0 if res["mu_err"] < 0.05 and res["cog_err"] < 0.05 else 1
