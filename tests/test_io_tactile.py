"""The tactile sensor from Python: the calibration fit on emulator recordings (the emulated
pad's pressure model, not an inverse of any calibration) recovers held-out wrenches; the C++
evaluation of a written file equals the numpy evaluation of the same file; the driver opened by
spec reads the emulated sensor over a pty, with faults reported by status."""

import numpy as np
import pytest

from pivotplan import _core, calibrate
from pivotplan.io import open_sensor

FORCE_AXES, TORSION = (0, 1, 2), 3


@pytest.fixture(scope="module")
def recording():
    V, W = calibrate.make_emulator_recording(3000, seed=3)
    tr, te = calibrate.split(len(V), 0.25, seed=1)
    return V, W, tr, te


@pytest.fixture(scope="module")
def fitted(recording):
    V, W, tr, _ = recording
    return {m: calibrate.fit(V[tr], W[tr], m, epochs=800) for m in ("linear", "quadratic", "mlp")}


@pytest.mark.parametrize("model", ["quadratic", "mlp"])
def test_fit_recovers_held_out_wrenches(recording, fitted, model):
    V, W, _, te = recording
    err = calibrate.errors(fitted[model], V[te], W[te])
    # Every held-out sample: forces within 5 % of their range, torsion within 10 %.
    for i in FORCE_AXES:
        a = calibrate.AXES[i]
        assert err[a]["max_pct"] < 5.0, (model, a, err[a])
    assert err["mx"]["max_pct"] < 10.0, (model, err["mx"])
    # Independent check of errors(): the worst fx error from the residuals directly.
    worst = np.abs(fitted[model].evaluate(V[te])[:, 0] - W[te, 0]).max()
    assert worst == pytest.approx(err["fx"]["max"])


def test_linear_model_misses_the_pads_nonlinearity(recording, fitted):
    # rho = delta fn^gamma and the saturating taxels are not linear: the linear fit is worse
    # than the quadratic one on every force axis (it is still offered, as the baseline).
    V, W, _, te = recording
    lin, quad = (calibrate.errors(fitted[m], V[te], W[te]) for m in ("linear", "quadratic"))
    for i in FORCE_AXES:
        a = calibrate.AXES[i]
        assert lin[a]["rms"] > 2 * quad[a]["rms"], (a, lin[a], quad[a])


@pytest.mark.parametrize("model", ["linear", "quadratic", "mlp"])
def test_cpp_evaluation_equals_numpy_of_the_same_file(tmp_path, recording, fitted, model):
    V = recording[0][:200]
    path = tmp_path / f"{model}.txt"
    calibrate.write_calibration(path, fitted[model], "test\nfile")
    cpp = _core.TactileCalibration.from_file(str(path))
    assert cpp.kind.name.lower() == model
    py = calibrate.read_calibration(path).evaluate(V)
    out = cpp.evaluate_rows(V)
    np.testing.assert_allclose(out, py, rtol=0, atol=1e-9 * np.abs(py).max())
    # And the file round trip keeps the fitted model exactly.
    np.testing.assert_allclose(py, fitted[model].evaluate(V), rtol=1e-14, atol=1e-14)


def test_loader_error_names_file_and_line(tmp_path, fitted):
    path = tmp_path / "cal.txt"
    calibrate.write_calibration(path, fitted["linear"])
    lines = path.read_text().splitlines()
    lines[3] = "input_scale 1 2 3"  # line 4
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(ValueError, match=r"cal.txt:4: 'input_scale' needs 25 values, got 3"):
        _core.TactileCalibration.from_file(str(path))


def test_recording_file_round_trip_and_errors(tmp_path):
    V, W = calibrate.make_emulator_recording(20, seed=5)
    p = tmp_path / "rec.csv"
    calibrate.save_recording(p, V, W)
    V2, W2 = calibrate.load_recording(p)
    np.testing.assert_allclose(V2, V, rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(W2, W, rtol=1e-8, atol=1e-12)
    p.write_text("a,b\n1,2\n")
    with pytest.raises(ValueError, match="rec.csv: header must be v0"):
        calibrate.load_recording(p)


def _read_valid(sensor, tries=20):
    for _ in range(tries):
        s = sensor.read()
        assert s.ok, s.status
        if s.state == _core.TactileState.Valid:
            return s
    raise AssertionError("no valid reading")


@pytest.mark.parametrize("mode", ["raw", "framed"])
def test_driver_reads_the_emulated_second_finger_by_spec(tmp_path, recording, fitted, mode):
    cal_path = tmp_path / "quad.txt"
    calibrate.write_calibration(cal_path, fitted["quadratic"])
    emu = _core.EmulatedTactileSensor(1, _core.TactilePadParams(),
                                      getattr(_core.TactileMode, mode.capitalize()))
    try:
        with open_sensor(f"serial://{emu.path}?baud=1000000", cal_path, mode=mode, finger=1,
                         reply_timeout_ms=300.0) as sensor:
            assert sensor.take_bias() == 110
            # The second finger in T: pushed along +x_T, friction and torsion as GraspSim gives,
            # inside the recording's limit surface (|ft| / (mu fn) + |tau| / tau_max = 0.68 of
            # the 0.9 sample_wrenches draws from); fy, fz and mx far enough from each other and
            # from zero that a swapped axis or a flipped sign exceeds the bounds below.
            w_T = np.array([8.0, 2.0, -0.7, 0.012, 0.0, 0.0])
            emu.set_wrench(w_T)
            s = _read_valid(sensor)
            # Within the bounds test_fit_recovers_held_out_wrenches holds the fit to: 5 % of the
            # range on the forces, 10 % on the torsional moment, the ranges (fx..mx) those of
            # the held-out wrenches as calibrate.errors takes them (frame T flips signs only).
            _, W, _, te = recording
            ranges = np.ptp(W[te, :4], axis=0)
            err = np.abs(s.wrench_T[:4] - w_T[:4]) / ranges
            assert np.all(err[:3] < 0.05) and err[3] < 0.10, (s.wrench_T, w_T, err)
            # In its own frame the same wrench is compression with z and the torsion flipped.
            assert s.wrench_S[0] == pytest.approx(-s.wrench_T[0])
            assert s.wrench_S[2] == pytest.approx(-s.wrench_T[2])
            emu.inject_fault(_core.TactileFault.Silence)
            assert sensor.read().status == _core.IoStatus.Timeout
            assert sensor.stats.silent == 1
            _read_valid(sensor)
            emu.inject_fault(_core.TactileFault.Close)
            assert sensor.read().status == _core.IoStatus.Closed
    finally:
        emu.stop()


def test_open_sensor_rejects_what_it_cannot_open(tmp_path, fitted):
    cal = tmp_path / "l.txt"
    calibrate.write_calibration(cal, fitted["linear"])
    with pytest.raises(ValueError, match="serial device"):
        open_sensor("tcp://localhost:1000", cal)
    with pytest.raises(ValueError, match="/nonexistent/tty: cannot open"):
        open_sensor("serial:///nonexistent/tty", cal)
    with pytest.raises(ValueError, match="mode must be"):
        open_sensor("serial:///dev/null", cal, mode="fast")


def test_cli_calibrate_on_an_emulator_recording(tmp_path, capsys):
    from pivotplan.cli import main
    rec, out = tmp_path / "rec.csv", tmp_path / "lin.txt"
    assert main(["calibrate", "--make-recording", str(rec), "--samples", "400",
                 "--model", "quadratic", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "wrote 400 emulator samples" in text and "fx:" in text and "mx:" in text
    cal = _core.TactileCalibration.from_file(str(out))
    assert cal.kind == _core.CalibrationKind.Quadratic
    V, W = calibrate.load_recording(rec)
    # The quadratic fit on its own recording: within 5 % of the fx range on the data.
    assert np.abs(cal.evaluate_rows(V)[:, 0] - W[:, 0]).max() < 0.05 * np.ptp(W[:, 0])
