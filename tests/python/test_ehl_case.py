"""[ehl] contact case files: schema validation (file:line:key errors), the ball-on-disc worked example
against Hamrock & Dowson (1977), the sweep layout and the figures.

Reference: shared/reference/formulas.md worked example (R = 19.05 mm ball on flat, steel, w = 800 N,
u_m = 4 m/s, eta0 = 0.096 Pa s, G = 5586.5, k = 1 -> hc = 1426 nm, hmin = 810 nm). The solver agrees with
Hamrock-Dowson within 4-10 % on its validation grid (docs/ehl.md, circular hc/hc_HD 1.045-1.103): the
test allows 10 %.
"""
import re
from pathlib import Path

import numpy as np
import pytest

import tribodyn
from tribodyn import _core

ROOT = Path(__file__).resolve().parents[2]
BALL = ROOT / "cases" / "ehl_ball_on_disc.toml"
SRR = ROOT / "cases" / "ehl_srr_sweep.toml"


@pytest.fixture(scope="module")
def ball_ds():
    return tribodyn.run(BALL, progress=False)


def test_ball_on_disc_central_film_matches_hamrock_dowson(ball_ds):
    ds = ball_ds
    assert float(ds["hamrock_dowson_central_film"][0]) * 1e9 == pytest.approx(1426.0, abs=1.0)
    assert float(ds["hamrock_dowson_minimum_film"][0]) * 1e9 == pytest.approx(810.0, abs=1.0)
    assert float(ds["central_film"][0]) * 1e9 == pytest.approx(1426.0, rel=0.10)
    # the load balance holds (pressure integral = applied load) and the film is thinnest off-centre
    assert float(ds["load_integral"][0]) == pytest.approx(800.0, rel=2e-3)
    assert float(ds["minimum_film"][0]) < float(ds["central_film"][0])


def test_ball_on_disc_layout_and_units(ball_ds):
    ds = ball_ds
    assert ds.attrs["study"] == "ehl_contact" and ds.attrs["sweep_variable"] == "none"
    assert ds["pressure"].dims == ("point", "y", "x") and ds.sizes["point"] == 1
    assert ds.sizes["x"] == 257 and ds.sizes["y"] == 225
    assert ds["pressure"].attrs["units"] == "Pa" and ds["film"].attrs["units"] == "m"
    assert ds["x"].values[0] == pytest.approx(-4.5) and ds["x"].values[-1] == pytest.approx(1.5)
    # E' of two 200 GPa, nu = 0.3 solids (factor-2 convention of tribology.materials)
    assert ds.attrs["reduced_modulus"] == pytest.approx(200e9 / (1 - 0.09), rel=1e-12)
    for v in ("central_film", "minimum_film", "max_pressure", "friction_force", "friction_coefficient",
              "heat_generated", "hertz_pressure", "normal_load", "mean_speed", "slide_roll_ratio"):
        assert ds[v].dims == ("point",) and "units" in ds[v].attrs, v
    assert "temperature_mid" not in ds  # isothermal: no temperature fields
    assert float(ds["slide_roll_ratio"][0]) == 0.0 and float(ds["speed_1"][0]) == pytest.approx(4.0)


def test_sweep_points_from_the_case():
    c = tribodyn.load_case(SRR).compiled()
    assert c.sweep_variable == "slide_roll_ratio"
    srr = [p["slide_roll_ratio"] for p in c.points]
    np.testing.assert_allclose(srr, np.geomspace(0.01, 1.5, 5), rtol=1e-12)
    for p in c.points:  # mean speed kept, u1 = u_m (1 + SRR/2)
        assert p["mean_speed_m_s"] == pytest.approx(1.0, rel=1e-14)
        assert p["speed_1_m_s"] == pytest.approx(1.0 * (1 + p["slide_roll_ratio"] / 2), rel=1e-14)
    log = BALL.read_text().replace("load = 800.0\n", "") + (
        '\n[sweep]\nvariable = "load"\nmin = 100.0\nmax = 10000.0\ncount = 3\nspacing = "log"\n')
    loads = [p["load_N"] for p in _core.parse_ehl_contact_case(log, "log.toml").points]
    np.testing.assert_allclose(loads, [100.0, 1000.0, 10000.0], rtol=1e-12)


def test_load_sweep_shares_the_grid_in_hertz_half_widths(tmp_path):
    # Loads 200 and 600 N on the coarse grid: one x/a grid for both points, a ~ w^(1/3) and p_h ~ w^(1/3)
    # (Hertz, exact), and the pressure integral equals each load.
    text = BALL.read_text().replace("load = 800.0\n", "").replace("levels = 4", "levels = 2")
    case = tmp_path / "loads.toml"
    case.write_text(text + '\n[sweep]\nvariable = "load"\nmin = 200.0\nmax = 600.0\ncount = 2\n')
    ds = tribodyn.run(case, progress=False)
    w = ds["normal_load"].values
    np.testing.assert_allclose(w, [200.0, 600.0])
    a, ph = ds["hertz_half_width_x"].values, ds["hertz_pressure"].values
    assert a[1] / a[0] == pytest.approx(3.0 ** (1 / 3), rel=1e-9)
    assert ph[1] / ph[0] == pytest.approx(3.0 ** (1 / 3), rel=1e-9)
    np.testing.assert_allclose(ds["load_integral"].values, w, rtol=5e-3)
    p1 = tribodyn.ehl_contact.point_dataset(ds, 1)
    assert p1["x"].values[0] == pytest.approx(-4.5 * a[1], rel=1e-12) and p1["pressure"].dims == ("y", "x")


def test_any_coarse_grid_size_solves_and_matches_hamrock_dowson():
    """FFTW takes any length: coarse_intervals_x need not be a power of two. 48 x 2^2 + 1 = 193 nodes in x
    (3 x 2^6 + 1); the solve returns only converged (residual at the truncation error, else SolverError),
    and its film is within the 10 % of the worked example's test above."""
    case = tribodyn.load_case(BALL).replace({"grid.coarse_intervals_x": 48, "grid.levels": 3})
    ds = tribodyn.run(case, progress=False)
    assert ds.sizes["x"] == 193
    assert float(ds["central_film"][0]) * 1e9 == pytest.approx(1426.0, rel=0.10)
    assert float(ds["load_integral"][0]) == pytest.approx(800.0, rel=2e-3)


def _line_of(text, needle):
    return next(i for i, l in enumerate(text.splitlines(), 1) if l.startswith(needle))


@pytest.mark.parametrize("old,new,key,expect", [
    ("load = 800.0", "load = -800.0", "contact.load", "out of range"),
    ("poisson_ratio = 0.3", "poisson_ratio = 0.5", "solid_1.poisson_ratio", "out of range"),
    ('viscosity_model = "barus"', 'viscosity_model = "water"', "lubricant.viscosity_model", "not allowed"),
    ("levels = 4", "levels = 9", "grid.levels", "out of range"),
    ("coarse_intervals_x = 32", "coarse_intervals_x = 3", "grid.coarse_intervals_x", "out of range"),
    ("mixed = false", "mixed = false\npoints_across_film = 6", "model.points_across_film", "even"),
    ("slide_roll_ratio = 0.0", "slide_roll_ratio = 0.0\nspeed_1 = 3.0", "contact.mean_speed", "not both"),
])
def test_bad_values_name_file_line_and_key(tmp_path, old, new, key, expect):
    text = BALL.read_text()
    assert old in text
    bad = tmp_path / "bad.toml"
    bad.write_text(text.replace(old, new, 1))
    with pytest.raises(tribodyn.InputError) as e:
        tribodyn.load_case(bad)
    msg = str(e.value)
    m = re.match(rf"{re.escape(str(bad))}:(\d+): key '{re.escape(key)}': ", msg)
    assert m, msg
    assert expect in msg
    assert int(m.group(1)) == _line_of(bad.read_text(), key.split(".")[-1] + " =") or key == "contact.mean_speed"


def test_missing_and_unknown_keys(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(BALL.read_text().replace("radius_y = 19.05e-3", "radius_z = 19.05e-3"))
    with pytest.raises(tribodyn.InputError, match=r"bad\.toml:\d+: key 'contact.radius_y': missing"):
        tribodyn.load_case(bad)
    bad.write_text(BALL.read_text().replace("[grid]", "[grid]\nlevelz = 3"))
    with pytest.raises(tribodyn.InputError, match=r"bad\.toml:\d+: unknown key 'grid.levelz'"):
        tribodyn.load_case(bad)
    bad.write_text(BALL.read_text() + '\n[sweep]\nvariable = "load"\nmin = 1.0\nmax = 2.0\ncount = 2\n')
    with pytest.raises(tribodyn.InputError, match=r"key 'contact.load': is swept"):
        tribodyn.load_case(bad)
    bad.write_text(BALL.read_text() + '\n[sweep]\nmin = 1.0\n')
    with pytest.raises(tribodyn.InputError, match=r"key 'sweep.min': has no effect without sweep.variable"):
        tribodyn.load_case(bad)


def test_short_thermal_sweep_has_temperatures_and_traction_grows_with_sliding(tmp_path):
    # Two points of the traction curve on the 65 x 57 grid: thermal fields are present, the friction
    # coefficient of pure rolling is far below that at SRR = 1 (sliding shear dominates; Couette
    # traction ~ eta u_s / h grows with the sliding speed), and heat is generated only with sliding.
    text = (SRR.read_text().replace("count = 5", "count = 2").replace("levels = 3", "levels = 2")
            .replace("min = 0.01", "min = 0.0").replace('spacing = "log"', 'spacing = "linear"'))
    case = tmp_path / "srr2.toml"
    case.write_text(text)
    ds = tribodyn.run(case, progress=False)
    assert ds.sizes["point"] == 2 and ds.attrs["sweep_variable"] == "slide_roll_ratio"
    for f in ("temperature_mid", "temperature_surface_1", "temperature_surface_2", "traction"):
        assert ds[f].dims == ("point", "y", "x"), f
    mu = ds["friction_coefficient"].values
    assert 0 <= abs(mu[0]) < 0.2 * abs(mu[1])
    assert float(ds["max_temperature_rise"][1]) > float(ds["max_temperature_rise"][0]) >= 0.0
    # No heating below the inlet temperature except the decompression cooling of the outlet (the energy
    # equation's T D u dp/dx term): with no sliding it is all there is, measured -0.10 K at x = 0.94 a;
    # 1 K bounds it far below the adiabatic T D p_h / (rho c) ~ 50 K, so a sign error would still fail.
    assert np.all(ds["temperature_mid"].values >= 313.15 - 1.0)
    assert float(ds["temperature_mid"][1].min()) >= 313.15 - 1e-6  # with sliding, shear heat dominates


def test_cases_reference_lists_the_ehl_and_hypoid_schemas():
    # docs/cases.md embeds the generated tables; regenerate with `tribodyn schema <study>`.
    doc = (ROOT / "docs" / "cases.md").read_text()
    assert _core.ehl_contact_schema_markdown() in doc
    assert _core.hypoid_schema_markdown() in doc
