"""Validation reads the hypoid mesh-data file and reports every problem of it at once (issue 14).

A hypoid case whose `mesh.data` names a corrupted file (truncated, wrong column counts, NaN, negative
stiffness, non-monotone positions, binary garbage, empty, a directory, /dev/zero, a FIFO) is refused by
`tribodyn validate` and `tribodyn-run --validate` alike, before any run: exit 2 and one line per problem,
each naming the case file and its key 'mesh.data', and the data file, its line and its key. Before issue
14 validation passed such a case (the data were parsed only when the run built the model) and the
reader stopped at its first problem; /dev/zero as data ran out of memory (std::bad_alloc)."""
from __future__ import annotations

import os
import random
import re
import subprocess
from pathlib import Path

import pytest

import tribodyn
from tribodyn.case import case_from_text

ROOT = Path(__file__).resolve().parents[2]
MESH = ROOT / "cases" / "data" / "hypoid_mesh_light_truck.toml"
CASE = ROOT / "tests" / "data" / "hypoid_short.toml"


def _array_line(text: str, key: str, table: str) -> tuple[int, list[str]]:
    """Index of the line `key = [...]` inside [table], and the array's entries as written."""
    lines = text.splitlines()
    start = lines.index(f"[{table}]")
    for i in range(start + 1, len(lines)):
        if lines[i].startswith(f"{key} = ["):
            return i, lines[i][len(key) + 4:-1].split(", ")
    raise KeyError(key)


def _edit(text: str, table: str, key: str, edit) -> str:
    """text with the array `key` of [table] replaced by edit(entries)."""
    lines = text.splitlines()
    i, entries = _array_line(text, key, table)
    lines[i] = f"{key} = [{', '.join(edit(list(entries)))}]"
    return "\n".join(lines) + "\n"


def _set(index: int, value: str):
    def edit(entries):
        entries[index] = value
        return entries
    return edit


def _swap(i: int, j: int):
    def edit(entries):
        entries[i], entries[j] = entries[j], entries[i]
        return entries
    return edit


def _garbage(n: int) -> bytes:
    rng = random.Random(14)
    return bytes(rng.randrange(256) for _ in range(n))


GOOD = MESH.read_text()
# name -> (mesh-data bytes, the data keys that must be named: every problem of the file)
TEXT_MUTANTS = {
    "truncated_mid_array": (GOOD[: GOOD.index("[pair]") + 200], []),  # a syntax error: the parser's line
    "truncated_before_pair": (GOOD[: GOOD.index("[pair]")], ["pair.u", "pair.load_share", "pair.sliding_z"]),
    "column_count": (_edit(GOOD, "pair", "radius_x", lambda e: e[:-1]), ["pair.radius_x"]),
    "nan_stiffness": (_edit(GOOD, "mesh.samples", "stiffness", _set(3, "nan")), ["mesh.samples.stiffness"]),
    "inf_in_series": (_edit(GOOD, "mesh.stiffness", "cos", _set(1, "inf")), ["mesh.stiffness.cos"]),
    "negative_stiffness": (_edit(GOOD, "mesh.samples", "stiffness", _set(5, "-2.5e8")), ["mesh.samples.stiffness"]),
    "non_monotone_u": (_edit(GOOD, "pair", "u", _swap(4, 5)), ["pair.u"]),
    "non_monotone_s": (_edit(GOOD, "mesh.samples", "s", _swap(2, 3)), ["mesh.samples.s"]),
    "text_in_array": (_edit(GOOD, "pair", "rolling_speed", _set(2, '"fast"')), ["pair.rolling_speed"]),
    "wrong_kind": (GOOD.replace('kind = "hypoid_mesh_data"', 'kind = "planetary"'), ["kind"]),
    # Three independent problems: all three reported together, in the order of their lines.
    "three_problems": (_edit(_edit(_edit(GOOD, "mesh.samples", "stiffness", _set(5, "-2.5e8")),
                                   "pair", "u", _swap(4, 5)), "pair", "radius_x", lambda e: e[:-1]),
                       ["mesh.samples.stiffness", "pair.u", "pair.radius_x"]),
}
MUTANTS = {name: (text.encode(), keys) for name, (text, keys) in TEXT_MUTANTS.items()}
MUTANTS["binary_garbage"] = (_garbage(3000), [])
MUTANTS["garbage_appended"] = (GOOD.encode() + _garbage(200), [])
ORDERED = "three_problems"   # its problems have lines: listed in their order


def _case_for(tmp_path: Path, data: str | Path) -> Path:
    case = tmp_path / "case.toml"
    case.write_text(CASE.read_text().replace('data = "../../cases/data/hypoid_mesh_light_truck.toml"',
                                             f'data = "{data}"'))
    return case


def _check_lines(lines: list[str], case: Path, data: str | Path, keys: list[str], ordered: bool) -> None:
    assert lines, "no problem reported"
    for line in lines:   # each names the case file and key, and the data file
        assert f"{case}:" in line and "key 'mesh.data'" in line and str(data) in line, line
    named = [k for k in keys if any(f"key '{k}'" in line for line in lines)]
    assert named == keys, f"expected every problem ({keys}), got:\n" + "\n".join(lines)
    if ordered:   # in the order of the data file's lines
        lines_of = [int(re.search(re.escape(str(data)) + r":(\d+): key '" + re.escape(k), "\n".join(lines)).group(1))
                    for k in keys]
        assert lines_of == sorted(lines_of), lines


@pytest.mark.parametrize("name", sorted(MUTANTS))
def test_validate_reports_every_problem_of_a_corrupted_mesh_data_file(tmp_path, name):
    text, keys = MUTANTS[name]
    data = tmp_path / f"{name}.toml"
    data.write_bytes(text)
    case = _case_for(tmp_path, data)
    with pytest.raises(tribodyn.InputError) as e:
        tribodyn.validate(case)
    _check_lines(str(e.value).splitlines(), case, data, keys, ordered=name == ORDERED)


def test_the_three_problems_are_three_lines(tmp_path):
    text, keys = MUTANTS["three_problems"]
    data = tmp_path / "three.toml"
    data.write_bytes(text)
    case = _case_for(tmp_path, data)
    with pytest.raises(tribodyn.InputError) as e:
        tribodyn.validate(case)
    assert len(str(e.value).splitlines()) == 3, str(e.value)


@pytest.mark.parametrize("kind", ["empty", "directory", "dev_zero", "fifo", "missing"])
def test_a_data_path_that_is_no_data_file_is_one_line(tmp_path, kind):
    data = {"empty": tmp_path / "empty.toml", "directory": tmp_path / "folder", "dev_zero": Path("/dev/zero"),
            "fifo": tmp_path / "fifo", "missing": tmp_path / "nowhere.toml"}[kind]
    if kind == "empty":
        data.write_text("")
    elif kind == "directory":
        data.mkdir()
    elif kind == "fifo":
        os.mkfifo(data)   # opening it would block: refused before it is opened
    case = _case_for(tmp_path, data)
    with pytest.raises(tribodyn.InputError) as e:
        tribodyn.validate(case)
    lines = str(e.value).splitlines()
    assert len(lines) == 1, lines
    expected = {"empty": "empty", "directory": "a directory", "dev_zero": "not a regular file",
                "fifo": "not a regular file", "missing": "No such file"}[kind]
    assert expected in lines[0] and f"{case}:" in lines[0] and "key 'mesh.data'" in lines[0], lines[0]


def _app_validate(app, case: Path) -> tuple[int, list[str]]:
    r = subprocess.run([app, "--validate", str(case)], capture_output=True, text=True, timeout=60)
    return r.returncode, r.stderr.splitlines()


def test_tribodyn_run_validate_reports_the_same_problems(app, tmp_path):
    for name, (text, keys) in sorted(MUTANTS.items()):
        data = tmp_path / f"{name}.toml"
        data.write_bytes(text)
        case = _case_for(tmp_path, data)
        with pytest.raises(tribodyn.InputError) as e:
            tribodyn.validate(case)
        code, lines = _app_validate(app, case)
        assert code == 2, f"{name}: exit {code}"
        prefix = "tribodyn-run: input error: "
        assert all(line.startswith(prefix) for line in lines), lines
        assert [line[len(prefix):] for line in lines] == str(e.value).splitlines(), name   # one reader
    for data in (Path("/dev/zero"), tmp_path):
        code, lines = _app_validate(app, _case_for(tmp_path, data))
        assert code == 2 and len(lines) == 1 and "key 'mesh.data'" in lines[0], lines


def test_mutations_of_the_mesh_data_never_escape_as_anything_but_input_errors(tmp_path):
    """A replay of deterministic random mutations (replaced numbers, deleted lines, cut text): accepted, or
    InputError lines that each name the case, its key and the data file (no crash, no other exception)."""
    rng = random.Random(20261225)
    numbers = list(re.finditer(r"-?\d+\.\d+(e-?\d+)?", GOOD))
    data = tmp_path / "mutant.toml"
    case = _case_for(tmp_path, data)
    case_text = case.read_text()
    for k in range(60):
        kind = k % 3
        if kind == 0:
            m = rng.choice(numbers)
            text = GOOD[: m.start()] + rng.choice(["-1", "0", "1e300", "nan", "-inf", "1e-320", "[]"]) + GOOD[m.end():]
        elif kind == 1:
            lines = GOOD.splitlines(keepends=True)
            del lines[rng.randrange(len(lines))]
            text = "".join(lines)
        else:
            text = GOOD[: rng.randrange(len(GOOD))]
        data.write_text(text)
        try:
            case_from_text(case_text, str(case))
        except tribodyn.InputError as e:
            for line in str(e).splitlines():
                assert f"{case}:" in line and "key 'mesh.data'" in line and str(data) in line, line
