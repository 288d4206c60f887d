"""The whole double-helical study as one Dataset: the coupled nominal point, the speed and torque sweeps,
the wear stages, the lubrication states, the modes and the contact maps at the most loaded position."""
from __future__ import annotations

import numpy as np

from .. import __version__, _core
from ..executor import SerialExecutor
from . import contacts, studies
from .coupling import couple
from .model import MESH_TYPES, build

#: Which contact model each study uses: the nominal point uses the data's (tribology.contact_model); the
#: many-run studies use the analytical model, the fast option (a documented choice of this configuration).
FAST = "analytical"

#: Relative change allowed to the amplitudes when the output resolution doubles (they come from the dense
#: output; tests/python/test_double_helical_engine.py checks it).
AMPLITUDE_TOLERANCE = _core.double_helical_amplitude_tolerance


def count_tasks(data, lubrication_speeds: int) -> int:
    w = data.wear
    steps = int(np.ceil(w["total_cycles"] / w["update_cycles"])) if w["enabled"] else 0
    return 1 + len(data.sweep_speeds) + len(data.sweep_torques) + steps + 3 * lubrication_speeds + 1


def run_study(data, executor=None, progress=None, lubrication_speeds: int = 3, maps: bool = True):
    """Run every study of the data; progress(n) counts finished tasks (count_tasks gives the total)."""
    import xarray as xr

    executor = executor or SerialExecutor()
    tick = progress or (lambda n: None)
    point, parts = point_and_sweeps(data, executor, tick)
    speeds = np.asarray(data.sweep_speeds)
    if data.wear["enabled"]:
        parts.append(studies.wear_study(data, FAST, tick))
    pick = np.unique(np.linspace(0, len(speeds) - 1, lubrication_speeds).round().astype(int))
    parts.append(studies.lubrication_states(data, FAST, speeds[pick], executor, tick))
    parts.append(studies.modes_study(data, speeds).rename(speed="modes_speed"))
    if maps and data.tribology["contact_maps"]:
        parts.append(contact_maps(data, point))
    tick(1)
    ds = xr.merge(parts, compat="override", combine_attrs="drop_conflicts")
    ds.attrs.update(study_attributes(data))
    return ds


def point_and_sweeps(data, executor, tick):
    """The coupled nominal point (the data's contact model) and the speed and torque sweeps (FAST): the part
    of the study tribodyn-run also runs (same variables). Returns (the nominal CoupledPoint, [Datasets]).

    The sweep points (both sweeps) are one map over the executor (no worker waits for the other sweep). A
    sweep point at the nominal speed and torque is the nominal point itself when that is coupled with FAST
    too (the shipped speed sweep holds it): not run twice."""
    speeds = np.asarray(data.sweep_speeds)
    torques = np.asarray(data.sweep_torques)
    s0, t0 = data.nominal.input_speed, data.nominal.input_torque
    pairs = [(float(s), t0) for s in speeds] + [(s0, float(t)) for t in torques]
    same = _nominal_index(data, pairs)
    todo = [i for i in range(len(pairs)) if i != same]
    model = build(data)
    point = couple(data, model, contacts.contact_model(data))
    tick(1)
    computed = studies.operating_points(data, FAST, [pairs[i] for i in todo], executor, tick)
    results = dict(zip(todo, computed))
    if same is not None:
        results[same] = studies.point_summary(point, model)
        tick(1)
    ns = len(speeds)
    parts = [studies.coupled_point_dataset(data, point, prefix="nominal"),
             studies.stack_sweep([results[i] for i in range(ns)], speeds, None)
             .rename({v: f"speed_sweep_{v}" for v in studies.AMPLITUDE_KEYS(data)}),
             studies.stack_sweep([results[ns + i] for i in range(len(torques))], None, torques, dim="torque")
             .rename({v: f"torque_sweep_{v}" for v in studies.AMPLITUDE_KEYS(data)})]
    return point, parts


def _nominal_index(data, pairs):
    """Index of the first (speed, torque) pair equal to the nominal operating point (relative 1e-12) when the
    nominal point is coupled with FAST, else None."""
    if data.tribology["contact_model"] != FAST:
        return None
    s0, t0 = data.nominal.input_speed, data.nominal.input_torque

    def same(a, b):
        return abs(a - b) <= 1e-12 * max(abs(a), abs(b))

    return next((i for i, (s, t) in enumerate(pairs) if same(s, s0) and same(t, t0)), None)


def study_attributes(data) -> dict:
    """The results' global attributes (both front ends write them)."""
    return {
        "study": "double_helical_planetary", "title": data.title, "case_source": data.source_name,
        "case": data.text, "tribodyn_version": __version__,
        "nominal_contact_model": data.tribology["contact_model"], "sweep_contact_model": FAST,
        "coupling_tolerance": data.tribology["load_tolerance"],
        "nominal_input_torque_N_m": data.nominal.input_torque, "nominal_input_speed_rad_s": data.nominal.input_speed,
        "amplitude_definition": "half the peak-to-peak over the record of the largest mesh of each type "
                                "(extremes from the integrator's dense output)",
        "amplitude_tolerance": AMPLITUDE_TOLERANCE,
        "samples_per_mesh_cycle": data.simulation["samples_per_cycle"],
    }


def contact_maps(data, point):
    """Pressure, film and temperature fields of the numerical EHL solve at the most loaded sampled position
    of the nominal point (dims map_y, map_x)."""
    import xarray as xr

    from ..case import case_from_text
    from ..study import run

    best = max(((n, i) for n, _, _ in MESH_TYPES for i in range(point.x[n].size)),
               key=lambda ni: point.conditions[ni[0]]["load_N"][ni[1]])
    n, i = best
    c = point.conditions[n]
    text = contacts.ehl_case_text(data, data.roughness.sigma_m, data.tribology["mixed"])
    u = float(c["entrainment_speed_m_s"][i])
    case = case_from_text(text, f"{data.source_name} [most loaded contact]").replace({
        "contact.load": float(c["load_N"][i]), "contact.mean_speed": u,
        "contact.slide_roll_ratio": float(c["sliding_speed_m_s"][i]) / u,
        "contact.radius_x": float(c["radius_x_m"][i]), "contact.radius_y": float(c["radius_y_m"][i]),
        "contact.entrainment_angle_deg": float(np.degrees(c["entrainment_angle_rad"][i]))})
    ehl = run(case, progress=False)
    keep = {}
    for v in ehl.data_vars:
        if {"x", "y"} <= set(ehl[v].dims):
            keep[f"map_{v}"] = ehl[v].isel(point=0).rename(x="map_x", y="map_y")
    ds = xr.Dataset(keep)
    ds.attrs.update({"map_mesh_type": n, "map_position_m": float(point.x[n][i]), "map_load_N": float(c["load_N"][i])})
    # The solve's own scalars (films, grid-convergence estimate, residuals) so the maps state how converged they are.
    for v in ehl.data_vars:
        if ehl[v].dims == ("point",) and ehl[v].dtype.kind in "fi":
            ds.attrs[f"map_{v}"] = float(ehl[v].values[0])
    ds.attrs["map_grid"] = f"{ehl.sizes['x']} x {ehl.sizes['y']}"
    return ds
