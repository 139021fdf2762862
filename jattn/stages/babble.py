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

import time

import numpy as np

from jattn.config import BabbleConfig, Config, GazeConfig
from jattn.errors import InputError
from jattn.perception.locate import REASONS, Sighting
from jattn.progress import Progress, no_progress
from jattn.seeding import generator
from jattn.world.nico.model import ELBOW_FLEXION
from jattn.world.scene import Scene

SCHEMA = "jattn.babble/1"
SECTIONS = ("run", "world", "babble")


def babble_ranges_rad(settings, specs) -> tuple[np.ndarray, np.ndarray]:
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


def look_for_hand(scene: Scene, looks: tuple[GazeConfig, ...]) -> tuple[Sighting, int, list[str]]:
    """Look for the hand from each gaze in turn until both eyes find it.

    Returns the last sighting, the index of the look that found the hand (or of the last
    look), and why each look before it did not.
    """
    reasons = []
    for index, gaze in enumerate(looks):
        scene.set_gaze(gaze)
        sighting = scene.see_hand()
        if sighting.seen:
            return sighting, index, reasons
        reasons.append(sighting.reason)
    return sighting, len(looks) - 1, reasons


def run(config: Config, progress: Progress = no_progress) -> tuple[dict[str, np.ndarray], dict]:
    """Babble ``config.babble.samples`` times.

    Returns:
        arrays: ``joint_angles`` (N, 6) rad; ``hand_position`` (N, 3) m, robot frame, as
        perceived; ``true_hand_position`` (N, 3) m, scoring only; ``attempts`` (N,) poses
        drawn per kept sample.
        metrics: counts, error statistics against the simulator, rates, speed.
    """
    settings, world = config.babble, config.world
    rng = generator(config.run.seed, "babble")
    angles, perceived, truth, attempts, partial, found_by = [], [], [], [], [], []
    unseen = dict.fromkeys(REASONS, 0)
    collisions = frames = lost = 0
    looks = (settings.gaze, *settings.search_gazes)
    start = time.perf_counter()
    with Scene(world) as scene:
        lower, upper = babble_ranges_rad(settings, scene.arm_specs)
        for index in range(settings.samples):
            for attempt in range(1, settings.max_attempts_per_sample + 1):
                pose = scene.set_arm(draw_pose(rng, lower, upper, settings))
                if scene.arm_collides():
                    collisions += 1
                    continue
                sighting, look, reasons = look_for_hand(scene, looks)
                frames += len(reasons) + sighting.seen
                for reason in reasons:
                    unseen[reason] += 1
                if not sighting.seen:
                    lost += 1
                    continue
                angles.append(pose)
                perceived.append(sighting.position)
                truth.append(scene.true_hand_position())
                attempts.append(attempt)
                partial.append(sighting.partial)
                found_by.append(look)
                break
            else:
                raise InputError(
                    f"babble: sample {index + 1} not seen in {settings.max_attempts_per_sample} "
                    "poses; point babble.gaze (or babble.search_gazes) at the arm's workspace or raise "
                    "babble.max_attempts_per_sample")
            progress(index + 1, settings.samples)
    elapsed = time.perf_counter() - start
    perceived_m, truth_m, partial = np.array(perceived), np.array(truth), np.array(partial, dtype=bool)
    error_mm = np.linalg.norm(perceived_m - truth_m, axis=1) * 1000
    unseen_total = sum(unseen.values())
    metrics = {
        "samples": settings.samples,
        "hand_error_mm_median": float(np.median(error_mm)),
        "hand_error_mm_p95": float(np.percentile(error_mm, 95)),
        "hand_error_mm_max": float(error_mm.max()),
        "unseen_rate": unseen_total / frames,
        # Poses whose hand no look found (redrawn), of the poses that did not collide.
        "lost_rate": lost / (lost + settings.samples),
        "found_by_look": np.bincount(found_by, minlength=len(looks)).tolist(),
        "partial_rate": float(np.mean(partial)),  # kept samples located from the visible rim
        "hand_error_mm_median_partial": float(np.median(error_mm[partial])) if any(partial) else None,
        "hand_error_mm_max_partial": float(np.max(error_mm[partial])) if any(partial) else None,
        # Poses redrawn for a collision, of all poses drawn (each clear pose was found or lost).
        "collision_rate": collisions / (collisions + lost + settings.samples),
        "stereo_frames": frames,
        "unseen_by_reason": unseen,
        "samples_per_s": settings.samples / elapsed,
    }
    arrays = {
        "joint_angles": np.array(angles),
        "hand_position": perceived_m,
        "true_hand_position": truth_m,
        "attempts": np.array(attempts, dtype=np.int64),
        "located_from_rim": np.array(partial, dtype=bool),
        "look": np.array(found_by, dtype=np.int64),
    }
    return arrays, metrics
