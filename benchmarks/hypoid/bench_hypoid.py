"""Hypoid transient performance: CVODE (the study) against SciPy solve_ivp on the same right-hand side.

    PYTHONPATH=... python benchmarks/hypoid/bench_hypoid.py [--window 0.2] [--full] [--cases ...]

For each case: the study's CVODE run over a window (and the full 10.5 s transient with --full), and
SciPy's solve_ivp (BDF and LSODA, same rtol and per-entry atol, finite-difference Jacobian) over the same
window from the same start state, in the same process; the DTE at the window's end is compared.
Writes benchmarks/hypoid/results.md (machine noted), keeping its hand-written "## Notes" section."""
from __future__ import annotations

import argparse
import os
import platform
import re
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

from tribodyn import _core

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent


def variant(name: str, duration: float) -> "_core.HypoidCase":
    path = ROOT / "cases" / f"{name}.toml"
    text = re.sub(r"^duration = [^#\n]*", f"duration = {duration} ", path.read_text(), flags=re.M)
    return _core.parse_hypoid_case(text, str(path))


def cpu() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--window", type=float, default=0.2, help="window for the SciPy comparison [s]")
    ap.add_argument("--full", action="store_true", help="also time the full transient with CVODE")
    ap.add_argument("--cases", nargs="*", default=["hypoid_complete", "hypoid_torsional", "hypoid_stiff_bearings"])
    a = ap.parse_args()
    load_start = os.getloadavg()[0]
    rows = []
    for name in a.cases:
        row = {"case": name}
        if a.full:
            c = _core.load_hypoid_case(str(ROOT / "cases" / f"{name}.toml"))
            t0, c0 = time.perf_counter(), time.process_time()
            r = _core.run_hypoid_case(c)
            row["full_s"] = time.perf_counter() - t0
            # CPU time of the (single-threaded) run: on a shared machine the wall time measures the load,
            # the CPU time what the run would take on an idle core.
            row["full_cpu_s"] = time.process_time() - c0
            row["full_duration"] = c.duration
            row["full_steps"] = int(r["integrator_steps"])
            row["full_rhs"] = int(r["rhs_evaluations"])
            row["full_restarts"] = int(r["restarts"])
        c = variant(name, a.window)
        t0 = time.perf_counter()
        r = _core.run_hypoid_case(c)
        row["cvode_s"] = time.perf_counter() - t0
        dte_cvode = float(r["dte"][-1])
        ode = _core.HypoidOde(c)
        y0 = ode.initial_state()
        atol = ode.absolute_tolerance()
        for method in ("BDF", "LSODA"):
            t0 = time.perf_counter()
            sol = solve_ivp(ode.rhs, (0.0, a.window), y0, method=method, rtol=1e-6, atol=atol)
            dt = time.perf_counter() - t0
            row[f"{method}_s"] = dt
            row[f"{method}_ok"] = bool(sol.success)
            row[f"{method}_nfev"] = int(sol.nfev)
            row[f"{method}_dte_diff_um"] = abs(ode.dte(a.window, sol.y[:, -1]) - dte_cvode) * 1e6
        rows.append(row)
        print(row, flush=True)
    lines = [
        "# Hypoid transient: CVODE vs SciPy solve_ivp (same RHS)", "",
        f"Machine: {cpu()}, {os.cpu_count()} cores (shared), Python {platform.python_version()}, "
        f"load average {load_start:.2f} at start, {os.getloadavg()[0]:.2f} at end. rtol 1e-6, atol 1e-12 m / 1e-9 m/s per length scale.",
        f"SciPy window: {a.window} s from the study's static start (friction feedback on). "
        "CVODE time includes building the model and the per-sample tribology output.", "",
        "| case | CVODE full transient: wall, CPU [s] | CVODE window [s] | BDF window [s] | LSODA window [s] | BDF / CVODE | LSODA / CVODE | DTE diff BDF, LSODA [µm] |",
        "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        full = (f"{r['full_s']:.1f}, CPU {r['full_cpu_s']:.2f} ({r['full_duration']} s, {r['full_steps']} steps, {r['full_rhs']} rhs, "
                f"{r['full_restarts']} restarts)"
            if "full_s" in r else "-")
        lines.append(f"| {r['case']} | {full} | {r['cvode_s']:.2f} | {r['BDF_s']:.2f} | {r['LSODA_s']:.2f} | "
                     f"{r['BDF_s'] / r['cvode_s']:.1f} | {r['LSODA_s'] / r['cvode_s']:.1f} | "
                     f"{r['BDF_dte_diff_um']:.1e}, {r['LSODA_dte_diff_um']:.1e} |")
    out = HERE / "results.md"
    old = out.read_text() if out.exists() else ""
    notes = old[old.index("\n## Notes"):] if "\n## Notes" in old else ""
    out.write_text("\n".join(lines) + "\n" + notes)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
