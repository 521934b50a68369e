"""A planned pick-and-place executed by the grasp controller in the object-in-fingers simulator."""
import json
import math

import numpy as np
import pytest

import pivotplan as pp
from pivotplan.cli import main
from pivotplan.execute import _hermite, simulate_plan


@pytest.fixture(scope="module")
def desk_plan():
    planner = pp.Planner(pp.RobotModel.default(), pp.Scene.builtin("desk", height=0.72))
    plan = planner.plan_pick_and_place("E")
    assert plan.success, plan.reason
    return plan


def test_hermite_interpolates_the_samples_a_line_and_a_quadratic_between_interior_nodes():
    # _hermite takes the tangents from np.gradient: second-order central differences, exact
    # for a quadratic at the interior nodes even on an uneven grid, first-order one-sided at
    # the two end nodes. A cubic Hermite segment with exact end values and tangents reproduces
    # any cubic, so between interior nodes the interpolant of t^2 is t^2 itself.
    t = np.array([0.0, 0.4, 1.0, 1.5, 2.5, 2.8])
    q = np.stack([t**2, 3 * t - 1], axis=1)
    np.testing.assert_allclose(_hermite(t, q, t), q, atol=1e-12)
    ts = np.linspace(0.0, 2.8, 57)
    # the linear column is reproduced exactly everywhere (its tangents are exact)
    np.testing.assert_allclose(_hermite(t, q, ts)[:, 1], 3 * ts - 1, atol=1e-12)
    inner = np.linspace(t[1], t[-2], 53)  # [0.4, 2.5]: three uneven intervals
    np.testing.assert_allclose(_hermite(t, q, inner)[:, 0], inner**2, atol=1e-12)


def test_the_desk_plan_holds_the_object_in_simulation(desk_plan):
    rep = simulate_plan(desk_plan)
    assert not rep.dropped and math.isnan(rep.drop_time)
    # held: the object did not slide out, and while slipping avoidance held it, it stayed
    # close to where the plan had it relative to the fingers
    # the slide stays short of E's top edge, 25 mm from the grasp point (shape centre 0.06 m
    # below it, height 0.17 m): the pads are still on the object
    assert rep.max_slip < 0.025
    assert rep.max_relative_error < 0.1
    # it simulated the whole held part of the plan plus the settling second
    phases = {p["name"]: p for p in desk_plan.phases}
    held = phases["release"]["t_start"] - phases["grasp"]["t_end"]
    assert rep.duration == pytest.approx(held + 1.0, abs=0.02)


def test_an_overestimated_friction_drops_the_object(desk_plan):
    # the controller assumes the knowledge base's mu (0.5 for E); the real one is 5x lower
    rep = simulate_plan(desk_plan, true_mu=0.1)
    assert rep.dropped
    # it goes already while the grasp settles (times count from the start of the motion)
    assert -1.0 <= rep.drop_time < rep.duration


def test_simulate_refuses_a_failed_plan():
    planner = pp.Planner(pp.RobotModel.default(), pp.Scene.builtin("desk", height=1.31))
    plan = planner.plan_pick_and_place("E", start_angle=0.0, goal_angle=0.0)
    assert not plan.success
    with pytest.raises(ValueError, match="failed"):
        simulate_plan(plan)


def test_demo_runs_the_main_job(tmp_path, capsys):
    assert main(["demo", "--objects", "C", "--out", str(tmp_path), "--no-view"]) == 0
    out = capsys.readouterr().out
    assert "C: floor_3 -> layer_0.93: ok" in out and "held" in out
    data = json.loads((tmp_path / "trajectories.json").read_text())
    assert len(data) == 1 and data[0]["success"]
    jt = data[0]["trajectory"]
    assert jt["joint_names"][-1] == "pivot_joint"
    times = [p["time_from_start"] for p in jt["points"]]
    assert times == sorted(times) and len(jt["points"][0]["positions"]) == 10
    sims = json.loads((tmp_path / "execution.json").read_text())
    assert sims["C"]["dropped"] is False
