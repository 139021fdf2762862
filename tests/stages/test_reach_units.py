"""Pieces of the reaching stages: how babbling draws poses, where the far targets lie."""

import numpy as np
import pytest

from jattn.config import BabbleConfig, load_config
from jattn.core.errors import InputError
from jattn.robot.babbling import draw_pose, look_for_hand
from jattn.robot.robot import Robot
from jattn.stages.point import far_targets
from jattn.world.nico.model import ELBOW_FLEXION, Gaze
from jattn.world.scene import Scene
from tests.conftest import DEFAULT_CONFIG

LOWER = np.radians([0, -45, -40, 0, -60, -20])
UPPER = np.radians([95, 50, 60, 110, 60, 25])


def test_babbling_stretches_the_arm_in_the_configured_share_of_poses():
    settings = BabbleConfig(extended_share=0.25, extended_elbow_deg=15.0)
    rng = np.random.default_rng(0)
    poses = np.array([draw_pose(rng, LOWER, UPPER, settings) for _ in range(8000)])
    assert np.all((poses >= LOWER) & (poses <= UPPER))
    stretched = np.degrees(poses[:, ELBOW_FLEXION]) <= 15.0
    # A quarter drawn stretched, plus the uniform draws that land there anyway (15 of 110 deg).
    assert stretched.mean() == pytest.approx(0.25 + 0.75 * 15 / 110, abs=0.015)
    others = np.delete(poses, ELBOW_FLEXION, axis=1)
    assert np.mean(others[stretched], axis=0) == pytest.approx(np.mean(others[~stretched], axis=0),
                                                               abs=0.05)


def test_without_a_stretched_share_babbling_is_joint_uniform_draw_for_draw():
    settings = BabbleConfig(extended_share=0.0)
    drawn = [draw_pose(np.random.default_rng(3), LOWER, UPPER, settings) for _ in range(2)]
    np.testing.assert_array_equal(drawn[0], np.random.default_rng(3).uniform(LOWER, UPPER))


def test_far_targets_lie_beyond_reach_in_front_and_not_under_the_table():
    shoulder = np.array([0.12, 0.11, -0.07])
    targets = np.array(far_targets(shoulder, 300, (0.45, 0.9), 0.25, np.random.default_rng(0)))
    offset = targets - shoulder
    distance = np.linalg.norm(offset, axis=1)
    assert np.all((distance >= 0.45) & (distance <= 0.9))
    assert np.all(targets[:, 1] <= 0.25)  # robot Y is down: on or above the table top
    depression_deg = np.degrees(np.arcsin(offset[:, 1] / distance))
    azimuth_deg = np.degrees(np.arctan2(offset[:, 0], offset[:, 2]))
    assert depression_deg.min() >= 0 and depression_deg.max() <= 35
    assert np.abs(azimuth_deg).max() <= 45
    assert depression_deg.max() > 15  # steep points over the near table are still drawn


def test_far_targets_refuse_a_table_above_the_shoulder():
    with pytest.raises(InputError, match="world.table.top_y_m"):
        far_targets(np.array([0.12, 0.11, -0.07]), 5, (0.45, 0.9), 0.05, np.random.default_rng(0))


def test_babbling_looks_around_for_a_hand_the_first_look_misses():
    """The arm stretched across the body: out of the first look's view, found by a search look."""
    config = load_config(DEFAULT_CONFIG)
    with Scene(config.world, camera_seed=(0, "test")) as scene:
        robot = Robot(scene, config.point)
        robot.pose_arm(np.radians([75.0, -40.0, 0.0, 5.0, 0.0, 0.0]))
        first_only, _, missed = look_for_hand(robot, (Gaze.of(config.babble.gaze),))
        assert not first_only.seen and missed == [first_only.reason]
        looks = tuple(Gaze.of(gaze) for gaze in (config.babble.gaze, *config.babble.search_gazes))
        found, index, missed = look_for_hand(robot, looks)
        assert found.seen and index > 0 and len(missed) == index
        assert np.linalg.norm(found.position - scene.true_hand_position()) < 0.005
