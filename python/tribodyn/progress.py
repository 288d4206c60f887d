"""Progress of a study on stderr, with an ETA: a tqdm bar on a terminal; elsewhere (a log, CI) one line
every `step_percent` per cent; nothing when quiet.

    with Progress(86, "planetary_hev points", "pt") as p:     # points of a sweep
        p.update(1)
    with Progress(1.5, "hypoid transient", "s simulated") as p:
        p.set(0.3)                                          # absolute: 0.3 s of 1.5 s simulated
"""
from __future__ import annotations

import sys
import time
from typing import Optional, TextIO


def _duration(seconds: float) -> str:
    seconds = int(round(seconds))
    return f"{seconds // 60} min {seconds % 60:02d} s" if seconds >= 60 else f"{seconds} s"


class Progress:
    def __init__(self, total: float, desc: str, unit: str, quiet: bool = False,
                 stream: Optional[TextIO] = None, step_percent: float = 5.0):
        self.total, self.desc, self.unit = float(total), desc, unit
        self.quiet, self.step = quiet, step_percent
        self.stream = stream if stream is not None else sys.stderr
        self.done = 0.0
        self._start = time.monotonic()
        self._next_line = step_percent
        self._bar = None
        if not quiet and self.stream.isatty():
            from tqdm.auto import tqdm

            whole = self.total.is_integer()
            fmt = "{n:.0f}/{total:.0f}" if whole else "{n:.3g}/{total:.3g}"
            self._bar = tqdm(total=self.total, desc=desc, unit=unit, file=self.stream, dynamic_ncols=True,
                             bar_format="{l_bar}{bar}| " + fmt + " {unit} [{elapsed}<{remaining}]")

    def set(self, done: float) -> None:
        """Absolute progress (in the unit of total)."""
        self.update(done - self.done)

    def update(self, n: float = 1) -> None:
        if n <= 0:
            return
        self.done = min(self.total, self.done + n)
        if self._bar is not None:
            self._bar.update(n)
            return
        percent = 100.0 * self.done / self.total if self.total > 0 else 100.0
        if self.quiet or percent < self._next_line:
            return
        while self._next_line <= percent:
            self._next_line += self.step
        elapsed = time.monotonic() - self._start
        eta = elapsed * (self.total - self.done) / self.done if self.done > 0 else 0.0
        if self.total.is_integer():  # whole units (points) may be done in part (a running solve): 0.35/1
            done = f"{self.done:.0f}" if self.done.is_integer() else f"{self.done:.2f}"
            amount = f"{done}/{self.total:.0f}"
        else:
            amount = f"{self.done:.3g}/{self.total:.3g}"
        tail = f", ETA {_duration(eta)}" if self.done < self.total else ""
        print(f"{self.desc}: {percent:3.0f} % ({amount} {self.unit}), {_duration(elapsed)} elapsed{tail}",
              file=self.stream, flush=True)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()
            self._bar = None

    def __enter__(self) -> "Progress":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
