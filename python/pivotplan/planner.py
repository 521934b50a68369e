"""The planner's Python face: scenes and objects in, trajectories with phases and switch events out.

The planning itself (QP per step, collision avoidance, the pivot constraint, the executive and
the verification pass) is the C++ core; this module resolves spots and objects, keeps the items
that move between plans, and shapes the results.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import _core
from .knowledge import KnowledgeBase, ObjectInfo
from .scene import Scene, Spot

PlannerOptions = _core.PlannerOptions

# Allowed-collision matrices by robot (URDF, chain, opening, samples): computing one samples
# thousands of configurations, so planners for the same robot share it within a process.
_ACM_CACHE: dict[tuple, object] = {}


# -- goals for Planner.plan ----------------------------------------------------------------------
def position_goal(frame: str, target, point=None) -> dict:
    """Point `point` of `frame` (in the frame, default its origin) to `target` in W [m]."""
    return {"kind": "position", "frame": frame, "target": np.asarray(target, float),
            "point": None if point is None else np.asarray(point, float)}


def orientation_goal(frame: str, R_WGoal) -> dict:
    """Orientation of `frame` to the rotation matrix R_WGoal."""
    return {"kind": "orientation", "frame": frame, "target": np.asarray(R_WGoal, float)}


def pose_goal(frame: str, X_WGoal) -> list[dict]:
    """Position and orientation of `frame` to the 4x4 pose X_WGoal."""
    X = np.asarray(X_WGoal, float)
    return [position_goal(frame, X[:3, 3]), orientation_goal(frame, X[:3, :3])]


def axis_goal(frame: str, axis, direction) -> dict:
    """Axis `axis` of `frame` (in the frame) aligned with `direction` in W; free about it."""
    return {"kind": "axis", "frame": frame, "axis": np.asarray(axis, float),
            "direction": np.asarray(direction, float)}


def joint_goal(targets: dict[str, float]) -> dict:
    """Joint positions by name [rad or m]."""
    return {"kind": "joint", "targets": dict(targets)}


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
                       gripper=p.gripper.name.rstrip("_").lower(),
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
                    pivot_joint: str = "pivot_joint") -> list:
    """Switch events between slipping avoidance and gripper pivoting from the planned pivot
    velocity (|qd| > threshold [rad/s] = pivoting), over the samples where the object is held."""
    if pivot_joint not in trajectory.joint_names:
        raise ValueError(f"trajectory has no joint {pivot_joint!r}")
    opts = _core.ModalitySwitchOptions()
    opts.threshold = threshold
    opts.min_duration = min_duration
    v = trajectory.qd[:, trajectory.column(pivot_joint)]
    return _core.derive_switch_events(list(map(float, trajectory.t)), list(map(float, v)),
                                      [bool(h) for h in trajectory.holding()], opts)


@dataclass
class PickAndPlacePlan:
    """Outcome of Planner.plan_pick_and_place (angles in rad, times in s, distances in m)."""

    success: bool
    status: str
    reason: str
    object: str
    pick: str
    place: str
    trajectory: Trajectory
    start_angle: float
    goal_angle: float
    start_angle_free: bool
    goal_angle_free: bool
    planning_time: float
    verification_time: float
    max_verticality_error: float
    min_distance: float
    phases: list
    switch_events: list
    motions: list
    timings: dict

    def summary(self) -> dict:
        """Everything but the samples, JSON-ready."""
        return {"object": self.object, "pick": self.pick, "place": self.place,
                "success": self.success, "status": self.status, "reason": self.reason,
                "start_angle": self.start_angle, "goal_angle": self.goal_angle,
                "start_angle_free": self.start_angle_free, "goal_angle_free": self.goal_angle_free,
                "planning_time_s": self.planning_time,
                "verification_time_s": self.verification_time,
                "max_verticality_error_rad": self.max_verticality_error,
                "min_distance_m": self.min_distance if math.isfinite(self.min_distance) else None,
                "duration_s": float(self.trajectory.t[-1]) if len(self.trajectory) else 0.0,
                "motions": self.motions, "timings": self.timings,
                "switch_events": [{"t": e.t, "mode": e.mode.name, "sample": e.sample}
                                  for e in self.switch_events]}


# -- the planner ---------------------------------------------------------------------------------
class Planner:
    """Whole-body planner for a robot in a scene.

    Items (objects standing in the world) are tracked between plans: plan_pick_and_place puts
    the object at its pick spot if it is not in the world yet, and with ``commit=True`` (the
    default) a successful plan leaves it at its place for the next request.
    """

    def __init__(self, model, scene: Scene, options: PlannerOptions | None = None,
                 knowledge: KnowledgeBase | None = None):
        if model.has_object:
            raise ValueError("Planner: give the robot without an attached object")
        self.model = model
        self.scene = scene
        self.options = options if options is not None else PlannerOptions()
        self.knowledge = knowledge if knowledge is not None else KnowledgeBase.default()
        self.items: dict[str, np.ndarray] = {}  # object name -> X_WS of its shape
        key = (model.source, model.root, model.tip, round(model.gripper_opening, 9),
               self.options.acm_samples)
        acm = _ACM_CACHE.get(key)
        self._core = _core.MotionPlanner(model, scene.environment(), self.options, acm)
        _ACM_CACHE.setdefault(key, self._core.allowed_collisions)
        self.q = scene.default_q(model)  # the robot's current configuration

    @property
    def solver(self) -> str:
        return self._core.solver_name

    def set_solver(self, name: str) -> None:
        self._core.set_solver(name)

    # items in the world
    def put(self, name: str, spot: str | Spot, kind: str = "pick") -> None:
        """Stand object `name` at a spot (a name of the scene or a Spot)."""
        obj = self.knowledge[name]
        sp = spot if isinstance(spot, Spot) else self.scene.spot(spot, kind)
        p = self.scene.grasp_point(sp, obj)
        X_WO = _core.grasp_frame(p, np.asarray(sp.forward, float))
        self.items[name] = X_WO @ obj.shape_pose()
        self._sync()

    def remove(self, name: str) -> None:
        self.items.pop(name, None)
        self._sync()

    def _sync(self) -> None:
        env = self.scene.environment()
        for name, X in self.items.items():
            env.append((name, self.knowledge[name].shape(), X))
        self._core.environment = env

    # one motion
    def plan(self, tasks, q0=None, pivot_vertical: bool = True, lock_pivot: bool = False,
             ignore=()):
        """Plan one motion to `tasks` (goal dicts: position_goal, orientation_goal, axis_goal,
        joint_goal; lists are flattened). Returns (MotionResult, Trajectory, StepTimings)."""
        goals = []
        for t in tasks:
            goals.extend(t if isinstance(t, list) else [t])
        q0 = self.q if q0 is None else np.asarray(q0, float)
        result, traj, timings = self._core.plan(goals, q0, pivot_vertical, lock_pivot,
                                                list(ignore))
        return result, Trajectory.from_core(traj), timings

    # pick and place
    def plan_pick_and_place(self, obj: str | ObjectInfo, pick=None, place=None,
                            start_angle: float | None = None, goal_angle: float | None = None,
                            lock_pivot: bool = False, q0=None, commit: bool = True,
                            switch_threshold: float = 0.01,
                            switch_min_duration: float = 0.25) -> PickAndPlacePlan:
        """Pick `obj` (a knowledge-base name or ObjectInfo) at `pick` and place it at `place`
        (spot names of the scene, or grasp points / 4x4 grasp frames; default: the scene's
        assignment for the object). start_angle / goal_angle [rad]: fixed, or None for free
        (the planner chooses and reports it). lock_pivot: the no-pivoting baseline.
        switch_threshold [rad/s] and switch_min_duration [s]: the modality switch's threshold
        and debounce (segments shorter than this merge: a gripper cannot usefully switch
        modes every planner step)."""
        info = obj if isinstance(obj, ObjectInfo) else self.knowledge[obj]
        pick_name, p_pick, f_pick, pick_support = self._resolve(info, pick, "pick")
        place_name, p_place, f_place, place_support = self._resolve(info, place, "place")
        for name, a in (("start_angle", start_angle), ("goal_angle", goal_angle)):
            if a is not None and not math.isfinite(a):
                raise ValueError(f"{name} is not finite")
        if info.name not in self.items and pick_name is not None:
            self.put(info.name, pick_name)
        held = _attached_copy(self.model, info)
        q0 = self.q if q0 is None else np.asarray(q0, float)
        res = self._core.plan_pick_and_place(
            held, info.name, p_pick, f_pick, p_place, f_place, start_angle, goal_angle,
            lock_pivot, pick_support, place_support, q0)
        traj = Trajectory.from_core(res.trajectory)
        events = (modality_switch(traj, switch_threshold, switch_min_duration)
                  if res.success else [])
        t = res.timings
        steps = max(t.steps, 1)
        timings = {"steps": t.steps, "kinematics_us_per_step": t.kinematics_us / steps,
                   "distances_us_per_step": t.distances_us / steps,
                   "build_us_per_step": t.build_us / steps, "solve_us_per_step": t.solve_us / steps,
                   "rows_per_step": t.rows / steps, "pairs_per_step": t.pairs / steps}
        motions = [{"name": m.name, "status": m.status.name, "steps": m.steps,
                    "final_error": m.final_error,
                    "min_distance": m.min_distance if math.isfinite(m.min_distance) else None}
                   for m in res.motions]
        plan = PickAndPlacePlan(
            success=res.success, status=res.status.name, reason=res.reason, object=info.name,
            pick=pick_name or "pose", place=place_name or "pose", trajectory=traj,
            start_angle=res.start_angle, goal_angle=res.goal_angle,
            start_angle_free=start_angle is None, goal_angle_free=goal_angle is None,
            planning_time=res.planning_time, verification_time=res.verification_time,
            max_verticality_error=res.max_verticality_error, min_distance=res.min_distance,
            phases=traj.phases, switch_events=events, motions=motions, timings=timings)
        if res.success and commit:
            n = self.model.robot_dof
            self.q = traj.q[-1, :n].copy()
            X_WO = _core.grasp_frame(p_place, f_place)
            self.items[info.name] = X_WO @ info.shape_pose()
            self._sync()
        return plan

    def _resolve(self, info: ObjectInfo, where, kind: str):
        """-> (spot name or None, grasp point, forward, support obstacle name)."""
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
        X = np.asarray(where, float)
        if X.shape == (4, 4):
            p, forward = X[:3, 3], -X[:3, 1]
        elif X.shape == (3,):
            p, forward = X, np.array([1.0, 0.0, 0.0])
        else:
            raise ValueError(f"{kind}: expected a spot name, a grasp point (3,) or a grasp "
                             f"frame (4, 4), got shape {X.shape}")
        if not np.all(np.isfinite(X)):
            raise ValueError(f"{kind}: pose has a non-finite entry")
        bottom = p[2] - (float(info.shape_center[2]) + info.height / 2)
        support = ""
        best = 0.02
        for o in self.scene.obstacles:
            gap = bottom - o.top_z()
            if -1e-3 <= gap < best:
                best, support = gap, o.name
        return None, p, forward, support


def _attached_copy(model, info: ObjectInfo):
    """A copy of the robot model carrying `info` (the C++ side takes the object from it)."""
    m = model.copy()
    info.attach_to(m)
    return m


def write_trajectories(path: str | Path, plans: list[PickAndPlacePlan]) -> None:
    """Write plans as JSON: per plan its summary and JointTrajectory-shaped samples."""
    out = [{**p.summary(), "trajectory": p.trajectory.to_joint_trajectory()} for p in plans]
    Path(path).write_text(json.dumps(out, indent=1))
