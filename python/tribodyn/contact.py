"""The engine's tribology interface from Python: one contact model, many positions of a path of contact.

Three models share one interface (``tribodyn._core.ContactModel``):

* ``LineContact`` — the planetary paper's analytical mixed-EHL line contact;
* ``AnalyticalPointContact`` — the hypoid paper's analytical point contact (Chittenden film);
* ``NumericalPointContact`` — the multigrid (thermal, non-Newtonian, mixed) EHL solver, configured by an
  ``[ehl]`` case file (:func:`numerical_point_contact`).

:func:`evaluate_path` runs a model at every sampled position (loads, radii, speeds from the dynamics) on C++
threads and returns an ``xarray.Dataset`` along a ``position`` dimension: the step of the coupled iteration
that turns the dynamics' loads into films and friction.
"""
from __future__ import annotations

import numpy as np
import xarray as xr

from . import _core
from ._core import AnalyticalPointContact, ContactModel, LineContact, NumericalPointContact

__all__ = ["AnalyticalPointContact", "ContactModel", "LineContact", "NumericalPointContact",
           "evaluate_path", "numerical_point_contact"]

_UNITS = {
    "central_film_m": ("m", "central film thickness"),
    "minimum_film_m": ("m", "minimum film thickness"),
    "lambda": ("1", "central film / composite roughness"),
    "max_pressure_Pa": ("Pa", "maximum pressure"),
    "friction_N": ("N", "friction force magnitude"),
    "friction_coefficient": ("1", "friction / load"),
    "asperity_load_share": ("1", "asperity load / load"),
    "power_loss_W": ("W", "friction x |u1 - u2|"),
    "max_temperature_rise_K": ("K", "largest temperature rise (thermal models; NaN otherwise)"),
}
_INPUT_UNITS = {"load_N": "N", "radius_x_m": "m", "radius_y_m": "m", "entrainment_speed_m_s": "m/s",
                "sliding_speed_m_s": "m/s", "entrainment_angle_rad": "rad", "face_width_m": "m"}


def numerical_point_contact(case_path: str) -> NumericalPointContact:
    """The numerical EHL model with the lubricant, solids, switches, grid and solver options of an
    ``[ehl]`` case file (its load, speeds and sweep are ignored: each position brings its own)."""
    return NumericalPointContact(_core.load_ehl_contact_case(str(case_path)))


def evaluate_path(model: ContactModel, *, load_N, radius_x_m, radius_y_m=np.inf, entrainment_speed_m_s,
                  sliding_speed_m_s=0.0, entrainment_angle_rad=0.0, face_width_m=0.0, threads: int = 0,
                  coords: dict | None = None, gap_profiles=None) -> xr.Dataset:
    """Evaluate ``model`` at every position (1-D arrays of one length; scalars are broadcast).

    Speeds in m/s: ``entrainment_speed_m_s`` is u_m = (u1 + u2)/2, ``sliding_speed_m_s`` is u1 - u2 (signed).
    ``coords`` may add coordinates along ``position`` (e.g. ``{"roll_angle_rad": angles}``). ``gap_profiles``
    (NumericalPointContact only): per position None or an ``(s_m, gap_m)`` pair, a gap change [m] along the Rx
    axis at s [m] from the Hertz centre in the entrainment's sense (e.g. a worn tooth profile). Raises
    ``tribodyn.InputError`` / ``tribodyn.SolverError`` naming the failing position.
    """
    inputs = {"load_N": load_N, "radius_x_m": radius_x_m, "radius_y_m": radius_y_m,
              "entrainment_speed_m_s": entrainment_speed_m_s, "sliding_speed_m_s": sliding_speed_m_s,
              "entrainment_angle_rad": entrainment_angle_rad, "face_width_m": face_width_m}
    arrays = {k: np.atleast_1d(np.asarray(v, dtype=float)) for k, v in inputs.items()}
    out = _core.evaluate_contact_path(model, threads=threads, gap_profiles=gap_profiles, **arrays)
    n = len(next(iter(out.values())))
    data = {k: ("position", v, {"units": _UNITS[k][0], "long_name": _UNITS[k][1]}) for k, v in out.items()}
    for k, v in arrays.items():
        data[k] = ("position", np.broadcast_to(v, (n,)).copy(), {"units": _INPUT_UNITS[k]})
    ds = xr.Dataset(data, coords={"position": np.arange(n)})
    for name, values in (coords or {}).items():
        ds = ds.assign_coords({name: ("position", np.asarray(values))})
    ds.attrs["contact_model"] = model.name
    return ds
