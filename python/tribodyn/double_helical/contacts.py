"""Tooth pairs along each path of contact: their loads from the dynamics and their contact conditions.

A helical mesh's load is carried by its contact lines with a uniform load per unit line length
q = F / L(t) (the lumped stiffness is uniform per unit line length). A sampled path position x is crossed by
the lines covering it (several when eps_beta > 1, at other face widths); the tooth pair there is taken as the
elliptical point contact of the crowned teeth (Ry = ellipse_ratio Rx) carrying a line's load W = q l (l its
length in contact), averaged over the covering lines and the record. The loads and conditions are computed
in C++ (studies/double_helical_path.hpp), shared with tribodyn-run.
"""
from __future__ import annotations

import numpy as np

from .. import _core
from ..contact import evaluate_path
from .model import MESH_TYPES


def positions(model, mesh_type: str, count: int) -> np.ndarray:
    """`count` path positions [m], the centres of equal bins of the path of contact."""
    return _core.double_helical_positions(model, mesh_type, int(count))


def _meshes(model, mesh_type):
    attr = dict((n, a) for n, a, _ in MESH_TYPES)[mesh_type]
    return [m for planet in getattr(model, attr) for m in planet]


def path_loads(ds, model, mesh_type: str, x: np.ndarray) -> dict:
    """Mean and largest line load q [N/m] and pair load W [N] at path positions x over the record, for each
    mesh of the type (dims mesh, position) and their mean over the meshes (position)."""
    meshes = _meshes(model, mesh_type)
    per_mesh = [_core.double_helical_path_loads(mesh.path, ds.mesh_force.sel(mesh=mesh.name).values,
                                                ds.mesh_cycle.sel(mesh=mesh.name).values, np.asarray(x, dtype=float))
                for mesh in meshes]  # C++ (studies/double_helical_path.hpp)
    out = {k: np.stack([p[k] for p in per_mesh]) for k in ("q_mean", "q_max", "w_mean", "w_max")}
    return {"meshes": [m.name for m in meshes], **out}


def path_conditions(model, mesh_type: str, x: np.ndarray, load_N: np.ndarray, ellipse_ratio: float,
                    wear_curvature=None) -> dict:
    """Contact conditions of the tooth pairs at path positions x [m]: normal-plane radii (Rx from the
    transverse involute radii / cos(beta_b), corrected by the worn flanks' gap curvature [1/m] along the Rx
    axis when given: wear.WearState.curvature), entrainment and sliding speeds relative to the carrier,
    entrainment angle beta_b."""
    curvature = [] if wear_curvature is None else np.asarray(wear_curvature, dtype=float)
    return _core.double_helical_path_conditions(model, mesh_type, np.asarray(x, dtype=float),
                                                np.asarray(load_N, dtype=float), float(ellipse_ratio), curvature)


def ehl_case_text(data, roughness_m: float, mixed: bool) -> str:
    """An [ehl] case (study ehl_contact) with the study's lubricant, solids, switches and grid: the
    configuration of the numerical contact model (each position brings its own load, radii and speeds)."""
    lub, sol, t = data.lubricant, data.solid, data.tribology
    r = data.roughness
    solid = "\n".join(f"{k} = {getattr(sol, a)!r}" for k, a in (
        ("youngs_modulus", "youngs_modulus_Pa"), ("poisson_ratio", "poisson_ratio"), ("density", "density_kg_m3"),
        ("conductivity", "conductivity_W_mK"), ("heat_capacity", "heat_capacity_J_kgK")))
    surface = (f"[surface]\ncomposite_rms_roughness = {roughness_m!r}\nroughness_parameter = {r.roughness_parameter!r}\n"
               f"asperity_slope = {r.sigma_over_beta!r}\n") if mixed else ""
    return f"""schema = 1
study = "ehl_contact"
title = "double-helical tooth contact (from {data.source_name})"
[contact]
load = 1000.0
mean_speed = 5.0
slide_roll_ratio = 0.1
radius_x = 0.02
radius_y = {0.02 * t["ellipse_ratio"]!r}
[lubricant]
viscosity = {lub.viscosity_Pa_s!r}
pressure_viscosity = {lub.pressure_viscosity_per_Pa!r}
temperature_viscosity = {lub.temperature_viscosity_per_K!r}
temperature = {data.oil_temperature!r}
eyring_stress = {lub.eyring_stress_Pa!r}
conductivity = {lub.conductivity_W_mK!r}
heat_capacity = {lub.heat_capacity_J_kgK!r}
density = {lub.density_kg_m3!r}
pressure_shear_coefficient = {lub.pressure_shear_coefficient!r}
[solid_1]
{solid}
[solid_2]
{solid}
{surface}[model]
thermal = {_toml_bool(t["thermal"])}
non_newtonian = true
mixed = {_toml_bool(mixed)}
[grid]
levels = {t["ehl_levels"]}
coarse_intervals_x = {t["ehl_coarse_intervals_x"]}
inlet = {t["ehl_inlet"]!r}
outlet = {t["ehl_outlet"]!r}
side_margin = {t["ehl_side_margin"]!r}
min_coarse_intervals_minor_axis = {t["ehl_min_coarse_intervals_minor_axis"]!r}
min_fine_intervals_minor_axis = {t["ehl_min_fine_intervals_minor_axis"]!r}
size_by_minor_axis = {_toml_bool(t["ehl_size_by_minor_axis"])}
[solver]
relaxation = "{t["ehl_relaxation"]}"
adaptive_load_relaxation = {_toml_bool(t["ehl_adaptive_load_relaxation"])}
max_cycles_per_level = {t["ehl_max_cycles_per_level"]}
"""


def _toml_bool(value: bool) -> str:
    return "true" if value else "false"


def contact_model(data, kind: str | None = None, roughness_m: float | None = None, mixed: bool | None = None):
    """The study's tooth contact model: 'numerical' (multigrid thermal Ree-Eyring EHL, mixed where lambda is
    low) or 'analytical' (Chittenden film, Evans-Johnson + Greenwood-Tripp friction), at the given composite
    roughness [m] (default: the new surfaces')."""
    kind = kind or data.tribology["contact_model"]
    sigma = data.roughness.sigma_m if roughness_m is None else roughness_m
    if kind == "analytical":
        rough = _core.Roughness()
        rough.sigma_m, rough.roughness_parameter, rough.sigma_over_beta = (
            sigma, data.roughness.roughness_parameter, data.roughness.sigma_over_beta)
        return _core.AnalyticalPointContact(data.lubricant, data.solid, data.solid, rough,
                                            inlet_thermal_reduction=data.tribology["thermal"])
    if kind != "numerical":
        raise _core.InputError(f"contact model: expected 'numerical' or 'analytical', got {kind!r}")
    text = ehl_case_text(data, sigma, data.tribology["mixed"] if mixed is None else mixed)
    model = _core.NumericalPointContact(_core.parse_ehl_contact_case(text, f"{data.source_name} [tribology]"))
    if data.tribology["ehl_path_continuation"]:
        model.warm_start_limits = PATH_CONTINUATION_LIMITS
    return model


def uses_wear_profile(data, model) -> bool:
    """True when the worn flanks enter `model`'s gap as the profile itself (a numerical contact with
    tribology.wear_gap = "profile"); else as the curvature correction of Rx (the analytical model has no gap)."""
    mode = data.tribology["wear_gap"]
    if mode not in ("profile", "curvature"):
        raise _core.InputError(f"{data.source_name}: tribology.wear_gap: expected 'profile' or 'curvature', got {mode!r}")
    return mode == "profile" and isinstance(model, _core.NumericalPointContact)


# Warm-start limits of the path continuation (tribology.ehl_path_continuation): wide enough for the neighbouring
# position of a path (sliding ~0.15-0.3 u_m apart, Rx 3-15 %, the pair load up to ~40 % near the path's ends;
# benchmarks/double_helical/results_path_continuation.txt); the same contact in the next iteration stays nearer.
PATH_CONTINUATION_LIMITS = {"load": 0.7, "radius": 0.4, "speed": 0.4, "sliding": 1.5}


def path_continuation(data, model) -> bool:
    """True when the positions of each path are solved in order, each warm-started from the previous one
    (tribology.ehl_path_continuation; numerical models only)."""
    return bool(data.tribology["ehl_path_continuation"]) and isinstance(model, _core.NumericalPointContact)


def evaluate_paths(data, model, conditions: dict, x: dict, threads: int = 0, gap_profiles: dict | None = None) -> dict:
    """evaluate() for every path (dict by mesh type). With the path continuation the paths run side by side on
    their own threads (the C++ releases the GIL), each path's positions in order on one thread, so that each
    solve finds the previous position's state; otherwise one path after the other on `threads` C++ threads."""
    gaps = gap_profiles or {}
    if not path_continuation(data, model):
        return {n: evaluate(model, conditions[n], x[n], threads=threads, gap_profiles=gaps.get(n)) for n in conditions}
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=len(conditions)) as pool:
        futures = {n: pool.submit(evaluate, model, conditions[n], x[n], 1, gaps.get(n)) for n in conditions}
        return {n: f.result() for n, f in futures.items()}


def evaluate(model, conditions: dict, x: np.ndarray, threads: int = 0, gap_profiles=None):
    """Evaluate a contact model at every position (C++ threads): an xarray.Dataset along `position`.
    gap_profiles: the worn flanks' gap per position (wear.WearState.gap_profiles; numerical model only)."""
    keys = ("load_N", "radius_x_m", "radius_y_m", "entrainment_speed_m_s", "sliding_speed_m_s",
            "entrainment_angle_rad")
    return evaluate_path(model, threads=threads, coords={"path_position": x}, gap_profiles=gap_profiles,
                         **{k: conditions[k] for k in keys})
