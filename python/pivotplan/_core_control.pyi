# Stubs of the control and sim bindings (pivotplan._core).
from typing import Any, Sequence
import enum
import numpy as np
from numpy.typing import ArrayLike

class LimitSurface:
    def __init__(self, k: float = 4.0, table_size: int = 257) -> None: ...
    @property
    def k(self) -> float: ...
    @property
    def xi(self) -> float: ...
    @property
    def table_size(self) -> int: ...
    @staticmethod
    def integrate(k: float, c: float, n_r: int = 200, n_phi: int = 256) -> tuple[float, float]: ...
    @staticmethod
    def compute_xi(k: float, n: int = 200000) -> float: ...
    def at(self, c: float) -> tuple[float, float]: ...
    def torque_at(self, ft_n: float) -> float: ...
    def force_at(self, tau_n: float) -> float: ...
    def contains(self, ft_n: float, tau_n: float) -> bool: ...
    def max_torque(self, fn: float, mu: float, delta: float, gamma: float) -> float: ...
    def min_normal_force(self, ft: float, tau: float, mu: float, delta: float, gamma: float) -> float: ...

class PadParams:
    delta: float
    gamma: float
    k: float
    def __init__(self, delta: float = 0.005, gamma: float = 0.28, k: float = 4.0) -> None: ...

class SlipObserverParams:
    inertia: float
    cog: np.ndarray
    sigma0: float
    sigma1: float
    sigma2: float
    abs_eps: float
    q_theta: float
    q_omega: float
    q_z: float
    r_tau: float
    p0: float
    def __init__(self) -> None: ...

class GraspMode(enum.Enum):
    Open: int
    Grasping: int
    Holding: int
    SlipAvoidance: int
    Pivoting: int
    Releasing: int

class ControlStatus(enum.Enum):
    Ok: int
    Saturated: int
    NonFiniteInput: int
    InvalidTimeStep: int

class FingerCombination(enum.Enum):
    Sum: int
    Max: int

class SlipControllerParams:
    mu: float
    pads: list[PadParams]
    combine: FingerCombination
    safety_gain: float
    min_force: float
    max_force: float
    contact_force: float
    approach_force: float
    ramp_rate: float
    observer: SlipObserverParams
    kp: float
    ki: float
    leak_time: float
    dynamic_max: float
    omega_deadband: float
    def __init__(self) -> None: ...

class SlipController:
    def __init__(self, params: SlipControllerParams) -> None: ...
    def step(self, wrench0: ArrayLike, wrench1: ArrayLike, dt: float) -> float: ...
    def step_full(self, wrench0: ArrayLike, wrench1: ArrayLike, dt: float) -> dict[str, Any]: ...
    def last(self) -> dict[str, Any]: ...
    def grasp(self, target_force: float) -> bool: ...
    def hold(self, force: float) -> bool: ...
    def start_slip_avoidance(self, dynamic: bool = False) -> bool: ...
    def start_pivoting(self) -> bool: ...
    def release(self) -> bool: ...
    def open(self) -> None: ...
    @property
    def mode(self) -> GraspMode: ...
    @property
    def params(self) -> SlipControllerParams: ...
    def finger_min_force(self, finger: int, wrench: ArrayLike) -> float: ...

class ToolMotion:
    def __init__(self, t: Sequence[float], X_WT: Sequence[ArrayLike], a_WT: ArrayLike = ...,
                 w_WT: ArrayLike = ..., dw_WT: ArrayLike = ...) -> None: ...
    @property
    def start_time(self) -> float: ...
    @property
    def end_time(self) -> float: ...
    def sample(self, t: float) -> dict[str, np.ndarray]: ...

class GripperModelParams:
    stiffness: float
    max_speed: float
    force_gain: float
    lag: float
    delay: float
    max_force: float
    max_opening: float
    def __init__(self) -> None: ...

class TactileSensorParams:
    rate: float
    force_noise: float
    torque_noise: float
    force_bias: float
    torque_bias: float
    seed: int
    def __init__(self) -> None: ...

class GraspObject:
    mass: float
    cog: np.ndarray
    inertia: float
    width: float
    def __init__(self) -> None: ...

class GraspSimParams:
    mu: float
    pad: PadParams
    dt: float
    viscous_torsion: float
    drop_distance: float
    gravity_W: np.ndarray
    def __init__(self) -> None: ...

class GraspSim:
    def __init__(self, params: GraspSimParams, object: GraspObject, gripper: GripperModelParams,
                 sensor: TactileSensorParams) -> None: ...
    def run(self, controller: SlipController, motion: ToolMotion,
            events: Sequence[tuple[float, str, float]], duration: float, theta0: float = 0.0,
            force0: float = 0.0) -> dict[str, Any]: ...
