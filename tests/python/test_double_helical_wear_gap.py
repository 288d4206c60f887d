"""The worn tooth flanks in the numerical EHL gap of the double-helical study (issue 10; docs/double_helical.md
"Wear in the EHL gap"): the gap change along the Rx axis, against the curvature correction of Rx it must equal
for parabolic wear, and the limits (no, uniform and linear wear).

Fast: the reduced data (tests/data/double_helical_short.toml) and an isothermal Newtonian smooth contact on a
coarse grid (4 levels, 16 coarse intervals: 129 x 145 nodes, ~0.8 s a solve), at the data's Ry/Rx = 10 and
an explicit entrainment angle beta_b = 26 deg (the study's angle is 0 since session 8: the surfaces move along
the Rx axis relative to the contact), so that the ridge's direction in the solver's frame matters. The grid's accuracy is
measured, not assumed: the change of each output on 257 x 289 nodes (~9 % of the central film at 2 kN: this
long ellipse at an angle is under-resolved on 129 nodes; 65 nodes give 35 % less film)."""
from pathlib import Path

import numpy as np
import pytest

import tribodyn
from tribodyn import _core
from tribodyn.contact import evaluate_path
from tribodyn.double_helical import contacts, model as dh_model, wear as dh_wear

DATA = Path(__file__).resolve().parents[1] / "data" / "double_helical_short.toml"
PATH = "sun_planet"
LOAD_N = 2000.0  # a sun-planet tooth pair of the reduced data (1/10 torque) carries ~1-3 kN


@pytest.fixture(scope="module")
def data():
    return dh_model.load_data(str(DATA))


@pytest.fixture(scope="module")
def m(data):
    return dh_model.build(data)


def isothermal(data, levels=4):
    """The data's numerical contact, isothermal Newtonian and smooth (fast), warm start off (each solve cold)."""
    text = contacts.ehl_case_text(data, data.roughness.sigma_m, mixed=False)
    text = text.replace("thermal = true", "thermal = false").replace("non_newtonian = true", "non_newtonian = false")
    text = text.replace(f"levels = {data.tribology['ehl_levels']}", f"levels = {levels}")
    return _core.NumericalPointContact(_core.parse_ehl_contact_case(text, "isothermal test contact"), warm_start=False)


def conditions(data, m, x):
    """The path conditions with the entrainment at beta_b to the Rx axis (not the study's 0): the ridge along the Rx
    axis is then oblique in the solver's frame, the case where its direction can be wrong."""
    c = contacts.path_conditions(m, PATH, np.atleast_1d(x), np.full(np.size(x), LOAD_N), data.tribology["ellipse_ratio"])
    c["entrainment_angle_rad"] = np.full(np.size(x), m.base_helix_angle)
    return c


def solve(model, c, i=0, radius_x=None, gap=None):
    s, g = gap if gap is not None else ([], [])
    return model.solve(c["load_N"][i], c["radius_x_m"][i] if radius_x is None else radius_x, c["radius_y_m"][i],
                       c["entrainment_speed_m_s"][i], c["sliding_speed_m_s"][i], c["entrainment_angle_rad"][i],
                       gap_s_m=s, gap_m=g)


OUTPUTS = ("central_film_m", "minimum_film_m", "max_pressure_Pa")


def grid_accuracy(data, c, radius_x):
    """The solve on the test's grid and that grid's own accuracy: how far each output moves on the next finer grid
    (about the error left on the coarser one for the second-order discretisation)."""
    coarse, fine = solve(isothermal(data, 4), c, radius_x=radius_x), solve(isothermal(data, 5), c, radius_x=radius_x)
    accuracy = {k: abs(fine[k] - coarse[k]) for k in OUTPUTS}
    # The largest nodal pressure also samples the peak: within p (h/a)^2 / 2 of it for the Hertz-like top
    # (curvature p/a^2), so two differently placed grids may differ by twice that.
    h = coarse["x_m"][1] - coarse["x_m"][0]
    accuracy["max_pressure_Pa"] += coarse["max_pressure_Pa"] * (h / coarse["hertz_half_width_x_m"]) ** 2
    return coarse, accuracy


def test_path_per_flank_arc_is_base_radius_over_curvature_radius(m):
    # Involute: the contact runs along the path at w r_b while the flank rolls through it at w rho, so a flank
    # arc ds meets the contact over dx = (r_b / rho) ds (exact, Litvin & Fuentes 2004 ch. 10; the C++ takes it
    # from the speeds, v / u_f, which equals it because |w1| r_b1 = |w2| r_b2).
    for path, g in (("sun_planet", m.sun_planet_geometry), ("ring_planet", m.ring_planet_geometry)):
        for x in (0.1 * g.path_length, g.pitch_point, 0.9 * g.path_length):
            rho = g.curvature_radii(x)
            k = _core.double_helical_path_per_flank_arc(m, path, x)
            assert k == pytest.approx((g.base_radius(1) / rho[0], g.base_radius(2) / rho[1]), rel=1e-12)


@pytest.mark.parametrize("factor", [0.25, -0.2])
def test_a_parabolic_gap_equals_the_rx_correction(data, m, factor):
    # gap(s) = K s^2 / 2 along the Rx axis adds K to the curvature 1/Rx: 1/Rx' = 1/Rx + K (wear opening the gap
    # away from the centre makes the contact more curved). Same film and pressure within the grid's accuracy
    # (the two solves have different grids: the profile's is sized by Rx, the correction's by Rx'). The other
    # sign, and the ridge along the wrong axis (s = x cos + y sin), fail the same tolerance.
    g = m.sun_planet_geometry
    c = conditions(data, m, 0.6 * g.path_length)
    rx = float(c["radius_x_m"][0])
    K = factor / rx
    s = np.linspace(-0.02, 0.02, 40001)  # +-20 mm, 1 um spacing: linear interpolation error K h^2 / 8 ~ 1e-12 m
    profiled = solve(isothermal(data), c, gap=(s, 0.5 * K * s**2))
    corrected, accuracy = grid_accuracy(data, c, 1.0 / (1.0 / rx + K))
    wrong = solve(isothermal(data), c, radius_x=1.0 / (1.0 / rx - K))
    for k in OUTPUTS:
        assert abs(profiled[k] - corrected[k]) <= accuracy[k], (k, profiled[k], corrected[k], accuracy[k])
    assert any(abs(profiled[k] - wrong[k]) > accuracy[k] for k in OUTPUTS)
    # The ridge's direction: s = x cos(theta) - y sin(theta) is the Rx axis of gap_curvature's convention. The
    # ridge along the mirrored direction (x cos + y sin) would be the contact whose curvature tensor is that of
    # (Rx, Ry, theta) plus K v v^T, v = (cos, sin): a different ellipse, outside the tolerance too.
    theta = float(c["entrainment_angle_rad"][0])
    cth, sth = np.cos(theta), np.sin(theta)
    e1, e2 = np.array([cth, -sth]), np.array([sth, cth])  # the Rx and Ry axes in the solver's (x, y)
    tensor = np.outer(e1, e1) / rx + np.outer(e2, e2) / float(c["radius_y_m"][0]) + K * np.outer([cth, sth], [cth, sth])
    lam, vec = np.linalg.eigh(tensor)
    if lam[0] <= 0:  # K < 0 across the long axis: a saddle, no elliptical contact to compare with
        return
    v = vec[:, 1] * np.sign(vec[0, 1])  # the larger curvature: the new Rx axis, at atan2(-v_y, v_x) to x
    mirrored = dict(c, radius_y_m=np.array([1 / lam[0]]), entrainment_angle_rad=np.array([np.arctan2(-v[1], v[0])]))
    other_axis = solve(isothermal(data), mirrored, radius_x=1 / lam[1])
    assert any(abs(profiled[k] - other_axis[k]) > accuracy[k] for k in OUTPUTS)


def wear_table(m, depth_1, depth_2, count=9):
    x = contacts.positions(m, PATH, count)
    return x, depth_1(x), depth_2(x)


def test_parabolic_wear_in_the_gap_equals_the_curvature_option(data, m):
    # Depths parabolic along the path, D_f = c_f (x - x0)^2 / 2 (+ a linear part): the gap is exactly
    # K s^2 / 2 with K = c_1 k_1^2 + c_2 k_2^2 (the Hermite interpolant reproduces parabolas, the tilt is
    # removed), so the profile option gives the curvature option's film and pressure within the grid's accuracy.
    x0 = 0.4 * m.sun_planet_geometry.path_length
    rx_mid = float(conditions(data, m, x0)["radius_x_m"][0])
    c1, c2 = 0.04 / rx_mid, 0.03 / rx_mid  # K ~ (c1 + c2) * 2.4^2 ~ 0.4 / Rx
    x, d1, d2 = wear_table(m, lambda x: 0.5 * c1 * (x - x0) ** 2 + 1e-6, lambda x: 0.5 * c2 * (x - x0) ** 2 + 2e-4 * x)
    kappa = _core.double_helical_wear_gap_curvature(m, PATH, x, d1, d2)
    profiles = _core.double_helical_wear_gap_profiles(m, PATH, x, d1, d2)
    i = 4  # the middle position: the EHL domain (~1 mm) stays inside the table (+-12 mm of path)
    k = _core.double_helical_path_per_flank_arc(m, PATH, float(x[i]))
    assert kappa[i] == pytest.approx(c1 * k[0] ** 2 + c2 * k[1] ** 2, rel=1e-9)
    s, gap = profiles[i]
    inside = np.abs(s) < 2e-3
    np.testing.assert_allclose(gap[inside], 0.5 * kappa[i] * s[inside] ** 2, rtol=0, atol=1e-9 * kappa[i] * 4e-6)
    c = conditions(data, m, x[i])
    rx = float(c["radius_x_m"][0])
    profiled = solve(isothermal(data), c, gap=profiles[i])
    curvature_c = contacts.path_conditions(m, PATH, np.atleast_1d(x[i]), np.full(1, LOAD_N),
                                           data.tribology["ellipse_ratio"], kappa[i:i + 1])
    assert 1 / curvature_c["radius_x_m"][0] == pytest.approx(1 / rx + kappa[i], rel=1e-12)
    corrected, accuracy = grid_accuracy(data, c, float(curvature_c["radius_x_m"][0]))
    for key in OUTPUTS:
        assert abs(profiled[key] - corrected[key]) <= accuracy[key], (key, profiled[key], corrected[key], accuracy[key])


def test_uniform_and_linear_wear_leave_the_film_unchanged(data, m):
    # A uniform depth is the rigid approach, a linear one a tilt: both belong to the dynamics' static error, not
    # to the gap. Their gap is rounding only, so the positions get no profile and the solve is the unworn one.
    model = isothermal(data, levels=3)  # equality, not accuracy: the coarsest grid that converges (65 x 73)
    for d1, d2 in ((lambda x: np.full(x.size, 3e-6), lambda x: np.full(x.size, 1e-6)),
                   (lambda x: 1e-6 + 2e-4 * x, lambda x: 3e-6 - 1e-4 * x)):
        x, a, b = wear_table(m, d1, d2)
        assert all(p is None for p in _core.double_helical_wear_gap_profiles(m, PATH, x, a, b))
        c = conditions(data, m, x)
        kappa = _core.double_helical_wear_gap_curvature(m, PATH, x, a, b)
        assert np.all(np.abs(kappa * c["radius_x_m"]) < 1e-9)
        i = 5
        worn = solve(model, c, i, gap=None)
        # the same through the study's evaluation with the (empty) profiles
        ds = contacts.evaluate(model, {k: v[i:i + 1] for k, v in c.items()}, x[i:i + 1], threads=1,
                               gap_profiles=[None])
        assert float(ds.central_film_m[0]) == pytest.approx(worn["central_film_m"], rel=1e-9)


def test_zero_wear_is_no_profile_and_todays_result_exactly(data, m):
    # New gears: the wear state has zero depth, so no position gets a profile and the curvature is zero: the
    # conditions and the films are today's (no wear) bit for bit.
    x = {p: contacts.positions(m, p, data.tribology["positions"]) for p in ("sun_planet", "ring_planet")}
    state = dh_wear.WearState.new(x, data.roughness.sigma_m)
    model = isothermal(data, levels=3)  # equality, not accuracy: 65 x 73 nodes
    for p in x:
        assert all(g is None for g in state.gap_profiles(m, p, x[p]))
        loads = np.full(x[p].size, LOAD_N)
        today = contacts.path_conditions(m, p, x[p], loads, data.tribology["ellipse_ratio"])
        zero = contacts.path_conditions(m, p, x[p], loads, data.tribology["ellipse_ratio"], state.curvature(m, p, x[p]))
        for k in today:
            np.testing.assert_array_equal(today[k], zero[k])
        a = contacts.evaluate(model, today, x[p], threads=1)
        b = contacts.evaluate(model, today, x[p], threads=1, gap_profiles=state.gap_profiles(m, p, x[p]))
        np.testing.assert_array_equal(a.central_film_m.values, b.central_film_m.values)
        np.testing.assert_array_equal(a.max_pressure_Pa.values, b.max_pressure_Pa.values)


def test_a_wear_groove_lowers_the_pressure_there(data, m):
    # Qualitative (can fail): a groove worn into the sun flank at the contact (0.3 um deep, a quarter of the
    # film, Gaussian of half a Hertz half-width along the flank) opens the gap there; the film fills it and the
    # pressure at the groove falls below the smooth flank's. The elastic solids take up most of a groove this
    # narrow (1.2 % less pressure for 0.15 um measured): 1 % is asked, far above the solver's algebraic error.
    x = contacts.positions(m, PATH, 201)
    i = 120
    k = _core.double_helical_path_per_flank_arc(m, PATH, float(x[i]))
    c = conditions(data, m, x[i])
    model = isothermal(data)
    smooth = solve(model, c)
    a = smooth["hertz_half_width_x_m"]
    width = 0.5 * a * k[0]  # along the path (the flank arc is k_1 times shorter)
    d1 = 0.3e-6 * np.exp(-(((x - x[i]) / width) ** 2))
    profiles = _core.double_helical_wear_gap_profiles(m, PATH, x, d1, np.zeros(x.size))
    grooved = solve(model, c, gap=profiles[i])
    xs, ys = np.asarray(smooth["x_m"]), np.asarray(smooth["y_m"])
    centre = (int(np.argmin(np.abs(ys))), int(np.argmin(np.abs(xs))))
    p_smooth, p_groove = smooth["pressure_Pa"][centre], grooved["pressure_Pa"][centre]
    assert p_groove < 0.99 * p_smooth, (p_groove, p_smooth)


def test_gap_profiles_need_the_numerical_model_and_one_entry_per_position(data, m):
    c = conditions(data, m, contacts.positions(m, PATH, 3))
    keys = ("load_N", "radius_x_m", "radius_y_m", "entrainment_speed_m_s", "sliding_speed_m_s", "entrainment_angle_rad")
    args = {k: c[k] for k in keys}
    analytical = contacts.contact_model(data, "analytical")
    with pytest.raises(tribodyn.InputError, match="gap_profiles: only the numerical EHL point contact"):
        evaluate_path(analytical, gap_profiles=[None] * 3, **args)
    with pytest.raises(tribodyn.InputError, match="gap_profiles: expected one entry per position"):
        evaluate_path(isothermal(data), gap_profiles=[None], **args)
    with pytest.raises(tribodyn.InputError, match="AxisGapProfile.s_m: expected increasing"):
        evaluate_path(isothermal(data), gap_profiles=[([0.0, -1.0], [0.0, 0.0]), None, None], **args)


def test_the_wear_gap_key_defaults_to_the_profile_and_rejects_other_values(data):
    assert data.tribology["wear_gap"] == "profile"  # the reduced data does not set it: the schema's default
    root = Path(__file__).resolve().parents[2]
    full = dh_model.load_data(str(root / "cases" / "data" / "double_helical_planetary.toml"))
    assert full.tribology["wear_gap"] == "profile"
    curvature = dh_model.parse_data(full.text.replace('wear_gap = "profile"', 'wear_gap = "curvature"'), "edited data")
    assert curvature.tribology["wear_gap"] == "curvature"
    assert not contacts.uses_wear_profile(curvature, contacts.contact_model(curvature, "numerical"))
    assert contacts.uses_wear_profile(full, contacts.contact_model(full, "numerical"))
    assert not contacts.uses_wear_profile(full, contacts.contact_model(full, "analytical"))
    with pytest.raises(tribodyn.InputError, match="tribology.wear_gap"):
        dh_model.parse_data(full.text.replace('wear_gap = "profile"', 'wear_gap = "gap"'), "edited data")


def test_the_coupled_iteration_puts_the_profile_in_a_numerical_gap_and_the_curvature_elsewhere(data, m, monkeypatch):
    # coupling.couple with a worn state: the analytical start guess (iteration 1) always sees the curvature in
    # Rx; the numerical model sees the profile in its gap and the unworn Rx (tribology.wear_gap = "profile"),
    # or the curvature like the analytical one ("curvature").
    from tribodyn.double_helical import coupling

    x = {p: contacts.positions(m, p, data.tribology["positions"]) for p in ("sun_planet", "ring_planet")}
    state = dh_wear.WearState.new(x, data.roughness.sigma_m)
    x0 = 0.4 * m.sun_planet_geometry.path_length
    state.flanks["sun"].add_step(list(0.35 * (x["sun_planet"] - x0) ** 2), 1.0)  # ~0.1 um; kappa ~ 0.1 / Rx
    seen = []
    evaluate = contacts.evaluate

    def spy(model, conditions, x_, threads=0, gap_profiles=None):
        path = "sun_planet" if np.array_equal(x_, x["sun_planet"]) else "ring_planet"
        seen.append((type(model).__name__, gap_profiles, np.array(conditions["radius_x_m"]), path))
        return evaluate(model, conditions, x_, threads=threads, gap_profiles=gap_profiles)

    monkeypatch.setattr(contacts, "evaluate", spy)
    unworn = contacts.path_conditions(m, "sun_planet", x["sun_planet"], np.ones(x["sun_planet"].size),
                                      data.tribology["ellipse_ratio"])["radius_x_m"]
    curvature_text = data.text.replace("[tribology]\n", '[tribology]\nwear_gap = "curvature"\n', 1)
    for d, profile in ((data, True), (dh_model.parse_data(curvature_text, "curvature data"), False)):
        seen.clear()
        coupling.couple(d, dh_model.build(d), isothermal(d, levels=3), wear=state, threads=1)
        start = next(s for s in seen if s[3] == "sun_planet")
        sun = [s for s in seen if s[0] == "NumericalPointContact" and s[3] == "sun_planet"]
        assert start[0] == "AnalyticalPointContact" and start[1] is None and not np.allclose(start[2], unworn)
        assert sun and all((s[1] is not None) == profile for s in sun)
        assert all(np.array_equal(s[2], unworn) == profile for s in sun)
        if profile:
            assert any(g is not None for g in sun[0][1])


def test_path_continuation_starts_each_position_from_the_previous_one_with_the_cold_films(data, m):
    # tribology.ehl_path_continuation: each path's positions in order on one thread, each warm-started from the
    # previous position's state (the limits widened to PATH_CONTINUATION_LIMITS). The reference: the same
    # positions solved cold. Both stop on the same tests (algebraic error < 1/4 of the change from the coarser
    # grid), so they agree within that: 1 % asked, 2.2e-4 measured here (isothermal 129 x 145).
    assert data.tribology["ehl_path_continuation"]  # the schema's default
    x = {p: contacts.positions(m, p, 3) for p in ("sun_planet", "ring_planet")}
    c = {p: contacts.path_conditions(m, p, x[p], np.full(3, LOAD_N), data.tribology["ellipse_ratio"]) for p in x}
    cold_model = isothermal(data)
    cold = {p: contacts.evaluate(cold_model, c[p], x[p], threads=1) for p in x}
    warm_model = isothermal(data)
    warm_model.warm_start = True
    warm_model.warm_start_limits = contacts.PATH_CONTINUATION_LIMITS
    assert contacts.path_continuation(data, warm_model)
    warm = contacts.evaluate_paths(data, warm_model, c, x)
    stats = warm_model.warm_start_statistics
    assert (stats["cold"], stats["warm"], stats["fallbacks"]) == (2, 4, 0)  # one cold start per path
    assert stats["stored"] == 6  # a neighbour's state is kept for the neighbour (measured: films within 2.2e-4)
    for p in x:
        for k in ("central_film_m", "minimum_film_m"):
            np.testing.assert_allclose(warm[p][k].values, cold[p][k].values, rtol=0.01)
    # the next coupled iteration (loads +2 %): every position from its own state, which it replaces
    again = {p: dict(c[p], load_N=1.02 * c[p]["load_N"]) for p in x}
    contacts.evaluate_paths(data, warm_model, again, x)
    stats = warm_model.warm_start_statistics
    assert (stats["cold"], stats["warm"], stats["stored"]) == (2, 10, 6)
    # the data's model gets the limits when the key is on, the defaults when it is off
    assert contacts.contact_model(data, "numerical").warm_start_limits["sliding"] == contacts.PATH_CONTINUATION_LIMITS["sliding"]
    off = dh_model.parse_data(data.text.replace("[tribology]\n", "[tribology]\nehl_path_continuation = false\n", 1), "off")
    assert contacts.contact_model(off, "numerical").warm_start_limits["sliding"] == 0.05
    assert not contacts.path_continuation(off, contacts.contact_model(off, "numerical"))
