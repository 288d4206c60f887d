"""Sweeps on Dask (a LocalCluster of 2 worker processes): the same numbers as serial and the process pool
(bit for bit), tribodyn.run inside a worker, and a worker killed mid-sweep."""
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
import xarray as xr

import tribodyn
from tribodyn.studies import without_timings

distributed = pytest.importorskip("distributed")

ROOT = Path(__file__).resolve().parents[2]
HYPOID = ROOT / "tests" / "data" / "hypoid_short.toml"
PLANETARY = ROOT / "tests" / "data" / "planetary_short.toml"
PYCASE = ROOT / "tests" / "data" / "python_case" / "film_line.py"
VALUES = {"lubricant.viscosity": [0.0171, 0.03], "engine.final_torque": [120.0, 145.0, 160.0]}


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def hypoid():
    return tribodyn.load_case(HYPOID).replace({"simulation.duration": 0.02})


def test_same_sweep_is_bit_identical_serially_on_the_pool_and_on_dask(client):
    case = hypoid()
    runs = [tribodyn.sweep(case, VALUES, executor=ex, progress=False)
            for ex in (tribodyn.SerialExecutor(), tribodyn.ProcessExecutor(2), tribodyn.DaskExecutor(client))]
    ref = without_timings(runs[0])
    for ds in runs[1:]:
        xr.testing.assert_identical(without_timings(ds), ref)
    # A Python case's own function goes to the workers by source, with its executor.map.
    py = tribodyn.load_case(PYCASE)
    a = tribodyn.run(py, executor=tribodyn.DaskExecutor(client), progress=False)
    b = tribodyn.run(py, executor=tribodyn.SerialExecutor(), progress=False)
    xr.testing.assert_identical(a, b)


def _run_inside_a_worker(path):
    import tribodyn

    from tribodyn.executor import default_executor, in_worker

    ds = tribodyn.run(path, progress=False)  # its default executor: serial here, not a nested pool
    return in_worker(), type(default_executor()).__name__, float(ds["dte_max"].max())


def test_run_inside_a_dask_worker_uses_no_process_pool(client, tmp_path):
    case = tmp_path / "p.toml"  # 2 points, so a pool would be started if the worker were not detected
    case.write_text(tribodyn.load_case(PLANETARY).replace(
        {"drive.modes": ["electric"], "sweep.speed_count": 2, "simulation.settle_cycles": 4,
         "simulation.record_cycles": 8}).text)
    inside, executor, dte = client.submit(_run_inside_a_worker, str(case), pure=False).result()
    assert inside and executor == "SerialExecutor" and dte > 0


def test_a_worker_killed_mid_sweep_loses_nothing(client, tmp_path):
    case = tribodyn.load_case(HYPOID)  # 0.05 s transients: a few tenths of a second per task
    values = {"engine.final_torque": [100.0 + 5 * i for i in range(16)]}
    pids = client.run(os.getpid)
    killed = {}

    def kill_a_busy_worker():
        # Kill the first worker seen with a task assigned at two polls in a row. (Waiting for both workers to be
        # busy for 0.2 s without a gap was flaky: on an idle machine the gap between one task and the next on a
        # worker often broke that window until the sweep had ended.)
        deadline, last = time.monotonic() + 60, set()
        while time.monotonic() < deadline:
            busy = {w for w, keys in client.processing().items() if keys and w in pids}
            again = busy & last
            if again:
                worker = sorted(again)[0]
                killed["worker"] = worker
                os.kill(pids[worker], signal.SIGKILL)
                return
            last = busy
            time.sleep(0.02)

    t = threading.Thread(target=kill_a_busy_worker)
    t.start()
    ds = tribodyn.sweep(case, values, executor=tribodyn.DaskExecutor(client), store=tmp_path / "s", progress=False)
    t.join()
    assert killed, "no worker was killed"
    assert killed["worker"] not in client.run(os.getpid)  # it died with tasks assigned; a new one replaced it
    assert (ds["sweep_status"].values == "done").all()
    ref = tribodyn.sweep(case, values, executor=tribodyn.SerialExecutor(), progress=False)
    xr.testing.assert_identical(without_timings(ds).drop_attrs(), without_timings(ref).drop_attrs())
    client.wait_for_workers(2, timeout=60)  # the nanny restarts it, for the tests after this one


def test_cli_sweep_on_a_scheduler(client, tmp_path):
    out = tmp_path / "d.nc"
    r = subprocess.run([sys.executable, "-m", "tribodyn.cli", "sweep", str(PYCASE), "--set",
                        "contact.radius=0.01,0.02", "-o", str(out), "-q", "--executor", "dask", "--scheduler",
                        client.scheduler.address], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert tribodyn.load(out).sizes["contact.radius"] == 2


def test_cli_run_on_a_scheduler_gives_the_serial_numbers(client, tmp_path):
    # `tribodyn run --executor dask --scheduler ADDR`: the planetary points run on the cluster, the file holds
    # the same numbers as a serial run (bit for bit: the same C++ code on the same input).
    out = tmp_path / "p.nc"
    r = subprocess.run([sys.executable, "-m", "tribodyn.cli", "run", str(PLANETARY), "-o", str(out), "-q",
                        "--executor", "dask", "--scheduler", client.scheduler.address],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    serial = tribodyn.run(PLANETARY, executor=tribodyn.SerialExecutor(), progress=False)
    xr.testing.assert_identical(without_timings(tribodyn.load(out)), without_timings(serial))
