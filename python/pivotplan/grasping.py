"""Grasp control and simulation helpers: the gripper/pad configuration (data/gripper.yaml),
controllers and simulators for knowledge-base objects, scripted tool motions, plots."""
from __future__ import annotations

import contextlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import _core
from ._data import data_path
from ._yaml import Fields, SchemaError, load_yaml


@dataclass(frozen=True)
class GripperConfig:
    """Parsed gripper.yaml: pads (list of 2 dicts delta/gamma/k), controller, gripper, sensor
    and contact (the true pad physics of the simulator) sections (dicts of floats, SI units).
    Forces are grasp forces: the sum over the two pads (each pad carries half)."""

    pads: tuple
    controller: dict
    gripper: dict
    sensor: dict
    contact: dict
    source: str = "<memory>"

    @classmethod
    def default(cls) -> "GripperConfig":
        return cls.load(data_path("gripper.yaml"))

    @classmethod
    def load(cls, path) -> "GripperConfig":
        path = Path(path)
        top = Fields(load_yaml(path), str(path))
        top.version()
        pads_raw = top.raw("pads")
        if not isinstance(pads_raw, list) or len(pads_raw) != 2:
            raise SchemaError(f"{path}.pads: expected a list of 2 pads")
        pads = []
        for i, p in enumerate(pads_raw):
            f = Fields(p, f"{path}.pads[{i}]")
            delta = f.number("delta", positive=True)
            if not delta <= MAX_PAD_DELTA:
                raise SchemaError(f"{f.where}.delta: must be in (0, {MAX_PAD_DELTA:g}] m/N^gamma, "
                                  f"got {delta}")
            gamma = f.number("gamma")
            if not 0 < gamma < 1:
                raise SchemaError(f"{f.where}.gamma: must be in (0, 1), got {gamma}")
            k = f.number("k", positive=True)
            if not PAD_K_RANGE[0] <= k <= PAD_K_RANGE[1]:
                raise SchemaError(f"{f.where}.k: must be in [{PAD_K_RANGE[0]:g}, "
                                  f"{PAD_K_RANGE[1]:g}], got {k}")
            f.check_unknown()
            pads.append({"delta": delta, "gamma": gamma, "k": k})
        sections = {}
        for name, keys in _SECTIONS.items():
            f = top.mapping(name)
            sections[name] = {k: f.number(k, nonnegative=True) for k in keys}
            for k in _POSITIVE.get(name, ()):
                if not sections[name][k] > 0:
                    raise SchemaError(f"{f.where}.{k}: must be > 0, got {sections[name][k]}")
            for k, lo, hi, brackets in _RANGES.get(name, ()):
                _check_range(f.where, sections[name], k, lo, hi, brackets)
            f.check_unknown()
        top.check_unknown()
        return cls(tuple(pads), sections["controller"], sections["gripper"], sections["sensor"],
                   sections["contact"], str(path))

    # --- builders -------------------------------------------------------------------------
    def controller_params(self, obj, mu: float | None = None, combine: str = "Sum"):
        """SlipControllerParams for a knowledge-base object (mu from the object unless given).
        pivotplan-rt maps its config the same way in C++ (cpp/src/app/controller_config.cpp);
        tests/test_rt.py checks that the two agree."""
        c = self.controller
        p = _core.SlipControllerParams()
        p.mu = float(obj.mu if mu is None else mu)
        p.pads = [_core.PadParams(**pad) for pad in self.pads]
        p.combine = getattr(_core.FingerCombination, combine)
        for k in ("safety_gain", "pivot_gain", "min_force", "max_force", "ramp_rate",
                  "contact_force", "kp", "ki", "leak_time", "dynamic_max", "omega_deadband"):
            setattr(p, k, c[k])
        p.observer.cog = np.asarray(obj.p_OCog, float)[1:]
        p.observer.inertia = obj.inertia_grasp_point()
        return p

    def make_controller(self, obj, mu: float | None = None, combine: str = "Sum"):
        """The SlipController of this config for `obj`; ValueError naming the config file and
        the object if the C++ validator refuses the pair."""
        with self._named(obj):
            return _core.SlipController(self.controller_params(obj, mu, combine))

    def make_sim(self, obj, seed: int = 1, noise: bool = True, **true_overrides):
        """GraspSim of the object: true contact = knowledge-base mu, pad 0 and the contact
        section; keyword arguments override GraspSimParams fields."""
        with self._named(obj):
            return _core.GraspSim(*self.sim_parts(obj, seed, noise, **true_overrides))

    @contextlib.contextmanager
    def _named(self, obj):
        """A C++ validator's refusal (a ValueError) prefixed by this config's file and the
        object (the two inputs it was built from)."""
        try:
            yield
        except ValueError as exc:  # the same type (InputError), the message prefixed
            raise type(exc)(f"{self.source} with object {getattr(obj, 'name', '?')!r}: "
                            f"{exc}") from None

    def sim_parts(self, obj, seed: int = 1, noise: bool = True, **true_overrides):
        """What make_sim builds its GraspSim of: (GraspSimParams, ObjectModel,
        GripperModelParams, TactileSensorParams); a GripperPlant takes the same. The object is
        `obj` itself (the sim derives its face and inertia from its shape and mass)."""
        sp = _core.GraspSimParams()
        sp.mu = float(true_overrides.pop("mu", obj.mu))
        sp.pad = _core.PadParams(**self.pads[0])
        for k, v in self.contact.items():
            setattr(sp, _CONTACT_FIELD.get(k, k), v)
        for k, v in true_overrides.items():
            setattr(sp, k, v)
        g = _core.GripperModelParams()
        for k, v in self.gripper.items():
            setattr(g, k, v)
        g.max_force = self.controller["max_force"]
        s = _core.TactileSensorParams()
        for k, v in self.sensor.items():
            setattr(s, k, v if noise or k in ("rate",) else 0.0)
        s.seed = seed
        return sp, _core.ObjectModel(obj), g, s


_SECTIONS = {
    "controller": ("safety_gain", "pivot_gain", "min_force", "max_force", "grasp_force",
                   "ramp_rate", "contact_force", "kp", "ki", "leak_time", "dynamic_max",
                   "omega_deadband"),
    "contact": ("static_ratio", "viscous_translation", "viscous_torsion", "pad_radius",
                "shear_modulus"),
    "gripper": ("stiffness", "max_speed", "force_gain", "lag", "delay", "max_opening"),
    "sensor": ("rate", "force_noise", "torque_noise", "force_bias", "torque_bias"),
}
# The C++ validators' bounds (contact_model.hpp, slip_controller.cpp, grasp_sim.cpp,
# gripper_model.cpp; pivotplan-rt's rt_config.cpp for grasp_force), with the file's names. A
# bound that names a field is that field's value.
MAX_PAD_DELTA = 0.1
PAD_K_RANGE = (0.5, 1000.0)


_RANGES = {  # (field, low, high, brackets); "[" / "]" include the bound, "(" / ")" do not
    "controller": [("safety_gain", 1.0, 10.0, "[]"),
                   ("pivot_gain", 1.0, "safety_gain", "[]"),
                   # below max_wrench (400 N, the controller's default: larger is implausible),
                   # not below approach_force (0.5 N, the force while closing)
                   ("max_force", "min_force", 400.0, "()"),
                   ("max_force", 0.5, 400.0, "[)"),
                   ("grasp_force", "min_force", "max_force", "[]"),
                   ("contact_force", 0.0, "max_force", "()")],
    "contact": [("static_ratio", 1.0, 2.0, "[]"), ("pad_radius", 0.0, 0.1, "(]"),
                ("shear_modulus", 0.0, 1e9, "[]")],
    "gripper": [("delay", 0.0, 1.0, "[)")],
}


def _check_range(where: str, values: dict, key: str, lo, hi, brackets: str) -> None:
    def bound(b):
        return (b, values[b]) if isinstance(b, str) else (None, b)
    (lo_name, lo_v), (hi_name, hi_v) = bound(lo), bound(hi)
    v = values[key]
    ok = ((lo_v <= v if brackets[0] == "[" else lo_v < v)
          and (v <= hi_v if brackets[1] == "]" else v < hi_v))
    if not ok:
        def text(name, x):
            return f"{name} = {x:g}" if name else f"{x:g}"
        raise SchemaError(f"{where}.{key}: must be in {brackets[0]}{text(lo_name, lo_v)}, "
                          f"{text(hi_name, hi_v)}{brackets[1]}, got {v:g}")


_CONTACT_FIELD = {"shear_modulus": "pad_shear_modulus"}  # YAML key -> GraspSimParams field
_POSITIVE = {"controller": ("safety_gain", "min_force", "max_force", "ramp_rate", "leak_time",
                            "contact_force"),
             "gripper": ("stiffness", "max_speed", "force_gain", "max_opening"),
             "contact": ("static_ratio", "pad_radius"),
             "sensor": ("rate",)}


def top_grasp_pose() -> np.ndarray:
    """X_WT of a grasp from above: z_T down, x_T (pivot axis) horizontal."""
    X = np.eye(4)
    X[:3, :3] = np.diag([1.0, -1.0, -1.0])
    X[:3, 3] = [0.5, 0.0, 1.0]
    return X


def _axis_rot(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def scripted_motion(axis_T, angle=0.0, dist=0.0, T=2.0, t_pre=1.0, t_post=1.0, n=None,
                    X0=None, ramp=None):
    """Rotation by angle [rad] about, or translation by dist [m] along, the tool axis axis_T (in
    T), lasting T [s] after t_pre [s]; analytic accelerations. The profile is minimum jerk, or
    with ramp [s] (0 < ramp <= T / 2) trapezoidal in velocity: constant acceleration for ramp
    seconds at either end around a constant-velocity plateau (a velocity-step-like command)."""
    if ramp is not None and not (0.0 < ramp <= 0.5 * T):
        raise ValueError(f"ramp: must be in (0, T/2] = (0, {0.5 * T:g}] s (got {ramp})")
    X0 = top_grasp_pose() if X0 is None else np.asarray(X0, float)
    ax_W = X0[:3, :3] @ (np.asarray(axis_T, float) / np.linalg.norm(axis_T))
    tend = t_pre + T + t_post
    n = n or int(tend * (200 if ramp is None else 1000)) + 2
    ts = np.linspace(0.0, tend, n)
    inside = (ts > t_pre) & (ts < t_pre + T)
    if ramp is None:
        u = np.clip((ts - t_pre) / T, 0, 1)
        p = 10 * u**3 - 15 * u**4 + 6 * u**5
        dp = inside * (30 * u**2 - 60 * u**3 + 30 * u**4) / T
        ddp = inside * (60 * u - 180 * u**2 + 120 * u**3) / T**2
    else:
        s = np.clip(ts - t_pre, 0, T)  # time into the motion [s]
        v = 1.0 / (T - ramp)  # plateau rate of the unit path [1/s]
        acc = v / ramp
        up, down = s < ramp, s > T - ramp
        p = np.where(up, 0.5 * acc * s**2,
                     np.where(down, 1.0 - 0.5 * acc * (T - s)**2, v * (s - 0.5 * ramp)))
        dp = inside * np.where(up, acc * s, np.where(down, acc * (T - s), v))
        ddp = inside * np.where(up, acc, np.where(down, -acc, 0.0))
    X = []
    for pi in p:
        M = X0.copy()
        M[:3, :3] = _axis_rot(ax_W, angle * pi) @ X0[:3, :3]
        M[:3, 3] = X0[:3, 3] + ax_W * dist * pi
        X.append(M)
    a = np.outer(dist * ddp, ax_W)
    w = np.outer(angle * dp, ax_W)
    dw = np.outer(angle * ddp, ax_W)
    return _core.ToolMotion(list(ts), X, a, w, dw)


def plot_run(log: dict, path, title: str = "") -> None:
    """The paper's figure style: grasp force (actual, fn_SA, fn_GP) over time, pivot velocity
    below, grey bands where pivoting is active."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = log["t"]
    piv = log["mode"] == int(_core.GraspMode.Pivoting)
    fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(7, 4.5))
    for ax in (ax1, ax2):
        edges = np.flatnonzero(np.diff(np.r_[0, piv.astype(int), 0]))
        for s, e in zip(edges[::2], edges[1::2]):
            ax.axvspan(t[s], t[min(e, len(t) - 1)], color="0.85", lw=0)
    ax1.plot(t, log["fn_measured"], "k", label="actual")
    ax1.plot(t, log["fn_sa"], "b--", label="$f_n^{SA}$")
    ax1.plot(t, log["fn_gp"], "r:", label="$f_n^{GP}$")
    ax1.set_ylabel("grasp force [N]")
    ax1.legend(loc="upper right", fontsize=8)
    ax2.plot(t, log["omega"], "k")
    ax2.set_ylabel("pivot velocity [rad/s]")
    ax2.set_xlabel("time [s]")
    if title:
        ax1.set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
