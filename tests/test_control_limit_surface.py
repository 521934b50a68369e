"""Python face of the control area: closed forms through the bindings, bad input, NaN faults."""
import math

import numpy as np
import pytest

import pivotplan as pp
from pivotplan import _core


def test_xi_closed_forms():
    # Hertz: xi = 3 pi / 32; uniform (k = inf): 1/3
    assert pp.LimitSurface(k=2).xi == pytest.approx(3 * math.pi / 32, abs=1e-5)
    assert pp.LimitSurface(k=math.inf).xi == pytest.approx(1 / 3, abs=1e-9)


def test_min_normal_force_corners_and_boundary():
    ls = pp.LimitSurface(k=4)
    mu, delta, gamma = 0.9, 0.005, 0.28
    assert ls.min_normal_force(2.0, 0.0, mu, delta, gamma) == pytest.approx(2.0 / mu)
    fn = 6.0
    tau = 2 * mu * ls.xi * delta * fn ** (1 + gamma)
    assert ls.min_normal_force(0.0, tau, mu, delta, gamma) == pytest.approx(fn, rel=1e-6)
    f = ls.min_normal_force(1.0, 0.01, mu, delta, gamma)
    a, b = 1.0 / (mu * f), 0.01 / ls.max_torque(f, mu, delta, gamma)
    assert ls.torque_at(a) == pytest.approx(b, rel=1e-6)
    assert math.isnan(ls.min_normal_force(float("nan"), 0.0, mu, delta, gamma))


def test_bad_parameters_raise_value_error_naming_field():
    with pytest.raises(ValueError, match="k"):
        pp.LimitSurface(k=0)
    for field, value, name in [("mu", 0.0, "mu"), ("mu", -1.0, "mu")]:
        p = pp.SlipControllerParams()
        setattr(p, field, value)
        with pytest.raises(ValueError, match=name):
            pp.SlipController(p)
    p = pp.SlipControllerParams()
    p.pads = [_core.PadParams(delta=0.005, gamma=1.2), _core.PadParams()]
    with pytest.raises(ValueError, match=r"pads\[0\].gamma"):
        pp.SlipController(p)
    p.pads = [_core.PadParams(), _core.PadParams(delta=-1)]
    with pytest.raises(ValueError, match=r"pads\[1\].delta"):
        pp.SlipController(p)


def test_controller_step_and_nan_fault():
    p = pp.SlipControllerParams()
    p.mu = 0.5
    c = pp.SlipController(p)
    assert c.grasp(5.0)
    w0 = np.array([5.0, 0, 0, 0, 0, 0])
    w1 = np.array([-5.0, 0, 0, 0, 0, 0])
    for _ in range(200):
        c.step(w0, w1, 0.002)
    assert c.mode == _core.GraspMode.Holding
    assert c.start_slip_avoidance(False)
    w0[2] = w1[2] = 1.5
    f = c.step(w0, w1, 0.002)
    assert f == pytest.approx(1.1 * 3.0 / 0.5)
    bad = w0.copy()
    bad[3] = np.inf
    out = c.step_full(bad, w1, 0.002)
    assert out["status"] == _core.ControlStatus.NonFiniteInput
    assert out["force"] == f
    with pytest.raises(ValueError, match="wrench0"):
        c.step(np.zeros(5), w1, 0.002)
