"""An eye's view for the renderer -- the whole image, or a window of it -- and the projection
arithmetic behind windows (``Scene.window_view``, ``Scene.fovea_view``) and the sensor's margin."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class EyeView:
    """What the renderer needs for one eye's image (or a window of it); ``perception.camera``
    derives the camera model from the same matrices."""

    view_gl: np.ndarray  # 4x4 row-major, world -> GL eye coordinates
    projection_gl: np.ndarray  # 4x4 row-major
    width_px: int
    height_px: int
    corner_uv: tuple[int, int] = (0, 0)  # a window's top-left pixel in the whole image



def window_of(full: EyeView, corner_uv: tuple[int, int], size_px: tuple[int, int]) -> EyeView:
    """The window of ``full`` (a whole image's view) with top-left pixel ``corner_uv`` and
    ``size_px`` (w, h): an off-axis projection of just those pixels."""
    (u0, v0), (w, h) = corner_uv, size_px
    scale_x, scale_y = w / full.width_px, h / full.height_px
    centre_x = 2 * u0 / full.width_px - 1 + scale_x
    centre_y = 1 - 2 * v0 / full.height_px - scale_y
    projection = full.projection_gl.copy()
    projection[0, 0] /= scale_x
    projection[0, 2] = (projection[0, 2] + centre_x) / scale_x
    projection[1, 1] /= scale_y
    projection[1, 2] = (projection[1, 2] + centre_y) / scale_y
    return EyeView(full.view_gl, projection, w, h, (u0, v0))


def padded(view: EyeView, margin_px: int) -> EyeView:
    """The same view with ``margin_px`` more pixels on every side, each pixel where it was (the
    projection's rows scaled: u' = u + margin, v' = v + margin)."""
    if margin_px == 0:
        return view
    width, height = view.width_px + 2 * margin_px, view.height_px + 2 * margin_px
    projection = view.projection_gl.copy()
    projection[0] *= view.width_px / width
    projection[1] *= view.height_px / height
    corner = (view.corner_uv[0] - margin_px, view.corner_uv[1] - margin_px)
    return EyeView(view.view_gl, projection, width, height, corner)


def gl_matrix(flat: list[float]) -> np.ndarray:
    """PyBullet's column-major 16 floats -> a row-major 4x4 matrix."""
    return np.array(flat, dtype=float).reshape(4, 4).T
