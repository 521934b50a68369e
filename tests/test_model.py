"""Robot model through the Python API, against independent references (DH closed form in numpy,
finite differences) and the bad-input contract."""
import math

import numpy as np
import pytest

import pivotplan as pp
from conftest import random_q


def dh(theta, d, a, alpha):
    ct, st, ca, sa = math.cos(theta), math.sin(theta), math.cos(alpha), math.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, a * ct],
                     [st, ct * ca, -ct * sa, a * st],
                     [0, sa, ca, d],
                     [0, 0, 0, 1]])


UR5 = dict(d=[0.089159, 0, 0, 0.10915, 0.09465, 0.0823], a=[0, -0.425, -0.39225, 0, 0, 0],
           alpha=[math.pi / 2, 0, 0, math.pi / 2, -math.pi / 2, 0])


def test_default_robot_has_the_papers_structure(robot):
    assert robot.dof == 9
    assert robot.joint_names[:3] == ["odom_x_joint", "odom_y_joint", "odom_z_joint"]
    assert robot.joint_types[:3] == ["prismatic", "prismatic", "continuous"]
    assert robot.root == "map" and robot.tip == "tool_frame"
    assert np.isinf(robot.lower[2]) and np.isinf(robot.upper[2])
    assert np.all(robot.velocity_limits > 0)
    X = robot.forward_kinematics(np.zeros(9), "ur_base_link")
    assert X[2, 3] == pytest.approx(0.63)


def test_ur5_forward_kinematics_matches_dh(robot, rng):
    i0 = robot.joint_names.index("shoulder_pan_joint")
    for _ in range(50):
        q = random_q(robot, rng)
        X = np.linalg.inv(robot.forward_kinematics(q, "ur_base_link")) @ \
            robot.forward_kinematics(q, "tool0")
        ref = np.eye(4)
        for k in range(6):
            ref = ref @ dh(q[i0 + k], UR5["d"][k], UR5["a"][k], UR5["alpha"][k])
        np.testing.assert_allclose(X, ref, atol=1e-9)


def _rotvec(R):
    angle = math.acos(max(-1.0, min(1.0, (np.trace(R) - 1) / 2)))
    if angle < 1e-12:
        return np.zeros(3)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return w * angle / (2 * math.sin(angle))


@pytest.mark.parametrize("frame", ["base_link", "forearm_link", "tool_frame", "B"])
def test_jacobian_matches_finite_differences(robot, rng, frame):
    robot.attach_object(pp.knowledge.KnowledgeBase.default()["B"])
    point = np.array([0.02, -0.03, 0.05])
    h = 1e-6
    for _ in range(5):
        q = random_q(robot, rng)
        J = robot.jacobian(q, frame, point)
        assert J.shape == (6, robot.dof)
        Jfd = np.zeros_like(J)
        for i in range(robot.dof):
            dq = np.zeros(robot.dof)
            dq[i] = h
            Xp, Xm = robot.forward_kinematics(q + dq, frame), robot.forward_kinematics(q - dq, frame)
            Jfd[:3, i] = (Xp[:3, :3] @ point + Xp[:3, 3] - Xm[:3, :3] @ point - Xm[:3, 3]) / (2 * h)
            Jfd[3:, i] = _rotvec(Xp[:3, :3] @ Xm[:3, :3].T) / (2 * h)
        np.testing.assert_allclose(J, Jfd, atol=1e-6)


def test_pivot_turns_the_cog_about_the_closing_axis(robot, rng):
    cog = np.array([0.0, 0.0, 0.09])
    robot.attach_object(pp.ObjectModel(name="object", mass=0.4, p_OCog=cog,
                                        shape=pp.Shape.box(0.05, 0.05, 0.2), width=0.05,
                                        mu=0.5))
    assert robot.dof == 10 and robot.joint_names[-1] == "pivot_joint"
    assert robot.pivot_index == 9
    q = random_q(robot, rng)
    X_WT = robot.forward_kinematics(q, "tool_frame")
    axis = X_WT[:3, 0]  # the closing axis, normal of the finger pads
    pts = []
    for a in np.linspace(-np.pi, np.pi, 13):
        q[9] = a
        X_WO = robot.forward_kinematics(q, "object")
        c = X_WO[:3, :3] @ cog + X_WO[:3, 3] - X_WT[:3, 3]
        pts.append(c)
        assert abs(c @ axis) < 1e-12                      # stays in the pad-normal plane
        assert np.linalg.norm(c) == pytest.approx(0.09)   # on a circle about the grasp point
    # the circle is swept: opposite angles give opposite points
    assert np.linalg.norm(pts[0] + pts[6]) < 1e-12
    robot.detach_object()
    assert robot.dof == 9 and "pivot_joint" not in robot.joint_names


def test_bad_input_raises_value_error_naming_it(robot, tmp_path):
    with pytest.raises(ValueError, match="nope.urdf"):
        pp.RobotModel.from_urdf(str(tmp_path / "nope.urdf"), "a", "b")
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='r'><link name='a'></robot>")
    with pytest.raises(ValueError, match="bad.urdf"):
        pp.RobotModel.from_urdf(str(bad), "a", "a")
    urdf = str(pp.data_path("urdf/donbot.urdf"))
    with pytest.raises(ValueError, match="'floor'"):
        pp.RobotModel.from_urdf(urdf, "floor", "tool_frame")
    with pytest.raises(ValueError, match="'gripper'"):
        pp.RobotModel.from_urdf(urdf, "map", "gripper")
    with pytest.raises(ValueError, match="10 entries"):
        robot.forward_kinematics(np.zeros(10), "tool_frame")
    q = np.zeros(9)
    q[4] = np.nan
    with pytest.raises(ValueError, match=r"q\[4\].*shoulder_lift_joint"):
        robot.jacobian(q, "tool_frame")
    with pytest.raises(ValueError, match="'hand'"):
        robot.forward_kinematics(np.zeros(9), "hand")
    bad = pp.ObjectModel(name="object", mass=1.0, p_OCog=[0, 0, 0.1], shape=pp.Shape.sphere(0.03),
                         mu=0.5)
    bad.mass = -1.0
    with pytest.raises(ValueError, match=r"'object'\.mass"):
        robot.attach_object(bad)
    bad.mass, bad.shape = 1.0, pp.Shape.sphere(-0.03)
    with pytest.raises(ValueError, match="radius"):
        robot.attach_object(bad)
    assert robot.dof == 9  # failed attaches leave the model as it was
    with pytest.raises(FileNotFoundError, match="no bundled data file"):
        pp.data_path("urdf/missing.urdf")


def test_from_urdf_with_fingers_and_continuous_joint(tmp_path):
    urdf = tmp_path / "arm.urdf"
    urdf.write_text("""<robot name="arm">
      <link name="base"/><link name="l1"/><link name="tip"/><link name="finger"/>
      <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/>
        <axis xyz="0 0 1"/><limit velocity="1.5" effort="1"/></joint>
      <joint name="fixed_tip" type="fixed"><parent link="l1"/><child link="tip"/>
        <origin xyz="0.5 0 0"/></joint>
      <joint name="finger_joint" type="prismatic"><parent link="l1"/><child link="finger"/>
        <origin xyz="0.5 0 0"/><axis xyz="0 1 0"/>
        <limit lower="0" upper="0.05" velocity="1" effort="1"/></joint>
    </robot>""")
    m = pp.RobotModel.from_urdf(str(urdf), "base", "tip", finger_joints=["finger_joint"],
                                max_gripper_opening=0.08)
    assert m.dof == 1 and m.joint_types == ["continuous"]
    assert m.velocity_limits[0] == 1.5
    m.gripper_opening = 0.06
    X = m.forward_kinematics(np.array([math.pi / 2]), "finger")
    # finger at half the opening along y of l1, which the continuous joint turned by 90 deg
    np.testing.assert_allclose(X[:3, 3], [-0.03, 0.5, 0.0], atol=1e-12)
    with pytest.raises(ValueError, match="opening"):
        m.gripper_opening = 0.2
