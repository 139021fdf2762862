"""What a run folder promises its writers and readers (docs/artifacts.md).

- **One writer per artifact.** A stage holds ``<run>/.<artifact>.lock`` (``fcntl.flock``,
  exclusive) from before it loads its inputs until its artifact is in place; a second writer
  of the same artifact exits at once (exit 2) with one line naming the holder's pid and
  command. Different stages of one run may run at once -- make does so on both cores -- and
  a kill releases the lock with the process.
- **Commits and reads do not interleave.** Replacing an artifact's files holds the run's
  ``<run>/.lock`` exclusively, for milliseconds; reading one holds it shared.
- **A writer finds out before the compute** what it can: the run folder is a folder, its
  name fits the filesystem, it and the artifact's existing files can be written.
"""

from __future__ import annotations

import errno
import fcntl
import os
import re
import sys
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from jattn.core.errors import InputError

# NAME_MAX is 255 on Linux and macOS; the longest file jattn writes in a run folder is a
# temporary ``.<artifact>.<suffix>.<random>.tmp`` beside its artifact, < 55 characters.
MAX_NAME_CHARS = 200


@contextmanager
def run_lock(run_dir: Path, exclusive: bool) -> Iterator[None]:
    """The run's commit lock: exclusive to replace files, shared to read a consistent pair. A run
    folder that does not exist (or cannot be locked, e.g. read-only) is read without it."""
    path = run_dir / ".lock"
    try:
        if exclusive:
            handle = os.open(path, os.O_RDWR | os.O_CREAT, 0o666)
        elif path.exists():
            handle = os.open(path, os.O_RDONLY)
        else:
            handle = os.open(path, os.O_RDWR | os.O_CREAT, 0o666) if run_dir.is_dir() else None
    except OSError:
        if exclusive:
            raise
        handle = None
    if handle is None:
        yield
        return
    try:
        fcntl.flock(handle, fcntl.LOCK_EX if exclusive else fcntl.LOCK_SH)
        yield
    finally:
        os.close(handle)  # closing releases the lock


@contextmanager
def writing(run_dir: Path, artifact: str, command: str) -> Iterator[None]:
    """Hold ``artifact``'s writer lock in ``run_dir`` (made ready for writing first) while the
    block computes and writes it.

    Raises:
        InputError: the folder cannot be written (see ``prepare``), or another process holds
            the lock; the message names its pid and command.
    """
    new = [folder for folder in (run_dir, *run_dir.parents) if not folder.exists()]
    prepare(run_dir, artifact)
    path = run_dir / f".{artifact}.lock"
    handle = os.open(path, os.O_RDWR | os.O_CREAT, 0o666)
    try:
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise InputError(f"{run_dir / artifact}.npz is being written by {_holder(handle)}; wait for it "
                             "to finish, or write to another run with --run NAME") from None
        os.ftruncate(handle, 0)
        os.pwrite(handle, f"pid {os.getpid()} (`{command}`)\n".encode(), 0)
        try:
            yield
        except BaseException:
            if new:  # a run this writer began and did not write: leave no empty folder behind
                _remove_empty(new, (path, run_dir / ".lock"))
            raise
        finally:
            os.ftruncate(handle, 0)  # still held: the next writer's rival never reads this one
    finally:
        os.close(handle)  # releases the lock


def _holder(handle: int) -> str:
    """Who holds the lock, as it wrote itself into the file at once after taking it. A moment's
    wait covers a holder that has the lock but has not written yet (the file is empty, or names a
    writer that was killed and is no more)."""
    for _ in range(100):
        text = os.pread(handle, 200, 0).decode("utf-8", "replace").strip()
        named = re.match(r"pid (\d+)", text)
        if named and _alive(int(named.group(1))):
            return text
        time.sleep(0.01)
    return "another process"


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's: alive
        return True
    return True


def _remove_empty(folders: list[Path], own: tuple[Path, ...]) -> None:
    """Remove the lock files this writer made and the ``folders`` it made (innermost first) that
    hold nothing else."""
    for file in own:
        file.unlink(missing_ok=True)
    for folder in folders:
        try:
            folder.rmdir()
        except OSError:
            return


def prepare(run_dir: Path, artifact: str | None = None) -> None:
    """Make ``run_dir`` and check that it and ``artifact``'s files can be written, so that a stage
    refuses before its compute rather than after it.

    Raises:
        InputError: a file where the folder should be, a name too long, a read-only or
            otherwise unwritable folder, or an artifact file that cannot be replaced.
    """
    too_long = [part for part in run_dir.parts if len(part) > MAX_NAME_CHARS]
    if too_long:
        raise InputError(f"run folder name {too_long[0][:40]}... is {len(too_long[0])} characters long; "
                         f"use a name of at most {MAX_NAME_CHARS} (--run NAME or run.name)")
    for folder in (*reversed(run_dir.parents), run_dir):
        if folder.exists() and not folder.is_dir():
            raise InputError(f"{folder} is a file, not a folder: remove it, or use another run "
                             "(--run NAME or run.name)")
    try:
        run_dir.mkdir(parents=True, exist_ok=True)
        handle, probe = tempfile.mkstemp(prefix=".write-probe.", dir=run_dir)
        os.close(handle)
        os.unlink(probe)
    except OSError as exc:
        raise InputError(f"cannot write in {run_dir} ({os_reason(exc)}); make it writable, or use "
                         "another run (--run NAME)") from None
    for suffix in (("npz", "yaml") if artifact else ()):
        path = run_dir / f"{artifact}.{suffix}"
        if path.is_dir():
            raise InputError(f"{path} is a folder where jattn keeps an artifact file; remove it")
        try:
            if path.exists():
                with open(path, "ab"):  # opening to append changes nothing; an immutable file refuses
                    pass
        except OSError as exc:
            raise InputError(f"cannot replace {path} ({os_reason(exc)}); make it writable") from None


def fsync_folder(folder: Path) -> None:
    """Make the renames in ``folder`` durable (a power cut after a commit keeps it)."""
    if sys.platform.startswith("win"):  # pragma: no cover - folders cannot be opened there
        return
    handle = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(handle)
    except OSError as exc:  # some filesystems refuse fsync on a folder; the data are synced
        if exc.errno not in (errno.EINVAL, errno.EBADF):
            raise
    finally:
        os.close(handle)


def os_reason(exc: OSError) -> str:
    """An OSError's reason in a few words ("No space left on device")."""
    return exc.strerror or type(exc).__name__
