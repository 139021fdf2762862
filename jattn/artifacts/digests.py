"""What an artifact's bytes and its header's digests are made of: sha256 of bytes, files and
configs, and the npz file written so that its bytes depend on the data only."""

from __future__ import annotations

import hashlib
import io
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
import yaml

# A fixed zip timestamp (the earliest zip can store) makes npz bytes depend on the data only.
_ZIP_EPOCH = (1980, 1, 1, 0, 0, 0)


def sha256_bytes(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def sha256_file(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def config_digest(config: dict[str, Any]) -> str:
    """sha256 of a config mapping in a canonical YAML form (sorted keys)."""
    text = yaml.safe_dump(plain(config), sort_keys=True, default_flow_style=False)
    return sha256_bytes(text.encode("utf-8"))


def npz_bytes(arrays: dict[str, np.ndarray]) -> bytes:
    """The npz file for ``arrays`` (loadable by ``np.load``), identical for identical data."""
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_STORED) as archive:
        for key in sorted(arrays):
            value = np.asarray(arrays[key])
            if value.dtype == object:
                raise TypeError(f"array {key!r} has dtype object; artifacts hold plain arrays only")
            member = io.BytesIO()
            np.lib.format.write_array(member, value, allow_pickle=False)
            archive.writestr(zipfile.ZipInfo(f"{key}.npy", date_time=_ZIP_EPOCH), member.getvalue())
    return buffer.getvalue()


def plain(value: Any) -> Any:
    """Convert numpy scalars/arrays and tuples into plain YAML-safe Python values."""
    if isinstance(value, dict):
        return {str(key): plain(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(item) for item in value]
    if isinstance(value, np.ndarray):
        return plain(value.tolist())
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, float) and not np.isfinite(value):
        return None if np.isnan(value) else value
    return value
