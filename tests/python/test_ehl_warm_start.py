"""Warm start of the numerical contact model from Python (_core.NumericalPointContact, docs/ehl.md "Warm start").

Reference: the same model with the warm start off (a cold FMG solve of the same conditions). Both stop on the
solver's own tests, which leave at most a quarter of the grid change (grid_change_central, ~2-5 % on the case's
grid) in the film each: 1 % allowed. The warm solve must also take fewer finest-grid cycles (the statistics).
"""
from pathlib import Path

import pytest

from tribodyn import _core, contact

BALL = str(Path(__file__).resolve().parents[2] / "cases" / "ehl_ball_on_disc.toml")


@pytest.fixture(scope="module")
def ball_case():
    return _core.load_ehl_contact_case(BALL)


def _film(model, load_N):
    ds = contact.evaluate_path(model, load_N=load_N, radius_x_m=19.05e-3, radius_y_m=19.05e-3,
                               entrainment_speed_m_s=2.5, sliding_speed_m_s=0.0, threads=1)
    return float(ds["central_film_m"][0])


def test_warm_start_equals_the_cold_solve_in_fewer_cycles_and_can_be_turned_off(ball_case):
    warm = contact.NumericalPointContact(ball_case)  # on by default
    cold = contact.NumericalPointContact(ball_case, warm_start=False)
    assert warm.warm_start and not cold.warm_start
    _film(warm, 500.0)  # 500 N: at 800 N (M 201) the warm point relaxation needs 7 cycles against the FMG's 2 (docs/ehl.md)
    branch = warm.copy()  # holds the 800 N state too
    hc_warm, hc_cold = _film(warm, 510.0), _film(cold, 510.0)  # +2 % load
    assert hc_warm == pytest.approx(hc_cold, rel=0.01)
    s = warm.warm_start_statistics
    assert (s["warm"], s["cold"], s["fallbacks"], s["stored"]) == (1, 1, 0, 1)
    assert 0 < s["warm_cycles"] < cold.warm_start_statistics["cold_cycles"]  # measured 1 against 2
    assert cold.warm_start_statistics["stored"] == 0
    assert branch.warm_start_statistics["warm"] == 0  # the copy is independent
    _film(branch, 800.0)  # 1.6x the load: outside the limits, solved cold
    assert branch.warm_start_statistics["cold"] == 2 and branch.warm_start_statistics["stored"] == 2
    branch.warm_start = False  # off: the states are dropped
    assert branch.warm_start_statistics["stored"] == 0
    warm.clear_warm_start()
    assert warm.warm_start_statistics["warm"] == 0 and warm.warm_start_statistics["stored"] == 0
