"""Double-helical tooth contacts at full load through the [ehl] case of the study (issue 11 items 3-4).

Conditions: the nominal point of cases/data/double_helical_planetary.toml, one dynamics run with mu = 0.05
(static load sharing along the paths; tribodyn.double_helical contacts.path_loads / path_conditions), at the
most loaded, the first and the last sampled position of each mesh. Each contact is solved by the study's
[ehl] case text (contacts.ehl_case_text) with the grid overridden: the study's default (coarsest 16,
4 levels) and grids sized by the Hertz minor semi-axis on a domain cut to the rotated ellipse.

    python3 benchmarks/ehl/dh_gear_contacts.py [iso|eyring|thermal|mixed ...] [ladder] [only=NAME] > results_dh_gear.txt
(ladder: all four grids for the isothermal solves, else the study's and the 257 one; only: one contact)
One line per solve: contact, model, grid, nx x ny, cycles, outer iterations, first/final residual, truncation
error, hc, hmin [nm], hc / Chittenden, grid_change_central, max temperature rise, wall time (or FAIL reason).
"""
from __future__ import annotations

import os
import re
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "python"))
from tribodyn import _core  # noqa: E402
from tribodyn.double_helical import contacts, parse_data  # noqa: E402
from tribodyn.double_helical import model as dh_model  # noqa: E402
from tribodyn.double_helical.coupling import set_friction  # noqa: E402

DATA = os.path.join(os.path.dirname(__file__), "..", "..", "cases", "data", "double_helical_planetary.toml")
GRIDS = {  # name: [grid] keys
    "study": {"levels": 4, "coarse_intervals_x": 16},
    "minor129": {"levels": 3, "coarse_intervals_x": 32, "inlet": 2.5, "outlet": 1.5, "side_margin": 0.75},
    "minor257": {"levels": 4, "coarse_intervals_x": 32, "inlet": 2.5, "outlet": 1.5, "side_margin": 0.75},
    "minor513": {"levels": 5, "coarse_intervals_x": 32, "inlet": 2.5, "outlet": 1.5, "side_margin": 0.75},
    # the recommended configuration (docs/ehl.md): the study's 16 x 4 levels sized automatically (-> 257 x 369)
    "dh": {"levels": 4, "coarse_intervals_x": 16, "inlet": 2.5, "outlet": 1.5, "side_margin": 0.75,
           "min_coarse_intervals_minor_axis": 1.4, "min_fine_intervals_minor_axis": 11, "size_by_minor_axis": "true"},
}
SOLVER = {"dh": "adaptive_load_relaxation = true\n"}  # extra [solver] keys per grid
MODELS = {"iso": (False, False, False), "eyring": (False, True, False), "thermal": (True, True, False),
          "mixed": (True, True, True)}


def conditions(data):
    m = dh_model.build(data)
    out = {}
    for n, _, _ in dh_model.MESH_TYPES:
        x = contacts.positions(m, n, data.tribology["positions"])
        set_friction(m, n, x, np.full(x.size, 0.05))
    ds = dh_model.run_dynamics(m, data)
    for n, _, _ in dh_model.MESH_TYPES:
        x = contacts.positions(m, n, data.tribology["positions"])
        loads = contacts.path_loads(ds, m, n, x)
        c = contacts.path_conditions(m, n, x, loads["w_mean"].mean(axis=0), data.tribology["ellipse_ratio"])
        i_max = int(np.argmax(c["load_N"]))
        for label, i in (("max", i_max), ("root", 0), ("tip", x.size - 1)):
            out[f"{n}_{label}"] = {k: float(np.asarray(v)[i]) for k, v in c.items()} | {"x": float(x[i])}
    return out


def case_text(data, c, model, grid_name):
    thermal, eyring, mixed = MODELS[model]
    t = contacts.ehl_case_text(data, data.roughness.sigma_m, mixed)
    u = c["entrainment_speed_m_s"]
    t = (t.replace("load = 1000.0", f"load = {c['load_N']!r}").replace("mean_speed = 5.0", f"mean_speed = {u!r}")
         .replace("slide_roll_ratio = 0.1", f"slide_roll_ratio = {c['sliding_speed_m_s'] / u!r}")
         .replace("radius_x = 0.02", f"radius_x = {c['radius_x_m']!r}")
         .replace(f"radius_y = {0.02 * data.tribology['ellipse_ratio']!r}",
                  f"radius_y = {c['radius_y_m']!r}\nentrainment_angle_deg = {float(np.degrees(c['entrainment_angle_rad']))!r}"))
    t = t.replace("thermal = true", f"thermal = {str(thermal).lower()}")
    t = t.replace("non_newtonian = true", f"non_newtonian = {str(eyring).lower()}")
    head, solver = t.split("[grid]")
    solver = solver.split("[solver]")[1]
    grid = "\n".join(f"{k} = {v}" for k, v in GRIDS[grid_name].items())
    return f"{head}[grid]\n{grid}\n[solver]\nmax_cycles_per_level = 40\n{SOLVER.get(grid_name, '')}{solver.lstrip()}"


def main(models, ladder=False, only=None):
    data = parse_data(open(DATA).read(), DATA)
    cond = conditions(data)
    print(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, load average {os.getloadavg()[0]:.1f}, "
          f"{os.cpu_count()} cores; contact model [ehl] of the study with the grid overridden")
    for name, c in cond.items():
        if only and name != only:
            continue
        hc_ch = _core.film_chittenden_central(c["load_N"], c["entrainment_speed_m_s"], data.lubricant.viscosity_Pa_s,
                                              data.lubricant.pressure_viscosity_per_Pa,
                                              data.solid.youngs_modulus_Pa / (1 - data.solid.poisson_ratio**2),
                                              c["radius_x_m"], c["radius_y_m"], c["entrainment_angle_rad"])
        print(f"# {name}: x {c['x'] * 1e3:.2f} mm, w {c['load_N']:.0f} N, Rx {c['radius_x_m'] * 1e3:.2f} mm, "
              f"Ry/Rx {c['radius_y_m'] / c['radius_x_m']:.0f}, angle {np.degrees(c['entrainment_angle_rad']):.1f} deg, "
              f"u_m {c['entrainment_speed_m_s']:.2f} m/s, SRR {c['sliding_speed_m_s'] / c['entrainment_speed_m_s']:.3f}, "
              f"Chittenden hc {hc_ch * 1e9:.0f} nm", flush=True)
        for model in models:
            for grid in (GRIDS if model == "iso" and ladder else ("study", "dh")):
                t0 = time.perf_counter()
                try:
                    r = _core.run_ehl_contact_case(_core.parse_ehl_contact_case(case_text(data, c, model, grid), name), threads=1)
                except Exception as e:  # noqa: BLE001 -- recorded, the benchmark continues
                    msg = re.sub(r"\s+", " ", str(e))
                    print(f"{name} {model} {grid} FAIL {time.perf_counter() - t0:.1f} s: {msg[:300]}", flush=True)
                    continue
                v = {n: float(a.ravel()[0]) for n, d, a, _ in r["arrays"] if d == ("point",)}
                print(f"{name} {model} {grid} {r['dims']['x']}x{r['dims']['y']} cycles {v['cycles_on_finest']:.0f} "
                      f"outer {v['thermal_iterations']:.0f} residual {v['final_residual']:.2e} trunc {v['truncation_error']:.2e} "
                      f"hc {v['central_film'] * 1e9:.1f} hmin {v['minimum_film'] * 1e9:.1f} hc/Chittenden "
                      f"{v['central_film'] / hc_ch:.3f} grid_change {v['grid_change_central']:.3f} "
                      f"dT {v['max_temperature_rise']:.1f} K  {time.perf_counter() - t0:.1f} s", flush=True)


def arguments(argv, default_model):
    """The models named in argv (default: [default_model]), the `only=NAME` contact, the other words."""
    only = next((a.split("=", 1)[1] for a in argv if a.startswith("only=")), None)
    return [a for a in argv if a in MODELS] or [default_model], only, set(argv)


if __name__ == "__main__":
    models, only, words = arguments(sys.argv[1:], "iso")
    main(models, ladder="ladder" in words, only=only)
