"""Archard tooth wear over update steps (the paper's c_k cycles per update), with wear stages.

Flanks: the sun's and the planet's (sun side) on the sun-planet path, the planet's (ring side) and the ring's
on the ring-planet path: in a planetary the two meshes load opposite flanks of the planet teeth. The depth
per pass at path position x is Archard's k q |u1 - u2| / |u_self| (wear/archard.hpp), q the mean line load
[N/m] there; each flank point passes the contact a number of times per sun revolution that follows from the
speeds relative to the carrier. Cycle counts of the data (update_cycles, stage ends) are sun revolutions.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import _core

FLANKS = (("sun", "sun_planet", 0), ("planet_sun_side", "sun_planet", 1),
          ("planet_ring_side", "ring_planet", 0), ("ring", "ring_planet", 1))


def passes_per_sun_revolution(model) -> dict:
    """Contact passes of one flank point of each member per absolute sun revolution."""
    ws, wr, wc = model.speeds
    n = len(model.sun_meshes)
    planet = abs(model.planet_speed - wc) / abs(ws)
    return {"sun": n * abs(ws - wc) / abs(ws), "planet_sun_side": planet, "planet_ring_side": planet,
            "ring": n * abs(wr - wc) / abs(ws)}


def stage_at(stages: list, cycles: float) -> tuple[int, dict]:
    for i, s in enumerate(stages):
        if cycles < s["end_cycles"] or i == len(stages) - 1:
            return i, s
    raise _core.InputError("wear stages: none given")


@dataclass
class WearState:
    """Accumulated wear of the four flanks at the sampled path positions, the sun cycles run, the roughness."""
    x: dict
    roughness: float
    cycles: float = 0.0
    flanks: dict = field(default_factory=dict)
    member_cycles: dict = field(default_factory=dict)

    @classmethod
    def new(cls, x: dict, roughness: float):
        flanks = {f: _core.FlankWear(list(x[path])) for f, path, _ in FLANKS}
        return cls(x=x, roughness=roughness, flanks=flanks, member_cycles={f: 0.0 for f, _, _ in FLANKS})

    def depth(self, flank: str) -> np.ndarray:
        return np.asarray(self.flanks[flank].depth)

    def profile_deviation(self, x: dict) -> dict:
        """Wear of both flanks of each path (positive = material removed) at the positions x."""
        out = {}
        for path in x:
            pair = [f for f, p, _ in FLANKS if p == path]
            out[path] = np.interp(x[path], self.x[path], self.depth(pair[0]) + self.depth(pair[1]))
        return out

    def _flank_table(self, path: str, x: np.ndarray):
        if not np.array_equal(np.asarray(x, dtype=float), np.asarray(self.x[path], dtype=float)):
            raise _core.InputError(f"wear state: the contact positions of {path} are not the wear table's")
        (_, first), (_, second) = sorted((surface, f) for f, p, surface in FLANKS if p == path)
        return self.x[path], self.depth(first), self.depth(second)

    def curvature(self, model, path: str, x: np.ndarray) -> np.ndarray:
        """Curvature [1/m] along the Rx axis of the worn flanks' gap at the positions x (the wear table's): the
        Rx correction 1/Rx' = 1/Rx + kappa of the curvature option and of the analytical model
        (studies/double_helical_wear_gap.hpp: the flank arc runs slower than the path, k_f = v / u_f)."""
        return _core.double_helical_wear_gap_curvature(model, path, *self._flank_table(path, x))

    def gap_profiles(self, model, path: str, x: np.ndarray) -> list:
        """The worn flanks' gap change along the Rx axis at each position x (the wear table's): per position
        None (no gap change) or (s_m, gap_m), the gap_profiles of contacts.evaluate."""
        return _core.double_helical_wear_gap_profiles(model, path, *self._flank_table(path, x))

    def step(self, point, model, stage: dict, sun_cycles: float) -> None:
        """Adds one update step of `sun_cycles` sun revolutions at the loads and speeds of a coupled point."""
        passes = passes_per_sun_revolution(model)
        for flank, path, surface in FLANKS:
            c = point.conditions[path]
            u = (c["surface_speed_1_m_s"], c["surface_speed_2_m_s"])
            q = np.asarray(c["line_load_N_m"])
            depth = [_core.archard_depth_per_pass(stage["archard_coefficient"], float(qi), float(us), float(uo))
                     for qi, us, uo in zip(q, u[surface], u[1 - surface])]
            self.flanks[flank].add_step(depth, passes[flank] * sun_cycles)
            self.member_cycles[flank] += passes[flank] * sun_cycles
        self.cycles += sun_cycles


def roughness_at(data, stages: list, cycles: float) -> float:
    """Composite roughness [m] at a sun cycle count: linear within a stage from the previous stage's final
    value (the new surfaces' for the first) to its own."""
    start, sigma0 = 0.0, data.roughness.sigma_m
    for s in stages:
        if cycles <= s["end_cycles"]:
            f = (cycles - start) / max(s["end_cycles"] - start, 1e-30)
            return sigma0 + f * (s["final_roughness"] - sigma0)
        start, sigma0 = s["end_cycles"], s["final_roughness"]
    return sigma0


def wear_loop(data, model, couple_point, progress=None):
    """Wear update steps to data.wear.total_cycles. couple_point(wear_state, start_mu) -> CoupledPoint runs
    the coupled iteration with the current profile and roughness (wear_state None: the new gears). Returns
    (final WearState, list of per-step records)."""
    w = data.wear
    stages = w["stages"]
    point = couple_point(None, None)
    state = WearState.new(point.x, roughness_at(data, stages, 0.0))
    records = []
    while state.cycles < w["total_cycles"] - 1e-9:
        dc = min(w["update_cycles"], w["total_cycles"] - state.cycles)
        i, stage = stage_at(stages, state.cycles)
        state.step(point, model, stage, dc)
        state.roughness = roughness_at(data, stages, state.cycles)
        point = couple_point(state, point.mu)
        records.append({"cycles": state.cycles, "stage": stage["name"], "roughness": state.roughness,
                        "point": point, "depth": {f: state.depth(f).copy() for f, _, _ in FLANKS},
                        "member_cycles": dict(state.member_cycles)})
        if progress:
            progress(1)
    return state, records
