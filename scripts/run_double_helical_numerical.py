"""Runs the double-helical nominal operating point coupled with the NUMERICAL tooth contact (multigrid thermal
Ree-Eyring EHL, mixed where lambda is low) on the data's EHL grid, beside the analytical model at the same
loads, and the contact maps at the most loaded position. Writes a results file and its figures
(docs/validation_double_helical.md, "Numerical tooth contacts").

The shipped study (scripts/run_double_helical_study.py) runs the nominal point with the analytical model
because this costs ~18 thermal solves per coupled iteration (docs/double_helical.md, benchmarks/double_helical).

    python3 scripts/run_double_helical_numerical.py [-o results/double_helical_numerical.nc]
            [--figures docs/figures/double_helical/numerical] [--threads 2]
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

import tribodyn
from tribodyn.case_edit import edit_text
from tribodyn.double_helical import build, contacts, couple, parse_data
from tribodyn.double_helical.plots import plot_all
from tribodyn.double_helical.run import contact_maps, study_attributes
from tribodyn.double_helical.studies import analytical_comparison, coupled_point_dataset

ROOT = Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=str(ROOT / "cases/data/double_helical_planetary.toml"))
    ap.add_argument("-o", "--output", default=str(ROOT / "results/double_helical_numerical.nc"))
    ap.add_argument("--figures", default=str(ROOT / "docs/figures/double_helical/numerical"))
    ap.add_argument("--threads", type=int, default=2, help="C++ threads of the contact solves")
    args = ap.parse_args()
    path = Path(args.data)
    where = f"{path} (tribology.contact_model = numerical)"
    text = edit_text(path.read_text(), {"tribology.contact_model": "numerical"}, where)
    data = parse_data(text, where)
    started = time.perf_counter()
    done = []

    def tick(n):
        done.append(n)
        print(f"  coupled iteration {len(done)} done after {time.perf_counter() - started:.0f} s", flush=True)

    contact = contacts.contact_model(data)
    point = couple(data, build(data), contact, progress=tick, threads=args.threads)
    ds = coupled_point_dataset(data, point, prefix="nominal")
    # The analytical model at the same final loads and conditions: the numerical / analytical comparison.
    ds = ds.merge(analytical_comparison(data, point, threads=args.threads))
    maps = contact_maps(data, point)
    ds = ds.merge(maps, combine_attrs="no_conflicts")
    ds.attrs.update(study_attributes(data))
    ds.attrs["wall_time_s"] = time.perf_counter() - started
    ds.attrs["contact_threads"] = args.threads
    # Warm starts of the contact solves (each from the same position's converged state of the last iteration).
    for k, v in getattr(contact, "warm_start_statistics", {}).items():
        ds.attrs[f"warm_start_{k}"] = v
    Path(args.output).parent.mkdir(parents=True, exist_ok=True)
    tribodyn.save(ds, args.output)
    print(args.output)
    for p in plot_all(ds, args.figures):
        print(p)
    print(f"wall time {ds.attrs['wall_time_s']:.0f} s; iterations {ds.sizes['iteration']}, "
          f"residuals {np.round(ds.convergence_residual.values[1:], 5)}")


if __name__ == "__main__":
    main()
