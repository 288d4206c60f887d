"""The double-helical study's coupled iteration on a reduced configuration (issue 10), and its physics checks.

tests/data/double_helical_short.toml: the shipped data with 3 path positions, a coarse EHL grid (3 levels,
8 coarse intervals) and short records, so that the coupling itself is what is tested."""
from pathlib import Path

import numpy as np
import pytest

import tribodyn
from tribodyn import _core
from tribodyn.double_helical import contacts, coupling, model as dh_model, wear as dh_wear

DATA = Path(__file__).resolve().parents[1] / "data" / "double_helical_short.toml"


@pytest.fixture(scope="module")
def data():
    return dh_model.load_data(str(DATA))


@pytest.fixture(scope="module")
def coupled(data):
    m = dh_model.build(data)
    point = coupling.couple(data, m, contacts.contact_model(data, "numerical"))
    return m, point


def test_coupled_iteration_converges_and_keeps_its_history(data, coupled):
    m, point = coupled
    tol = data.tribology["load_tolerance"]
    assert point.history[-1]["residual"] < tol
    assert len(point.history) >= 2  # the first iteration has no previous load to compare with
    # the numerical (thermal Ree-Eyring, mixed) friction of lubricated gear contacts: 0.001-0.1; near the pitch
    # point only the shear of the rolling film and the asperity share remain
    mu = np.concatenate([point.contacts[n].friction_coefficient.values for n in ("sun_planet", "ring_planet")])
    assert np.all((mu > 1e-3) & (mu < 0.2)), mu
    assert all(np.isfinite(h["seconds"]) for h in point.history)


def test_the_two_halves_carry_equal_load(coupled):
    # Mirror-symmetric set (opposite hands, equal supports): each planet's left and right half-meshes carry
    # the same mean load; the axial forces of the halves then cancel (tests/cpp checks the static case).
    m, point = coupled
    for meshes in (m.sun_meshes, m.ring_meshes):
        for left, right in meshes:
            f_left = float(point.ds.mesh_force.sel(mesh=left.name).mean())
            f_right = float(point.ds.mesh_force.sel(mesh=right.name).mean())
            assert f_left == pytest.approx(f_right, rel=2e-3)


def test_non_convergence_is_a_solver_error_naming_iteration_and_residual(data):
    m = dh_model.build(data)
    with pytest.raises(tribodyn.SolverError, match="iteration 1, relative load change inf > tolerance"):
        coupling.couple(data, m, contacts.contact_model(data, "analytical"), max_iterations=1)


def test_wear_depth_vanishes_where_sliding_vanishes(data, coupled):
    # Archard: depth per pass is proportional to |u1 - u2| / |u_self|, zero at the pitch point.
    m, point = coupled
    stage = data.wear["stages"][1]
    g = m.sun_planet_geometry
    x = np.array([0.2 * g.path_length, g.pitch_point, 0.8 * g.path_length])
    cond = contacts.path_conditions(m, "sun_planet", x, np.full(3, 1e4), 50.0)
    depth = [_core.archard_depth_per_pass(stage["archard_coefficient"], 1e6, float(u1), float(u2))
             for u1, u2 in zip(cond["surface_speed_1_m_s"], cond["surface_speed_2_m_s"])]
    assert abs(cond["sliding_speed_m_s"][1]) < 1e-9 * abs(cond["entrainment_speed_m_s"][1])
    assert depth[1] < 1e-9 * max(depth)


def test_zero_wear_changes_nothing(data, coupled):
    # The wear plumbing (profile deviation as static error) with zero depth reproduces the dynamics alone.
    m, point = coupled
    state = dh_wear.WearState.new(point.x, data.roughness.sigma_m)
    for n in ("sun_planet", "ring_planet"):
        coupling.set_deviation(m, n, point.x[n], state.profile_deviation(point.x)[n])
    with_wear = dh_model.run_dynamics(m, data)
    for n in ("sun_planet", "ring_planet"):
        coupling.set_deviation(m, n, [], [])
    alone = dh_model.run_dynamics(m, data)
    np.testing.assert_allclose(with_wear.mesh_dte.values, alone.mesh_dte.values, rtol=0, atol=1e-15)


def test_uniform_wear_makes_the_teeth_approach_by_the_depth(data, coupled):
    # A uniform profile deviation d (material removed) is a static error of the mesh: DTE = approach - d. The
    # torque is fixed, so the mesh load and the DTE stay the same and the flanks' approach grows by d.
    m, point = coupled
    x = point.x["sun_planet"]
    d = 2e-6

    def mean_approach(ds, mesh):
        q = ds.displacement.values
        return float(np.mean(mesh.flank_sign * sum(c * q[:, j] for j, c in mesh.projection)))

    coupling.set_deviation(m, "sun_planet", x, np.full(x.size, d))
    worn = dh_model.run_dynamics(m, data)
    coupling.set_deviation(m, "sun_planet", x, np.zeros(x.size))
    new = dh_model.run_dynamics(m, data)
    for planet in m.sun_meshes:
        for mesh in planet:
            assert mean_approach(worn, mesh) - mean_approach(new, mesh) == pytest.approx(d, rel=0.03)


def test_numerical_contact_reproduces_the_analytical_one_in_its_validity_range(data, coupled):
    # Isothermal, smooth, moderate load: the numerical film against the analytical (Chittenden-type) film of
    # the same conditions. Band 0.7-1.3: two different models (docs/contact_models.md measured 0.84-0.88 for
    # angled long ellipses on converged grids; this grid is coarse).
    m, point = coupled
    x = point.x["sun_planet"][1:2]
    cond = contacts.path_conditions(m, "sun_planet", x, point.conditions["sun_planet"]["load_N"][1:2], 10.0)
    cond["sliding_speed_m_s"] = 0.0 * cond["sliding_speed_m_s"]
    cond["entrainment_angle_rad"] = 0.0 * cond["entrainment_angle_rad"]
    num = contacts.evaluate(contacts.contact_model(data, "numerical", 1e-9, mixed=False), cond, x)
    ana = contacts.evaluate(contacts.contact_model(data, "analytical", 1e-9), cond, x)
    ratio = float(num.central_film_m[0] / ana.central_film_m[0])
    assert 0.7 < ratio < 1.3


def test_the_python_case_file_loads_validates_and_edits():
    root = Path(__file__).resolve().parents[2]
    case = tribodyn.load_case(root / "cases" / "double_helical_planetary.py")
    assert case.kind == "python" and case.study == "double_helical_planetary"
    with pytest.raises(tribodyn.InputError, match="did you mean 'tribology.positions'"):
        case.replace({"tribology.positons": 3})
    with pytest.raises(tribodyn.InputError, match="ring"):  # 99 != 28 + 2 x 36: named by the C++ schema
        case.replace({"gear_set.sun_teeth": 28})
    assert case.replace({"tribology.positions": 5}).edits == (("tribology.positions", 5),)


def test_the_numerical_contact_takes_the_data_files_ehl_grid_and_solver_keys():
    # The shipped data's numerical configuration (docs/ehl.md "Double-helical tooth contacts") must reach the
    # EHL case: every tribology.ehl_* key appears in the generated [grid] / [solver] tables with its value.
    import tomllib

    root = Path(__file__).resolve().parents[2]
    full = dh_model.load_data(str(root / "cases" / "data" / "double_helical_planetary.toml"))
    t = full.tribology
    ehl = tomllib.loads(contacts.ehl_case_text(full, full.roughness.sigma_m, True))
    for table, key in (("grid", "inlet"), ("grid", "outlet"), ("grid", "side_margin"),
                       ("grid", "min_coarse_intervals_minor_axis"), ("grid", "min_fine_intervals_minor_axis"),
                       ("grid", "size_by_minor_axis"), ("grid", "levels"), ("grid", "coarse_intervals_x"),
                       ("solver", "adaptive_load_relaxation"), ("solver", "max_cycles_per_level"),
                       ("solver", "relaxation")):
        assert ehl[table][key] == t[f"ehl_{key}"], key
    assert t["ehl_size_by_minor_axis"] and t["ehl_min_fine_intervals_minor_axis"] == 11.0
    contacts.contact_model(full, "numerical")  # the C++ [ehl] schema accepts it
    bad = full.text.replace("ehl_inlet = 2.5", "ehl_inlet = 0.1")
    with pytest.raises(tribodyn.InputError, match="tribology.ehl_inlet"):
        dh_model.parse_data(bad, "edited data")


def test_the_history_records_how_far_the_friction_is_from_the_models(coupled):
    # The run of iteration k uses the relaxed friction; the contact model's at its loads differs from it by
    # friction_change. After the first iteration from the model itself (taken whole, no relaxation towards a
    # start guess of another model) the difference is small: the loads, and so mu, hardly move.
    _, point = coupled
    changes = [h["friction_change"] for h in point.history]
    assert np.all(np.isfinite(changes))
    assert changes[-1] < 0.05, changes


def test_numerical_point_figures_show_the_comparison_and_the_maps(data, coupled, tmp_path):
    # What scripts/run_double_helical_numerical.py writes, on the reduced data: the coupled point, the analytical
    # model at its final loads, the maps of the most loaded contact (coordinates x/a in the solver's frame).
    from tribodyn.double_helical.plots import plot_all
    from tribodyn.double_helical.run import contact_maps
    from tribodyn.double_helical.studies import analytical_comparison, coupled_point_dataset

    _, point = coupled
    ds = coupled_point_dataset(data, point, prefix="nominal").merge(analytical_comparison(data, point))
    maps = contact_maps(data, point)
    ds = ds.merge(maps)
    ds.attrs.update(maps.attrs)
    # the analytical friction at the same loads is the model's own: not the numerical one the run used
    for n in ("sun_planet", "ring_planet"):
        assert not np.allclose(ds[f"{n}_analytical_friction_coefficient"], ds[f"{n}_numerical_friction_coefficient"])
    assert ds.attrs["map_grid"] and 0 < ds.attrs["map_central_film"] < 1e-5
    names = {Path(p).name for p in plot_all(ds, tmp_path)}
    assert {"dh_contact_maps.png", "dh_numerical_vs_analytical.png", "dh_convergence.png"} <= names
    for name in names:
        assert (tmp_path / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
