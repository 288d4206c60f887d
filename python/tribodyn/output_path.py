"""Where a results file may be written: never over an input, a folder, a device or other non-regular
file, and only into a writable folder -- checked before a run (so a long run is not wasted) and again
when the file is written. tribodyn-run applies the same rules (cpp/app/result_file.cpp)."""
from __future__ import annotations

import os
import tempfile
from pathlib import Path


def check_output_path(path: str | os.PathLike, inputs=()) -> Path:
    """InputError "-o PATH: ..." unless PATH can become a results file without losing data: not an existing
    directory, device, FIFO or socket, not one of `inputs` (the case file, its data files), in a folder that
    exists or can be made and is writable (tribodyn-run's check_output_path, the same rules). Returns PATH."""
    from . import InputError

    path = Path(path)
    head = f"-o {path}: "
    if path.is_dir():
        raise InputError(head + f"a directory; expected a results file name (e.g. {path / 'results.nc'})")
    if path.exists() and not path.is_file():
        raise InputError(head + "not a regular file (a device, FIFO or socket): not replaced; expected a results file name")
    for given in inputs:
        try:
            same = bool(given) and path.exists() and os.path.samefile(path, given)
        except OSError:
            same = False
        if same:
            raise InputError(head + f"is the case file or a data file it reads ({given}): not overwritten; "
                             "expected a results file name")
    existing = path.parent   # the nearest folder that exists (the rest is made when writing)
    while not existing.exists() and existing != existing.parent:
        existing = existing.parent
    if not existing.is_dir():
        raise InputError(head + f"{existing} is not a folder; expected a results file in a folder")
    try:   # a probe file says what permissions alone do not (a read-only mount; root on sysfs)
        fd, probe = tempfile.mkstemp(prefix=".tribodyn-probe-", dir=existing)
    except OSError as e:
        raise InputError(head + f"the folder {existing} is not writable ({e.strerror or e})") from None
    os.close(fd)
    os.unlink(probe)
    return path
