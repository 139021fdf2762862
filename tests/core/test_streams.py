"""The named streams are the draws: each name stays what the artifacts were made with."""

import numpy as np
import pytest

from jattn.core import streams
from jattn.core.seeding import generator

SEED = 11
RACE = streams.RaceStreams(SEED)
# (the stream as asked for, the name it has always had)
NAMED = [
    (RACE.people(), "compare-learners/people"),
    (RACE.test_tracker(), "compare-learners/test-tracker"),
    (RACE.active("same", 2), "compare-learners/active-same-2"),
    (RACE.passive_block("moving", "mixed", 0, 3), "compare-learners/passive-moving-mixed-0/block-3"),
    (RACE.reinforcement_agent("same", 1), "compare-learners/rl-same-1/agent"),
    (RACE.reinforcement_session("mixed", 0, 4)[1], "compare-learners/rl-mixed-0/session-4/tracker"),
    (RACE.control_network("pointing"), "compare-learners/control-network-pointing"),
    (streams.ActiveStreams(SEED).episodes(3), "active/world/3"),
    (streams.ActiveStreams(SEED).choice("margin", 1), "active/choice/margin/1"),
    (streams.CollectStreams(SEED).subjects(), "collect-headpose"),
    (streams.CollectStreams(SEED).toy_choice(2), "collect-headpose/toy-choice/2"),
    (streams.camera_exposure((SEED, "babble"), 5), "babble/camera/5"),
    (streams.evaluate_repeat(SEED, 7), "evaluate/repeat-7"),
    (streams.closed_loop_trials(SEED, 1)[0], "evaluate/closed-loop/1"),
]


@pytest.mark.parametrize(("stream", "name"), NAMED, ids=[name for _, name in NAMED])
def test_a_stream_is_the_generator_of_its_historical_name(stream, name):
    assert np.array_equal(stream.random(8), generator(SEED, name).random(8))


def test_camera_seeds_name_their_scene():
    assert RACE.camera == (SEED, "compare-learners")
    assert streams.CollectStreams(SEED).survey_camera == (SEED, "collect-headpose/survey")
    assert streams.reach_curve_seed(SEED, 2)[1] == (SEED, "reach-curve/seed-2")
