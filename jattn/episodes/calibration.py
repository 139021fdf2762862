"""Calibrating the statistical perception mode: one caregiver's head tracked from rendered images.

Nico looks at her face, as in every episode, and she turns her head as she does in them:
sweeps from looking at Nico's eyes toward a point on the table and past it (the head taking
any share of the gaze shift, up to a little beyond all of it), and back. Most sweeps aim
at a toy (give or take a few cm: where her responses go), the rest anywhere over the toys'
part of the table. Nico's tracker reports every frame from its own images, following her
head from frame to frame as in an episode, and ``perception.tracker_model.TrackerModel`` is
fitted to what it reported.
"""

from __future__ import annotations

import numpy as np

from jattn.core.geometry import slerp, unit
from jattn.episodes.audience import Audience, Table
from jattn.episodes.tracking import follow
from jattn.perception.tracker_model import GazeModel, TrackerModel
from jattn.robot.robot import Robot
from jattn.world.gaze_shift import gaze_of

TABLE_MARGIN_M = 0.15  # table targets reach this far past the outermost toys
TOY_SHARE = 0.8  # of the sweeps aim at a toy
TOY_SPREAD_M = 0.02  # sd of a toy sweep's aim around the toy
SWEEP_SHARES = np.linspace(0.0, 1.1, 12)  # out to a little past the toy (head movers overshoot) ...
SWEEP = np.concatenate([SWEEP_SHARES, SWEEP_SHARES[-2:0:-1]])  # ... and back: 22 frames
GAZE_HEAD_SHARES = (0.3, 1.0)  # the head's share of a gaze shift: non-movers to all-head (Fuller 1992)


def calibration_directions(audience: Audience, table: Table, frames: int,
                           rng: np.random.Generator) -> np.ndarray:
    """(frames, 3) head directions: back-and-forth sweeps toward toys and table points."""
    toys = np.asarray(table.true_m)
    low, high = toys.min(axis=0) - TABLE_MARGIN_M, toys.max(axis=0) + TABLE_MARGIN_M
    to_nico = unit(audience.eyes_m - audience.head_m)
    directions = []
    while len(directions) < frames:
        if rng.random() < TOY_SHARE:
            target = toys[rng.integers(len(toys))] + rng.normal(0, TOY_SPREAD_M, 3) * [1, 0, 1]
        else:
            target = np.array([rng.uniform(low[0], high[0]), toys[:, 1].mean(), rng.uniform(low[2], high[2])])
        shares = np.clip(SWEEP + rng.uniform(-0.02, 0.02, len(SWEEP)), 0.0, None)
        directions += [slerp(to_nico, unit(target - audience.head_m), share) for share in shares]
    return np.array(directions[:frames])


def calibrate(robot: Robot, audience: Audience, table: Table, frames: int, neighbours: int,
              rng: np.random.Generator) -> tuple[TrackerModel, np.ndarray, np.ndarray]:
    """Track her head at ``frames`` directions; the fitted model, the true directions and what
    the tracker reported (NaN: lost)."""
    truth = calibration_directions(audience, table, frames, rng)
    robot.look_at(audience.face_m)
    with robot.scene.aside():  # the rendered mode has no calibration: its camera noise stays as is
        tracked = follow(robot, audience.person, truth)
    audience.person.face(robot.eyes_centre_m() - audience.head_m)  # back to looking at Nico
    return TrackerModel.fit(truth, tracked, neighbours, rng=rng), truth, tracked


def calibrate_gaze(robot: Robot, audience: Audience, table: Table, frames: int, neighbours: int,
                   rng: np.random.Generator) -> tuple[GazeModel, np.ndarray, np.ndarray]:
    """The statistical mode's model of Nico's gaze reading: her head and eyes turned together as in
    her responses -- sweeps toward toys and table points in which her gaze goes a share of the
    way and her head a share of that (drawn per sweep from ``GAZE_HEAD_SHARES``), her eyes on the
    point between (the VOR's) -- her head tracked and her eyes read from Nico's own images each
    frame. The fitted model, her true gaze directions and what Nico read (NaN: not read)."""
    truth_gaze, read, origins_true, origins_read = [], [], [], []
    to_nico = unit(audience.eyes_m - audience.head_m)
    toys = np.asarray(table.true_m)
    robot.look_at(audience.face_m)
    with robot.scene.aside():
        while len(truth_gaze) < frames:
            target = toys[rng.integers(len(toys))] + rng.normal(0, TOY_SPREAD_M, 3) * [1, 0, 1]
            head_share = rng.uniform(*GAZE_HEAD_SHARES)
            for share in np.clip(SWEEP + rng.uniform(-0.02, 0.02, len(SWEEP)), 0.0, 1.0):
                head = slerp(to_nico, unit(target - audience.head_m), share * head_share)
                gaze = gaze_of(audience.head_m, head[None], np.array([share]), audience.eyes_m, target)
                audience.person.face(head, gaze.eyes[0])
                reading = robot.face.read_gaze() if np.all(np.isfinite(robot.track_head())) else None
                found = reading is not None and reading.found
                truth_gaze.append(gaze.directions[0])
                origins_true.append(gaze.origins_m[0])
                read.append(reading.direction if found else np.full(3, np.nan))
                origins_read.append(reading.origin_m if found else np.full(3, np.nan))
                robot.scene.frame()
    audience.person.face(to_nico)
    arrays = [np.array(values[:frames]) for values in (truth_gaze, read, origins_true, origins_read)]
    return GazeModel.fit(*arrays, neighbours, rng=rng), arrays[0], arrays[1]
