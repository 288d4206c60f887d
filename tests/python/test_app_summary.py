"""tribodyn-run ends every run with the summary `tribodyn run` prints (the study's key results and the warnings;
C++ cpp/app/summary.cpp, Python python/tribodyn/summary.py): both front ends on the same reduced cases print
the same text on stdout, before "wrote FILE"; --quiet prints nothing."""
import subprocess
from pathlib import Path

import tribodyn
from tribodyn.case_edit import edit_text
from tribodyn.cli import main
from tribodyn.summary import report

ROOT = Path(__file__).resolve().parents[2]
PLANETARY_SHORT = ROOT / "tests" / "data" / "planetary_short.toml"
BALL = ROOT / "cases" / "ehl_ball_on_disc.toml"
HYPOID_SHORT = ROOT / "tests" / "data" / "hypoid_short.toml"
DH_SHORT = ROOT / "tests" / "data" / "double_helical_short.toml"


def app_summary(app, case, out, *extra):
    r = subprocess.run([app, str(case), "-o", str(out), *extra], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[-1] == f"wrote {out}", r.stdout
    return "\n".join(lines[:-1])


def cli_summary(case, out, capsys, *extra):
    capsys.readouterr()
    assert main(["run", str(case), "-o", str(out), *extra]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[-1] == f"wrote {out}"
    return "\n".join(lines[:-1])


def edited(tmp_path, source, edits, name):
    case = tmp_path / name
    case.write_text(edit_text(source.read_text(), edits, str(source)))
    return case


def test_planetary_summaries_are_the_same(app, tmp_path, capsys):
    cpp = app_summary(app, PLANETARY_SHORT, tmp_path / "app.nc", "--threads", "2")
    py = cli_summary(PLANETARY_SHORT, tmp_path / "py.nc", capsys, "-j", "2")
    assert cpp == py
    lines = cpp.splitlines()
    assert lines[0] == "summary: Short planetary HEV check case (3 speeds, few cycles)"
    rows = [l.split()[:2] for l in lines[3:] if not l.startswith("warning")]
    assert sorted(rows) == sorted([m, mesh] for m in ("electric", "engine") for mesh in ("sun_planet_1", "ring_planet_1"))
    # This case's finding (test_planetary_run): the electric-mode ring-planet mesh separates at the top speeds.
    assert any(l.startswith("warning: tooth separation on ring_planet_1 (electric) at ") for l in lines), cpp
    assert "warning: Evans-Johnson viscous friction clamped at zero in" in cpp


def test_ehl_summaries_are_the_same(app, tmp_path, capsys):
    case = edited(tmp_path, BALL, {"grid.levels": 2}, "ball_coarse.toml")   # 65 x 57 nodes: a few seconds
    cpp = app_summary(app, case, tmp_path / "app.nc")
    assert cpp == cli_summary(case, tmp_path / "py.nc", capsys)
    header = cpp.splitlines()[1].split()
    assert header[:3] == ["point", "load", "N"] and len(cpp.splitlines()) >= 4


def test_hypoid_summaries_are_the_same(app, tmp_path, capsys):
    data = (ROOT / "cases" / "data" / "hypoid_mesh_light_truck.toml").resolve()   # absolute: the copy is elsewhere
    case = edited(tmp_path, HYPOID_SHORT, {"simulation.duration": 0.03, "mesh.data": str(data)}, "hypoid_30ms.toml")
    cpp = app_summary(app, case, tmp_path / "app.nc")
    assert cpp == cli_summary(case, tmp_path / "py.nc", capsys)
    assert "DTE peak-to-peak" in cpp and "mesh efficiency (mean, lowest)" in cpp


def test_double_helical_summary_is_the_one_of_its_results(app, tmp_path):
    # tribodyn-run's analytical-contact study (the Python front end runs the numerical one: other numbers), so
    # the app's text is compared with tribodyn.summary.report of the file it wrote.
    case = edited(tmp_path, DH_SHORT, {"tribology.contact_model": "analytical", "simulation.settle_cycles": 5,
                                       "simulation.record_cycles": 6, "sweep.torque_count": 1}, "dh.toml")
    out = tmp_path / "app.nc"
    cpp = app_summary(app, case, out, "--threads", "2")
    assert cpp == report(tribodyn.load(out))
    points = [l.split()[0] for l in cpp.splitlines()[3:]]
    assert points == ["nominal", "speed", "speed", "torque"], cpp


def test_quiet_prints_no_summary(app, tmp_path):
    case = edited(tmp_path, BALL, {"grid.levels": 2}, "ball_coarse.toml")
    r = subprocess.run([app, str(case), "-o", str(tmp_path / "q.nc"), "--quiet"], capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout == "" and r.stderr == "", r.stdout + r.stderr
