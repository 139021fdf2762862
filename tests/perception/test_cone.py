import numpy as np

from jattn.perception.cone import fit_cone


def _rim(direction, rho, azimuths):
    helper = np.array([1.0, 0, 0])
    u = np.cross(direction, helper)
    u /= np.linalg.norm(u)
    v = np.cross(direction, u)
    rays = (np.cos(rho) * direction[None, :]
            + np.sin(rho) * (np.cos(azimuths)[:, None] * u + np.sin(azimuths)[:, None] * v))
    return rays / np.linalg.norm(rays, axis=1, keepdims=True)


def test_cone_through_a_partly_hidden_rim_is_recovered():
    direction = np.array([0.3, -0.2, 1.0])
    direction /= np.linalg.norm(direction)
    rho = 0.06
    visible = _rim(direction, rho, np.linspace(0, 1.3 * np.pi, 80))  # 65% of the rim
    # The occluder's straight edge closes the outline: rays along a chord, not on the rim.
    ends = visible[[0, -1]]
    chord = np.linspace(0, 1, 30)[:, None] * (ends[1] - ends[0]) + ends[0]
    chord /= np.linalg.norm(chord, axis=1, keepdims=True)
    cone = fit_cone(np.vstack([visible, chord]), focal_px=160.0, rng=np.random.default_rng(1))
    assert cone is not None
    # The visible part's centroid would be degrees off; the rim's cone is not.
    assert np.degrees(np.arccos(cone.direction @ direction)) < 0.05
    assert abs(cone.angular_radius_rad - rho) < 1e-3
    assert 0.6 < cone.rim_coverage < 0.75


def test_no_cone_from_a_straight_line():
    line = np.stack([np.linspace(-0.2, 0.2, 40), np.full(40, 0.1), np.ones(40)], axis=1)
    line /= np.linalg.norm(line, axis=1, keepdims=True)
    cone = fit_cone(line, focal_px=160.0, rng=np.random.default_rng(1))
    assert cone is None or cone.rim_coverage < 0.5
