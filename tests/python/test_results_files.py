"""Results files from both front ends: compressed (zlib level 4) and readable by others (the umask's mode)."""
import os
import subprocess
import sys
from pathlib import Path

import netCDF4
import pytest

import tribodyn

ROOT = Path(__file__).resolve().parents[2]
BALL = ROOT / "cases" / "ehl_ball_on_disc.toml"


@pytest.fixture(scope="module")
def ball():
    return tribodyn.run(BALL, progress=False)


def _assert_compressed(path, name="pressure"):
    with netCDF4.Dataset(path) as f:
        filters = f.variables[name].filters()
        assert filters["zlib"] and filters["complevel"] == 4 and filters["shuffle"], filters


def _with_umask(mask, fn):
    old = os.umask(mask)
    try:
        return fn()
    finally:
        os.umask(old)


def test_save_compresses_and_honours_the_umask(ball, tmp_path):
    out = tmp_path / "ball.nc"
    _with_umask(0o022, lambda: tribodyn.save(ball, out))
    assert out.stat().st_mode & 0o777 == 0o644
    _assert_compressed(out)
    _with_umask(0o077, lambda: tribodyn.save(ball, tmp_path / "private.nc"))
    assert (tmp_path / "private.nc").stat().st_mode & 0o777 == 0o600
    again = tribodyn.load(out)   # a loaded Dataset saves again (its encoding does not get in the way)
    tribodyn.save(again, tmp_path / "again.nc")
    _assert_compressed(tmp_path / "again.nc")
    assert float(tribodyn.load(tmp_path / "again.nc").central_film[0]) == float(ball.central_film[0])


def test_tribodyn_run_writes_the_same_way(tmp_path):
    from tribodyn.versions import tribodyn_run_path

    app = os.environ.get("TRIBODYN_APP") or tribodyn_run_path()
    if not app or not Path(app).exists():
        pytest.skip("tribodyn-run not built (set TRIBODYN_APP)")
    out = tmp_path / "ball.nc"
    r = subprocess.run(["sh", "-c", f'umask 022 && exec "{app}" "{BALL}" -o "{out}" --quiet'],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert out.stat().st_mode & 0o777 == 0o644
    _assert_compressed(out)
    v = subprocess.run([app, "--version"], capture_output=True, text=True)
    assert v.returncode == 0 and "SUNDIALS" in v.stdout and "netCDF-C" in v.stdout, v.stdout


COMMON_ATTRS = ("study", "title", "case", "case_source", "tribodyn_version", "source")


def test_every_study_names_its_case_and_version_alike(ball):
    # One set of attribute names across studies (docs/results.md): the case text as run, its file, the study
    # and the version, whichever study wrote the file.
    planetary = tribodyn.load_case(ROOT / "tests" / "data" / "planetary_short.toml").replace(
        {"sweep.speed_count": 1, "drive.modes": ["engine"]})
    hypoid = tribodyn.load_case(ROOT / "tests" / "data" / "hypoid_short.toml").replace({"simulation.duration": 0.01})
    for case, ds in [(planetary, tribodyn.run(planetary, executor=tribodyn.SerialExecutor(), progress=False)),
                     (hypoid, tribodyn.run(hypoid, progress=False)), (tribodyn.load_case(BALL), ball)]:
        missing = [a for a in COMMON_ATTRS if a not in ds.attrs]
        assert not missing, (case.study, missing)
        assert ds.attrs["study"] == case.study and ds.attrs["case_source"] == case.source_name
        assert ds.attrs["case"].strip() == case.text.strip()


def test_files_with_the_former_attribute_names_read_with_the_current_ones(tmp_path):
    # Before the common scheme (issue 12) the double-helical results named their case data_source / data_text
    # and the hypoid results their mesh data mesh_data_file / mesh_data_text: tribodyn.load (and so
    # tribodyn plot) gives them today's names.
    import xarray as xr

    old = tmp_path / "old.nc"
    xr.Dataset({"x": ("x", [1.0])}, attrs={"study": "hypoid", "data_source": "a.toml", "data_text": "t = 1",
                                           "mesh_data_file": "m.toml", "mesh_data_text": "[m]",
                                           "mesh_data": "representative", "producer": "tribodyn-run (C++)"}).to_netcdf(old)
    attrs = tribodyn.load(old).attrs
    assert {k: attrs[k] for k in ("case_source", "case", "case_data_source", "case_data", "comment", "source")} == {
        "case_source": "a.toml", "case": "t = 1", "case_data_source": "m.toml", "case_data": "[m]",
        "comment": "mesh data: representative", "source": "tribodyn-run (C++)"}
    assert not {"data_source", "data_text", "mesh_data_file", "mesh_data_text", "mesh_data", "producer"} & set(attrs)
