"""`-o` never destroys data, in both front ends (issue 14): the case file, its data file, a device node or
other non-regular file, a folder given as the results file, a folder that cannot be written -- each is a
one-line input error (exit 2) before anything runs, and what was there is left as it was. Before issue 14
`-o CASE` replaced the case by NetCDF, `-o` a device node replaced the node, and a read-only folder or a
folder as output gave a Python traceback."""
from __future__ import annotations

import os
import signal
import stat
import subprocess
import sys
from pathlib import Path

import pytest

import tribodyn
from tribodyn.output_path import check_output_path

ROOT = Path(__file__).resolve().parents[2]
# The child processes import the tribodyn this test imported (the installed package in CI, the checkout's
# python/ with its built extension in a dev build), whatever the working directory.
SAME_TRIBODYN = dict(os.environ, PYTHONPATH=str(Path(tribodyn.__file__).resolve().parents[1]))
PLANETARY = ROOT / "tests" / "data" / "planetary_short.toml"
HYPOID = ROOT / "tests" / "data" / "hypoid_short.toml"
MESH = ROOT / "cases" / "data" / "hypoid_mesh_light_truck.toml"


def _cases(tmp_path: Path) -> tuple[Path, Path, Path]:
    """Copies of the short planetary case and of the hypoid case with its mesh data beside it."""
    planetary = tmp_path / "planetary.toml"
    planetary.write_text(PLANETARY.read_text())
    mesh = tmp_path / "mesh.toml"
    mesh.write_text(MESH.read_text())
    hypoid = tmp_path / "hypoid.toml"
    hypoid.write_text(HYPOID.read_text().replace("../../cases/data/hypoid_mesh_light_truck.toml", "mesh.toml"))
    return planetary, hypoid, mesh


def _targets(tmp_path: Path) -> dict:
    """name -> (case, -o path, what the one line must say)."""
    planetary, hypoid, mesh = _cases(tmp_path)
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    folder = tmp_path / "folder"
    folder.mkdir()
    (tmp_path / "plain").write_text("a file, not a folder")
    targets = {
        "the case file": (planetary, planetary, "is the case file"),
        "the hypoid case": (hypoid, hypoid, "is the case file"),
        "its mesh data": (hypoid, mesh, "is the case file or a data file it reads"),
        "a FIFO": (planetary, fifo, "not a regular file"),
        "a folder": (planetary, folder, "a directory"),
        "below a file": (planetary, tmp_path / "plain" / "r.nc", "is not a folder"),
    }
    if os.geteuid() == 0:   # a character device like /dev/null (1, 3), made here: never the real one
        node = tmp_path / "null"
        os.mknod(node, stat.S_IFCHR | 0o666, os.makedev(1, 3))
        targets["a device node"] = (planetary, node, "not a regular file")
    if Path("/sys/kernel").is_dir():   # sysfs: no file can be made there, not even by root
        targets["an unwritable folder"] = (planetary, Path("/sys/kernel/results.nc"), "is not writable")
    if os.geteuid() != 0:
        ro = tmp_path / "read_only"
        ro.mkdir()
        ro.chmod(0o555)
        targets["a read-only folder"] = (planetary, ro / "r.nc", "is not writable")
    return targets


def _snapshot(paths) -> dict:
    out = {}
    for p in paths:
        st = os.lstat(p) if os.path.lexists(p) else None
        out[p] = (st.st_mode, st.st_ino, st.st_size, Path(p).read_bytes() if st and stat.S_ISREG(st.st_mode) else b"") if st else None
    return out


@pytest.mark.parametrize("front_end", ["tribodyn", "tribodyn-run"])
def test_results_never_replace_what_is_there(tmp_path, front_end, request):
    targets = _targets(tmp_path)
    watched = [str(p) for _, (case, out, _) in targets.items() for p in (case, out)] + [str(tmp_path / "mesh.toml")]
    before = _snapshot(watched)
    for name, (case, out, expected) in targets.items():
        if front_end == "tribodyn":
            cmd = [sys.executable, "-m", "tribodyn.cli", "run", str(case), "-o", str(out), "-q"]
        else:
            cmd = [request.getfixturevalue("app"), str(case), "-o", str(out), "--quiet"]
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=120, env=SAME_TRIBODYN)
        lines = r.stderr.splitlines()
        assert r.returncode == 2, f"{name}: exit {r.returncode}\n{r.stderr[-800:]}"
        assert len(lines) == 1 and expected in lines[0] and f"-o {out}" in lines[0], f"{name}: {r.stderr}"
    assert _snapshot(watched) == before   # nothing replaced, nothing written
    assert not list(tmp_path.rglob("*.partial")) and not list(tmp_path.rglob(".tribodyn-probe-*"))


def _full_disk():
    """For a child process: files may not grow beyond 4 KiB (RLIMIT_FSIZE; writes beyond it fail with EFBIG,
    SIGXFSZ ignored), as on a disk that fills up during the write. A results file is larger; the case is not
    written."""
    import resource

    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))


@pytest.mark.parametrize("front_end", ["tribodyn", "tribodyn-run"])
def test_a_write_that_fails_is_one_line_and_keeps_the_old_results(tmp_path, front_end, request):
    out = tmp_path / "r.nc"
    out.write_bytes(b"previous results")
    if front_end == "tribodyn":
        cmd = [sys.executable, "-m", "tribodyn.cli", "run", str(PLANETARY), "-o", str(out), "-q"]
    else:
        cmd = [request.getfixturevalue("app"), str(PLANETARY), "-o", str(out), "--quiet"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300, env=SAME_TRIBODYN, preexec_fn=_full_disk)
    assert r.returncode == 1, r.stderr[-800:]
    lines = r.stderr.splitlines()
    assert len(lines) == 1 and f"{out}: the results file could not be written" in lines[0], r.stderr
    assert lines[0].endswith("nothing was replaced"), lines[0]
    assert out.read_bytes() == b"previous results" and not list(tmp_path.glob("*.partial"))


def test_save_refuses_the_files_a_dataset_was_made_from(tmp_path):
    import xarray as xr

    planetary, _, _ = _cases(tmp_path)
    ds = xr.Dataset({"x": ("t", [1.0, 2.0])}, attrs={"case_source": str(planetary)})
    with pytest.raises(tribodyn.InputError, match="is the case file"):
        tribodyn.save(ds, planetary)
    assert planetary.read_text() == PLANETARY.read_text()
    out = tribodyn.save(ds, tmp_path / "new" / "r.nc")   # a folder still to be made is fine
    assert tribodyn.load(out)["x"].values.tolist() == [1.0, 2.0]


def test_a_failed_write_is_one_oserror_and_replaces_nothing(tmp_path, monkeypatch):
    import xarray as xr

    old = tmp_path / "r.nc"
    old.write_bytes(b"previous results")
    ds = xr.Dataset({"x": ("t", [1.0])})

    def full_disk(self, path, **kw):
        Path(path).write_bytes(b"half")
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(xr.Dataset, "to_netcdf", full_disk)
    with pytest.raises(OSError, match=r"r.nc: the results file could not be written \(No space left on device\)"):
        tribodyn.save(ds, old)
    assert old.read_bytes() == b"previous results" and not list(tmp_path.glob("*.partial"))


def test_check_output_path_accepts_a_new_or_regular_file(tmp_path):
    assert check_output_path(tmp_path / "a.nc") == tmp_path / "a.nc"
    (tmp_path / "b.nc").write_text("old results")
    assert check_output_path(tmp_path / "b.nc", [tmp_path / "case.toml"]) == tmp_path / "b.nc"
