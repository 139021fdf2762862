import inspect
from dataclasses import replace

import numpy as np
import pytest
from scipy.stats import binom

from jattn.learning.passive import PassiveLearner, PassiveParameters, gaze_angles_rad, gaze_directions
from tests.learning.table import HEAD_M, TOYS_M, unit

# Events to train on. With the default parameters seeds 0-2 were at 100% on held-out poses by
# 3x10^5 events (chance up to ~2x10^4, where the gate opens), seeds 0-5 of
# benchmarks/bench_passive.py by 10^6 (83-100% at 3x10^5); 5x10^5 leaves some margin.
BUDGET_EVENTS = 500_000
# Seeds 0-2 with replay: 100% by 3x10^5 events; without (one step per block): 0%, 54%, 35%.
REPLAY_BUDGET_EVENTS = 300_000
HELD_OUT = 300


def _learner(seed: int = 0, **changes) -> PassiveLearner:
    parameters = replace(PassiveParameters(), **changes)
    return PassiveLearner(parameters, unit(TOYS_M), unit(HEAD_M), np.random.default_rng(seed))


def _moving_layouts(rng: np.random.Generator, events: int) -> np.ndarray:
    """(events, 6, 3) toy positions (m) drawn anew each event, over the table of the default layout."""
    x = rng.uniform(-0.3, 0.3, size=(events, 6))
    z = rng.uniform(0.3, 0.8, size=(events, 6))
    return np.stack([x, np.full_like(x, 0.21), z], axis=-1)


def _her_events(world: np.random.Generator, events: int, toys_move: bool = True,
                head_fixed: bool = False) -> tuple[np.ndarray, np.ndarray | None]:
    """Her head poses (events, 3) and the toys Nico sees (events, 6, 3), or None where they stay;
    she looks at a uniformly random toy each time."""
    layouts = _moving_layouts(world, events) if toys_move else np.broadcast_to(TOYS_M, (events, 6, 3))
    attended = world.integers(6, size=events)
    head_poses = unit(layouts[np.arange(events), attended] - HEAD_M)  # noiseless
    if head_fixed:
        head_poses = np.broadcast_to(unit(TOYS_M[1] - HEAD_M), head_poses.shape)
    return head_poses, unit(layouts) if toys_move else None


def _train(learner: PassiveLearner, world: np.random.Generator, events: int = BUDGET_EVENTS,
           chunk_events: int = 100_000, **her) -> None:
    """``events`` gaze events, handed over ``chunk_events`` at a time."""
    for first in range(0, events, chunk_events):
        learner.gaze_events(*_her_events(world, min(chunk_events, events - first), **her))


def _held_out(world: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    attended = world.integers(6, size=HELD_OUT)
    return unit(TOYS_M[attended] - HEAD_M), attended


def _accuracy(learner: PassiveLearner, world: np.random.Generator) -> float:
    head_poses, attended = _held_out(world)
    return float(np.mean(learner.name_toys(head_poses) == attended))


def _chance_band() -> tuple[float, float]:
    """Accuracies a guesser reaches 99% of the time on ``HELD_OUT`` events with six toys."""
    low, high = binom.interval(0.99, HELD_OUT, 1 / 6)
    return low / HELD_OUT, high / HELD_OUT


def _assert_same_weights(one: PassiveLearner, other: PassiveLearner) -> None:
    for name, value in one.weights().items():
        assert np.array_equal(value, other.weights()[name]), name


def test_learns_joint_attention_when_the_toys_move_between_events():
    # Nagai et al. placed the objects anew: her toy is then where she looks, every time, while
    # the others are anywhere -- the only reason VF's random pairings wash out.
    learner, world = _learner(seed=1), np.random.default_rng(101)
    _train(learner, world)
    assert _accuracy(learner, world) >= 0.95
    assert learner.events == BUDGET_EVENTS and 0.9 * BUDGET_EVENTS < learner.successes < BUDGET_EVENTS


def test_stays_at_chance_when_the_toys_never_move():
    # Same noiseless caregiver, one fixed layout: each toy is fixated after each of her poses
    # equally often, so nothing ties a pose to her toy.
    learner, world = _learner(seed=2), np.random.default_rng(102)
    _train(learner, world, toys_move=False)
    low, high = _chance_band()
    assert low <= _accuracy(learner, world) <= high


def test_an_uninformative_caregiver_leaves_it_at_chance():
    learner, world = _learner(seed=3), np.random.default_rng(103)
    _train(learner, world, head_fixed=True)
    attended = world.integers(6, size=HELD_OUT)
    fixed_pose = np.broadcast_to(unit(TOYS_M[1] - HEAD_M), (HELD_OUT, 3))
    low, high = _chance_band()
    assert low <= np.mean(learner.name_toys(fixed_pose) == attended) <= high


def test_replay_learns_a_noiseless_caregiver_in_fewer_events_than_no_replay():
    # Same seed, same events; only the consolidation differs (see REPLAY_BUDGET_EVENTS).
    accuracy = {}
    for replay in (True, False):
        learner, world = _learner(seed=0, replay=replay), np.random.default_rng(100)
        _train(learner, world, events=REPLAY_BUDGET_EVENTS)
        accuracy[replay] = _accuracy(learner, world)
    assert accuracy[True] >= 0.9 and accuracy[False] <= 0.6


def test_gaze_events_are_told_the_head_poses_and_the_toys_in_view_never_hers():
    assert list(inspect.signature(PassiveLearner.gaze_events).parameters) == [
        "self", "head_poses", "toy_directions"]


def test_handing_the_events_over_in_chunks_changes_nothing():
    world = np.random.default_rng(11)
    head_poses, toys = _her_events(world, 1000)
    head_poses = head_poses.copy()
    head_poses[world.integers(1000, size=50)] = np.nan  # the tracker lost her now and then
    runs = []
    for chunks in ([1000], [300, 300, 400], [150, 150, 1, 99, 600], [1] * 10 + [990]):
        learner = _learner(seed=12, block_events=100, gate_midpoint_events=300.0, gate_width_events=60.0)
        bounds = np.cumsum([0] + chunks)
        fixated = np.concatenate([learner.gaze_events(head_poses[a:b], toys[a:b])
                                  for a, b in zip(bounds[:-1], bounds[1:], strict=True)])
        runs.append((learner, fixated))
    first, fixated = runs[0]
    assert first.updates > 0 and np.any(fixated >= 0) and np.any(fixated == -1)
    for learner, other in runs[1:]:
        _assert_same_weights(first, learner)
        assert np.array_equal(other, fixated) and learner.successes == first.successes


def test_visual_attention_fixates_a_uniformly_random_toy_and_always_learns():
    learner = _learner(seed=9, gate_midpoint_events=1e9)  # visual attention makes every shift
    fixated = learner.gaze_events(np.broadcast_to(unit(TOYS_M[0] - HEAD_M), (3000, 3)))  # she looks at LL
    counts = np.bincount(fixated, minlength=6)
    low, high = binom.interval(0.999, 3000, 1 / 6)
    assert learner.successes == 3000 and np.all((low <= counts) & (counts <= high))


def test_the_random_stream_does_not_depend_on_what_was_learned():
    # Under visual attention every event succeeds whatever the weights, so learners learning
    # at different rates must make the same picks, block after block.
    head_poses = unit(TOYS_M[np.random.default_rng(13).integers(6, size=3000)] - HEAD_M)
    picks = [_learner(seed=14, gate_midpoint_events=1e9, block_events=100, learning_rate=rate)
             .gaze_events(head_poses) for rate in (0.01, 1.0)]
    assert np.array_equal(picks[0], picks[1])


def test_a_shift_that_lands_on_nothing_teaches_nothing():
    learner = _learner(gate_midpoint_events=-1e9, block_events=1)  # LM makes every shift, consolidates
    before = learner.weights()
    # An untrained network shifts the gaze by ~0: it stays on her face, >= 27 deg from any toy.
    assert list(learner.gaze_events(unit(TOYS_M[:1] - HEAD_M))) == [-1]
    assert learner.events == 1 and learner.successes == 0 and learner.updates == 0
    for name, value in learner.weights().items():
        np.testing.assert_array_equal(value, before[name])


def test_a_shift_near_a_toy_is_foveated_and_learned_as_the_whole_shift_to_it():
    learner = _learner(gate_midpoint_events=-1e9, block_events=1, replay=False)
    face_rad = gaze_angles_rad(unit(HEAD_M))
    to_r_rad = gaze_angles_rad(unit(TOYS_M[4])) - face_rad
    learner.output_weights[:] = 0.0
    learner.output_bias[:] = to_r_rad + np.radians([4.0, -3.0])  # lands 5 deg off toy R
    assert list(learner.gaze_events(unit(TOYS_M[1:2] - HEAD_M))) == [4]
    assert learner.successes == 1 and learner.updates == 1
    # One step toward the shift face -> R, by the learning rate times the error (output bias).
    rate = learner.parameters.learning_rate
    np.testing.assert_allclose(learner.output_bias, to_r_rad + (1 - rate) * np.radians([4.0, -3.0]))


@pytest.mark.parametrize("events", [1, 5])
def test_a_learning_step_is_one_gradient_step_on_the_mean_squared_error(events):
    # No replay, a block of ``events`` successes: one step on them, the mean of their gradients.
    learner = _learner(seed=4, gate_midpoint_events=1e9, block_events=events, replay=False)
    head_poses = unit(TOYS_M[[2, 0, 5, 2, 1][:events]] - HEAD_M)
    face_rad = gaze_angles_rad(unit(HEAD_M))
    inputs = learner.parameters.input_gain * np.hstack([head_poses, np.broadcast_to(face_rad, (events, 2))])
    before = learner.weights()

    def loss(weights: dict[str, np.ndarray], targets_rad: np.ndarray) -> float:
        hidden = 1 / (1 + np.exp(-(inputs @ weights["hidden_weights"].T + weights["hidden_bias"])))
        shifts = hidden @ weights["output_weights"].T + weights["output_bias"]
        return 0.5 * float(np.mean(np.sum((shifts - targets_rad) ** 2, axis=1)))

    fixated = learner.gaze_events(head_poses)
    assert np.all((fixated >= 0) & (fixated < 6)) and learner.updates == 1
    targets_rad = gaze_angles_rad(unit(TOYS_M[fixated])) - face_rad
    after = learner.weights()
    for name, value in before.items():
        gradient = np.zeros_like(value)
        for index in np.ndindex(value.shape):
            step = dict(before, **{name: value.copy()})
            step[name][index] += 1e-6
            up = loss(step, targets_rad)
            step[name][index] -= 2e-6
            gradient[index] = (up - loss(step, targets_rad)) / 2e-6
        np.testing.assert_allclose(after[name] - value, -learner.parameters.learning_rate * gradient,
                                   atol=1e-9)


def test_the_rate_decays_with_the_updates():
    # Update u steps by learning_rate / (1 + u / rate_decay_updates): the third update (u = 2) of
    # a learner with rate_decay_updates = 2 is the first of one at half its rate.
    head_pose = unit(TOYS_M[:1] - HEAD_M)
    decayed = _learner(seed=21, gate_midpoint_events=1e9, block_events=1, replay=False, rate_decay_updates=2.0)
    decayed.updates = 2
    halved = _learner(seed=21, gate_midpoint_events=1e9, block_events=1, replay=False,
                      learning_rate=decayed.parameters.learning_rate / 2)
    assert decayed.gaze_events(head_pose) == halved.gaze_events(head_pose)
    for name, value in decayed.weights().items():
        np.testing.assert_allclose(value, halved.weights()[name], rtol=1e-14)


def test_the_same_seed_gives_the_same_weights():
    world = np.random.default_rng(5)
    head_poses = unit(TOYS_M[world.integers(6, size=3000)] - HEAD_M)
    runs = []
    for seed in (7, 7, 8):
        learner = _learner(seed=seed, block_events=100, gate_midpoint_events=1500.0, gate_width_events=300.0)
        runs.append((learner, learner.gaze_events(head_poses)))
    assert np.array_equal(runs[0][1], runs[1][1]) and runs[0][0].successes == runs[1][0].successes
    _assert_same_weights(runs[0][0], runs[1][0])
    assert not np.array_equal(runs[0][0].hidden_weights, runs[2][0].hidden_weights)


def test_a_lost_head_pose_teaches_nothing_and_names_no_toy():
    learner = _learner(gate_midpoint_events=1e9, block_events=1)  # every tracked event would teach
    before = learner.weights()
    assert list(learner.gaze_events(np.full((1, 3), np.nan))) == [-1]
    assert learner.events == 1 and learner.successes == 0 and learner.updates == 0
    assert len(learner.training_pairs()[0]) == 0
    for name, value in learner.weights().items():
        np.testing.assert_array_equal(value, before[name])
    assert learner.name_toy(np.array([np.nan, 0.0, 1.0])) == -1


def test_a_lost_head_pose_still_counts_and_draws():
    # The same events with one pose lost: the same gate time and random stream afterwards.
    head_poses = unit(TOYS_M[np.random.default_rng(15).integers(6, size=200)] - HEAD_M)
    lost = head_poses.copy()
    lost[37] = np.nan
    tracked, untracked = (_learner(seed=16, gate_midpoint_events=1e9).gaze_events(poses)
                          for poses in (head_poses, lost))
    assert untracked[37] == -1 and np.array_equal(np.delete(tracked, 37), np.delete(untracked, 37))


def test_training_pairs_are_the_successes_in_event_order():
    learner, world = _learner(seed=17, block_events=100, gate_midpoint_events=500.0,
                              gate_width_events=100.0), np.random.default_rng(18)
    head_poses, toys = _her_events(world, 2000)
    fixated = learner.gaze_events(head_poses, toys)
    won = np.flatnonzero(fixated >= 0)
    poses, directions = learner.training_pairs()
    assert len(poses) == len(directions) == learner.successes == len(won) < 2000
    assert np.array_equal(poses, head_poses[won]) and np.array_equal(directions, toys[won, fixated[won]])


def test_trained_on_noiseless_pairs_names_held_out_toys():
    # The control: the same network fitted offline on (her pose, her target) pairs.
    world = np.random.default_rng(19)
    targets_m = _moving_layouts(world, 100)[:, 0]
    head_poses = unit(targets_m - HEAD_M)
    head_poses[3] = np.nan  # skipped
    learner = PassiveLearner.trained_on(PassiveParameters(), unit(TOYS_M), unit(HEAD_M), head_poses,
                                        unit(targets_m), np.random.default_rng(20))
    assert learner.events == 0 and learner.successes == 0 and learner.updates >= 2000
    assert _accuracy(learner, world) >= 0.95


def test_trained_on_refuses_pairs_without_a_tracked_pose():
    with pytest.raises(ValueError, match="tracked"):
        PassiveLearner.trained_on(PassiveParameters(), unit(TOYS_M), unit(HEAD_M), np.full((2, 3), np.nan),
                                  unit(TOYS_M[:2]), np.random.default_rng(0))


def test_name_toys_names_where_the_learning_module_would_land_row_by_row():
    # Every shift the learning module's, every landing foveates its nearest toy, one block: what
    # gaze_events fixates is what name_toys names.
    learner = _learner(seed=6, initial_weight_scale=3.0, gate_midpoint_events=-1e9, capture_deg=180.0,
                       block_events=100)
    head_poses = unit(np.random.default_rng(6).normal(size=(60, 3)) + [0.0, 0.0, -2.0])
    head_poses[[3, 17]] = np.nan
    named = learner.name_toys(head_poses)
    assert named.shape == (60,) and named[3] == named[17] == -1 and len(set(named) - {-1}) >= 3
    assert np.array_equal(named, learner.gaze_events(head_poses))
    assert learner.name_toy(head_poses[0]) == named[0]


def test_gaze_angles_round_trip_and_point_where_the_frame_says():
    directions = unit(np.vstack([TOYS_M, HEAD_M]))
    np.testing.assert_allclose(gaze_directions(gaze_angles_rad(directions)), directions, atol=1e-12)
    right_and_down = gaze_angles_rad(unit(np.array([1.0, 1.0, 1.0])))
    np.testing.assert_allclose(right_and_down, [np.pi / 4, np.arctan(1 / np.sqrt(2))])


def test_the_gate_is_a_sigmoid_of_learning_time():
    learner = _learner(gate_midpoint_events=1000.0, gate_width_events=200.0)
    np.testing.assert_allclose(learner.gate(np.array([800.0, 1000.0, 1200.0])),
                               [1 / (1 + np.e), 0.5, 1 / (1 + np.exp(-1))])
    assert learner.gate(-1e12) == 0.0 and learner.gate(1e12) == 1.0


@pytest.mark.parametrize("change", [
    {"hidden_units": 0}, {"learning_rate": 0.0}, {"capture_deg": -1.0}, {"gate_width_events": 0.0},
    {"initial_weight_scale": -0.1}, {"block_events": 0}, {"block_events": 10.5}, {"replay": "yes"},
    {"replay_capacity": 0}, {"updates_per_block": 0}, {"replay_batch": 0}, {"rate_decay_updates": 0.0}])
def test_parameters_out_of_range_are_refused(change):
    with pytest.raises(ValueError):
        replace(PassiveParameters(), **change)


def test_toy_directions_of_the_wrong_shape_are_refused():
    with pytest.raises(ValueError, match="toy_directions"):
        PassiveLearner(PassiveParameters(), np.zeros(3), unit(HEAD_M), np.random.default_rng(0))
    with pytest.raises(ValueError, match="toy_directions"):
        _learner().gaze_events(unit(TOYS_M[:2] - HEAD_M), unit(TOYS_M))
