"""The planner's Python face: scenes and objects in, complete plan values out.

The planning itself (QP per step, collision avoidance, the pivot constraint, the executive and
the verification pass, the switch events and the controller's command schedule) is the C++
core; this module resolves spots and objects into a request and formats the plan. Planning is
a pure function of (robot, scene, request): the scene is only read, and the same request gives
the same plan. ``scene.apply(plan)`` is the one way the world changes.
"""
from __future__ import annotations

import json
import math
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import _core
from ._core import ObjectModel
from .knowledge import KnowledgeBase, object_entry
from .scene import Scene, Spot, same_shape

PlannerOptions = _core.PlannerOptions
PickAndPlaceRequest = _core.PickAndPlaceRequest

# Request fields a caller may set by keyword (everything of the C++ request but the resolved
# object, points and directions).
REQUEST_FIELDS = ("pregrasp_distance", "lift_height", "preplace_distance", "retreat_distance",
                  "grasp_time", "open_margin", "verify_step", "grasp_force", "hold_angle",
                  "require_support", "support_tolerance")


# -- goals for Planner.plan ----------------------------------------------------------------------
# A goal is a dict: "kind" and the kind's fields (required, optional). check_goal enforces it;
# the helpers below build checked goals.
GOAL_FIELDS = {"position": ({"frame", "target"}, {"point"}),
               "orientation": ({"frame", "target"}, set()),
               "axis": ({"frame", "axis", "direction"}, set()),
               "joint": ({"targets"}, set())}


def position_goal(frame: str, target, point=None) -> dict:
    """Point `point` of `frame` (in the frame, default its origin) to `target` in W [m]."""
    return check_goal({"kind": "position", "frame": frame, "target": target, "point": point},
                      "position_goal")


def orientation_goal(frame: str, R_WGoal) -> dict:
    """Orientation of `frame` to the rotation matrix R_WGoal (3x3, orthonormal, det +1)."""
    return check_goal({"kind": "orientation", "frame": frame, "target": R_WGoal},
                      "orientation_goal")


def pose_goal(frame: str, X_WGoal) -> list[dict]:
    """Position and orientation of `frame` to the 4x4 pose X_WGoal (a rigid transform)."""
    X = _matrix(X_WGoal, 4, "pose_goal.X_WGoal")
    if not np.allclose(X[3], [0.0, 0.0, 0.0, 1.0], rtol=0, atol=1e-9):
        raise ValueError(f"pose_goal.X_WGoal: the last row must be [0, 0, 0, 1], "
                         f"got {X[3].tolist()}")
    _rotation(X[:3, :3], "pose_goal.X_WGoal[:3, :3]")
    return [position_goal(frame, X[:3, 3]), orientation_goal(frame, X[:3, :3])]


def axis_goal(frame: str, axis, direction) -> dict:
    """Axis `axis` of `frame` (in the frame) aligned with `direction` in W; free about it."""
    return check_goal({"kind": "axis", "frame": frame, "axis": axis, "direction": direction},
                      "axis_goal")


def joint_goal(targets: dict[str, float]) -> dict:
    """Joint positions by name [rad or m]."""
    return check_goal({"kind": "joint", "targets": targets}, "joint_goal")


def check_goal(goal, where: str = "goal") -> dict:
    """The goal dict with its values normalised (numpy arrays, float targets); ValueError naming
    `where` and the field for an unknown kind, a missing or unknown field, or a value of the
    wrong type, shape or range."""
    from ._yaml import finite_number, show
    if not isinstance(goal, dict):
        raise ValueError(f"{where}: expected a goal dict (position_goal, orientation_goal, "
                         f"axis_goal, joint_goal), got {show(goal)}")
    kind = goal.get("kind")
    if kind not in GOAL_FIELDS:
        raise ValueError(f"{where}.kind: expected one of {', '.join(GOAL_FIELDS)}, "
                         f"got {show(kind)}")
    required, optional = GOAL_FIELDS[kind]
    missing = sorted(required - set(goal))
    if missing:
        raise ValueError(f"{where}: missing field(s) {', '.join(missing)} of a {kind} goal")
    unknown = sorted(set(map(str, goal)) - required - optional - {"kind"})
    if unknown:
        raise ValueError(f"{where}: unknown field(s) {', '.join(unknown)} of a {kind} goal "
                         f"(fields: {', '.join(sorted(required | optional))})")
    out = {"kind": kind}
    if "frame" in required:
        frame = goal["frame"]
        if not isinstance(frame, str) or not frame:
            raise ValueError(f"{where}.frame: expected a frame (link) name, got {show(frame)}")
        out["frame"] = frame
    if kind == "position":
        out["target"] = _vec(goal["target"], 3, f"{where}.target")
        out["point"] = (None if goal.get("point") is None
                        else _vec(goal["point"], 3, f"{where}.point"))
    elif kind == "orientation":
        out["target"] = _rotation(goal["target"], f"{where}.target")
    elif kind == "axis":
        for key in ("axis", "direction"):
            v = _vec(goal[key], 3, f"{where}.{key}")
            if not np.linalg.norm(v) > 1e-9:
                raise ValueError(f"{where}.{key}: must not be the zero vector")
            out[key] = v
    else:
        targets = goal["targets"]
        if not isinstance(targets, dict) or not targets:
            raise ValueError(f"{where}.targets: expected a non-empty dict joint name -> "
                             f"position, got {show(targets)}")
        out["targets"] = {}
        for name, v in targets.items():
            if not isinstance(name, str) or not name:
                raise ValueError(f"{where}.targets: key {show(name)} is not a joint name")
            out["targets"][name] = finite_number(v, f"{where}.targets[{name!r}]")
    return out


def _array(v, shape: tuple, what: str, expected: str) -> np.ndarray:
    """v as a finite float array of `shape`; ValueError "<what>: expected <expected>, ..."."""
    try:
        a = np.asarray(v, float)
    except (TypeError, ValueError):
        from ._yaml import show
        raise ValueError(f"{what}: expected {expected}, got {show(v)}") from None
    if a.shape != shape:
        raise ValueError(f"{what}: expected {expected.replace(' of numbers', '')}, got shape "
                         f"{a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{what}: expected finite numbers, got {a.tolist()}" if a.ndim == 1
                         else f"{what}: not finite")
    return a


def _vec(v, n: int, what: str) -> np.ndarray:
    return _array(v, (n,), what, f"{n} numbers")


def _matrix(M, n: int, what: str) -> np.ndarray:
    return _array(M, (n, n), what, f"a {n}x{n} matrix of numbers")


def _rotation(R, what: str, tol: float = 1e-6) -> np.ndarray:
    """R as a 3x3 rotation: orthonormal within `tol` and det +1 (not a reflection)."""
    a = _matrix(R, 3, what)
    err = float(np.abs(a.T @ a - np.eye(3)).max())
    if err > tol:
        raise ValueError(f"{what}: not a rotation matrix (R^T R differs from the identity by "
                         f"{err:.3g}, more than {tol:g})")
    if np.linalg.det(a) < 0:
        raise ValueError(f"{what}: a reflection (determinant -1), not a rotation")
    return a


# -- results -------------------------------------------------------------------------------------
@dataclass
class Trajectory:
    """A whole-body joint trajectory: t [s] (N), q and qd (N x joints), named phases."""

    joint_names: list[str]
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    phases: list = field(default_factory=list)

    @classmethod
    def from_core(cls, tr) -> "Trajectory":
        phases = [dict(name=p.name, t_start=p.t_start, t_end=p.t_end,
                       gripper=_core.command_name(p.command) if p.gripper_action else "none",
                       gripper_width=p.gripper_width, holding=p.holding) for p in tr.phases]
        return cls(list(tr.joint_names), np.asarray(tr.t), np.asarray(tr.q),
                   np.asarray(tr.qd), phases)

    def __len__(self) -> int:
        return len(self.t)

    def column(self, joint: str) -> int:
        return self.joint_names.index(joint)

    def holding(self) -> np.ndarray:
        """Per sample: True while the object is held (a phase owns the samples from its start
        up to, not including, its end: the sample at a boundary starts the next phase)."""
        held = np.zeros(len(self.t), bool)
        for p in self.phases:
            if p["holding"]:
                held |= (self.t >= p["t_start"] - 1e-9) & (self.t < p["t_end"] - 1e-9)
        return held

    def to_joint_trajectory(self) -> dict:
        """JointTrajectory-shaped: joint_names and points (positions, velocities,
        time_from_start in seconds)."""
        return {"joint_names": self.joint_names,
                "points": [{"positions": [float(v) for v in q],
                            "velocities": [float(v) for v in qd],
                            "time_from_start": float(t)}
                           for t, q, qd in zip(self.t, self.q, self.qd)],
                "phases": self.phases}


def modality_switch(trajectory: Trajectory, threshold: float = 0.01, min_duration: float = 0.0,
                    pivot_joint: str = "pivot_joint", min_angle: float = 0.0) -> list:
    """Switch events (GraspCommandEvent: SlipAvoidance / Pivot) from the planned pivot velocity
    (|qd| > threshold [rad/s] = pivoting), over the samples where the object is held; runs
    turning less than min_angle [rad] do not pivot. A plan carries its own
    (plan.switch_events); this re-derives them with other settings."""
    if pivot_joint not in trajectory.joint_names:
        raise ValueError(f"trajectory has no joint {pivot_joint!r}")
    opts = _core.ModalitySwitchOptions()
    opts.threshold = threshold
    opts.min_duration = min_duration
    opts.min_angle = min_angle
    v = trajectory.qd[:, trajectory.column(pivot_joint)]
    return _core.derive_switch_events(list(map(float, trajectory.t)), list(map(float, v)),
                                      [bool(h) for h in trajectory.holding()], opts)


def _event_dict(e) -> dict:
    return {"t": e.t, "command": _core.command_name(e.command), "value": e.value, "sample": e.sample}


@dataclass
class PickAndPlacePlan:
    """A pick-and-place plan (angles in rad, times in s, distances in m): the C++ plan value
    (``core``) with its parts as Python data. Everything its execution needs is here: the
    trajectory, the switch events, the controller's command schedule, the object."""

    core: object = field(repr=False)
    object_info: ObjectModel = field(repr=False)
    pick: str
    place: str
    trajectory: Trajectory = field(repr=False)
    pivot_joint: str = "pivot_joint"  # the trajectory's pivot joint; the others are the robot's

    def __getattr__(self, name):  # the C++ plan's fields (status, reason, angles, ...)
        return getattr(object.__getattribute__(self, "core"), name)

    @property
    def success(self) -> bool:
        return self.core.success

    @property
    def status(self) -> str:
        return self.core.status.name

    @property
    def object(self) -> str:
        return self.core.object_name

    @property
    def phases(self) -> list:
        return self.trajectory.phases

    @property
    def motions(self) -> list:
        return [{"name": m.name, "status": m.status.name, "steps": m.steps,
                 "final_error": m.final_error,
                 "min_distance": m.min_distance if math.isfinite(m.min_distance) else None}
                for m in self.core.motions]

    @property
    def timings(self) -> dict:
        t = self.core.timings
        steps = max(t.steps, 1)
        return {"steps": t.steps, "kinematics_us_per_step": t.kinematics_us / steps,
                "distances_us_per_step": t.distances_us / steps,
                "build_us_per_step": t.build_us / steps, "solve_us_per_step": t.solve_us / steps,
                "rows_per_step": t.rows / steps, "pairs_per_step": t.pairs / steps}

    def summary(self) -> dict:
        """Everything but the samples, JSON-ready."""
        c = self.core
        return {"object": self.object, "pick": self.pick, "place": self.place,
                "success": self.success, "status": self.status, "reason": c.reason,
                "start_angle": c.start_angle, "goal_angle": c.goal_angle,
                "start_angle_free": c.start_angle_free, "goal_angle_free": c.goal_angle_free,
                "planning_time_s": c.planning_time,
                "verification_time_s": c.verification_time,
                "max_verticality_error_rad": c.max_verticality_error,
                "min_distance_m": c.min_distance if math.isfinite(c.min_distance) else None,
                "hard_stops": c.hard_stops,
                "duration_s": float(self.trajectory.t[-1]) if len(self.trajectory) else 0.0,
                "motions": self.motions, "timings": self.timings,
                "switch_events": [_event_dict(e) for e in c.switch_events],
                "commands": [_event_dict(e) for e in c.commands],
                # What executing the file needs beyond the samples: the joints the modality
                # switch hears (the trajectory's but the pivot joint) and the object itself.
                "pivot_joint": self.pivot_joint,
                "switch_joints": [j for j in self.trajectory.joint_names if j != self.pivot_joint],
                "object_entry": object_entry(self.object_info)}


@dataclass
class MotionPlan:
    """Outcome of Planner.plan (one motion): result (MotionResult), trajectory, timings, and
    the planning / verification times [s] (measured on failures too)."""

    result: object
    trajectory: Trajectory
    timings: object
    planning_time: float
    verification_time: float

    def __iter__(self):  # (result, trajectory, timings), as returned before
        return iter((self.result, self.trajectory, self.timings))

    @property
    def success(self) -> bool:
        return self.result.success


# -- the allowed-collision matrix ----------------------------------------------------------------
def load_acm(acm, what: str = "acm"):
    """An AllowedCollisionMatrix as given, or read from a file path (AllowedCollisionMatrix.save's
    format); ValueError naming the file otherwise."""
    if isinstance(acm, _core.AllowedCollisionMatrix):
        return acm
    if isinstance(acm, (str, Path)):
        if not Path(acm).is_file():
            raise ValueError(f"{what}: allowed-collision matrix file {str(acm)!r} not found")
        loaded = _core.AllowedCollisionMatrix.load(str(acm))
        for line, a, b, _ in _acm_file_pairs(acm):  # the loader drops these silently
            if a == b:
                raise ValueError(f"{acm}:{line}: pair [{a}, {b}] names body {a!r} twice (a "
                                 f"body is never checked against itself)")
        return loaded
    raise ValueError(f"{what}: expected an AllowedCollisionMatrix or a file path, "
                     f"got {type(acm).__name__}")


def _acm_file_pairs(path) -> list[tuple[int, str, str, str]]:
    """(line, body_a, body_b, reason) of each pair line of an ACM file (the C++ loader read it
    already, so the lines are well formed)."""
    out = []
    text = Path(path).read_bytes().decode("utf-8", errors="replace")
    for i, line in enumerate(text.splitlines(), 1):
        s = line.split("#", 1)[0].strip()
        if s.startswith("- [") and s.endswith("]"):
            fields = [x.strip() for x in s[3:-1].split(",")]
            if len(fields) == 3:
                out.append((i, *fields))
    return out


def check_acm_bodies(acm, model, what: str, path=None) -> None:
    """ValueError naming `what` (the file and line if `path`) and the body unless every body of
    the matrix is a link of `model` (an 'object' entry may name a held object). An unknown
    name (a typo, an obstacle) would be ignored by the collision checks."""
    known = set(model.frames)
    lines = {}
    if path is not None:
        for line, a, b, _ in _acm_file_pairs(path):
            lines.setdefault(a, line)
            lines.setdefault(b, line)
    for a, b, reason in acm.entries():
        if reason == "object":
            continue
        for body in (a, b):
            if body not in known:
                where = f"{path}:{lines[body]}" if body in lines else what
                raise ValueError(f"{where}: {body!r} is not a link of the robot "
                                 f"({Path(model.source).name}); an allowed-collision pair names "
                                 f"two of its links")


def default_acm(model, samples: int):
    """The robot's matrix from the on-disk cache (computed and written on a miss). A cache
    folder that cannot be written is reported by a warning and the matrix computed."""
    try:
        return _core.AllowedCollisionMatrix.cached(model, samples=samples)
    except ValueError as e:
        if "cannot create the cache folder" not in str(e) and "cannot write" not in str(e):
            raise
        warnings.warn(f"Planner: {e}; the allowed-collision matrix is computed, not cached",
                      stacklevel=3)
        return _core.AllowedCollisionMatrix.compute(model, samples=samples)


# -- the planner ---------------------------------------------------------------------------------
class Planner:
    """Whole-body planner for a robot in a scene. It only reads the scene: plan, look at the
    plan, and ``scene.apply(plan)`` to make it the world.

    acm: the robot's allowed-collision matrix, an AllowedCollisionMatrix or the path of a file
    ``AllowedCollisionMatrix.save`` wrote. None: the scene's (``scene.acm``), else the robot's
    matrix from the on-disk cache (``AllowedCollisionMatrix.cached``: one file per robot, keyed
    by a hash of the URDF, its meshes and options.acm_samples, in $PIVOTPLAN_CACHE_DIR or
    ~/.cache/pivotplan), computed and stored there the first time."""

    def __init__(self, model, scene: Scene, options: PlannerOptions | None = None,
                 knowledge: KnowledgeBase | None = None, acm=None):
        if model is None or not hasattr(model, "has_object"):
            raise ValueError("Planner: model must be a pivotplan.RobotModel")
        if not isinstance(scene, Scene):
            raise ValueError(f"Planner: scene must be a pivotplan.Scene, got {type(scene).__name__}")
        if model.has_object:
            raise ValueError("Planner: give the robot without an attached object")
        self.model = model
        self.scene = scene
        self.options = options if options is not None else PlannerOptions()
        self.knowledge = knowledge if knowledge is not None else KnowledgeBase.default()
        _check_unique_names(self.knowledge, scene)
        from .grasping import GripperConfig
        # The force of the plans' Grasp command [N]: the bundled gripper configuration's, and
        # the range a requested one must be in (the gripper's min_force, max_force [N]).
        ctl = GripperConfig.default().controller
        self.grasp_force = float(ctl["grasp_force"])
        self.grasp_force_range = (float(ctl["min_force"]), float(ctl["max_force"]))
        acm_path = str(acm) if isinstance(acm, (str, Path)) else None
        if acm is None:
            acm, acm_path = scene.acm, scene.acm_path
        if acm is None:
            acm = default_acm(model, self.options.acm_samples)
        else:
            acm = load_acm(acm)
            check_acm_bodies(acm, model, "Planner: acm", acm_path)
        self._core = _core.MotionPlanner(model, self.options, acm)
        # As used (a copy): unset (NaN) margins are the robot's config's, else the defaults.
        self.options = self._core.options

    @property
    def solver(self) -> str:
        return self._core.solver_name

    def set_solver(self, name: str) -> None:
        """Switch the QP backend ('proxqp', 'ipopt', ...) with the planner's tuning of it."""
        self._core.set_solver(name)

    @property
    def allowed_collisions(self):
        return self._core.allowed_collisions

    @property
    def q(self) -> np.ndarray:
        """The robot's configuration in the scene."""
        return self.scene.robot_state(self.model)

    # one motion
    def plan(self, tasks, q0=None, pivot_vertical: bool = True, lock_pivot: bool = False,
             ignore=()) -> MotionPlan:
        """Plan one motion to `tasks` (goal dicts: position_goal, orientation_goal, axis_goal,
        joint_goal; lists are flattened), verified like pick and place unless
        options.verify is False. Unpacks as (MotionResult, Trajectory, StepTimings)."""
        if isinstance(tasks, dict):
            tasks = [tasks]
        goals = []
        for t in tasks:
            goals.extend(t if isinstance(t, list) else [t])
        goals = [check_goal(g, f"Planner.plan: goal {i}") for i, g in enumerate(goals)]
        q0 = self.q if q0 is None else np.asarray(q0, float)
        result, traj, timings, t_plan, t_verify = self._core.plan(
            self.scene.world, goals, q0, pivot_vertical, lock_pivot, list(ignore))
        return MotionPlan(result, Trajectory.from_core(traj), timings, t_plan, t_verify)

    # pick and place
    def request(self, obj: str | ObjectModel, *, pick=None, place=None,
                start_angle: float | None = None, goal_angle: float | None = None,
                lock_pivot: bool = False, q0=None, switch_threshold: float = 0.01,
                switch_min_duration: float = 0.25, switch_min_angle: float = 0.03, **fields):
        """The C++ PickAndPlaceRequest for `obj` (see plan_pick_and_place), and the pick and
        place names: (request, info, pick_name, place_name)."""
        info = ObjectModel(obj) if isinstance(obj, ObjectModel) else self.knowledge[obj]
        unknown = set(fields) - set(REQUEST_FIELDS)
        if unknown:
            raise ValueError(f"plan_pick_and_place: unknown request field(s) "
                             f"{', '.join(sorted(unknown))}; fields: {', '.join(REQUEST_FIELDS)}")
        r = _core.PickAndPlaceRequest()
        if "grasp_force" not in fields:  # the gripper configuration's grasp force
            fields["grasp_force"] = self.grasp_force
        for k, v in fields.items():
            _assign(r, k, v)
        lo, hi = self.grasp_force_range
        if not lo <= r.grasp_force <= hi:
            raise ValueError(f"plan_pick_and_place: grasp_force {r.grasp_force:g} N is outside "
                             f"the gripper's [min_force, max_force] = [{lo:g}, {hi:g}] N")
        for name, a in (("start_angle", start_angle), ("goal_angle", goal_angle)):
            _assign(r, name, a)
            if a is not None and not math.isfinite(getattr(r, name)):
                raise ValueError(f"plan_pick_and_place: {name} is not finite")
        # (a bad support_tolerance is named by the request's validation; meanwhile 0 here)
        tol = r.support_tolerance if 0 <= r.support_tolerance < math.inf else 0.0
        pick_name, p_pick, f_pick, pick_support = self._resolve(info, pick, "pick", tol)
        place_name, p_place, f_place, place_support = self._resolve(info, place, "place", tol)
        r.object = info
        r.object_name = info.name if self.scene.world.has_obstacle(info.name) else ""
        r.p_WPick, r.forward_pick = p_pick, f_pick
        r.p_WPlace, r.forward_place = p_place, f_place
        _assign(r, "lock_pivot", lock_pivot)
        r.pick_support, r.place_support = pick_support, place_support
        _assign(r, "q0", self.q if q0 is None else q0)
        sw = _core.ModalitySwitchOptions()
        _assign(sw, "threshold", switch_threshold, "switch_threshold")
        _assign(sw, "min_duration", switch_min_duration, "switch_min_duration")
        _assign(sw, "min_angle", switch_min_angle, "switch_min_angle")
        r.switching = sw
        return r, info, pick_name or "pose", place_name or "pose"

    def plan_pick_and_place(self, obj: str | ObjectModel, pick=None, place=None, *,
                            start_angle: float | None = None, goal_angle: float | None = None,
                            lock_pivot: bool = False, q0=None, switch_threshold: float = 0.01,
                            switch_min_duration: float = 0.25, switch_min_angle: float = 0.03,
                            **fields) -> PickAndPlacePlan:
        """Pick `obj` (a knowledge-base name or ObjectModel) at `pick` and place it at `place`
        (spot names of the scene, or grasp points / 4x4 grasp frames; default: the scene's
        assignment for the object). start_angle / goal_angle [rad]: fixed, or None for free
        (the planner chooses and reports it). lock_pivot: the no-pivoting baseline.
        switch_threshold [rad/s], switch_min_duration [s] and switch_min_angle [rad]: the
        modality switch's threshold, debounce and the smallest turn worth a pivoting window.
        Further request fields by keyword: pregrasp_distance, lift_height, preplace_distance,
        retreat_distance [m], grasp_time [s], open_margin, verify_step [m], grasp_force [N],
        hold_angle, require_support (default True: the place must stand on an obstacle's flat
        top, the object's bottom at most support_tolerance [m] above it, under its centre of
        gravity; a mid-air place is a ValueError naming the nearest surface).
        The object is an obstacle at its pick while the scene has one of its name
        (``scene.put``; that obstacle must be the object standing at the pick: names are unique
        across objects and obstacles); otherwise nothing stands there. The scene is not
        changed: ``scene.apply(plan)`` does that."""
        r, info, pick_name, place_name = self.request(
            obj, pick=pick, place=place, start_angle=start_angle, goal_angle=goal_angle,
            lock_pivot=lock_pivot, q0=q0, switch_threshold=switch_threshold,
            switch_min_duration=switch_min_duration, switch_min_angle=switch_min_angle, **fields)
        res = self._core.plan_pick_and_place(self.scene.world, r)
        return PickAndPlacePlan(res, info, pick_name, place_name,
                                Trajectory.from_core(res.trajectory), self.model.pivot_joint)

    def _resolve(self, info: ObjectModel, where, kind: str, tolerance: float):
        """-> (spot name or None, grasp point, forward, support obstacle name). A grasp point or
        frame's support is the obstacle under the object there (PlanningScene.find_support
        within `tolerance` [m]; "" if none: the request's check refuses an unsupported place)."""
        if where is None:
            if info.name in self.scene.assignments:
                where = self.scene.assignments[info.name][0 if kind == "pick" else 1]
            else:
                spots = self.scene.pick_spots if kind == "pick" else self.scene.place_spots
                if not spots:
                    raise ValueError(f"scene {self.scene.name!r} has no {kind} spots")
                where = next(iter(spots))
        if isinstance(where, str):
            spot = self.scene.spot(where, kind)
            clearance = 0.0 if kind == "pick" else 0.003
            p = self.scene.grasp_point(spot, info, clearance)
            return where, p, np.asarray(spot.forward, float), spot.surface
        if isinstance(where, Spot):
            p = self.scene.grasp_point(where, info, 0.0 if kind == "pick" else 0.003)
            return where.name, p, np.asarray(where.forward, float), where.surface
        try:
            X = np.asarray(where, float)
        except (TypeError, ValueError):
            X = np.zeros(0)
        if X.shape not in ((4, 4), (3,)):
            raise ValueError(f"{kind}: expected a spot name, a grasp point (3,) or a grasp "
                             f"frame (4, 4), got {str(where)[:80]!r}")
        if not np.all(np.isfinite(X)):
            raise ValueError(f"{kind}: pose has a non-finite entry")
        if X.shape == (4, 4):
            _check_grasp_frame(X, kind)
            p, forward = X[:3, 3], -X[:3, 1]
        else:
            p, forward = X, np.array([1.0, 0.0, 0.0])
        X_WO = _core.grasp_frame(p, forward)
        found = self.scene.world.find_support(info.shape, X_WO @ info.X_OS,
                                              X_WO[:3, :3] @ np.asarray(info.p_OCog, float) + p,
                                              tolerance, [info.name])
        return None, p, forward, found.support if found.supported else ""


def _check_unique_names(knowledge: KnowledgeBase, scene: Scene) -> None:
    """An object may share its name only with its own item in the scene (scene.put)."""
    for name in knowledge.names():
        if scene.world.has_obstacle(name):
            o = scene.world.obstacle(name)
            if not same_shape(o.shape, knowledge[name].shape):
                raise ValueError(f"Planner: the object {name!r} of {knowledge.source} and the "
                                 f"obstacle {name!r} of scene {scene.name!r} share a name; names "
                                 f"must be unique across objects and obstacles")


def _assign(target, attr: str, value, name: str | None = None) -> None:
    """setattr on a C++ request, a wrong type refused as a ValueError naming the field (a bool
    is no number here, and a number no bool)."""
    current = getattr(target, attr)
    expected = "a number or None" if current is None else type(current).__name__
    is_bool = isinstance(value, (bool, np.bool_))
    ok_type = is_bool if isinstance(current, bool) else not is_bool
    try:
        if not ok_type:
            raise TypeError
        setattr(target, attr, value)
    except TypeError:
        raise ValueError(f"plan_pick_and_place: {name or attr}: expected {expected}, "
                         f"got {str(value)[:80]!r}") from None


def _check_grasp_frame(X: np.ndarray, kind: str) -> None:
    """A 4x4 grasp frame must be rigid with z_O pointing down (x_O, the closing axis,
    horizontal): anything else would be silently replaced by grasp_frame(p, -y_O)."""
    R = X[:3, :3]
    if (not np.allclose(X[3], [0, 0, 0, 1], atol=1e-9) or not np.allclose(R.T @ R, np.eye(3), atol=1e-6)
            or np.linalg.det(R) < 0):
        raise ValueError(f"{kind}: the 4x4 grasp frame is not a rigid transform (its rotation is "
                         f"not orthonormal with determinant +1, or its last row is not 0 0 0 1)")
    if not np.allclose(R[:, 2], [0, 0, -1], atol=1e-6):
        raise ValueError(f"{kind}: a grasp frame's z axis points down (z_O = -z_W, the approach "
                         f"into the object's top); got z_O = {np.round(R[:, 2], 6).tolist()}")


def write_trajectories(path: str | Path, plans: list[PickAndPlacePlan], scene: str | None = None,
                       robot: str | None = None) -> None:
    """Write plans as JSON: per plan its summary and JointTrajectory-shaped samples, and (if
    given) the scene (a bundled name or a YAML path) and robot (URDF path) it was made in, so
    `pivotplan view` can rebuild the world."""
    extra = {k: v for k, v in (("scene", scene), ("robot", robot)) if v is not None}
    out = [{**p.summary(), **extra, "trajectory": p.trajectory.to_joint_trajectory()}
           for p in plans]
    Path(path).write_text(json.dumps(out, indent=1))


@dataclass
class LoadedPlan:
    """A plan read back from a trajectories file (read_trajectories): the fields of a
    PickAndPlacePlan that executing it needs (simulate_plan, pivotplan execute), as values."""

    object: str
    object_info: ObjectModel = field(repr=False)
    success: bool
    status: str
    reason: str
    pick: str
    place: str
    start_angle: float
    goal_angle: float
    trajectory: Trajectory = field(repr=False)
    switch_events: list = field(repr=False)
    commands: list = field(repr=False)
    pivot_joint: str = "pivot_joint"
    scene: str | None = None
    robot: str | None = None


def _events_from_json(raw, where: str) -> list:
    if not isinstance(raw, list):
        raise ValueError(f"{where}: expected a list of events")
    out = []
    for i, e in enumerate(raw):
        w = f"{where}[{i}]"
        if not isinstance(e, dict) or "t" not in e or "command" not in e:
            raise ValueError(f"{w}: expected an object with 't' and 'command'")
        try:
            cmd = _core.parse_command(str(e["command"]))
            t, value, sample = float(e["t"]), float(e.get("value", 0.0)), int(e.get("sample", -1))
        except (ValueError, TypeError, OverflowError) as exc:
            raise ValueError(f"{w}: {exc}") from None
        if not (math.isfinite(t) and math.isfinite(value)):
            raise ValueError(f"{w}: t and value must be finite")
        out.append(_core.GraspCommandEvent(t, cmd, value, sample))
    return out


def plan_from_json(entry: dict, where: str = "<json>", knowledge: KnowledgeBase | None = None,
                   context: dict | None = None) -> LoadedPlan:
    """One entry of a trajectories file as a LoadedPlan; errors name `where` and the field.
    The object is the file's own entry (object_entry), else `knowledge`'s (the bundled knowledge
    base if None) of its name. context: file-level "scene" / "robot" defaults."""
    from .knowledge import object_from_entry
    from .views._data import record_from_json
    rec = record_from_json(entry, where)
    if "object_entry" in entry:
        info = object_from_entry(rec.object, entry["object_entry"], f"{where}.object_entry")
    else:
        try:
            info = (knowledge or KnowledgeBase.default())[rec.object]
        except KeyError as exc:
            raise ValueError(f"{where}.object: {exc.args[0]} (and the plan has no "
                             f"object_entry)") from None
    pivot = str(entry.get("pivot_joint", "pivot_joint"))
    if rec.success and pivot not in rec.joint_names:
        raise ValueError(f"{where}.pivot_joint: {pivot!r} is not a joint of the trajectory")
    for key in ("switch_events", "commands"):
        if rec.success and key not in entry:
            raise ValueError(f"{where}: missing field {key!r}")
    tr = Trajectory(rec.joint_names, rec.t, rec.q, rec.qd, rec.phases)
    ctx = context or {}
    return LoadedPlan(object=rec.object, object_info=info, success=rec.success,
                      status=rec.status, reason=rec.reason, pick=rec.pick, place=rec.place,
                      start_angle=rec.start_angle, goal_angle=rec.goal_angle, trajectory=tr,
                      switch_events=_events_from_json(entry.get("switch_events", []),
                                                      f"{where}.switch_events"),
                      commands=_events_from_json(entry.get("commands", []), f"{where}.commands"),
                      pivot_joint=pivot, scene=entry.get("scene", ctx.get("scene")),
                      robot=entry.get("robot", ctx.get("robot")))


def read_trajectories(path: str | Path, knowledge: KnowledgeBase | None = None) -> list[LoadedPlan]:
    """The plans of a trajectories file (write_trajectories; also one plan, or {"plans": [...]})."""
    from .views.command import read_plans
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no plan file {path}")
    plans, context = read_plans(path)
    return [plan_from_json(p, f"{path}[{i}]", knowledge, context) for i, p in enumerate(plans)]
