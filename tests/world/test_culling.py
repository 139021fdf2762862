"""The renderer draws only where the sought thing can be (world/culling.py, ``Scene.sought_view``
and ``Scene.render_her``): with the camera sensor off, a culled search gives the detections the
whole image gives, her client alone renders her windows' very pixels, and a window that another
body reaches is rendered in the scene's own client."""

import numpy as np
import pytest

from jattn.perception.headpose import WINDOW_PX, find_headset
from jattn.robot.robot import Robot
from jattn.world import culling
from jattn.world.nico.model import Gaze
from jattn.world.scene import Scene
from tests.conftest import ideal_camera

HER_HEAD_M = np.array([0.0, -0.1, 1.0])


@pytest.fixture
def ideal(ci_config):
    """Nico and her, the camera sensor off: a window's pixels are the crop of the whole image's."""
    with Scene(ideal_camera(ci_config.world)) as scene:
        scene.add_caregiver(HER_HEAD_M)
        yield Robot(scene, ci_config.point)


def _whole_and_culled(robot, balls):
    return robot.see_balls(balls, robot.eye_images()), robot.see_balls(balls)


def _same(whole, culled):
    assert whole.reason == culled.reason
    if whole.seen:
        np.testing.assert_allclose(culled.position, whole.position, atol=1e-9)


def test_a_culled_search_sees_what_the_whole_images_show(ideal, ci_config):
    robot, scene = ideal, ideal.scene
    marker, rng = ci_config.world.hand_marker, np.random.default_rng(3)
    hand = {"hand": (marker.right_rgb if ci_config.world.arm == "right" else marker.left_rgb, marker.radius_m)}
    lower = np.array([spec.lower_rad for spec in scene.arm_specs])
    upper = np.array([spec.upper_rad for spec in scene.arm_specs])
    gazes = [ci_config.babble.gaze, *ci_config.babble.search_gazes]
    reasons = set()
    for pose in range(40):
        robot.look(Gaze.of(gazes[pose % len(gazes)]))
        scene.set_arm(rng.uniform(lower, upper))
        whole, culled = _whole_and_culled(robot, hand)
        _same(whole["hand"], culled["hand"])
        reasons.add(whole["hand"].reason)
    assert None in reasons and len(reasons) > 1  # seen, and not seen for some reason
    robot.look(Gaze.of(ci_config.point.table_gaze))
    toys = {name: (toy.rgb, toy.radius_m) for name, toy in ci_config.world.toys.items()}
    whole, culled = _whole_and_culled(robot, toys)
    for name in toys:
        _same(whole[name], culled[name])


def test_nothing_is_rendered_when_no_sought_colour_is_in_view(ideal, ci_config, monkeypatch):
    robot, scene = ideal, ideal.scene
    robot.look(Gaze().turned(neck_pitch=-30.0, head_pitch=-20.0, eye_pitch=-30.0))  # up, off the table
    renders = []
    monkeypatch.setattr(scene, "render", lambda *args, **kwargs: renders.append(args))
    toy = next(iter(ci_config.world.toys.values()))
    assert robot.see_ball(toy.rgb, toy.radius_m).reason == "out_of_view"
    assert renders == []


def test_the_headset_is_found_where_the_whole_image_finds_it(ideal, ci_config):
    robot, scene = ideal, ideal.scene
    robot.look(Gaze.of(ci_config.collect.face_search_gaze))
    found = robot.face.find()
    assert found is not None
    for side, window in robot.face.windows.items():
        whole = find_headset(scene.render_view(scene.eye_view(side)))
        np.testing.assert_allclose(window.centre_uv, whole, atol=1e-9)


def test_her_windows_rendered_alone_are_the_scene_s_pixels(ideal, ci_config, monkeypatch):
    robot, scene = ideal, ideal.scene
    found = robot.find_face(ci_config.collect.face_search_gaze)
    clients = []
    original = scene.render
    monkeypatch.setattr(scene, "render", lambda *args: clients.append(args[4]) or original(*args))
    rng = np.random.default_rng(5)
    for _ in range(20):
        scene.caregiver.face(np.array([rng.normal(0, 0.3), rng.normal(0.3, 0.2), -1.0]))
        for side, camera in zip(("left", "right"), robot.cameras(), strict=True):
            uv, _ = camera.project(found)
            view = scene.window_view(side, (int(uv[0, 0]) - WINDOW_PX // 2, int(uv[0, 1]) - WINDOW_PX // 2),
                                     (WINDOW_PX, WINDOW_PX))
            np.testing.assert_array_equal(scene.render_her(view), scene.render_view(view))
    assert scene._alone in clients  # her windows were rendered in her client


def test_a_window_another_body_reaches_is_rendered_in_the_scene(ideal, ci_config, monkeypatch):
    robot, scene = ideal, ideal.scene
    robot.look(Gaze.of(ci_config.point.table_gaze))
    toy_m = robot.see_ball(*next((toy.rgb, toy.radius_m) for toy in ci_config.world.toys.values())).position
    uv, _ = robot.cameras()[0].project(toy_m)
    view = scene.window_view("left", (int(uv[0, 0]) - WINDOW_PX // 2, int(uv[0, 1]) - WINDOW_PX // 2),
                             (WINDOW_PX, WINDOW_PX))
    clients = []
    original = scene.render
    monkeypatch.setattr(scene, "render", lambda *args: clients.append(args[4]) or original(*args))
    scene.render_her(view)
    assert clients == [scene._client]


def test_a_box_holds_the_rendered_sphere(ideal, ci_config):
    scene = ideal.scene
    ideal.look(Gaze.of(ci_config.point.table_gaze))
    view = scene.eye_view("left")
    shapes = culling.Shapes(scene._p, scene._client, culling.shapes_of(scene._p, scene._client,
                                                                        list(scene.toys.values())))
    boxes = shapes.pixel_boxes(view.view_gl, view.projection_gl, view.width_px, view.height_px)
    image = scene.render_view(view).astype(int)
    for (u0, v0, u1, v1), rgb in zip(boxes, shapes.rgbs, strict=True):
        colour = np.rint(np.array(rgb) * 255)
        # A toy's pixels: its own hue, bright or shaded (the channels in its colour's proportions).
        share = image / np.maximum(image.sum(axis=2, keepdims=True), 1)
        mine = np.all(np.abs(share - colour / colour.sum()) < 0.02, axis=2) & (image.sum(axis=2) > 60)
        rows, columns = np.nonzero(mine)
        assert len(rows) > 10
        assert u0 <= columns.min() and columns.max() < u1 and v0 <= rows.min() and rows.max() < v1
