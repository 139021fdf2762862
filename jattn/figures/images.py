"""Writing RGB images as PNG files, atomically and byte-for-byte repeatably."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from jattn.artifacts.store import atomic_write_bytes


def write_png(path: Path, image_rgb: np.ndarray) -> Path:
    ok, encoded = cv2.imencode(".png", cv2.cvtColor(image_rgb, cv2.COLOR_RGB2BGR))
    if not ok:  # pragma: no cover - OpenCV cannot fail on a uint8 RGB image
        raise RuntimeError(f"PNG encoding failed for {path}")
    atomic_write_bytes(path, encoded.tobytes())
    return path


def label(image_rgb: np.ndarray, text: str) -> np.ndarray:
    """The image with ``text`` in its top-left corner."""
    out = image_rgb.copy()
    cv2.putText(out, text, (10, 28), cv2.FONT_HERSHEY_SIMPLEX, 0.8, (0, 0, 0), 2, cv2.LINE_AA)
    return out
