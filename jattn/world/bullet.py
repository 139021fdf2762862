"""PyBullet without its banner (it writes its build time to stderr on import), headless or in a window."""

from __future__ import annotations

import contextlib
import ctypes
import os
import sys
from types import ModuleType

from jattn.core.errors import InputError


def connect(gui: bool = False) -> tuple[ModuleType, int]:
    """Import pybullet and open a DIRECT client (or, with ``gui``, its GUI window); returns
    ``(pybullet, client_id)``.

    The banner would land in the middle of our own one-line error messages and
    progress output, so both standard streams point at /dev/null meanwhile.
    """
    if gui:
        require_display()
    with _silenced():
        import pybullet

        client = pybullet.connect(pybullet.GUI if gui else pybullet.DIRECT)
        if gui and client >= 0:  # the window without its side panels; waits for the window's
            # thread to be up, so that its greeting on stdout is silenced too
            pybullet.configureDebugVisualizer(pybullet.COV_ENABLE_GUI, 0, physicsClientId=client)
            pybullet.getDebugVisualizerCamera(physicsClientId=client)
    if client < 0:  # pragma: no cover - a display that refuses an OpenGL window
        raise InputError("--gui: PyBullet could not open its window on this display "
                         f"(DISPLAY={os.environ.get('DISPLAY')!r}); run without --gui")
    return pybullet, client


def disconnect(pybullet: ModuleType, client: int) -> None:
    """Close the client (the GUI's threads report their ending on stdout: silenced too)."""
    with _silenced():
        pybullet.disconnect(physicsClientId=client)


def require_display() -> None:
    """PyBullet's GUI is an X11 window: refuse (one line, exit 2) where there is no display,
    rather than let it abort the process or run headless by surprise."""
    if not os.environ.get("DISPLAY"):
        raise InputError("--gui: no display to open PyBullet's window on (DISPLAY is not set); run "
                         "without --gui, or on a desktop, or under a virtual display (xvfb-run jattn ...)")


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
