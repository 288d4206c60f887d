"""The coupled iteration of one operating point: dynamics -> tooth-pair loads along each path -> contact
model at the sampled positions -> friction coefficients and thermal profile deviation -> dynamics, until the
dynamic mesh load stops changing (relaxed fixed point). Non-convergence is a SolverError naming the
iteration and the residual; the history is kept either way."""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from .. import _core
from . import contacts
from .model import MESH_TYPES, run_record


@dataclass
class CoupledPoint:
    """A converged operating point: the model (friction and deviations set), the last dynamics record, and per
    mesh type the path positions, loads, contact conditions and contact results; the iteration history."""
    model: object
    ds: object
    x: dict
    loads: dict
    conditions: dict
    contacts: dict
    mu: dict
    thermal_deviation: dict
    history: list = field(default_factory=list)


def set_friction(model, mesh_type: str, x: np.ndarray, mu: np.ndarray) -> None:
    """mu(x) at the path positions -> every friction table of the mesh type (interpolated to its bins)."""
    _core.double_helical_set_friction(model, mesh_type, np.asarray(x, dtype=float), np.asarray(mu, dtype=float))


def set_deviation(model, mesh_type: str, x: np.ndarray, e: np.ndarray) -> None:
    """Profile deviation e(x) [m] (wear of both flanks - thermal expansion) on every mesh of the type."""
    _core.double_helical_set_deviation(model, mesh_type, np.asarray(x, dtype=float), np.asarray(e, dtype=float))


def thermal_deviation(data, conditions: dict, response) -> np.ndarray:
    """Thermal expansion of both flanks at each position as a negative profile deviation [m]: the flash
    temperature rise dT penetrates the steel to l = sqrt(kappa t_c) during the contact time t_c = 2 b / u_m
    (b the Hertz half-width of the line load); each flank grows by alpha dT l (a documented choice: the
    paper gives no formula; the bulk tooth temperature is not modelled)."""
    return _core.double_helical_thermal_deviation(
        data, conditions["radius_x_m"], conditions["entrainment_speed_m_s"], conditions["line_load_N_m"],
        np.asarray(response.max_temperature_rise_K.values, dtype=float))


def couple(data, model, contact, *, wear=None, start_mu: dict | None = None, fixed_mu: float | None = None,
           progress=None, tolerance: float | None = None, max_iterations: int | None = None,
           threads: int = 0) -> CoupledPoint:
    """Run the coupled iteration at the model's operating point.

    contact: a ContactModel (contacts.contact_model). wear: a wear.WearState whose flank depths enter the
    profile deviation and the contact: the gap of a numerical model as the profile itself, or the radii through
    its curvature (tribology.wear_gap; the analytical model: always the curvature). start_mu: friction per mesh type from a neighbouring solution
    (warm start); default: the analytical model at the loads of a frictionless run (the contact model itself
    if it is an AnalyticalPointContact: iteration 2 may then converge). fixed_mu: a constant
    coefficient (the boundary-lubrication state): one dynamics run, no iteration. progress(n): called per
    iteration. threads: C++ threads of the contact solves (0: all cores). Raises SolverError if the relative
    change of the mean dynamic line load along the paths stays
    above `tolerance` (data: tribology.load_tolerance) after `max_iterations`."""
    t = data.tribology
    tol = t["load_tolerance"] if tolerance is None else tolerance
    iterations = t["max_iterations"] if max_iterations is None else max_iterations
    names = [n for n, _, _ in MESH_TYPES]
    x = {n: contacts.positions(model, n, t["positions"]) for n in names}
    deviation = {n: np.zeros(x[n].size) for n in names}
    thermal = {n: np.zeros(x[n].size) for n in names}
    if fixed_mu is not None:
        mu = {n: np.full(x[n].size, fixed_mu) for n in names}
    elif start_mu is not None:
        mu = {n: np.asarray(start_mu[n], dtype=float) for n in names}
    else:
        mu = {n: np.zeros(x[n].size) for n in names}
    if wear is not None:
        deviation = wear.profile_deviation(x)
    history, previous, point = [], None, None
    analytical_start = fixed_mu is None and start_mu is None
    # An analytical contact model is its own start guess (iteration 2 then already runs on its friction).
    start = contact if isinstance(contact, _core.AnalyticalPointContact) else None
    for k in range(1, iterations + 1):
        started = time.perf_counter()
        for n in names:
            set_friction(model, n, x[n], mu[n])
            set_deviation(model, n, x[n], deviation[n] + thermal[n])
        ds = run_record(model, data)
        loads = {n: contacts.path_loads(ds, model, n, x[n]) for n in names}
        q = {n: loads[n]["q_mean"].mean(axis=0) for n in names}
        residual = (np.inf if previous is None else
                    max(float(np.max(np.abs(q[n] - previous[n])) / np.max(previous[n])) for n in names))
        conditions, results = {}, {}
        if fixed_mu is None:
            if analytical_start and k == 1 and start is None:
                model_k = contacts.contact_model(data, "analytical", wear.roughness if wear else None)
            else:
                model_k = contact
            # The worn flanks: the profile in a numerical gap (tribology.wear_gap), else its curvature in Rx.
            profile = wear is not None and contacts.uses_wear_profile(data, model_k)
            gaps = {}
            for n in names:
                curvature = wear.curvature(model, n, x[n]) if wear is not None and not profile else None
                conditions[n] = contacts.path_conditions(model, n, x[n], loads[n]["w_mean"].mean(axis=0),
                                                         t["ellipse_ratio"], curvature)
                conditions[n]["line_load_N_m"] = q[n]
                gaps[n] = wear.gap_profiles(model, n, x[n]) if profile else None
            results = contacts.evaluate_paths(data, model_k, conditions, x, threads=threads, gap_profiles=gaps)
        # How far the friction used in this run is from what the contact model returns at its loads (a
        # diagnostic: the iteration ends on the load change, which hardly depends on mu).
        friction_change = (np.nan if fixed_mu is not None else
                           max(float(np.max(np.abs(results[n].friction_coefficient.values - mu[n]))
                                     / max(float(np.max(np.abs(results[n].friction_coefficient.values))), 1e-300))
                               for n in names))
        history.append({"iteration": k, "residual": residual, "seconds": time.perf_counter() - started,
                        "friction_change": friction_change,
                        "mean_mu": float(np.mean([mu[n].mean() for n in names])),
                        "mean_line_load_N_m": float(np.mean([q[n].mean() for n in names]))})
        if progress:
            progress(1)
        point = CoupledPoint(model, ds, x, loads, conditions, results, mu, thermal, history)
        # Converged when the load stopped changing under friction that came from the contact model itself
        # (a start guess from another model does not count: the loads hardly depend on mu).
        from_model = not (analytical_start and (k == 1 or (k == 2 and start is None)))
        if fixed_mu is not None or (residual < tol and from_model):
            return point
        previous = q
        # No relaxation towards a start guess: while the run's friction was not the model's own (the analytical
        # start, and the first friction from the model after another model's guess) the new one is taken whole.
        omega = t["relaxation"] if from_model else 1.0
        for n in names:
            new = np.asarray(results[n].friction_coefficient.values)
            mu[n] = mu[n] + omega * (new - mu[n])
            thermal[n] = thermal_deviation(data, conditions[n], results[n])
    raise _core.SolverError(
        f"{data.source_name}: coupled iteration did not converge at input speed {model.speeds[0]:.4g} rad/s: "
        f"iteration {iterations}, relative load change {history[-1]['residual']:.3g} > tolerance {tol:g} "
        f"(history: {[round(h['residual'], 4) for h in history[1:]]})")


def amplitudes(ds, model) -> dict:
    """Vibration amplitudes along the lines of action: half the peak-to-peak of the DTE [m] and of the
    relative acceleration [m/s^2], the largest over the meshes of each type (sun_planet, ring_planet), and
    the mean force of one half-mesh [N]; from a run_record Dataset (extremes and means of the dense output)."""
    out = {}
    for n, attr, _ in MESH_TYPES:
        names = [m.name for planet in getattr(model, attr) for m in planet]
        r = ds.sel(mesh=names)
        out[f"{n}_displacement_amplitude"] = float(((r.mesh_dte_max - r.mesh_dte_min) / 2).max())
        out[f"{n}_acceleration_amplitude"] = float(((r.mesh_acceleration_max - r.mesh_acceleration_min) / 2).max())
        out[f"{n}_mean_force"] = float(r.mesh_force_mean.mean())
    return out
