"""One object type: the knowledge base's objects are the C++ ObjectModel that the planner, the
robot model, the grasp simulator and the plan files carry; its derived face and inertia are
those the Python layer used to compute (written out here from the objects.yaml fields)."""
from __future__ import annotations

import math

import numpy as np
import pytest

import pivotplan as pp
from pivotplan import _core
from pivotplan.grasping import GripperConfig
from pivotplan.knowledge import object_entry, object_from_entry


@pytest.fixture(scope="module")
def kb():
    return pp.KnowledgeBase.default()


def _yaml_fields(name):
    """The object's fields straight from objects.yaml (no pivotplan parsing)."""
    import yaml
    raw = yaml.safe_load(pp.data_path("objects.yaml").read_text())["objects"][name]
    sh = raw["shape"]
    size = (sh["size"] if sh["type"] == "box" else [2 * sh["radius"], 2 * sh["radius"],
                                                    sh["length"]])
    return raw, np.array(size, float), np.array(raw.get("shape_center", raw["cog"]), float)


@pytest.mark.parametrize("name", list("ABCDE"))
def test_knowledge_base_objects_are_object_models_with_the_files_values(kb, name):
    o = kb[name]
    raw, size, centre = _yaml_fields(name)
    assert type(o) is pp.ObjectModel and pp.ObjectInfo is pp.ObjectModel
    assert (o.name, o.mass, o.mu, o.description) == (name, raw["mass"], raw["mu"],
                                                     raw["description"])
    assert np.array_equal(o.p_OCog, raw["cog"]) and np.array_equal(o.X_OS[:3, 3], centre)
    assert np.array_equal(o.extent(), size) and o.width == raw.get("width", size[0])
    # The sim's face and the controller's inertia: the formulas the Python layer used before
    # (grasping.object_face / object_inertia), bit for bit.
    half_y, half_z = size[1] / 2, size[2] / 2
    assert np.array_equal(o.face_lo(), [min(centre[1] - half_y, 0.0), min(centre[2] - half_z, 0.0)])
    assert np.array_equal(o.face_hi(), [max(centre[1] + half_y, 0.0), max(centre[2] + half_z, 0.0)])
    assert math.isnan(o.inertia)
    assert o.inertia_cog() == raw["mass"] * (size[1] * size[1] + size[2] * size[2]) / 12.0
    cog = np.array(raw["cog"], float)
    assert o.inertia_grasp_point() == pytest.approx(o.inertia_cog() + raw["mass"] * (cog[1:] @ cog[1:]),
                                                    rel=1e-15)


def test_every_layer_takes_the_same_object(kb):
    e = kb["E"]
    robot = pp.RobotModel.default()
    held = robot.copy()
    held.attach_object(e)
    assert held.has_object and held.gripper_opening == e.width
    sp, obj, g, s = GripperConfig.default().sim_parts(e)
    assert type(obj) is pp.ObjectModel and obj is not e
    assert np.array_equal(obj.face_lo(), e.face_lo()) and obj.inertia_cog() == e.inertia_cog()
    sim = _core.GraspSim(sp, obj, g, s)
    assert sim.object.name == "E"
    planner = pp.Planner(robot, pp.Scene.builtin("desk"))
    r, info, _, _ = planner.request("E")
    assert type(r.object) is pp.ObjectModel and r.object.mass == e.mass


def test_the_knowledge_base_hands_out_copies(kb):
    a = kb["B"]
    a.mass = 9.0
    assert kb["B"].mass == 0.52


def test_entry_round_trip_keeps_every_field(kb):
    for name in kb:
        o = kb[name]
        o.inertia = 1.5e-3 if name == "C" else o.inertia  # a given inertia survives too
        back = object_from_entry(name, object_entry(o), "entry")
        for f in ("name", "description", "mass", "width", "mu"):
            assert getattr(back, f) == getattr(o, f), f
        assert np.array_equal(back.p_OCog, o.p_OCog) and np.array_equal(back.X_OS, o.X_OS)
        assert np.array_equal(back.extent(), o.extent()) and back.shape.type == o.shape.type
        assert (math.isnan(back.inertia) and math.isnan(o.inertia)) or back.inertia == o.inertia


def test_what_an_entry_cannot_say_is_refused(kb):
    o = kb["B"]
    X = np.eye(4)
    X[:3, :3] = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]
    o.X_OS = X
    with pytest.raises(ValueError, match="X_OS is rotated"):
        object_entry(o)
    o = kb["B"]
    o.shape = pp.Shape.sphere(0.03)
    with pytest.raises(ValueError, match="sphere"):
        object_entry(o)
    with pytest.raises(ValueError, match=r"entry\.inertia: must be >= 0"):
        object_from_entry("X", {**object_entry(kb["B"]), "inertia": -1.0}, "entry")


def test_construction_checks_name_the_field():
    with pytest.raises(ValueError, match=r"ObjectModel 'X'\.mass"):
        pp.ObjectModel(name="X", mass=-1.0, p_OCog=[0, 0, 0], shape=pp.Shape.sphere(0.02))
    with pytest.raises(ValueError, match=r"'X'\.shape.*radius"):
        pp.ObjectModel(name="X", mass=1.0, p_OCog=[0, 0, 0], shape=pp.Shape.sphere(-0.02))
    with pytest.raises(ValueError, match=r"'X'\.inertia"):
        pp.ObjectModel(name="X", mass=1.0, p_OCog=[0, 0, 0], shape=pp.Shape.sphere(0.02),
                       inertia=-1.0)
    with pytest.raises(TypeError):  # no silent default shape or CoG
        pp.ObjectModel(name="X", mass=1.0)


def test_the_sim_refuses_an_object_without_a_known_face():
    o = pp.ObjectModel(name="M", mass=0.3, p_OCog=[0, 0, 0.05],
                       shape=pp.Shape.mesh("/nonexistent/thing.stl"), width=0.05, mu=0.5)
    cfg = GripperConfig.default()
    sp, _, g, s = cfg.sim_parts(pp.ObjectModel.stock_box())
    with pytest.raises(ValueError, match="ObjectModel.inertia"):  # no uniform-solid value
        _core.GraspSim(sp, o, g, s)
    o.inertia = 1e-3
    with pytest.raises(ValueError, match="ObjectModel.shape: its face"):
        _core.GraspSim(sp, o, g, s)
