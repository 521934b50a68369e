"""Pick and place with a tool frame whose closing (pivot) axis is not its x axis.

The bundled robot's tool frame T closes along x_T. Re-expressing it in the URDF (its fixed joint
turned about the approach axis z_T by `yaw`) gives a tool frame T' that closes along
Rz(yaw)^T x_T: y for yaw = -pi/2, -y for +pi/2, -x for pi. With that axis in the config the
robot is physically the same, so the planner must plan the same pick and place: the same
object poses at the pick and the place, the same chosen angles, and gripper poses that differ
by the frame rotation only. Everything is checked by forward kinematics of the URDF chain with
rotations written out here, not by the planner's or the model's closing-frame code.
"""
from __future__ import annotations

import math
import re

import numpy as np
import pytest

import pivotplan as pp
from pivotplan.execute import simulate_plan

# closing axis of T' -> the yaw [rad] of T' about z_T (T' = T Rz(yaw))
AXES = {(0, 1, 0): -math.pi / 2, (0, -1, 0): math.pi / 2, (-1, 0, 0): math.pi}
ANGLE_MODES = {"free": {}, "fixed": {"start_angle": 0.0, "goal_angle": 0.0}}


def rz(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rx(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def grasp_frame_ref(p, forward) -> np.ndarray:
    """x_O = f x z_W (the closing axis), y_O = -f, z_O = -z_W (pick_and_place.hpp)."""
    z = np.array([0.0, 0.0, 1.0])
    f = np.array([forward[0], forward[1], 0.0]) / math.hypot(forward[0], forward[1])
    X = np.eye(4)
    X[:3, 0], X[:3, 1], X[:3, 2], X[:3, 3] = np.cross(f, z), -f, -z, p
    return X


def approach_angle_ref(R_WT, forward) -> float:
    z = np.asarray(R_WT)[:3, 2]
    f = np.array([forward[0], forward[1], 0.0])
    return -math.atan2(float(z @ f) / np.linalg.norm(f), float(-z[2]))


def rotated_robot(folder, axis, yaw):
    """The bundled robot with its tool frame turned by yaw about z_T and the config's
    pivot_axis set to `axis` (written next to it in `folder`)."""
    urdf = pp.data_path("urdf/donbot.urdf").read_text()
    joint = re.search(r'<joint name="tool_frame_joint".*?</joint>', urdf, re.S).group(0)
    turned = joint.replace('rpy="0 0 0"', f'rpy="0 0 {yaw!r}"')
    assert turned != joint
    (folder / "donbot.urdf").write_text(urdf.replace(joint, turned))
    cfg = pp.data_path("urdf/donbot.yaml").read_text()
    cfg = re.sub(r"pivot_axis: \[1, 0, 0\]", f"pivot_axis: {list(axis)}", cfg)
    assert f"pivot_axis: {list(axis)}" in cfg
    (folder / "donbot.yaml").write_text(cfg)
    return pp.robot_config.load_robot(folder / "donbot.yaml")


def plan_desk(robot, **angles):
    scene = pp.Scene.builtin("desk", height=0.72)
    planner = pp.Planner(robot, scene)
    scene.put(planner.knowledge["E"], scene.assignments["E"][0])
    plan = planner.plan_pick_and_place("E", **angles)
    assert plan.success, plan.reason
    return planner, plan


def phase_sample(plan, name: str) -> int:
    t = next(p["t_start"] for p in plan.phases if p["name"] == name)
    return int(np.argmin(np.abs(plan.trajectory.t - t)))


def object_pose(robot, q, R_TC: np.ndarray) -> np.ndarray:
    """X_WO of the held object: the tool frame's FK, then the closing frame written out here
    (R_TC), turned by the pivot angle (the last column) about its x axis."""
    X = robot.forward_kinematics(q[:robot.robot_dof], robot.tip).copy()
    X[:3, :3] = X[:3, :3] @ R_TC @ rx(q[-1])
    return X


def angle_between(Ra, Rb) -> float:
    return math.acos(np.clip((np.trace(Ra.T @ Rb) - 1) / 2, -1.0, 1.0))


@pytest.fixture(scope="module")
def original():
    robot = pp.RobotModel.default()
    return {mode: (robot, *plan_desk(robot, **kw)) for mode, kw in ANGLE_MODES.items()}


@pytest.mark.parametrize("mode", list(ANGLE_MODES))
@pytest.mark.parametrize("axis", list(AXES), ids=["y", "minus_y", "minus_x"])
def test_a_tool_frame_closing_along_another_axis_plans_the_same_pick_and_place(
        tmp_path, original, axis, mode):
    yaw = AXES[axis]
    robot = rotated_robot(tmp_path, axis, yaw)
    R_TTp = rz(yaw)  # the new tool frame T' in the original T
    ref_robot, ref_planner, ref = original[mode]
    # The premise: the URDF edit turned the tool frame about its approach axis, nothing else.
    q = np.linspace(-0.6, 0.6, robot.dof)
    X, Xp = ref_robot.forward_kinematics(q, "tool_frame"), robot.forward_kinematics(q, "tool_frame")
    assert np.allclose(Xp[:3, :3], X[:3, :3] @ R_TTp, atol=1e-12)
    assert np.allclose(Xp[:3, 3], X[:3, 3], atol=1e-12)
    assert np.allclose(R_TTp.T @ [1, 0, 0], axis, atol=1e-12)  # it closes along `axis` now

    planner, plan = plan_desk(robot, **ANGLE_MODES[mode])
    tr, tr0 = plan.trajectory, ref.trajectory
    assert [p["name"] for p in tr.phases] == [p["name"] for p in tr0.phases]
    assert len(tr) == len(tr0)
    # The gripper's world poses agree up to the frame rotation, sample by sample.
    n = robot.robot_dof
    worst_p = worst_r = 0.0
    for k in range(len(tr)):
        Xk = ref_robot.forward_kinematics(tr0.q[k, :n], "tool_frame")
        Xpk = robot.forward_kinematics(tr.q[k, :n], "tool_frame")
        worst_p = max(worst_p, float(np.linalg.norm(Xpk[:3, 3] - Xk[:3, 3])))
        worst_r = max(worst_r, angle_between(Xpk[:3, :3], Xk[:3, :3] @ R_TTp))
    assert worst_p < 1e-6 and worst_r < 1e-6, (worst_p, worst_r)
    # ... because the joint trajectories are the same (the robots are the same).
    assert np.abs(tr.q - tr0.q).max() < 1e-6
    # The chosen angles, as reported and as measured on the tool's approach axis.
    assert plan.start_angle == pytest.approx(ref.start_angle, abs=1e-6)
    assert plan.goal_angle == pytest.approx(ref.goal_angle, abs=1e-6)
    p_pick, f_pick = ref.X_WO_pick[:3, 3], -ref.X_WO_pick[:3, 1]
    p_place, f_place = ref.X_WO_place[:3, 3], -ref.X_WO_place[:3, 1]
    i_lift, i_release = phase_sample(plan, "lift"), phase_sample(plan, "release")
    R_grasp = robot.forward_kinematics(tr.q[i_lift, :n], "tool_frame")[:3, :3]
    R_rel = robot.forward_kinematics(tr.q[i_release, :n], "tool_frame")[:3, :3]
    assert approach_angle_ref(R_grasp, f_pick) == pytest.approx(plan.start_angle, abs=1e-6)
    assert approach_angle_ref(R_rel, f_place) == pytest.approx(plan.goal_angle, abs=1e-6)
    if mode == "fixed":
        assert plan.start_angle == pytest.approx(0.0, abs=0.02)
        assert plan.goal_angle == pytest.approx(0.0, abs=0.02)
    # The object at the pick (when the lift starts) and the place (when the release starts):
    # where asked, and where the original plan had it.
    R_TpC = R_TTp.T  # the original tool frame (closing along x) seen from T'
    for i, p, f in ((i_lift, p_pick, f_pick), (i_release, p_place, f_place)):
        X_WO = object_pose(robot, tr.q[i], R_TpC)
        X_WO_ref = object_pose(ref_robot, tr0.q[i], np.eye(3))
        goal = grasp_frame_ref(p, f)
        assert np.linalg.norm(X_WO[:3, 3] - goal[:3, 3]) < 5e-3
        assert angle_between(X_WO[:3, :3], goal[:3, :3]) < 0.03
        assert np.linalg.norm(X_WO[:3, 3] - X_WO_ref[:3, 3]) < 1e-6
        assert angle_between(X_WO[:3, :3], X_WO_ref[:3, :3]) < 1e-6
        # The model's held object is the same frame (its pivot joint turns about the new axis).
        held = robot.copy()
        held.attach_object(planner.knowledge["E"])
        assert np.allclose(held.forward_kinematics(tr.q[i], "E"), X_WO, atol=1e-9)
    # The simulator sees the same tool motion (its tool frame closes along its x axis).
    if mode == "free":
        rep, rep0 = simulate_plan(plan, robot), simulate_plan(ref, ref_robot)
        assert rep.dropped == rep0.dropped
        assert rep.max_relative_error == pytest.approx(rep0.max_relative_error, abs=1e-3)
        assert rep.max_slip == pytest.approx(rep0.max_slip, abs=1e-4)


def test_the_closing_frame_of_each_axis(tmp_path):
    for axis, yaw in AXES.items():
        robot = rotated_robot(tmp_path, axis, yaw)
        # x_C the closing axis, z_C the approach axis z_T: T' turned back by -yaw.
        assert np.allclose(robot.R_TC, rz(-yaw), atol=1e-12)
    assert np.array_equal(pp.RobotModel.default().R_TC, np.eye(3))


def test_a_closing_axis_along_the_approach_axis_is_refused_by_name():
    urdf = pp.data_path("urdf/donbot.urdf")
    with pytest.raises(ValueError, match=r"pivot_axis.*perpendicular.*approach axis z"):
        pp.RobotModel.from_urdf(urdf, "map", "tool_frame", pivot_axis=[0.0, 0.6, 0.8])
