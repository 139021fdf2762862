"""Where jattn's own files are -- the project folder, its runs folder, default config and data --
resolved here once, never from the working directory: ``jattn`` and ``gymnasium.make`` find the
same run from any folder.

- **The project** is the checkout that holds this package (an editable install, or code run in
  the checkout), else the folder pip installed it from (its install record, PEP 610's
  ``direct_url.json``) while that still holds a jattn checkout. An install from an index has
  none: then a runs folder and a config must be named.
- **The runs folder** is the project's ``runs/``, or ``$JATTN_RUNS`` when set (a relative one is
  taken from the working directory of the moment: the test suite runs each test in a folder of
  its own that way; the Makefile sets it to its own ``runs/``).

Standard library only: ``jattn.make.run_name`` runs before the project's dependencies exist.
"""

from __future__ import annotations

import json
import os
from functools import cache
from pathlib import Path
from urllib.parse import unquote, urlparse

from jattn.core.errors import InputError

PACKAGE = Path(__file__).resolve().parents[1]  # the jattn package's folder (its code)
RUNS_VARIABLE = "JATTN_RUNS"
_CONFIG = Path("configs") / "default.yaml"


def _is_project(folder: Path) -> bool:
    return (folder / "pyproject.toml").is_file() and (folder / _CONFIG).is_file()


def _installed_from() -> Path | None:
    """The local folder pip installed jattn from, as its install record says (None: no record,
    or not a local folder)."""
    from importlib import metadata

    try:
        record = metadata.distribution("jattn").read_text("direct_url.json")
        url = json.loads(record or "{}").get("url", "")
    except (metadata.PackageNotFoundError, ValueError, AttributeError):
        return None
    parsed = urlparse(url)
    return Path(unquote(parsed.path)) if parsed.scheme == "file" and parsed.path else None


@cache
def project() -> Path | None:
    """The jattn checkout this package belongs to, or None (an install from an index)."""
    for candidate in (PACKAGE.parent, _installed_from()):
        if candidate is not None and _is_project(candidate):
            return candidate
    return None


def _needed(what: str) -> Path:
    root = project()
    if root is None:
        raise InputError(f"this jattn is not installed from a checkout, so it has no {what}: install it "
                         f"from one (pip install -e PATH), or set {RUNS_VARIABLE} and pass --config")
    return root


def runs() -> Path:
    """The folder the run folders are in: ``$JATTN_RUNS``, else the project's ``runs/`` -- relative
    to the working directory when it is inside it (so that messages say ``runs/default/...`` in
    the checkout), else absolute."""
    named = os.environ.get(RUNS_VARIABLE)
    folder = Path(named).absolute() if named else _needed("runs/ folder") / "runs"
    try:
        return folder.relative_to(Path.cwd())
    except (ValueError, OSError):  # elsewhere, or the working directory is gone
        return folder


def run_folder(name: str) -> Path:
    """``runs/<name>/`` (a run, or a sweep's point ``SWEEP/POINT``)."""
    return runs() / name


def default_config() -> Path:
    """The project's ``configs/default.yaml``: the paper's experiment."""
    return _needed("configs/default.yaml") / _CONFIG


def calibration_file() -> Path:
    """The project's ``configs/calibrations/doniec2006.yaml``: the paper's numbers against the invented
    parameters."""
    return _needed("configs/calibrations/doniec2006.yaml") / "configs" / "calibrations" / "doniec2006.yaml"


def data_file(name: str) -> Path:
    """A file of the project's ``data/`` (the paper's numbers, the reference worlds)."""
    return _needed(f"data/{name}") / "data" / name
