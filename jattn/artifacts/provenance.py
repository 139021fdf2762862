"""Where an artifact came from beyond its config and inputs: the code's commit and the library
versions its bytes depend on (recorded in every header)."""

from __future__ import annotations

import platform
import subprocess
from typing import Any

from jattn.core.paths import PACKAGE

# What the bytes depend on beyond jattn's code: "same config and seed, same bytes" holds with
# the same versions of these (and the same BLAS).
LIBRARIES = ("numpy", "scipy", "scikit-learn", "pybullet", "opencv-python-headless")


def library_versions() -> dict[str, str | None]:
    """Python's version and the installed versions of ``LIBRARIES`` (None: not installed), read
    from the installed distributions without importing them."""
    from importlib import metadata

    versions: dict[str, str | None] = {"python": platform.python_version()}
    for name in LIBRARIES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = None
    return versions


def git_state() -> dict[str, Any]:
    """Commit and dirty flag of the checkout jattn runs from (nulls outside a checkout)."""
    try:
        commit = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=PACKAGE, capture_output=True, text=True, timeout=10
        )
        if commit.returncode != 0:
            return {"commit": None, "dirty": None}
        status = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=PACKAGE, capture_output=True, text=True, timeout=10,
        )
        return {"commit": commit.stdout.strip(), "dirty": bool(status.stdout.strip())}
    except (OSError, subprocess.SubprocessError):
        return {"commit": None, "dirty": None}
