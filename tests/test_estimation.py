"""estimate_mu (rubbing) beyond the first load ramp: a breakaway or a clear error, never a
number fitted on a grasp that held."""
from __future__ import annotations

import pytest

from pivotplan.experiments.estimation import estimate_mu
from pivotplan.grasping import GripperConfig
from pivotplan.knowledge import KnowledgeBase, object_entry, object_from_entry


def _with_mu(name: str, mu: float):
    entry = object_entry(KnowledgeBase.default()[name])
    entry["mu"] = mu
    return object_from_entry(name, entry, "test")


@pytest.mark.parametrize("mu", [0.95, 1.2, 4.0])
def test_mu_that_outlasts_the_first_ramp_is_recovered(mu):
    """Breakaway at mu 0.95 needs a > (3.75 mu - 1) g = 25 m/s^2, beyond the first ramp's
    24 m/s^2; at mu 4 the pads' elastic shear alone passes 2 mm before the break. The estimate
    is the true mu (the simulator's) within 5 %, after a slide of the object on the pads."""
    est, log = estimate_mu(_with_mu("B", mu), GripperConfig.default())
    assert est == pytest.approx(mu, rel=0.05)
    assert log["slip"].max() > 2e-3


def test_breakaway_acceleration_is_the_static_friction_limit():
    """m (g + a) = static_ratio mu F_hold: with the default 3 m g hold and static_ratio 1.25,
    a = (3.75 mu - 1) g."""
    from pivotplan.experiments.estimation import breakaway_acceleration
    obj, cfg = _with_mu("B", 1.2), GripperConfig.default()
    assert cfg.contact["static_ratio"] == 1.25
    a = breakaway_acceleration(obj, cfg, 3.0 * obj.mass * 9.81, 1.2)
    assert a == pytest.approx((3.75 * 1.2 - 1) * 9.81, rel=1e-12)


def test_no_breakaway_is_an_error_not_a_number(monkeypatch):
    """When even the largest load (sized for the knowledge base's largest mu, here lowered to
    0.9) does not break the object away, the estimate is refused with the reason."""
    obj = _with_mu("B", 1.2)
    monkeypatch.setattr("pivotplan.knowledge.MAX_MU", 0.9)
    with pytest.raises(RuntimeError, match=r"estimate_mu\(B\): no breakaway: the object did "
                                           r"not slide 2 mm under the largest load"):
        estimate_mu(obj, GripperConfig.default())
