import numpy as np
import pytest

import pivotplan as pp


@pytest.fixture
def robot():
    return pp.RobotModel.default()


@pytest.fixture
def rng():
    return np.random.default_rng(12345)


def random_q(model, rng):
    lo = np.where(np.isfinite(model.lower), model.lower, -np.pi)
    hi = np.where(np.isfinite(model.upper), model.upper, np.pi)
    lo, hi = np.maximum(lo, -2.0), np.minimum(hi, 2.0)
    return rng.uniform(lo, hi)
