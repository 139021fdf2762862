import warnings

import numpy as np

from jattn.perception.camera import PinholeCamera
from jattn.perception.stereo import triangulate

K = np.array([[150.0, 0, 160], [0, 150.0, 120], [0, 0, 1]])
LEFT = PinholeCamera(K=K, R=np.eye(3), t=np.zeros(3), width_px=320, height_px=240)
RIGHT = PinholeCamera(K=K, R=np.eye(3), t=np.array([-0.04, 0.0, 0.0]), width_px=320, height_px=240)


def test_a_point_triangulates_back_to_itself():
    point = np.array([[0.05, 0.1, 0.4]])
    points, errors = triangulate(LEFT, RIGHT, LEFT.project(point)[0], RIGHT.project(point)[0])
    np.testing.assert_allclose(points, point, atol=1e-9)
    assert errors[0] < 1e-6


def test_parallel_rays_are_at_infinity_not_a_position():
    """The same pixel in both parallel eyes: no disparity, no depth -- and no numpy warnings."""
    pixel = np.array([[200.0, 100.0]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        points, errors = triangulate(LEFT, RIGHT, pixel, pixel)
    assert np.isinf(errors[0])


def test_a_degenerate_solution_is_refused_without_numpy_warnings(monkeypatch):
    """w = 0 (a point at infinity) or NaN (a degenerate pixel) from the DLT: an infinite error."""
    import jattn.perception.stereo as stereo

    solution = np.array([[1.0, np.nan, 0.2], [2.0, 0.0, 0.1], [3.0, 0.0, 0.4], [0.0, np.nan, 1.0]])
    monkeypatch.setattr(stereo.cv2, "triangulatePoints", lambda *args: solution)
    pixels = np.array([[200.0, 100.0], [10.0, 10.0], [160.0, 120.0]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        points, errors = triangulate(LEFT, RIGHT, pixels, pixels)
    assert np.isinf(errors[:2]).all() and np.isfinite(errors[2])
    np.testing.assert_allclose(points[2], [0.2, 0.1, 0.4])
