"""Behavioural tests of the planner's Python face (pivotplan.Planner, plan_pick_and_place,
modality_switch, the JointTrajectory output, bad input).

Every successful plan here is re-checked independently of the planner: forward kinematics along
the trajectory with a RobotModel that carries the object only while it is held, exact FCL
distances (pp.CollisionWorld.pair_distance, which ignores any allowed-collision matrix) between
the robot / object geometry and the scene's obstacles, the verticality of the object's CoG
computed from FK, the phase sequence and the reported angles.
"""
from __future__ import annotations

import json
import math
import re

import numpy as np
import pytest

import pivotplan as pp
from pivotplan.planner import write_trajectories
from pivotplan.scene import Scene, Spot, make_obstacle, pose_matrix

PHASES = ["open", "approach", "move_in", "grasp", "lift", "transport", "insert", "lower",
          "release", "retreat"]
GRIPPER = {"open": "open", "grasp": "grasp", "release": "release"}
HELD = {"lift", "transport", "insert", "lower"}  # the fingers close and open in grasp and release
ATTACHED = HELD | {"grasp", "release"}  # the object is between the fingers
FINGERS = ("gripper_left_finger_link", "gripper_right_finger_link")
ANGLE_TOL = 0.02  # [rad], the verticality / angle target


# -- independent references ----------------------------------------------------------------------
def grasp_frame_ref(p, forward) -> np.ndarray:
    """The grasp frame O, from the header's definition: x_O = f x z_W, y_O = -f, z_O = -z_W."""
    z = np.array([0.0, 0.0, 1.0])
    f = np.asarray(forward, float).copy()
    f[2] = 0.0
    f /= np.linalg.norm(f)
    X = np.eye(4)
    X[:3, 0], X[:3, 1], X[:3, 2], X[:3, 3] = np.cross(f, z), -f, -z, p
    return X


def approach_angle_ref(R_WT, forward) -> float:
    """alpha: angle of z_T from the downward vertical, negative toward `forward` (the paper's
    sign: -pi/2 is a horizontal gripper pointing into the shelf)."""
    z_T = np.asarray(R_WT)[:3, 2]
    f = np.array([forward[0], forward[1], 0.0])
    f /= np.linalg.norm(f)
    return -math.atan2(float(z_T @ f), float(-z_T[2]))


def phase_of_samples(traj) -> list[str]:
    """Per sample, the phase it belongs to (boundary samples go to the later phase)."""
    out = []
    for t in traj.t:
        name = traj.phases[0]["name"]
        for p in traj.phases:
            if p["t_start"] <= t + 1e-9:
                name = p["name"]
        out.append(name)
    return out


def sample_at(traj, t) -> int:
    return int(np.argmin(np.abs(traj.t - t)))


def spot_geometry(planner, plan):
    """(grasp point, forward, support name) of the plan's pick and place spots."""
    scene, info = planner.scene, planner.knowledge[plan.object]
    pick = scene.spot(plan.pick, "pick")
    place = scene.spot(plan.place, "place")
    p_pick = scene.grasp_point(pick, info)
    p_place = scene.grasp_point(place, info, 0.003)
    return (p_pick, np.asarray(pick.forward, float), pick.surface,
            p_place, np.asarray(place.forward, float), place.surface)


def recheck(planner, plan):
    """Independent re-check of a successful pick-and-place plan (see the module docstring).
    Returns a dict of measured quantities for further asserts."""
    tr = plan.trajectory
    info = planner.knowledge[plan.object]
    robot = planner.model
    n_robot = robot.robot_dof
    assert tr.joint_names[:n_robot] == robot.joint_names
    assert tr.joint_names[-1] == "pivot_joint"
    geometry = spot_geometry(planner, plan)
    widths = _check_phases(tr, info)
    # three models: open gripper before the grasp, object attached while held, open after
    open_model = robot.copy()
    open_model.gripper_opening = widths["open"]
    held_model = robot.copy()
    held_model.attach_object(info)
    post_model = robot.copy()
    post_model.gripper_opening = widths["release"]
    phase = phase_of_samples(tr)
    held_idx = [i for i, ph in enumerate(phase) if ph in HELD]
    assert held_idx == list(range(held_idx[0], held_idx[-1] + 1))
    models = (open_model, held_model, post_model)
    min_d = _check_clearance(planner, tr, info, models, geometry, phase, held_idx)
    vert = _check_verticality(plan, tr, info, held_model, held_idx)
    a_s, a_g = _check_grasp_and_release(tr, robot, held_model, geometry, phase)
    return {"start_angle": a_s, "goal_angle": a_g, "min_distance": min_d,
            "verticality": vert, "held": np.array([ph in HELD for ph in phase])}


def _check_phases(tr, info) -> dict:
    """Phases: names, order, times, gripper commands, held flags; returns their widths."""
    names = [p["name"] for p in tr.phases]
    assert names == PHASES
    for a, b in zip(tr.phases, tr.phases[1:]):
        assert a["t_start"] < b["t_start"]
        assert a["t_end"] == pytest.approx(b["t_start"], abs=1e-9)
    assert tr.phases[0]["t_start"] == pytest.approx(tr.t[0])
    assert tr.phases[-1]["t_end"] == pytest.approx(tr.t[-1])
    for p in tr.phases:
        assert p["gripper"] == GRIPPER.get(p["name"], "none"), p
        assert p["holding"] == (p["name"] in HELD), p
    widths = {p["name"]: p["gripper_width"] for p in tr.phases}
    assert widths["grasp"] == pytest.approx(info.width)
    assert widths["open"] > info.width and widths["release"] > info.width
    assert np.all(np.diff(tr.t) > 0)
    assert np.all(np.isfinite(tr.q)) and np.all(np.isfinite(tr.qd))
    return widths


def _check_clearance(planner, tr, info, models, geometry, phase, held_idx) -> float:
    """No penetration at any sample, bar the planner's ignore rules; the object placed where
    asked. Returns the smallest distance [m]."""
    open_model, held_model, post_model = models
    p_pick, f_pick, pick_support, p_place, f_place, place_support = geometry
    n_robot = planner.model.robot_dof
    # the object: standing at the pick before, at its final held pose after
    X_obj_pick = grasp_frame_ref(p_pick, f_pick) @ info.X_OS
    X_WO_last = held_model.forward_kinematics(tr.q[held_idx[-1]], info.name)
    X_obj_place = X_WO_last @ info.X_OS
    # it was placed where asked, in the grasp frame asked (object vertical, closing axis kept)
    X_WO_goal = grasp_frame_ref(p_place, f_place)
    assert np.linalg.norm(X_WO_last[:3, 3] - X_WO_goal[:3, 3]) < 5e-3
    assert np.allclose(X_WO_last[:3, :3], X_WO_goal[:3, :3], atol=0.03)

    def world(model, extra):
        w = pp.CollisionWorld(model)
        env = {}
        for o in planner.scene.obstacles:  # furniture and the other items standing in it
            if o.name != info.name:
                env[o.name] = w.add_environment_object(o.name, o.shape, o.X_WS)
        if extra is not None:
            env[info.name] = w.add_environment_object(info.name, info.shape, extra)
        return w, env

    worlds = {"pre": world(open_model, X_obj_pick), "held": world(held_model, None),
              "post": world(post_model, X_obj_place)}
    # the planner's ignore rules: fingers may touch the object while moving in / out, the held
    # object may touch its support while grasped and lifted at the pick, lowered and released at
    # the place
    allowed = {"move_in": (FINGERS, info.name), "retreat": (FINGERS, info.name),
               "grasp": ((info.name,), pick_support), "lift": ((info.name,), pick_support),
               "lower": ((info.name,), place_support),
               "release": ((info.name,), place_support)}
    min_d = math.inf
    worst = None
    for i, ph in enumerate(phase):
        key = "held" if ph in ATTACHED else ("pre" if PHASES.index(ph) < 3 else "post")
        w, env = worlds[key]
        q = tr.q[i] if key == "held" else tr.q[i, :n_robot]
        for g in range(w.num_robot_geometries):
            body = w.geometry_body(g)
            for name, e in env.items():
                rule = allowed.get(ph)
                if rule and body in rule[0] and name == rule[1]:
                    continue
                d = w.pair_distance(q, g, e).distance
                if d < min_d:
                    min_d, worst = d, (i, ph, w.geometry_names[g], name)
    assert min_d >= 0.0, f"penetration {min_d:.4f} m at sample/phase/pair {worst}"
    # the held object against the robot's own links, bar the gripper holding it
    w, _ = worlds["held"]
    obj = w.geometry_index(info.name)
    gripper = {"gripper_base_link", *FINGERS, "tool0", "wrist_3_link"}
    arm = [g for g in range(w.num_robot_geometries)
           if g != obj and w.geometry_body(g) not in gripper]
    assert len(arm) >= 8
    for i in held_idx:
        for g in arm:
            d = w.pair_distance(tr.q[i], g, obj).distance
            assert d >= 0.0, (i, phase[i], w.geometry_names[g], d)

    return min_d


def _check_verticality(plan, tr, info, held_model, held_idx) -> float:
    """The object hangs vertical while held: the CoG straight below the grasp point."""
    vert = []
    for i in held_idx:
        X = held_model.forward_kinematics(tr.q[i], info.name)
        c = X[:3, :3] @ np.asarray(info.p_OCog, float)
        vert.append(math.acos(np.clip(-c[2] / np.linalg.norm(c), -1, 1)))
    assert max(vert) < ANGLE_TOL, f"verticality error {max(vert):.4f} rad"
    assert plan.max_verticality_error == pytest.approx(max(vert), abs=5e-3)

    return max(vert)


def _check_grasp_and_release(tr, robot, held_model, geometry, phase):
    """The angles at the grasp and at the release, from the tool frame; the tool at the grasp
    point; the robot still while the gripper closes and opens. Returns (alpha_s, alpha_g)."""
    p_pick, f_pick, _, _, f_place, _ = geometry
    n_robot = robot.robot_dof
    i_grasp = sample_at(tr, tr.phases[PHASES.index("grasp")]["t_start"])
    i_release = sample_at(tr, tr.phases[PHASES.index("release")]["t_start"])
    R_grasp = robot.forward_kinematics(tr.q[i_grasp, :n_robot], robot.tip)[:3, :3]
    R_release = held_model.forward_kinematics(tr.q[i_release], robot.tip)[:3, :3]
    a_s, a_g = approach_angle_ref(R_grasp, f_pick), approach_angle_ref(R_release, f_place)
    assert pp._core.approach_angle(R_grasp, f_pick) == pytest.approx(a_s, abs=1e-12)
    # the tool is where the object's grasp point is, the closing axis along x_O
    X_T = robot.forward_kinematics(tr.q[i_grasp, :n_robot], robot.tip)
    assert np.linalg.norm(X_T[:3, 3] - p_pick) < 5e-3
    assert abs(X_T[:3, 0] @ grasp_frame_ref(p_pick, f_pick)[:3, 0]) > 0.999
    # the pivot joint stands still while the gripper closes and opens
    for ph in ("grasp", "release"):
        idx = [i for i, p in enumerate(phase) if p == ph]
        assert np.ptp(tr.q[idx, -1]) == 0.0 and np.ptp(tr.q[idx, :n_robot], axis=0).max() == 0.0
    return a_s, a_g


# -- fixtures ------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def robot_model():
    return pp.RobotModel.default()


def planner_with_items(robot_model, scene, options=None):
    """A planner whose scene has each assigned object standing at its pick spot."""
    planner = pp.Planner(robot_model, scene, options=options)
    for name, (pick, _) in scene.assignments.items():
        scene.put(planner.knowledge[name], pick)
    return planner


@pytest.fixture(scope="module")
def desk72(robot_model):
    return planner_with_items(robot_model, pp.Scene.builtin("desk", height=0.72))


@pytest.fixture(scope="module")
def desk131(robot_model):
    return planner_with_items(robot_model, pp.Scene.builtin("desk", height=1.31))


@pytest.fixture(scope="module")
def free_plan(desk72):
    plan = desk72.plan_pick_and_place("E")
    assert plan.success, plan.reason
    return plan


def _over_acceleration(planner, traj) -> np.ndarray:
    """Per step and joint: |velocity change| / (acceleration limit * dt), the velocities by
    finite differences of the samples (an independent look at what the planner bounds)."""
    lim = planner.options.limits
    base = set(planner.model.base_joints)
    a = np.array([lim.max_base_acceleration if n in base else lim.max_acceleration
                  for n in traj.joint_names])
    q, t = np.asarray(traj.q), np.asarray(traj.t)
    v = np.diff(q, axis=0) / np.diff(t)[:, None]
    return np.abs(np.diff(v, axis=0)) / (a * planner.options.dt)


def test_plans_keep_the_acceleration_limits_braking_and_across_motions(desk72, free_plan):
    # Before, a step could brake to 0 at once and each motion began from rest whatever the last
    # one ended with: the desk plan changed the base's velocity 2.5 times faster than allowed.
    assert free_plan.core.hard_stops == 0
    ratio = _over_acceleration(desk72, free_plan.trajectory)
    assert ratio.max() <= 1 + 1e-6, f"{ratio.max():.3f} x the limit"
    assert ratio.max() > 0.9  # the limit binds: the test sees it


@pytest.fixture(scope="module")
def free_check(desk72, free_plan):
    return recheck(desk72, free_plan)


# -- pick and place ------------------------------------------------------------------------------
def test_free_angles_desk_072_passes_the_independent_recheck(desk72, free_plan, free_check):
    assert free_plan.status == "Success" and free_plan.reason == ""
    assert free_plan.start_angle_free and free_plan.goal_angle_free
    assert free_plan.pick == "floor_3" and free_plan.place == "desk"  # the scene's assignment
    assert free_plan.planning_time > 0
    assert free_check["min_distance"] >= 0.0
    # the planner's own verified distance is not above what the exact re-check finds...
    # (it checks more pairs: self-collision too) and positive
    assert 0.0 < free_plan.min_distance <= free_check["min_distance"] + 1e-6


def test_free_angles_reported_equal_the_tool_frame_angles(free_plan, free_check):
    assert free_plan.start_angle == pytest.approx(free_check["start_angle"], abs=1e-6)
    assert free_plan.goal_angle == pytest.approx(free_check["goal_angle"], abs=1e-6)
    # free means chosen: here the planner pivots the object between the two
    assert abs(free_plan.goal_angle - free_plan.start_angle) > 0.1


def test_planning_is_a_pure_function_of_scene_and_request(desk72, free_plan):
    """The same request, five times and interleaved with other requests, gives the same plan
    bit for bit, and the scene is not touched by planning."""
    world = desk72.scene.world
    version, before = world.version, [(o.name, o.X_WS.copy()) for o in world.obstacles]
    plans = []
    for k in range(5):
        plans.append(desk72.plan_pick_and_place("E"))
        other = desk72.plan_pick_and_place("E", start_angle=0.0, goal_angle=math.pi / 4 * k % 1)
        assert other.trajectory.q.shape[1] == free_plan.trajectory.q.shape[1]
    for p in plans:
        assert p.success
        np.testing.assert_array_equal(p.trajectory.q, free_plan.trajectory.q)
        np.testing.assert_array_equal(p.trajectory.qd, free_plan.trajectory.qd)
        assert p.start_angle == free_plan.start_angle and p.goal_angle == free_plan.goal_angle
        assert [(e.t, e.command) for e in p.commands] == \
            [(e.t, e.command) for e in free_plan.commands]
    assert world.version == version
    after = [(o.name, o.X_WS) for o in world.obstacles]
    assert [n for n, _ in before] == [n for n, _ in after]
    for (_, a), (_, b) in zip(before, after):
        np.testing.assert_array_equal(a, b)


def test_scene_apply_moves_the_object_and_the_robot(robot_model):
    """scene.apply(plan) is the one change: E leaves the floor, stands on the desk where the
    plan released it, and the robot is at the plan's last configuration; planning again from
    there starts at that configuration."""
    planner = planner_with_items(robot_model, pp.Scene.builtin("desk", height=0.72))
    scene = planner.scene
    E = planner.knowledge["E"]
    X_pick = scene.obstacle("E").X_WS.copy()
    plan = planner.plan_pick_and_place("E")
    assert plan.success, plan.reason
    scene.apply(plan)
    X_place = scene.obstacle("E").X_WS
    assert X_place[2, 3] > X_pick[2, 3] + 0.5  # from the floor onto the 0.72 m desk
    # where the plan's held object ended (FK of the held model at the release), independently
    held = robot_model.copy()
    held.attach_object(E)
    release = next(p for p in plan.phases if p["name"] == "release")
    k = int(np.argmin(np.abs(plan.trajectory.t - release["t_start"])))
    X_WO = held.forward_kinematics(plan.trajectory.q[k], E.name)
    np.testing.assert_allclose(X_place, X_WO @ E.X_OS, atol=1e-9)
    n = robot_model.robot_dof
    np.testing.assert_allclose(planner.q, plan.trajectory.q[-1, :n], atol=1e-12)
    # the bottom of the placed box rests on the desk top (0.72 m) within the 3 mm clearance
    assert X_place[2, 3] - E.extent()[2] / 2 == pytest.approx(0.72 + 0.003, abs=3e-3)
    # planning again starts at that configuration (E is picked where it stands now, on the
    # desk: floor_3 is empty, and its obstacle is no longer the object there)
    X_WO_now = X_place @ np.linalg.inv(E.X_OS)
    back = scene.grasp_point(scene.spot("floor_3", "pick"), E, 0.003)
    again = planner.plan_pick_and_place("E", pick=X_WO_now[:3, 3], place=back)
    np.testing.assert_allclose(again.trajectory.q[0, :n], plan.trajectory.q[-1, :n])


@pytest.mark.parametrize("a_s,a_g", [(math.pi / 4, -math.pi / 4), (0.0, math.pi / 4),
                                     (-math.pi / 4, 0.0)])
def test_fixed_angles_are_held(desk72, a_s, a_g):
    plan = desk72.plan_pick_and_place("E", start_angle=a_s, goal_angle=a_g)
    assert plan.success, plan.reason
    assert not plan.start_angle_free and not plan.goal_angle_free
    check = recheck(desk72, plan)
    assert check["start_angle"] == pytest.approx(a_s, abs=ANGLE_TOL)
    assert check["goal_angle"] == pytest.approx(a_g, abs=ANGLE_TOL)
    assert plan.start_angle == pytest.approx(check["start_angle"], abs=1e-6)
    assert plan.goal_angle == pytest.approx(check["goal_angle"], abs=1e-6)


@pytest.fixture(scope="module")
def shelf(robot_model):
    return planner_with_items(robot_model, pp.Scene.builtin("shelf"))


@pytest.mark.parametrize("obj,layer", [("A", 0.2), ("B", 0.6), ("C", 0.93), ("D", 1.31)])
def test_shelf_free_angles_pass_the_independent_recheck(shelf, obj, layer):
    plan = shelf.plan_pick_and_place(obj)
    assert plan.success, plan.reason
    assert plan.place == f"layer_{layer:.2f}"
    check = recheck(shelf, plan)
    assert plan.start_angle == pytest.approx(check["start_angle"], abs=1e-6)
    assert plan.goal_angle == pytest.approx(check["goal_angle"], abs=1e-6)


@pytest.mark.parametrize("a", [0.0, math.pi / 4, -math.pi / 4])  # pi/2 fails at the floor pick anywhere
def test_desk_131_equal_fixed_angles_have_no_solution(desk131, desk72, a):
    plan = desk131.plan_pick_and_place("E", start_angle=a, goal_angle=a)
    assert not plan.success
    assert plan.status != "Success"
    assert plan.reason
    assert plan.switch_events == []
    # It is the high desk that defeats it: the pick went through, the place did not ...
    failed = [m["name"] for m in plan.motions if m["status"] != "Success"]
    assert failed and failed[0] in ("transport", "insert", "lower"), plan.reason
    # ... and the same request onto the 0.72 m desk succeeds.
    low = desk72.plan_pick_and_place("E", start_angle=a, goal_angle=a)
    assert low.success, low.reason


def test_desk_131_free_goal_angle_has_a_solution(desk131):
    plan = desk131.plan_pick_and_place("E", start_angle=0.0, goal_angle=None)
    assert plan.success, plan.reason
    check = recheck(desk131, plan)
    assert check["start_angle"] == pytest.approx(0.0, abs=ANGLE_TOL)
    assert plan.goal_angle == pytest.approx(check["goal_angle"], abs=1e-6)
    # the chosen goal angle is not the start angle: that (equal fixed) case has no solution
    assert abs(plan.goal_angle) > math.pi / 4


@pytest.mark.parametrize("a", [0.0, math.pi / 4])
def test_no_pivoting_baseline_keeps_the_pivot_joint_constant(desk72, a):
    plan = desk72.plan_pick_and_place("E", start_angle=a, goal_angle=a, lock_pivot=True)
    assert plan.success, plan.reason
    check = recheck(desk72, plan)
    piv = plan.trajectory.q[check["held"], -1]
    assert np.ptp(piv) < 1e-9
    assert np.abs(plan.trajectory.qd[check["held"], -1]).max() < 1e-9
    # no pivoting: slipping avoidance only
    assert [e.command for e in plan.switch_events] == [pp.GraspCommand.SlipAvoidance]
    assert check["start_angle"] == pytest.approx(a, abs=ANGLE_TOL)
    assert check["goal_angle"] == pytest.approx(a, abs=ANGLE_TOL)



def test_a_held_object_further_off_vertical_than_allowed_fails_the_plan(robot_model, free_plan):
    # The desk plan's largest tilt, as the planner reports it; the same request planned with
    # the limit just above it is the same plan, and just below it no candidate passes.
    worst = free_plan.max_verticality_error
    assert 0 < worst < pp.PlannerOptions().max_verticality_error

    def replan(limit):
        options = pp.PlannerOptions()
        options.max_verticality_error = limit
        return planner_with_items(robot_model, pp.Scene.builtin("desk", height=0.72),
                                  options).plan_pick_and_place("E")

    above = replan(1.1 * worst)
    assert above.success, above.reason
    assert above.max_verticality_error == worst
    np.testing.assert_array_equal(above.trajectory.q, free_plan.trajectory.q)
    below = replan(0.9 * worst)
    assert not below.success and below.status == "NotVertical"
    tilt = float(re.search(r"hangs (\S+) rad off vertical", below.reason).group(1))
    assert tilt == pytest.approx(below.max_verticality_error, rel=1e-5)  # the reported worst
    assert f"PlannerOptions.max_verticality_error ({0.9 * worst:.6g} rad)" in below.reason
    with pytest.raises(ValueError, match="max_verticality_error"):
        options = pp.PlannerOptions()
        options.max_verticality_error = 0.0
        pp.Planner(robot_model, pp.Scene.builtin("desk", height=0.72), options=options)


@pytest.mark.parametrize("a_s,a_g", [(0.0, math.pi / 4), (None, None), (0.0, None)])
def test_lock_pivot_needs_equal_fixed_angles(desk72, a_s, a_g):
    with pytest.raises(ValueError, match="lock_pivot"):  # a malformed request is refused
        desk72.plan_pick_and_place("E", start_angle=a_s, goal_angle=a_g, lock_pivot=True)


def test_unreachable_place_is_a_failed_result(robot_model):
    base = pp.Scene.builtin("desk", height=0.72)
    tower = make_obstacle("tower", "box", (0.4, 0.4, 3.0), pose_matrix([2.6, -1.5, 1.5]))
    scene = Scene("tower", base.obstacles + [tower], base.pick_spots,
                  {"tower_top": Spot("tower_top", (2.6, -1.5), "tower", (1.0, 0.0, 0.0))})
    planner = pp.Planner(robot_model, scene)
    plan = planner.plan_pick_and_place("E", pick="floor_3", place="tower_top")
    assert not plan.success
    assert plan.status in {"Stuck", "MaxSteps", "Infeasible"}
    assert plan.reason
    assert plan.switch_events == []
    # a failed plan changes nothing and cannot be applied
    np.testing.assert_array_equal(planner.q, scene.default_q(robot_model))
    with pytest.raises(ValueError, match="failed"):
        scene.apply(plan)


def test_unknown_object_and_spot_and_nan_pose(desk72):
    with pytest.raises(KeyError, match="'Z'"):
        desk72.plan_pick_and_place("Z")
    with pytest.raises(KeyError, match="nonexistent"):
        pp.KnowledgeBase.default()["nonexistent"]
    with pytest.raises(ValueError, match="floor_99"):
        desk72.plan_pick_and_place("E", pick="floor_99")
    with pytest.raises(ValueError, match="shelf_top"):
        desk72.plan_pick_and_place("E", place="shelf_top")
    with pytest.raises(ValueError, match="pick"):
        desk72.plan_pick_and_place("E", pick=np.array([1.0, math.nan, 0.2]))
    X = np.eye(4)
    X[:3, 3] = [2.2, 0.0, 0.9]
    X[0, 3] = math.inf
    with pytest.raises(ValueError, match="place"):
        desk72.plan_pick_and_place("E", place=X)
    with pytest.raises(ValueError, match="start_angle"):
        desk72.plan_pick_and_place("E", start_angle=math.nan)
    with pytest.raises(ValueError):
        desk72.plan_pick_and_place("E", pick=np.zeros(5))


# -- modality switch -----------------------------------------------------------------------------
def test_switch_events_agree_with_the_pivot_velocity(free_plan, free_check):
    tr = free_plan.trajectory
    v = tr.qd[:, tr.column("pivot_joint")]
    events = pp.modality_switch(tr, 0.01)  # no debounce: every change of the raw mode
    held = free_check["held"]
    assert len(events) >= 3
    assert events[0].sample == int(np.argmax(held))  # the first held sample
    # the plan's own events are the same profile debounced by 0.25 s, pivoting runs turning
    # under 0.03 rad dropped: after the first (the interval's mode), a subset, same modes
    raw = {(e.sample, e.command) for e in events}
    own = free_plan.switch_events
    assert own[0].sample == events[0].sample
    assert {(e.sample, e.command) for e in own[1:]} <= raw
    again = pp.modality_switch(tr, 0.01, 0.25, min_angle=0.03)
    assert [(e.sample, e.command) for e in again] == [(e.sample, e.command) for e in own]
    for k, e in enumerate(events):
        assert held[e.sample]
        assert e.t == pytest.approx(tr.t[e.sample])
        assert (e.command == pp.GraspCommand.Pivot) == (abs(v[e.sample]) > 0.01)
        if k:
            assert e.sample > events[k - 1].sample
            assert e.command != events[k - 1].command
        # the mode holds until the next event (or the end of the held interval)
        end = events[k + 1].sample if k + 1 < len(events) else int(np.nonzero(held)[0][-1]) + 1
        pivoting = np.abs(v[e.sample:end]) > 0.01
        assert np.all(pivoting == (e.command == pp.GraspCommand.Pivot))
    # the result's events are modality_switch on its trajectory
    again = pp.modality_switch(tr)
    assert [(e.sample, e.command) for e in again] == [(e.sample, e.command) for e in events]


def test_switch_threshold_above_the_max_pivot_speed(free_plan, free_check):
    tr = free_plan.trajectory
    vmax = np.abs(tr.qd[:, tr.column("pivot_joint")]).max()
    assert vmax > 0.01
    events = pp.modality_switch(tr, threshold=vmax * 1.001)
    assert [(e.sample, e.command) for e in events] == \
        [(int(np.argmax(free_check["held"])), pp.GraspCommand.SlipAvoidance)]
    # exactly at the max speed: still not pivoting (strictly above the threshold)
    assert len(pp.modality_switch(tr, threshold=vmax)) == 1
    assert len(pp.modality_switch(tr, threshold=vmax * 0.999)) >= 3
    with pytest.raises(ValueError):
        pp.modality_switch(tr, threshold=-0.1)
    with pytest.raises(ValueError, match="no_joint"):
        pp.modality_switch(tr, pivot_joint="no_joint")


def test_switch_runtime_fires_every_planned_event_once_in_order(free_plan):
    tr = free_plan.trajectory
    q = tr.q[:, :-1]  # the joints the controller hears: no pivot joint
    rt = pp.SwitchRuntime(q, free_plan.switch_events)
    fired = []
    for i in range(len(tr)):
        out = rt.update(float(tr.t[i]) * 3.0 + 100.0, q[i])  # a wrong clock on purpose
        assert out.status in (pp._core.SwitchRuntimeStatus.Ok,
                              pp._core.SwitchRuntimeStatus.Finished)
        if out.fired:
            fired.append((out.event.sample, out.event.command))
    assert fired == [(e.sample, e.command) for e in free_plan.switch_events]
    bad = q[0].copy()
    bad[3] = math.nan
    assert rt.update(0.0, bad).status == pp._core.SwitchRuntimeStatus.BadInput
    assert rt.update(0.0, q[0][:4]).status == pp._core.SwitchRuntimeStatus.BadInput


# -- trajectory output ---------------------------------------------------------------------------
def test_joint_trajectory_dict(free_plan):
    tr = free_plan.trajectory
    jt = tr.to_joint_trajectory()
    assert jt["joint_names"] == tr.joint_names
    assert len(jt["joint_names"]) == 10 and jt["joint_names"][-1] == "pivot_joint"
    assert len(jt["points"]) == len(tr) == tr.q.shape[0] == tr.qd.shape[0]
    times = [p["time_from_start"] for p in jt["points"]]
    assert all(b > a for a, b in zip(times, times[1:]))
    np.testing.assert_array_equal(np.array([p["positions"] for p in jt["points"]]), tr.q)
    np.testing.assert_array_equal(np.array([p["velocities"] for p in jt["points"]]), tr.qd)
    np.testing.assert_array_equal(np.array(times), tr.t)
    # a sample's velocity holds from its time on: q[i+1] = q[i] + qd[i] dt, everywhere (the
    # gripper phases stand still with zero velocity)
    dt = np.diff(tr.t)
    np.testing.assert_allclose(tr.q[1:] - tr.q[:-1], tr.qd[:-1] * dt[:, None], atol=1e-9)
    assert np.all(tr.qd[-1] == 0.0)
    json.dumps(jt)  # JSON-ready


def test_write_trajectories(tmp_path, free_plan, desk72):
    failed = desk72.plan_pick_and_place("E", place=np.array([2.2, -3.0, 3.0]),
                                        require_support=False)  # out of reach, in mid-air
    path = tmp_path / "traj.json"
    write_trajectories(path, [free_plan, failed])
    data = json.loads(path.read_text())
    assert len(data) == 2
    ok = data[0]
    assert ok["success"] is True and data[1]["success"] is False and data[1]["reason"]
    assert ok["object"] == "E" and ok["pick"] == "floor_3" and ok["place"] == "desk"
    assert ok["start_angle"] == pytest.approx(free_plan.start_angle)
    jt = ok["trajectory"]
    assert jt["joint_names"] == free_plan.trajectory.joint_names
    q = np.array([p["positions"] for p in jt["points"]])
    np.testing.assert_array_equal(q, free_plan.trajectory.q)
    t = np.array([p["time_from_start"] for p in jt["points"]])
    np.testing.assert_array_equal(t, free_plan.trajectory.t)
    assert np.all(np.diff(t) > 0)
    assert [e["sample"] for e in ok["switch_events"]] == \
        [e.sample for e in free_plan.switch_events]
    assert [p["name"] for p in jt["phases"]] == PHASES
    assert ok["duration_s"] == pytest.approx(free_plan.trajectory.t[-1])


# -- single motions ------------------------------------------------------------------------------
def _rot(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


def _angle_between(Ra, Rb):
    return math.acos(np.clip((np.trace(Ra.T @ Rb) - 1) / 2, -1, 1))


@pytest.fixture(scope="module")
def start_tool(desk72):
    return desk72.model.forward_kinematics(desk72.q, desk72.model.tip)


def _plan_ok(planner, goals, **kw):
    res, traj, _ = planner.plan(goals, **kw)
    assert res.success, res.reason
    assert len(traj) > 1
    np.testing.assert_array_equal(traj.q[0], planner.q)
    assert traj.joint_names == planner.model.joint_names
    return traj.q[-1]


def test_plan_position_goal(desk72, start_tool):
    target = start_tool[:3, 3] + [0.15, -0.1, 0.1]
    q = _plan_ok(desk72, [pp.position_goal("tool_frame", target)])
    assert np.linalg.norm(desk72.model.forward_kinematics(q, "tool_frame")[:3, 3] - target) < 3e-3
    # a point on the frame other than its origin
    point = np.array([0.0, 0.0, 0.1])
    q = _plan_ok(desk72, [pp.position_goal("tool_frame", target, point=point)])
    X = desk72.model.forward_kinematics(q, "tool_frame")
    assert np.linalg.norm(X[:3, :3] @ point + X[:3, 3] - target) < 3e-3


def test_plan_orientation_goal(desk72, start_tool):
    R = _rot([1, 1, 0], 0.4) @ start_tool[:3, :3]
    q = _plan_ok(desk72, [pp.orientation_goal("tool_frame", R)])
    assert _angle_between(desk72.model.forward_kinematics(q, "tool_frame")[:3, :3], R) < 0.015


def test_plan_pose_goal(desk72, start_tool):
    X = np.eye(4)
    X[:3, :3] = _rot([0, 0, 1], 0.5) @ start_tool[:3, :3]
    X[:3, 3] = start_tool[:3, 3] + [0.3, 0.2, -0.1]
    q = _plan_ok(desk72, [pp.pose_goal("tool_frame", X)])
    Xq = desk72.model.forward_kinematics(q, "tool_frame")
    assert np.linalg.norm(Xq[:3, 3] - X[:3, 3]) < 3e-3
    assert _angle_between(Xq[:3, :3], X[:3, :3]) < 0.015


def test_plan_axis_goal(desk72, start_tool):
    d = np.array([1.0, 0.0, -1.0]) / math.sqrt(2)
    q = _plan_ok(desk72, [pp.axis_goal("tool_frame", [0, 0, 1], d)])
    z = desk72.model.forward_kinematics(q, "tool_frame")[:3, 2]
    assert math.acos(np.clip(z @ d, -1, 1)) < 0.015


def test_plan_joint_goal(desk72):
    goal = {"shoulder_pan_joint": 0.4, "odom_x_joint": 0.3, "wrist_3_joint": -0.5}
    q = _plan_ok(desk72, [pp.joint_goal(goal)])
    names = desk72.model.joint_names
    for j, v in goal.items():
        assert q[names.index(j)] == pytest.approx(v, abs=1e-2)


def test_a_joint_goal_at_its_limit_is_reached_and_one_beyond_it_refused(desk72):
    # Before, a target at the limit stopped short by the planner's position margin (Stuck) and
    # one beyond it was planned into the same Stuck.
    names = desk72.model.joint_names
    j = names.index("wrist_3_joint")
    hi = float(desk72.model.upper[j])
    margin = desk72.options.limits.position_margin
    q0 = desk72.q.copy()
    q0[j] = hi - 0.2
    res, traj, _ = desk72.plan([pp.joint_goal({"wrist_3_joint": hi})], q0=q0)
    assert res.success, res.reason
    assert hi - margin - 1e-3 < traj.q[-1][j] <= hi - margin + 1e-9
    with pytest.raises(ValueError, match=rf"joint 'wrist_3_joint': target {hi + 0.3:g} is outside "
                                         rf"its limits \[{desk72.model.lower[j]:g}, {hi:g}\]"):
        desk72.plan([pp.joint_goal({"wrist_3_joint": hi + 0.3})], q0=q0)


def test_plan_bad_goals_raise_value_error(desk72, start_tool):
    with pytest.raises(ValueError, match="velocity"):
        desk72.plan([{"kind": "velocity", "frame": "tool_frame"}])
    with pytest.raises(ValueError, match="no_such_frame"):
        desk72.plan([pp.position_goal("no_such_frame", [1, 0, 1])])
    with pytest.raises(ValueError, match="no_such_joint"):
        desk72.plan([pp.joint_goal({"no_such_joint": 0.1})])
    with pytest.raises(ValueError, match="target"):
        desk72.plan([pp.position_goal("tool_frame", [math.nan, 0, 1])])
    with pytest.raises(ValueError):
        desk72.plan([pp.position_goal("tool_frame", [1, 0, 1])], q0=np.full(9, math.nan))


def test_plan_unreachable_goal_fails_with_a_reason(desk72):
    res, traj, _ = desk72.plan([pp.position_goal("tool_frame", [0.0, 0.0, 4.0])])
    assert not res.success
    assert res.status in (pp.PlanStatus.Stuck, pp.PlanStatus.MaxSteps, pp.PlanStatus.Infeasible)
    assert res.reason
    # the motion stopped short but stayed valid: finite, and the tool went up
    assert np.all(np.isfinite(traj.q))
    z0 = desk72.model.forward_kinematics(traj.q[0], "tool_frame")[2, 3]
    z1 = desk72.model.forward_kinematics(traj.q[-1], "tool_frame")[2, 3]
    assert z1 > z0


def test_a_start_far_outside_the_limits_fails_naming_the_joint(desk72):
    # A start a little outside is brought back inside and planned; one far outside cannot be
    # brought back within the motion, and its failure says which joint was outside.
    names = desk72.model.joint_names
    i = names.index("odom_x_joint")
    hi = float(desk72.model.upper[i])
    goal = [pp.joint_goal({"wrist_3_joint": 0.3})]
    q0 = desk72.q.copy()
    q0[i] = hi + 0.5
    res, traj, _ = desk72.plan(goal, q0=q0)
    assert res.success, res.reason
    assert traj.q[-1][i] <= hi
    q0[i] = hi + 25.0
    res, traj, _ = desk72.plan(goal, q0=q0)
    assert not res.success
    assert traj.q[-1][i] > hi  # still outside when it gave up
    assert (f"the start had joint 'odom_x_joint' at {hi + 25:g}, outside its limits "
            f"[{desk72.model.lower[i]:g}, {hi:g}]") in res.reason


# -- regression tests of bugs this suite found (debounce per held interval, standstill ties) --------
def test_min_duration_keeps_the_event_that_starts_a_held_interval():
    t = [0.1 * i for i in range(12)]
    held = [True] * 4 + [False] * 3 + [True] * 5
    v = [0.0] * 7 + [1.0] + [0.0] * 4  # a 0.1 s pivoting blip at the first sample after release
    opts = pp._core.ModalitySwitchOptions()
    opts.min_duration = 0.15
    events = pp._core.derive_switch_events(t, v, held, opts)
    assert 7 in [e.sample for e in events]


def test_switch_runtime_fires_an_event_at_a_standstill_when_reached(free_plan):
    tr = free_plan.trajectory
    q = tr.q[:, :-1]
    rt = pp.SwitchRuntime(q, free_plan.switch_events)
    fired_at = {}
    for i in range(len(tr)):
        out = rt.update(float(tr.t[i]), q[i])
        if out.fired:
            fired_at[out.event.sample] = i
    late = {s: i for s, i in fired_at.items() if i > s}
    assert not late, f"events (planned sample: fed sample it fired at) fired late: {late}"
