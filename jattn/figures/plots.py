"""Matplotlib set-up shared by all plots: headless, deterministic PNG output."""

from __future__ import annotations

import io
from pathlib import Path

from jattn.artifacts.store import atomic_write_bytes


def pyplot():
    """matplotlib.pyplot on the non-interactive Agg backend (imported only when plotting)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save(figure, path: Path) -> Path:
    """Write a figure as PNG without a timestamp in its metadata, then close it."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=120, bbox_inches="tight", metadata={"Software": None})
    pyplot().close(figure)
    atomic_write_bytes(path, buffer.getvalue())
    return path
