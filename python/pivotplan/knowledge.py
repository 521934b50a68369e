"""The knowledge base of objects: mass, dimensions, CoG offset from the grasp point, friction.

Its objects are ``pivotplan.ObjectModel`` values, the one object type of the C++ core (the
planner's request and plan, the robot model's held object, the grasp simulator and
pivotplan-rt all take it). Frame O: origin at the grasp point, x_O along the closing (pivot)
axis, z_O along the approach direction into the object. SI units.

The former Python type ObjectInfo is that type now (``ObjectInfo`` is kept as its old name).
What its callers change: ``obj.cog`` -> ``obj.p_OCog``; ``obj.shape()`` -> ``obj.shape`` (an
attribute); ``obj.shape_pose()`` -> ``obj.X_OS``; ``obj.shape_center`` -> ``obj.X_OS[:3, 3]``;
``obj.size`` / ``obj.height`` -> ``obj.extent()`` / ``obj.extent()[2]``; ``obj.shape_type`` ->
``obj.shape.type``; ``obj.attached()`` -> ``obj``; ``obj.attach_to(model)`` ->
``model.attach_object(obj)``; ``obj.entry()`` -> ``object_entry(obj)``.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ._core import ObjectModel, Shape, ShapeType
from ._data import data_path
from ._yaml import Fields, SchemaError, load_yaml

# Upper bound of a friction coefficient (GraspSimParams.mu, cpp/src/sim/grasp_sim.cpp).
MAX_MU = 10.0

ObjectInfo = ObjectModel  # the old name of the knowledge base's object type


def object_entry(obj: ObjectModel) -> dict:
    """The object as a knowledge-base entry (the objects.yaml schema), JSON-ready;
    object_from_entry reads it back. ValueError for what the schema cannot say: a shape other
    than a box or cylinder, or a rotated X_OS."""
    X = np.asarray(obj.X_OS)
    if not np.array_equal(X[:3, :3], np.eye(3)):
        raise ValueError(f"object {obj.name!r}: X_OS is rotated; a knowledge-base entry has "
                         "only shape_center")
    s = obj.shape
    if s.type == ShapeType.Box:
        shape = {"type": "box", "size": [float(v) for v in s.size]}
    elif s.type == ShapeType.Cylinder:
        shape = {"type": "cylinder", "radius": float(s.radius), "length": float(s.length)}
    else:
        raise ValueError(f"object {obj.name!r}: a {s.type.name.lower()} shape has no "
                         "knowledge-base entry (box or cylinder)")
    out = {"description": obj.description, "shape": shape,
           "shape_center": [float(v) for v in X[:3, 3]], "mass": float(obj.mass),
           "cog": [float(v) for v in obj.p_OCog], "mu": float(obj.mu), "width": float(obj.width)}
    if not math.isnan(obj.inertia):
        out["inertia"] = float(obj.inertia)
    return out


class KnowledgeBase:
    """Objects by name, from a YAML file (see data/objects.yaml for the schema)."""

    def __init__(self, objects: dict[str, ObjectModel], source: str = "<memory>"):
        self._objects = {name: ObjectModel(o) for name, o in objects.items()}
        self.source = source

    @classmethod
    def default(cls) -> "KnowledgeBase":
        """The bundled objects A to E."""
        return cls.load(data_path("objects.yaml"))

    @classmethod
    def load(cls, path: str | Path) -> "KnowledgeBase":
        """Load and check a knowledge base file; errors name the file and field."""
        path = Path(path)
        top = Fields(load_yaml(path), str(path))
        top.version()
        objs = top.mapping("objects")
        out: dict[str, ObjectModel] = {}
        for name in objs.names():
            out[name] = _parse_object(name, objs.mapping(name))
        top.check_unknown()
        if not out:
            raise SchemaError(f"{path}.objects: no objects")
        return cls(out, str(path))

    def __getitem__(self, name: str) -> ObjectModel:
        """A copy of the object named `name` (editing it leaves the knowledge base as is)."""
        try:
            return ObjectModel(self._objects[name])
        except KeyError:
            raise KeyError(f"unknown object {name!r} in {self.source}; known: "
                           f"{', '.join(sorted(self._objects))}") from None

    def __contains__(self, name: str) -> bool:
        return name in self._objects

    def __iter__(self):
        return iter(sorted(self._objects))

    def names(self) -> list[str]:
        return sorted(self._objects)


def _parse_object(name: str, f: Fields) -> ObjectModel:
    description = f.string("description", "")
    shape = f.mapping("shape")
    kind = shape.string("type", choices=("box", "cylinder"))
    if kind == "box":
        size = tuple(shape.vector("size", 3))
        for i, s in enumerate(size):
            if not s > 0:
                raise SchemaError(f"{shape.where}.size[{i}]: must be > 0, got {s}")
        geometry = Shape.box(*size)
    else:
        radius = shape.number("radius", positive=True)
        length = shape.number("length", positive=True)
        size = (2 * radius, 2 * radius, length)
        geometry = Shape.cylinder(radius, length)
    shape.check_unknown()
    mass = f.number("mass", positive=True)
    cog = np.array(f.vector("cog", 3))
    X_OS = np.eye(4)
    X_OS[:3, 3] = f.vector("shape_center", 3, list(cog))
    mu = f.number("mu", positive=True)
    if not mu <= MAX_MU:
        raise SchemaError(f"{f.where}.mu: must be in (0, {MAX_MU:g}] (the grasp simulator's "
                          f"range), got {mu:g}")
    width = f.number("width", size[0], positive=True)
    inertia = f.number("inertia", nonnegative=True) if f.has("inertia") else math.nan
    f.check_unknown()
    try:
        return ObjectModel(name=name, mass=mass, p_OCog=cog, shape=geometry, X_OS=X_OS,
                           width=width, mu=mu, inertia=inertia, description=description)
    except ValueError as exc:  # the C++ check (physical ranges, bounds), placed in the file
        raise SchemaError(f"{f.where}: {exc}") from None


def object_from_entry(name: str, entry: dict, where: str) -> ObjectModel:
    """An ObjectModel from a knowledge-base entry (object_entry(), or one object of
    objects.yaml) with the knowledge base's checks; errors name `where` and the field."""
    return _parse_object(str(name), Fields(entry, where))
