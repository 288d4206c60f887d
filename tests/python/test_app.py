"""tribodyn-run (the C++ executable) against the Python front end, variable by variable, for the
planetary HEV, [ehl] contact and hypoid studies; its exit codes, one-line error messages and atomic
results files."""
import subprocess
from pathlib import Path

import numpy as np
import pytest

import tribodyn

ROOT = Path(__file__).resolve().parents[2]
BALL = ROOT / "cases" / "ehl_ball_on_disc.toml"
SRR = ROOT / "cases" / "ehl_srr_sweep.toml"
HYPOID = ROOT / "cases" / "hypoid_complete.toml"
PLANETARY_SHORT = ROOT / "tests" / "data" / "planetary_short.toml"

# Differ by design between two runs: wall times and who wrote the file.
_TIMINGS = {"solve_seconds"}
_RUN_ATTRS = {"source", "wall_time_s"}


def run_app(app, case, out, *extra):
    return subprocess.run([app, str(case), "-o", str(out), "--quiet", *extra], capture_output=True, text=True)


def assert_same_results(cpp, py):
    assert set(cpp.variables) == set(py.variables)
    assert set(cpp.coords) == set(py.coords)   # e.g. a sweep's per-sample time is a coordinate in both
    for name in py.variables:
        if name in _TIMINGS:
            continue
        a, b = cpp[name], py[name]
        assert a.dims == b.dims, name
        assert a.attrs.get("units") == b.attrs.get("units"), name
        if b.dtype.kind in "OUS":
            assert list(a.values) == list(b.values), name
        else:
            # Same C++ code on the same input: equal to round-off (the EHL points may run on other threads).
            np.testing.assert_allclose(a.values.astype(float), b.values.astype(float), rtol=1e-12, atol=0,
                                       equal_nan=True, err_msg=name)
    for k, v in py.attrs.items():
        if k not in _RUN_ATTRS:
            assert cpp.attrs[k] == v, k


def test_planetary_both_front_ends_agree(app, tmp_path):
    # Python through the process pool: the points come back from the workers as pickled C++ point
    # layouts and are stacked in the parent, the path `tribodyn run` takes.
    out = tmp_path / "app.nc"
    r = run_app(app, PLANETARY_SHORT, out, "--threads", "2")
    assert r.returncode == 0, r.stderr
    py = tribodyn.run(PLANETARY_SHORT, executor=tribodyn.ProcessExecutor(2), progress=False)
    assert py.sizes["mode"] == 2 and py.sizes["vehicle_speed"] == 3
    assert_same_results(tribodyn.load(out), py)
    # the per-sample time is an auxiliary coordinate: a record plots against it directly
    record = tribodyn.load(out).dte.isel(mode=0, vehicle_speed=0, mesh=0)
    assert record.coords["time"].dims == ("sample",) and np.all(np.diff(record.time.values) > 0)


def test_ehl_ball_on_disc_both_front_ends_agree(app, tmp_path):
    out = tmp_path / "app.nc"
    r = run_app(app, BALL, out)
    assert r.returncode == 0, r.stderr
    assert_same_results(tribodyn.load(out), tribodyn.run(BALL, progress=False))


def test_one_ehl_solve_shows_progress_through_its_cycles(app, tmp_path):
    # Not on a terminal: a line each 5 %; a one-point case moves through fractions of its point (the solver's
    # cycle hook) with an ETA before the 100 % line.
    case = tmp_path / "ball3.toml"
    case.write_text(BALL.read_text().replace("levels = 4", "levels = 3"))
    r = subprocess.run([app, str(case), "-o", str(tmp_path / "b.nc")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = [l for l in r.stderr.splitlines() if l.startswith("EHL points:")]
    assert any("(0." in l and "/1 pt)" in l and "ETA" in l for l in lines), r.stderr
    assert lines[-1].startswith("EHL points: 100 % (1/1 pt)"), r.stderr


def test_ehl_thermal_sweep_both_front_ends_agree(app, tmp_path):
    # Two points of the thermal traction curve on the coarse 65 x 57 grid: temperatures and traction too.
    case = tmp_path / "srr2.toml"
    case.write_text(SRR.read_text().replace("count = 5", "count = 2").replace("levels = 3", "levels = 2"))
    out = tmp_path / "app.nc"
    r = run_app(app, case, out, "--threads", "2")
    assert r.returncode == 0, r.stderr
    cpp, py = tribodyn.load(out), tribodyn.run(case, progress=False, workers=1)
    assert "temperature_surface_2" in py and py.sizes["point"] == 2
    assert_same_results(cpp, py)


def test_hypoid_both_front_ends_agree(app, tmp_path):
    # The shipped complete-model case shortened to 30 ms (3 sample periods of the engine-order ramp start).
    text = HYPOID.read_text()
    data = (HYPOID.parent / "data" / "hypoid_mesh_light_truck.toml").resolve()
    lines = []
    for line in text.splitlines():
        key = line.split("=")[0].strip()
        if key == "duration":
            line = "duration = 0.03"
        elif key == "data":
            line = f'data = "{data}"'
        lines.append(line)
    case = tmp_path / "hypoid_short.toml"
    case.write_text("\n".join(lines) + "\n")
    out = tmp_path / "app.nc"
    r = run_app(app, case, out)
    assert r.returncode == 0, r.stderr
    py = tribodyn.run(case, progress=False)
    assert py.sizes["time"] >= 300
    assert_same_results(tribodyn.load(out), py)


def test_input_error_exits_2_with_file_line_key(app, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(BALL.read_text().replace("load = 800.0", "load = -1.0"))
    out = tmp_path / "r.nc"
    r = run_app(app, bad, out)
    assert r.returncode == 2
    line = next(i for i, l in enumerate(bad.read_text().splitlines(), 1) if l.startswith("load ="))
    assert r.stderr.count("\n") == 1, r.stderr
    assert f"{bad}:{line}: key 'contact.load': value -1 is out of range" in r.stderr
    assert not out.exists()
    # an unknown study names the key too; bad arguments exit 2 with a message
    bad.write_text(BALL.read_text().replace('study = "ehl_contact"', 'study = "worm_gear"'))
    r = run_app(app, bad, out)
    assert r.returncode == 2 and f"{bad}:2: key 'study'" in r.stderr
    r = subprocess.run([app, str(BALL), "-o", str(out), "--threads", "two"], capture_output=True, text=True)
    assert r.returncode == 2 and "--threads 'two'" in r.stderr


def test_solver_error_exits_3_names_the_point_and_keeps_the_old_file(app, tmp_path):
    # One FMG cycle per grid cannot reach the discretisation error: SolverError with the reason.
    bad = tmp_path / "fails.toml"
    bad.write_text(BALL.read_text().replace("[grid]", "[solver]\nmax_cycles_per_level = 1\n\n[grid]"))
    out = tmp_path / "r.nc"
    out.write_bytes(b"previous results")
    r = run_app(app, bad, out)
    assert r.returncode == 3, r.stderr
    assert r.stderr.count("\n") == 1, r.stderr
    assert f"{bad}: point 0 (load 800 N" in r.stderr and "residual history" in r.stderr
    assert out.read_bytes() == b"previous results"  # the failed run did not touch the old file
    assert not list(tmp_path.glob("*.partial"))


# Atomic writing (a write that fails leaves the old file and no partial file) and a folder as -o: in
# test_output_guards.py, for both front ends.


def test_validate_reports_every_study(app):
    for case, what in ((BALL, "ehl_contact: 1 point"), (SRR, "ehl_contact: 5 point"), (HYPOID, "hypoid")):
        r = subprocess.run([app, "--validate", str(case)], capture_output=True, text=True)
        assert r.returncode == 0 and what in r.stdout, r.stdout + r.stderr
