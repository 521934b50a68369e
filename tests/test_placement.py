"""Placement and naming checks of pick-and-place requests (issue 10): a place must stand on a
surface, an object's name is its own, a grasp frame is rigid and points down, request fields
have their types. References are computed here from the scene's boxes (all axis-aligned in the
bundled shelf), not through the planner's support query."""
from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

import pivotplan as pp
from pivotplan import _core
from pivotplan.scene import Scene, Spot, make_obstacle, pose_matrix


@pytest.fixture(scope="module")
def model():
    return pp.RobotModel.default()


@pytest.fixture(scope="module")
def shelf(model):
    planner = pp.Planner(model, pp.Scene.builtin("shelf"))
    planner.scene.put(planner.knowledge["A"], "floor_1")
    return planner


def _checked(planner, obj, **kw):
    """The request, through both C++ checks (nothing is planned)."""
    r, info, _, _ = planner.request(obj, **kw)
    _core.validate_request(r, planner.model.robot_dof)
    _core.validate_request_in_scene(r, planner.scene.world)
    return r


def _box_faces(scene):
    """(name, top z, x range, y range) of the scene's axis-aligned boxes."""
    out = []
    for o in scene.obstacles:
        if o.shape.type.name != "Box":
            continue
        c, s = np.asarray(o.X_WS)[:3, 3], np.asarray(o.shape.size)
        out.append((o.name, c[2] + s[2] / 2, (c[0] - s[0] / 2, c[0] + s[0] / 2),
                    (c[1] - s[1] / 2, c[1] + s[1] / 2)))
    return out


def _nearest_face(scene, p):
    """Nearest top face to point p (clamped into each rectangle)."""
    best = None
    for name, z, (x0, x1), (y0, y1) in _box_faces(scene):
        q = np.array([min(max(p[0], x0), x1), min(max(p[1], y0), y1), z])
        d = float(np.linalg.norm(p - q))
        if best is None or d < best[1]:
            best = (name, d)
    return best


def test_mid_air_place_is_refused_naming_the_place_and_the_nearest_surface(shelf):
    info = shelf.knowledge["C"]
    p = np.array([1.5, 0.0, 0.9])
    # C hangs below the grasp point: its bottom at z = 0.9 - (shape_center 0.045 + 0.13 / 2)
    bottom = 0.9 - (info.bounds_hi()[2])
    assert bottom == pytest.approx(0.79)
    name, d = _nearest_face(shelf.scene, np.array([1.5, 0.0, bottom]))
    assert name == "layer_0.93" and d == pytest.approx(math.hypot(0.5, 0.14))  # its front edge
    with pytest.raises(ValueError) as e:
        shelf.plan_pick_and_place("C", place=p)
    msg = str(e.value)
    assert "p_WPlace (1.500, 0.000, 0.900)" in msg and "not supported" in msg
    assert f"nearest surface: the top of '{name}' (z = 0.930 m), {d:.3f} m away" in msg
    assert "z = 0.790" in msg and "require_support" in msg
    # opting out: the same place passes both checks
    r = _checked(shelf, "C", place=p, require_support=False)
    assert r.place_support == "" and not r.require_support


@pytest.mark.parametrize("gap,ok", [(0.003, True), (0.0, True), (-0.0015, True),
                                    (-0.003, False), (0.0099, True), (0.0101, False)])
def test_place_point_on_a_layer_within_the_tolerance(shelf, gap, ok):
    info = shelf.knowledge["C"]
    below = info.bounds_hi()[2]
    p = np.array([2.2, 0.1, 0.6 + below + gap])  # over layer_0.60 (x 2.0..2.5, |y| < 0.48)
    if ok:
        r = _checked(shelf, "C", place=p)
        assert r.place_support == "layer_0.60"  # the support the request carries for 'lower'
    else:
        with pytest.raises(ValueError, match="not supported"):
            _checked(shelf, "C", place=p)
    # a larger tolerance carries the 10.1 mm gap
    r = _checked(shelf, "C", place=p, support_tolerance=0.02) if gap > 0 else None
    assert r is None or r.place_support == "layer_0.60"


def test_place_beside_the_layer_is_refused_even_at_its_height(shelf):
    info = shelf.knowledge["C"]
    below = info.bounds_hi()[2]
    p = np.array([2.2, 0.55, 0.6 + below + 0.003])  # |y| = 0.55 > 0.48: beside the layer
    with pytest.raises(ValueError, match="nearest surface: the top of 'layer_0.60'"):
        _checked(shelf, "C", place=p)


def _crate_scene():
    """A crate on its side (rpy = (pi/2, 0, pi/2)): 0.4 x 0.2 x 0.1 at (2.2, 0, 0.1): its top
    at 0.1 + 0.2 / 2 = 0.2 with footprint x in 2.2 +- 0.05, y in +- 0.2 (worked by hand:
    x_S -> y_W, y_S -> z_W, z_S -> x_W)."""
    floor = make_obstacle("floor", "box", (8, 8, 0.02), pose_matrix([0, 0, -0.01]))
    crate = make_obstacle("crate", "box", (0.4, 0.2, 0.1),
                          pose_matrix([2.2, 0, 0.1], [math.pi / 2, 0, math.pi / 2]))
    return Scene("crate", [floor, crate], {"floor_1": Spot("floor_1", (0.75, 0.7), "floor")},
                 {"crate": Spot("crate", (2.2, 0.15), "crate")})


def test_rotated_support_top_height_and_footprint(model):
    scene = _crate_scene()
    crate = scene.obstacle("crate")
    assert crate.top_z() == pytest.approx(0.2, abs=1e-12)
    face = crate.support_face()
    assert face.height_at([2.2, 0.15]) == pytest.approx(0.2, abs=1e-12)
    assert face.covers([2.24, 0.19]) and not face.covers([2.26, 0.0])
    assert not face.covers([2.2, 0.21])
    planner = pp.Planner(model, scene)
    info = planner.knowledge["C"]
    r = _checked(planner, "C", pick="floor_1", place="crate")
    below = info.bounds_hi()[2]
    assert r.p_WPlace[2] == pytest.approx(0.2 + below + 0.003)
    assert r.place_support == "crate"
    # inside the unrotated footprint (x in 2.2 +- 0.2), outside the rotated one
    p = np.array([2.28, 0.0, 0.2 + below + 0.003])
    with pytest.raises(ValueError, match="nearest surface: the top of 'crate'"):
        _checked(planner, "C", pick="floor_1", place=p)


def test_scene_file_spot_must_stand_on_its_surface(tmp_path):
    scene = _crate_scene()
    scene.save(tmp_path / "ok.yaml")
    assert Scene.load(tmp_path / "ok.yaml").place_spots["crate"].xy == (2.2, 0.15)
    data = scene.to_dict()
    data["place_spots"]["crate"]["xy"] = [2.28, 0.0]
    (tmp_path / "bad.yaml").write_text(yaml.safe_dump(data))
    with pytest.raises(ValueError, match=r"bad.yaml.place_spots.crate.xy: \[2.28, 0.0\] is not on "
                                         r"the top face of 'crate'"):
        Scene.load(tmp_path / "bad.yaml")


def _renamed(obj, name: str):
    """A copy of a knowledge-base object under another name."""
    out = pp.ObjectModel(obj)
    out.name = name
    return out


def test_object_named_like_an_obstacle_is_refused_naming_both(model, shelf, tmp_path):
    floorish = _renamed(shelf.knowledge["C"], "shelf_back")
    with pytest.raises(ValueError, match="object 'shelf_back' and the scene's obstacle "
                                         "'shelf_back' share a name.*unique"):
        shelf.plan_pick_and_place(floorish, pick="floor_3", place="layer_0.60")
    # scene.put would have moved the shelf's back wall: refused, nothing moved
    X = np.asarray(shelf.scene.obstacle("shelf_back").X_WS).copy()
    with pytest.raises(ValueError, match="'shelf_back'.*share a name"):
        shelf.scene.put(floorish, "floor_3")
    np.testing.assert_array_equal(np.asarray(shelf.scene.obstacle("shelf_back").X_WS), X)
    # a knowledge base naming an object like an obstacle: refused when the planner is made
    kb = pp.KnowledgeBase({"layer_0.60": _renamed(shelf.knowledge["B"], "layer_0.60")}, "kb.yaml")
    with pytest.raises(ValueError, match="object 'layer_0.60' of kb.yaml and the obstacle "
                                         "'layer_0.60' of scene 'shelf'"):
        pp.Planner(model, shelf.scene, knowledge=kb)


def test_the_object_obstacle_must_stand_at_the_pick(shelf):
    # A stands at floor_1 (0.75, 0.70); a pick at floor_3 (1.05, 0.70) is 0.3 m away
    r = _checked(shelf, "A", pick="floor_1", place="layer_0.60")
    assert r.object_name == "A"
    with pytest.raises(ValueError, match="obstacle 'A'.*not the object at the pick: it stands "
                                         "0.300 m from"):
        _checked(shelf, "A", pick="floor_3", place="layer_0.60")


def test_grasp_frames_must_be_rigid_and_point_down(shelf):
    X = _core.grasp_frame(np.array([2.2, 0.0, 0.8]), np.array([1.0, 0.0, 0.0]))
    info = shelf.knowledge["C"]
    X[2, 3] = 0.6 + info.bounds_hi()[2] + 0.003
    r = _checked(shelf, "C", place=X)
    assert r.place_support == "layer_0.60"
    sheared = X.copy()
    sheared[0, 1] += 0.2
    with pytest.raises(ValueError, match="place: the 4x4 grasp frame is not a rigid transform"):
        shelf.request("C", place=sheared)
    tilted = X.copy()
    tilted[:3, :3] = tilted[:3, :3] @ pose_matrix([0, 0, 0], [0.3, 0, 0])[:3, :3]
    with pytest.raises(ValueError, match="pick: a grasp frame's z axis points down"):
        shelf.request("C", pick=tilted)


@pytest.mark.parametrize("field,value,needle", [
    ("grasp_force", "10", "grasp_force: expected float"),
    ("grasp_force", True, "grasp_force: expected float"),
    ("hold_angle", 1, "hold_angle: expected bool"),
    ("require_support", "no", "require_support: expected bool"),
    ("support_tolerance", -0.01, "support_tolerance"),
    ("support_tolerance", math.nan, "support_tolerance"),
    ("q0", [[1, 2]], "q0: expected ndarray"),
    ("start_angle", "up", "start_angle: expected a number or None"),
    # verification work grows as 1 / verify_step: 1e-11 m did not finish in 300 s
    ("verify_step", 1e-6, r"verify_step: must be >= 1e-05 m, got 1e-06"),
])
def test_request_fields_of_the_wrong_type_or_range_name_the_field(shelf, field, value, needle):
    with pytest.raises(ValueError, match=needle):
        _checked(shelf, "C", place="layer_0.60", **{field: value})


def test_a_grasp_force_the_gripper_cannot_apply_is_refused(shelf):
    # Before, the plan carried it and only the simulator (or the gripper) refused it.
    from pivotplan.grasping import GripperConfig
    ctl = GripperConfig.default().controller
    lo, hi = ctl["min_force"], ctl["max_force"]
    for f in (0.5 * lo, 1.01 * hi):
        with pytest.raises(ValueError, match=rf"grasp_force {f:g} N is outside the gripper's "
                                             rf"\[min_force, max_force\] = \[{lo:g}, {hi:g}\] N"):
            shelf.request("C", place="layer_0.60", grasp_force=f)
    for f in (lo, hi):
        r, *_ = shelf.request("C", place="layer_0.60", grasp_force=f)
        assert r.grasp_force == f


def test_an_object_whose_cog_is_off_its_axis_is_refused_naming_p_ocog(shelf):
    # Hanging vertical and standing upright contradict each other: E with its CoG 1 mm off z_O
    # left the lift Stuck with "blocked by a limit or an obstacle".
    e = pp.ObjectModel(shelf.knowledge["E"])
    cz = float(e.p_OCog[2])
    for dy, ok in ((0.3e-3, True), (1e-3, False), (0.02, False)):
        e.p_OCog = np.array([0.0, dy, cz])
        tilt = math.degrees(math.atan2(dy, abs(cz)))  # the closed form the message quotes
        assert (tilt <= 0.5) == ok
        if ok:
            _checked(shelf, e, place="layer_0.60")
        else:
            with pytest.raises(ValueError, match=rf"object.p_OCog: the CoG is {dy * 1e3:g} mm off "
                                                 rf"the object's z axis \({tilt:g} deg"):
                _checked(shelf, e, place="layer_0.60")
    # a CoG above the grasp point (z_O points down): it would hang upside down
    e.p_OCog = np.array([0.0, 0.0, -cz])
    with pytest.raises(ValueError, match=r"object.p_OCog: the CoG is 0 mm off the object's z "
                                         r"axis \(180 deg"):
        _checked(shelf, e, place="layer_0.60")


def test_pick_given_as_a_mapping_names_the_pick(shelf):
    with pytest.raises(ValueError, match="pick: expected a spot name, a grasp point"):
        shelf.request("C", pick={"x": 1})
