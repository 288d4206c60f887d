"""Case files: TOML in SI units validated by the C++ schema (the same one the executable uses), or
Python case files (``cases/NAME.py``, docs/python_cases.md) with TOML data.

A Case is immutable and picklable (cheap to send to workers); ``case.replace({key: value})`` returns an
edited, validated copy that keeps the source name (data-file paths still resolve against the original
folder) and records its edits.
"""
from __future__ import annotations

import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

from . import _core
from .case_guard import check as check_limits
from .case_edit import LineMap, did_you_mean, edit_text, leaf_keys, line_of

try:  # Python >= 3.11
    import tomllib
except ModuleNotFoundError:  # pragma: no cover
    import tomli as tomllib

InputError = _core.InputError


@dataclass(frozen=True)
class Case:
    """A validated case.

    study        registered study name (a Python case: its module's STUDY)
    source_name  the case file as given (errors and relative data paths refer to it)
    text         the TOML case text (edits applied), or a Python case module's source
    kind         "toml" or "python"
    data_source  Python case: its DATA file ("" if none)
    data_toml    Python case: the DATA file's TOML text, edits applied
    edits        ((key, value), ...) applied by replace(), in order
    base_toml    the TOML as read from disk, before the edits ("" if not edited)
    """

    study: str
    source_name: str
    text: str
    kind: str = "toml"
    data_source: str = ""
    data_toml: str = ""
    edits: tuple = ()
    base_toml: str = field(default="", repr=False)

    # -- the TOML that keys refer to: the case itself, or a Python case's DATA file --
    @property
    def data_text(self) -> str:
        return self.text if self.kind == "toml" else self.data_toml

    @property
    def data(self) -> dict:
        """The TOML (case text, or a Python case's DATA) as a dict."""
        return tomllib.loads(self.data_text) if self.data_text else {}

    @property
    def data_path(self) -> Path | None:
        return Path(self.data_source) if self.data_source else None

    @property
    def _toml_name(self) -> str:
        return self.source_name if self.kind == "toml" else self.data_source

    @property
    def module(self):
        """A Python case's module (executed once per source; in a worker from the source carried here)."""
        if self.kind != "python":
            raise AttributeError(f"{self.source_name}: a {self.kind} case has no module")
        from .python_case import load_module

        return load_module(self.source_name, self.text)

    def compiled(self):
        """The validated C++ case object (re-parsed: cheap, and keeps Case picklable); a Python case's module."""
        if self.kind == "python":
            return self.module
        from . import studies

        return studies.get(self.study, self.source_name).parse(self.text, self.source_name)

    @property
    def modes(self) -> list[str]:
        """Drive modes of a planetary sweep (empty for other studies)."""
        return list(self.compiled().modes) if self.study == "planetary_hev" else []

    @property
    def speeds(self) -> list[float]:
        """Vehicle speeds of a planetary sweep [m/s] (empty for other studies)."""
        return list(self.compiled().speeds) if self.study == "planetary_hev" else []

    def describe(self) -> str:
        from . import studies

        study = studies.of_case(self)
        return study.describe(self) if study.describe else self.study

    # -- editing --
    def replace(self, edits: Mapping[str, object]) -> "Case":
        """A new validated Case with each key (as written in case files, e.g. "lubricant.temperature"; for
        a Python case the keys of its DATA file) set to its value; None removes the key (its default
        applies). InputError names a key that is not one (with did-you-mean) and any value the study
        rejects."""
        edits = dict(edits)
        if not edits:
            return self
        where = self._toml_name or self.source_name
        if self.kind == "python" and not self.data_source:
            raise InputError(f"{self.source_name}: this Python case has no DATA file, so it has no keys to set")
        self._check_keys(edits, where)
        base = self.base_toml or self.data_text
        new_toml = edit_text(self.data_text, edits, where)
        merged = dict(self.edits)
        merged.update(edits)
        if self.kind == "toml":
            new = Case(self.study, self.source_name, new_toml, edits=tuple(merged.items()), base_toml=base)
        else:
            new = Case(self.study, self.source_name, self.text, kind="python", data_source=self.data_source,
                       data_toml=new_toml, edits=tuple(merged.items()), base_toml=base)
        try:
            new._validate()
        except InputError as e:
            raise InputError(LineMap(base, new_toml).remap(str(e), where, tuple(edits.items()))) from None
        return new

    def _check_keys(self, edits: Mapping[str, object], where: str) -> None:
        if self.kind == "python":  # the DATA file's keys, and any the module declares in KEYS
            known = sorted(set(leaf_keys(self.data)) | set(getattr(self.module, "KEYS", ())))
            what = f"a key of {self.data_source}"
        else:
            from . import studies

            known = studies.get(self.study, self.source_name).keys()
            what = f"a key of the {self.study} study (docs/cases.md)"
        for key in edits:
            if key in ("study", "schema"):
                raise InputError(f"{where}: key '{key}': cannot be changed by replace(); load another case file")
            if known and key not in known:
                raise InputError(f"{where}: key '{key}': not {what}{did_you_mean(key, known)}")

    def _validate(self) -> None:
        if self.kind == "python":
            self.module.validate(self)
        else:
            self.compiled()

    # -- error messages that name the data keys --
    def line_of(self, key: str) -> int | None:
        """Line of `key` in the TOML file as it is on disk (None if absent, or set by replace())."""
        if any(k == key for k, _ in self.edits):
            return None
        line = line_of(self.data_text, key)
        if line is not None and self.base_toml:
            line = LineMap(self.base_toml, self.data_text).original_line(line)
        return line

    def input_error(self, key: str, message: str) -> InputError:
        """InputError 'file:line: key 'k': message' for a key of the case's TOML (raise it)."""
        where = self._toml_name or self.source_name
        edited = [(k, v) for k, v in self.edits if k == key]
        line = self.line_of(key)
        if edited:
            where += f" (edited: {key} = {edited[-1][1]!r})"
        elif line is not None:
            where += f":{line}"
        return InputError(f"{where}: key '{key}': {message}")


def _study_of(text: str, source_name: str) -> str:
    check_limits(text, source_name)
    try:
        study = tomllib.loads(text).get("study")
    except tomllib.TOMLDecodeError:
        return "planetary_hev"  # let the C++ parser report the syntax error with its line
    except ValueError as e:  # Python's limit on integer literals (4300 digits)
        raise InputError(f"{source_name}: an integer literal is too long ({str(e).split(';')[0]}); "
                         "expected numbers of physical size") from None
    if not isinstance(study, str):
        raise InputError(f"{source_name}: key 'study': {study!r} is not a string naming a study")
    return study


def _read(path: Path, what: str) -> str:
    """The file as text; InputError naming it if it is not a readable regular file of at most MAX_TEXT_BYTES
    (the C++ reader's check: a directory, /dev/zero, a FIFO are refused before reading) or not UTF-8."""
    data = _core.read_text_file(str(path), what)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise InputError(f"{path}: cannot read {what} ({e})") from None


def load_case(path: str | os.PathLike) -> Case:
    """Read and validate a case file (TOML, or a Python case file *.py — which executes it: a Python
    case is code). Raises tribodyn.InputError naming file, line, key and expectation."""
    p = Path(path)
    if p.suffix == ".py":
        return _load_python_case(p)
    return case_from_text(_read(p, "case file"), str(p))


def case_from_text(text: str, source_name: str = "<string>") -> Case:
    """Validate TOML case text (source_name appears in error messages and anchors relative paths)."""
    from . import studies

    study = studies.get(_study_of(text, source_name), source_name)
    study.parse(text, source_name)  # raises InputError on any problem
    return Case(study.name, source_name, text)


def _load_python_case(p: Path) -> Case:
    from .python_case import load_module

    source = _read(p, "case file")
    module = load_module(str(p), source, from_file=True)
    study = getattr(module, "STUDY", None)
    if not isinstance(study, str) or not study:
        raise InputError(f"{p}: STUDY: missing or not a string; expected e.g. STUDY = \"my_study\"")
    for name in ("run", "validate"):
        if not callable(getattr(module, name, None)):
            raise InputError(f"{p}: {name}(): missing; a Python case defines validate(case) and "
                             "run(case, *, executor, progress) (docs/python_cases.md)")
    data = getattr(module, "DATA", None)
    data_source, data_toml = "", ""
    if data is not None:
        if not isinstance(data, (str, os.PathLike)):
            raise InputError(f"{p}: DATA: {data!r} is not a path; expected the data file, relative to {p.parent}")
        dp = Path(data)
        data_source = str(dp if dp.is_absolute() else p.parent / dp)
        data_toml = _read(Path(data_source), f"the DATA file of {p}")
        check_limits(data_toml, data_source)
        try:
            tomllib.loads(data_toml)
        except (tomllib.TOMLDecodeError, ValueError) as e:
            m = re.search(r"\(at line (\d+), column \d+\)", str(e))
            where = f"{data_source}:{m.group(1)}" if m else data_source
            raise InputError(f"{where}: not valid TOML: {e}") from None
    case = Case(study, str(p), source, kind="python", data_source=data_source, data_toml=data_toml)
    module.validate(case)
    return case


def validate(path: str | os.PathLike) -> Case:
    """Alias of load_case, for the `tribodyn validate` command."""
    return load_case(path)
