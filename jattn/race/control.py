"""The 2x2 control of the race: where does the active learner's gain come from?

Mixed setting, at the active learner's checkpoints: each of two learners -- the paper's RBFN
with its cross-validation, and the passive learner's network trained offline to convergence --
on each of two data -- Nico's points, and the passive learner's gaze-following labels (the
pairs it learns from, toys placed anew) -- on the first n samples.
"""

from __future__ import annotations

import numpy as np

from jattn.config import Config
from jattn.learning.passive import PassiveLearner
from jattn.race.course import Course
from jattn.race.learner import Lane
from jattn.race.learners import active
from jattn.race.learners.passive import EVENT_BLOCK, PassiveRunner
from jattn.race.registry import checkpoints, entry

CONTROLS = ("rbfn_pointing", "network_pointing", "rbfn_gazefollowing", "network_gazefollowing")


def gaze_following_labels(config: Config, course: Course, parameters, count: int
                          ) -> tuple[np.ndarray, np.ndarray]:
    """The first ``count`` (perceived head pose, perceived position of the toy at Nico's fovea)
    pairs the passive learner learns from in the mixed setting, toys placed anew (its own
    events: the same stream as its race's)."""
    group = list(range(len(course.people.subjects)))
    runner = PassiveRunner(Lane(config, course, group, "mixed", 0), parameters, "moving")
    labels: list = []
    done = 0
    while sum(len(poses) for poses, _ in labels) < count:
        runner.feed(done + EVENT_BLOCK // 10, labels)
        done += EVENT_BLOCK // 10
    poses = np.concatenate([poses for poses, _ in labels])[:count]
    return poses, np.concatenate([where for _, where in labels])[:count]


def control_curves(config: Config, course: Course, chosen: dict, rbfn_pointing: list[float]
                   ) -> dict[str, list[float]]:
    """Each of the four curves. The RBFN on Nico's points is the active learner's mixed curve,
    ``rbfn_pointing``, as the race measured it."""
    steps = checkpoints(config, entry("active"), "mixed")
    people, group = course.people, list(range(len(course.people.subjects)))
    data = {"pointing": course.points_of(group, steps[-1]),
            "gazefollowing": gaze_following_labels(config, course, chosen["passive"], steps[-1])}
    rbfn = chosen["active"].settings(config.rbfn)
    curves = {"rbfn_pointing": rbfn_pointing}
    poses, targets_m = data["gazefollowing"]
    rng = course.streams.control_rbfn()
    curves["rbfn_gazefollowing"] = [
        course.score([active.named(active.fit(rbfn, people.toys_perceived_m, rng, poses[:n], targets_m[:n]),
                                   course.test_poses)], [group]) for n in steps]
    for source, (poses, targets_m) in data.items():
        rng = course.streams.control_network(source)
        named = []
        for n in steps:
            valid = np.all(np.isfinite(poses[:n]), axis=1)
            network = PassiveLearner.trained_on(chosen["passive"], people.toy_directions(),
                                                people.face_direction(group), poses[:n][valid],
                                                people.toy_directions(targets_m[:n][valid]), rng)
            named.append(course.score([network.name_toys(course.test_poses)], [group]))
        curves[f"network_{source}"] = named
    return curves
