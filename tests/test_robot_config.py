"""Robot config YAML: the bundled robot's config equals its C++ definition; errors name
file.field; keyword overrides; today's from_urdf arguments keep working."""
from __future__ import annotations

import math

import numpy as np
import pytest

import pivotplan as pp
from pivotplan.robot_config import RobotConfig


def test_bundled_config_equals_the_cpp_default_robot():
    from_yaml = pp.RobotModel.default()
    from_cpp = pp.RobotModel._load_default(str(pp.data_path("urdf/donbot.urdf")))
    a, b = from_yaml.options, from_cpp.options
    assert a.base_joints == b.base_joints == ["odom_x_joint", "odom_y_joint", "odom_z_joint"]
    assert a.finger_joints == b.finger_joints
    assert a.pivot_joint == b.pivot_joint
    assert np.array_equal(a.pivot_axis_T, b.pivot_axis_T)
    assert (a.max_gripper_opening, a.gripper_opening) == (b.max_gripper_opening, b.gripper_opening)
    assert a.pivot_velocity_limit == b.pivot_velocity_limit
    assert (from_yaml.root, from_yaml.tip) == (from_cpp.root, from_cpp.tip)
    assert from_yaml.joint_names == from_cpp.joint_names
    q = np.linspace(-0.5, 0.5, from_yaml.dof)
    assert np.array_equal(from_yaml.forward_kinematics(q, "tool_frame"),
                          from_cpp.forward_kinematics(q, "tool_frame"))
    # Margins are the config's (the C++ default leaves them unset).
    assert (a.security_margin, a.object_margin) == (0.015, 0.005)
    assert math.isnan(b.security_margin)


@pytest.mark.parametrize("text, field", [
    ("root: map\ntip: tool_frame\npivot_axis: [1, 1, 0]\n", "cfg.yaml.pivot_axis"),
    ("root: map\ntip: tool_frame\npivot_axis: [0, 0, 1]\n", "cfg.yaml.pivot_axis: the closing axis"),
    ("root: map\ntip: tool_frame\nmeshes: {default: soup}\n", "cfg.yaml.meshes.default"),
    ("root: map\ntip: tool_frame\nmeshes: {links: {a: 3}}\n", "cfg.yaml.meshes.links.a"),
    ("root: map\ntip: tool_frame\nmargins: {security: -1}\n", "cfg.yaml.margins.security"),
    ("root: map\ntip: tool_frame\nbase_joint: [a]\n", "unknown field(s) base_joint"),
    ("root: map\n", "cfg.yaml.tip: missing"),
    ("root: map\ntip: t\nbase_joints: x\n", "cfg.yaml.base_joints"),
    ("root: map\ntip: t\nmax_gripper_opening: 0.05\ngripper_opening: 0.06\n",
     "cfg.yaml.gripper_opening"),
])
def test_config_errors_name_file_and_field(tmp_path, text, field):
    (tmp_path / "cfg.yaml").write_text(text)
    with pytest.raises(ValueError, match=field.replace("(", r"\(").replace(")", r"\)")):
        RobotConfig.load(tmp_path / "cfg.yaml")


def test_config_file_with_overrides_and_a_y_closing_axis(tmp_path):
    urdf = pp.data_path("urdf/donbot.urdf")
    cfg = tmp_path / "robot.yaml"
    cfg.write_text(f"urdf: {urdf}\nroot: map\ntip: tool_frame\npivot_axis: [0, 1, 0]\n"
                   "base_joints: [odom_x_joint, odom_y_joint, odom_z_joint]\n"
                   "finger_joints: [gripper_left_finger_joint]\nmax_gripper_opening: 0.1\n")
    m = pp.robot_config.load_robot(cfg, gripper_opening=0.04, tip="tool0")
    assert m.tip == "tool0"
    assert m.gripper_opening == pytest.approx(0.04)
    assert m.options.finger_joints == ["gripper_left_finger_joint"]
    # The pivot joint turns about y of the tip: a point on the object's y axis stays put,
    # one on its z axis moves on a circle about y.
    m.attach_object(pp.ObjectModel(name="object", mass=0.1, p_OCog=[0, 0, 0],
                                   shape=pp.Shape.box(0.05, 0.05, 0.1), mu=0.5))
    q = np.zeros(m.dof)
    q1 = q.copy()
    q1[m.pivot_index] = 0.3
    X0, X1 = m.forward_kinematics(q, "object"), m.forward_kinematics(q1, "object")
    R_WT = m.forward_kinematics(q, "tool0")[:3, :3]
    # The object's turn from alpha 0, expressed in the tip frame T: a rotation about y_T.
    R_T = R_WT.T @ X1[:3, :3] @ X0[:3, :3].T @ R_WT
    expected = np.array([[math.cos(0.3), 0, math.sin(0.3)], [0, 1, 0],
                         [-math.sin(0.3), 0, math.cos(0.3)]])
    assert R_T == pytest.approx(expected, abs=1e-12)
    # The object frame's x axis is the closing axis (y_T), its z the approach axis z_T.
    R_TO = R_WT.T @ X0[:3, :3]
    assert R_TO[:, 0] == pytest.approx([0, 1, 0], abs=1e-12)
    assert R_TO[:, 2] == pytest.approx([0, 0, 1], abs=1e-12)


def test_from_urdf_keeps_its_keyword_arguments():
    urdf = str(pp.data_path("urdf/donbot.urdf"))
    m = pp.RobotModel.from_urdf(urdf, "map", "tool_frame",
                                finger_joints=["gripper_left_finger_joint"],
                                max_gripper_opening=0.09, pivot_axis=[0, -1, 0],
                                pivot_velocity_limit=2.0, base_joints=["odom_x_joint"],
                                pivot_joint="alpha")
    o = m.options
    assert (o.max_gripper_opening, m.gripper_opening) == (0.09, 0.09)  # opening = max
    assert np.array_equal(o.pivot_axis_T, [0, -1, 0])
    assert (o.pivot_velocity_limit, o.pivot_joint, o.base_joints) == (2.0, "alpha", ["odom_x_joint"])
    with pytest.raises(TypeError, match="unknown keyword"):
        pp.RobotModel.from_urdf(urdf, "map", "tool_frame", finger_joint=["x"])
    with pytest.raises(ValueError, match="base joint 'nope'"):
        pp.RobotModel.from_urdf(urdf, "map", "tool_frame", base_joints=["nope"])
    with pytest.raises(ValueError, match="unknown link 'nolink'"):
        pp.RobotModel.from_urdf(urdf, "map", "tool_frame", link_meshes={"nolink": "exact"})
