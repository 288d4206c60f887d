"""Cold against path continuation for the numerical tooth contacts of one path (issue 10).

The coupled iteration's first numerical evaluation solves every position cold (docs/status.md, issue 10
"Numerical tooth contacts in the study": 1476 s of the nominal point's 1841 s): no stored state is within the
warm-start limits, which are set for the same contact in the next iteration. Path continuation solves the
positions of a path in order, each started from the previous position's converged state (the limits widened
so that the neighbour qualifies).

Conditions: the nominal point of cases/data/double_helical_planetary.toml coupled with the analytical model
(its final loads), the data's numerical model (thermal Ree-Eyring mixed, its grid). In one process, one
thread, one after the other: every position cold (warm start off), then the same positions in path order with
the continuation.

    python3 benchmarks/double_helical/bench_path_continuation.py [sun_planet|ring_planet] [first:last]
        > benchmarks/double_helical/results_path_continuation.txt
"""
from __future__ import annotations

import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))
from tribodyn import _core  # noqa: E402
from tribodyn.double_helical import contacts, coupling, model as dh_model  # noqa: E402

KEYS = ("load_N", "radius_x_m", "radius_y_m", "entrainment_speed_m_s", "sliding_speed_m_s", "entrainment_angle_rad")
# Wide enough for the neighbouring position of the 9 (its sliding changes by ~0.15-0.3 u_m, Rx by 3-15 %, the
# pair load by up to ~40 % near the ends of the path); the same contact in the next iteration stays the nearest.
CONTINUATION = {"load": 0.7, "radius": 0.4, "speed": 0.4, "sliding": 1.5}


def solve(model, c, i):
    t0, p0 = time.perf_counter(), time.process_time()
    try:
        r = model.solve(*(float(c[k][i]) for k in KEYS))
    except _core.SolverError as e:  # reported, and the position left out of the comparison
        print(f"# position {i}: SolverError after {time.perf_counter() - t0:.0f} s: {str(e)[:160]}", flush=True)
        return None
    return r | {"wall": time.perf_counter() - t0, "cpu": time.process_time() - p0}


def line(kind, i, x, c, r):
    return (f"{kind:12s} position {i} x {x * 1e3:6.2f} mm W {c['load_N'][i]:8.1f} N "
            f"{'warm' if r['warm_started'] else 'cold'} cycles {r['cycles_on_finest']:3d} outer {r['outer_iterations']:2d} "
            f"wall {r['wall']:7.1f} s cpu {r['cpu']:7.1f} s hc {r['central_film_m'] * 1e9:8.3f} nm "
            f"hmin {r['minimum_film_m'] * 1e9:8.3f} nm pmax {r['max_pressure_Pa'] / 1e9:.4f} GPa "
            f"mu {r['friction_coefficient']:.6f}")


def main(path="sun_planet", span=None):
    data = dh_model.load_data(str(ROOT / "cases" / "data" / "double_helical_planetary.toml"))
    m = dh_model.build(data)
    point = coupling.couple(data, m, contacts.contact_model(data, "analytical"))
    c, x = point.conditions[path], point.x[path]
    first, last = (0, x.size - 1) if span is None else map(int, span.split(":"))
    order = range(first, last + 1)
    print(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, load average "
          f"{' '.join(f'{v:.1f}' for v in os.getloadavg())}, {os.cpu_count()} cores; {path} positions "
          f"{first}..{last} of {x.size}; data's numerical model, one thread", flush=True)
    cold_model = contacts.contact_model(data, "numerical")
    cold_model.warm_start = False
    cold = {}
    for i in order:
        cold[i] = solve(cold_model, c, i)
        if cold[i]:
            print(line("cold", i, x[i], c, cold[i]), flush=True)
    cont_model = contacts.contact_model(data, "numerical")
    cont_model.warm_start_limits = CONTINUATION
    print(f"# continuation limits {cont_model.warm_start_limits}", flush=True)
    cont = {}
    for i in order:
        cont[i] = solve(cont_model, c, i)
        if cont[i]:
            print(line("continuation", i, x[i], c, cont[i]), flush=True)
    order = [i for i in order if cold[i] and cont[i]]
    total = {k: (sum(cold[i][k] for i in order), sum(cont[i][k] for i in order))
             for k in ("cycles_on_finest", "outer_iterations", "wall", "cpu")}
    print("# totals cold / continuation: " + ", ".join(f"{k} {a:.1f} / {b:.1f} (x{a / max(b, 1e-300):.2f})"
                                                      for k, (a, b) in total.items()))
    for k in ("central_film_m", "minimum_film_m", "max_pressure_Pa", "friction_coefficient"):
        diff = max(abs(cont[i][k] - cold[i][k]) / abs(cold[i][k]) for i in order)
        print(f"# largest relative difference continuation - cold, {k}: {diff:.2e}")
    print(f"# load average at the end {' '.join(f'{v:.1f}' for v in os.getloadavg())}")


if __name__ == "__main__":
    main(*sys.argv[1:])
