"""Every problem of a case file at once: three independent mistakes are three lines (file:line: key ...), in
the order of the file's lines, from tribodyn.validate, `tribodyn validate` and `tribodyn-run --validate`;
a check on a value that could not be read is not reported as well."""
import subprocess
from pathlib import Path

import pytest

import tribodyn
from tribodyn.cli import main

ROOT = Path(__file__).resolve().parents[2]
BALL = ROOT / "cases" / "ehl_ball_on_disc.toml"
PLANETARY_SHORT = ROOT / "tests" / "data" / "planetary_short.toml"


def line_of(text, start):
    return next(i for i, l in enumerate(text.splitlines(), 1) if l.startswith(start))


@pytest.fixture
def three_mistakes(tmp_path):
    """The ball-on-disc case with an out-of-range load, a misspelt mean_speed and a string for a boolean."""
    text = (BALL.read_text().replace("load = 800.0", "load = -1.0").replace("mean_speed = 4.0", "mean_sped = 4.0")
            .replace("thermal = false", 'thermal = "no"'))
    path = tmp_path / "bad.toml"
    path.write_text(text)
    return path, [f"{path}:{line_of(text, 'load =')}: key 'contact.load': value -1 is out of range",
                  f"{path}:{line_of(text, '[contact]')}: key 'contact.mean_speed': missing, but line "
                  f"{line_of(text, 'mean_sped')} has 'contact.mean_sped': did you mean 'contact.mean_speed'?",
                  f"{path}:{line_of(text, 'thermal =')}: key 'model.thermal': \"no\" is not a boolean"]


def assert_the_three(lines, expected, prefix=""):
    assert len(lines) == 3, "\n".join(lines)
    for line, start in zip(sorted(lines), sorted(prefix + e for e in expected)):
        assert line.startswith(start), (line, start)


def test_validate_raises_one_input_error_with_a_line_per_mistake(three_mistakes):
    path, expected = three_mistakes
    with pytest.raises(tribodyn.InputError) as e:
        tribodyn.validate(path)
    lines = str(e.value).splitlines()
    assert_the_three(lines, expected)
    numbers = [int(l.split(":")[1]) for l in lines]
    assert numbers == sorted(numbers)   # in the order of the file


def test_the_validate_command_prints_every_line_and_checks_every_file(three_mistakes, capsys):
    path, expected = three_mistakes
    assert main(["validate", str(path), str(BALL)]) == 2
    out = capsys.readouterr()
    lines = out.err.splitlines()
    assert lines[-1] == "tribodyn: 1 of 2 case files failed"
    assert_the_three(lines[:-1], expected, prefix="tribodyn: input error: ")
    assert f"{BALL}: valid" in out.out


def test_tribodyn_run_validate_prints_every_line(app, three_mistakes):
    path, expected = three_mistakes
    r = subprocess.run([app, "--validate", str(path)], capture_output=True, text=True)
    assert r.returncode == 2
    assert_the_three(r.stderr.splitlines(), expected, prefix="tribodyn-run: input error: ")


def test_no_cascades_from_a_value_that_could_not_be_read(tmp_path):
    # sun_teeth unreadable: ring = sun + 2 planet and the gear geometry are not checked (they would fail on the
    # stand-in), and sweep.speed_min unreadable: speed_max >= speed_min is not checked; one line each.
    text = PLANETARY_SHORT.read_text().replace("sun_teeth = 30 ", 'sun_teeth = "thirty" ')
    text = text.replace("speed_min =", "speed_min = true #", 1)
    path = tmp_path / "cascade.toml"
    path.write_text(text)
    with pytest.raises(tribodyn.InputError) as e:
        tribodyn.validate(path)
    lines = str(e.value).splitlines()
    assert len(lines) == 2, str(e.value)
    assert "key 'planetary.sun_teeth': \"thirty\" is not an integer" in lines[0]
    assert "key 'sweep.speed_min': true is not a number" in lines[1]
