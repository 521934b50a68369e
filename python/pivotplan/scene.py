"""Scenes: the static environment (floor, desk, shelf gondola), pick spots and place spots.

A scene file is YAML (see ``data/scenes/*.yaml``)::

    version: 1
    name: shelf
    objects:                       # static obstacles
      - name: floor
        shape: {type: box, size: [8, 8, 0.02]}      # or cylinder {radius, length}, sphere {radius}
        pose: {xyz: [0, 0, -0.01], rpy: [0, 0, 0]}  # [m], [rad] (roll, pitch, yaw about x, y, z)
    pick_spots:                    # where objects stand before the pick
      floor_1: {xy: [0.85, 0.3], surface: floor, forward: [1, 0, 0]}
    place_spots:                   # where they go
      layer_0.60: {xy: [2.25, 0.0], surface: layer_0.60, forward: [1, 0, 0]}
    assignments:                   # default (pick, place) per object
      A: [floor_1, layer_0.60]
    robot_start: {base: [0, 0, 0], arm: [0, -1.8, 1.9, -1.7, -1.57, 0]}
    acm: robot_acm.yaml            # optional: the robot's allowed-collision matrix (a file
                                   # AllowedCollisionMatrix.save wrote; relative to this file)

A spot's ``surface`` names the obstacle the object stands on: the object's bottom is put on that
obstacle's top face at ``xy``; ``forward`` is the horizontal direction the gripper tilts toward
for positive angles (into the shelf at a place spot).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ._data import data_path
from ._yaml import Fields, SchemaError, load_yaml, show

# Layer heights of the shelf gondola [m] (top faces), as in the paper's experiments.
SHELF_LAYERS = (0.2, 0.6, 0.93, 1.31)
DESK_HEIGHTS = (0.2, 0.72, 1.31)
# A start posture with the gripper pointing down in front of the robot (UR5 joints) [rad].
DEFAULT_ARM_START = (0.0, -1.9, 1.9, -math.pi / 2, -math.pi / 2, 0.0)


def rpy_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll) (URDF convention)."""
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def matrix_rpy(R) -> list[float]:
    """Roll, pitch, yaw [rad] with R = Rz(yaw) Ry(pitch) Rx(roll); at pitch = +-pi/2 (gimbal
    lock) roll is set to 0 and yaw carries the whole rotation about the vertical."""
    R = np.asarray(R, float)
    sp = -R[2, 0]
    if abs(sp) > 1.0 - 1e-12:
        pitch = math.copysign(math.pi / 2, sp)
        # R = Rz(yaw) Ry(+-pi/2): R[0,1] = -sin(yaw), R[1,1] = cos(yaw)
        return [0.0, pitch, math.atan2(-R[0, 1], R[1, 1])]
    return [math.atan2(R[2, 1], R[2, 2]), math.asin(sp), math.atan2(R[1, 0], R[0, 0])]


def pose_matrix(xyz, rpy=(0.0, 0.0, 0.0)) -> np.ndarray:
    X = np.eye(4)
    X[:3, :3] = rpy_matrix(*rpy)
    X[:3, 3] = xyz
    return X


def make_obstacle(name: str, shape_type: str, dims, X_WS):
    """A pivotplan.Obstacle (the C++ type) from a shape kind ('box' size, 'cylinder' radius and
    length, 'sphere' radius) and its pose X_WS (4x4)."""
    from . import _core
    if shape_type == "box":
        shape = _core.Shape.box(*dims)
    elif shape_type == "cylinder":
        shape = _core.Shape.cylinder(*dims)
    elif shape_type == "sphere":
        shape = _core.Shape.sphere(*dims)
    else:
        raise ValueError(f"obstacle {name!r}: unknown shape type {shape_type!r}")
    return _core.Obstacle(name, shape, np.asarray(X_WS, float))


def shape_kind(o) -> str:
    """'box', 'cylinder', 'sphere', 'capsule' or 'mesh' of an Obstacle's shape."""
    return o.shape.type.name.lower()


def shape_dims(o) -> tuple:
    """An Obstacle's dimensions as a scene file gives them: box (sx, sy, sz), cylinder
    (radius, length), sphere (radius,) [m]."""
    s, kind = o.shape, shape_kind(o)
    if kind == "box":
        return tuple(float(v) for v in s.size)
    if kind in ("cylinder", "capsule"):
        return (float(s.radius), float(s.length))
    return (float(s.radius),)


def same_shape(a, b) -> bool:
    """True if two pivotplan.Shapes have the same type and dimensions."""
    return (a.type == b.type and np.array_equal(np.asarray(a.size), np.asarray(b.size))
            and a.radius == b.radius and a.length == b.length)


def obstacle_to_dict(o) -> dict:
    """The scene-file form of an Obstacle."""
    s = o.shape
    kind = s.type.name.lower()
    shape = {"type": kind}
    if kind == "box":
        shape["size"] = [float(v) for v in s.size]
    elif kind == "cylinder":
        shape["radius"], shape["length"] = float(s.radius), float(s.length)
    else:
        shape["radius"] = float(s.radius)
    X = np.asarray(o.X_WS)
    return {"name": o.name, "shape": shape,
            "pose": {"xyz": [float(v) for v in X[:3, 3]],
                     "rpy": [round(v, 12) for v in matrix_rpy(X[:3, :3])]}}


@dataclass
class Spot:
    """Where an object stands: xy [m] on the top face of `surface`, `forward` horizontal."""

    name: str
    xy: tuple
    surface: str
    forward: tuple = (1.0, 0.0, 0.0)

    def to_dict(self) -> dict:
        return {"xy": [float(v) for v in self.xy], "surface": self.surface,
                "forward": [float(v) for v in self.forward]}


class Scene:
    """A scene: the world (a C++ PlanningScene: obstacles and the robot's configuration) plus
    the task knowledge around it (pick and place spots, default assignments, a start posture).

    Planning never changes it; ``scene.apply(plan)`` does, explicitly: the object leaves its
    pick spot, stands at its place, and the robot is where the plan ended.

    acm: the robot's allowed-collision matrix in this scene (an AllowedCollisionMatrix, a file
    path, or None: the planner's default, the robot's cached matrix); a Planner made for the
    scene uses it unless given its own."""

    def __init__(self, name: str, obstacles: list, pick_spots: dict, place_spots: dict,
                 assignments: dict | None = None,
                 robot_start: tuple = (0.0, 0.0, 0.0) + DEFAULT_ARM_START,
                 source: str = "<builtin>", world=None, acm=None):
        from . import _core
        from .planner import load_acm
        self.acm_path = str(Path(acm).resolve()) if isinstance(acm, (str, Path)) else None
        self.acm = None if acm is None else load_acm(acm, f"scene {name!r}")
        self.name = name
        self.pick_spots = dict(pick_spots)
        self.place_spots = dict(place_spots)
        self.assignments = dict(assignments or {})
        self.robot_start = tuple(robot_start)
        self.source = source
        self.world = world if world is not None else _core.PlanningScene(list(obstacles))

    @property
    def obstacles(self) -> list:
        """The world's obstacles (pivotplan.Obstacle), in order."""
        return list(self.world.obstacles)

    def copy(self) -> "Scene":
        """An independent copy (its own world)."""
        out = Scene(self.name, [], dict(self.pick_spots), dict(self.place_spots),
                    dict(self.assignments), tuple(self.robot_start), self.source,
                    self.world.copy())
        out.acm, out.acm_path = self.acm, self.acm_path
        return out

    # -- construction ---------------------------------------------------------------------
    @classmethod
    def builtin(cls, name: str, height: float = 0.72) -> "Scene":
        """The paper's scenes: "desk" (a desk of `height` m: 0.2, 0.72 or 1.31 in the paper)
        and "shelf" (a gondola with layers at 0.2, 0.6, 0.93 and 1.31 m)."""
        if name == "desk":
            return _desk_scene(height)
        if name == "shelf":
            return _shelf_scene()
        raise ValueError(f"unknown builtin scene {name!r} (desk, shelf)")

    @classmethod
    def load(cls, path: str | Path) -> "Scene":
        """Load and check a scene file; errors name the file and field."""
        path = Path(path)
        top = Fields(load_yaml(path), str(path))
        top.version()
        name = top.string("name", path.stem)
        obstacles = []
        raw = top.raw("objects", [])
        if not isinstance(raw, list):
            raise SchemaError(f"{path}.objects: expected a list")
        seen = set()
        for i, item in enumerate(raw):
            f = Fields(item, f"{path}.objects[{i}]")
            ob = _parse_obstacle(f)
            if ob.name in seen:
                raise SchemaError(f"{f.where}.name: duplicate obstacle name {ob.name!r}")
            seen.add(ob.name)
            obstacles.append(ob)
        by_name = {o.name: o for o in obstacles}
        picks = _parse_spots(top, "pick_spots", by_name)
        places = _parse_spots(top, "place_spots", by_name)
        assignments = {}
        if top.has("assignments"):
            asg = top.mapping("assignments")
            for obj in asg.names():
                pair = asg.data[obj]
                if (not isinstance(pair, list) or len(pair) != 2
                        or not all(isinstance(x, str) for x in pair) or pair[0] not in picks
                        or pair[1] not in places):
                    raise SchemaError(f"{asg.where}.{obj}: expected [pick_spot, place_spot] "
                                      f"naming spots of this scene, got {show(pair)}")
                assignments[str(obj)] = (pair[0], pair[1])
        start = tuple(DEFAULT_ARM_START)
        base = (0.0, 0.0, 0.0)
        if top.has("robot_start"):
            rs = top.mapping("robot_start")
            base = tuple(rs.vector("base", 3, [0.0, 0.0, 0.0]))
            start = tuple(rs.vector("arm", 6, list(DEFAULT_ARM_START)))
            rs.check_unknown()
        acm = None
        if top.has("acm"):
            acm = path.parent / top.string("acm")
            if not acm.is_file():
                raise SchemaError(f"{path}.acm: allowed-collision matrix file {str(acm)!r} "
                                  f"not found")
        top.check_unknown()
        return cls(name, obstacles, picks, places, assignments, base + start, str(path),
                   acm=acm)

    # -- the world: items and plans ------------------------------------------------------------
    def put(self, obj, spot, kind: str = "pick") -> None:
        """Stand object `obj` (an ObjectModel) at a spot (a name of this scene or a Spot): it
        becomes an obstacle named like the object (moved there if it stands elsewhere)."""
        from . import _core
        sp = spot if isinstance(spot, Spot) else self.spot(spot, kind)
        p = self.grasp_point(sp, obj)
        X_WO = _core.grasp_frame(p, np.asarray(sp.forward, float))
        X = X_WO @ obj.X_OS
        if self.world.has_obstacle(obj.name):
            other = self.world.obstacle(obj.name)
            if not same_shape(other.shape, obj.shape):
                raise ValueError(f"scene.put: the object {obj.name!r} and the scene's obstacle "
                                 f"{obj.name!r} ({shape_kind(other)} {shape_dims(other)}) share "
                                 f"a name; names must be unique across objects and obstacles")
            self.world.move_obstacle(obj.name, X)
        else:
            self.world.add_obstacle(_core.Obstacle(obj.name, obj.shape, X))

    def remove(self, name: str) -> None:
        """Take an obstacle (an item) out of the world."""
        self.world.remove_obstacle(name)

    def apply(self, plan) -> None:
        """Make the world what executing `plan` leaves: its scene diff (the object moved from
        its pick to its place, the robot at the plan's last configuration). ValueError, and no
        change, if the plan failed or does not fit this world."""
        if not plan.success:
            raise ValueError(f"scene.apply: the plan failed ({plan.status}: {plan.reason})")
        self.world.apply(plan.scene_diff)

    def robot_state(self, model) -> np.ndarray:
        """The robot's configuration in this world: the world's, or the scene's start posture."""
        q = np.asarray(self.world.robot_state, float)
        return q.copy() if q.size == model.robot_dof else self.default_q(model)

    def to_dict(self) -> dict:
        return {"version": 1, "name": self.name,
                "objects": [obstacle_to_dict(o) for o in self.obstacles],
                "pick_spots": {k: s.to_dict() for k, s in self.pick_spots.items()},
                "place_spots": {k: s.to_dict() for k, s in self.place_spots.items()},
                "assignments": {k: list(v) for k, v in self.assignments.items()},
                "robot_start": {"base": list(self.robot_start[:3]),
                                "arm": list(self.robot_start[3:])},
                **({"acm": self.acm_path} if self.acm_path else {})}

    def save(self, path: str | Path) -> None:
        import yaml
        Path(path).write_text(yaml.safe_dump(self.to_dict(), sort_keys=False))

    # -- queries ----------------------------------------------------------------------------
    def obstacle(self, name: str):
        if not self.world.has_obstacle(name):
            raise KeyError(f"scene {self.name!r} has no obstacle {name!r}")
        return self.world.obstacle(name)

    def spot(self, name: str, kind: str) -> Spot:
        spots = self.pick_spots if kind == "pick" else self.place_spots
        if name not in spots:
            raise ValueError(f"scene {self.name!r} has no {kind} spot {name!r}; "
                             f"{kind} spots: {', '.join(spots)}")
        return spots[name]

    def grasp_point(self, spot: Spot, obj, clearance: float = 0.0) -> np.ndarray:
        """Grasp point [m] of object `obj` (an ObjectModel) standing at `spot`: its bottom on the
        surface's top face (plus `clearance`). In O, z points down, so the bottom is at
        bounds_hi().z (the shape's centre z plus half its z extent) below the grasp point."""
        surface_z = self.obstacle(spot.surface).top_z()
        below = float(obj.bounds_hi()[2])
        return np.array([spot.xy[0], spot.xy[1], surface_z + below + clearance])

    def default_q(self, model) -> np.ndarray:
        """The scene's start posture for a robot: robot_start's base (x, y, yaw) on the model's
        base joints (its metadata), the arm values on the other dofs in order."""
        q = np.zeros(model.robot_dof)
        base_dofs = [i for i in range(model.robot_dof) if model.is_base_dof(i)]
        arm_dofs = [i for i in range(model.robot_dof) if not model.is_base_dof(i)]
        for i, v in zip(base_dofs, self.robot_start[:3]):
            q[i] = v
        for i, v in zip(arm_dofs, self.robot_start[3:]):
            q[i] = v
        return q


def _parse_obstacle(f: Fields):
    name = f.string("name")
    if not name.strip():
        raise SchemaError(f"{f.where}.name: empty")
    shape = f.mapping("shape")
    kind = shape.string("type", choices=("box", "cylinder", "sphere"))
    if kind == "box":
        dims = tuple(shape.vector("size", 3))
        for i, d in enumerate(dims):
            if not d > 0:
                raise SchemaError(f"{shape.where}.size[{i}]: must be > 0, got {d}")
    elif kind == "cylinder":
        dims = (shape.number("radius", positive=True), shape.number("length", positive=True))
    else:
        dims = (shape.number("radius", positive=True),)
    shape.check_unknown()
    pose = f.mapping("pose", {"xyz": [0, 0, 0]})
    X = pose_matrix(pose.vector("xyz", 3), pose.vector("rpy", 3, [0.0, 0.0, 0.0]))
    pose.check_unknown()
    f.check_unknown()
    try:
        return make_obstacle(name, kind, dims, X)
    except ValueError as exc:  # the C++ check (shape, rigid pose), placed in the file
        raise SchemaError(f"{f.where}: {exc}") from None


def _parse_spots(top: Fields, key: str, obstacles: dict) -> dict[str, Spot]:
    """Spots by name; each stands on its surface's flat top face (Obstacle.support_face)."""
    out = {}
    if not top.has(key):
        return out
    spots = top.mapping(key)
    for name in spots.names():
        f = spots.mapping(name)
        xy = tuple(f.vector("xy", 2))
        surface = f.string("surface")
        if surface not in obstacles:
            raise SchemaError(f"{f.where}.surface: {surface!r} is not an obstacle of this scene")
        face = obstacles[surface].support_face()
        if face is None:
            raise SchemaError(f"{f.where}.surface: {surface!r} has no flat top face to stand on "
                              f"(a sphere, or tilted)")
        if not face.covers(np.asarray(xy, float)):
            raise SchemaError(f"{f.where}.xy: {list(xy)} is not on the top face of {surface!r}")
        fwd = f.vector("forward", 3, [1.0, 0.0, 0.0])
        if math.hypot(fwd[0], fwd[1]) < 1e-6 or fwd[2] != 0.0:
            raise SchemaError(f"{f.where}.forward: must be horizontal (z = 0, x or y not 0), "
                              f"got {fwd}")
        f.check_unknown()
        out[str(name)] = Spot(str(name), xy, surface, tuple(fwd))
    return out


# -- builtin scenes ----------------------------------------------------------------------------
def _floor():
    return make_obstacle("floor", "box", (12.0, 12.0, 0.02), pose_matrix([0, 0, -0.01]))


def _floor_picks() -> dict[str, Spot]:
    """Pick spots on the floor to both sides ahead of the robot's start (x forward), clear of
    the straight drive to the desk or shelf."""
    xs = [(0.75, 0.70), (0.75, -0.70), (1.05, 0.70), (1.05, -0.70)]
    return {f"floor_{i + 1}": Spot(f"floor_{i + 1}", xy, "floor", (1.0, 0.0, 0.0))
            for i, xy in enumerate(xs)}


def _desk_scene(height: float) -> Scene:
    if not (0.05 <= height <= 1.6):
        raise ValueError(f"desk height {height} m is outside [0.05, 1.6]")
    front, depth, width, board = 2.0, 0.6, 1.2, 0.03
    obs = [_floor(),
           make_obstacle("desk_top", "box", (depth, width, board),
                    pose_matrix([front + depth / 2, 0, height - board / 2])),
           # a solid body under the top (legs and drawers): the base cannot drive under it
           make_obstacle("desk_body", "box", (depth - 0.1, width - 0.1, height - board),
                    pose_matrix([front + depth / 2 + 0.05, 0, (height - board) / 2]))]
    places = {"desk": Spot("desk", (front + 0.2, 0.0), "desk_top", (1.0, 0.0, 0.0))}
    picks = _floor_picks()
    scene = Scene(f"desk_{height:.2f}", obs, picks, places,
                  {"E": ("floor_3", "desk")})
    return scene


def _shelf_scene() -> Scene:
    front, depth, width = 2.0, 0.5, 1.0
    board, wall, top = 0.02, 0.02, 1.75
    cx = front + depth / 2
    obs = [_floor(),
           make_obstacle("shelf_back", "box", (wall, width, top),
                    pose_matrix([front + depth - wall / 2, 0, top / 2])),
           make_obstacle("shelf_left", "box", (depth, wall, top),
                    pose_matrix([cx, width / 2 - wall / 2, top / 2])),
           make_obstacle("shelf_right", "box", (depth, wall, top),
                    pose_matrix([cx, -width / 2 + wall / 2, top / 2])),
           make_obstacle("shelf_top", "box", (depth, width, board),
                    pose_matrix([cx, 0, top - board / 2]))]
    places = {}
    for z in SHELF_LAYERS:
        name = f"layer_{z:.2f}"
        obs.append(make_obstacle(name, "box", (depth, width - 2 * wall, board),
                            pose_matrix([cx, 0, z - board / 2])))
        places[name] = Spot(name, (front + 0.2, 0.0), name, (1.0, 0.0, 0.0))
    # the plinth below the lowest layer
    obs.append(make_obstacle("shelf_plinth", "box", (depth, width - 2 * wall, SHELF_LAYERS[0] - board),
                        pose_matrix([cx, 0, (SHELF_LAYERS[0] - board) / 2])))
    picks = _floor_picks()
    assignments = {"A": ("floor_1", "layer_0.20"), "B": ("floor_2", "layer_0.60"),
                   "C": ("floor_3", "layer_0.93"), "D": ("floor_4", "layer_1.31")}
    return Scene("shelf", obs, picks, places, assignments)


def bundled_scene(name: str) -> Scene:
    """A scene file shipped in data/scenes (e.g. 'shelf', 'desk_0.72')."""
    return Scene.load(data_path(f"scenes/{name}.yaml"))
