"""The analytical-contact double-helical study (nominal point + every speed and torque of the data, issue 10's
"< 2 min" target) before and after the issue-10 speed-up, in this one process on this machine:

- tribodyn-run of the code before (--base-app, built from the parent commit) and after (--app), 2 threads, on
  the shipped data: wall times, their ratio, and every variable of the two results compared (largest
  relative difference per variable, against the study's stated tolerances);
- the Python path (tribodyn.double_helical.run.point_and_sweeps, the part of `tribodyn run
  cases/double_helical_planetary.py` with the sweeps) on 2 worker processes, with the current code;
- the load average before and after each run (the machine is shared).

    python benchmarks/double_helical/bench_study.py --base-app build/base/tribodyn-run \
        --app build/py/tribodyn-run [--base-probe P0 --probe P1] [--python] [--quick] \
        > benchmarks/double_helical/results_study.txt
    (P0, P1: benchmarks/double_helical/dynamics_probe.cpp built against the two libraries, see its header)
"""
from __future__ import annotations

import argparse
import os
import platform
import resource
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
# Differ by design between two runs: wall times and who wrote the file.
SKIP = {"iteration_seconds"}


def load() -> str:
    return "/".join(f"{x:.1f}" for x in os.getloadavg())


def child_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run(cmd: list[str]):
    """(wall [s], CPU of the child [s], load before, load after, stdout)."""
    before, cpu, t = load(), child_cpu(), time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True)
    wall, cpu = time.perf_counter() - t, child_cpu() - cpu
    if r.returncode != 0:
        raise SystemExit(f"{cmd[0]}: exit {r.returncode}: {r.stderr.strip()}")
    return wall, cpu, before, load(), r.stdout


def run_app(app: str, case: Path, out: Path, threads: int):
    return run([app, str(case), "-o", str(out), "--quiet", "--threads", str(threads)])


def compare(a_path: Path, b_path: Path) -> list[tuple[str, float, str]]:
    """Largest relative difference of every numeric variable and float attribute (relative to the largest
    |value| of it; NaN where both are NaN, and equal infinities, count as equal), and where it is."""
    import xarray as xr

    out = []
    with xr.open_dataset(a_path) as a, xr.open_dataset(b_path) as b:
        assert set(a.variables) == set(b.variables), set(a.variables) ^ set(b.variables)
        for name in sorted(a.variables):
            if name in SKIP or a[name].dtype.kind not in "fiu":
                continue
            x, y = a[name].values.astype(float).ravel(), b[name].values.astype(float).ravel()
            both_nan = np.isnan(x) & np.isnan(y)
            with np.errstate(invalid="ignore"):  # inf - inf (the first iteration's residual): equal below
                d = np.where(both_nan | (x == y), 0.0, np.abs(x - y))
            scale = max(float(np.nanmax(np.abs(np.where(both_nan, 0.0, x)))), 1e-300)
            k = int(np.nanargmax(d)) if d.size else 0
            out.append((name, float(d[k]) / scale if d.size else 0.0, f"index {k}"))
        for key, v in a.attrs.items():
            if isinstance(v, (float, np.floating)):
                out.append((f"attribute {key}", abs(float(b.attrs[key]) - float(v)) / max(abs(float(v)), 1e-300), ""))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--base-app", default=str(ROOT / "build" / "base" / "tribodyn-run"))
    ap.add_argument("--app", default=str(ROOT / "build" / "py" / "tribodyn-run"))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--base-probe", help="dynamics_probe built against the parent commit's library")
    ap.add_argument("--probe", help="dynamics_probe built against this library")
    ap.add_argument("--python", action="store_true", help="also time the Python path (current code)")
    ap.add_argument("--quick", action="store_true", help="tests/data/double_helical_short.toml (analytical)")
    args = ap.parse_args()
    path = ROOT / ("tests/data/double_helical_short.toml" if args.quick else "cases/data/double_helical_planetary.toml")
    text = path.read_text()
    if args.quick:
        from tribodyn.case_edit import edit_text
        text = edit_text(text, {"tribology.contact_model": "analytical"}, str(path))
    print(f"# {path.name}; {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; load average (1/5/15 min) at start {load()}")
    with tempfile.TemporaryDirectory() as tmp:
        case = Path(tmp) / "data.toml"
        case.write_text(text)
        base_out, new_out = Path(tmp) / "base.nc", Path(tmp) / "new.nc"
        for label, probe in (("before", args.base_probe), ("after", args.probe)):
            if probe and Path(probe).exists():
                wall, cpu, l0, l1, out = run([probe, str(case)])
                steps = next((ln for ln in out.splitlines() if ln.startswith("last run")), "")
                print(f"one coupled point (dynamics_probe, 2 runs, 1 thread) {label}: {wall:.2f} s wall, {cpu:.2f} s CPU "
                      f"(load {l0} -> {l1}); {steps}")
        t_base, c_base, l0, l1, _ = run_app(args.base_app, case, base_out, args.threads)
        print(f"tribodyn-run before (parent commit), --threads {args.threads}: {t_base:.1f} s wall, {c_base:.1f} s CPU "
              f"(load {l0} -> {l1})")
        t_new, c_new, l0, l1, _ = run_app(args.app, case, new_out, args.threads)
        print(f"tribodyn-run after, --threads {args.threads}: {t_new:.1f} s wall, {c_new:.1f} s CPU (load {l0} -> {l1}); "
              f"x{t_base / t_new:.2f} wall, x{c_base / c_new:.2f} CPU against before")
        diffs = compare(base_out, new_out)
        worst = max(diffs, key=lambda d: d[1])
        print(f"results after vs before: {len(diffs)} numeric variables and attributes, largest relative "
              f"difference {worst[1]:.2e} ({worst[0]}); the others that differ:")
        for name, d, where in diffs:
            if d > 0:
                print(f"  {name}: {d:.2e} {where}")
    if args.python:
        from tribodyn.double_helical import model as dh_model, run as dh_run
        from tribodyn.executor import ProcessExecutor

        data = dh_model.parse_data(text, str(path))
        ex = ProcessExecutor(args.threads)
        before, cpu = load(), child_cpu() + sum(resource.getrusage(resource.RUSAGE_SELF)[:2])
        t = time.perf_counter()
        dh_run.point_and_sweeps(data, ex, lambda n: None)
        t_py = time.perf_counter() - t
        cpu = child_cpu() + sum(resource.getrusage(resource.RUSAGE_SELF)[:2]) - cpu
        print(f"Python path (point_and_sweeps), {args.threads} worker processes, after: {t_py:.1f} s wall, "
              f"{cpu:.1f} s CPU (this process and its workers; load {before} -> {load()})")


if __name__ == "__main__":
    main()
