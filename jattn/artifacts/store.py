"""Versioned, self-describing stage outputs: ``<run>/<name>.npz`` + ``<name>.yaml``.

The npz holds arrays; the YAML beside it (its header) holds provenance (schema, version, git
commit, seed, resolved config and its digest, digests of the inputs), the npz digest and the
stage's metrics (docs/artifacts.md). The npz bytes depend on the data only.

An artifact is replaced as a whole (``_commit``): its new header is written first under a
second name (``.<name>.yaml.pending``), then the npz is renamed into place -- the commit --
then the header. A reader takes as the npz's header whichever of the two records its digest,
so a writer stopped at any instant leaves the old artifact or the new one, never a mix.
Loads refuse anything missing, corrupt, stale or of an unknown schema major with an
``InputError`` that says what to rerun.
"""

from __future__ import annotations

import datetime as _dt
import os
import tempfile
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from jattn import __version__
from jattn.artifacts.digests import config_digest, npz_bytes, plain, sha256_bytes, sha256_file
from jattn.artifacts.provenance import git_state, library_versions
from jattn.artifacts.run_folder import fsync_folder, os_reason, prepare, run_lock
from jattn.core.errors import InputError
from jattn.core.yaml_file import safe_load


@dataclass(frozen=True)
class Artifact:
    """A loaded artifact: its arrays and its YAML metadata."""

    arrays: dict[str, np.ndarray]
    meta: dict[str, Any]

    @property
    def metrics(self) -> dict[str, Any]:
        return self.meta.get("metrics", {})


def write_artifact(
    run_dir: Path,
    name: str,
    arrays: dict[str, np.ndarray],
    *,
    schema: str,
    seed: int,
    config: dict[str, Any],
    metrics: dict[str, Any],
    inputs: dict[str, str] | None = None,
    wall_s: float | None = None,
) -> Path:
    """Write ``run_dir/name.npz`` and ``name.yaml`` atomically; returns the npz path.

    Args:
        run_dir: the run folder (created if missing).
        name: artifact name, e.g. ``"babble"``.
        arrays: the data, SI units, robot frame.
        schema: ``"jattn.<name>/<major>"``.
        seed: the run seed the stage used.
        config: the resolved config section(s) the stage used.
        metrics: snake_case names with unit suffixes -> numbers.
        inputs: upstream artifact name -> the sha256 of its npz as it was loaded.
        wall_s: how long the stage computed, in seconds of wall time (recorded as
            ``compute_wall_s``, for docs/measurements.md; not part of the data).
    """
    run_dir.mkdir(parents=True, exist_ok=True)
    payload = npz_bytes(arrays)
    meta: dict[str, Any] = {
        "schema": schema,
        "jattn_version": __version__,
        "created_utc": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "git": git_state(),
        "versions": library_versions(),
        "seed": int(seed),
        "config": plain(config),
        "config_sha256": config_digest(config),
        "inputs": dict(sorted((inputs or {}).items())),
        "npz_sha256": sha256_bytes(payload),
        "metrics": plain(metrics),
    }
    if wall_s is not None:
        meta["compute_wall_s"] = round(float(wall_s), 1)
    prepare(run_dir, name)
    npz_path = run_dir / f"{name}.npz"
    had = npz_path.is_file()
    try:
        with run_lock(run_dir, exclusive=True):
            _commit(run_dir, name, payload, yaml.safe_dump(meta, sort_keys=False).encode("utf-8"))
    except _HeaderNotReplaced as exc:
        raise InputError(f"{npz_path} is written but {npz_path.with_suffix('.yaml')} could not be replaced "
                         f"({os_reason(exc.error)}); the artifact loads (its header waits in "
                         f"{_pending(run_dir, name).name}): make the file writable") from None
    except OSError as exc:
        held = f"the run still holds its previous {name}" if had else f"no {name} was written"
        raise InputError(f"cannot write {npz_path} ({os_reason(exc)}); {held}") from None
    return npz_path


class _HeaderNotReplaced(Exception):
    def __init__(self, error: OSError):
        self.error = error


def _step(done: str) -> None:
    """Called after each write and rename of a commit: a fault-injection point for the tests
    (they replace it to kill the writer there); does nothing."""


def _pending(run_dir: Path, name: str) -> Path:
    return run_dir / f".{name}.yaml.pending"


def _commit(run_dir: Path, name: str, payload: bytes, header: bytes) -> None:
    """Replace ``name``'s npz and header (under the run's commit lock)."""
    for leftover in run_dir.glob(f".{name}.*.tmp"):  # of a writer killed mid-write
        leftover.unlink(missing_ok=True)
    pending = _pending(run_dir, name)
    _atomic_write(pending, header)
    _atomic_write(run_dir / f"{name}.npz", payload)  # the commit: from here the run holds the new one
    try:
        os.replace(pending, run_dir / f"{name}.yaml")
    except OSError as exc:
        raise _HeaderNotReplaced(exc) from exc
    _step(f"{name}.yaml replaced")
    fsync_folder(run_dir)


def commit_files(run_dir: Path, name: str, payload: bytes, header: bytes) -> None:
    """Replace ``name`` in ``run_dir`` with an npz and a header written elsewhere (a sweep's
    worker sends them), as a write replaces it; refused if the header is not the npz's."""
    try:
        meta = safe_load(header.decode("utf-8"))
    except (yaml.YAMLError, UnicodeDecodeError):
        meta = None
    if not isinstance(meta, dict) or meta.get("npz_sha256") != sha256_bytes(payload):
        raise InputError(f"{name}.yaml does not record the sha256 of the {name}.npz sent with it")
    prepare(run_dir, name)
    with run_lock(run_dir, exclusive=True):
        _commit(run_dir, name, payload, header)


def link_artifact(source_dir: Path, target_dir: Path, name: str) -> None:
    """Give ``target_dir`` the artifact ``name`` of ``source_dir`` (hard links where the filesystem
    allows, else copies), replaced as a whole as a write replaces it."""
    prepare(target_dir, name)
    with run_lock(source_dir, exclusive=False), run_lock(target_dir, exclusive=True):
        _, header = _header(source_dir, name, sha256_file(source_dir / f"{name}.npz"))
        if header is None:
            raise InputError(f"{source_dir / name}.npz has no header that belongs to it; rerun its stage")
        pending = _pending(target_dir, name)
        link_file(header, pending)
        link_file(source_dir / f"{name}.npz", target_dir / f"{name}.npz")
        os.replace(pending, target_dir / f"{name}.yaml")
        fsync_folder(target_dir)


def link_file(source: Path, target: Path) -> None:
    """``target`` becomes ``source``'s content in one rename: a hard link, else a copy."""
    import shutil

    target.parent.mkdir(parents=True, exist_ok=True)
    temporary = target.with_name(f".{target.name.lstrip('.')}.link.tmp")
    temporary.unlink(missing_ok=True)
    try:
        os.link(source, temporary)
    except OSError:
        shutil.copy2(source, temporary)
    os.replace(temporary, target)


def load_artifact(run_dir: Path, name: str, schema: str, config: dict[str, Any] | None = None,
                  rerun: str = "the stage that writes it") -> Artifact:
    """Load and verify ``run_dir/name.{npz,yaml}``.

    Args:
        config: config sections the caller works with; each must equal the section
            the artifact was made with (e.g. ``world``: a model of another body is stale).
        rerun: the command that writes it, for the messages (the stage registry knows it).

    Raises:
        InputError: missing files, unreadable YAML, a schema of another name or
            major version, an npz whose digest differs from the recorded one, an
            input artifact that changed since this one was made, or a config
            section that differs from the one it was made with.
    """
    with run_lock(run_dir, exclusive=False):
        artifact, header = _load(run_dir, name, schema, config, rerun)
    if header == _pending(run_dir, name):
        _roll_forward(run_dir, name)
    return artifact


def read_header(run_dir: Path, name: str) -> dict[str, Any] | None:
    """``name``'s header (its provenance and metrics) as its npz has it, or None if it has none that
    reads: what a summary of several runs reads, without the arrays or their checks."""
    npz_path = run_dir / f"{name}.npz"
    if not npz_path.is_file():
        return None
    with run_lock(run_dir, exclusive=False):
        meta, _ = _header(run_dir, name, sha256_file(npz_path))
    return meta


def _header(run_dir: Path, name: str, digest: str) -> tuple[dict[str, Any] | None, Path | None]:
    """The header that records the npz digest ``digest``, and where it is: the header file, or
    the one a writer stopped after its commit left pending; (None, None) if neither does."""
    for path in (run_dir / f"{name}.yaml", _pending(run_dir, name)):
        meta = _read_yaml(path)
        if isinstance(meta, dict) and "schema" in meta and meta.get("npz_sha256") == digest:
            return meta, path
    return None, None


def _read_yaml(path: Path) -> Any:
    try:
        return safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError, UnicodeDecodeError):
        return None


def _refuse_header(run_dir: Path, name: str, schema: str, rerun: str) -> None:
    """Why no header belongs to the npz, as one line: the header file missing, unreadable, not
    one, of another schema, or recording another npz (then the npz is what changed)."""
    npz_path, yaml_path = run_dir / f"{name}.npz", run_dir / f"{name}.yaml"
    if not yaml_path.is_file():
        raise InputError(f"{yaml_path} not found; run `{rerun}` first")
    try:
        meta = safe_load(yaml_path.read_text(encoding="utf-8"))
    except (yaml.YAMLError, UnicodeDecodeError) as exc:
        raise InputError(f"{yaml_path} is not valid YAML ({_first_line(exc)}); rerun `{rerun}`") from None
    if not isinstance(meta, dict) or "schema" not in meta or "npz_sha256" not in meta:
        raise InputError(f"{yaml_path} is not a jattn artifact header; rerun `{rerun}`")
    _check_schema(yaml_path, str(meta["schema"]), schema, rerun)
    raise InputError(f"{npz_path} is corrupt (its sha256 differs from {yaml_path.name}); rerun `{rerun}`")


def _roll_forward(run_dir: Path, name: str) -> None:
    """Put a header a stopped writer left pending in its place, if it still belongs to the npz
    (best effort: a read-only run is read as it is)."""
    try:
        with run_lock(run_dir, exclusive=True):
            _, where = _header(run_dir, name, sha256_file(run_dir / f"{name}.npz"))
            if where == _pending(run_dir, name):
                os.replace(where, run_dir / f"{name}.yaml")
    except OSError:
        pass


def _load(run_dir: Path, name: str, schema: str, config: dict[str, Any] | None,
          rerun: str) -> tuple[Artifact, Path]:
    npz_path = run_dir / f"{name}.npz"
    if not npz_path.is_file():
        raise InputError(f"{npz_path} not found; run `{rerun}` first")
    meta, header = _header(run_dir, name, sha256_file(npz_path))
    if meta is None or header is None:
        _refuse_header(run_dir, name, schema, rerun)
    _check_schema(header, str(meta["schema"]), schema, rerun)
    for upstream, recorded in (meta.get("inputs") or {}).items():
        upstream_path = run_dir / f"{upstream}.npz"
        if not upstream_path.is_file() or sha256_file(upstream_path) != recorded:
            raise InputError(
                f"{npz_path} is stale: {upstream_path.name} changed since it was made; rerun `{rerun}`"
            )
    for section, wanted in (config or {}).items():
        if (meta.get("config") or {}).get(section) != plain(wanted):
            raise InputError(f"{npz_path} is stale: it was made with another `{section}` config "
                             f"section than this one; rerun `{rerun}`")
    try:
        with np.load(npz_path, allow_pickle=False) as archive:
            arrays = {key: archive[key] for key in archive.files}
    except (OSError, ValueError, zipfile.BadZipFile) as exc:
        raise InputError(f"{npz_path} cannot be read ({_first_line(exc)}); rerun `{rerun}`") from exc
    return Artifact(arrays=arrays, meta=meta), header


def _check_schema(yaml_path: Path, found: str, expected: str, rerun: str) -> None:
    found_name, _, found_major = found.partition("/")
    expected_name, _, expected_major = expected.partition("/")
    if found_name != expected_name:
        raise InputError(f"{yaml_path} has schema {found}, expected {expected}; rerun `{rerun}`")
    if found_major != expected_major:
        raise InputError(
            f"{yaml_path} has schema {found}, this jattn reads {expected}; rerun `{rerun}`"
        )


def _atomic_write(path: Path, data: bytes) -> None:
    """Write to a temporary file in the same folder, then rename over ``path``.

    The file gets the mode ``open()`` would give it (0666 less the umask), not the private
    0600 of a temporary file, so that a shared ``runs/`` folder stays readable.
    """
    handle, tmp_name = tempfile.mkstemp(prefix=f".{path.name.lstrip('.')}.", suffix=".tmp", dir=path.parent)
    try:
        os.fchmod(handle, 0o666 & ~_umask())
        with os.fdopen(handle, "wb") as tmp:
            tmp.write(data)
            tmp.flush()
            os.fsync(tmp.fileno())
        _step(f"{path.name} written")
        os.replace(tmp_name, path)
        _step(f"{path.name} replaced")
    except BaseException:
        Path(tmp_name).unlink(missing_ok=True)
        raise


def _umask() -> int:
    mask = os.umask(0)  # the only way to read it is to set it
    os.umask(mask)
    return mask


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Atomically write any output file (figures, reports) the same way artifacts are written."""
    path.parent.mkdir(parents=True, exist_ok=True)
    _atomic_write(path, data)


def _first_line(exc: BaseException) -> str:
    return str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
