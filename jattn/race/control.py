"""The 2x2 control of the race: where does the active learner's gain come from?

Mixed setting, at the active learner's checkpoints: each of two learners -- the paper's RBFN
with its cross-validation, and the passive learner's network trained offline to convergence --
on each of two data, the first n samples:

- Nico's points: it chose the toy and pointed; her head pose 2 s after the arm stopped; the
  label where its stereo saw the toy it pointed at;
- gaze-following labels: beside each point, she chose a toy herself (``Course.choices_of``,
  ``episodes/robot_led.her_choice_after``): the same caregiver, the same timeline and tracker,
  her pose read at the same delay, on the same fixed layout, as many; the label is her toy where
  Nico's survey put it. Who chose the toy is the one difference: a point draws her to Nico's
  toy (or, ambiguous, to a neighbour: the label is then wrong), her own choice is hers.
"""

from __future__ import annotations

import numpy as np

from jattn.config import Config
from jattn.learning.passive import PassiveLearner
from jattn.race.course import Course
from jattn.race.learners import active
from jattn.race.registry import checkpoints, entry

CONTROLS = ("rbfn_pointing", "network_pointing", "rbfn_gazefollowing", "network_gazefollowing")


def control_curves(config: Config, course: Course, chosen: dict, rbfn_pointing: list[float]
                   ) -> dict[str, list[float]]:
    """Each of the four curves. The RBFN on Nico's points is the active learner's mixed curve,
    ``rbfn_pointing``, as the race measured it."""
    steps = checkpoints(config, entry("active"), "mixed")
    people, group = course.people, list(range(len(course.people.subjects)))
    data = {"pointing": course.points_of(group, steps[-1]),
            "gazefollowing": course.choices_of(group, steps[-1])}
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
