"""The `tribodyn` command on [ehl] contact cases: run (with figures), plot from a results file, validate,
schema; exit codes and messages."""
import subprocess
import sys
from pathlib import Path

import tribodyn
from tribodyn import _core

ROOT = Path(__file__).resolve().parents[2]
BALL = ROOT / "cases" / "ehl_ball_on_disc.toml"
SRR = ROOT / "cases" / "ehl_srr_sweep.toml"


def cli(*args):
    return subprocess.run([sys.executable, "-m", "tribodyn.cli", *map(str, args)], capture_output=True, text=True)


def test_run_writes_results_and_the_ehl_figures(tmp_path):
    out = tmp_path / "ball.nc"
    r = cli("run", BALL, "-o", out, "-q", "--plots", tmp_path / "figs")
    assert r.returncode == 0, r.stderr
    ds = tribodyn.load(out)
    assert ds.attrs["study"] == "ehl_contact" and ds.attrs["source"].endswith(" (Python front end)")
    assert sorted(p.name for p in (tmp_path / "figs").iterdir()) == ["ehl_maps.png", "ehl_profiles.png"]


def test_plot_of_a_sweep_draws_every_point_and_the_sweep(tmp_path):
    case = tmp_path / "srr2.toml"  # two points on the coarse grid: seconds
    case.write_text(SRR.read_text().replace("count = 5", "count = 2").replace("levels = 3", "levels = 2"))
    out = tmp_path / "srr.nc"
    assert cli("run", case, "-o", out, "-q").returncode == 0
    r = cli("plot", out, "-o", tmp_path / "figs")
    assert r.returncode == 0, r.stderr
    names = sorted(p.name for p in (tmp_path / "figs").iterdir())
    assert names == ["ehl_point0_maps.png", "ehl_point0_profiles.png", "ehl_point1_maps.png",
                     "ehl_point1_profiles.png", "ehl_sweep.png"]


def test_validate_and_schema(tmp_path, capsys):
    # In-process (cli.main): the same code path as the command, without the interpreter start-up.
    from tribodyn import cli as command

    assert command.main(["validate", str(BALL), str(SRR)]) == 0
    assert "ehl_contact: 5 point(s)" in capsys.readouterr().out
    bad = tmp_path / "bad.toml"
    bad.write_text(BALL.read_text().replace("radius_x = 19.05e-3", "radius_x = 0.0"))
    assert command.main(["validate", str(bad)]) == 2
    assert "key 'contact.radius_x': value 0 is out of range" in capsys.readouterr().err
    assert command.main(["schema", "ehl_contact"]) == 0
    assert capsys.readouterr().out == _core.ehl_contact_schema_markdown()


def test_solver_failure_exits_3_and_writes_nothing(tmp_path):
    bad = tmp_path / "fails.toml"
    bad.write_text(BALL.read_text().replace("[grid]", "[solver]\nmax_cycles_per_level = 1\n\n[grid]"))
    out = tmp_path / "r.nc"
    r = cli("run", bad, "-o", out, "-q")
    assert r.returncode == 3 and "point 0 (load 800 N" in r.stderr, r.stderr
    assert not out.exists() and not list(tmp_path.glob("*.partial"))
