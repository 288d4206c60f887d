"""The paper's studies on the double-helical set, each a function returning an xarray.Dataset.

Sweep points are independent tasks (top-level workers, picklable items) mapped over an executor."""
from __future__ import annotations

import numpy as np

from .. import model as tm
from . import contacts
from .coupling import amplitudes, couple
from .model import MESH_TYPES, build, parse_data
from .wear import FLANKS, WearState, wear_loop

AMPLITUDE_ATTRS = {
    "displacement_amplitude": ("m", "half the peak-to-peak DTE along the line of action (largest mesh of the type)"),
    "acceleration_amplitude": ("m/s^2", "half the peak-to-peak relative acceleration along the line of action"),
    "mean_force": ("N", "mean normal mesh force of one half-mesh"),
}


def AMPLITUDE_KEYS(data=None):
    """Names of the variables an operating-point sweep returns."""
    keys = [f"{n}_{k}" for n, _, _ in MESH_TYPES for k in AMPLITUDE_ATTRS]
    return keys + ["iterations", "final_residual", "mean_friction_coefficient", "mesh_frequency"]


def _contact(data, kind, sigma=None, mixed=None):
    return contacts.contact_model(data, kind, sigma, mixed)


def _operating_point(item):
    """Worker: (data text, source, speed, torque, contact kind, state) -> amplitudes and convergence."""
    text, source, speed, torque, kind, state = item
    data = parse_data(text, source)
    model = build(data, speed, torque)
    if state == "boundary":
        point = couple(data, model, None, fixed_mu=data.tribology["boundary_friction"])
    else:  # mixed: the case roughness; full film: mixed lubrication off and smooth surfaces
        sigma = 1e-9 if state == "full_film" else None
        point = couple(data, model, _contact(data, kind, sigma, mixed=False if state == "full_film" else None))
    return point_summary(point, model)


def point_summary(point, model) -> dict:
    """What a sweep reports of one coupled point: the amplitudes and the convergence (AMPLITUDE_KEYS)."""
    out = amplitudes(point.ds, model)
    out["iterations"] = len(point.history)
    out["final_residual"] = point.history[-1]["residual"]
    out["mean_friction_coefficient"] = float(np.mean([point.mu[n].mean() for n, _, _ in MESH_TYPES]))
    out["mesh_frequency"] = model.mesh_frequency
    return out


def _stack(results, dim, values, attrs):
    import xarray as xr

    data = {}
    for key in results[0]:
        v = np.array([r[key] for r in results])
        base = next((a for a in AMPLITUDE_ATTRS if key.endswith(a)), None)
        units, meaning = AMPLITUDE_ATTRS[base] if base else ("1" if "iter" in key or "coeff" in key or "resid" in key else "Hz", key)
        data[key] = ((dim,), v, {"units": units, "long_name": meaning})
    return xr.Dataset(data, coords={dim: (dim, np.asarray(values), attrs)})


def operating_points(data, kind, pairs, executor, progress=None, state="mixed") -> list:
    """point_summary of each (speed [rad/s], torque [N m]) pair, coupled on the executor."""
    items = [(data.text, data.source_name, float(s), float(t), kind, state) for s, t in pairs]
    return executor.map(_operating_point, items, progress)


def stack_sweep(results, speeds, torques, dim="speed"):
    """The point summaries of a sweep as a Dataset along `dim` ("speed" or "torque")."""
    values, attrs = (speeds, {"units": "rad/s", "long_name": "input (sun) speed"}) if dim == "speed" else (
        torques, {"units": "N m", "long_name": "input torque"})
    return _stack(results, dim, values, attrs)


def operating_sweep(data, kind, speeds, torques, executor, progress=None, state="mixed", dim="speed"):
    """Amplitudes over paired (speed, torque) operating points, stacked along `dim`."""
    results = operating_points(data, kind, list(zip(speeds, torques)), executor, progress, state)
    return stack_sweep(results, speeds, torques, dim)


def lubrication_states(data, kind, speeds, executor, progress=None):
    """Amplitudes in the boundary, mixed and full-film states over speeds (nominal torque)."""
    import xarray as xr

    states = ["boundary", "mixed", "full_film"]
    parts = [operating_sweep(data, kind, speeds, [data.nominal.input_torque] * len(speeds), executor, progress,
                             state=s) for s in states]
    ds = xr.concat(parts, dim="lubrication")
    return ds.rename({v: f"lubrication_{v}" for v in ds.data_vars}).rename(speed="lubrication_speed").assign_coords(
        lubrication=states)


def coupled_point_dataset(data, point, prefix="point"):
    """Path quantities of a coupled point (per mesh type along its positions) and the iteration history."""
    import xarray as xr

    vars_, coords = {}, {}
    for n, _, _ in MESH_TYPES:
        pos = f"{n}_position"
        coords[pos] = (pos, point.x[n], {"units": "m", "long_name": f"position on the {n} path of contact"})
        vars_[f"{n}_line_load"] = ((pos,), point.loads[n]["q_mean"].mean(axis=0), {"units": "N/m"})
        vars_[f"{n}_friction_coefficient"] = ((pos,), point.mu[n], {"units": "1"})
        vars_[f"{n}_thermal_deviation"] = ((pos,), point.thermal_deviation[n], {"units": "m"})
        res = point.contacts.get(n)
        if res is not None:
            for key, out in (("central_film_m", "central_film"), ("minimum_film_m", "minimum_film"),
                             ("lambda", "lambda"), ("max_pressure_Pa", "max_pressure"),
                             ("max_temperature_rise_K", "flash_temperature")):
                vars_[f"{n}_{out}"] = ((pos,), res[key].values, res[key].attrs)
            for key, out, unit in (("entrainment_speed_m_s", "entrainment_speed", "m/s"),
                                   ("sliding_speed_m_s", "sliding_speed", "m/s"), ("radius_x_m", "radius_x", "m")):
                vars_[f"{n}_{out}"] = ((pos,), point.conditions[n][key], {"units": unit})
    h = point.history
    coords["iteration"] = ("iteration", [r["iteration"] for r in h])
    vars_["convergence_residual"] = (("iteration",), [r["residual"] for r in h],
                                     {"units": "1", "long_name": "relative change of the mean dynamic line load"})
    vars_["iteration_seconds"] = (("iteration",), [r["seconds"] for r in h], {"units": "s"})
    vars_["iteration_mean_friction"] = (("iteration",), [r["mean_mu"] for r in h], {"units": "1"})
    vars_["iteration_friction_change"] = (
        ("iteration",), [r["friction_change"] for r in h],
        {"units": "1", "long_name": "largest relative difference between the friction used by the run and the "
                                    "contact model's at its loads"})
    ds = xr.Dataset(vars_, coords=coords)
    for k, v in amplitudes(point.ds, point.model).items():
        ds.attrs[f"{prefix}_{k}"] = v
    return ds


def analytical_comparison(data, point, threads: int = 0):
    """The analytical contact model at a coupled point's final loads and conditions, beside the point's own
    (numerical) results: {mesh}_analytical_{central_film, minimum_film, friction_coefficient, flash_temperature}
    and {mesh}_numerical_friction_coefficient along each path (the friction the model returned at those loads,
    where {mesh}_friction_coefficient is the relaxed one the last run used)."""
    import xarray as xr

    analytical = contacts.contact_model(data, "analytical")
    vars_ = {}
    for n, _, _ in MESH_TYPES:
        pos = f"{n}_position"
        res = contacts.evaluate(analytical, point.conditions[n], point.x[n], threads=threads)
        for key, out in (("central_film_m", "central_film"), ("minimum_film_m", "minimum_film"),
                         ("friction_coefficient", "friction_coefficient"),
                         ("max_temperature_rise_K", "flash_temperature")):
            vars_[f"{n}_analytical_{out}"] = ((pos,), res[key].values, res[key].attrs)
        own = point.contacts[n].friction_coefficient
        vars_[f"{n}_numerical_friction_coefficient"] = ((pos,), own.values, own.attrs)
    return xr.Dataset(vars_, coords={f"{n}_position": point.x[n] for n, _, _ in MESH_TYPES})


def wear_study(data, kind, progress=None):
    """Wear depth of every flank along its path after each update step and the amplitudes through the
    wear stages, at the nominal operating point."""
    import xarray as xr

    model = build(data)

    def couple_point(state, start_mu):
        sigma = state.roughness if state is not None else None
        return couple(data, model, _contact(data, kind, sigma), wear=state, start_mu=start_mu)

    state, records = wear_loop(data, model, couple_point, progress)
    coords = {"wear_step": np.arange(1, len(records) + 1)}
    vars_ = {
        "wear_cycles": (("wear_step",), [r["cycles"] for r in records], {"units": "1", "long_name": "sun revolutions"}),
        "wear_stage": (("wear_step",), [r["stage"] for r in records]),
        "wear_roughness": (("wear_step",), [r["roughness"] for r in records], {"units": "m"}),
    }
    for n, _, _ in MESH_TYPES:
        coords[f"{n}_position"] = state.x[n]
        for key in ("displacement_amplitude", "acceleration_amplitude"):
            vars_[f"wear_{n}_{key}"] = (("wear_step",), [amplitudes(r["point"].ds, model)[f"{n}_{key}"] for r in records],
                                        {"units": AMPLITUDE_ATTRS[key][0], "long_name": AMPLITUDE_ATTRS[key][1]})
    for flank, path, _ in FLANKS:
        vars_[f"wear_depth_{flank}"] = (("wear_step", f"{path}_position"), np.array([r["depth"][flank] for r in records]),
                                        {"units": "m", "long_name": f"Archard wear depth of the {flank} flank"})
        vars_[f"wear_member_cycles_{flank}"] = (("wear_step",), [r["member_cycles"][flank] for r in records],
                                                {"units": "1", "long_name": "contact passes of one flank point"})
    return xr.Dataset(vars_, coords=coords)


def modes_study(data, speeds):
    """The set's natural frequencies and the mesh frequencies of the speed sweep (Campbell-type data)."""
    import xarray as xr

    model = build(data)
    modes = tm.modes(model)
    fm_per_speed = model.mesh_frequency / model.speeds[0]
    return xr.Dataset({
        "natural_frequency": (("mode",), modes.frequency.values, {"units": "Hz"}),
        "mode_multiplicity": (("mode",), modes.multiplicity.values),
        "sweep_mesh_frequency": (("speed",), fm_per_speed * np.asarray(speeds), {"units": "Hz"}),
    }, coords={"mode": modes.mode.values, "speed": ("speed", np.asarray(speeds), {"units": "rad/s"})})
