"""The 3D replay in a real browser: Debian's chromium, headless, driven by playwright.

Positions read back from the page's three.js scene are compared with the robot model's own
forward kinematics (an independent path: FK in C++, poses through JSON, quaternions and the
meshcat scene graph in the browser)."""
from __future__ import annotations

import io
import json
import os
import shutil
from pathlib import Path

import numpy as np
import pytest

import pivotplan as pp
from pivotplan.views import record_from_plan, write_replay

CHROMIUM = os.environ.get("PIVOTPLAN_CHROMIUM") or shutil.which("chromium") or \
    shutil.which("chromium-browser")
pytestmark = pytest.mark.skipif(
    CHROMIUM is None, reason="no chromium on PATH (Debian package 'chromium'; "
                             "scripts/install.sh --tests installs it)")
playwright_api = pytest.importorskip("playwright.sync_api",
                                     reason="playwright (the 'test' extra) is not installed")


@pytest.fixture(scope="module")
def shelf():
    robot = pp.RobotModel.default()
    scene = pp.Scene.builtin("shelf")
    planner = pp.Planner(robot, scene)
    plan = planner.plan_pick_and_place("C")
    assert plan.success
    failed = planner.plan_pick_and_place("A", start_angle=0.0, goal_angle=0.0)
    assert not failed.success and len(failed.trajectory) > 0
    return robot, scene, plan, failed


@pytest.fixture(scope="module")
def browser():
    with playwright_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM,
                              args=["--no-sandbox", "--use-gl=swiftshader",
                                    "--enable-unsafe-swiftshader"])
        yield b
        b.close()


class Page:
    """A loaded replay page with its console messages and requests."""

    def __init__(self, browser, path: Path):
        self.page = browser.new_page(viewport={"width": 1000, "height": 700})
        self.messages, self.requests = [], []
        self.page.on("console", lambda m: self.messages.append((m.type, m.text)))
        self.page.on("pageerror", lambda e: self.messages.append(("pageerror", str(e))))
        self.page.on("request", lambda r: self.requests.append(r.url))
        self.page.goto(path.resolve().as_uri())
        self.page.wait_for_function("window.pivotplan && window.pivotplan.ready", timeout=60000)

    def js(self, expr: str):
        return self.page.evaluate(expr)

    def errors(self):
        return [m for m in self.messages if m[0] in ("error", "pageerror")]


@pytest.fixture(scope="module")
def page(shelf, browser, tmp_path_factory):
    robot, scene, plan, _ = shelf
    path = write_replay(tmp_path_factory.mktemp("replay") / "c.html", [plan], robot, scene)
    p = Page(browser, path)
    yield p
    p.page.close()


def test_page_loads_offline_without_errors(page):
    assert page.errors() == []
    # Only the page itself was requested: the viewer and the data are inline.
    assert len(page.requests) == 1 and page.requests[0].startswith("file://")


def test_scene_holds_the_obstacles_robot_and_object(page, shelf):
    robot, scene, plan, _ = shelf
    assert sorted(page.js("window.pivotplan.sceneNames()")) == sorted(o.name for o in scene.obstacles)
    names = set(page.js("window.pivotplan.names()"))
    assert names == {f"robot/{f}" for f in robot.frames} | {"objects/C"}
    # Every collision geometry of the robot is drawn: one three.js mesh per box/cylinder.
    counts = page.js("window.pivotplan.meshCounts()")
    for frame in robot.frames:
        expected = sum(robot.frames[g.body] == frame for g in robot.collision_geometries)
        assert counts.get(f"robot/{frame}", 0) == expected, frame
    assert counts["objects/C"] == 1


def _held_model(robot, name):
    m = robot.copy()
    m.attach_object(pp.KnowledgeBase.default()[name])
    return m


def _opening(tr, t, default):
    """The pad distance [m] the latest gripper phase (open, close, release) commanded by t."""
    width = default
    for p in tr.phases:
        if p["gripper"] != "none" and p["t_start"] <= t + 1e-9:
            width = p["gripper_width"]
    return width


@pytest.mark.parametrize("fraction", [0.0, 0.31, 0.55, 1.0])
def test_slider_time_shows_the_samples_fk(page, shelf, fraction):
    robot, scene, plan, _ = shelf
    tr = plan.trajectory
    k = int(round(fraction * (len(tr) - 1)))
    state = page.js(f"window.pivotplan.setTime({float(tr.t[k])!r})")
    assert state["sample"] == k
    held = _held_model(robot, "C")
    held.gripper_opening = _opening(tr, tr.t[k], held.gripper_opening)
    q = tr.q[k]
    for link in ("wrist_3_link", "gripper_left_finger_link", "tool_frame", "shoulder_link"):
        got = np.array(page.js(f"window.pivotplan.worldPosition('robot/{link}')"))
        want = held.forward_kinematics(q, link)[:3, 3]
        assert np.abs(got - want).max() < 1e-6, link
    # The object hangs from the pivot joint while held (FK of the object frame).
    if tr.holding()[k]:
        got = np.array(page.js("window.pivotplan.worldPosition('objects/C')"))
        assert np.abs(got - held.forward_kinematics(q, "C")[:3, 3]).max() < 1e-6
        assert state["pivot_angle"] == pytest.approx(q[tr.column("pivot_joint")], abs=1e-12)
    owner = [p["name"] for p in tr.phases if p["t_start"] - 1e-9 <= tr.t[k] < p["t_end"] - 1e-9]
    assert state["phase"] == (owner[0] if owner else tr.phases[-1]["name"])


def test_object_stands_still_before_the_grasp_and_after_the_release(page, shelf):
    robot, scene, plan, _ = shelf
    tr = plan.trajectory
    held_idx = np.flatnonzero(tr.holding())
    model = _held_model(robot, "C")
    first = model.forward_kinematics(tr.q[held_idx[0]], "C")[:3, 3]
    last = model.forward_kinematics(tr.q[held_idx[-1]], "C")[:3, 3]
    page.js("window.pivotplan.setTime(0)")
    assert np.abs(np.array(page.js("window.pivotplan.worldPosition('objects/C')")) - first).max() < 1e-6
    page.js(f"window.pivotplan.setTime({float(tr.t[-1])})")
    assert np.abs(np.array(page.js("window.pivotplan.worldPosition('objects/C')")) - last).max() < 1e-6
    # It ends at its place spot: the planner's target there is the spot's grasp point 3 mm
    # above the layer (the place clearance, Planner._resolve). The lower phase ends when the
    # object is within position_tolerance of it; the last held sample is one step dt before,
    # when the proportional goal (velocity gain * error) still had at most 1 / (1 - gain dt)
    # times that error to cover. With gain dt < 1 the descent never overshoots: the object is
    # still above the target (layers are 0.33-0.38 m apart; the clearance is 3 mm).
    gains, dt = pp.PlannerOptions().gains, pp.PlannerOptions().dt
    assert gains.gain * dt < 1.0
    bound = gains.position_tolerance / (1.0 - gains.gain * dt)
    assert plan.place == scene.assignments["C"][1]
    target = scene.grasp_point(scene.spot(plan.place, "place"), pp.KnowledgeBase.default()["C"], 0.003)
    assert np.linalg.norm(last - target) < bound, (last, target, bound)
    assert last[2] - target[2] >= 0.0, (last, target)


def test_timeline_shows_phases_and_pivoting(page, shelf):
    _, _, plan, _ = shelf
    rec = record_from_plan(plan)
    n_phases = page.js("document.querySelectorAll('#pp-timeline .phase').length")
    assert n_phases == len(plan.phases)
    bands = page.js("document.querySelectorAll('#pp-timeline .pivoting').length")
    assert bands == len(rec.pivoting_intervals()) >= 1
    t_mid = sum(rec.pivoting_intervals()[0]) / 2
    assert page.js(f"window.pivotplan.setTime({t_mid})")["gripper_pivoting"] is True
    assert page.js("window.pivotplan.setTime(0.1)")["gripper_pivoting"] is False
    text = page.js("document.getElementById('pp-state').textContent")
    assert "phase open" in text and "object C" in text


def test_screenshot_is_not_blank(page, shelf):
    from PIL import Image
    _, _, plan, _ = shelf
    page.js(f"window.pivotplan.setTime({float(plan.trajectory.t[len(plan.trajectory) // 2])})")
    page.page.wait_for_timeout(300)
    img = np.asarray(Image.open(io.BytesIO(page.page.screenshot())).convert("RGB"), float)
    assert img.shape[:2] == (700, 1000)
    # The 3D view (above the control bar) has many colours and real contrast.
    view = img[:560]
    assert len(np.unique(view.reshape(-1, 3), axis=0)) > 200
    assert view.std() > 20


def test_failed_plan_shows_where_and_why_it_stopped(shelf, browser, tmp_path):
    robot, scene, plan, failed = shelf
    path = write_replay(tmp_path / "failed.html", [failed], robot, scene)
    p = Page(browser, path)
    try:
        assert p.errors() == []
        end = float(failed.trajectory.t[-1])
        state = p.js(f"window.pivotplan.setTime({end})")
        assert state["success"] is False and state["reason"] == failed.reason
        # It stopped while holding (insert): the object is still in the fingers there.
        tr = failed.trajectory
        assert [p for p in tr.phases if p["t_end"] >= end - 1e-9][0]["holding"]
        assert state["pivot_angle"] == pytest.approx(tr.q[-1, tr.column("pivot_joint")], abs=1e-12)
        got = np.array(p.js("window.pivotplan.worldPosition('objects/A')"))
        want = _held_model(robot, "A").forward_kinematics(tr.q[-1], "A")[:3, 3]
        assert np.abs(got - want).max() < 1e-6
        assert "STOPPED: " + failed.status in p.js("document.getElementById('pp-state').textContent")
        info = p.js("document.getElementById('pp-info').textContent")
        assert f"FAILED at t = {end:.2f} s" in info and failed.reason[:30] in info
        assert p.js("document.querySelectorAll('#pp-timeline .stop').length") == 1
    finally:
        p.page.close()


def test_plans_in_sequence_and_from_json(shelf, browser, tmp_path):
    """A list of plans from the trajectories JSON plays one after another; a plan that failed
    before moving (no samples) still appears."""
    from pivotplan.planner import write_trajectories
    robot, scene, plan, failed = shelf
    planner = pp.Planner(robot, scene)
    invalid = planner.plan_pick_and_place("D", start_angle=0.5, goal_angle=0.2)
    write_trajectories(tmp_path / "t.json", [plan, failed, invalid])
    entries = json.loads((tmp_path / "t.json").read_text())
    path = write_replay(tmp_path / "all.html", entries, robot, scene)
    p = Page(browser, path)
    try:
        assert p.errors() == []
        segs = p.js("window.pivotplan.segments")
        assert [s["object"] for s in segs] == ["C", "A", "D"]
        assert [s["success"] for s in segs] == [True, False, False]
        assert segs[1]["t_start"] == pytest.approx(plan.trajectory.t[-1] + 0.5)
        # Sample k of the second plan at its global time shows that plan's FK.
        k = len(failed.trajectory) // 2
        t = segs[1]["t_start"] + float(failed.trajectory.t[k])
        p.js(f"window.pivotplan.setTime({t!r})")
        got = np.array(p.js("window.pivotplan.worldPosition('robot/wrist_3_link')"))
        want = _held_model(robot, "A").forward_kinematics(failed.trajectory.q[k], "wrist_3_link")
        assert np.abs(got - want[:3, 3]).max() < 1e-6
        # C stays where it was placed while A is being planned.
        held = _held_model(robot, "C")
        idx = np.flatnonzero(plan.trajectory.holding())[-1]
        placed = held.forward_kinematics(plan.trajectory.q[idx], "C")[:3, 3]
        got = np.array(p.js("window.pivotplan.worldPosition('objects/C')"))
        assert np.abs(got - placed).max() < 1e-6
    finally:
        p.page.close()


def test_robot_mesh_geometry_is_drawn(shelf, browser, tmp_path):
    """A robot whose link carries a mesh: the mesh is inlined and drawn at the link."""
    robot, scene, plan, _ = shelf
    urdf = Path(robot.source).read_text()
    cube = pp.data_path("meshes/unit_cube.obj")
    start = urdf.index("<geometry>", urdf.index('<link name="base_link"'))
    end = urdf.index("</geometry>", start)
    urdf = (urdf[:start] + f'<geometry><mesh filename="{cube}" scale="0.6 0.5 0.4"/>'
            + urdf[end:])
    (tmp_path / "mesh_robot.urdf").write_text(urdf)
    mesh_robot = pp.RobotModel._load_default(str(tmp_path / "mesh_robot.urdf"))
    kinds = [g.shape.type.name for g in mesh_robot.collision_geometries]
    assert "Mesh" in kinds
    path = write_replay(tmp_path / "mesh.html", [plan], mesh_robot, scene)
    p = Page(browser, path)
    try:
        assert p.errors() == []
        counts = p.js("window.pivotplan.meshCounts()")
        assert counts["robot/base_link"] == 1
        # The drawn cube's bounding box is the scaled unit cube at the link.
        box = p.js("window.pivotplan.boundingBox('robot/base_link')")
        size = np.array(box[1]) - np.array(box[0])
        X = mesh_robot.forward_kinematics(plan.trajectory.q[0, :mesh_robot.dof], "base_link")
        assert np.allclose(size, np.abs(X[:3, :3]) @ np.array([0.6, 0.5, 0.4]), atol=1e-5)
        centre = (np.array(box[0]) + np.array(box[1])) / 2
        assert np.allclose(centre, X[:3, :3] @ [0, 0, 0.31] + X[:3, 3], atol=1e-5)
    finally:
        p.page.close()


def test_play_advances_and_pause_holds(page):
    page.js("window.pivotplan.setTime(0)")
    page.page.select_option("#pp-speed", "4")
    page.page.click("#pp-play")
    assert page.js("document.getElementById('pp-play').textContent") == "pause"
    page.page.wait_for_function("window.pivotplan.state().t > 1.0", timeout=60000)
    page.page.click("#pp-play")
    held = page.js("window.pivotplan.state().t")
    page.page.wait_for_timeout(300)
    assert page.js("window.pivotplan.state().t") == held
    # The slider follows the time (to its step).
    step = float(page.js("document.getElementById('pp-slider').step"))
    value = float(page.js("document.getElementById('pp-slider').value"))
    assert abs(value - held) <= step
