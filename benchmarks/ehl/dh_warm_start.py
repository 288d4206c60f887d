"""Warm against cold start of the numerical contact model at double-helical tooth contacts (issue 13, issue 10).

The contacts of dh_gear_contacts.py (the nominal point of cases/data/double_helical_planetary.toml, one dynamics
run with mu = 0.05): the most loaded sun-planet position and the ring-planet root, each with the study's model
(thermal Ree-Eyring, mixed Greenwood-Tripp; `mixed`) or a lighter one, on the recommended grid (`dh`: 257 x 369).
A model with the warm start solves the base conditions (cold); then for each change (load +2 %, +5 %, speed
+2 %) a copy of it (holding the base state) solves the changed conditions warm, and a model without the warm
start solves them cold, in the same process, one after the other on one thread.

    python3 benchmarks/ehl/dh_warm_start.py [mixed|thermal|eyring|iso] [only=NAME] > results_warm_start_dh.txt
One line per solve: contact, change, cold / warm, finest-grid cycles, outer iterations, wall and CPU time,
hc, hmin [nm], mu, temperature rise; then the ratios and the relative film / friction differences.
"""
from __future__ import annotations

import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import dh_gear_contacts as dh  # noqa: E402
from tribodyn import _core  # noqa: E402  (dh_gear_contacts put the worktree's python/ first on the path)
from tribodyn.double_helical import parse_data  # noqa: E402

CONTACTS = ("sun_planet_max", "ring_planet_root")
CHANGES = (("load +2 %", 1.02, 1.0), ("load +5 %", 1.05, 1.0), ("speed +2 %", 1.0, 1.02))
KEYS = ("load_N", "radius_x_m", "radius_y_m", "entrainment_speed_m_s", "sliding_speed_m_s", "entrainment_angle_rad")


def solve(model, c):
    s0 = dict(model.warm_start_statistics)
    t0, p0 = time.perf_counter(), time.process_time()
    r = _core.evaluate_contact_path(model, threads=1, **{k: np.atleast_1d(float(c[k])) for k in KEYS})
    wall, cpu = time.perf_counter() - t0, time.process_time() - p0
    s1 = model.warm_start_statistics
    kind = "warm" if s1["warm"] > s0["warm"] and s1["fallbacks"] == s0["fallbacks"] else "cold"
    out = {k: float(v[0]) for k, v in r.items()} | {"kind": kind, "wall": wall, "cpu": cpu,
                                                   "cycles": s1[f"{kind}_cycles"] - s0[f"{kind}_cycles"],
                                                   "outer": s1[f"{kind}_outer_iterations"] - s0[f"{kind}_outer_iterations"]}
    return out


def line(name, change, r):
    return (f"{name} {change:10s} {r['kind']} cycles {r['cycles']:3d} outer {r['outer']:2d} wall {r['wall']:7.1f} s "
            f"cpu {r['cpu']:7.1f} s hc {r['central_film_m'] * 1e9:8.2f} hmin {r['minimum_film_m'] * 1e9:8.2f} "
            f"mu {r['friction_coefficient']:.5f} dT {r['max_temperature_rise_K']:.2f} K")


def main(model_name="mixed", only=None):
    data = parse_data(open(dh.DATA).read(), dh.DATA)
    cond = dh.conditions(data)
    print(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, load average {os.getloadavg()[0]:.1f}, "
          f"{os.cpu_count()} cores; model {model_name} on grid 'dh' (257 x 369); one thread", flush=True)
    for name in CONTACTS:
        if only and name != only:
            continue
        c = cond[name]
        case = _core.parse_ehl_contact_case(dh.case_text(data, c, model_name, "dh"), name)
        warm_model = _core.NumericalPointContact(case, warm_start=True)
        cold_model = _core.NumericalPointContact(case, warm_start=False)
        print(f"# {name}: w {c['load_N']:.0f} N, Rx {c['radius_x_m'] * 1e3:.2f} mm, u_m {c['entrainment_speed_m_s']:.2f} m/s, "
              f"SRR {c['sliding_speed_m_s'] / c['entrainment_speed_m_s']:.3f}; load average {os.getloadavg()[0]:.1f}", flush=True)
        print(line(name, "base", solve(warm_model, c)), flush=True)
        for label, fw, fu in CHANGES:
            cc = dict(c)
            cc["load_N"] *= fw
            cc["entrainment_speed_m_s"] *= fu
            cc["sliding_speed_m_s"] *= fu
            cold = solve(cold_model, cc)
            print(line(name, label, cold), flush=True)
            warm = solve(warm_model.copy(), cc)
            print(line(name, label, warm), flush=True)
            rel = {k: warm[k] / cold[k] - 1 for k in ("central_film_m", "minimum_film_m", "friction_coefficient",
                                                        "max_temperature_rise_K")}
            print(f"{name} {label:10s} cold/warm: cycles {cold['cycles'] / max(warm['cycles'], 1):.2f}x, outer "
                  f"{cold['outer'] / max(warm['outer'], 1):.2f}x, cpu {cold['cpu'] / warm['cpu']:.2f}x, wall "
                  f"{cold['wall'] / warm['wall']:.2f}x; warm - cold: hc {rel['central_film_m']:+.1e}, hmin "
                  f"{rel['minimum_film_m']:+.1e}, mu {rel['friction_coefficient']:+.1e}, dT {rel['max_temperature_rise_K']:+.1e} "
                  f"(load average {os.getloadavg()[0]:.1f})", flush=True)


if __name__ == "__main__":
    models, only, _ = dh.arguments(sys.argv[1:], "mixed")
    main(models[0], only)
