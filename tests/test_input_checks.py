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


@pytest.mark.parametrize("n,libyaml", [(100, True), (3000, True), (100, False)])
def test_deeply_nested_flow_collections_are_refused_naming_the_file(tmp_path, monkeypatch, n,
                                                                     libyaml):
    from pivotplan import _yaml
    if not libyaml:  # PyYAML's own scanner (quadratic in the depth): the character pre-scan
        monkeypatch.setattr(_yaml, "_SafeLoader", yaml.SafeLoader)
    path = tmp_path / "deep.yaml"
    path.write_text("version: 1\nname: " + "[" * n + "\n")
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


def test_brackets_in_block_and_plain_scalars_are_text(tmp_path):
    # Before, the pre-scan counted a block scalar's brackets as open collections and refused.
    text = data_path("objects.yaml").read_text()
    text = text.replace('description: "long-life milk carton 0.5 l (coated cardboard)"',
                        "description: |\n      " + "[" * 70 + "\n      a[b" + "{" * 70)
    path = tmp_path / "kb.yaml"
    path.write_text(text)
    kb = pp.KnowledgeBase.load(path)
    assert kb["B"].description == "[" * 70 + "\na[b" + "{" * 70 + "\n"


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


# -- YAML aliases and echoed values ---------------------------------------------------------
def _alias_bomb(levels: int = 8) -> str:
    """Ten aliases of the previous list per level: 10^levels nodes from a few hundred bytes."""
    lines = ["  a0: &a0 [x,x,x,x,x,x,x,x,x,x]"]
    for i in range(1, levels):
        lines.append(f"  a{i}: &a{i} [" + ",".join([f"*a{i - 1}"] * 10) + "]")
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("kind", ["scene", "knowledge", "robot_config"])
def test_alias_bombs_are_refused_quickly_naming_the_file(tmp_path, kind):
    import time
    bomb = _alias_bomb()
    if kind == "scene":
        text = ("version: 1\nname: s\n_defs:\n" + bomb + "objects:\n- name: floor\n"
                "  shape: {type: box, size: [1,1,1]}\n  pose: {xyz: *a7}\n")
        load = pp.Scene.load
    elif kind == "knowledge":
        text = ("version: 1\nobjects:\n  A:\n    _d:\n" + bomb.replace("  a", "      a")
                + "    shape: {type: box, size: *a7}\n    mass: 1\n    cog: [0,0,0]\n"
                "    mu: 0.5\n")
        load = pp.KnowledgeBase.load
    else:
        text = "defs:\n" + bomb + "root: map\ntip: tool_frame\nbase_joints: *a7\n"
        load = pp.RobotConfig.load
    path = tmp_path / "bomb.yaml"
    path.write_text(text)
    assert len(text) < 1000
    t0 = time.perf_counter()
    with pytest.raises(ValueError, match=r"bomb.yaml: .*aliases expand to more than") as e:
        load(path)
    assert time.perf_counter() - t0 < 2.0
    assert len(str(e.value)) < 300


def test_a_recursive_alias_is_refused_naming_the_file(tmp_path):
    path = tmp_path / "rec.yaml"
    path.write_text("version: 1\nname: &n [1, *n]\n")
    with pytest.raises(ValueError, match=r"rec.yaml: .*alias refers to the node that contains"):
        pp.Scene.load(path)


def test_a_few_aliases_still_load(tmp_path):
    path = tmp_path / "a.yaml"
    path.write_text("version: 1\nname: al\nobjects:\n"
                    "- {name: floor, shape: {type: box, size: &s [12, 12, 0.02]},"
                    " pose: {xyz: &z [0, 0, -0.01]}}\n"
                    "- {name: box2, shape: {type: box, size: *s}, pose: {xyz: [3, 0, 0]}}\n")
    scene = pp.Scene.load(path)
    assert [o.name for o in scene.obstacles] == ["floor", "box2"]


@pytest.mark.parametrize("text,needle", [
    ("version: 1\nname: [" + ", ".join(["123456789"] * 2000) + "]\n", r"name: expected a string"),
    ("version: 1\nname: s\nobjects:\n- name: f\n  shape: {type: box, size: ["
     + ", ".join(["1"] * 5000) + "]}\n", r"size: expected a list of 3 numbers"),
    ("version: " + "9" * 4000 + "\n", r"version: version .* is not supported"),
])
def test_echoed_values_in_errors_are_bounded(tmp_path, text, needle):
    path = tmp_path / "long.yaml"
    path.write_text(text)
    with pytest.raises(ValueError, match=needle) as e:
        pp.Scene.load(path)
    assert len(str(e.value)) < len(str(path)) + 250, str(e.value)
    assert "..." in str(e.value)


def test_an_integer_too_long_for_python_is_refused_naming_the_file(tmp_path):
    path = tmp_path / "big.yaml"
    path.write_text("version: 1\nname: s\nrobot_start: {base: [" + "9" * 5000 + ", 0, 0]}\n")
    with pytest.raises(ValueError, match=r"big.yaml: not valid YAML at line 3, column 22: an "
                                         r"integer too long to read"):
        pp.Scene.load(path)


# -- gripper.yaml and the knowledge base: the C++ validators' bounds, at load -----------------
@pytest.mark.parametrize("old,new,needle", [
    ("safety_gain: 1.1", "safety_gain: 0.5", r"controller.safety_gain: must be in \[1, 10\]"),
    ("pivot_gain: 1.1", "pivot_gain: 5.0",
     r"controller.pivot_gain: must be in \[1, safety_gain = 1.1\], got 5"),
    ("min_force: 1.0", "min_force: 90.0",
     r"controller.max_force: must be in \(min_force = 90, 400\), got 80"),
    ("grasp_force: 10.0", "grasp_force: 500.0",
     r"controller.grasp_force: must be in \[min_force = 1, max_force = 80\], got 500"),
    ("grasp_force: 10.0", "grasp_force: 0", r"controller.grasp_force: must be in \[min_force"),
    ("contact_force: 0.3", "contact_force: 100", r"controller.contact_force: must be in \(0, max"),
    ("static_ratio: 1.25", "static_ratio: 0.1", r"contact.static_ratio: must be in \[1, 2\]"),
    ("pad_radius: 0.012", "pad_radius: 0.5", r"contact.pad_radius: must be in \(0, 0.1\]"),
    ("shear_modulus: 190000.0", "shear_modulus: 1e12", r"contact.shear_modulus: must be in"),
    ("delay: 0.004", "delay: 1e6", r"gripper.delay: must be in \[0, 1\)"),
    ("k: 4}", "k: 1e308}", r"pads\[0\].k: must be in \[0.5, 1000\]"),
    ("delta: 0.0050", "delta: 0.5", r"pads\[0\].delta: must be in \(0, 0.1\]"),
])
def test_gripper_yaml_is_refused_where_the_cpp_validators_would_refuse(tmp_path, old, new,
                                                                        needle):
    from pivotplan.grasping import GripperConfig
    text = data_path("gripper.yaml").read_text()
    assert old in text
    path = tmp_path / "gripper.yaml"
    path.write_text(text.replace(old, new, 1))
    with pytest.raises(ValueError, match=needle) as e:
        GripperConfig.load(path)
    assert str(e.value).startswith(str(path))


def test_a_cpp_validator_refusal_names_the_gripper_file_and_the_object():
    """What the load rules do not spell out is refused when the controller or simulator is built,
    naming the config file and the object (the C++ message prefixed)."""
    import dataclasses
    from pivotplan.grasping import GripperConfig
    good = GripperConfig.default()
    bad = dataclasses.replace(good, controller={**good.controller, "max_force": 1e6},
                              source="my_gripper.yaml")
    obj = pp.KnowledgeBase.default()["E"]
    with pytest.raises(ValueError, match=r"^my_gripper.yaml with object 'E': "
                                         r"SlipControllerParams.max_wrench"):
        bad.make_controller(obj)
    with pytest.raises(ValueError, match=r"^my_gripper.yaml with object 'E': GraspSimParams.mu"):
        good.__class__.make_sim(dataclasses.replace(good, source="my_gripper.yaml"), obj, mu=50.0)


@pytest.mark.parametrize("max_force,needle", [
    (80.0, None),
    (0.3, r"controller.max_force: must be in \[0.5, 400\), got 0.3"),  # below approach_force
    (500.0, r"controller.max_force: must be in \(min_force = 0.1, 400\), got 500"),  # max_wrench
])
def test_gripper_max_force_fits_the_controllers_fixed_limits(tmp_path, max_force, needle):
    from pivotplan.grasping import GripperConfig
    text = data_path("gripper.yaml").read_text()
    for old, new in (("min_force: 1.0", "min_force: 0.1"), ("grasp_force: 10.0", "grasp_force: 0.2"),
                     ("contact_force: 0.3", "contact_force: 0.1"),
                     ("max_force: 80.0", f"max_force: {max_force}")):
        assert old in text
        text = text.replace(old, new, 1)
    path = tmp_path / "g.yaml"
    path.write_text(text)
    if needle is None:
        cfg = GripperConfig.load(path)
        cfg.make_controller(pp.KnowledgeBase.default()["E"])  # the C++ check agrees
    else:
        with pytest.raises(ValueError, match=needle):
            GripperConfig.load(path)


def test_knowledge_base_mu_above_the_simulators_range_is_refused(tmp_path):
    text = data_path("objects.yaml").read_text().replace("mu: 0.55", "mu: 1e300", 1)
    path = tmp_path / "kb.yaml"
    path.write_text(text)
    with pytest.raises(ValueError, match=r"kb.yaml.objects.A.mu: must be in \(0, 10\]"):
        pp.KnowledgeBase.load(path)


# -- the trajectories JSON ------------------------------------------------------------------
def _plan_entry():
    return {"object": "A", "success": True, "status": "Success", "pick": "p", "place": "q",
            "start_angle": 0.5, "goal_angle": -0.5,
            "switch_events": [{"t": 0.5, "command": "pivot", "value": 0.0, "sample": 1}],
            "commands": [{"t": 0.0, "command": "open", "value": 0.0, "sample": 0}],
            "trajectory": {"joint_names": ["j1", "pivot_joint"],
                           "points": [{"positions": [0.0, 0.1], "velocities": [0.0, 0.0],
                                       "time_from_start": 0.0},
                                      {"positions": [0.1, 0.2], "time_from_start": 0.5},
                                      {"positions": [0.2, 0.3],
                                       "time_from_start": {"sec": 1, "nanosec": 0}}],
                           "phases": [{"name": "move", "t_start": 0.0, "t_end": 1.0,
                                       "holding": True}]}}


def _edit(path, value):
    def go(entry):
        d = entry
        for k in path[:-1]:
            d = d[k]
        if value is KeyError:
            del d[path[-1]]
        else:
            d[path[-1]] = value
    return go


_PTS = ("trajectory", "points")
BAD_PLAN_ENTRIES = [
    (_edit(("success",), "false"), r"json\[1\].success: expected true or false, got 'false'"),
    (_edit(_PTS + (1, "time_from_start"), -0.1), r"points\[1\].time_from_start: -0.1 s is neg"),
    (_edit(_PTS + (2, "time_from_start"), 0.2),
     r"points\[2\].time_from_start: 0.2 s is before the previous point's 0.5 s"),
    (_edit(_PTS + (1, "time_from_start"), float("nan")),
     r"points\[1\].time_from_start: expected a finite number, got nan"),
    (_edit(_PTS + (2, "time_from_start"), {"sec": "x"}), r"time_from_start.sec: expected a fin"),
    (_edit(_PTS + (1, "positions"), KeyError), r"points\[1\]: missing field 'positions'"),
    (_edit(_PTS + (1, "positions"), [0.0]), r"points\[1\].positions: expected a list of 2 num"),
    (_edit(_PTS + (1, "positions"), [0.0, "a"]), r"points\[1\].positions\[1\]: expected a fin"),
    (_edit(_PTS + (0, "velocities"), [0.0, float("inf")]), r"points\[0\].velocities\[1\]"),
    (_edit(_PTS + (0,), [1, 2]), r"points\[0\]: expected an object"),
    (_edit(_PTS, []), r"trajectory.points: a successful plan has at least one point"),
    (_edit(("trajectory",), []), r"json\[1\].trajectory: expected an object"),
    (_edit(("trajectory", "joint_names"), ["j1", "j1"]), r"joint_names\[1\]: joint 'j1' is named"),
    (_edit(("trajectory", "phases"), [{"name": "x"}]), r"phases\[0\]: missing field 't_start'"),
    (_edit(("switch_events",), [{"command": "pivot"}]), r"switch_events\[0\]: missing field 't'"),
    (_edit(("commands",), [{"t": "x", "command": "grasp"}]), r"commands\[0\].t: expected a fin"),
    (_edit(("object",), KeyError), r"json\[1\]: missing field 'object'"),
    (_edit(("object",), 7), r"json\[1\].object: expected a string"),
    (_edit(("start_angle",), "x"), r"json\[1\].start_angle: expected a finite number"),
]


def test_a_good_plan_entry_reads():
    from pivotplan.views._data import record_from_json
    rec = record_from_json(_plan_entry(), "plans.json[0]")
    assert rec.success is True and rec.t.tolist() == [0.0, 0.5, 1.0]
    assert rec.q.shape == (3, 2) and rec.qd.tolist() == [[0.0, 0.0]] * 3
    failed = _plan_entry()
    failed.update(success=False)
    failed["trajectory"]["points"] = []  # a plan that failed before its first sample
    assert record_from_json(failed, "x").duration == 0.0


@pytest.mark.parametrize("edit,needle", BAD_PLAN_ENTRIES)
def test_bad_plan_entries_are_refused_naming_the_file_plan_and_field(tmp_path, edit, needle):
    import json
    from pivotplan.planner import read_trajectories
    from pivotplan.views.command import read_plans
    bad = _plan_entry()
    edit(bad)
    path = tmp_path / "plans.json"
    path.write_text(json.dumps([_plan_entry(), bad]))
    for read in (read_plans, read_trajectories):
        with pytest.raises(ValueError, match=needle) as e:
            read(path)
        assert str(e.value).startswith(f"{path}[1]"), str(e.value)


def test_an_unreadable_plan_file_is_refused_naming_it(tmp_path):
    from pivotplan.views.command import read_plans
    path = tmp_path / "deep.json"
    path.write_text("[" * 100000 + "]" * 100000)
    with pytest.raises(ValueError, match=r"deep.json: nested too deeply"):
        read_plans(path)
    path.write_bytes(b"[\xff]")
    with pytest.raises(ValueError, match=r"deep.json: not a text file \(byte 1"):
        read_plans(path)
    path.write_text("7")
    with pytest.raises(ValueError, match=r"deep.json: expected a list of plans"):
        read_plans(path)


# -- command-line options: refused by their argparse type, naming the option -----------------
@pytest.mark.parametrize("argv,needle", [
    (["emulate", "--port", "99999"], r"argument --port: must be an integer in \[0, 65535\]"),
    (["emulate", "--port", "-1"], r"argument --port: must be an integer in \[0, 65535\]"),
    (["emulate", "--duration", "-1"], r"argument --duration: must be a finite number >= 0"),
    (["emulate", "--duration", "nan"], r"argument --duration: must be a finite number >= 0"),
    (["emulate", "--rate", "inf"], r"argument --rate: must be a finite number > 0"),
    (["experiment", "sensitivity", "--pivot-tolerance", "nan"], r"argument --pivot-tolerance"),
    (["experiment", "sensitivity", "--pivot-tolerance", "-1"], r"argument --pivot-tolerance"),
    (["experiment", "sensitivity", "--static-ratio", "0.5"], r"argument --static-ratio: .*\[1, 2\]"),
    (["experiment", "stability", "--repetitions", "0"], r"argument --repetitions: must be an "
                                                        r"integer >= 1, got '0'"),
    (["experiment", "stability", "--seed", "-2"], r"argument --seed: must be an integer >= 0"),
    (["calibrate", "--epochs", "0", "x.csv"], r"argument --epochs: must be an integer >= 1"),
    (["calibrate", "--epochs", "-1", "x.csv"], r"argument --epochs: must be an integer >= 1"),
    (["calibrate", "--make-recording", "x.csv", "--samples", "-5"],
     r"argument --samples: must be an integer >= 10, got '-5'"),
    (["calibrate", "--holdout", "nan", "x.csv"], r"argument --holdout: .* in \(0, 0.9\)"),
    (["demo", "--solver", ""], r"argument --solver: must not be empty"),
    (["experiment", "desk", "--solver", " "], r"argument --solver: must not be empty"),
    (["execute", "x.json", "--fifo", "100"], r"argument --fifo: must be an integer in \[0, 99\]"),
    (["emulate", "--port", "abc"], r"argument --port: expected an integer, got 'abc'"),
])
def test_bad_command_line_values_are_refused_naming_the_option(argv, needle, capsys, tmp_path,
                                                               monkeypatch):
    import re
    from pivotplan.cli import main
    monkeypatch.chdir(tmp_path)  # nothing may be written; if it were, here
    with pytest.raises(SystemExit) as e:
        main(argv)
    assert e.value.code == 2
    assert re.search(needle, capsys.readouterr().err)
    assert not list(tmp_path.iterdir())


def test_a_chain_without_joints_is_refused_naming_the_urdf(capsys):
    from pivotplan.cli import main
    urdf = str(data_path("urdf/donbot.urdf"))
    assert main(["model", "--urdf", urdf, "--root", "map", "--tip", "map"]) == 2
    err = capsys.readouterr().err
    assert "donbot.urdf: the chain map -> map has no moving joints" in err, err


# -- names that YAML reads as numbers or null ------------------------------------------------
def test_object_names_must_be_strings_in_the_knowledge_base(tmp_path):
    text = (data_path("objects.yaml").read_text())
    path = tmp_path / "kb.yaml"
    for key, kind in (("1", "number"), ("~", "null"), ("true", "boolean"), ("1.5", "number")):
        path.write_text(text.replace("\n  A:\n", f"\n  {key}:\n", 1))
        with pytest.raises(ValueError, match=rf"kb.yaml.objects: key .* is a {kind}, not a name"):
            pp.KnowledgeBase.load(path)
    path.write_text(text.replace("\n  A:\n", '\n  "1":\n', 1))  # quoted: a name
    assert "1" in pp.KnowledgeBase.load(path)


def test_keys_1_and_quoted_1_do_not_merge(tmp_path):
    text = data_path("objects.yaml").read_text()
    path = tmp_path / "kb.yaml"
    path.write_text(text.replace("\n  A:\n", "\n  1:\n", 1).replace("\n  B:\n", '\n  "1":\n', 1))
    with pytest.raises(ValueError, match=r"kb.yaml.objects: key 1 is a number"):
        pp.KnowledgeBase.load(path)


@pytest.mark.parametrize("section", ["pick_spots", "place_spots", "assignments"])
def test_spot_and_assignment_names_must_be_strings(tmp_path, section):
    data = _scene_dict()
    first = next(iter(data[section]))
    data[section] = {(7 if k == first else k): v for k, v in data[section].items()}
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ValueError, match=rf"scene.yaml.{section}: key 7 is a number, not a name"):
        pp.Scene.load(path)


def test_mesh_link_names_must_be_strings(tmp_path):
    path = tmp_path / "robot.yaml"
    path.write_text("root: map\ntip: tool_frame\nmeshes: {links: {~: exact}}\n")
    with pytest.raises(ValueError, match=r"robot.yaml.meshes.links: key None is a null"):
        pp.RobotConfig.load(path)


# -- planner goals ----------------------------------------------------------------------------
def test_goal_helpers_refuse_bad_values_naming_the_goal_and_field():
    from pivotplan.planner import check_goal
    with pytest.raises(ValueError, match=r"orientation_goal.target: expected a 3x3 matrix, got "
                                         r"shape \(4, 4\)"):
        pp.orientation_goal("tool_frame", np.eye(4))
    with pytest.raises(ValueError, match=r"orientation_goal.target: a reflection"):
        pp.orientation_goal("tool_frame", np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ValueError, match=r"orientation_goal.target: not a rotation matrix"):
        pp.orientation_goal("tool_frame", 2 * np.eye(3))
    with pytest.raises(ValueError, match=r"orientation_goal.target: expected a 3x3 matrix of "
                                         r"numbers, got 'x'"):
        pp.orientation_goal("tool_frame", "x")
    with pytest.raises(ValueError, match=r"orientation_goal.frame: expected a frame"):
        pp.orientation_goal(3, np.eye(3))
    with pytest.raises(ValueError, match=r"joint_goal.targets\['elbow_joint'\]: expected a finite "
                                         r"number, got 'x'"):
        pp.joint_goal({"elbow_joint": "x"})
    with pytest.raises(ValueError, match=r"joint_goal.targets\['elbow_joint'\]: .* got nan"):
        pp.joint_goal({"elbow_joint": float("nan")})
    with pytest.raises(ValueError, match=r"joint_goal.targets: expected a non-empty dict"):
        pp.joint_goal([("elbow_joint", 0.1)])
    with pytest.raises(ValueError, match=r"axis_goal.direction: must not be the zero vector"):
        pp.axis_goal("tool_frame", [0, 0, 1], [0, 0, 0])
    with pytest.raises(ValueError, match=r"position_goal.target: expected 3 numbers, got 'abc'"):
        pp.position_goal("tool_frame", "abc")
    X = np.eye(4)
    X[:3, :3] = np.diag([1.0, -1.0, 1.0])
    with pytest.raises(ValueError, match=r"pose_goal.X_WGoal\[:3, :3\]: a reflection"):
        pp.pose_goal("tool_frame", X)
    X = np.eye(4)
    X[3, 0] = 1.0
    with pytest.raises(ValueError, match=r"pose_goal.X_WGoal: the last row must be"):
        pp.pose_goal("tool_frame", X)
    # dicts given directly (as Planner.plan checks them)
    with pytest.raises(ValueError, match=r"goal 0: missing field\(s\) target of a position goal"):
        check_goal({"kind": "position", "frame": "tool_frame"}, "goal 0")
    with pytest.raises(ValueError, match=r"goal 1: unknown field\(s\) targte of a position goal"):
        check_goal({"kind": "position", "frame": "tool_frame", "target": [1, 0, 1],
                    "targte": [0, 0, 0]}, "goal 1")
    with pytest.raises(ValueError, match=r"goal 2.kind: expected one of position, orientation"):
        check_goal({"kind": "velocity"}, "goal 2")
    with pytest.raises(ValueError, match=r"goal 3: expected a goal dict"):
        check_goal([1, 2], "goal 3")


def test_good_goals_are_unchanged():
    c, s = np.cos(0.3), np.sin(0.3)
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    g = pp.orientation_goal("tool_frame", R)
    assert g["kind"] == "orientation" and np.array_equal(g["target"], R)
    assert pp.joint_goal({"elbow_joint": 1})["targets"] == {"elbow_joint": 1.0}
    X = np.eye(4)
    X[:3, :3], X[:3, 3] = R, [1, 2, 3]
    pos, ori = pp.pose_goal("tool_frame", X)
    assert pos["target"].tolist() == [1, 2, 3] and pos["point"] is None
    assert pp.position_goal("tool_frame", [1, 0, 1], [0, 0, 0.1])["point"].tolist() == [0, 0, 0.1]


# -- from_urdf keyword overrides: the config file's checks ------------------------------------
@pytest.mark.parametrize("kw,needle", [
    (dict(pivot_axis="100"), r"from_urdf.pivot_axis: expected a list of 3 numbers, got '100'"),
    (dict(pivot_axis=[0, 2, 0]), r"from_urdf.pivot_axis: expected a unit axis"),
    (dict(package_dirs="abc"), r"from_urdf.package_dirs: expected a list of names, got 'abc'"),
    (dict(max_gripper_opening=float("inf")), r"from_urdf.max_gripper_opening: expected a finite"),
    (dict(gripper_opening=0.5), r"from_urdf.gripper_opening: 0.5 exceeds max_gripper_opening"),
    (dict(link_meshes=["forearm_link"]), r"from_urdf.link_meshes: expected a mapping, got list"),
    (dict(link_meshes={"forearm_link": "soft"}), r"from_urdf.link_meshes.forearm_link: 'soft' is "
                                                 r"not one of"),
    (dict(meshes="bogus"), r"from_urdf.meshes: 'bogus' is not one of hull, exact, decompose"),
    (dict(security_margin=-1.0), r"from_urdf.security_margin: must be >= 0"),
    (dict(pivot_velocity_limit="fast"), r"from_urdf.pivot_velocity_limit: expected a finite"),
    (dict(base_joints="odom_x_joint"), r"from_urdf.base_joints: expected a list of names"),
    (dict(cache_dir=5), r"from_urdf.cache_dir: expected a string, got 5"),
    (dict(tip=3), r"from_urdf.tip: expected a link name, got 3"),
])
def test_from_urdf_overrides_are_checked_like_the_config_fields(kw, needle):
    urdf = str(data_path("urdf/donbot.urdf"))
    kw = {"root": "map", "tip": "tool_frame", **kw}
    with pytest.raises(ValueError, match=needle):
        pp.RobotModel.from_urdf(urdf, **kw)


def test_from_urdf_overrides_take_python_values_as_before(tmp_path):
    urdf = str(data_path("urdf/donbot.urdf"))
    m = pp.RobotModel.from_urdf(urdf, "map", "tool_frame", pivot_axis=np.array([0.0, -1.0, 0.0]),
                                base_joints=("odom_x_joint",), pivot_velocity_limit=np.float32(2),
                                package_dirs=[tmp_path], security_margin=None)
    o = m.options
    assert list(o.pivot_axis_T) == [0.0, -1.0, 0.0] and o.base_joints == ["odom_x_joint"]
    assert o.pivot_velocity_limit == 2.0 and o.package_dirs == [str(tmp_path.resolve())]
    # an override of a config leaves the config as it was
    cfg = pp.RobotConfig.load(data_path("urdf/donbot.yaml"))
    before = (list(cfg.base_joints), dict(cfg.mesh_links))
    pp.RobotModel.from_urdf(None, config=cfg, base_joints=["odom_x_joint"],
                            link_meshes={"base_link": "exact"})
    assert (cfg.base_joints, cfg.mesh_links) == before


# -- calibrate: no non-finite model is written -------------------------------------------------
def test_calibrate_refuses_to_write_a_non_finite_model(tmp_path, capsys):
    from pivotplan import calibrate
    from pivotplan.cli import main
    rec = tmp_path / "huge.csv"
    calibrate.save_recording(rec, np.full((40, 25), 1e308), np.full((40, 6), 1e308))
    out = tmp_path / "out" / "linear.txt"
    assert main(["calibrate", str(rec), "--model", "linear", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert f"the linear model fitted from {rec}" in err and "is not finite" in err, err
    assert not out.exists() and not out.parent.exists()
    cal = calibrate.fit(np.random.default_rng(0).normal(size=(40, 25)),
                        np.random.default_rng(1).normal(size=(40, 6)), "linear")
    cal.output_scale[2] = np.inf
    with pytest.raises(ValueError, match=r"c.txt: the linear calibration: output_scale is not "
                                         r"finite"):
        calibrate.write_calibration(tmp_path / "c.txt", cal)
    assert not (tmp_path / "c.txt").exists()


# -- allowed-collision matrix files: self pairs and bodies the robot does not have -------------
def _acm_file(tmp_path, extra: str):
    acm = pp.AllowedCollisionMatrix()
    acm.allow("base_link", "arm_mount_link")
    path = tmp_path / "acm.yaml"
    acm.save(str(path))
    path.write_text(path.read_text().rstrip("\n") + "\n" + extra)
    return path


def test_an_acm_self_pair_is_refused_naming_the_file_and_line(tmp_path):
    path = _acm_file(tmp_path, "  - [wrist_1_link, wrist_1_link, never]\n")
    n = path.read_text().splitlines().index("  - [wrist_1_link, wrist_1_link, never]") + 1
    with pytest.raises(ValueError, match=rf"acm.yaml:{n}: pair \[wrist_1_link, wrist_1_link\] "
                                         rf"names body 'wrist_1_link' twice"):
        pp.planner.load_acm(path)


@pytest.mark.parametrize("body", ["wrist_1_linkk", "shelf_back"])
def test_an_acm_body_the_robot_lacks_is_refused_naming_the_file_and_line(tmp_path, body):
    path = _acm_file(tmp_path, f"  - [{body}, wrist_2_link, user]\n")
    n = len(path.read_text().splitlines())
    with pytest.raises(ValueError, match=rf"acm.yaml:{n}: '{body}' is not a link of the robot "
                                         rf"\(donbot.urdf\)"):
        pp.Planner(pp.RobotModel.default(), pp.Scene.builtin("shelf"), acm=path)
    acm = pp.planner.load_acm(path)  # given as a matrix: named as the planner's argument
    with pytest.raises(ValueError, match=rf"Planner: acm: '{body}' is not a link"):
        pp.Planner(pp.RobotModel.default(), pp.Scene.builtin("shelf"), acm=acm)


def test_a_good_acm_file_is_used(tmp_path):
    path = _acm_file(tmp_path, "  - [wrist_1_link, wrist_2_link, user]\n")
    planner = pp.Planner(pp.RobotModel.default(), pp.Scene.builtin("shelf"), acm=path)
    assert planner.allowed_collisions.is_allowed("wrist_2_link", "wrist_1_link")


def test_unknown_fields_of_mixed_key_types_are_listed(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text("version: 1\nname: s\n1: a\nzz: b\n" + "k" * 300 + ": c\n")
    with pytest.raises(ValueError, match=r"s.yaml: unknown field\(s\) 1, 'kkk+\.\.\.k+', zz$"):
        pp.Scene.load(path)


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


def test_a_model_error_names_the_config_field_or_keyword_not_the_cpp_option(tmp_path):
    # Before, these named ModelOptions.finger_joints, a name the config file does not use.
    urdf = tmp_path / "robot.urdf"
    urdf.write_text(data_path("urdf/donbot.urdf").read_text())
    twice = ["gripper_left_finger_joint", "gripper_left_finger_joint"]
    path = tmp_path / "robot.yaml"
    path.write_text(yaml.safe_dump({**_DONBOT_CONFIG, "urdf": "robot.urdf",
                                    "finger_joints": twice}))
    with pytest.raises(ValueError, match=r"robot.yaml.finger_joints lists joint "
                                         r"'gripper_left_finger_joint' twice"):
        pp.RobotModel.from_urdf(None, config=str(path))
    with pytest.raises(ValueError, match=r"from_urdf.base_joints lists joint 'odom_x_joint' twice"):
        pp.RobotModel.from_urdf(None, config=str(path), finger_joints=twice[:1],
                                base_joints=["odom_x_joint", "odom_x_joint"])


@pytest.mark.parametrize("old,new,overrides,needle", [
    ('name="tool0_joint"', 'name="pivot_joint"', {},
     r"config.pivot_joint 'pivot_joint' is the name of a joint of the URDF"),
    ("", "", {"pivot_joint": "wrist_3_joint"},
     r"config.pivot_joint 'wrist_3_joint' is the name"),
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
