"""The study registry: each study says how to read, split, run, assemble and draw its cases.

A study registers a :class:`Study` under its name (the ``study`` key of TOML case files)::

    register(Study(name="my_study", parse=..., points=..., run_point=..., assemble=...))

``tribodyn.run`` and ``tribodyn.sweep`` know no study by name: they map ``run_point`` over the
study's ``points`` on an executor and ``assemble`` the results. A Python case file is a study of its
own (tribodyn.studies.python_case builds its Study from the module).
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import TYPE_CHECKING, Callable, Optional, Sequence

from .. import _core

if TYPE_CHECKING:  # pragma: no cover
    import xarray as xr

    from ..case import Case


@dataclass(frozen=True)
class Study:
    """How one study runs. Every callable receives a validated :class:`tribodyn.Case`.

    parse(text, source_name)   -> the compiled case; raises InputError naming file:line:key
    points(case)               -> the independent tasks of the case (picklable items)
    run_point(item)            -> one task's result (a top-level, picklable function: runs in workers)
    assemble(case, results)    -> xarray.Dataset from the results in the order of points(case)
    describe(case)             -> one line for `tribodyn validate`
    plot(ds, outdir)           -> PNG paths written (optional)
    summary(ds)                -> text (optional)
    schema_markdown()          -> the case-file reference table (optional; gives the keys case.replace accepts)
    run_point_progress(item, report) -> run_point(item) reporting report(fraction done) during the task
                                  (optional; tribodyn.run uses it for a case of one task run in this process)
    timings                    -> names of result variables or attributes that are wall times (they differ
                                  between identical runs; determinism checks leave them out)
    """

    name: str
    parse: Callable[[str, str], object]
    points: Callable[["Case"], list]
    run_point: Callable[[object], object]
    assemble: Callable[["Case", list], "xr.Dataset"]
    describe: Optional[Callable[["Case"], str]] = None
    plot: Optional[Callable[["xr.Dataset", str], list]] = None
    summary: Optional[Callable[["xr.Dataset"], str]] = None
    schema_markdown: Optional[Callable[[], str]] = None
    run_point_progress: Optional[Callable[[object, Callable[[float], None]], object]] = None
    timings: Sequence[str] = ()

    def keys(self) -> list[str]:
        """The keys of its case files (from the schema), for did-you-mean; [] if it has no schema."""
        if self.schema_markdown is None:
            return []
        return re.findall(r"^\| `([^`]+)` \|", self.schema_markdown(), re.M)


_REGISTRY: dict[str, Study] = {}


def register(study: Study) -> Study:
    if study.name in _REGISTRY and _REGISTRY[study.name] is not study:
        raise ValueError(f"study {study.name!r} is already registered")
    _REGISTRY[study.name] = study
    return study


def names() -> list[str]:
    return sorted(_REGISTRY)


def get(name: str, where: str = "") -> Study:
    """The registered study `name`; InputError (with did-you-mean) if there is none."""
    if isinstance(name, str) and name in _REGISTRY:
        return _REGISTRY[name]
    from ..case_edit import did_you_mean

    hint = did_you_mean(name, names()) if isinstance(name, str) else ""
    raise _core.InputError(f"{where + ': ' if where else ''}key 'study': {name!r} is not a known study; "
                           f"expected one of {names()}{hint}")


def of_case(case: "Case") -> Study:
    """The Study that runs `case` (a Python case file is its own study)."""
    if case.kind == "python":
        from .python_case import python_study

        return python_study(case)
    return get(case.study, case.source_name)


def of_results(ds: "xr.Dataset") -> Study | None:
    """The Study that produced a results Dataset (from its attributes), or None if unknown."""
    if ds.attrs.get("case_kind") == "python":
        from .python_case import study_of_results

        return study_of_results(ds)
    return _REGISTRY.get(ds.attrs.get("study", "planetary_hev"))


def plot_results(ds: "xr.Dataset", outdir, **options) -> list:
    """The figures of whichever study produced ds (InputError if it has none). options (e.g. mesh="ring_planet_2"
    for planetary results) go to the study's plot function; one it does not take is an InputError naming it."""
    import inspect

    study = of_results(ds)
    if study is None or study.plot is None:
        raise _core.InputError(f"results of study {ds.attrs.get('study')!r}: no figures are defined for it")
    accepted = inspect.signature(study.plot).parameters
    for key, value in options.items():
        if value is not None and key not in accepted:
            raise _core.InputError(f"figure option {key!r}: the figures of study {study.name!r} do not take it")
    try:
        return list(study.plot(ds, outdir, **{k: v for k, v in options.items() if v is not None}))
    except ValueError as e:  # a bad option value (e.g. a mesh that is not in the results)
        raise _core.InputError(str(e)) from None


def without_timings(ds: "xr.Dataset", study: Study | None = None) -> "xr.Dataset":
    """ds without its wall-time variables and attributes (for comparing runs bit for bit)."""
    study = study or of_results(ds)
    names = tuple(study.timings) if study is not None else ()
    out = ds.drop_vars([n for n in names if n in ds.variables])
    out.attrs = {k: v for k, v in ds.attrs.items() if k not in names}
    return out


def summary_of(ds: "xr.Dataset") -> str:
    study = of_results(ds)
    return study.summary(ds) if study is not None and study.summary is not None else ""


from . import ehl_contact, hypoid, planetary_hev  # noqa: E402  (each registers itself)

__all__ = ["Study", "get", "names", "of_case", "of_results", "plot_results", "register", "summary_of", "without_timings"]
