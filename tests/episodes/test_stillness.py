"""Nico learns its threshold for "still" from watching her sit still (episodes/stillness.py)."""

import dataclasses

import numpy as np
import pytest

from jattn.core.geometry import angle_deg
from jattn.episodes.audience import engage
from jattn.episodes.stillness import watch_still
from jattn.perception.tracker_model import TrackerModel
from jattn.robot.robot import Robot
from jattn.world.scene import Scene

SEAT = np.array([0.02, -0.22, 1.05])


def _with(config, noise=None, sway_sd_deg=None, stillness=None):
    world, caregiver, collect = config.world, config.caregiver, config.collect
    if noise is not None:
        world = dataclasses.replace(world, camera=dataclasses.replace(world.camera, noise=noise))
    if sway_sd_deg is not None:
        caregiver = dataclasses.replace(caregiver, sway_sd_deg=sway_sd_deg)
    if stillness is not None:
        collect = dataclasses.replace(collect, stillness=stillness)
    return dataclasses.replace(config, world=world, caregiver=caregiver, collect=collect)


def _watch(config, statistical=None):
    """Nico's threshold and the per-frame jitter of what it tracked (deg), and the frames it took."""
    with Scene(config.world, camera_seed=(0, "test")) as scene:
        robot = Robot(scene, config.point)
        robot.pose_arm(robot.rest_rad)
        audience = engage(robot, scene.add_caregiver(SEAT), SEAT, config.collect)
        start = scene.frames
        watched = watch_still(robot, audience, config.collect, config.caregiver, np.random.default_rng(0),
                              statistical)
        return watched, scene.frames - start


def test_the_threshold_is_learned_from_what_nico_sees_and_grows_with_the_noise(ci_config):
    thresholds = []
    for noise in (0.5, 1.0, 2.0):
        watched, frames = _watch(_with(ci_config, noise=noise, sway_sd_deg=0.0))
        assert frames == round(ci_config.collect.still_watch_s / 0.1)
        speeds = watched.still_speeds_deg_s
        assert watched.rest_speed_deg_s == pytest.approx(speeds.mean() + 3 * speeds.std(ddof=1))
        thresholds.append(watched.rest_speed_deg_s)
    assert thresholds == sorted(thresholds) and thresholds[2] > 2 * thresholds[0]
    # Her sway adds to what Nico sees of a still head.
    swaying, _ = _watch(_with(ci_config, noise=1.0, sway_sd_deg=0.5))
    assert swaying.rest_speed_deg_s > thresholds[1]


def test_the_trackers_jitter_grows_with_the_camera_noise(ci_config):
    jitter = []
    for noise in (0.0, 0.5, 1.0, 2.0):
        config = _with(ci_config, noise=noise, sway_sd_deg=0.0)
        with Scene(config.world, camera_seed=(0, "test")) as scene:
            robot = Robot(scene, config.point)
            robot.pose_arm(robot.rest_rad)
            engage(robot, scene.add_caregiver(SEAT), SEAT, config.collect)
            tracked = []
            for _ in range(40):
                tracked.append(robot.track_head())
                scene.frame()
        steps = angle_deg(np.array(tracked[1:]), np.array(tracked[:-1]))
        jitter.append(float(np.sqrt(np.nanmean(steps**2) / 2)))
    assert jitter[0] < 0.01  # the renderer alone: the same pose, the same pixels
    assert jitter == sorted(jitter) and jitter[3] > 2 * jitter[1] > 0


def test_a_fixed_threshold_watches_nothing(ci_config):
    watched, frames = _watch(_with(ci_config, stillness="fixed"))
    assert frames == 0 and watched.rest_speed_deg_s == ci_config.collect.rest_speed_deg_s


def test_in_statistical_mode_the_poses_come_from_the_tracker_model_in_the_same_time(ci_config):
    truth = np.tile([0.0, 0.2, -1.0], (50, 1)) / np.linalg.norm([0.0, 0.2, -1.0])
    jittery = TrackerModel(truth, np.zeros_like(truth), np.radians(0.5), 0.0, 3)
    quiet = dataclasses.replace(jittery, jitter=np.radians(0.1))
    config = _with(ci_config, sway_sd_deg=0.0)
    (loud, frames), (soft, _) = (_watch(config, (model, np.random.default_rng(1)))
                                 for model in (jittery, quiet))
    assert frames == round(ci_config.collect.still_watch_s / 0.1)  # as long as the rendered watch
    assert loud.rest_speed_deg_s > 3 * soft.rest_speed_deg_s
