"""The double-helical coupled iteration with the numerical contact model, its warm start on and off (issue 13).

One process, alternating off / on twice: a converged point of tests/data/double_helical_short.toml (the
reduced data of tests/python/test_double_helical.py: 1/10 torque, Ry/Rx 10, 3 positions, thermal Ree-Eyring
mixed EHL on 3 levels x 16) by tribodyn.double_helical.coupling.couple with a fresh contact model; the
iteration 1 runs the analytical model, 2 and 3 the numerical one (cold / warm from iteration 2's states).

    python3 benchmarks/ehl/dh_coupled_warm_start.py > benchmarks/ehl/results_warm_start_coupled.txt
"""
from __future__ import annotations

import os
import sys
import time

import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "python"))
from tribodyn.double_helical import contacts, coupling, model as dh_model  # noqa: E402


def main():
    data = dh_model.load_data(os.path.join(ROOT, "tests", "data", "double_helical_short.toml"))
    print(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, reduced data, {os.cpu_count()} cores, "
          f"load average {os.getloadavg()[0]:.1f}", flush=True)
    for warm in (False, True, False, True):
        num = contacts.contact_model(data, "numerical")
        num.warm_start = warm
        t, c = time.perf_counter(), time.process_time()
        p = coupling.couple(data, dh_model.build(data), num)
        s = num.warm_start_statistics
        print(f"warm_start={warm}: {time.perf_counter() - t:.1f} s wall, {time.process_time() - c:.1f} s cpu, "
              f"{len(p.history)} iterations, per iteration {[round(h['seconds'], 1) for h in p.history]} s; solves "
              f"warm {s['warm']} cold {s['cold']}, finest-grid cycles warm {s['warm_cycles']} cold {s['cold_cycles']}, "
              f"outer iterations warm {s['warm_outer_iterations']} cold {s['cold_outer_iterations']}; mean mu "
              f"{np.mean([v.mean() for v in p.mu.values()]):.6f}; load average {os.getloadavg()[0]:.1f}", flush=True)


if __name__ == "__main__":
    main()
