"""A minimal progress bar for long loops: on a terminal only, silent under --quiet."""

from __future__ import annotations

import sys
import time
from collections.abc import Callable

Progress = Callable[[int, int], None]


def no_progress(done: int, total: int) -> None:
    """A progress callback that shows nothing."""


def progress_bar(label: str, quiet: bool = False, stream=None) -> Progress:
    """A ``progress(done, total)`` callback drawing one updating line on stderr.

    It draws nothing when ``quiet`` or when stderr is not a terminal (CI, pipes), and
    redraws at most ten times a second.
    """
    stream = stream or sys.stderr
    if quiet or not stream.isatty():
        return no_progress
    start = time.monotonic()
    last = [0.0]

    def show(done: int, total: int) -> None:
        now = time.monotonic()
        if done < total and now - last[0] < 0.1:
            return
        last[0] = now
        width = 30
        filled = int(width * done / max(total, 1))
        rate = done / max(now - start, 1e-9)
        eta = (total - done) / rate if rate > 0 else float("inf")
        stream.write(f"\r{label} [{'#' * filled}{'.' * (width - filled)}] {done}/{total}"
                     f" {rate:.1f}/s eta {eta:.0f}s ")
        if done >= total:
            stream.write("\n")
        stream.flush()

    return show
