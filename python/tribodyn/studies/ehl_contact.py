"""The [ehl] contact study: one task per operating point (an independent multigrid solve).

A point runs as a one-point case: the case text with the point's load and surface speeds written in
and the sweep removed, so the solver gets exactly the values the full case computes (the same doubles:
the results are bit-identical to solving the whole case at once)."""
from __future__ import annotations

from .. import _core
from . import Study, register


def _one_point_text(text: str, point: dict, where: str) -> str:
    import tomlkit

    doc = tomlkit.parse(text)
    doc.pop("sweep", None)
    contact = doc["contact"]
    for key in ("mean_speed", "slide_roll_ratio"):
        contact.pop(key, None)
    contact["load"] = point["load_N"]
    contact["speed_1"] = point["speed_1_m_s"]
    contact["speed_2"] = point["speed_2_m_s"]
    return tomlkit.dumps(doc)


def points(case) -> list:
    c = case.compiled()
    if c.sweep_variable == "none":
        return [(case.text, case.source_name)]
    return [(_one_point_text(case.text, p, case.source_name), case.source_name) for p in c.points]


def run_point(item, report=None) -> dict:
    """Worker: (case text, source name) -> the result layout of its points (one C++ thread).
    report: None or a callable(fraction of the item done), called during the multigrid cycles."""
    text, source = item
    c = _core.parse_ehl_contact_case(text=text, source_name=str(source))
    if report is None:
        return _core.run_ehl_contact_case(c, threads=1)
    return _core.run_ehl_contact_case(c, threads=1, progress=lambda done, total: report(done / total))


def assemble(case, results):
    import numpy as np
    import xarray as xr

    from ..results import dataset_from_result_set

    if len(results) == 1:
        return dataset_from_result_set(results[0])
    parts = [dataset_from_result_set(r) for r in results]
    # x, y are in Hertz half-widths of the first point, as the whole-case layout defines them.
    ds = xr.concat(parts, dim="point", data_vars="all", coords="minimal", compat="override", join="override",
                   combine_attrs="override")
    ds = ds.assign_coords(point=("point", np.arange(len(parts), dtype=parts[0]["point"].dtype),
                                 dict(parts[0]["point"].attrs)))
    c = case.compiled()
    ds.attrs.update(case=case.text, case_source=case.source_name, sweep_variable=c.sweep_variable)
    return ds


def describe(case) -> str:
    return f"ehl_contact: {len(case.compiled().points)} point(s)"


def plot(ds, outdir):
    from ..ehl_contact import plot_ehl_contact

    return plot_ehl_contact(ds, outdir)


STUDY = register(Study("ehl_contact", parse=_core.parse_ehl_contact_case, points=points, run_point=run_point,
                       assemble=assemble, describe=describe, plot=plot, run_point_progress=run_point,
                       schema_markdown=_core.ehl_contact_schema_markdown,
                       timings=("solve_seconds",)))
