"""A Python case file as a study: its module's run() is the study.

In tribodyn.run the module's ``run(case, executor=..., progress=...)`` gets the caller's executor and
spreads its own points over it. In a sweep each point of the sweep is one task that calls ``run`` with
a serial executor inside the worker (no pool inside a pool). A module may instead expose the registry's
hooks ``points(case)``, ``run_point(item)`` and ``assemble(case, results)``: then a sweep puts every
one of its points on the executor, as for the built-in studies."""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from .. import _core
from . import Study

if TYPE_CHECKING:  # pragma: no cover
    import xarray as xr


def record(case, ds) -> xr.Dataset:
    """ds with the case recorded: its kind, source and text, its data file and text, the version."""
    import xarray as xr

    if not isinstance(ds, xr.Dataset):
        raise _core.InputError(f"{case.source_name}: run() returned {type(ds).__name__}; expected an xarray.Dataset")
    ds.attrs.setdefault("study", case.study)
    ds.attrs.setdefault("title", str(case.data.get("title", "")))
    ds.attrs.setdefault("source", f"tribodyn {_core.__version__} (Python front end)")   # as add_case_attributes
    ds.attrs.update(case_kind="python", case_source=case.source_name, case=case.text,
                    case_data_source=case.data_source, case_data=case.data_toml,
                    tribodyn_version=_core.__version__)
    return ds


def run_case(case, executor, progress):
    """tribodyn.run of a Python case: the module's run with the caller's executor."""
    return record(case, case.module.run(case, executor=executor, progress=progress))


def _run_whole(case):
    """Worker: one sweep point of a Python case without its own points hooks."""
    from ..executor import SerialExecutor

    return record(case, case.module.run(case, executor=SerialExecutor(), progress=None))


def python_study(case) -> Study:
    m = case.module
    hooks = all(callable(getattr(m, h, None)) for h in ("points", "run_point", "assemble"))
    if hooks:
        points, run_point = m.points, m.run_point
        assemble = lambda c, results: record(c, m.assemble(c, results))  # noqa: E731
    else:
        points, run_point, assemble = (lambda c: [c]), _run_whole, (lambda c, results: results[0])
    describe = getattr(m, "describe", None) or (
        lambda c: f"{c.study} (Python case{'; data ' + c.data_source if c.data_source else ''})")
    return Study(case.study, parse=lambda text, source: m, points=points, run_point=run_point, assemble=assemble,
                 describe=describe, plot=getattr(m, "plot", None), summary=getattr(m, "summary", None),
                 timings=tuple(getattr(m, "TIMINGS", ())))


def study_of_results(ds: xr.Dataset) -> Study | None:
    """The Study of a Python case's results, from the case file named in them (if it is still there)."""
    from ..case import load_case

    path = ds.attrs.get("case_source", "")
    if not path or not Path(path).is_file():
        return None
    return python_study(load_case(path))
