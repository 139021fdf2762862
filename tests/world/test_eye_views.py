"""The scene computes an eye's view once per gaze: what it gives is what a fresh computation would."""

import numpy as np

from jattn.world.nico.model import Gaze
from jattn.world.scene import Scene


def _fresh(scene: Scene, side: str):
    scene._eye_views.pop(side, None)
    return scene.eye_view(side)


def test_an_eye_view_follows_the_head_and_not_the_arm(ci_config):
    with Scene(ci_config.world) as scene:
        before = scene.eye_view("left")
        scene.set_arm(np.full(6, 0.4))  # the arm moves: the eyes do not
        np.testing.assert_array_equal(scene.eye_view("left").view_gl, _fresh(scene, "left").view_gl)
        np.testing.assert_array_equal(scene.eye_view("left").view_gl, before.view_gl)
        scene.set_gaze(Gaze().turned(neck_yaw=10.0))  # the head turns: a new view
        turned = scene.eye_view("left")
        assert not np.allclose(turned.view_gl, before.view_gl)
        np.testing.assert_array_equal(turned.view_gl, _fresh(scene, "left").view_gl)
