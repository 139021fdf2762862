"""A ball looked for where Nico expects it is rendered and searched in a window of each eye
(robot/robot.py, ``see_ball(near_m=...)``): the same sighting as the whole images, or the
whole images' own when the window does not hold it."""

import numpy as np
import pytest

from jattn.robot.robot import Robot
from jattn.world.nico.model import Gaze
from jattn.world.scene import Scene
from tests.conftest import ideal_camera


@pytest.fixture
def ideal_nico(ci_config):
    """Nico with the camera sensor off: a window's pixels are the crop of the whole image's."""
    config = ci_config.__class__(**{**ci_config.__dict__, "world": ideal_camera(ci_config.world)})
    with Scene(config.world) as scene:
        yield Robot(scene, config.point)


def test_a_foveated_toy_is_where_the_whole_images_put_it(ideal_nico, ci_config, monkeypatch):
    robot = ideal_nico
    renders = []
    original = robot.scene.render

    def counting(*args, **kwargs):
        renders.append(args[2:4])  # (width, height)
        return original(*args, **kwargs)

    for toy in ci_config.world.toys.values():
        robot.look(Gaze.of(ci_config.point.table_gaze))
        first = robot.see_ball(toy.rgb, toy.radius_m)
        robot.look_at(first.position)
        whole = robot.see_ball(toy.rgb, toy.radius_m)
        renders.clear()
        monkeypatch.setattr(robot.scene, "render", counting)
        windowed = robot.see_ball(toy.rgb, toy.radius_m, near_m=first.position)
        monkeypatch.setattr(robot.scene, "render", original)
        np.testing.assert_allclose(windowed.position, whole.position, atol=1e-9)
        # Two renders (one per eye), each far smaller than the whole image.
        camera = ci_config.world.camera
        assert len(renders) == 2
        assert all(w * h < camera.width_px * camera.height_px / 4 for w, h in renders)


def test_a_ball_the_window_misses_is_searched_for_in_the_whole_images(ideal_nico, ci_config):
    robot = ideal_nico
    toy = next(iter(ci_config.world.toys.values()))
    robot.look(Gaze.of(ci_config.point.table_gaze))
    whole = robot.see_ball(toy.rgb, toy.radius_m)
    # Expected 15 cm off: its windows show the table, not the toy; the answer is still the toy.
    wrong = whole.position + np.array([0.15, 0.0, 0.0])
    missed = robot.see_ball(toy.rgb, toy.radius_m, near_m=wrong)
    np.testing.assert_allclose(missed.position, whole.position, atol=1e-9)
    # Expected behind Nico's eyes: no window at all, the whole images.
    behind = robot.see_ball(toy.rgb, toy.radius_m, near_m=robot.eyes_centre_m() - np.array([0.0, 0.0, 0.3]))
    np.testing.assert_allclose(behind.position, whole.position, atol=1e-9)


def test_the_hand_where_the_model_expects_it_is_the_hand_the_whole_images_see(ideal_nico, ci_config):
    robot = ideal_nico
    rng = np.random.default_rng(0)
    for _ in range(50):  # an arm pose whose hand both eyes see whole
        robot.pose_arm(robot.rest_rad + rng.uniform(-0.5, 0.5, 6))
        robot.look_at(robot.scene.true_hand_position())  # (a test may look where the truth is)
        whole = robot.see_hand()
        if whole.seen and not whole.partial:
            break
    assert whole.seen
    near = whole.position + np.array([0.01, -0.01, 0.005])  # a forward model a cm off
    np.testing.assert_allclose(robot.see_hand(near_m=near).position, whole.position, atol=1e-9)
