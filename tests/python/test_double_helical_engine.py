"""The double-helical study's C++ building blocks (studies/double_helical_path.hpp, double_helical_point.hpp)
and tribodyn-run against the Python path with the analytical contact model (issue 10).

Data: tests/data/double_helical_short.toml (reduced records) with the analytical contact model."""
import subprocess
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import tribodyn
from tribodyn import _core
from tribodyn.case_edit import edit_text
from tribodyn.double_helical import contacts, coupling, model as dh_model, run as dh_run
from tribodyn.executor import SerialExecutor

SHORT = Path(__file__).resolve().parents[1] / "data" / "double_helical_short.toml"


def analytical_text(**extra):
    edits = {"tribology.contact_model": "analytical", **extra}
    return edit_text(SHORT.read_text(), edits, str(SHORT))


@pytest.fixture(scope="module")
def data():
    return dh_model.parse_data(analytical_text(), str(SHORT))


def test_path_loads_share_the_force_over_the_lines_in_contact(data):
    # One sample at cycle fraction s: the lines in contact carry F with a uniform load per unit line length,
    # q = F / sum(l) (so sum(q l) = F); a position sees q and, as pair load W, the mean (and the largest) q l
    # of the lines covering it (with eps_beta = 2.7 several lines cross each position at other face widths);
    # a position no line covers carries nothing.
    m = dh_model.build(data)
    mesh = m.sun_meshes[0][0]
    F, s = 5.0e4, 0.37
    segs = mesh.path.segments(s)
    assert len(segs) >= 2
    q = F / sum(l for _, _, l in segs)
    assert sum(q * l for _, _, l in segs) == pytest.approx(F, rel=1e-14)
    g = m.sun_planet_geometry.path_length
    x = np.concatenate([[-1e-3], np.linspace(0, g, 41), [g + 1e-3]])  # off the path at both ends
    loads = _core.double_helical_path_loads(mesh.path, [F], [7.0 + s], x)  # whole cycles do not matter
    for i, xi in enumerate(x):
        pairs = [q * l for b, e, l in segs if b <= xi <= e]
        assert loads["q_mean"][i] == pytest.approx(q if pairs else 0.0, rel=1e-12)
        assert loads["w_mean"][i] == pytest.approx(np.mean(pairs) if pairs else 0.0, rel=1e-12)
        assert loads["w_max"][i] == pytest.approx(max(pairs) if pairs else 0.0, rel=1e-12)
    assert loads["q_mean"][0] == 0 and loads["q_mean"][-1] == 0 and np.all(loads["q_mean"][1:-1] > 0)
    # two samples: the means over the samples that load a position
    two = _core.double_helical_path_loads(mesh.path, [F, 2 * F], [s, s], x)
    np.testing.assert_allclose(two["q_mean"], 1.5 * loads["q_mean"], rtol=1e-12)
    np.testing.assert_allclose(two["q_max"], 2.0 * loads["q_max"], rtol=1e-12)
    # a separated sample (no force) adds nothing; a sample on the back flank neither
    none = _core.double_helical_path_loads(mesh.path, [0.0, -10.0], [s, s], x)
    assert np.all(none["q_mean"] == 0) and np.all(none["w_max"] == 0)
    with pytest.raises(tribodyn.InputError, match="force samples but"):
        _core.double_helical_path_loads(mesh.path, [F, F], [s], x)


def test_path_conditions_are_the_involute_kinematics(data):
    # Pure rolling at the pitch point; Rx = the transverse reduced radius / cos(beta_b); Ry = ratio Rx.
    m = dh_model.build(data)
    g = m.sun_planet_geometry
    x = np.array([0.1 * g.path_length, g.pitch_point, 0.9 * g.path_length])
    c = _core.double_helical_path_conditions(m, "sun_planet", x, np.full(3, 1e4), 20.0)
    assert abs(c["sliding_speed_m_s"][1]) < 1e-9 * c["entrainment_speed_m_s"][1]
    np.testing.assert_allclose(c["radius_x_m"], [g.reduced_radius(float(v)) / np.cos(m.base_helix_angle) for v in x],
                               rtol=1e-14)
    np.testing.assert_allclose(c["radius_y_m"], 20.0 * c["radius_x_m"], rtol=1e-15)
    # Entrainment along the Rx axis (the profile tangent t), from the vectors: in the plane of action (d, e_z) the
    # flank normal is n = cos(b) d + sin(b) e_z, the contact line l = -sin(b) d + cos(b) e_z. A flank point at
    # r_b e_r + rho d moves at w (r_b d + rho t); the contact point at a fixed face position at w r_b d. Relative
    # to it the surface moves at w rho t: no component along l (the Ry axis), so the angle to Rx is 0, not b.
    b = m.base_helix_angle
    d, t, ez = np.eye(3)[0], np.eye(3)[1], np.eye(3)[2]
    n, line = np.cos(b) * d + np.sin(b) * ez, -np.sin(b) * d + np.cos(b) * ez
    w, rb, rho = 2.0, 0.1, 0.03
    relative = w * (rb * d + rho * t) - w * rb * d
    assert abs(relative @ n) < 1e-15
    np.testing.assert_allclose(c["entrainment_angle_rad"], np.arctan2(relative @ line, relative @ t), atol=1e-15)
    with pytest.raises(tribodyn.InputError, match="mesh type 'sun': expected 'sun_planet' or 'ring_planet'"):
        _core.double_helical_path_conditions(m, "sun", x, np.full(3, 1e4), 20.0)


def test_amplitudes_do_not_depend_on_the_output_resolution(data):
    # The extremes come from the integrator's dense output (rate roots, step vertices), not from the samples:
    # doubling the samples per mesh cycle changes them by less than the tolerance the results state.
    m = dh_model.build(data)
    n = data.simulation["samples_per_cycle"]
    coarse = coupling.amplitudes(dh_model.run_record(m, data, n), m)
    fine = coupling.amplitudes(dh_model.run_record(m, data, 2 * n), m)
    tol = dh_run.AMPLITUDE_TOLERANCE
    assert tol == 5e-3
    for k, v in coarse.items():
        assert fine[k] == pytest.approx(v, rel=tol), k
    # and they bound the sampled record (the samples lie on the same trajectory)
    sampled = dh_model.run_dynamics(m, data)
    names = [x.name for planet in m.sun_meshes for x in planet]
    dte = sampled.mesh_dte.sel(mesh=names)
    rec = dh_model.run_record(m, data, n).sel(mesh=names)
    assert np.all(rec.mesh_dte_max.values >= dte.max("time").values - 1e-12)
    assert np.all(rec.mesh_dte_min.values <= dte.min("time").values + 1e-12)


# Differ by design between two runs: wall times and who wrote the file.
_TIMINGS = {"iteration_seconds"}
_RUN_ATTRS = {"source"}
# The two front ends run the same C++ blocks in two coordinators (C++ loop, Python loop): the means over the
# half-meshes may be summed in another order, a round-off difference (measured: 2.2e-16 at most).
RTOL = 1e-12


def both_front_ends(app, tmp_path, text):
    """tribodyn-run (2 threads) and the Python path (serial) on one data text: (data, C++ Dataset, Python
    Dataset with the study attributes)."""
    case = tmp_path / "dh_analytical.toml"
    case.write_text(text)
    out = tmp_path / "app.nc"
    r = subprocess.run([app, str(case), "-o", str(out), "--quiet", "--threads", "2"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    data = dh_model.parse_data(text, str(case))
    _, parts = dh_run.point_and_sweeps(data, SerialExecutor(), lambda n: None)
    py = xr.merge(parts, compat="override", combine_attrs="drop_conflicts")
    py.attrs.update(dh_run.study_attributes(data))
    with xr.open_dataset(out) as cpp:
        return data, cpp.load(), py


def test_tribodyn_run_gives_the_python_paths_numbers(app, tmp_path):
    text = analytical_text(**{"simulation.settle_cycles": 5, "simulation.record_cycles": 6})  # < 30 s in all
    _, cpp, py = both_front_ends(app, tmp_path, text)
    assert set(cpp.variables) == set(py.variables)
    for name in py.variables:
        a, b = cpp[name], py[name]
        assert a.dims == b.dims, name
        assert a.attrs.get("units") == b.attrs.get("units"), name
        if name not in _TIMINGS:
            np.testing.assert_allclose(a.values.astype(float), b.values.astype(float), rtol=RTOL, atol=0,
                                       equal_nan=True, err_msg=name)
    for k, v in py.attrs.items():
        if isinstance(v, float):
            assert cpp.attrs[k] == pytest.approx(v, rel=RTOL), k
        elif k not in _RUN_ATTRS:
            assert cpp.attrs[k] == v, k


def test_tribodyn_run_refuses_the_numerical_model(app, tmp_path):
    r = subprocess.run([app, str(SHORT), "-o", str(tmp_path / "x.nc"), "--quiet"], capture_output=True, text=True)
    assert r.returncode == 2
    assert "key 'tribology.contact_model': tribodyn-run runs the analytical contact model, got 'numerical'" in r.stderr
    assert not (tmp_path / "x.nc").exists()


def test_tribodyn_run_reports_non_convergence_as_a_solver_error(app, tmp_path):
    # One iteration has no previous load to compare with: the C++ coordinator raises SolverError naming the
    # point, the iteration and the residual (exit 3, one line), like the Python one.
    case = tmp_path / "one_iteration.toml"
    case.write_text(analytical_text(**{"tribology.max_iterations": 1, "simulation.settle_cycles": 2,
                                       "simulation.record_cycles": 2}))
    r = subprocess.run([app, str(case), "-o", str(tmp_path / "x.nc"), "--quiet"], capture_output=True, text=True)
    assert r.returncode == 3, r.stderr
    line = r.stderr.strip()
    assert "\n" not in line
    assert line.startswith("tribodyn-run: solver error: nominal point: ")
    assert "coupled iteration did not converge at input speed 157.1 rad/s: iteration 1, relative load change inf" in line
    assert not (tmp_path / "x.nc").exists()


def test_a_sweep_point_at_the_nominal_point_is_the_nominal_point(app, tmp_path):
    # Both front ends couple a sweep point at the nominal speed and torque once, as the nominal point (issue 10
    # speed-up; here speed point 1 of [52.36, 157.08] rad/s; the shipped sweep's 157.07999999999998 is 1 ulp
    # off the nominal 157.08 and also counts: relative 1e-12). Checked against that point coupled on its own,
    # as before (1e-9, far inside the results' amplitude_tolerance 5e-3; measured 0), and the two front ends
    # agree as above.
    text = analytical_text(**{"simulation.settle_cycles": 5, "simulation.record_cycles": 6, "sweep.speed_max": 157.08})
    data, cpp, py = both_front_ends(app, tmp_path, text)
    speed = float(data.sweep_speeds[1])
    assert speed == pytest.approx(data.nominal.input_speed, rel=1e-12)
    alone = dh_model.build(data, speed, data.nominal.input_torque)
    point = coupling.couple(data, alone, contacts.contact_model(data, "analytical"))
    expected = coupling.amplitudes(point.ds, alone)
    for key, value in expected.items():
        for ds in (cpp, py):
            assert float(ds[f"speed_sweep_{key}"][1]) == pytest.approx(value, rel=1e-9), key
            assert float(ds[f"speed_sweep_{key}"][1]) == ds.attrs[f"nominal_{key}"], key
    for name in py.variables:
        if name.startswith(("speed_sweep_", "torque_sweep_")):
            np.testing.assert_allclose(cpp[name].values.astype(float), py[name].values.astype(float), rtol=RTOL,
                                       atol=0, err_msg=name)
