"""The MLP calibration's backpropagation (calibrate._mlp_grads) against central finite
differences of the loss the trainer minimises: the mean squared error over the batch and the
outputs, in normalised units (calibrate.fit_mlp)."""

import numpy as np
import pytest

from pivotplan import calibrate


def _loss(params, X, Y):
    # Written out here, not through _mlp_forward: tanh hidden layers, a linear output layer.
    h = X
    for k in range(0, len(params), 2):
        z = h @ params[k].T + params[k + 1]
        h = z if k == len(params) - 2 else np.tanh(z)
    return np.mean((h - Y) ** 2)


def _central_differences(params, X, Y, step=1e-6):
    grads = []
    for k, p in enumerate(params):
        g = np.empty_like(p)
        for i in np.ndindex(p.shape):
            plus = [q.copy() for q in params]
            minus = [q.copy() for q in params]
            plus[k][i] += step
            minus[k][i] -= step
            g[i] = (_loss(plus, X, Y) - _loss(minus, X, Y)) / (2 * step)
        grads.append(g)
    return grads


@pytest.mark.parametrize("sizes", [(4, 5, 3), (6, 4, 3, 2)])
def test_mlp_grads_equal_central_differences_of_the_mse(sizes):
    rng = np.random.default_rng(7)
    params = []
    for n_in, n_out in zip(sizes[:-1], sizes[1:]):
        # weights large enough that tanh is well off its linear part (1 - h^2 matters)
        params += [rng.normal(0, 1.0 / np.sqrt(n_in), (n_out, n_in)) * 2.0, rng.normal(0, 0.5, n_out)]
    X = rng.normal(size=(9, sizes[0]))
    Y = rng.normal(size=(9, sizes[-1]))
    got = calibrate._mlp_grads(params, X, Y)
    want = _central_differences(params, X, Y)
    assert [g.shape for g in got] == [p.shape for p in params]
    for k, (g, w) in enumerate(zip(got, want)):
        # Central differences with h = 1e-6: truncation ~h^2 |f'''|, rounding ~eps |f| / h,
        # both below 1e-9 for losses of order 1; the gradients are of order 0.1.
        scale = np.abs(w).max()
        assert scale > 1e-3, k  # a parameter that matters, so the comparison means something
        np.testing.assert_allclose(g, w, rtol=0, atol=1e-6 * scale, err_msg=f"parameter {k}")
