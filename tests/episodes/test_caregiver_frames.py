"""Her 10 Hz frames for the reinforcement learner (episodes/caregiver_frames.py): planned a block of
gaze events at a time, the same frames as planning them event by event."""

import dataclasses

import numpy as np
import pytest

from jattn.config import load_config
from jattn.core.timing import FRAME_S
from jattn.episodes.caregiver_frames import CaregiverFrames
from jattn.world import subjects as behaviour
from tests.conftest import DEFAULT_CONFIG
from tests.episodes.caregivers import people


class _EventByEvent(CaregiverFrames):
    """The reference: each event's frames from its own plan's ``directions_at``."""

    def _plan(self, rng):
        toys = range(len(self.people.toys_true_m))
        subject = self.people.subjects[self.subject]
        directions, labels = [], []
        for _ in range(self.block_events):
            fresh = [k for k in toys if k != self.interesting]
            self.interesting = fresh[int(rng.integers(len(fresh)))]
            attended = self.interesting
            if rng.random() >= self.p_valid:
                others = [k for k in toys if k != self.interesting]
                attended = others[int(rng.integers(len(others)))]
            plan = behaviour.plan_response(self.config.caregiver, subject, self.people.heads_m[self.subject],
                                           self.people.eyes_m[self.subject], self.people.toys_true_m[attended],
                                           0.0, 0.0, rng)
            times = np.arange(0.0, plan.turns[-1].end_s + self.pause_s + 1e-9, FRAME_S)
            directions.append(plan.directions_at(times))
            on_toy = (times >= plan.rest_s) & (times < plan.leave_s)
            labels += [(attended if on_toy[k] else -1, self.interesting, k == 0) for k in range(len(times))]
        self._truth = np.concatenate(directions)
        self._poses = self.observe(self._truth)
        self._attended, self._interesting, self._first = (np.array(column)
                                                          for column in zip(*labels, strict=True))
        self._next = 0


def _frames(stream, steps, seed):
    rng = np.random.default_rng(seed)
    frames = [stream.step(rng) for _ in range(steps)]
    return np.array([pose for pose, _, _ in frames]), [labels for _, *labels in frames]


@pytest.mark.parametrize("sway_deg", [0.0, 0.5])
@pytest.mark.parametrize("style", ["M", "P", "L"])
def test_a_block_planned_at_once_is_the_block_planned_event_by_event(style, sway_deg):
    config = load_config(DEFAULT_CONFIG)
    config = dataclasses.replace(config, caregiver=dataclasses.replace(config.caregiver, sway_sd_deg=sway_deg))
    cast = people(config, 2, seed=4)
    cast = dataclasses.replace(cast, subjects=[dataclasses.replace(s, style=style) for s in cast.subjects])
    for block_events in (64, 5):
        streams = [kind(config, cast, 1, 0.75, 1.0, np.random.default_rng(9), block_events=block_events)
                   for kind in (CaregiverFrames, _EventByEvent)]
        (poses, labels), (reference_poses, reference_labels) = (_frames(stream, 2500, 3) for stream in streams)
        np.testing.assert_array_equal(poses, reference_poses)
        assert labels == reference_labels
        assert streams[0].events == streams[1].events > 2500 / 80
        np.testing.assert_array_equal(streams[0].true_direction, streams[1].true_direction)


def test_her_frames_ahead_are_those_she_steps_through():
    config = load_config(DEFAULT_CONFIG)
    cast = people(config, 1, seed=5)
    stepped, skipped = (CaregiverFrames(config, cast, 0, 0.75, 1.0, np.random.default_rng(2)) for _ in range(2))
    poses, labels = _frames(stepped, 6000, 7)
    rng, seen, events = np.random.default_rng(7), [], []
    takes = iter([1, 700, 3000, 1] * 10)
    while len(seen) < 6000:  # across her planned blocks
        ahead_poses, attended, interesting = skipped.ahead(rng)
        take = min(next(takes), len(attended), 6000 - len(seen))
        seen += [(pose, int(toy), int(interest))
                 for pose, toy, interest in zip(ahead_poses[:take], attended, interesting, strict=False)]
        skipped.skip(take)
        events.append(skipped.events)
    assert len(seen) == 6000
    np.testing.assert_array_equal(np.array([pose for pose, _, _ in seen]), poses)
    assert [labels for _, *labels in seen] == labels
    assert skipped.events == stepped.events and events == sorted(events)
    np.testing.assert_array_equal(skipped.true_direction, stepped.true_direction)
    with pytest.raises(ValueError, match="to skip"):
        skipped.skip(len(skipped.ahead(rng)[1]) + 1)
