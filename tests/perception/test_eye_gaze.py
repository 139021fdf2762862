"""Reading her gaze from Nico's foveal images: her eyes turned alone move the gaze reading and not
the head pose; her eyes held ahead give the head pose back; the iris is as many pixels as the
pixel geometry says."""

import numpy as np
import pytest

from jattn.config import FoveaConfig
from jattn.core import eyes as anatomy
from jattn.core.geometry import angle_deg, slerp, unit
from jattn.episodes.audience import engage
from jattn.perception.camera import PinholeCamera
from jattn.robot.robot import Robot
from jattn.world.caregiver import head_rotation
from jattn.world.gaze_shift import gaze_of
from jattn.world.scene import Scene

HEAD = np.array([0.02, -0.22, 1.05])
TOYS = np.array([[-0.25, 0.21, 0.35], [0.25, 0.21, 0.35], [0.0, 0.21, 0.75]])


@pytest.fixture(scope="module")
def met(ci_config):
    with Scene(ci_config.world, camera_seed=(0, "test")) as scene:
        robot = Robot(scene, ci_config.point)
        robot.pose_arm(np.zeros(6))
        person = scene.add_caregiver(HEAD, fovea=FoveaConfig())
        yield robot, engage(robot, person, HEAD, ci_config.collect)


def _read(robot, audience, head_direction, eyes):
    audience.person.face(head_direction, eyes)
    tracked = robot.track_head()
    gaze = robot.face.read_gaze()
    robot.scene.frame()
    return tracked, gaze


def test_eye_contact_learned_an_offset_per_window_and_eye(met):
    robot, _ = met
    assert set(robot.face.eye_offsets) == {(side, eye) for side in ("left", "right") for eye in (0, 1)}
    assert all(np.all(np.abs(v) < np.radians(15)) for v in robot.face.eye_offsets.values())


def test_her_eyes_turned_with_her_head_still_move_only_the_gaze(met):
    robot, audience = met
    to_nico = unit(audience.eyes_m - audience.head_m)
    head = slerp(to_nico, unit(TOYS[2] - audience.head_m), 0.3)
    readings = []
    for toy in TOYS[:2]:  # the head held; the eyes on the left toy, then on the right one
        her = gaze_of(audience.head_m, head[None], np.ones(1), audience.eyes_m, toy)
        tracked, gaze = _read(robot, audience, head, her.eyes[0])
        assert gaze.found
        assert angle_deg(gaze.direction, her.directions[0])[0] < 6.0
        readings.append((tracked, gaze.direction, her.directions[0]))
    (head_a, gaze_a, true_a), (head_b, gaze_b, true_b) = readings
    assert angle_deg(head_a, head_b)[0] < 1.5  # the head tracker did not follow her eyes
    turned = angle_deg(true_a, true_b)[0]  # ~30 deg of eye movement
    assert turned > 20
    assert abs(angle_deg(gaze_a, gaze_b)[0] - turned) < 6.0


def test_eyes_held_ahead_give_the_head_pose_back(met):
    robot, audience = met
    to_nico = unit(audience.eyes_m - audience.head_m)
    gaps = []
    for toy in TOYS:
        for share in (0.3, 0.5):
            head = slerp(to_nico, unit(toy - audience.head_m), share)
            tracked, gaze = _read(robot, audience, head, None)  # eye share 0: her eyes ahead in her head
            if gaze.found:
                gaps.append(angle_deg(gaze.direction, tracked)[0])
    assert len(gaps) >= 5
    assert np.sqrt(np.mean(np.square(gaps))) < 5.0


def test_the_iris_spans_the_pixels_its_size_and_distance_give(met):
    robot, audience = met
    audience.person.face(unit(audience.eyes_m - audience.head_m))
    robot.track_head()
    fovea = FoveaConfig()
    focal_px = fovea.height_px / 2 / np.tan(np.radians(fovea.vfov_deg) / 2)
    eye = anatomy.eye_centres_m(audience.head_m, head_rotation(unit(audience.eyes_m - audience.head_m)))[0]
    view = robot.scene.fovea_view("left", (0, 0), (fovea.width_px, fovea.height_px))
    (uv,), (depth,) = PinholeCamera.of_view(view).project(eye[None])
    corner = (int(uv[0]) - 12, int(uv[1]) - 12)
    image = robot.scene.render_fovea(robot.scene.fovea_view("left", corner, (24, 24)))
    dark = image.max(axis=2) < 100
    expected = np.pi * (anatomy.IRIS_RADIUS_M * focal_px / depth) ** 2  # ~40 px at ~1.1 m
    assert 0.6 * expected < dark.sum() < 1.5 * expected
