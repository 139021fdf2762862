"""The compiled consolidation against numpy's: the same steps to rounding, the same decisions."""

import types
from dataclasses import replace

import numpy as np

from jattn.learning.passive import PassiveLearner, PassiveParameters
from jattn.learning.passive_kernel import replay_steps
from tests.learning.table import HEAD_M, TOYS_M, unit

# How far the compiled steps may drift from numpy's (relative, per weight): numpy's SIMD exp and
# BLAS round differently from libm's exp and a plain loop (~1e-16 a step).
RELATIVE_TOLERANCE = 1e-12


def _learner(seed: int, **changes) -> PassiveLearner:
    parameters = replace(PassiveParameters(), **changes)
    return PassiveLearner(parameters, unit(TOYS_M), unit(HEAD_M), np.random.default_rng(seed))


def _numpy_replay(self: PassiveLearner, head_poses: np.ndarray, toy_directions: np.ndarray,
                  updates: int) -> None:
    """The consolidation step by step in numpy (``_step``), the draws as the learner makes them."""
    batch, chunk = self.parameters.replay_batch, 1000
    for first in range(0, updates, chunk):
        rows = self._rng.integers(len(head_poses), size=(min(chunk, updates - first), batch))
        targets_rad = self._target_shifts_rad(toy_directions[rows])
        for poses, shifts_rad in zip(head_poses[rows], targets_rad, strict=True):
            self._step(poses, shifts_rad)


def _assert_close_weights(compiled: PassiveLearner, plain: PassiveLearner) -> float:
    worst = 0.0
    for name, value in plain.weights().items():
        other = compiled.weights()[name]
        worst = max(worst, float(np.max(np.abs(other - value) / np.maximum(np.abs(value), 1e-300))))
        np.testing.assert_allclose(other, value, rtol=RELATIVE_TOLERANCE, atol=0, err_msg=name)
    return worst


def _stream(seed: int, events: int) -> tuple[np.ndarray, np.ndarray]:
    """Her noisy head poses (events, 3) and the toys placed anew (events, 6, 3), as Nico sees them."""
    world = np.random.default_rng(seed)
    layouts = np.stack([world.uniform(-0.3, 0.3, (events, 6)), np.full((events, 6), 0.21),
                        world.uniform(0.3, 0.8, (events, 6))], axis=-1)
    hers = layouts[np.arange(events), world.integers(6, size=events)]
    poses = unit(hers - HEAD_M + world.normal(0, 0.01, (events, 3)))
    poses[world.random(events) < 0.02] = np.nan  # lost now and then
    return poses, unit(layouts)


def test_compiled_steps_are_numpys_to_rounding():
    rng = np.random.default_rng(0)
    head_poses, toys = unit(rng.normal(size=(200, 3)) + [0, 0, -2]), unit(TOYS_M[rng.integers(6, size=200)])
    compiled, plain = _learner(seed=3), _learner(seed=3)
    plain._replay = types.MethodType(_numpy_replay, plain)
    for learner in (compiled, plain):
        learner._replay(head_poses, toys, 2500)  # across a chunk's end
    assert compiled.updates == plain.updates == 2500
    _assert_close_weights(compiled, plain)


def test_the_kernel_steps_one_minibatch_as_step_does():
    learner = _learner(seed=5)
    rng = np.random.default_rng(6)
    poses, shifts_rad = unit(rng.normal(size=(16, 3))), rng.normal(0, 0.3, size=(16, 2))
    weights = {name: value.copy() for name, value in learner.weights().items()}
    p = learner.parameters
    learner.updates = 7  # the rate's time
    replay_steps(weights["hidden_weights"], weights["hidden_bias"], weights["output_weights"],
                 weights["output_bias"], learner._gaze_input, poses[None], shifts_rad[None], p.input_gain,
                 p.learning_rate, p.rate_decay_updates, learner.updates)
    learner._step(poses, shifts_rad)
    for name, value in learner.weights().items():
        np.testing.assert_allclose(weights[name], value, rtol=1e-14, atol=1e-17, err_msg=name)


def test_a_short_stream_makes_the_same_decisions_and_weights_to_rounding():
    head_poses, toys = _stream(1, 20_000)
    compiled = _learner(seed=2, block_events=500, gate_midpoint_events=6000.0, gate_width_events=1500.0)
    plain = _learner(seed=2, block_events=500, gate_midpoint_events=6000.0, gate_width_events=1500.0)
    plain._replay = types.MethodType(_numpy_replay, plain)
    fixated = [learner.gaze_events(head_poses, toys) for learner in (compiled, plain)]
    assert np.array_equal(fixated[0], fixated[1]) and compiled.successes == plain.successes
    assert compiled.updates == plain.updates == 40 * compiled.parameters.updates_per_block
    assert np.array_equal(compiled.training_pairs()[0], plain.training_pairs()[0], equal_nan=True)
    _assert_close_weights(compiled, plain)
    probe = unit(TOYS_M - HEAD_M)
    assert np.array_equal(compiled.name_toys(probe), plain.name_toys(probe))


def test_trained_on_pairs_fits_as_numpy_does_to_rounding(monkeypatch):
    rng = np.random.default_rng(8)
    attended = rng.integers(6, size=300)
    poses, targets = unit(TOYS_M[attended] - HEAD_M), unit(TOYS_M[attended])
    compiled = PassiveLearner.trained_on(PassiveParameters(), unit(TOYS_M), unit(HEAD_M), poses, targets,
                                         np.random.default_rng(9))
    monkeypatch.setattr(PassiveLearner, "_replay", _numpy_replay)
    plain = PassiveLearner.trained_on(PassiveParameters(), unit(TOYS_M), unit(HEAD_M), poses, targets,
                                      np.random.default_rng(9))
    _assert_close_weights(compiled, plain)
