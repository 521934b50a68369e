"""Robot config: the roles of a URDF's joints and frames in one small YAML next to the URDF.

A config names the chain (root, tip = the tool frame T), the mobile base's joints, the pivot
(closing) axis in T, the finger joints, the gripper opening, collision margins, how mesh
collision geometry is treated and where ``package://`` paths resolve::

    urdf: robot.urdf                 # relative to this file
    root: world
    tip: tool_frame
    base_joints: [base_x, base_y, base_yaw]
    pivot_joint: pivot_joint
    pivot_axis: [0, 1, 0]            # closing axis: a unit vector of T normal to z_T (approach)
    pivot_velocity_limit: 1.0        # rad/s
    finger_joints: [left_finger_joint, right_finger_joint]
    max_gripper_opening: 0.085       # m
    gripper_opening: 0.085           # m (default: max_gripper_opening)
    margins: {security: 0.015, object: 0.005}   # m
    meshes: {default: hull, links: {forearm_link: exact}}   # hull | exact | decompose
    package_dirs: [../..]            # relative to this file
    cache_dir: /tmp/pivotplan-cache  # default: $PIVOTPLAN_CACHE_DIR, ~/.cache/pivotplan

Every field but root and tip is optional. Errors name ``file.field``.
"""
from __future__ import annotations

import math
import os
import typing
from dataclasses import dataclass, field, fields as dc_fields, replace
from pathlib import Path
from typing import Any

import numpy as np

from ._core import MeshCollision, ModelOptions, RobotModel
from ._yaml import Fields, SchemaError, load_yaml, show

_MESH_MODES = {"hull": MeshCollision.Hull, "exact": MeshCollision.Exact,
               "decompose": MeshCollision.Decompose}


@dataclass
class RobotConfig:
    """What a robot config file says (see the module docstring); paths are absolute."""

    root: str
    tip: str
    urdf: str | None = None
    base_joints: list[str] = field(default_factory=list)
    pivot_joint: str = "pivot_joint"
    pivot_axis: tuple[float, float, float] = (1.0, 0.0, 0.0)
    pivot_velocity_limit: float = 1.0
    finger_joints: list[str] = field(default_factory=list)
    max_gripper_opening: float = 0.11
    gripper_opening: float | None = None
    security_margin: float | None = None
    object_margin: float | None = None
    mesh_default: str = "hull"
    mesh_links: dict[str, str] = field(default_factory=dict)
    package_dirs: list[str] = field(default_factory=list)
    cache_dir: str = ""
    source: str = "<config>"

    @staticmethod
    def load(path: str | Path) -> "RobotConfig":
        """Read and schema-check a config file (SchemaError, a ValueError, naming file.field)."""
        path = Path(path).resolve()
        return RobotConfig.from_dict(load_yaml(path), source=str(path), base_dir=path.parent)

    @staticmethod
    def from_dict(data: Any, source: str = "<config>",
                  base_dir: str | Path = ".") -> "RobotConfig":
        """Schema-check a mapping; relative paths resolve against base_dir."""
        f = Fields(data, Path(source).name if source != "<config>" else source)
        cfg = RobotConfig(root=f.string("root"), tip=f.string("tip"), source=source)
        _apply_fields(f, cfg, Path(base_dir))
        f.check_unknown()
        return cfg

    def options(self) -> ModelOptions:
        """The ModelOptions this config stands for."""
        o = ModelOptions()
        o.base_joints = list(self.base_joints)
        o.pivot_joint = self.pivot_joint
        o.pivot_axis_T = list(self.pivot_axis)
        o.pivot_velocity_limit = self.pivot_velocity_limit
        o.finger_joints = list(self.finger_joints)
        o.max_gripper_opening = self.max_gripper_opening
        o.gripper_opening = (self.max_gripper_opening if self.gripper_opening is None
                             else self.gripper_opening)
        o.security_margin = math.nan if self.security_margin is None else self.security_margin
        o.object_margin = math.nan if self.object_margin is None else self.object_margin
        o.mesh_collision = _MESH_MODES[self.mesh_default]
        o.link_mesh_collision = {k: _MESH_MODES[v] for k, v in self.mesh_links.items()}
        o.package_dirs = list(self.package_dirs)
        o.cache_dir = self.cache_dir
        return o


def _apply_fields(f: Fields, cfg: RobotConfig, base: Path) -> None:
    """Set the fields of `cfg` that `f` has (file-field names and checks; root and tip are the
    caller's), relative paths against `base`; then check gripper_opening against
    max_gripper_opening. Used by the file (on a fresh RobotConfig) and by from_urdf's keyword
    overrides (on the config they override)."""
    if f.has("urdf"):
        cfg.urdf = str((base / f.string("urdf")).resolve())
    if f.has("base_joints"):
        cfg.base_joints = _names(f, "base_joints")
    if f.has("finger_joints"):
        cfg.finger_joints = _names(f, "finger_joints")
    if f.has("pivot_joint"):
        cfg.pivot_joint = f.string("pivot_joint")
    if f.has("pivot_axis"):
        cfg.pivot_axis = _unit_axis(f, "pivot_axis")
    if f.has("pivot_velocity_limit"):
        cfg.pivot_velocity_limit = f.number("pivot_velocity_limit", positive=True)
    if f.has("max_gripper_opening"):
        cfg.max_gripper_opening = f.number("max_gripper_opening", positive=True)
    if f.has("gripper_opening"):
        cfg.gripper_opening = f.number("gripper_opening", nonnegative=True)
    if cfg.gripper_opening is not None and cfg.gripper_opening > cfg.max_gripper_opening:
        raise SchemaError(f"{f.where}.gripper_opening: {cfg.gripper_opening} exceeds "
                          f"max_gripper_opening {cfg.max_gripper_opening}")
    if f.has("margins"):
        m = f.mapping("margins")
        if m.has("security"):
            cfg.security_margin = m.number("security", nonnegative=True)
        if m.has("object"):
            cfg.object_margin = m.number("object", nonnegative=True)
        m.check_unknown()
    if f.has("meshes"):
        _read_meshes(f.mapping("meshes"), cfg)
    if f.has("package_dirs"):
        cfg.package_dirs = [str((base / d).resolve()) for d in _names(f, "package_dirs")]
    if f.has("cache_dir"):
        cfg.cache_dir = str((base / f.string("cache_dir")).resolve())


def _names(f: Fields, key: str) -> list[str]:
    v = f.raw(key, [])
    if not isinstance(v, list) or not all(isinstance(x, str) and x for x in v):
        raise SchemaError(f"{f.where}.{key}: expected a list of names, got {show(v)}")
    return list(v)


def _unit_axis(f: Fields, key: str) -> tuple[float, float, float]:
    v = f.vector(key, 3, [1.0, 0.0, 0.0])
    n = math.sqrt(sum(x * x for x in v))
    if abs(n - 1.0) > 1e-6:
        raise SchemaError(f"{f.where}.{key}: expected a unit axis, got {show(v)} (norm {n:.6g})")
    if abs(v[2] / n) > 1e-6:
        raise SchemaError(f"{f.where}.{key}: the closing axis must be perpendicular to the tool "
                          f"frame's approach axis z, got {show(v)}")
    return (v[0] / n, v[1] / n, v[2] / n)


def _read_meshes(m: Fields, cfg: RobotConfig) -> None:
    choices = tuple(_MESH_MODES)
    if m.has("default"):
        cfg.mesh_default = m.string("default", choices=choices)
    if m.has("links"):
        links = m.mapping("links")
        cfg.mesh_links = {name: links.string(name, choices=choices) for name in links.names()}
        links.check_unknown()
    m.check_unknown()


# Keyword arguments of from_urdf and the config fields they override.
_OVERRIDES = {f.name for f in dc_fields(RobotConfig)} - {"source", "urdf", "mesh_default",
                                                          "mesh_links"}
_OVERRIDES |= {"meshes", "link_meshes"}


def from_urdf(path: typing.Any, root: str | None = None, tip: str | None = None, *,
              config: typing.Any = None, **overrides: typing.Any) -> RobotModel:
    """Load a URDF with a robot config and keyword overrides.

    ``path``: the URDF file (str or path-like; None: the config's ``urdf``). ``config``: a
    YAML file (see the module docstring), a RobotConfig or a mapping; root and
    tip (positional, as before) and keyword arguments override its fields. Keywords: root,
    tip, base_joints, pivot_joint, pivot_axis, pivot_velocity_limit, finger_joints,
    max_gripper_opening, gripper_opening, security_margin, object_margin, meshes ('hull',
    'exact'; every mesh link), link_meshes ({link: mode}), package_dirs, cache_dir.
    Raises ValueError naming the file and field, link or joint on bad input.
    """
    cfg = _config(config, root, tip)
    unknown = sorted(set(overrides) - _OVERRIDES)
    if unknown:
        raise TypeError(f"from_urdf: unknown keyword(s) {', '.join(unknown)}; "
                        f"known: {', '.join(sorted(_OVERRIDES))}")
    if root is not None:
        overrides["root"] = root
    if tip is not None:
        overrides["tip"] = tip
    cfg = _overridden(cfg, overrides)
    if not cfg.root or not cfg.tip:
        raise ValueError("from_urdf: give root and tip (arguments or the config's fields)")
    urdf = str(path) if path is not None else cfg.urdf
    if urdf is None:
        raise ValueError(f"from_urdf: no URDF path (argument or {cfg.source}.urdf)")
    given = set(overrides)
    try:
        return RobotModel.from_urdf_options(urdf, cfg.root, cfg.tip, cfg.options())
    except ValueError as exc:
        raise ValueError(_config_names(str(exc), cfg.source, given)) from None


# The C++ ModelOptions fields, the config file's fields and the from_urdf keywords they come from.
_CONFIG_FIELDS = {"base_joints": ("base_joints", "base_joints"),
                  "finger_joints": ("finger_joints", "finger_joints"),
                  "pivot_joint": ("pivot_joint", "pivot_joint"),
                  "pivot_axis_T": ("pivot_axis", "pivot_axis"),
                  "pivot_velocity_limit": ("pivot_velocity_limit", "pivot_velocity_limit"),
                  "max_gripper_opening": ("max_gripper_opening", "max_gripper_opening"),
                  "link_mesh_collision": ("meshes.links", "link_meshes")}


def _config_names(message: str, source: str, overrides: set) -> str:
    """A model error in the words of the config: ``ModelOptions.finger_joints`` becomes
    ``robot.yaml.finger_joints`` (or ``from_urdf.finger_joints`` when a keyword set it)."""
    file = Path(source).name if source != "<config>" else "config"
    for cpp, (name, keyword) in _CONFIG_FIELDS.items():
        where = f"from_urdf.{keyword}" if keyword in overrides else f"{file}.{name}"
        message = message.replace(f"ModelOptions.{cpp}", where)
    return message


def _overridden(cfg: RobotConfig, overrides: dict) -> RobotConfig:
    """A copy of `cfg` with from_urdf's keyword overrides, checked as the file's fields are
    (errors name ``from_urdf.<keyword>``); relative paths resolve against the working
    directory. security_margin, object_margin or gripper_opening None: the default."""
    cfg = replace(cfg, base_joints=list(cfg.base_joints), finger_joints=list(cfg.finger_joints),
                  mesh_links=dict(cfg.mesh_links), package_dirs=list(cfg.package_dirs))
    ov = {k: _plain(v) for k, v in overrides.items()}
    for key in ("security_margin", "object_margin", "gripper_opening"):
        if key in ov and ov[key] is None:
            setattr(cfg, key, None)
            del ov[key]
    for key in ("root", "tip"):
        if key in ov:
            v = ov.pop(key)
            if not isinstance(v, str):
                raise SchemaError(f"from_urdf.{key}: expected a link name, got {show(v)}")
            setattr(cfg, key, v)
    # the keywords that are not file fields of the same name
    own = Fields({k: ov.pop(k) for k in ("security_margin", "object_margin", "meshes",
                                         "link_meshes") if k in ov}, "from_urdf")
    for key in ("security_margin", "object_margin"):
        if own.has(key):
            setattr(cfg, key, own.number(key, nonnegative=True))
    if own.has("meshes"):
        cfg.mesh_default = own.string("meshes", choices=tuple(_MESH_MODES))
    if own.has("link_meshes"):
        lm = own.mapping("link_meshes")
        cfg.mesh_links = {n: lm.string(n, choices=tuple(_MESH_MODES)) for n in lm.names()}
    f = Fields(ov, "from_urdf")
    _apply_fields(f, cfg, Path.cwd())
    f.check_unknown()
    return cfg


def _plain(v: Any) -> Any:
    """A keyword value in the types a YAML file gives: lists for tuples and arrays, Python
    numbers for numpy scalars, str for paths (recursively)."""
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, np.generic):
        return v.item()
    if isinstance(v, os.PathLike):
        return os.fspath(v)
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items()}
    return v


def _config(config: Any, root: str | None, tip: str | None) -> RobotConfig:
    if config is None:
        return RobotConfig(root=root or "", tip=tip or "")
    if isinstance(config, RobotConfig):
        return config
    if isinstance(config, dict):
        data = dict(config)
        data.setdefault("root", root or "")
        data.setdefault("tip", tip or "")
        return RobotConfig.from_dict(data)
    return RobotConfig.load(config)


def load_robot(config_path: str | Path, **overrides: Any) -> RobotModel:
    """The robot a config file describes (its ``urdf`` field names the URDF)."""
    cfg = RobotConfig.load(config_path)
    if cfg.urdf is None:
        raise SchemaError(f"{Path(config_path).name}.urdf: missing")
    return from_urdf(cfg.urdf, config=cfg, **overrides)


def mesh_summary(robot: RobotModel) -> str:
    """One line per URDF mesh element: what it became and the volume that added."""
    lines = []
    for r in robot.mesh_report:
        mode = r.mode.name.lower()
        if r.mode == MeshCollision.Hull:
            added = r.hull_volume - r.mesh_volume
            pct = 100.0 * added / r.mesh_volume if r.mesh_volume > 0 else math.inf
            note = "already convex" if r.convex else f"+{added * 1e6:.1f} cm^3 ({pct:+.1f} %)"
            if not r.closed:
                note += ", source not closed (its volume is not meaningful)"
        else:
            note = "kept exact"
        lines.append(f"{r.geometry}: {Path(r.source_path).name} -> {mode}, mesh "
                     f"{r.mesh_volume * 1e6:.1f} cm^3, used {r.hull_volume * 1e6:.1f} cm^3, "
                     f"{note}{' (cached)' if r.cache_hit else ''}")
    return "\n".join(lines)
