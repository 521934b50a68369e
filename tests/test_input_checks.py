"""Data-file checks found by the input fuzz (tests/test_fuzz_inputs.py): each bad file is refused
with a message naming the file and field, a good one loads unchanged."""
from __future__ import annotations

import numpy as np
import pytest
import yaml

import pivotplan as pp
from pivotplan._data import data_path


def _scene_dict():
    return yaml.safe_load(data_path("scenes/shelf.yaml").read_text())


def test_deeply_nested_flow_collections_are_refused_naming_the_file(tmp_path):
    path = tmp_path / "deep.yaml"
    path.write_text("version: 1\nname: " + "[" * 3000 + "\n")
    with pytest.raises(ValueError, match=r"deep.yaml: nested deeper than 64 levels at line 2"):
        pp.Scene.load(path)


def test_brackets_inside_quotes_and_comments_are_text(tmp_path):
    text = data_path("objects.yaml").read_text()
    text = text.replace('description: "long-life milk carton 0.5 l (coated cardboard)"',
                        'description: "' + "[" * 70 + '"  # ' + "{" * 70)
    assert text.count("[") > 70
    path = tmp_path / "kb.yaml"
    path.write_text(text)
    kb = pp.KnowledgeBase.load(path)
    assert kb["B"].description == "[" * 70
    assert kb["B"].mass == pp.KnowledgeBase.default()["B"].mass


@pytest.mark.parametrize("edit,needle", [
    (lambda d: d["objects"][0].__setitem__("name", ""), r"objects\[0\].name: empty"),
    (lambda d: d["place_spots"]["layer_0.60"].__setitem__("forward", [1, 0, 0.5]),
     r"place_spots.layer_0.60.forward: must be horizontal"),
    (lambda d: d["place_spots"]["layer_0.60"].__setitem__("xy", [1.5, 0.0]),
     r"place_spots.layer_0.60.xy: \[1.5, 0.0\] is not on the top face of 'layer_0.60'"),
    (lambda d: d["assignments"].__setitem__("A", ["floor_1", [1, 2]]),
     r"assignments.A: expected \[pick_spot, place_spot\]"),
    (lambda d: d["objects"][1]["pose"].__setitem__("rpy", [0, 0, 1e308 * 10]),
     r"objects\[1\].pose.rpy\[2\]: expected a finite number"),
])
def test_bad_scene_fields_are_named(tmp_path, edit, needle):
    data = _scene_dict()
    edit(data)
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ValueError, match=needle) as e:
        pp.Scene.load(path)
    assert str(path) in str(e.value)


def test_the_bundled_scene_round_trips_unchanged(tmp_path):
    a = pp.Scene.load(data_path("scenes/shelf.yaml"))
    path = tmp_path / "again.yaml"
    path.write_text(yaml.safe_dump(_scene_dict()))
    b = pp.Scene.load(path)
    assert [o.name for o in a.obstacles] == [o.name for o in b.obstacles]
    assert a.place_spots == b.place_spots and a.pick_spots == b.pick_spots


# --- C++ core bounds (bad numbers that reached FCL, the Jacobian or the simulator) ----------

_DONBOT_CONFIG = {"root": "map", "tip": "tool_frame",
                  "base_joints": ["odom_x_joint", "odom_y_joint", "odom_z_joint"],
                  "finger_joints": ["gripper_left_finger_joint", "gripper_right_finger_joint"],
                  "max_gripper_opening": 0.11}


def _donbot(tmp_path, old="", new="", after="", **overrides):
    """The bundled robot's URDF with the first `old` after `after` replaced, loaded."""
    text = data_path("urdf/donbot.urdf").read_text()
    at = text.index(old, text.index(after) if after else 0)
    path = tmp_path / "robot.urdf"
    path.write_text(text[:at] + new + text[at + len(old):])
    return pp.RobotModel.from_urdf(str(path), config={**_DONBOT_CONFIG, **overrides}), path


def test_a_urdf_origin_at_1e308_m_is_refused_at_load_not_an_abort_in_planning(tmp_path):
    # Loaded, then Planner() aborted the process in libccd's GJK (SIGABRT) from
    # AllowedCollisionMatrix.allowObjectContacts.
    with pytest.raises(ValueError, match=r"joint 'tool0_joint': <origin> xyz z must be finite "
                                         r"and within \+-1000 m \(got 1e\+308\)") as e:
        _donbot(tmp_path, 'xyz="0 0 0.0823"', 'xyz="0 0 1e308"')
    assert "robot.urdf" in str(e.value)


def test_an_obstacle_1e10_m_away_is_refused_naming_the_scene_file(tmp_path):
    data = yaml.safe_load(data_path("scenes/desk_0.72.yaml").read_text())
    data["objects"].append({"name": "far", "shape": {"type": "box", "size": [1, 1, 1]},
                            "pose": {"xyz": [1e10, 0, 0]}})
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ValueError, match=r"obstacle 'far': pose X_WS position x must be finite "
                                         r"and within \+-1000 m") as e:
        pp.Scene.load(path)
    assert str(path) in str(e.value)


def test_a_start_outside_the_joint_limits_is_refused():
    robot = pp.RobotModel.default()
    scene = pp.Scene.builtin("desk", height=0.72)
    planner = pp.Planner(robot, scene)
    scene.put(planner.knowledge["E"], "floor_3")
    q0 = scene.default_q(robot)
    q0[robot.joint_names.index("odom_x_joint")] = 1e10
    with pytest.raises(ValueError, match=r"joint 'odom_x_joint' at 10000000000\.0+, outside its "
                                         r"limits \[-20\.0+, 20\.0+\]"):
        planner.plan_pick_and_place("E", q0=q0)


def test_an_overflowing_joint_axis_is_refused_naming_the_joint(tmp_path):
    # The norm of 1e300 1e300 1e300 overflowed: a zero axis, a zero Jacobian column.
    with pytest.raises(ValueError, match=r"joint 'wrist_3_joint': <axis xyz> \[1e\+300 1e\+300 "
                                         r"1e\+300\] is not a direction"):
        _donbot(tmp_path, '<axis xyz="0 0 1"/>', '<axis xyz="1e300 1e300 1e300"/>',
                after='name="wrist_3_joint"')


@pytest.mark.parametrize("old,new,overrides,needle", [
    ('name="tool0_joint"', 'name="pivot_joint"', {},
     r"ModelOptions.pivot_joint 'pivot_joint' is the name of a joint of the URDF"),
    ("", "", {"pivot_joint": "wrist_3_joint"}, r"pivot_joint 'wrist_3_joint' is the name"),
])
def test_a_pivot_joint_named_like_a_urdf_joint_is_refused(tmp_path, old, new, overrides, needle):
    # The trajectory named the joint twice and plans failed later.
    with pytest.raises(ValueError, match=needle):
        _donbot(tmp_path, old, new, **overrides)


@pytest.mark.parametrize("old,new,after,overrides,needle", [
    ('lower="0" upper="0.055"', 'lower="0.05" upper="0.0"', 'name="gripper_right_finger_joint"',
     {}, r"finger joint 'gripper_right_finger_joint': limit lower 0.05 > upper 0"),
    ('lower="0" upper="0.055"', 'lower="0" upper="0.01"', 'name="gripper_right_finger_joint"',
     {}, r"\[0, 0.01\] m do not hold the finger positions \[0, 0.055\] m"),
    ("", "", "", {"finger_joints": ["tool_frame_joint", "gripper_right_finger_joint"]},
     r"finger joint 'tool_frame_joint' is fixed; finger joints must be prismatic"),
    ("", "", "", {"finger_joints": ["gripper_left_finger_joint"] * 2},
     r"finger_joints lists joint 'gripper_left_finger_joint' twice"),
    ("", "", "", {"base_joints": ["odom_x_joint", "odom_x_joint", "odom_z_joint"]},
     r"base_joints lists joint 'odom_x_joint' twice"),
])
def test_finger_and_base_joints_the_model_would_get_wrong_are_refused(tmp_path, old, new, after,
                                                                      overrides, needle):
    with pytest.raises(ValueError, match=needle):
        _donbot(tmp_path, old, new, after, **overrides)


def test_a_mimic_joint_on_the_chain_is_refused(tmp_path):
    # <mimic> was ignored: wrist_3 became an independent dof.
    with pytest.raises(ValueError, match=r"joint 'wrist_3_joint' <mimic joint='wrist_2_joint'>: "
                                         r"mimic joints are not supported"):
        _donbot(tmp_path, "</joint>",
                '<mimic joint="wrist_2_joint" multiplier="2" offset="0.1"/></joint>',
                'name="wrist_3_joint"')


@pytest.mark.parametrize("field,value,needle", [
    ("mass", 1e-300, r"'E'\.mass: must be in \[0.0001, 1000\] kg"),
    ("mass", 1e308, r"'E'\.mass: must be in \[0.0001, 1000\] kg"),
    ("mu", 0.0, r"'E'\.mu: must be in \(0, 10\]"),
])
def test_an_unphysical_object_is_refused_before_it_plans(field, value, needle):
    # Mass 1e-300 kg planned "Success" and the simulator then logged NaN with dropped=False.
    E = pp.KnowledgeBase.default()["E"]
    with pytest.raises(ValueError, match=needle):
        pp.ObjectModel(name="E", mass=value if field == "mass" else E.mass, p_OCog=E.p_OCog,
                       shape=E.shape, X_OS=E.X_OS, width=E.width,
                       mu=value if field == "mu" else E.mu)
    robot = pp.RobotModel.default()
    setattr(E, field, value)  # a property write is not checked; attaching it is
    with pytest.raises(ValueError, match=needle):
        robot.attach_object(E)


def test_the_simulator_refuses_a_grasp_force_outside_the_controllers_range():
    from pivotplan.grasping import GripperConfig, scripted_motion
    cfg, obj = GripperConfig.default(), pp.KnowledgeBase.default()["E"]
    sim, ctrl = cfg.make_sim(obj), cfg.make_controller(obj)
    # 500 N against max_force 80 N: the controller stayed open and the object "dropped".
    with pytest.raises(ValueError, match=r"events\[0\] \(grasp\)\.value: must be in the "
                                         r"controller's \[min_force, max_force\]"):
        sim.run(ctrl, scripted_motion([1, 0, 0]), [(0.0, "grasp", 500.0)], 1.0)


def test_the_simulator_refuses_a_sensor_rate_outside_1_to_10000_hz():
    # 1e9 Hz overflowed an int (a vector reserve error); 1e-6 Hz ran a nonsense 23 s sim.
    from pivotplan.grasping import GripperConfig
    cfg, obj = GripperConfig.default(), pp.KnowledgeBase.default()["E"]
    sp, o, g, s = cfg.sim_parts(obj)
    for rate in (1e9, 1e-6):
        s.rate = rate
        with pytest.raises(ValueError, match=r"TactileSensorParams.rate: must be in "
                                             r"\[1, 10000\] Hz"):
            pp._core.GraspSim(sp, o, g, s)
