"""Table I by the paper's protocol: why its slow mean stays near the hand-placed angle. In the
motions whose load has no moment about the pivot axis (rotation about y_T / z_T, translation
along x_T) the object, pivoting or not, keeps its hand-placed angle whatever the pads'
stiffness; only the turn about x_T and the translation along y_T swing it, and softer pads
swing it further."""
import dataclasses

import pytest

from pivotplan.experiments import stability
from pivotplan.grasping import GripperConfig
from pivotplan.knowledge import KnowledgeBase

TORQUE_FREE = [("y", "rotate"), ("z", "rotate"), ("x", "translate")]


@pytest.mark.parametrize("axis,kind", TORQUE_FREE)
@pytest.mark.parametrize("G", [0.0, 190000.0])
def test_torque_free_motions_keep_the_hand_placed_angle(axis, kind, G):
    obj, cfg = KnowledgeBase.default()["E"], GripperConfig.default()
    theta0 = 0.045
    log, dev, pivot = stability.run_motion(obj, cfg, axis, kind, 1.2, theta0, seed=3,
                                           pad_shear_modulus=G)
    assert pivot and not log["dropped"]
    # the deviation of the repetition is the placed angle: no moment about x_T to change it
    assert dev == pytest.approx(theta0, abs=0.15 * theta0)


def test_softer_pads_swing_the_object_further_in_the_pivot_axis_turn():
    # the turn about x_T: the object lags by the friction-limited torque, and a softer pad
    # adds its stick-slip twist on top (at both speeds, the same initial angle)
    obj, base = KnowledgeBase.default()["E"], GripperConfig.default()
    devs = []
    for G in (0.0, 190000.0, 20000.0):
        cfg = dataclasses.replace(base, contact={**base.contact, "shear_modulus": G})
        log, dev, _ = stability.run_motion(obj, cfg, "x", "rotate", 3.0, 0.0, seed=2)
        assert not log["dropped"]
        devs.append(dev)
    assert devs[0] <= devs[1] + 0.005 < devs[2]
    # friction-limited lag of the rigid pads: sin(dev) m g l >= the torsional friction's share
    assert 0.03 < devs[0] < 0.2


def _residual_torque(ls, F, W, mu, pad):
    """Torsional friction left to both pads at grasp force F [N] (each pad F / 2) when they carry
    the weight W [N] (half each): the limit surface's torque at the translational load [N m]."""
    ft_n = (W / 2) / (mu * F / 2)
    return 2.0 * ls.torque_at(ft_n) * ls.max_torque(F / 2, mu, pad["delta"], pad["gamma"])


@pytest.mark.parametrize("true_mu", [0.5, 0.9])
def test_more_torsional_friction_raises_only_the_pivot_axis_turn(true_mu):
    # `stability --true-mu`: a truer friction above the assumed one raises the torsional friction
    # left at the pivoting force. The slow turn about x_T then lags between the kinetic and the
    # static limit-surface torque (plus the viscous and inertial torques at the turn's peak rate)
    # over the gravity moment; a torque-free motion still keeps its hand-placed angle.
    import numpy as np
    from pivotplan._core import LimitSurface

    obj, base = KnowledgeBase.default()["E"], GripperConfig.default()
    cfg = dataclasses.replace(base, contact={**base.contact, "shear_modulus": 0.0})
    pad, c = cfg.pads[0], cfg.contact
    ls = LimitSurface(pad["k"])
    W = obj.mass * 9.81
    mgl = W * obj.p_OCog[2]
    log, dev, _ = stability.run_motion(obj, cfg, "x", "rotate", 3.0, 0.0, seed=2, mu=true_mu)
    assert not log["dropped"]
    t = np.asarray(log["t"])
    w = np.gradient(np.asarray(log["tool_angle"]), t)
    turning = np.abs(w) > 0.5 * np.abs(w).max()
    F = float(np.median(np.asarray(log["fn"])[turning]))
    assert W / obj.mu < F < 1.2 * W / obj.mu  # the pivoting force: the assumed torque-free minimum, gained
    w_peak = np.abs(w).max()
    a_peak = np.abs(np.gradient(w, t)).max()
    low = np.arcsin(_residual_torque(ls, F, W, true_mu, pad) / mgl)
    high = np.arcsin(min(1.0, (_residual_torque(ls, F, W, c["static_ratio"] * true_mu, pad)
                               + 2 * c["viscous_torsion"] * w_peak
                               + obj.inertia_grasp_point() * a_peak) / mgl))
    assert low < dev < high
    theta0 = 0.045
    log, dev_free, _ = stability.run_motion(obj, cfg, "y", "rotate", 3.0, theta0, seed=2, mu=true_mu)
    assert dev_free == pytest.approx(theta0, abs=0.15 * theta0)


def _first_swing_bounds(obj, cfg, F, dv, ramp):
    """The object's first swing after the tool's velocity changes by dv [m/s] within ramp [s]
    perpendicular to the pivot axis, starting at rest hanging: above by the frictionless
    physical pendulum (angular rate m l dv / J_p, energy into m g l (1 - cos A)); below with the
    largest friction torque the pads can give at grasp force F [N] (static, no tangential load)
    and the viscous torque at the initial rate, both acting through the ramp and the whole
    swing. Returns (low, high) [rad]."""
    import numpy as np
    from pivotplan._core import LimitSurface

    m, lever, J = obj.mass, obj.p_OCog[2], obj.inertia_grasp_point()
    mgl = m * 9.81 * lever
    pad, c = cfg.pads[0], cfg.contact
    tau_f = 2.0 * LimitSurface(pad["k"]).max_torque(F / 2, c["static_ratio"] * obj.mu,
                                                      pad["delta"], pad["gamma"])
    c_v = 2.0 * c["viscous_torsion"]
    w0 = m * lever * dv / J
    high = np.arccos(1.0 - J * w0**2 / (2.0 * mgl))
    w1 = (m * lever * dv - (tau_f + c_v * w0) * ramp) / J
    lo, hi = 0.0, high  # mgl (1 - cos A) + (tau_f + c_v w1) A = J w1^2 / 2, increasing in A
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        rest = mgl * (1 - np.cos(mid)) + (tau_f + c_v * w1) * mid - 0.5 * J * w1**2
        lo, hi = (mid, hi) if rest < 0 else (lo, mid)
    return lo, high


@pytest.mark.parametrize("ramp", [0.01, 0.03])
def test_a_velocity_step_swings_the_object_as_a_pendulum_with_friction(ramp):
    # `stability --ramp`: the fast translation along y_T with a trapezoidal profile: the first
    # swing (within one pendulum period of the start ramp) lies between the pendulum's with the
    # pads' largest friction and the frictionless one; along the pivot axis the same step has
    # no moment and the object keeps its hand-placed angle.
    import numpy as np

    obj, base = KnowledgeBase.default()["E"], GripperConfig.default()
    cfg = dataclasses.replace(base, contact={**base.contact, "shear_modulus": 0.0})
    T, dist, t_pre = 1.2, 0.25, 1.0
    log, _, _ = stability.run_motion(obj, cfg, "y", "translate", T, 0.0, seed=2, ramp=ramp)
    assert not log["dropped"]
    t = np.asarray(log["t"])
    period = 2 * np.pi * np.sqrt(obj.inertia_grasp_point() / (obj.mass * 9.81 * obj.p_OCog[2]))
    first = (t >= t_pre) & (t <= t_pre + period)
    assert t_pre + period < t_pre + T - ramp  # the swing ends before the stop ramp
    F = float(np.median(np.asarray(log["fn"])[first]))
    low, high = _first_swing_bounds(obj, cfg, F, dist / (T - ramp), ramp)
    assert low < np.abs(np.asarray(log["theta_vertical"])[first]).max() < high
    theta0 = 0.045
    log, dev, _ = stability.run_motion(obj, cfg, "x", "translate", T, theta0, seed=2, ramp=ramp)
    assert dev == pytest.approx(theta0, abs=0.15 * theta0)


def test_trapezoidal_motion_matches_its_closed_form():
    # scripted_motion(ramp=): plateau rate dist / (T - ramp), acceleration +-rate / ramp in the
    # ramps and 0 on the plateau; the analytic samples agree with finite differences of the poses
    import numpy as np
    from pivotplan.grasping import scripted_motion

    T, ramp, dist, angle, t_pre = 1.2, 0.1, 0.25, 0.6, 1.0
    tr = scripted_motion([0, 1, 0], 0.0, dist, T, t_pre, 1.0, ramp=ramp)
    rot = scripted_motion([1, 0, 0], angle, 0.0, T, t_pre, 1.0, ramp=ramp)
    def p(t):  # tool position [m]
        return tr.sample(t)["X_WT"][:3, 3]

    def q(t):  # tool angle about x_W [rad] (up to a constant)
        R = rot.sample(t)["X_WT"]
        return np.arctan2(R[2, 1], R[2, 2])

    ax_W = tr.sample(0.0)["X_WT"][:3, :3] @ np.array([0.0, 1.0, 0.0])
    assert np.allclose(p(t_pre + T + 0.5) - p(0.0), dist * ax_W, atol=1e-12)
    h = 1e-3
    for t, acc in [(t_pre + 0.5 * ramp, 1.0), (t_pre + 0.5 * T, 0.0), (t_pre + T - 0.5 * ramp, -1.0)]:
        v_fd = (p(t + h) - p(t - h)) / (2 * h)
        a_fd = (p(t + h) - 2 * p(t) + p(t - h)) / h**2
        s = tr.sample(t)
        assert np.allclose(s["a_WT"], a_fd, atol=1e-6 * dist / ramp**2)
        assert np.allclose(s["a_WT"], acc * dist / (T - ramp) / ramp * ax_W, atol=1e-9)
        if acc == 0.0:  # on the plateau
            assert np.allclose(v_fd, dist / (T - ramp) * ax_W, rtol=1e-6)
        w_fd = abs(q(t + h) - q(t - h)) / (2 * h)
        r = rot.sample(t)
        assert np.linalg.norm(r["w_WT"]) == pytest.approx(w_fd, rel=1e-5)
        assert np.linalg.norm(r["dw_WT"]) == pytest.approx(abs(acc) * angle / (T - ramp) / ramp,
                                                           rel=1e-9, abs=1e-9)
    for bad in (0.0, -0.1, 0.61, float("nan")):
        with pytest.raises(ValueError, match="ramp"):
            scripted_motion([0, 1, 0], 0.0, dist, T, t_pre, 1.0, ramp=bad)


@pytest.mark.parametrize("option,bad", [("--true-mu", 0.0), ("--true-mu", -0.5),
                                        ("--true-mu", float("nan")), ("--true-mu", 11.0),
                                        ("--ramp", 0.0), ("--ramp", 0.7), ("--ramp", float("nan"))])
def test_physics_sweep_options_out_of_range_are_refused_naming_the_option(option, bad, tmp_path,
                                                                          capsys):
    import argparse
    parser = argparse.ArgumentParser()
    stability.add_arguments(parser)
    out = tmp_path / "out"
    with pytest.raises(SystemExit):  # the option's type refuses it
        parser.parse_args([option, str(bad), "--out", str(out), "--no-plots"])
    assert f"argument {option}: must be" in capsys.readouterr().err
    # and run() itself, given the value another way (a Namespace made in code)
    args = parser.parse_args(["--out", str(out), "--no-plots"])
    setattr(args, option[2:].replace("-", "_"), bad)
    with pytest.raises(ValueError, match=option):
        stability.run(args)
    assert not out.exists()  # refused before anything is written
