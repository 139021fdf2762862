"""Nico finds and follows the caregiver's face in its own images (robot/face.py)."""

import numpy as np
import pytest

from jattn.core.geometry import angle_deg
from jattn.core.headset import MARKERS_H
from jattn.robot.robot import Robot
from jattn.world.caregiver import head_rotation
from jattn.world.scene import Scene

SEAT = np.array([0.02, -0.22, 1.05])
HEADSET_H = np.mean([offset for offset, _ in MARKERS_H.values()], axis=0)


def _headset_m(head_m, direction):
    return head_m + head_rotation(direction) @ HEADSET_H


@pytest.fixture
def nico(ci_config):
    with Scene(ci_config.world, camera_seed=(0, "test")) as scene:
        robot = Robot(scene, ci_config.point)
        robot.pose_arm(robot.rest_rad)
        yield robot, scene.add_caregiver(SEAT)


@pytest.mark.parametrize("offset", [[0.0, 0.0, 0.0], [0.12, -0.05, 0.1], [-0.1, 0.04, -0.08]])
def test_nico_finds_a_face_wherever_she_sits_from_its_own_images(nico, offset, ci_config):
    robot, person = nico
    head = SEAT + np.array(offset)
    person.seat(head)
    person.face(robot.eyes_centre_m() - head)
    found = robot.find_face(ci_config.collect.face_search_gaze)
    assert found is not None
    assert np.linalg.norm(found - _headset_m(head, person.direction)) < 0.015  # stereo, ~1 m away
    # It has turned to her: the face is straight ahead, so both eyes' windows hold it.
    ahead = np.mean([c.to_camera(found)[0] for c in robot.cameras()], axis=0)
    assert angle_deg(ahead / np.linalg.norm(ahead), np.array([0.0, 0.0, 1.0]))[0] < 2.0


def test_the_window_follows_a_fast_head_turn_without_a_new_search(nico, ci_config):
    robot, person = nico
    person.face(robot.eyes_centre_m() - SEAT)
    robot.find_face(ci_config.collect.face_search_gaze)
    start = person.direction
    toy = np.array([0.2, 0.21, 0.35]) - SEAT
    toy /= np.linalg.norm(toy)
    errors = []
    for fraction in np.linspace(0, 1, 5):  # ~30 deg in 0.4 s: a main-sequence head turn
        direction = (1 - fraction) * start + fraction * toy
        person.face(direction)
        tracked = robot.track_head()
        assert np.all(np.isfinite(tracked))
        errors.append(angle_deg(tracked, person.direction)[0])
    assert max(errors) < 4.0
    assert robot.face.searches == 2  # finding her, then once more after turning to her


def test_looking_away_loses_the_face_and_the_next_frame_finds_it_again(nico, ci_config):
    robot, person = nico
    person.face(robot.eyes_centre_m() - SEAT)
    face = robot.find_face(ci_config.collect.face_search_gaze)
    assert np.all(np.isfinite(robot.track_head()))
    searches = robot.face.searches
    robot.look_at(np.array([0.0, 0.21, 0.35]))  # down at a toy: she is out of its windows
    assert not robot.face.windows
    robot.look_at(face)
    assert np.all(np.isfinite(robot.track_head()))
    assert robot.face.searches == searches + 1


def test_no_face_in_view_is_none_not_a_guess(nico, ci_config):
    robot, person = nico
    person.seat(SEAT + np.array([0.0, -2.0, 0.0]))  # she stood up and left
    assert robot.find_face(ci_config.collect.face_search_gaze) is None
    assert np.all(np.isnan(robot.track_head()))
