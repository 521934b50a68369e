"""Simulator through Python: gripper.yaml schema, a pose-only (finite-difference) motion versus
the analytic one, pivoting and estimation recovering the true values."""
import math

import numpy as np
import pytest

import pivotplan as pp
from pivotplan._yaml import SchemaError
from pivotplan.grasping import GripperConfig, scripted_motion
from pivotplan.knowledge import KnowledgeBase


def test_gripper_yaml_loads_and_schema_names_bad_field(tmp_path):
    cfg = GripperConfig.default()
    assert cfg.controller["safety_gain"] == pytest.approx(1.1)
    text = (pp.data_path("gripper.yaml")).read_text().replace("gamma: 0.28", "gamma: 1.28")
    bad = tmp_path / "g.yaml"
    bad.write_text(text)
    with pytest.raises(SchemaError, match=r"pads\[0\]\.gamma"):
        GripperConfig.load(bad)
    bad.write_text((pp.data_path("gripper.yaml")).read_text().replace("stiffness: 3000.0", "stiffness: -3"))
    with pytest.raises(SchemaError, match="gripper.stiffness"):
        GripperConfig.load(bad)


def test_motion_from_poses_matches_analytic_derivatives():
    m = scripted_motion([1, 0, 0], math.pi / 2, 0.0, 2.0, 0.5, 0.5, n=801)
    ts = np.linspace(0, 3.0, 801)
    poses = [m.sample(t)["X_WT"] for t in ts]
    fd = pp.ToolMotion(list(ts), poses)  # velocities/accelerations by finite differences
    for t in (0.9, 1.5, 2.1):
        a, b = m.sample(t), fd.sample(t)
        assert np.allclose(a["w_WT"], b["w_WT"], atol=2e-3)
        assert np.allclose(a["dw_WT"], b["dw_WT"], atol=2e-2)


def test_pivoting_through_finite_difference_motion_keeps_object_hanging():
    kb, cfg = KnowledgeBase.default(), GripperConfig.default()
    obj = kb["B"]
    m = scripted_motion([1, 0, 0], math.pi / 2, 0.0, 3.0, 1.0, 1.0)
    ts = np.linspace(0, 5.0, 1001)
    motion = pp.ToolMotion(list(ts), [m.sample(t)["X_WT"] for t in ts])  # like a planned path
    f0 = cfg.controller["grasp_force"]
    events = [(0.0, "grasp", f0), (0.5, "slip_avoidance", 0), (0.9, "pivot", 0),
              (4.2, "slip_avoidance", 0)]
    log, ref = (cfg.make_sim(obj).run(cfg.make_controller(obj), mo, events, 5.0, 0.0, f0)
                for mo in (motion, m))
    assert not log["dropped"] and not ref["dropped"]
    # The same run driven by the analytic motion. The pose-only motion differs from it only by
    # its finite-difference error: the same poses at the samples, the angular velocity off by
    # at most w_err (about 2e-5 rad/s with 5 ms samples), which over the 3 s turn moves the
    # fingers, and so the object that follows them, by at most 3 s * w_err < 1e-4 rad (the
    # acceleration error, up to 4e-3 rad/s^2, lasts only the few ms where the minimum-jerk
    # profile starts and stops).
    fine = np.linspace(0.0, 5.0, 2001)
    w_err = max(np.abs(m.sample(t)["w_WT"] - motion.sample(t)["w_WT"]).max() for t in fine)
    assert 3.0 * w_err < 1e-4, w_err
    np.testing.assert_array_equal(log["mode"], ref["mode"])
    for k in ("theta", "theta_vertical", "tool_angle"):
        np.testing.assert_allclose(log[k], ref[k], rtol=0, atol=1e-4, err_msg=k)
    # Physically: the fingers turned by 90 degrees, the object stayed near the vertical: its
    # deviation is bounded by the friction-limited equilibrium (with the dynamic lag)
    assert log["tool_angle"][-1] == pytest.approx(math.pi / 2, abs=1e-3)
    assert abs(log["theta_vertical"][-1]) < 0.3
    assert log["theta"][-1] == pytest.approx(-math.pi / 2, abs=0.3)
    piv = log["mode"] == int(pp._core.GraspMode.Pivoting)
    assert piv.any()
    # while pivoting, the command tracks fn_GP (after its ramp), never fn_SA
    assert np.all(log["force_cmd"][piv] >= log["fn_gp"][piv] - 1e-9)


@pytest.mark.parametrize("name", ["B", "D"])
def test_estimation_recovers_mu_and_cog_within_5_percent(name):
    from pivotplan.experiments.estimation import estimate_cog, estimate_mu
    obj, cfg = KnowledgeBase.default()[name], GripperConfig.default()
    mu, _ = estimate_mu(obj, cfg)
    assert mu == pytest.approx(obj.mu, rel=0.05)
    cog, mass = estimate_cog(obj, cfg)
    assert cog[1] == pytest.approx(obj.p_OCog[2], rel=0.05)
    assert abs(cog[0]) < 0.05 * obj.p_OCog[2]
    assert mass == pytest.approx(obj.mass, rel=0.05)


def test_experiments_registered_and_stability_runs(tmp_path):
    from pivotplan.experiments import EXPERIMENTS
    assert {"stability", "sensitivity", "estimation"} <= set(EXPERIMENTS)
    from pivotplan.experiments import stability
    log, dev, pivot = stability.run_motion(KnowledgeBase.default()["D"], GripperConfig.default(),
                                           "y", "translate", 1.2, 0.03, modality="switch")
    assert not pivot and not log["dropped"]
    assert dev < 0.05  # slipping avoidance holds the object in the fingers


def test_sensitivity_reproduces_the_papers_findings_but_d_at_085():
    # Section IV-D of the paper: B (true mu 0.9) fails to pivot with an assumed 0.25 and pivots
    # with 0.35; D (true mu 0.72) holds with a 5 % overestimate and slips out with 0.85.
    from pivotplan.experiments import sensitivity
    kb, cfg = KnowledgeBase.default(), GripperConfig.default()
    _, _, end_025 = sensitivity.pivot_trial(kb["B"], cfg, 0.25)
    _, _, end_035 = sensitivity.pivot_trial(kb["B"], cfg, 0.35)
    assert end_025 > 0.3 > end_035
    log, _ = sensitivity.hold_trial(kb["D"], cfg, 0.72 * 1.05)
    assert not log["dropped"]
    # The finding lost with the pads' stiction (static / kinetic 1.25, the rubber range): at
    # 0.85 D gets 1.1 * 0.72 / 0.85 = 0.93 of the kinetic need, breaks away in the lift's
    # acceleration, sticks again in its deceleration (the pads' viscous term keeps the slide
    # short) and, stuck, needs only 0.93 / 1.25 of its static capacity: it stays. It slips out
    # above 1.1 * 1.25 * 0.72 = 0.99 (at 1.0), and at 0.85 with a ratio below 0.85 / (1.1 * 0.72)
    # = 1.07, where the paper's finding comes back.
    ratio = cfg.contact["static_ratio"]
    assert cfg.controller["safety_gain"] * ratio * 0.72 > 0.85
    log, _ = sensitivity.hold_trial(kb["D"], cfg, 0.85)
    assert not log["dropped"]
    log, _ = sensitivity.hold_trial(kb["D"], cfg, 1.0)
    assert log["dropped"]
    log, _ = sensitivity.hold_trial(kb["D"], cfg, 0.85, static_ratio=1.05)
    assert log["dropped"]
