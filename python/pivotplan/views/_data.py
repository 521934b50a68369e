"""The one place where the views read a plan: plan values in, plain data out.

Everything else in ``pivotplan.views`` works on what this module returns (``PlanRecord``,
``ReplayScene``) and never on the planner's result types. Two sources are understood today:
a ``PickAndPlacePlan`` (planner.py) and one entry of the trajectories JSON that
``write_trajectories`` writes (its summary plus JointTrajectory-shaped samples).

Units: SI (m, rad, s). Poses are 4x4 homogeneous matrices in monogram notation (X_WB: pose of
body B in the world W).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from .._core import ObjectModel

GP = "GripperPivoting"
SA = "SlippingAvoidance"


@dataclass
class PlanRecord:
    """What the views need of one pick-and-place plan."""

    object: str
    success: bool
    status: str
    reason: str
    pick: str
    place: str
    start_angle: float                 # [rad]
    goal_angle: float                  # [rad]
    joint_names: list[str]
    t: np.ndarray                      # (N,) [s] from the plan's start
    q: np.ndarray                      # (N, joints) [rad, m]
    qd: np.ndarray                     # (N, joints) [rad/s, m/s]
    phases: list[dict]                 # name, t_start, t_end [s], holding, gripper, gripper_width
    switch_events: list[tuple[float, str]] = field(default_factory=list)  # (t [s], GP or SA)
    pivot_joint: str = "pivot_joint"
    # The plan's controller schedule: {t [s], command (GraspCommand name), value [N]} in time
    # order; None for an old file that has none (command_schedule then rebuilds it).
    commands: list[dict] | None = None
    # The plan's own object (an ObjectModel: plan.object_info, or the file's object_entry);
    # None for an old file that has none (the replay then takes the knowledge base's).
    object_info: ObjectModel | None = None

    @property
    def duration(self) -> float:
        return float(self.t[-1]) if len(self.t) else 0.0

    def column(self, joint: str) -> int:
        return self.joint_names.index(joint)

    def holding(self) -> np.ndarray:
        """Per sample: True while a holding phase owns it (a phase owns [t_start, t_end); the
        last phase also owns its end, the trajectory's last sample: where a failed plan
        stopped)."""
        held = np.zeros(len(self.t), bool)
        last = max(self.phases, key=lambda p: p["t_end"], default=None)
        for p in self.phases:
            if p.get("holding"):
                end = p["t_end"] + (2e-9 if p is last else -1e-9)
                held |= (self.t >= p["t_start"] - 1e-9) & (self.t < end)
        return held

    def pivot_angle(self) -> np.ndarray:
        """Planned pivot angle per sample [rad] (nan when the trajectory has no pivot joint)."""
        if self.pivot_joint not in self.joint_names:
            return np.full(len(self.t), np.nan)
        return self.q[:, self.column(self.pivot_joint)].copy()

    def pivot_velocity(self) -> np.ndarray:
        """Planned pivot velocity per sample [rad/s]."""
        if self.pivot_joint not in self.joint_names:
            return np.full(len(self.t), np.nan)
        return self.qd[:, self.column(self.pivot_joint)].copy()

    def pivoting_intervals(self) -> list[tuple[float, float]]:
        """[t0, t1) intervals [s] of gripper pivoting: from a GP event to the next SA event, or
        to the end of the last holding phase."""
        held_end = max((p["t_end"] for p in self.phases if p.get("holding")), default=self.duration)
        out, start = [], None
        for t, mode in sorted(self.switch_events):
            if mode == GP and start is None:
                start = t
            elif mode == SA and start is not None:
                out.append((start, t))
                start = None
        if start is not None:
            out.append((start, max(held_end, start)))
        return out


# -- sources --------------------------------------------------------------------------------------
def record_from_plan(plan) -> PlanRecord:
    """A PickAndPlacePlan (planner.py) as a PlanRecord."""
    tr = plan.trajectory
    from .. import _core
    events = [(float(e.t), GP if e.command == _core.GraspCommand.Pivot else SA)
              for e in plan.switch_events]
    commands = [{"t": float(e.t), "command": _core.command_name(e.command),
                 "value": float(e.value)} for e in plan.commands]
    return PlanRecord(object=plan.object, success=bool(plan.success), status=str(plan.status),
                      reason=str(plan.reason), pick=str(plan.pick), place=str(plan.place),
                      start_angle=float(plan.start_angle), goal_angle=float(plan.goal_angle),
                      joint_names=list(tr.joint_names), t=np.asarray(tr.t, float),
                      q=np.asarray(tr.q, float).reshape(len(tr.t), -1),
                      qd=np.asarray(tr.qd, float).reshape(len(tr.t), -1),
                      phases=[dict(p) for p in tr.phases], switch_events=events,
                      commands=commands, object_info=getattr(plan, "object_info", None))


# --- reading one JSON entry: each helper names the field it refuses ------------------------
def _need(d: dict, key: str, w: str):
    if key not in d:
        raise ValueError(f"{w}: missing field {key!r}")
    return d[key]


def _mapping(v, w: str) -> dict:
    if not isinstance(v, dict):
        from .._yaml import show
        raise ValueError(f"{w}: expected an object, got {show(v)}")
    return v


def _typed(d: dict, key: str, w: str, kind: type, what: str, default=None):
    v = _need(d, key, w) if default is None else d.get(key, default)
    if not isinstance(v, kind):
        from .._yaml import show
        raise ValueError(f"{w}.{key}: expected {what}, got {show(v)}")
    return v


def _text(d: dict, key: str, w: str, default=None) -> str:
    return _typed(d, key, w, str, "a string", default)


def _listed(d: dict, key: str, w: str, default=None) -> list:
    return _typed(d, key, w, list, "a list", default)


def _joint_names(tr: dict, tw: str) -> list:
    from .._yaml import show
    names = _listed(tr, "joint_names", tw)
    for i, name in enumerate(names):
        if not isinstance(name, str) or not name:
            raise ValueError(f"{tw}.joint_names[{i}]: expected a joint name, got {show(name)}")
        if name in names[:i]:
            raise ValueError(f"{tw}.joint_names[{i}]: joint {name!r} is named twice")
    return names


def _points(tr: dict, n: int, tw: str):
    """t (never decreasing, >= 0), q and qd (zeros where a point has no velocities)."""
    pts = _listed(tr, "points", tw)
    t = np.empty(len(pts))
    q = np.empty((len(pts), n))
    qd = np.zeros((len(pts), n))
    for i, p in enumerate(pts):
        w = f"{tw}.points[{i}]"
        _mapping(p, w)
        t[i] = _seconds(p.get("time_from_start", 0.0), f"{w}.time_from_start")
        if t[i] < 0 or (i and t[i] < t[i - 1]):
            why = ("negative" if t[i] < 0 else f"before the previous point's "
                   f"{float(t[i - 1])!r} s (times must not decrease)")
            raise ValueError(f"{w}.time_from_start: {float(t[i])!r} s is {why}")
        q[i] = _numbers(_need(p, "positions", w), n, f"{w}.positions")
        if p.get("velocities"):
            qd[i] = _numbers(p["velocities"], n, f"{w}.velocities")
    return t, q, qd


def _switch_events(entry: dict, where: str) -> list:
    from .._yaml import show
    events = []
    for i, e in enumerate(_listed(entry, "switch_events", where, [])):
        w = f"{where}.switch_events[{i}]"
        _mapping(e, w)
        mode = e.get("command", e.get("mode"))
        if not isinstance(mode, str):
            raise ValueError(f"{w}: expected a 'command' (or 'mode') string, got {show(mode)}")
        events.append((_finite(_need(e, "t", w), f"{w}.t"), GP if mode in ("pivot", GP) else SA))
    return events


def _commands(entry: dict, where: str) -> list | None:
    if "commands" not in entry:
        return None
    commands = []
    for i, c in enumerate(_listed(entry, "commands", where)):
        w = f"{where}.commands[{i}]"
        _mapping(c, w)
        commands.append({"t": _finite(_need(c, "t", w), f"{w}.t"),
                         "command": _text(c, "command", w),
                         "value": _finite(c.get("value", 0.0), f"{w}.value")})
    return commands


def _phases(tr: dict, tw: str) -> list:
    from .._yaml import show
    phases = []
    for i, ph in enumerate(_listed(tr, "phases", tw, [])):
        w = f"{tw}.phases[{i}]"
        _mapping(ph, w)
        _text(ph, "name", w)
        t0 = _finite(_need(ph, "t_start", w), f"{w}.t_start")
        t1 = _finite(_need(ph, "t_end", w), f"{w}.t_end")
        if t1 < t0:
            raise ValueError(f"{w}.t_end: {t1!r} s is before t_start {t0!r} s")
        if not isinstance(ph.get("holding", False), bool):
            raise ValueError(f"{w}.holding: expected true or false, got {show(ph['holding'])}")
        phases.append(dict(ph))
    return phases


def record_from_json(entry: dict, where: str = "<json>") -> PlanRecord:
    """One entry of the trajectories JSON (write_trajectories) as a PlanRecord. `where` names
    the entry in errors (read_plans passes "<file>[<index>]"): a missing field, a value of the
    wrong type or shape, a non-finite number or times that go backwards is a ValueError naming
    the field."""
    from .._yaml import show
    _mapping(entry, where)
    obj = _text(entry, "object", where)
    success = _need(entry, "success", where)
    if not isinstance(success, bool):
        raise ValueError(f"{where}.success: expected true or false, got {show(success)}")
    tw = f"{where}.trajectory"
    tr = _mapping(_need(entry, "trajectory", where), tw)
    names = _joint_names(tr, tw)
    t, q, qd = _points(tr, len(names), tw)
    if success and not len(t):
        raise ValueError(f"{tw}.points: a successful plan has at least one point")
    events = _switch_events(entry, where)
    commands = _commands(entry, where)
    phases = _phases(tr, tw)
    info = None
    if "object_entry" in entry:
        from ..knowledge import object_from_entry
        info = object_from_entry(obj, entry["object_entry"], f"{where}.object_entry")
    return PlanRecord(object=obj, success=success,
                      status=_text(entry, "status", where, ""),
                      reason=_text(entry, "reason", where, ""),
                      pick=_text(entry, "pick", where, ""), place=_text(entry, "place", where, ""),
                      start_angle=_num(entry.get("start_angle"), f"{where}.start_angle"),
                      goal_angle=_num(entry.get("goal_angle"), f"{where}.goal_angle"),
                      joint_names=list(names), t=t, q=q, qd=qd,
                      phases=phases, switch_events=events, commands=commands,
                      object_info=info)


def as_record(plan) -> PlanRecord:
    if isinstance(plan, PlanRecord):
        return plan
    if isinstance(plan, dict):
        return record_from_json(plan)
    return record_from_plan(plan)


def _finite(v, where: str) -> float:
    """A finite JSON number (not a bool), else a ValueError naming `where`."""
    from .._yaml import finite_number
    return finite_number(v, where)


def _numbers(v, n: int, where: str) -> list[float]:
    if not isinstance(v, list) or len(v) != n:
        from .._yaml import show
        raise ValueError(f"{where}: expected a list of {n} numbers (one per joint), "
                         f"got {show(v)}")
    return [_finite(x, f"{where}[{i}]") for i, x in enumerate(v)]


def _seconds(v, where: str = "time_from_start") -> float:
    if isinstance(v, dict):  # ROS Duration {sec, nanosec}
        return _finite(v.get("sec", 0), f"{where}.sec") + 1e-9 * _finite(v.get("nanosec", 0),
                                                                         f"{where}.nanosec")
    return _finite(v, where)


def _num(v, where: str = "value") -> float:
    """A finite number, or nan for null (not given)."""
    return float("nan") if v is None else _finite(v, where)


# -- the replay: bodies, geometry and poses ----------------------------------------------------
@dataclass
class Geometry:
    """A primitive or mesh fixed on a body: kind box (dims = edge lengths), cylinder / capsule
    (radius, length along z_S), sphere (radius,) or mesh (mesh_path, scale); X_BS in the body."""

    body: str
    name: str
    kind: str
    dims: tuple
    X_BS: np.ndarray
    mesh_path: str = ""
    scale: tuple = (1.0, 1.0, 1.0)


@dataclass
class Segment:
    """One plan on the replay's timeline (times [s] on the global timeline)."""

    record: PlanRecord
    t_start: float
    t_end: float
    phases: list[dict]
    pivoting: list[tuple[float, float]]
    events: list[tuple[float, str]]


@dataclass
class ReplayScene:
    """Plain data the replay draws: N samples on one timeline."""

    t: np.ndarray                          # (N,) [s]
    poses: dict[str, np.ndarray]           # body -> (N, 4, 4) X_WB
    geometries: list[Geometry]             # on the bodies of `poses`
    obstacles: list[Geometry]              # static: body "", X_BS = X_WS
    segments: list[Segment]
    pivot_angle: np.ndarray                # (N,) [rad], nan when nothing is held
    phase: list[str]                       # (N,) name of the phase owning each sample
    segment: np.ndarray                    # (N,) index of the plan owning each sample
    joint_q: np.ndarray                    # (N, robot dofs) the robot's joints [rad, m]
    robot_joint_names: list[str]
    scene_name: str = ""


def shape_geometry(body: str, name: str, shape, X_BS) -> Geometry:
    """A pivotplan.Shape as a Geometry."""
    kind = shape.type.name.lower()
    if kind == "box":
        dims = tuple(float(v) for v in shape.size)
    elif kind in ("cylinder", "capsule"):
        dims = (float(shape.radius), float(shape.length))
    elif kind == "sphere":
        dims = (float(shape.radius),)
    else:
        return Geometry(body, name, "mesh", (), np.asarray(X_BS, float), shape.mesh_path,
                        tuple(float(v) for v in shape.scale))
    return Geometry(body, name, kind, dims, np.asarray(X_BS, float))


def obstacle_geometry(ob) -> Geometry:
    return shape_geometry("", ob.name, ob.shape, ob.X_WS)


def robot_geometries(model) -> list[Geometry]:
    frames = model.frames
    return [shape_geometry(frames[g.body], g.name, g.shape, g.X_BS)
            for g in model.collision_geometries]


def _attached(robot, info):
    m = robot.copy()
    m.attach_object(info)
    return m


def _gripper_widths(rec: PlanRecord, default: float) -> np.ndarray:
    """Distance between the pads per sample [m]: the width the latest gripper phase set."""
    w = np.full(len(rec.t), default)
    for p in sorted(rec.phases, key=lambda p: p["t_start"]):
        if p.get("gripper", "none") != "none" and p.get("gripper_width", 0.0) > 0:
            w[rec.t >= p["t_start"] - 1e-9] = p["gripper_width"]
    return w


def _pick_pose(scene, info, rec: PlanRecord) -> np.ndarray | None:
    """X_WO of an object standing at its pick spot (for objects never held)."""
    from .. import _core
    try:
        spot = scene.spot(rec.pick, "pick")
    except (ValueError, AttributeError):
        return None
    p = scene.grasp_point(spot, info)
    return _core.grasp_frame(p, np.asarray(spot.forward, float))


def _robot_q(robot, rec: PlanRecord) -> np.ndarray:
    """(N, robot dofs) in the robot's joint order."""
    cols = []
    for j in robot.joint_names:
        if j not in rec.joint_names:
            raise ValueError(f"plan of {rec.object}: trajectory has no joint {j!r} of the robot "
                             f"({robot.source})")
        cols.append(rec.column(j))
    return rec.q[:, cols]


def _plan_samples(robot, scene, info, rec: PlanRecord, q_prev: np.ndarray):
    """Per-sample link poses of one plan, the object's X_WO, its held flags and the robot's q.
    A plan without samples (it failed before moving) is shown as two samples at q_prev."""
    held_model = _attached(robot, info)
    n = robot.robot_dof
    if len(rec.t) == 0:
        t = np.array([0.0, 1.0])
        q = np.vstack([q_prev, q_prev])
        full = np.hstack([q, np.zeros((2, held_model.dof - n))])
        held = np.zeros(2, bool)
        widths = np.full(2, held_model.gripper_opening)
    else:
        t, q = rec.t, _robot_q(robot, rec)
        piv = rec.pivot_angle()
        full = np.hstack([q, np.nan_to_num(piv)[:, None]]) if held_model.dof > n else q
        held = rec.holding()
        widths = _gripper_widths(rec, held_model.gripper_opening)
    frames = [f for f in robot.frames]
    poses = {f: np.empty((len(t), 4, 4)) for f in frames}
    X_WO = np.empty((len(t), 4, 4))
    for k in range(len(t)):
        held_model.gripper_opening = float(widths[k])
        fp = held_model.frame_poses(full[k])
        for f in frames:
            poses[f][k] = fp[f]
        X_WO[k] = fp[info.name]
    return t, q, poses, X_WO, held


def _object_track(X_WO: np.ndarray, held: np.ndarray, rest: np.ndarray | None) -> np.ndarray:
    """The object's pose per sample: by FK while held, standing still before and after."""
    out = X_WO.copy()
    idx = np.flatnonzero(held)
    if idx.size == 0:
        out[:] = rest if rest is not None else X_WO[0]
        return out
    out[: idx[0]] = X_WO[idx[0]]
    out[idx[-1] + 1:] = X_WO[idx[-1]]
    return out


def replay_scene(plans, robot, scene, knowledge=None, gap: float = 0.5) -> ReplayScene:
    """Plain replay data of plans executed one after another (a plan's timeline starts `gap`
    seconds after the previous one ends). `robot`: the RobotModel without an object; `scene`:
    the Scene the plans were made in. Each plan's object is its own (object_info, or the
    file's object_entry); knowledge (default: the bundled KnowledgeBase) only stands in for a
    plan that has none (an old file)."""
    records = [as_record(p) for p in plans]
    if not records:
        raise ValueError("replay: no plans")
    infos = {}  # per object name: the first plan's own object, else the knowledge base's
    for r in records:
        if r.object_info is not None:
            infos.setdefault(r.object, r.object_info)
    for i, r in enumerate(records):
        if r.object not in infos:
            infos[r.object] = _known_object(r, i, knowledge)
    objects = list(dict.fromkeys(r.object for r in records))
    ts, qs, segs, piv, phase, seg_ix = [], [], [], [], [], []
    link_poses: dict[str, list] = {f: [] for f in robot.frames}
    tracks: dict[str, list] = {o: [] for o in objects}   # per plan, per object: (N_i, 4, 4)
    q_prev = scene.default_q(robot)
    offset = 0.0
    last_pose: dict[str, np.ndarray] = {}
    for i, rec in enumerate(records):
        info = infos[rec.object] if rec.object_info is None else rec.object_info
        t, q, poses, X_WO, held = _plan_samples(robot, scene, info, rec, q_prev)
        rest = last_pose.get(rec.object, _pick_pose(scene, info, rec))
        own = _object_track(X_WO, held, rest)
        for o in objects:
            if o == rec.object:
                tracks[o].append(own)
            else:
                still = last_pose.get(o, None)
                tracks[o].append(None if still is None else np.repeat(still[None], len(t), 0))
        last_pose[rec.object] = own[-1]
        for f in robot.frames:
            link_poses[f].append(poses[f])
        ts.append(t + offset)
        qs.append(q)
        a = rec.pivot_angle() if len(rec.t) else np.full(len(t), np.nan)
        piv.append(np.where(held, a, np.nan))
        phase.extend(_phase_names(rec, t))
        seg_ix.append(np.full(len(t), i))
        segs.append(Segment(rec, offset, offset + float(t[-1]),
                            [{**p, "t_start": p["t_start"] + offset, "t_end": p["t_end"] + offset}
                             for p in rec.phases],
                            [(a0 + offset, a1 + offset) for a0, a1 in rec.pivoting_intervals()],
                            [(te + offset, m) for te, m in rec.switch_events]))
        q_prev = q[-1]
        offset += float(t[-1]) + gap
    poses_all = {f"robot/{f}": np.concatenate(v) for f, v in link_poses.items()}
    for o in objects:
        poses_all[f"objects/{o}"] = _fill_before_first(tracks[o], scene, infos[o], records)
    geoms = [Geometry(f"robot/{g.body}", g.name, g.kind, g.dims, g.X_BS, g.mesh_path, g.scale)
             for g in robot_geometries(robot)]
    for o in objects:
        info = infos[o]
        geoms.append(shape_geometry(f"objects/{o}", o, info.shape, info.X_OS))
    return ReplayScene(t=np.concatenate(ts), poses=poses_all, geometries=geoms,
                       obstacles=[obstacle_geometry(ob) for ob in scene.obstacles],
                       segments=segs, pivot_angle=np.concatenate(piv), phase=phase,
                       segment=np.concatenate(seg_ix), joint_q=np.concatenate(qs),
                       robot_joint_names=list(robot.joint_names),
                       scene_name=getattr(scene, "name", ""))


def _known_object(rec: PlanRecord, i: int, knowledge):
    """The knowledge base's object of a plan without its own; ValueError naming the plan."""
    from ..knowledge import KnowledgeBase
    kb = knowledge or KnowledgeBase.default()
    try:
        return kb[rec.object]
    except KeyError as exc:
        raise ValueError(f"replay: plan {i} ({rec.object}): {exc.args[0]} (and the plan has "
                         f"no object_entry)") from None


def _fill_before_first(parts: list, scene, info, records) -> np.ndarray:
    """An object's track over all plans: before its own plan it stands at its first pose."""
    first = next(p for p in parts if p is not None)[0]
    return np.concatenate([p if p is not None else
                           np.repeat(first[None], len(r.t) if len(r.t) else 2, 0)
                           for p, r in zip(parts, records)])


def _phase_names(rec: PlanRecord, t: np.ndarray) -> list[str]:
    if not rec.phases:
        return ["" for _ in t]
    out = []
    for tk in t:
        name = rec.phases[-1]["name"]
        for p in rec.phases:
            if p["t_start"] - 1e-9 <= tk < p["t_end"] - 1e-9:
                name = p["name"]
                break
        out.append(name)
    return out


# -- an executed plan ------------------------------------------------------------------------------
@dataclass
class ExecutionRecord:
    """A plan's held part executed in the grasp simulator (or on a robot), on the log's clock:
    t [s] from the start of the log; the plan's time t_plan maps to t_plan - t_grasp + settle."""

    t: np.ndarray                 # (M,) [s]
    log: dict                     # arrays at the sensor rate (GraspSim.run's keys)
    gp: np.ndarray                # (M,) bool: the controller was in gripper pivoting
    settle: float                 # [s] before the motion started
    t_grasp: float                # [s] plan time at which the held motion starts
    plan: PlanRecord
    dropped: bool = False

    def plan_time_to_log(self, t_plan):
        return np.asarray(t_plan, float) - self.t_grasp + self.settle


def execution_record(report, plan, settle: float = 1.0) -> ExecutionRecord:
    """execute.simulate_plan's ExecutionReport (with the `settle` it was run with) and its
    plan as an ExecutionRecord."""
    from .. import _core
    rec = as_record(plan)
    log = report.log
    grasp = [p for p in rec.phases if p["name"] == "grasp"]
    t_grasp = float(grasp[0]["t_end"]) if grasp else 0.0
    gp = np.asarray(log["mode"]) == int(_core.GraspMode.Pivoting)
    return ExecutionRecord(t=np.asarray(log["t"], float), log=log, gp=gp, settle=float(settle),
                           t_grasp=t_grasp, plan=rec, dropped=bool(report.dropped))


def bands(t: np.ndarray, flag: np.ndarray) -> list[tuple[float, float]]:
    """[t0, t1] intervals where flag is True."""
    flag = np.asarray(flag, bool)
    edges = np.flatnonzero(np.diff(np.r_[0, flag.astype(int), 0]))
    return [(float(t[s]), float(t[min(e, len(t) - 1)])) for s, e in zip(edges[::2], edges[1::2])]


def command_schedule(rec: PlanRecord, grasp_force: float | None = None) -> list[dict]:
    """The grasp controller's commands over the plan, in time order: {t [s] from the plan's
    start, command (GraspCommand name: open, grasp, hold, slip_avoidance, pivot, release, ...),
    width [m] of the gripper phase it starts (open / grasp / release), force [N] (grasp /
    hold)}. They are the plan's own commands (plan.commands, the file's "commands"), one for
    one; grasp_force [N], if given, replaces the force of the grasp commands. Only for an old
    file without commands (rec.commands is None; schedule_source says so) they are rebuilt
    from the phases and the switch events."""
    if rec.commands is None:
        return _schedule_from_phases(rec, grasp_force)
    widths = {}
    for p in rec.phases:
        if p.get("gripper", "none") != "none":
            widths.setdefault(round(float(p["t_start"]), 9), float(p.get("gripper_width", 0.0)))
    out = []
    for c in rec.commands:
        cmd = {"t": float(c["t"]), "command": str(c["command"])}
        if cmd["command"] in ("open", "grasp", "release"):
            cmd["width"] = widths.get(round(cmd["t"], 9), 0.0)
        if cmd["command"] in ("grasp", "hold"):
            forced = cmd["command"] == "grasp" and grasp_force is not None
            cmd["force"] = float(grasp_force) if forced else float(c.get("value", 0.0))
        out.append(cmd)
    return out


def schedule_source(rec: PlanRecord) -> str:
    """Where command_schedule takes the commands from: "plan" (the plan's own schedule), or
    "phases" (an old file without commands: rebuilt from the phases and switch events)."""
    return "plan" if rec.commands is not None else "phases"


def _schedule_from_phases(rec: PlanRecord, grasp_force: float | None) -> list[dict]:
    """The schedule of an old file without commands: open (gripper width [m]) at the open
    phase, grasp at the grasp phase (width, force [N] if given), slip_avoidance when the grasp
    closes and at each SlippingAvoidance event, pivot at each GripperPivoting event, release
    at the release phase."""
    out = []
    for p in rec.phases:
        kind = p.get("gripper", "none")
        if kind == "open":
            out.append({"t": p["t_start"], "command": "open", "width": p.get("gripper_width", 0.0)})
        elif kind in ("grasp", "close"):
            cmd = {"t": p["t_start"], "command": "grasp", "width": p.get("gripper_width", 0.0)}
            if grasp_force is not None:
                cmd["force"] = float(grasp_force)
            out.append(cmd)
            out.append({"t": p["t_end"], "command": "slip_avoidance"})
        elif kind == "release":
            out.append({"t": p["t_start"], "command": "release",
                        "width": p.get("gripper_width", 0.0)})
    for t, mode in rec.switch_events:
        out.append({"t": t, "command": "pivot" if mode == GP else "slip_avoidance"})
    order = {"open": 0, "grasp": 1, "slip_avoidance": 2, "pivot": 3, "release": 4}
    out.sort(key=lambda c: (c["t"], order[c["command"]]))
    # A switch event at the very instant the grasp closes replaces the default slip_avoidance.
    dedup = []
    for c in out:
        if dedup and abs(dedup[-1]["t"] - c["t"]) < 1e-9 and \
                {dedup[-1]["command"], c["command"]} == {"slip_avoidance", "pivot"}:
            dedup[-1] = c
            continue
        dedup.append(c)
    return dedup
