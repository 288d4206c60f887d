"""tribodyn.progress: lines every few per cent with an ETA when not on a terminal, nothing when quiet."""
import io

from tribodyn.progress import Progress


def test_not_a_terminal_prints_a_line_every_step_with_an_eta():
    out = io.StringIO()   # isatty() is False: no bar
    with Progress(40, "planetary_hev points", "pt", stream=out, step_percent=25) as p:
        for _ in range(40):
            p.update(1)
    lines = out.getvalue().splitlines()
    assert [l.split(":")[1].split("%")[0].strip() for l in lines] == ["25", "50", "75", "100"]
    assert lines[0].startswith("planetary_hev points:  25 % (10/40 pt)") and "ETA" in lines[0]
    assert "ETA" not in lines[-1] and "elapsed" in lines[-1]


def test_absolute_progress_in_simulated_seconds():
    out = io.StringIO()
    p = Progress(1.5, "hypoid transient", "s simulated", stream=out, step_percent=50)
    p.set(0.3)           # 20 %: below the first step, nothing yet
    assert out.getvalue() == ""
    p.set(0.9)
    p.set(1.5)
    assert out.getvalue().splitlines()[0].startswith("hypoid transient:  60 % (0.9/1.5 s simulated)")
    assert len(out.getvalue().splitlines()) == 2


def test_quiet_prints_nothing():
    out = io.StringIO()
    with Progress(3, "EHL points", "pt", quiet=True, stream=out) as p:
        p.update(3)
    assert out.getvalue() == ""


def test_one_ehl_solve_moves_the_progress_through_its_multigrid_cycles(capsys):
    """`tribodyn run` of a one-point EHL case: lines during the solve (a part of the point done, from the
    solver's cycle hook), then 100 %; nothing with progress off."""
    from pathlib import Path

    import tribodyn

    case = tribodyn.load_case(Path(__file__).resolve().parents[2] / "cases" / "ehl_ball_on_disc.toml")
    case = case.replace({"grid.levels": 3})   # 129 x 113: about a second
    tribodyn.run(case, progress=True)
    err = capsys.readouterr().err.splitlines()
    lines = [l for l in err if l.startswith("ehl_contact points:")]
    assert any("(0." in l and "ETA" in l for l in lines), err
    assert lines[-1].startswith("ehl_contact points: 100 % (1/1 pt)"), err
    tribodyn.run(case, progress=False)
    assert capsys.readouterr().err == ""
