"""The short report a run ends with: the study's key results as a table and the warnings a user must know
(`tribodyn run` prints it, and tribodyn-run the same text from its results, cpp/app/summary.cpp;
``print(tribodyn.summary.report(ds))`` does the same for any results)."""
from __future__ import annotations

import warnings
from typing import List, Sequence, Tuple

import numpy as np
import xarray as xr

from . import analysis as an

# Evans-Johnson clamped share above which the friction of a mode is flagged (below, a few edge samples).
CLAMPED_WARNING_FRACTION = 0.05
# EHL: change of the central film from the next coarser grid above which a point is flagged (the solver's
# grid-convergence estimate; below 1 % the grid is not the largest uncertainty of a film).
GRID_CHANGE_WARNING_FRACTION = 0.01
# tribodyn-run prints the same text from the same results (cpp/app/summary.cpp keeps these in step).


def _table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(header)]
    line = lambda cells: "  ".join(c.ljust(w) for c, w in zip(cells, widths)).rstrip()
    return "\n".join([line(header), line(["-" * w for w in widths])] + [line(r) for r in rows])


def _num(x: float, scale: float, fmt: str) -> str:
    x = float(x)
    return "n/a" if not np.isfinite(x) else format(x * scale, fmt)


def planetary_summary(ds: xr.Dataset) -> Tuple[str, List[str]]:
    """Per mode and mesh: the largest DTE peak-to-peak, separation and back-flank impact speeds, lowest
    film; per mode the inefficiency at 20 and 100 km/h (analysis.summary_table of every mesh)."""
    rows, notes = [], []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")   # a missing spectrum only empties a column this table leaves out
        by_mesh = {str(m): an.summary_table(ds, mesh=str(m)) for m in ds["mesh"].values}
    for mesh, table in by_mesh.items():
        for r in table:
            rows.append([r["mode"], mesh,
                         f"{_num(r['dte_p2p_max'], 1e6, '.2f')} ({_num(r['dte_p2p_max_speed'], 3.6, '.0f')})",
                         an._fmt_ranges(r["separation_ranges"]), an._fmt_ranges(r["double_sided_ranges"]),
                         f"{_num(r['film_min'], 1e6, '.3f')} ({_num(r['film_min_speed'], 3.6, '.0f')})",
                         f"{_num(r['inefficiency_20kmh'], 100, '.2f')} / {_num(r['inefficiency_100kmh'], 100, '.2f')}"])
            if r["separation_ranges"]:
                notes.append(f"tooth separation on {mesh} ({r['mode']}) at {an._fmt_ranges(r['separation_ranges'])} km/h")
            if r["double_sided_ranges"]:
                notes.append(f"back-flank (double-sided) impacts on {mesh} ({r['mode']}) at "
                             f"{an._fmt_ranges(r['double_sided_ranges'])} km/h")
    if "viscous_clamped_fraction" in ds:
        for mode in ds["mode"].values:
            share = float(ds["viscous_clamped_fraction"].sel(mode=mode).mean(skipna=True))
            if share > CLAMPED_WARNING_FRACTION:
                notes.append(f"Evans-Johnson viscous friction clamped at zero in {share * 100:.0f} % of the "
                             f"{mode} samples (light loads, outside the regression's range: the largest "
                             "uncertainty of the friction; docs/planetary_model.md)")
    if "dte_max" in ds:
        failed = int(np.isnan(ds["dte_max"].values).any(axis=-1).sum())
        if failed:
            notes.append(f"{failed} point(s) have no results (NaN)")
    header = ["mode", "mesh", "max DTE p-p µm (km/h)", "separation km/h", "back-flank km/h",
              "min film µm (km/h)", "inefficiency 20/100 km/h %"]
    return _table(header, rows), notes


def hypoid_summary(ds: xr.Dataset) -> Tuple[str, List[str]]:
    """DTE, gear bearing force, lowest film and efficiency over the transient; separation flags."""
    dte = ds["dte"].values
    rows = [["DTE peak-to-peak", f"{_num(np.nanmax(dte) - np.nanmin(dte), 1e6, '.2f')} µm"],
            ["lowest film (pairs in contact)", f"{_num(np.nanmin(ds['film_minimum'].values), 1e6, '.3f')} µm"],
            ["mesh efficiency (mean, lowest)", f"{_num(np.nanmean(ds['efficiency'].values), 100, '.2f')} %, "
                                               f"{_num(np.nanmin(ds['efficiency'].values), 100, '.2f')} %"],
            ["friction power loss (mean)", f"{_num(np.nanmean(ds['total_power_loss'].values), 1, '.1f')} W"]]
    if ds.attrs.get("model_type") != "torsional" and "bearing_force" in ds:
        f = ds["bearing_force"].sel(dof="gear_x").values
        rows.insert(1, ["gear bearing force x (max |F|)", f"{_num(np.nanmax(np.abs(f)), 1, '.0f')} N"])
    notes = []
    if int(ds.attrs.get("teeth_separated", 0)):
        t = ds["time"].values[ds["dte"].values < 0]
        notes.append(f"teeth separated (DTE < 0) between t = {t.min():.3f} s and {t.max():.3f} s" if t.size
                     else "teeth separated (DTE < 0)")
    if int(ds.attrs.get("back_flank_contact", 0)):
        notes.append("back-flank contact (DTE < -backlash)")
    return _table(["result", "value"], rows), notes


def ehl_contact_summary(ds: xr.Dataset) -> Tuple[str, List[str]]:
    """Per point: load, speeds, solver films beside Hamrock-Dowson's, peak pressure, friction coefficient."""
    rows, notes = [], []
    for i in range(ds.sizes["point"]):
        p = ds.isel(point=i)
        rows.append([str(i), _num(p["normal_load"], 1, ".4g"), _num(p["mean_speed"], 1, ".3g"),
                     _num(p["slide_roll_ratio"], 1, ".3g"), _num(p["central_film"], 1e9, ".1f"),
                     _num(p["minimum_film"], 1e9, ".1f"), _num(p["hamrock_dowson_central_film"], 1e9, ".1f"),
                     _num(p["max_pressure"], 1e-9, ".3f"), _num(p["friction_coefficient"], 1, ".4f")])
        load, integral = float(p["normal_load"]), float(p["load_integral"])
        if load > 0 and abs(integral - load) > 1e-3 * load:
            notes.append(f"point {i}: pressure integral {integral:.5g} N differs from the load {load:.5g} N by "
                         f"{abs(integral - load) / load * 100:.2f} %")
        if float(p.get("asperity_load_share", 0.0)) > 0.5:
            notes.append(f"point {i}: asperities carry {float(p['asperity_load_share']) * 100:.0f} % of the load")
        change = abs(float(p.get("grid_change_central", 0.0)))
        if change > GRID_CHANGE_WARNING_FRACTION:
            notes.append(f"point {i}: the central film changed {change * 100:.1f} % from the next coarser grid "
                         "(grid-convergence estimate)")
    header = ["point", "load N", "u_m m/s", "SRR", "h_c nm", "h_min nm", "h_c HD nm", "p_max GPa", "μ"]
    return _table(header, rows), notes


_DH_TYPES = ("sun_planet", "ring_planet")


def double_helical_summary(ds: xr.Dataset) -> Tuple[str, List[str]]:
    """The coupled nominal point and every point of the speed and torque sweeps: the DTE and acceleration
    amplitudes of each mesh type (largest mesh of the type), the mean friction coefficient and the coupled
    iterations."""
    rows = []

    def row(label, speed, torque, amplitude, mu, iterations):
        rows.append([label, _num(speed, 1, ".5g"), _num(torque, 1, ".5g"),
                     *(_num(amplitude(t, "displacement_amplitude"), 1e6, ".3f") for t in _DH_TYPES),
                     *(_num(amplitude(t, "acceleration_amplitude"), 1, ".1f") for t in _DH_TYPES),
                     _num(mu, 1, ".4f"), str(int(iterations))])

    speed0 = ds.attrs.get("nominal_input_speed_rad_s", np.nan)
    torque0 = ds.attrs.get("nominal_input_torque_N_m", np.nan)
    if "iteration" in ds.dims:
        row("nominal", speed0, torque0, lambda t, k: ds.attrs.get(f"nominal_{t}_{k}", np.nan),
            ds["iteration_mean_friction"].values[-1], ds.sizes["iteration"])
    for dim, prefix in (("speed", "speed_sweep_"), ("torque", "torque_sweep_")):
        if dim not in ds.dims or f"{prefix}iterations" not in ds:
            continue
        for i in range(ds.sizes[dim]):
            x = float(ds[dim].values[i])
            row(f"{dim} sweep {i}", x if dim == "speed" else speed0, x if dim == "torque" else torque0,
                lambda t, k: ds[f"{prefix}{t}_{k}"].values[i], ds[f"{prefix}mean_friction_coefficient"].values[i],
                ds[f"{prefix}iterations"].values[i])
    header = ["point", "speed rad/s", "torque N m", "sun-planet DTE amp. µm", "ring-planet DTE amp. µm",
              "sun-planet acc. m/s²", "ring-planet acc. m/s²", "mean μ", "iterations"]
    return _table(header, rows), []


_SUMMARIES = {"planetary_hev": planetary_summary, "hypoid": hypoid_summary, "ehl_contact": ehl_contact_summary,
              "double_helical_planetary": double_helical_summary}


def report(ds: xr.Dataset) -> str:
    """The table of key results and the warnings of a results Dataset of any study ('' if unknown)."""
    make = _SUMMARIES.get(ds.attrs.get("study", "planetary_hev"))
    if make is None:
        return ""
    table, notes = make(ds)
    title = ds.attrs.get("title", "")
    lines = [f"summary{': ' + title if title else ''}", table]
    lines += [f"warning: {n}" for n in notes]
    return "\n".join(lines)
