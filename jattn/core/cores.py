"""Core leases: the processes of stages that run side by side compute on at most one core each.

``make all`` runs independent stages at once (one per core), and a stage splits its own work
over processes (``--jobs``). Without a shared budget, two stages of two workers each would put
four computing processes on two cores: each runs at half speed, memory and caches are shared
four ways, and a stage's time says nothing about its work. With ``JATTN_CORE_LEASES`` naming a
folder (the Makefile sets it for the rules it runs in parallel), every unit of work -- a
stage's compute in its own process, each task of its workers -- holds one of ``os.cpu_count()``
leases while it computes: file locks there, released by the kernel when a process dies. A unit
waits for a free lease, so a worker started beside another stage's computes only when a core
is free, and takes the core as soon as one is. A stage off the critical path
(``JATTN_CORE_PRIORITY=later``) takes a free core only while no other unit waits: it fills the
cores the chain to the evaluation leaves idle. Without ``JATTN_CORE_LEASES``, leases are free.

A process holds at most one lease: a lease asked for inside another (a stage's tasks run in
its own process with ``--jobs 1``) is the outer one.
"""

from __future__ import annotations

import fcntl
import functools
import os
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

LEASES_VARIABLE = "JATTN_CORE_LEASES"
# "later": this process's units give a free core to any unit of another stage that waits for one
# (the Makefile's rules off the critical path: reach-curve, compare-learners).
PRIORITY_VARIABLE = "JATTN_CORE_PRIORITY"
POLL_S = 0.02  # how often a waiting unit looks for a free lease (units last seconds)
KEEP_S = 5.0  # a core a first unit left stays free this long for the next (seen 1-4 s later)

_held = 0  # this process's nesting depth of leases


def cores() -> int:
    """The leases there are: this machine's cores."""
    return os.cpu_count() or 1


@contextmanager
def lease() -> Iterator[None]:
    """Hold one of the core leases while the block computes (free without ``JATTN_CORE_LEASES``)."""
    global _held
    folder = os.environ.get(LEASES_VARIABLE)
    if not folder or _held:
        _held += 1
        try:
            yield
        finally:
            _held -= 1
        return
    Path(folder).mkdir(parents=True, exist_ok=True)
    handle = _acquire(Path(folder))
    _held += 1
    try:
        yield
    finally:
        _held -= 1
        if os.environ.get(PRIORITY_VARIABLE) != "later":
            os.utime(handle)  # kept a moment for the next unit that goes first (_kept_for_the_next)
        fcntl.flock(handle, fcntl.LOCK_UN)
        os.close(handle)


def _acquire(folder: Path) -> int:
    """A locked lease file's descriptor, waiting until one is free; a unit of ``later`` priority
    takes a free one only while no other unit waits for one."""
    slots = [folder / f"core-{k}.lock" for k in range(cores())]
    later = os.environ.get(PRIORITY_VARIABLE) == "later"
    waiting = os.open(folder / "waiting.lock", os.O_RDWR | os.O_CREAT, 0o644)
    try:
        if not later:  # shared: seen by the later units, which hold it exclusively to look
            fcntl.flock(waiting, fcntl.LOCK_SH)
        while True:
            if not later or _nobody_waits(waiting):
                for slot in slots:
                    if later and _kept_for_the_next(slot):
                        continue
                    handle = os.open(slot, os.O_RDWR | os.O_CREAT, 0o644)
                    try:
                        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
                        return handle
                    except BlockingIOError:
                        os.close(handle)
            time.sleep(POLL_S)
    finally:
        os.close(waiting)  # and with it its lock


def _kept_for_the_next(slot: Path) -> bool:
    """Whether a unit that goes first left this core a moment ago: it stays free for the next stage
    of its chain (make starts it, and it loads its inputs, within seconds), which a long unit of later priority
    would otherwise hold for all of its length."""
    try:
        return time.time() - slot.stat().st_mtime < KEEP_S
    except FileNotFoundError:
        return False


def _nobody_waits(waiting: int) -> bool:
    try:
        fcntl.flock(waiting, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        return False
    fcntl.flock(waiting, fcntl.LOCK_UN)
    return True


class Leased:
    """``function`` run under a core lease: for the tasks a stage hands to its workers."""

    def __init__(self, function: Callable[..., Any]):
        self.function = function
        functools.update_wrapper(self, function)

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        with lease():
            return self.function(*args, **kwargs)
