"""The desk/shelf grid's replays (experiment --view): each cell in the world the grid planned in."""
from __future__ import annotations

import numpy as np
import pytest

import pivotplan as pp


def test_grid_replay_has_the_other_objects_at_their_pick_spots(tmp_path, monkeypatch):
    """run_grid plans each cell with all its objects standing at their pick spots: a cell's
    replay has the other objects there as obstacles (at the planning world's poses), and the
    cell's own object only as the body that moves."""
    pytest.importorskip("meshcat", reason="the replay needs the 'view' extra")
    from pivotplan.experiments import desk_shelf
    from pivotplan.scene import shape_dims, shape_kind
    from pivotplan.views import replay as replay_mod
    robot, world = pp.RobotModel.default(), pp.Scene.builtin("shelf")
    planner = pp.Planner(robot, world)
    for o in "ABCD":  # as run_grid: every object at its pick spot
        world.put(planner.knowledge[o], world.assignments[o][0])
    plans = {(o, "free", "free"): planner.plan_pick_and_place(o, start_angle=None,
                                                              goal_angle=None) for o in "ABCD"}
    drawn = []
    real = replay_mod.replay_scene
    monkeypatch.setattr(replay_mod, "replay_scene",
                        lambda *a, **k: drawn.append(real(*a, **k)) or drawn[-1])
    desk_shelf._write_replays(plans, "shelf", 0.72, tmp_path)
    assert sorted(p.name for p in tmp_path.glob("*.html")) == [f"{o}_free_free.html"
                                                               for o in "ABCD"]
    assert len(drawn) == 4
    for own, rs in zip("ABCD", drawn):
        static = {g.name: g for g in rs.obstacles}
        assert set(static) == {o.name for o in world.obstacles} - {own}  # furniture and others
        assert [g.body for g in rs.geometries if g.body.startswith("objects/")] == [
            f"objects/{own}"]
        for o in set("ABCD") - {own}:
            ob = world.obstacle(o)
            np.testing.assert_allclose(static[o].X_BS, ob.X_WS, rtol=0, atol=1e-12)
            assert (static[o].kind, static[o].dims) == (shape_kind(ob), shape_dims(ob))
