"""The views' plain data: plan records, pivoting intervals, command schedule, meshcat lowering."""
from __future__ import annotations

import numpy as np
import pytest

from pivotplan.views._data import Geometry, PlanRecord, command_schedule, schedule_source
from pivotplan.views.replay import _meshcat_objects, quaternion


def _record(events):
    t = np.arange(0.0, 10.01, 0.5)
    phases = [{"name": "open", "t_start": 0.0, "t_end": 1.0, "gripper": "open",
               "gripper_width": 0.1, "holding": False},
              {"name": "grasp", "t_start": 1.0, "t_end": 2.0, "gripper": "close",
               "gripper_width": 0.06, "holding": False},
              {"name": "transport", "t_start": 2.0, "t_end": 8.0, "gripper": "none",
               "gripper_width": 0.0, "holding": True},
              {"name": "release", "t_start": 8.0, "t_end": 10.0, "gripper": "release",
               "gripper_width": 0.1, "holding": False}]
    q = np.zeros((len(t), 2))
    return PlanRecord("X", True, "Success", "", "a", "b", 0.0, 0.0, ["j", "pivot_joint"], t, q,
                      q.copy(), phases, events)


def test_pivoting_intervals_from_switch_events():
    rec = _record([(2.0, "GripperPivoting"), (3.5, "SlippingAvoidance"), (6.0, "GripperPivoting")])
    assert rec.pivoting_intervals() == [(2.0, 3.5), (6.0, 8.0)]  # the last one ends with holding
    held = rec.holding()
    assert held[rec.t == 2.0].all() and not held[rec.t == 8.0].any()


def test_command_schedule_of_an_old_file_is_rebuilt_in_time_order():
    rec = _record([(2.0, "GripperPivoting"), (3.5, "SlippingAvoidance")])
    assert rec.commands is None and schedule_source(rec) == "phases"  # a file without commands
    cmds = [(c["t"], c["command"]) for c in command_schedule(rec, grasp_force=4.0)]
    # The pivot event at the instant the grasp closes replaces the default slip_avoidance.
    assert cmds == [(0.0, "open"), (1.0, "grasp"), (2.0, "pivot"), (3.5, "slip_avoidance"),
                    (8.0, "release")]
    assert command_schedule(rec, 4.0)[1]["force"] == 4.0


def test_command_schedule_is_the_plans_own_one_for_one():
    # A schedule the phase rebuild would never make (no slip_avoidance when the grasp closes, a
    # hold, a dynamic slipping avoidance): the views show it as it is.
    rec = _record([(2.0, "GripperPivoting")])
    rec.commands = [{"t": 0.0, "command": "open", "value": 0.0},
                    {"t": 1.0, "command": "grasp", "value": 6.5},
                    {"t": 1.5, "command": "hold", "value": 3.0},
                    {"t": 2.0, "command": "pivot", "value": 0.0},
                    {"t": 5.0, "command": "slip_avoidance_dynamic", "value": 0.0},
                    {"t": 8.0, "command": "release", "value": 0.0}]
    assert schedule_source(rec) == "plan"
    got = command_schedule(rec)
    assert [(c["t"], c["command"]) for c in got] == [(c["t"], c["command"]) for c in rec.commands]
    assert [c.get("force") for c in got] == [None, 6.5, 3.0, None, None, None]
    # widths from the gripper phases starting at the same instant
    assert [c.get("width") for c in got] == [0.1, 0.06, None, None, None, 0.1]
    assert command_schedule(rec, grasp_force=4.0)[1]["force"] == 4.0  # an explicit override


def _rot(q):
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


@pytest.mark.parametrize("seed", range(6))
def test_quaternion_of_random_rotations(seed):
    rng = np.random.default_rng(seed)
    Q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    R = Q * np.sign(np.linalg.det(Q))
    if seed == 5:
        R = np.diag([1.0, -1.0, -1.0])  # trace -1: the non-trace branches
    assert np.allclose(_rot(quaternion(R)), R, atol=1e-12)


def test_cylinder_and_capsule_lowered_along_z():
    cyl = Geometry("b", "c", "cylinder", (0.05, 0.4), np.eye(4))
    [(geom, X)] = _meshcat_objects(cyl)
    lowered = geom.lower({})
    assert lowered["type"] == "CylinderGeometry" and lowered["height"] == 0.4
    assert np.allclose(X[:3, :3] @ [0, 1, 0], [0, 0, 1])  # three.js y axis onto z_S
    cap = Geometry("b", "k", "capsule", (0.05, 0.4), np.eye(4))
    parts = _meshcat_objects(cap)
    assert [p[0].lower({})["type"] for p in parts] == ["CylinderGeometry", "SphereGeometry",
                                                       "SphereGeometry"]
    assert sorted(p[1][2, 3] for p in parts[1:]) == [-0.2, 0.2]


def test_a_plan_that_stopped_while_holding_holds_at_its_last_sample():
    rec = _record([])
    cut = rec.t <= 5.0                      # stopped during transport (a holding phase)
    rec.t, rec.q, rec.qd = rec.t[cut], rec.q[cut], rec.qd[cut]
    rec.phases = [dict(p) for p in rec.phases[:3]]
    rec.phases[2]["t_end"] = 5.0
    held = rec.holding()
    assert held[-1] and held[rec.t == 2.0].all() and not held[rec.t < 2.0].any()
    assert not _record([]).holding()[-1]    # a complete plan ends released


# -- the replay's object: the plan's own ---------------------------------------------------------
@pytest.fixture(scope="module")
def short_pack():
    """A plan of an "E" that is not the bundled one: a 0.06 x 0.09 x 0.12 m pack (the bundled E
    is 0.17 m high), planned standing at its pick spot; (robot, planning scene, object, plan)."""
    import pivotplan as pp
    from pivotplan.knowledge import KnowledgeBase, object_entry, object_from_entry
    entry = object_entry(KnowledgeBase.default()["E"])
    entry.update(shape={"type": "box", "size": [0.06, 0.09, 0.12]},
                 shape_center=[0.0, 0.0, 0.035], cog=[0.0, 0.0, 0.035])
    small = object_from_entry("E", entry, "test")
    robot, scene = pp.RobotModel.default(), pp.Scene.builtin("desk", height=0.72)
    scene.put(small, scene.assignments["E"][0])
    plan = pp.Planner(robot, scene, knowledge=KnowledgeBase({"E": small}, "test")) \
        .plan_pick_and_place("E")
    assert plan.success
    return robot, scene, small, plan


def _object_drawn(rs, name):
    g = [g for g in rs.geometries if g.body == f"objects/{name}"]
    assert len(g) == 1
    return g[0]


def test_replay_draws_the_plans_own_object_not_the_bundled_one(short_pack):
    """The replay's box is the plan's object (its size and X_OS), standing where the planning
    scene had it (scene.put's obstacle X_WS) until the grasp, to the grasp's tolerance."""
    import pivotplan as pp
    from pivotplan.views import replay_scene
    robot, scene, small, plan = short_pack
    rs = replay_scene([plan], robot, pp.Scene.builtin("desk", height=0.72))
    g = _object_drawn(rs, "E")
    assert g.kind == "box"
    np.testing.assert_allclose(g.dims, [0.06, 0.09, 0.12], rtol=0, atol=1e-12)
    np.testing.assert_allclose(g.X_BS, small.X_OS, rtol=0, atol=1e-12)
    X_WS = rs.poses["objects/E"][0] @ g.X_BS   # the box drawn at the first sample
    np.testing.assert_allclose(X_WS[:3, 3], np.asarray(scene.obstacle("E").X_WS)[:3, 3],
                               rtol=0, atol=2e-3)


def test_replay_of_a_file_takes_its_object_entry_else_the_knowledge_base(short_pack, tmp_path):
    """A trajectories entry's object_entry is the object drawn; an old entry without one is the
    knowledge base's object of its name, and one of an unknown name is an error naming it."""
    import json

    import pivotplan as pp
    from pivotplan.knowledge import KnowledgeBase
    from pivotplan.planner import write_trajectories
    from pivotplan.views import replay_scene
    robot, _, small, plan = short_pack
    write_trajectories(tmp_path / "t.json", [plan], scene="desk_0.72")
    entry = json.loads((tmp_path / "t.json").read_text())[0]
    desk = pp.Scene.builtin("desk", height=0.72)
    np.testing.assert_allclose(_object_drawn(replay_scene([entry], robot, desk), "E").dims,
                               [0.06, 0.09, 0.12], rtol=0, atol=1e-12)
    old = {k: v for k, v in entry.items() if k != "object_entry"}
    bundled = KnowledgeBase.default()["E"]
    np.testing.assert_allclose(_object_drawn(replay_scene([old], robot, desk), "E").dims,
                               list(bundled.shape.size), rtol=0, atol=1e-12)
    with pytest.raises(ValueError, match=r"replay: plan 0 \(X\): unknown object 'X'.*"
                                         r"no object_entry"):
        replay_scene([dict(old, object="X")], robot, desk)
