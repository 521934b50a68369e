"""Tactile sensor calibration: fit 25 bias-removed taxel voltages -> the 6-axis contact wrench of
the finger (sensor frame S: fx < 0 under compression, moment about the pad centre) from a
recording of (voltages, reference wrench) pairs, and write the C++ calibration file format
(``cpp/include/pivotplan/io/tactile_calibration.hpp``).

Models: ``linear`` and ``quadratic`` least squares (ridge-regularised) and ``mlp``, a small
feed-forward network (tanh hidden layers, linear output) trained by mini-batch Adam (Kingma and
Ba, ICLR 2015), all in numpy. The fit reports the held-out error per axis.

Recording file: CSV text with the header ``v0,...,v24,fx,fy,fz,mx,my,mz`` and one sample per
row: the voltages [V] the driver delivers (``TactileReading.volts``: bias removed, grid order)
and the reference wrench [N, N m] in the sensor frame (from an F/T sensor in place of the
object). ``make_emulator_recording`` produces one from the emulated pad.
"""
from __future__ import annotations

import argparse
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

HELP = "fit a tactile sensor calibration (linear, quadratic, mlp) from a recording"
AXES = ("fx", "fy", "fz", "mx", "my", "mz")
N_TAXELS = 25
MAGIC = "pivotplan-tactile-calibration 1"
MIN_ROWS = 10  # samples a recording needs at least


@dataclass
class Calibration:
    """A calibration model in the file format's terms. layers: list of (W (out, in), b (out),
    activation) with activation 'linear', 'tanh' or 'relu'."""

    kind: str
    input_offset: np.ndarray
    input_scale: np.ndarray
    output_offset: np.ndarray
    output_scale: np.ndarray
    layers: list = field(default_factory=list)

    def features(self, volts: np.ndarray) -> np.ndarray:
        x = (np.asarray(volts, float) - self.input_offset) * self.input_scale
        return quadratic_features(x) if self.kind == "quadratic" else x

    def evaluate(self, volts: np.ndarray) -> np.ndarray:
        """volts (n, 25) [V] -> wrenches (n, 6) [N, N m] (the C++ evaluation, in numpy)."""
        h = self.features(np.atleast_2d(volts))
        for W, b, act in self.layers:
            h = h @ W.T + b
            if act == "tanh":
                h = np.tanh(h)
            elif act == "relu":
                h = np.maximum(h, 0.0)
        return h * self.output_scale + self.output_offset


def quadratic_features(x: np.ndarray) -> np.ndarray:
    """[x, x_i x_j for i <= j] in the order of the file format (25 + 325 columns)."""
    i, j = np.triu_indices(x.shape[1])
    return np.hstack([x, x[:, i] * x[:, j]])


# --- recordings ---------------------------------------------------------------------------
def save_recording(path, volts: np.ndarray, wrenches: np.ndarray) -> None:
    header = ",".join([f"v{i}" for i in range(N_TAXELS)] + list(AXES))
    np.savetxt(path, np.hstack([volts, wrenches]), delimiter=",", header=header, comments="",
               fmt="%.9g")


def load_recording(path) -> tuple[np.ndarray, np.ndarray]:
    """(volts (n, 25), wrenches (n, 6)); ValueError naming the file and what is wrong."""
    path = Path(path)
    try:
        with open(path) as f:
            header = f.readline().strip().split(",")
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except (OSError, ValueError) as e:
        raise ValueError(f"{path}: cannot read the recording ({e})") from None
    want = [f"v{i}" for i in range(N_TAXELS)] + list(AXES)
    if header != want:
        raise ValueError(f"{path}: header must be {','.join(want)}")
    if data.shape[0] < MIN_ROWS or data.shape[1] != 31:
        raise ValueError(f"{path}: expected at least {MIN_ROWS} rows of 31 values, "
                         f"got {data.shape}")
    if not np.all(np.isfinite(data)):
        row = int(np.argwhere(~np.isfinite(data))[0, 0]) + 2
        raise ValueError(f"{path}: line {row} has a value that is not finite")
    return data[:, :N_TAXELS], data[:, N_TAXELS:]


def sample_wrenches(n: int, rng: np.random.Generator, fn_range=(0.5, 15.0), mu=0.8,
                    delta=0.005, gamma=0.28, xi=0.3, cop=0.0015) -> np.ndarray:
    """Random contact wrenches in S inside a conservative limit surface: tangential force and
    torsion share |ft| / (mu fn) + |tau| / tau_max <= 0.9 with tau_max = 2 mu xi delta
    fn^(1 + gamma) (Costanzo et al. 2018); centre of pressure within `cop` [m] of the centre."""
    fn = rng.uniform(*fn_range, n)
    a, b = rng.uniform(0, 1, n), rng.uniform(0, 1, n)
    flip = a + b > 1
    a[flip], b[flip] = 1 - a[flip], 1 - b[flip]
    ang = rng.uniform(0, 2 * np.pi, n)
    ft = 0.9 * a * mu * fn
    tau = 0.9 * b * 2 * mu * xi * delta * fn ** (1 + gamma) * rng.choice([-1.0, 1.0], n)
    r, phi = cop * np.sqrt(rng.uniform(0, 1, n)), rng.uniform(0, 2 * np.pi, n)
    y, z = r * np.cos(phi), r * np.sin(phi)
    return np.column_stack([-fn, ft * np.cos(ang), ft * np.sin(ang), tau, -z * fn, y * fn])


def make_emulator_recording(n: int = 4000, seed: int = 1, noise: float = 0.002):
    """A recording from the emulated pad (``TactilePadModel``): random reference wrenches, the
    quantised noisy taxel voltages they give, minus a bias taken as the driver does (mean of 100
    unloaded samples after skipping 10). Returns (volts (n, 25), wrenches (n, 6))."""
    from . import _core

    params = _core.TactilePadParams()
    params.noise = noise
    params.seed = seed
    pad = _core.TactilePadModel(params)
    bias = pad.sample_rows(np.zeros((110, 6)), True)[10:].mean(axis=0)
    W = sample_wrenches(n, np.random.default_rng(seed))
    return pad.sample_rows(W, True) - bias, W


# --- fitting ------------------------------------------------------------------------------
def _normalisation(V: np.ndarray, W: np.ndarray):
    in_off, in_sd = V.mean(axis=0), V.std(axis=0)
    out_off, out_sd = W.mean(axis=0), W.std(axis=0)
    return in_off, 1.0 / np.where(in_sd > 1e-9, in_sd, 1.0), out_off, np.where(out_sd > 1e-12, out_sd, 1.0)


def fit_least_squares(V: np.ndarray, W: np.ndarray, kind: str = "linear",
                      ridge: float = 1e-6) -> Calibration:
    """Linear or quadratic least squares in normalised units (ridge: Tikhonov weight per sample)."""
    cal = Calibration(kind, *_normalisation(V, W))
    X = cal.features(V)
    A = np.hstack([X, np.ones((len(X), 1))])
    Y = (W - cal.output_offset) / cal.output_scale
    reg = ridge * len(X) * np.eye(A.shape[1])
    reg[-1, -1] = 0.0
    theta = np.linalg.solve(A.T @ A + reg, A.T @ Y)  # (features + 1, 6)
    cal.layers = [(theta[:-1].T.copy(), theta[-1].copy(), "linear")]
    return cal


def fit_mlp(V: np.ndarray, W: np.ndarray, hidden=(32, 32), epochs: int = 800, batch: int = 128,
            lr: float = 3e-3, seed: int = 0, log=None) -> Calibration:
    """A tanh MLP 25 -> hidden... -> 6 trained by mini-batch Adam on the mean squared error in
    normalised units; the learning rate decays linearly to lr / 20."""
    cal = Calibration("mlp", *_normalisation(V, W))
    X = cal.features(V)
    Y = (W - cal.output_offset) / cal.output_scale
    rng = np.random.default_rng(seed)
    sizes = [N_TAXELS, *hidden, 6]
    params = []
    for i, o in zip(sizes[:-1], sizes[1:]):
        params += [rng.normal(0, np.sqrt(1.0 / i), (o, i)), np.zeros(o)]
    m = [np.zeros_like(p) for p in params]
    v = [np.zeros_like(p) for p in params]
    b1, b2, step = 0.9, 0.999, 0
    n = len(X)
    total = epochs * max(1, n // batch)
    for epoch in range(epochs):
        order = rng.permutation(n)
        for k in range(0, n - batch + 1, batch):
            idx = order[k:k + batch]
            grads = _mlp_grads(params, X[idx], Y[idx])
            step += 1
            rate = lr * (1 - 0.95 * step / total)
            for p, g, mi, vi in zip(params, grads, m, v):
                mi *= b1
                mi += (1 - b1) * g
                vi *= b2
                vi += (1 - b2) * g * g
                p -= rate * (mi / (1 - b1 ** step)) / (np.sqrt(vi / (1 - b2 ** step)) + 1e-8)
        if log and (epoch + 1) % 100 == 0:
            mse = np.mean((_mlp_forward(params, X)[-1] - Y) ** 2)
            log(f"  mlp epoch {epoch + 1}: training mse {mse:.2e}")
    nl = len(sizes) - 1
    cal.layers = [(params[2 * k].copy(), params[2 * k + 1].copy(),
                   "linear" if k == nl - 1 else "tanh") for k in range(nl)]
    return cal


def _mlp_forward(params, X):
    hs = [X]
    nl = len(params) // 2
    for k in range(nl):
        z = hs[-1] @ params[2 * k].T + params[2 * k + 1]
        hs.append(z if k == nl - 1 else np.tanh(z))
    return hs


def _mlp_grads(params, X, Y):
    """Gradients of the mean squared error by backpropagation."""
    hs = _mlp_forward(params, X)
    nl = len(params) // 2
    d = 2.0 * (hs[-1] - Y) / Y.size
    grads = [None] * len(params)
    for k in range(nl - 1, -1, -1):
        grads[2 * k] = d.T @ hs[k]
        grads[2 * k + 1] = d.sum(axis=0)
        if k:
            d = (d @ params[2 * k]) * (1 - hs[k] ** 2)
    return grads


def fit(V: np.ndarray, W: np.ndarray, model: str, **kw) -> Calibration:
    if model in ("linear", "quadratic"):
        return fit_least_squares(V, W, model, **{k: kw[k] for k in ("ridge",) if k in kw})
    if model == "mlp":
        return fit_mlp(V, W, **{k: kw[k] for k in ("hidden", "epochs", "seed", "log") if k in kw})
    raise ValueError(f"model must be linear, quadratic or mlp, got {model!r}")


def errors(cal: Calibration, V: np.ndarray, W: np.ndarray) -> dict:
    """Per axis: rms and max absolute error [N or N m], the range of the reference, and both
    errors in percent of that range."""
    E = cal.evaluate(V) - W
    out = {}
    for i, a in enumerate(AXES):
        rng = float(W[:, i].max() - W[:, i].min())
        rms, mx = float(np.sqrt(np.mean(E[:, i] ** 2))), float(np.abs(E[:, i]).max())
        p95 = float(np.percentile(np.abs(E[:, i]), 95))
        out[a] = {"rms": rms, "p95": p95, "max": mx, "range": rng,
                  "rms_pct": 100 * rms / rng if rng > 0 else 0.0,
                  "p95_pct": 100 * p95 / rng if rng > 0 else 0.0,
                  "max_pct": 100 * mx / rng if rng > 0 else 0.0}
    return out


def split(n: int, holdout: float, seed: int = 0):
    """Indices (train, test) of a random split with a `holdout` fraction held out."""
    order = np.random.default_rng(seed).permutation(n)
    k = max(1, int(round(holdout * n)))
    return order[k:], order[:k]


# --- the file format ----------------------------------------------------------------------
def _line(key: str, values) -> str:
    return key + "".join(f" {float(x):.17g}" for x in values)


def check_finite(cal: Calibration, what: str) -> None:
    """ValueError naming `what` and the first non-finite part of the model (a fit of values
    so large that its sums overflow gives inf / nan)."""
    parts = [("input_offset", cal.input_offset), ("input_scale", cal.input_scale),
             ("output_offset", cal.output_offset), ("output_scale", cal.output_scale)]
    parts += [(f"layer {k} {name}", a) for k, (W, b, _) in enumerate(cal.layers)
              for name, a in (("weights", W), ("biases", b))]
    for name, a in parts:
        if not np.all(np.isfinite(a)):
            raise ValueError(f"{what}: {name} is not finite (inf or nan); nothing written")


def write_calibration(path, cal: Calibration, comment: str = "") -> None:
    """Write the file format; ValueError naming the file, and nothing written, if any number of
    the model is not finite (the C++ loader would refuse the file)."""
    check_finite(cal, f"{path}: the {cal.kind} calibration")
    lines = [MAGIC]
    lines += [f"# {c}" for c in comment.splitlines()]
    lines += [f"model {cal.kind}", _line("input_offset", cal.input_offset),
              _line("input_scale", cal.input_scale), _line("output_offset", cal.output_offset),
              _line("output_scale", cal.output_scale), f"layers {len(cal.layers)}"]
    for W, b, act in cal.layers:
        lines.append(f"layer {W.shape[1]} {W.shape[0]} {act}")
        lines += [_line("row", np.append(W[o], b[o])) for o in range(W.shape[0])]
    lines.append("end")
    Path(path).write_text("\n".join(lines) + "\n")


def read_calibration(path) -> Calibration:
    """Read the file format (for files this module wrote; the checking loader is C++'s)."""
    recs = [line.split() for line in Path(path).read_text().splitlines()
            if line.strip() and not line.lstrip().startswith("#")]
    if " ".join(recs[0]) != MAGIC:
        raise ValueError(f"{path}: not a tactile calibration file")
    get = {r[0]: r[1:] for r in recs[1:7]}
    def vec(k):
        return np.array(get[k], float)
    cal = Calibration(get["model"][0], vec("input_offset"), vec("input_scale"),
                      vec("output_offset"), vec("output_scale"))
    i = 7
    for _ in range(int(get["layers"][0])):
        _, n_in, n_out, act = recs[i]
        rows = np.array([r[1:] for r in recs[i + 1:i + 1 + int(n_out)]], float)
        cal.layers.append((rows[:, :-1], rows[:, -1], act))
        i += 1 + int(n_out)
    return cal


# --- command line -------------------------------------------------------------------------
def add_arguments(p: argparse.ArgumentParser) -> None:
    from ._args import integer, number
    p.add_argument("recording", nargs="?", help="CSV recording (v0..v24, fx..mz)")
    p.add_argument("--model", choices=["linear", "quadratic", "mlp", "all"], default="all")
    p.add_argument("--out", default="results/calibration",
                   help="output file (one model) or directory (all): <dir>/<model>.txt")
    p.add_argument("--holdout", type=number(0.0, 0.9, lo_open=True, hi_open=True), default=0.2,
                   help="held-out fraction, in (0, 0.9)")
    p.add_argument("--epochs", type=integer(1), default=800, help="mlp training epochs (>= 1)")
    p.add_argument("--seed", type=integer(0), default=0)
    p.add_argument("--make-recording", metavar="CSV",
                   help="write an emulator recording to CSV (then fit it unless no --model)")
    p.add_argument("--samples", type=integer(MIN_ROWS), default=4000,
                   help=f"samples of --make-recording (>= {MIN_ROWS})")


def run(args: argparse.Namespace) -> int:
    if not (isinstance(args.epochs, int) and args.epochs >= 1):
        raise SystemExit(f"pivotplan calibrate: --epochs must be an integer >= 1, got {args.epochs}")
    if args.make_recording and not (isinstance(args.samples, int) and args.samples >= MIN_ROWS):
        raise SystemExit(f"pivotplan calibrate: --samples must be an integer >= {MIN_ROWS}, "
                         f"got {args.samples}")
    if args.make_recording:
        V, W = make_emulator_recording(args.samples, seed=args.seed + 1)
        Path(args.make_recording).parent.mkdir(parents=True, exist_ok=True)
        save_recording(args.make_recording, V, W)
        print(f"wrote {len(V)} emulator samples to {args.make_recording}")
        if not args.recording:
            args.recording = args.make_recording
    if not args.recording:
        raise SystemExit("pivotplan calibrate: give a RECORDING (or --make-recording CSV)")
    if not 0 < args.holdout < 0.9:
        raise SystemExit("pivotplan calibrate: --holdout must be in (0, 0.9)")
    V, W = load_recording(args.recording)
    tr, te = split(len(V), args.holdout, args.seed)
    models = ["linear", "quadratic", "mlp"] if args.model == "all" else [args.model]
    out = Path(args.out)
    for name in models:
        with np.errstate(all="ignore"):  # overflow ends as inf / nan: refused just below
            cal = fit(V[tr], W[tr], name, epochs=args.epochs, seed=args.seed)
        check_finite(cal, f"the {name} model fitted from {args.recording} (values too large "
                          f"for the fit?)")
        err = errors(cal, V[te], W[te])
        path = out / f"{name}.txt" if args.model == "all" or out.suffix == "" else out
        path.parent.mkdir(parents=True, exist_ok=True)
        write_calibration(path, cal, f"fitted by pivotplan calibrate from {args.recording}, "
                                     f"{len(tr)} samples, {len(te)} held out")
        print(f"{name}: {path} (held-out {len(te)} samples; error in % of the range: rms / p95 / max)")
        for a in AXES:
            e = err[a]
            print(f"  {a}: {e['rms_pct']:6.2f} / {e['p95_pct']:6.2f} / {e['max_pct']:6.2f} %   "
                  f"(rms {e['rms']:.3g}, range {e['range']:.3g})")
    return 0
