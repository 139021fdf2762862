"""PyBullet without its banner (it writes its build time to stderr on import)."""

from __future__ import annotations

import contextlib
import ctypes
import os
import sys
from types import ModuleType


def connect_direct() -> tuple[ModuleType, int]:
    """Import pybullet and open a DIRECT client; returns ``(pybullet, client_id)``.

    The banner would land in the middle of our own one-line error messages and
    progress output, so both standard streams point at /dev/null meanwhile.
    """
    with _silenced():
        import pybullet

        client = pybullet.connect(pybullet.DIRECT)
    return pybullet, client


@contextlib.contextmanager
def _silenced():
    sys.stdout.flush()
    sys.stderr.flush()
    saved = {fd: os.dup(fd) for fd in (1, 2)}
    try:
        with open(os.devnull, "wb") as devnull:
            for fd in saved:
                os.dup2(devnull.fileno(), fd)
            yield
    finally:
        ctypes.CDLL(None).fflush(None)  # C-level buffers go to /dev/null, not to us later
        for fd, copy in saved.items():
            os.dup2(copy, fd)
            os.close(copy)
