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


RAMP_RATE = 8.0     # [m/s^3] growth of the tool acceleration of the rubbing ramp
RAMP_TOP = 24.0     # [m/s^2] the first ramp's top; a ramp without a breakaway doubles it
SLIDE_SPEED = 0.01  # [m/s] the object slides on the pads (their elastic shear under the
                    # ramp is slower than 1 mm/s)
SLIDE_BREAK = 2e-3  # [m] gross slide (from where it began) that marks a breakaway
FIT_SAMPLES = 8     # samples after the break the kinetic ratio is fitted on


def breakaway_acceleration(obj, cfg, hold_force, mu) -> float:
    """Tool acceleration [m/s^2] along +z_T at which an object of friction coefficient mu,
    held with hold_force [N] (sum over the pads), breaks away: the load m (g + a) passes the
    static friction static_ratio mu hold_force (gripper config's contact section)."""
    return float(cfg.contact["static_ratio"]) * mu * hold_force / obj.mass - 9.81


def _rubbing(obj, cfg, seed, hold_force, top):
    """The simulator's log of one rubbing ramp: the tool acceleration [m/s^2] grows by
    RAMP_RATE from t = 1 s up to `top` at the end of the run."""
    from .. import _core
    from ..grasping import top_grasp_pose
    X0 = top_grasp_pose()
    duration = 1.0 + top / RAMP_RATE  # [s]
    t = np.linspace(0.0, duration, int(round(200 * duration)) + 1)
    # acceleration along +z_T (down, away from the grasp) grows linearly from t = 1 s: the
    # tangential load m (g - a) ... upward motion along -z_T loads the pads with m (g + a)
    a_mag = np.clip(t - 1.0, 0, None) * RAMP_RATE  # [m/s^2]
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
    return cfg.make_sim(obj, seed=seed).run(ctrl, motion, [(0.0, "grasp", hold_force)],
                                            float(t[-1]), 0.0, hold_force)


def _breakaway(log) -> tuple[int, int] | None:
    """(onset, slid): the first samples at which the object slides on the pads (faster than
    SLIDE_SPEED) and at which it has slid SLIDE_BREAK from there (FIT_SAMPLES samples follow
    it); None without such a breakaway (the slide of the elastic pads' shear
    alone can pass 2 mm at a high mu, so the slide does not mark it)."""
    slip = np.asarray(log["slip"], float)
    speed = np.diff(slip) / np.diff(np.asarray(log["t"], float))
    fast = np.flatnonzero(speed > SLIDE_SPEED)
    if not fast.size:
        return None
    onset = int(fast[0])
    slid = onset + np.flatnonzero(slip[onset:] > slip[onset] + SLIDE_BREAK)
    if not slid.size or slid[0] + FIT_SAMPLES > len(slip):
        return None
    return onset, int(slid[0])


def estimate_mu(obj, cfg, seed=1, hold_force=None, mu_max=None):
    """Returns (mu_est, log). The grasp force (sum over the pads) is held at hold_force [N]
    (default 3 m g: the object sticks at rest for mu >= 1/3); the tool acceleration grows until
    the object breaks away (slides SLIDE_BREAK on the pads). A ramp that ends before is run
    again with its top doubled, up to what breakaway needs at mu_max (default: the largest mu
    the knowledge base allows, knowledge.MAX_MU); RuntimeError if even that does not break it.
    The Coulomb (kinetic) mu is the pad ratio ft / fn just after the break: where the ratio
    drops from its static peak (the pads' stiction; or, without one, where the object starts
    sliding), a line through the next 8 samples (16 ms at 500 Hz) is evaluated at the break.
    The line takes out the pads' viscous share, which grows with the sliding speed after the
    break."""
    from ..knowledge import MAX_MU
    mu_max = MAX_MU if mu_max is None else mu_max
    hold_force = 3.0 * obj.mass * 9.81 if hold_force is None else hold_force
    largest = 1.1 * breakaway_acceleration(obj, cfg, hold_force, mu_max)  # [m/s^2]
    top = RAMP_TOP
    while (breakaway := _breakaway(log := _rubbing(obj, cfg, seed, hold_force, top))) is None:
        if top >= largest:
            raise RuntimeError(
                f"estimate_mu({obj.name}): no breakaway: the object did not slide "
                f"{SLIDE_BREAK * 1e3:g} mm under the largest load, a tool acceleration of "
                f"{top:.1f} m/s^2 with a hold force of {hold_force:.3g} N (breakaway at mu = "
                f"{mu_max:g} needs {largest / 1.1:.1f} m/s^2)")
        top = min(2.0 * top, largest)
    onset, slide = breakaway
    ratios = [np.hypot(w[:, 1], w[:, 2]) / np.maximum(np.abs(w[:, 0]), 1e-6)
              for w in (log["wrench0"], log["wrench1"])]
    mean = 0.5 * (ratios[0] + ratios[1])
    # the drop is searched up to the breakaway's slide
    peak = np.maximum.accumulate(mean[:slide + 1])
    drop = np.flatnonzero(mean[1:slide + 1] < 0.95 * peak[:-1])
    brk = int(drop[0]) + 1 if drop.size else onset + 1  # the first sample after the break
    k = np.arange(brk, brk + FIT_SAMPLES)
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
