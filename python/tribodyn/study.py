"""Running a case: its study's independent points mapped over an executor, assembled into a Dataset.

No study is named here: tribodyn.studies says how each one splits into points, runs a point and lays
out its results."""
from __future__ import annotations

import json
from typing import TYPE_CHECKING

from . import studies
from .case import Case, load_case
from .executor import Executor, ProcessExecutor, SerialExecutor, default_executor
from .interrupts import signals_raise
from .progress import Progress

if TYPE_CHECKING:  # pragma: no cover
    import xarray as xr


def as_case(case) -> Case:
    return case if isinstance(case, Case) else load_case(case)


def record_edits(case: Case, ds: xr.Dataset) -> xr.Dataset:
    """ds with the case's edits (case.replace) recorded in its attributes (JSON: {key: value})."""
    if case.edits:
        ds.attrs["case_edits"] = json.dumps(dict(case.edits))
    return ds


def run(case, executor: Executor | None = None, progress: bool = True, workers: int | None = None) -> xr.Dataset:
    """Run a case (a Case or a path) and return an xarray.Dataset (SI units in attrs): every point of a
    planetary sweep, the hypoid transient, the points of an [ehl] contact case, or a Python case.

    executor: a tribodyn executor (SerialExecutor, ProcessExecutor, DaskExecutor, or anything with
    ``map(fn, items, progress)``); default a process pool of `workers` processes (all cores), or serial
    inside a worker. progress: show progress with an ETA on stderr (points; a bar on a terminal, a line every
    few per cent elsewhere; tribodyn.progress)."""
    case = as_case(case)
    study = studies.of_case(case)
    executor = executor or default_executor(workers)
    bar = None
    with signals_raise():
        if case.kind == "python":
            from .studies.python_case import run_case

            try:
                if progress:
                    from tqdm.auto import tqdm

                    bar = tqdm(desc=f"{case.study}", unit="task")
                return record_edits(case, run_case(case, executor, bar.update if bar is not None else None))
            finally:
                if bar is not None:  # a tqdm without a total has no truth value
                    bar.close()
        items = study.points(case)
        with Progress(len(items), f"{case.study} points", "pt", quiet=not progress) as p:
            if len(items) == 1 and study.run_point_progress is not None and isinstance(
                    executor, (SerialExecutor, ProcessExecutor)):
                # One task runs in this process with either executor: its progress inside the task (e.g. the
                # multigrid cycles of one EHL solve) moves the bar.
                results = [study.run_point_progress(items[0], p.set)]
                p.set(1)
            else:
                results = executor.map(study.run_point, items, p.update)
        return record_edits(case, study.assemble(case, results))
