"""Interrupts of `run` in both front ends (issue 14; the sweep's are in test_sweep_cli.py).

Ctrl-C during a hypoid transient takes effect at the next progress report of the C++ run (about every 1 %
of it), not when the run ends: `tribodyn run` exits 130 (KeyboardInterrupt), `tribodyn-run` 130, within
seconds, no results file written. Before issue 14 the Python front end went on to the end of the
transient. SIGTERM to `tribodyn run` of a planetary sweep stops its pool workers with it (exit 143)."""
from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import psutil
import pytest

import tribodyn

ROOT = Path(__file__).resolve().parents[2]
# The child processes import the tribodyn this test imported (the installed package in CI, the checkout's
# python/ with its built extension in a dev build), whatever the working directory.
SAME_TRIBODYN = dict(os.environ, PYTHONPATH=str(Path(tribodyn.__file__).resolve().parents[1]))
HYPOID = ROOT / "tests" / "data" / "hypoid_short.toml"
PLANETARY = ROOT / "tests" / "data" / "planetary_short.toml"

# A 30 s transient takes ~30 s of CPU in one thread (1 s per simulated second, measured here; tribodyn-run's
# progress line comes every 5 %). The signal comes once the transient is under way: tribodyn-run's progress
# line says SIGNAL_AT_PERCENT is done; `tribodyn run` (no progress inside a point) has used SIGNAL_AT_CPU_S
# of CPU (start-up, parsing and the static start take ~3 s). The run must then end within STOP_S of wall
# time: less than the >= 20 s of CPU (so of wall time) the rest of the transient needs, so an interrupt
# that took effect only when the run ends fails the test.
DURATION_S = 30.0
SIGNAL_AT_PERCENT = 10
SIGNAL_AT_CPU_S = 6.0
STOP_S = 10.0


def _long_hypoid_case(tmp_path: Path) -> Path:
    case = tmp_path / "long.toml"
    case.write_text(HYPOID.read_text()
                    .replace("../../cases/data/", str(ROOT / "cases" / "data") + "/")
                    .replace("duration = 0.05 ", f"duration = {DURATION_S} "))
    assert f"duration = {DURATION_S}" in case.read_text()
    return case


def _wait_for_progress_line(p: subprocess.Popen) -> str:
    seen = []
    for line in p.stderr:   # ends when the process does (then the assertion below fails)
        seen.append(line)
        m = re.match(r"hypoid transient: (\d+) %", line)
        if m and int(m.group(1)) >= SIGNAL_AT_PERCENT:
            break
    return "".join(seen)


def _wait_for_cpu(p: subprocess.Popen) -> str:
    proc = psutil.Process(p.pid)
    deadline = time.monotonic() + 120
    while p.poll() is None and time.monotonic() < deadline and sum(proc.cpu_times()[:2]) < SIGNAL_AT_CPU_S:
        time.sleep(0.1)
    return ""


def _interrupt_during_run(cmd: list[str], sig: int, wait) -> tuple[int, str]:
    """Runs cmd, sends sig once wait(process) returns; returns (exit code, stderr) and fails unless it ends
    within STOP_S of the signal."""
    p = subprocess.Popen(cmd, stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True, env=SAME_TRIBODYN,
                         start_new_session=True)
    seen = wait(p)
    assert p.poll() is None, "the run ended before the signal\n" + seen[-800:]
    sent = time.monotonic()
    os.kill(p.pid, sig)
    try:
        err = p.communicate(timeout=STOP_S)[1]
    except subprocess.TimeoutExpired:
        p.kill()
        p.communicate()
        pytest.fail(f"still running {STOP_S} s after the signal")
    assert time.monotonic() - sent < STOP_S
    assert "100 %" not in err, "the transient ran to its end after the signal:\n" + err[-800:]
    return p.returncode, seen + err


def test_ctrl_c_stops_a_hypoid_transient_in_tribodyn_run_python(tmp_path):
    out = tmp_path / "r.nc"
    # one point: it runs inline in this process (not in a pool worker), where Ctrl-C arrives
    cmd = [sys.executable, "-m", "tribodyn.cli", "run", str(_long_hypoid_case(tmp_path)), "-o", str(out)]
    code, err = _interrupt_during_run(cmd, signal.SIGINT, _wait_for_cpu)
    assert code == 130, err[-800:]
    assert "interrupted" in err and not out.exists() and not list(tmp_path.glob("*.partial"))


def test_ctrl_c_stops_a_hypoid_transient_in_tribodyn_run_cpp(tmp_path, app):
    out = tmp_path / "r.nc"
    code, err = _interrupt_during_run([app, str(_long_hypoid_case(tmp_path)), "-o", str(out)], signal.SIGINT,
                                      _wait_for_progress_line)
    assert code == 130, err[-800:]
    assert "interrupted (SIGINT); no results file was written" in err and not out.exists()
    assert not list(tmp_path.glob("*.partial"))


def test_sigterm_to_tribodyn_run_stops_its_pool_workers(tmp_path):
    case = tmp_path / "p.toml"   # several points, so the pool has work when the signal comes
    case.write_text(PLANETARY.read_text())
    cmd = [sys.executable, "-m", "tribodyn.cli", "run", str(case), "-o", str(tmp_path / "r.nc"), "-j", "2"]
    p = subprocess.Popen(cmd, stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True, env=SAME_TRIBODYN,
                         start_new_session=True)
    deadline = time.monotonic() + 120
    workers = []
    while len(workers) < 2 and time.monotonic() < deadline and p.poll() is None:
        workers = psutil.Process(p.pid).children(recursive=True)
        time.sleep(0.1)
    assert len(workers) >= 2, "the pool should be running"
    time.sleep(1)
    os.kill(p.pid, signal.SIGTERM)
    p.communicate(timeout=60)
    assert p.returncode == 143
    gone, alive = psutil.wait_procs(workers, timeout=5)
    assert not [w for w in alive if w.status() != psutil.STATUS_ZOMBIE], "pool workers outlived the parent"
    assert not (tmp_path / "r.nc").exists()
