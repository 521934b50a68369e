"""`pivotplan view`: a trajectories JSON in, a replay page out (no browser needed here)."""
from __future__ import annotations

import json
import re

import numpy as np
import pytest

import pivotplan as pp
from pivotplan.cli import main


@pytest.fixture(scope="module")
def traj_file(tmp_path_factory):
    from pivotplan.planner import write_trajectories
    robot, scene = pp.RobotModel.default(), pp.Scene.builtin("shelf")
    planner = pp.Planner(robot, scene)
    plans = [planner.plan_pick_and_place(n) for n in ("A", "B")]
    path = tmp_path_factory.mktemp("view") / "trajectories.json"
    write_trajectories(path, plans)
    return path, plans


def _page_data(html: str) -> dict:
    m = re.search(r'<script id="pp-data" type="application/json">(.*?)</script>', html, re.S)
    return json.loads(m.group(1))


def test_view_writes_one_page_with_both_plans_in_sequence(traj_file, capsys):
    path, plans = traj_file
    assert main(["view", str(path)]) == 0
    out = path.with_name("replay.html")
    assert f"replay: {out}" in capsys.readouterr().out
    html = out.read_text()
    assert "<script src=" not in html and "http://" not in html.replace("http://www.w3.org", "")
    data = _page_data(html)
    assert [s["object"] for s in data["segments"]] == ["A", "B"]
    ta, tb = plans[0].trajectory.t, plans[1].trajectory.t
    want = np.concatenate([ta, tb + ta[-1] + 0.5])
    assert np.allclose(data["t"], want, atol=1e-12)
    # The pivot angle shown is the planned one while held, none otherwise.
    held = plans[0].trajectory.holding()
    piv = np.array([np.nan if v is None else v for v in data["pivot_angle"][:len(ta)]])
    col = plans[0].trajectory.column("pivot_joint")
    assert np.allclose(piv[held], plans[0].trajectory.q[held, col])
    assert np.isnan(piv[~held]).all()


def test_view_each_writes_a_page_per_plan(traj_file, tmp_path):
    path, plans = traj_file
    assert main(["view", str(path), "--each", "--out", str(tmp_path)]) == 0
    assert sorted(p.name for p in tmp_path.glob("*.html")) == ["replay_0_A.html", "replay_1_B.html"]
    # Each page carries its own plan, alone: the one segment, its timeline from 0 and its
    # planned pivot angle while held (against the plan itself, not the JSON file).
    for i, plan in enumerate(plans):
        data = _page_data((tmp_path / f"replay_{i}_{plan.object}.html").read_text())
        tr = plan.trajectory
        assert [(s["object"], s["pick"], s["place"]) for s in data["segments"]] == [
            (plan.object, plan.pick, plan.place)]
        np.testing.assert_allclose(data["t"], tr.t, rtol=0, atol=1e-12)
        held = tr.holding()
        piv = np.array([np.nan if v is None else v for v in data["pivot_angle"]])
        assert np.allclose(piv[held], tr.q[held, tr.column("pivot_joint")])
        assert {name for name in data["bodies"] if name.startswith("objects/")} == {f"objects/{plan.object}"}


def test_view_bad_input_names_the_problem(tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps([{"object": "A", "success": True}]))
    assert main(["view", str(bad)]) == 2
    assert "missing field 'trajectory'" in capsys.readouterr().err
    assert main(["view", str(tmp_path / "none.json")]) == 2


def test_write_views_writes_replay_figures_and_exports(traj_file, tmp_path):
    from pivotplan.execute import simulate_plan
    from pivotplan.views import write_views
    _, plans = traj_file
    robot, scene = pp.RobotModel.default(), pp.Scene.builtin("shelf")
    reports = {"B": simulate_plan(plans[1], robot)}
    out = write_views(tmp_path, plans, robot, scene, reports)
    assert out["replay"] == [tmp_path / "replay.html"] and out["replay"][0].stat().st_size > 1e6
    assert sorted(f.name for f in out["figures"]) == sorted(
        f"plan_B_{k}.{e}" for k in ("pivot_velocity", "grasp_force", "finger_wrench", "angle")
        for e in ("png", "svg"))
    assert sorted(f.name for f in out["ros"]) == sorted(
        f"{i}_{o}{s}" for i, o in enumerate("AB") for s in (".ros.json", ".csv", ".commands.csv"))
    assert all(f.is_file() for fs in out.values() for f in fs)


def test_view_takes_scene_and_robot_from_the_file(traj_file, tmp_path):
    """A file that names its scene (here the desk, by its bundled name) is replayed in it."""
    path, _ = traj_file
    entries = json.loads(path.read_text())
    wrapped = tmp_path / "wrapped.json"
    wrapped.write_text(json.dumps({"scene": "desk_0.72", "plans": entries}))
    assert main(["view", str(wrapped), "--out", str(tmp_path / "r.html")]) == 0
    html = (tmp_path / "r.html").read_text()
    assert _page_data(html)["scene"] == pp.scene.bundled_scene("desk_0.72").name


def test_experiment_grid_replays_one_page_per_cell(tmp_path):
    """experiment desk|shelf --view: one self-contained replay per planned cell, named after the
    object and the cell's angles."""
    from pivotplan.experiments.desk_shelf import _write_replays
    scene = pp.Scene.builtin("desk", height=0.72)
    planner = pp.Planner(pp.RobotModel.default(), scene)
    scene.put(planner.knowledge["E"], "floor_3")
    plans = {("E", "0", "free"): planner.plan_pick_and_place("E", start_angle=0.0),
             ("E", "pi/2", "pi/2"): planner.plan_pick_and_place("E", start_angle=1.5708,
                                                                goal_angle=1.5708)}
    _write_replays(plans, "desk", 0.72, tmp_path)
    pages = sorted(p.name for p in tmp_path.glob("*.html"))
    assert pages == sorted(["E_0_free.html", "E_pi_2_pi_2.html"])
    html = (tmp_path / "E_0_free.html").read_text()
    assert "pivotplan replay: desk_0.72 (E)" in html  # the page's title: its scene and object


def test_view_of_an_object_only_the_file_knows(traj_file, tmp_path):
    """A plan of an object that is not in the bundled knowledge base replays from the file's own
    object_entry: the page has that object's body."""
    path, _ = traj_file
    entries = json.loads(path.read_text())
    entries[0]["object"] = "X"
    own = tmp_path / "own.json"
    own.write_text(json.dumps(entries[:1]))
    assert main(["view", str(own), "--out", str(tmp_path / "own.html")]) == 0
    data = _page_data((tmp_path / "own.html").read_text())
    assert [s["object"] for s in data["segments"]] == ["X"]
    assert {b for b in data["bodies"] if b.startswith("objects/")} == {"objects/X"}
