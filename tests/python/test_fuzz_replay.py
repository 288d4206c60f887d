"""Malformed input never crashes, hangs or escapes as anything but a one-line InputError.

Replayed in both front ends: the committed corpus (tests/data/fuzz/) and deterministic mutations of every
shipped case file (truncation, deleted / duplicated lines, replaced bytes, numbers swapped for extreme or
ill-typed literals, brackets inserted). Python: tribodyn.case must accept the text or raise InputError (no
other exception). tribodyn-run --validate (a separate process, so a crash is seen as a signal) must exit 0
or 2, with the error on one line of stderr, or, when a file has several problems (all are reported at
once), a line per problem that names the file and a key. The seed is fixed: a failure reproduces exactly."""
from __future__ import annotations

import random
import re
import shutil
import subprocess
from pathlib import Path

import pytest

import tribodyn
from tribodyn.case import case_from_text

ROOT = Path(__file__).resolve().parents[2]
CORPUS = sorted((ROOT / "tests" / "data" / "fuzz").glob("*.toml"))
SEEDS = sorted((ROOT / "cases").glob("*.toml")) + sorted((ROOT / "tests" / "data").glob("*_short.toml"))
EXTREMES = ["1e400", "-1e400", "nan", "-inf", "0", "-1", "9223372036854775808", "1e-400", '"text"', "[]", "{}",
            "true", "2000000000"]
MUTATIONS_PER_SEED = 24


def _mutate(text: str, rng: random.Random) -> str:
    lines = text.splitlines(keepends=True)
    kind = rng.randrange(7)
    if kind == 0:                                   # truncated anywhere
        return text[: rng.randrange(len(text))]
    if kind == 1 and lines:                         # a line deleted
        del lines[rng.randrange(len(lines))]
    elif kind == 2 and lines:                       # a line duplicated (duplicate keys, repeated tables)
        i = rng.randrange(len(lines))
        lines.insert(i, lines[i])
    elif kind == 3:                                 # a byte replaced by any printable or control character
        i = rng.randrange(len(text))
        return text[:i] + chr(rng.choice([0, 9, 10, 13, 34, 39, 91, 93, 123, 125, 61, 35, *range(32, 127)])) + text[i + 1:]
    elif kind == 4:                                 # a number replaced by an extreme or ill-typed literal
        numbers = list(re.finditer(r"(?<=[=\s,\[])-?\d+(\.\d+)?([eE][-+]?\d+)?", text))
        if numbers:
            m = rng.choice(numbers)
            return text[: m.start()] + rng.choice(EXTREMES) + text[m.end():]
    elif kind == 5:                                 # brackets opened or closed where they do not belong
        i = rng.randrange(len(text))
        return text[:i] + rng.choice(["[", "]", "[[", "{", "}", '"""', "'''"]) * rng.randrange(1, 40) + text[i:]
    else:                                           # two lines swapped (a key moved to another table)
        if len(lines) > 1:
            i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
            lines[i], lines[j] = lines[j], lines[i]
    return "".join(lines)


def _mutants():
    rng = random.Random(20261218)
    for seed in SEEDS:
        text = seed.read_text()
        for k in range(MUTATIONS_PER_SEED):
            yield f"{seed.stem}_m{k:02d}.toml", seed, _mutate(text, rng)


MUTANTS = list(_mutants())


def _problem_lines_are_well_formed(lines: list[str], source: str, message: str) -> None:
    """One line; or several, each a problem of its own naming the file and a key (no tracebacks, no
    continuation lines)."""
    assert lines and all(line.strip() for line in lines), f"{source}: empty line in {message:.300}"
    if len(lines) > 1:
        for line in lines:
            assert source in line and "key '" in line, f"{source}: a line names no key: {line:.300}"


def _python_accepts_or_input_error(text: str, source: str) -> None:
    try:
        case_from_text(text, source)
    except tribodyn.InputError as e:
        message = str(e).strip()
        assert message, f"{source}: empty message"
        _problem_lines_are_well_formed(message.splitlines(), source, message)


def test_corpus_is_rejected_with_one_line_input_errors():
    assert CORPUS, "tests/data/fuzz/ holds the corpus"
    for path in CORPUS:
        text = path.read_bytes().decode("utf-8", errors="replace")
        with pytest.raises(tribodyn.InputError) as e:
            case_from_text(text, str(path))
        message = str(e.value).strip()  # quoted user text with control characters is escaped: no stray lines
        _problem_lines_are_well_formed(message.splitlines(), str(path), message)


def test_mutated_cases_are_accepted_or_input_errors_in_python():
    # Written next to the seed so that relative data paths (mesh data) still resolve.
    for name, seed, text in MUTANTS:
        _python_accepts_or_input_error(text, str(seed.parent / name))


def test_corpus_and_mutants_never_crash_tribodyn_run(app, tmp_path):
    files = list(CORPUS)
    for name, seed, text in MUTANTS[::3]:           # every third mutant: one process each
        target = tmp_path / seed.parent.relative_to(ROOT) / name
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(text)
        files.append(target)
    data = tmp_path / "cases" / "data"               # relative mesh-data paths of the shipped cases
    if not data.exists():
        shutil.copytree(ROOT / "cases" / "data", data)
    for path in files:
        r = subprocess.run([app, "--validate", str(path)], capture_output=True, text=True, timeout=60)
        assert r.returncode in (0, 2), f"{path.name}: exit {r.returncode} (a crash is negative)\n{r.stderr[-500:]}"
        if r.returncode == 2:
            lines = r.stderr.splitlines()
            assert all("input error: " in line for line in lines), f"{path.name}: {r.stderr[-500:]}"
            _problem_lines_are_well_formed(lines, str(path), r.stderr)
