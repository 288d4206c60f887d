"""Hypoid study from Python: short run (tests/data/hypoid_short.toml, 50 ms), Dataset shape and units,
errors as tribodyn.InputError with file:line:key, figures written. Whole file well under 60 s."""
from pathlib import Path

import numpy as np
import pytest

import tribodyn
from tribodyn import _core
from tribodyn.hypoid import LATERAL, order_lines, plot_hypoid, run_hypoid

ROOT = Path(__file__).resolve().parents[2]
SHORT = ROOT / "tests" / "data" / "hypoid_short.toml"


@pytest.fixture(scope="module")
def ds():
    return run_hypoid(SHORT.read_text(), str(SHORT))


def test_dataset_dims_units_and_physics(ds):
    n = int(round(0.05 * 5000)) + 1
    assert ds.sizes["time"] == n and list(ds["dof"].values) == LATERAL and ds.sizes["pair"] == 3
    assert ds["dte"].attrs["units"] == "m" and ds["bearing_force"].attrs["units"] == "N"
    # the vehicle accelerates under 98+ N m, teeth stay in contact (paper), efficiency plausible
    v = ds["vehicle_speed"].values
    assert v[-1] > v[0] > 8.0
    assert ds.attrs["teeth_separated"] == 0 and np.all(ds["dte"].values > 0)
    eff = ds["efficiency"].values[n // 2:]
    assert np.all((eff > 0.9) & (eff < 1.0))
    # mesh order lines: mesh frequency = 11 x pinion rotation frequency
    lines = order_lines(ds)
    assert np.allclose(lines["M1"], 11 * ds["pinion_speed"].values / (2 * np.pi))


def test_results_keep_the_mesh_data_they_used(ds):
    # The tooth-contact data file is part of the result: its text as read, and the file it came from.
    data = Path(ds.attrs["case_data_source"])
    assert data.is_file() and ds.attrs["case_data"] == data.read_text()
    assert "[" in ds.attrs["case_data"]  # the TOML tables, not an empty string


def test_bad_case_raises_input_error_with_location():
    text = SHORT.read_text().replace("tyre_radius = 0.314", "tyre_radius = -1.0")
    with pytest.raises(tribodyn.InputError, match=r"x\.toml:\d+.*vehicle\.tyre_radius"):
        run_hypoid(text, str(SHORT.parent / "x.toml"))


def test_modes_start_with_rigid_rotation():
    case = _core.parse_hypoid_case(text=SHORT.read_text(), source_name=str(SHORT))
    f = np.asarray(_core.hypoid_modes(case))
    assert f.size == 8 and abs(f[0]) < 1e-2 and np.all(f[1:] > 100.0)


def test_plots_written(ds, tmp_path):
    paths = plot_hypoid(ds, tmp_path)
    assert len(paths) == 7 and all(p.exists() and p.stat().st_size > 1000 for p in paths)


def test_ode_binding_matches_the_study_start(ds):
    # The baseline RHS starts from the study's static state: same DTE at t = 0 (1e-12 m).
    case = _core.parse_hypoid_case(text=SHORT.read_text(), source_name=str(SHORT))
    ode = _core.HypoidOde(case)
    y0 = ode.initial_state()
    assert ode.size == 16 and ode.rhs(0.0, y0).shape == (16,)
    assert abs(ode.dte(0.0, y0) - float(ds["dte"].values[0])) < 1e-12
