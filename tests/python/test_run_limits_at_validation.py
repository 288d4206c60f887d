"""Validation checks what a run will need, before it runs (issue 14): each case below used to pass
`tribodyn validate` and then fail in the run with an internal message naming no file or key
(`quasi_static_efficiency: force and pinion speed expected > 0`), run out of memory (std::bad_alloc) or
hang. Now each is one line `file:line: key '...': ...` naming the key to change, from the one C++ reader
behind both front ends (tribodyn-run --validate gives the same lines: test_case_errors.py)."""
from __future__ import annotations

from pathlib import Path

import pytest

import tribodyn

ROOT = Path(__file__).resolve().parents[2]
HYPOID = ROOT / "tests" / "data" / "hypoid_short.toml"
PLANETARY = ROOT / "tests" / "data" / "planetary_short.toml"


def _hypoid(tmp_path: Path, old: str, new: str) -> Path:
    text = HYPOID.read_text().replace("../../cases/data/", str(ROOT / "cases" / "data") + "/")
    assert old in text, old
    path = tmp_path / "case.toml"
    path.write_text(text.replace(old, new, 1))
    return path


def _planetary(tmp_path: Path, old: str, new: str) -> Path:
    text = PLANETARY.read_text()
    assert old in text, old
    path = tmp_path / "case.toml"
    path.write_text(text.replace(old, new, 1))
    return path


def _one_line(path: Path) -> str:
    with pytest.raises(tribodyn.InputError) as e:
        tribodyn.validate(path)
    lines = str(e.value).splitlines()
    assert len(lines) == 1, lines
    assert lines[0].startswith(f"{path}:"), lines[0]
    return lines[0]


CASES = {
    # zero torque at t = 0 with friction feedback: the start's friction loss has no load (was an internal error)
    "zero start torque": ("hypoid", "initial_torque = 98.0", "initial_torque = 0.0",
                          ["key 'engine.initial_torque'", "expected > 0"]),
    # 30 s x 1 MHz = 3e7 samples > 1e7 (~4.8 GB; was std::bad_alloc at 5e7)
    "samples beyond the bound": ("hypoid", "duration = 0.05        # short: tests only\nsample_rate = 5000.0",
                                 "duration = 30.0\nsample_rate = 1000000.0",
                                 ["key 'simulation.sample_rate'", "3e+07 samples; at most 1e+07",
                                  "lower simulation.sample_rate or simulation.duration"]),
    # a subnormal initial speed was accepted by the range check (0, 100] and the run never ended
    "denormal initial speed": ("hypoid", "initial_speed = 8.33", "initial_speed = 5e-324",
                               ["key 'vehicle.initial_speed'", "out of range"]),
    # a subnormal where 0 is allowed: refused for every key
    "subnormal number": ("hypoid", "initial_speed = 8.33", "initial_speed = 8.33\ngradient = 1e-310",
                         ["key 'vehicle.gradient'", "subnormal"]),
    # 1e-9 s steps over 0.05 s: 5e7 steps of the nominal motion's table
    "nominal steps beyond the bound": ("hypoid", "[simulation]", "[simulation]\nnominal_step = 1e-9",
                                       ["key 'simulation.nominal_step'", "expected fewer than 1e7"]),
    # a choice list: each choice at most once; 10^6 entries (beyond 4 MiB now) used to hang both front ends
    "a mode twice": ("planetary", 'modes = ["electric", "engine"]', 'modes = ["electric", "engine", "electric"]',
                     ["key 'drive.modes'", 'entry "electric" is given twice']),
    "20 000 modes": ("planetary", 'modes = ["electric", "engine"]',
                        "modes = [" + ", ".join(['"electric"'] * 20_000) + "]",
                        ["key 'drive.modes'", "20000 entries; expected at most 10000"]),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_validation_names_the_key_a_run_would_fail_on(tmp_path, name):
    study, old, new, expected = CASES[name]
    path = (_hypoid if study == "hypoid" else _planetary)(tmp_path, old, new)
    line = _one_line(path)
    for part in expected:
        assert part in line, line


def test_the_bounds_leave_the_shipped_cases_valid():
    # The limit cases of the bounds are the shipped cases themselves (paper values): all still valid.
    for case in ("hypoid_complete.toml", "hypoid_torsional.toml", "hypoid_stiff_bearings.toml", "planetary_hev.toml"):
        tribodyn.validate(ROOT / "cases" / case)
