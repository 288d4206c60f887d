"""Results files: NetCDF4 (HDF5) with the case text and the version recorded, written atomically."""
from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np
import xarray as xr


# zlib level 4 with the byte shuffle (netCDF4's and tribodyn-run's setting): the planetary sweep's file
# shrinks from 48.5 MB to about 6 MB. Strings (variable-length) take no filter.
COMPRESSION = {"zlib": True, "complevel": 4, "shuffle": True}


def _compression(ds: xr.Dataset) -> dict:
    return {name: dict(COMPRESSION) for name, v in ds.variables.items()
            if v.ndim > 0 and v.dtype.kind not in "OSU"}


def _current_umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _full_disk_note(path: Path) -> str:
    """"; only N bytes are free on its file system" when path's folder has less than 1 MiB free: netCDF-4
    reports a full disk as "Permission denied"."""
    try:
        st = os.statvfs(path.parent)
    except OSError:
        return ""
    free = st.f_bavail * st.f_frsize
    return f"; only {free} bytes are free on its file system" if free < 1 << 20 else ""


def _inputs_of(ds: xr.Dataset) -> list[str]:
    """The files a results Dataset says it was made from (protected from being overwritten by it)."""
    return [str(ds.attrs[k]) for k in ("case_source", "case_data_source") if ds.attrs.get(k)]


def save(ds: xr.Dataset, path: str | os.PathLike, inputs=()) -> Path:
    """Write ds to path atomically: a temporary file in the same folder, then os.replace, so an
    interrupted or failed write never leaves a truncated results file behind. Compressed (COMPRESSION);
    the file's mode is the one the umask gives a new file (0644 with the usual 022), as for any file.
    Refused (InputError, nothing written) when check_output_path() refuses path (`inputs` and the case and
    data files ds names are protected); a failed write (a full disk) is an OSError naming the file."""
    from . import InputError

    from .output_path import check_output_path

    path = check_output_path(path, [*inputs, *_inputs_of(ds)])
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=path.name + ".", suffix=".partial", dir=path.parent)
    except OSError as e:
        raise InputError(f"-o {path}: cannot write there ({e.strerror or e})") from None
    os.close(fd)
    try:
        ds.to_netcdf(tmp, engine="netcdf4", format="NETCDF4", encoding=_compression(ds))
        os.chmod(tmp, 0o666 & ~_current_umask())   # mkstemp made it 0600
        os.replace(tmp, path)
    except (OSError, RuntimeError) as e:   # netCDF4 reports a full disk as RuntimeError or OSError
        Path(tmp).unlink(missing_ok=True)
        raise OSError(f"{path}: the results file could not be written ({getattr(e, 'strerror', None) or e})"
                      f"{_full_disk_note(path)}; nothing was replaced") from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def dataset_from_result_set(rs: dict) -> xr.Dataset:
    """Dataset from a study's result layout as the compiled module returns it ({'dims', 'arrays',
    'attrs'}, the same arrays tribodyn-run writes): a 1-D array named like its dimension is its
    coordinate; a multi-dimensional `time` (one per sample of each point of a sweep) is an auxiliary
    coordinate, as tribodyn-run marks it (CF `coordinates`), so that e.g. ``ds.dte.plot(x="time")`` works."""
    data, coords = {}, {}
    for name, dims, values, attrs in rs["arrays"]:
        values = np.asarray(values, dtype=object) if isinstance(values, list) else np.asarray(values)
        is_coordinate = tuple(dims) == (name,) or name == "time"
        (coords if is_coordinate else data)[name] = (tuple(dims), values, dict(attrs))
    return xr.Dataset(data, coords=coords, attrs=dict(rs["attrs"]))


# Global attributes renamed to one scheme across studies (docs/results.md, issue 12): files written before
# read as if written now.
RENAMED_ATTRIBUTES = {"data_source": "case_source", "data_text": "case",            # double-helical
                      "mesh_data_file": "case_data_source", "mesh_data_text": "case_data",  # hypoid
                      "mesh_data": "comment", "producer": "source"}


def _current_names(ds: xr.Dataset) -> xr.Dataset:
    for old, new in RENAMED_ATTRIBUTES.items():
        if old in ds.attrs and new not in ds.attrs:
            value = ds.attrs.pop(old)
            ds.attrs[new] = f"mesh data: {value}" if old == "mesh_data" else value
    return ds


def load(path: str | os.PathLike) -> xr.Dataset:
    """Open a results file (fully loaded into memory, the file is closed); attributes of the names used before
    the common scheme (RENAMED_ATTRIBUTES) are given their current names."""
    with xr.open_dataset(path, engine="netcdf4") as ds:
        return _current_names(ds.load())
