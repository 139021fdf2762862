"""Motor babbling (paper III-A): random arm poses, each hand position seen by stereo vision.

Sampling scheme: each of the six arm joints is drawn independently and
uniformly from its ``babble.joint_ranges`` interval -- the part of the joint
limits that keeps the hand in front of the body, where infants' spontaneous
arm movements happen and where Nico's eyes can see it -- then clipped to the
limits by ``Scene.set_arm`` (``resetJointState`` ignores limits); a share
``babble.extended_share`` of the poses has the elbow drawn near straight
instead. A pose whose forearm or hand penetrates the table or Nico's own torso
or head is redrawn (it could not be reached). Nico first looks for its hand
from ``babble.gaze``, then from each of ``babble.search_gazes`` in turn; a
pose in which no look finds the hand is redrawn. Both are counted.

Why the search: from one gaze, only the poses whose hand falls in that view are
kept, so the babbled set leaves out whole regions of the arm's range -- across
the body most of all, where pointing at the left-hand toys ends -- and the
model extrapolates there. Looking around keeps the joint-space draw close to
the uniform one it was meant to be.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from jattn.config import BabbleConfig
from jattn.core.errors import InputError
from jattn.core.progress import Progress, no_progress
from jattn.perception.locate import REASONS, Sighting
from jattn.robot.robot import Robot
from jattn.world.nico.model import ELBOW_FLEXION, Gaze, JointSpec


@dataclass
class Babbling:
    """What babbling gave: per kept sample the pose, the hand as seen, the simulator's hand
    (scoring only), how many poses it took, whether the hand was located from its rim and
    which look found it; and the counts of what was redrawn."""

    joint_angles: list[np.ndarray] = field(default_factory=list)
    hand_seen_m: list[np.ndarray] = field(default_factory=list)
    hand_true_m: list[np.ndarray] = field(default_factory=list)
    attempts: list[int] = field(default_factory=list)
    from_rim: list[bool] = field(default_factory=list)
    found_by_look: list[int] = field(default_factory=list)
    unseen: dict[str, int] = field(default_factory=lambda: dict.fromkeys(REASONS, 0))
    collisions: int = 0
    frames: int = 0
    lost: int = 0


def babble_ranges_rad(settings: BabbleConfig, specs: tuple[JointSpec, ...]) -> tuple[np.ndarray, np.ndarray]:
    """The babbling intervals (rad), checked to be non-empty and inside the joint limits."""
    lower, upper = [], []
    for spec in specs:
        key = spec.name.split("_", 1)[1] + "_deg"
        low, high = np.radians(getattr(settings.joint_ranges, key))
        if not (spec.lower_rad - 1e-9 <= low < high <= spec.upper_rad + 1e-9):
            limits = np.degrees([spec.lower_rad, spec.upper_rad]).round(1).tolist()
            raise InputError(f"babble.joint_ranges.{key} must be an increasing pair within "
                             f"the joint limits {limits} deg")
        lower.append(low)
        upper.append(high)
    return np.array(lower), np.array(upper)


def draw_pose(rng: np.random.Generator, lower: np.ndarray, upper: np.ndarray,
              settings: BabbleConfig) -> np.ndarray:
    """One babbling pose (rad): uniform in the ranges; with probability ``extended_share``
    the elbow is instead drawn within ``extended_elbow_deg`` of its most extended value."""
    pose = rng.uniform(lower, upper)
    if settings.extended_share > 0 and rng.random() < settings.extended_share:
        low = lower[ELBOW_FLEXION]
        pose[ELBOW_FLEXION] = rng.uniform(low, min(low + np.radians(settings.extended_elbow_deg),
                                                   upper[ELBOW_FLEXION]))
    return pose


def look_for_hand(robot: Robot, looks: tuple[Gaze, ...]) -> tuple[Sighting, int, list[str]]:
    """Look for the hand from each gaze in turn until both eyes find it.

    Returns the last sighting, the index of the look that found the hand (or of the last
    look), and why each look before it did not.
    """
    reasons = []
    for index, gaze in enumerate(looks):
        robot.look(gaze)
        sighting = robot.see_hand()
        if sighting.seen:
            return sighting, index, reasons
        reasons.append(sighting.reason)
    return sighting, len(looks) - 1, reasons


def babble(robot: Robot, settings: BabbleConfig, rng: np.random.Generator,
           progress: Progress = no_progress) -> Babbling:
    """``settings.samples`` babbled samples."""
    record = Babbling()
    looks = tuple(Gaze.of(gaze) for gaze in (settings.gaze, *settings.search_gazes))
    lower, upper = babble_ranges_rad(settings, robot.scene.arm_specs)
    for index in range(settings.samples):
        for attempt in range(1, settings.max_attempts_per_sample + 1):
            pose = robot.pose_arm(draw_pose(rng, lower, upper, settings))
            if robot.scene.arm_collides():
                record.collisions += 1
                continue
            sighting, look, reasons = look_for_hand(robot, looks)
            record.frames += len(reasons) + sighting.seen
            for reason in reasons:
                record.unseen[reason] += 1
            if not sighting.seen:
                record.lost += 1
                continue
            record.joint_angles.append(pose)
            record.hand_seen_m.append(sighting.position)
            record.hand_true_m.append(robot.scene.true_hand_position())
            record.attempts.append(attempt)
            record.from_rim.append(sighting.partial)
            record.found_by_look.append(look)
            robot.scene.frame()  # a kept pose: one frame (``--gui`` shows it)
            break
        else:
            raise InputError(
                f"babble: sample {index + 1} not seen in {settings.max_attempts_per_sample} "
                "poses; point babble.gaze (or babble.search_gazes) at the arm's workspace or raise "
                "babble.max_attempts_per_sample")
        progress(index + 1, settings.samples)
    return record
