"""Two or more planetary sweeps on one set of axes (`tribodyn plot a.nc b.nc`): what changed between cases.

One figure, ``compare_planetary.png``: against vehicle speed, the DTE peak-to-peak of each mesh type (the worst
planet of the type, per file), the lowest film of each mesh type, and the inefficiency; one colour per file,
one line style per drive mode. Each file is labelled by its case file name and its edits (`case.replace`), so
that a case and its variant are told apart without a legend key to decode.
"""
from __future__ import annotations

import itertools
import json
from pathlib import Path
from typing import Dict, List, Mapping, Union

import xarray as xr

from . import analysis as an
from .plots import KMH, UM, _min_film, _new_figure, mode_label, save_figure

_STYLES = {"electric": "-", "engine": "--"}
_MARKERS = ("o", "s", "^", "d", "v", "x")


def _file_label(path: str, ds: xr.Dataset) -> str:
    """The case name and its edits (case_edits attribute), else the results file's name."""
    case = Path(str(ds.attrs.get("case_source", "") or path)).stem
    edits = str(ds.attrs.get("case_edits", "") or "").strip()
    try:  # a JSON object of key -> value (case.replace): "key = value, ..."
        parsed = json.loads(edits)
        if isinstance(parsed, dict):
            edits = ", ".join(f"{k} = {v}" for k, v in parsed.items())
    except ValueError:
        pass
    return f"{case} ({edits})" if edits and edits not in ("{}", "[]") else case


def _unique_labels(results: Mapping[str, xr.Dataset]) -> Dict[str, str]:
    labels = {p: _file_label(p, ds) for p, ds in results.items()}
    if len(set(labels.values())) < len(labels):  # same case twice: the file names tell them apart
        labels = {p: f"{Path(p).name}: {lab}" for p, lab in labels.items()}
    return labels


_OWN_DIMS = {"mode", "vehicle_speed", "mesh", "sample"}


def swept_dims(ds: xr.Dataset) -> List[str]:
    """The dimensions of a planetary Dataset beyond the study's own (those `tribodyn sweep --set` adds)."""
    return [str(d) for d in ds.dims if d not in _OWN_DIMS]


def split_sweeps(results: Mapping[str, xr.Dataset]) -> Dict[str, xr.Dataset]:
    """Each file of a `tribodyn sweep` over case keys becomes one entry per swept value ("file: key = v")."""
    out: Dict[str, xr.Dataset] = {}
    for path, ds in results.items():
        dims = swept_dims(ds)
        if not dims:
            out[path] = ds
            continue
        for index in itertools.product(*(range(ds.sizes[d]) for d in dims)):
            point = ds.isel(dict(zip(dims, index)))
            tag = ", ".join(f"{d} = {point[d].values.item() if d in point.coords else i}" for d, i in zip(dims, index))
            out[f"{path}: {tag}"] = point.assign_attrs(case_edits=tag)
    return out


def _mesh_types(results: Mapping[str, xr.Dataset]) -> List[str]:
    types: List[str] = []
    for ds in results.values():
        for m in ds["mesh"].values:
            t = an.mesh_type(str(m))
            if t not in types:
                types.append(t)
    return types


def _worst_by_type(ds: xr.Dataset) -> Dict[str, str]:
    """{mesh type: its worst planet} (:func:`tribodyn.analysis.worst_meshes`)."""
    return {an.mesh_type(m): m for m in an.worst_meshes(ds)}


def plot_planetary_comparison(results: Mapping[str, xr.Dataset], outdir: Union[str, Path],
                              dpi: int = 150) -> Path:
    """Draw ``compare_planetary.png`` in ``outdir`` from {results path: planetary sweep Dataset}: two or more
    files, or a `tribodyn sweep` over case keys (each swept value is a curve, :func:`split_sweeps`).

    Raises ValueError naming a file that is not a planetary sweep."""
    results = split_sweeps(results)
    if len(results) < 2:
        raise ValueError("plot_planetary_comparison: two or more planetary results are needed")
    for path, ds in results.items():
        if ds.attrs.get("study") != "planetary_hev" or "vehicle_speed" not in ds.dims:
            raise ValueError(f"{path}: not a planetary sweep (study {ds.attrs.get('study')!r}); "
                             "several files are compared only when all are planetary or all hypoid")
    labels = _unique_labels(results)
    kinds = _mesh_types(results)
    has_loss = all("inefficiency" in ds for ds in results.values())
    panels = 2 * len(kinds) + (1 if has_loss else 0)
    fig, axes = _new_figure(nrows=panels, height=2.3 * panels + 1.0, sharex=True)
    colours = [f"C{k}" for k in range(len(results))]
    # Earlier files get wider lines, so that a curve a variant leaves unchanged stays visible under it.
    widths = [max(3.2 - 0.9 * k, 1.0) for k in range(len(results))]
    for k, (path, ds) in enumerate(results.items()):
        d = ds.sortby("vehicle_speed")
        v = d["vehicle_speed"].values * KMH
        modes = [str(m) for m in d["mode"].values]
        worst = _worst_by_type(d)
        for m in modes:
            style = dict(color=colours[k], lw=widths[k], ls=_STYLES.get(m, ":"), marker=_MARKERS[k % len(_MARKERS)],
                         ms=3, mfc="white" if m != modes[0] else None, label=f"{labels[path]}, {mode_label(m)}")
            for j, kind in enumerate(kinds):
                if kind not in worst:
                    continue
                env = an.envelopes(d, worst[kind])
                axes[2 * j].plot(v, env["dte_peak_to_peak"].sel(mode=m).values * UM, **style)
                fmin = _min_film(d, worst[kind])
                if fmin is not None:
                    axes[2 * j + 1].plot(v, fmin.sel(mode=m).values * UM, **style)
            if has_loss:
                axes[-1].plot(v, d["inefficiency"].sel(mode=m).values * 100.0, **style)
    for j, kind in enumerate(kinds):
        name = kind.replace("_", "-")
        axes[2 * j].set_ylabel(f"{name}\nDTE p-p [µm]")
        axes[2 * j + 1].set_ylabel(f"{name}\nmin. film [µm]")
    if has_loss:
        axes[-1].set_ylabel("inefficiency [%]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("vehicle speed [km/h]")
    axes[0].set_title("Planetary sweeps compared (worst planet of each mesh type)")
    handles, names = axes[0].get_legend_handles_labels()
    fig.legend(handles, names, loc="outside lower center", ncol=1 if max(map(len, names)) > 40 else 2, fontsize=7.5)
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    return save_figure(fig, outdir / "compare_planetary.png", dpi=dpi)


def all_planetary(results: Mapping[str, xr.Dataset]) -> bool:
    """True when every dataset is a planetary sweep and there are several curves to compare (two or more
    files, or one `tribodyn sweep` over case keys): the comparison applies."""
    if not results or not all(ds.attrs.get("study") == "planetary_hev" for ds in results.values()):
        return False
    return len(results) > 1 or any(swept_dims(ds) for ds in results.values())


__all__ = ["plot_planetary_comparison", "all_planetary", "split_sweeps", "swept_dims"]
