"""A passive joint-attention learner after Nagai, Hosoda, Morita & Asada (2003).

Source: Y. Nagai, K. Hosoda, A. Morita and M. Asada, "A constructive model for the development
of joint attention", Connection Science 15(4):211-229, 2003; its workshop version, Nagai, Hosoda
& Asada, "How does an infant acquire the ability of joint attention?: A constructive approach",
Epigenetic Robotics 2003 (Lund Univ. Cognitive Studies 101, pp. 91-98), cited below as [EpiRob].

The model. Nico looks at the caregiver's face, records her head pose, and shifts its gaze. A
*gate* picks the shift: with probability ``g(t)``, a sigmoid of learning time ``t`` (the
"selecting rate" of the learning module, [EpiRob] Fig. 6a), the *learning module* (LM) proposes
it; otherwise *visual attention* does -- the salient-feature detector picks an object in view
and the *visual-feedback controller* (VF) servoes the gaze onto it. The LM is a three-layer
feed-forward network, input: her head pose and Nico's current gaze (both inputs of [EpiRob]
2.2.4, where the pose is an image of her face); sigmoid hidden layer; linear output: the gaze
shift. The *internal evaluator* fires learning whenever some object is at the fovea after the
shift ([EpiRob] eq. 3) -- it cannot tell hers from another -- and the LM is trained by
back-propagation on (input, the shift performed). Early on VF pairs her pose with a random
object; those wrong pairings are meant to wash out as outliers ([EpiRob] abstract).

Readings of the source, here:

- *Salient object*: a uniformly random toy among the toys in view (all toys are taken to be
  equally salient and in view).
- *Gaze shift*: (yaw, pitch) in rad from the face direction to the new gaze direction, yaw
  about Y (atan2(x, z)), pitch positive downward (+Y). Nico's gaze is taken as a direction from
  the origin (the left camera), not a neck posture.
- *Current gaze input*: always the face direction here (every event starts on her face), so
  it is constant; it is kept as an input to stay faithful to [EpiRob] 2.2.4.
- *Feedback after an LM shift*: the gaze lands where the LM sends it. If a toy is within
  ``capture_deg`` of the landed gaze it is in the central view and VF brings it to the fovea
  (the nearest such toy); otherwise nothing is at the fovea: a failure, which teaches nothing.
  [EpiRob]'s d_th is a radius in pixels; ``capture_deg`` is the same test as an angle.
- *Learning target*: the whole shift from the face to the fixated toy (LM's shift plus VF's
  correction), on half the squared error.
- *How it is trained* (not in the source, which gives no schedule). Nagai et al.'s network was
  trained on the data it gathered and Doniec et al.'s active learner is refit on all its samples;
  one constant-rate step per success, in a Python call per event, was less effort than either,
  and too slow to run for long. So the events come in *blocks* of ``block_events``, counted from
  construction (how the events are handed over changes nothing). Within a block every decision
  -- gate, VF's pick, LM's shift, the capture test -- uses the weights of the block's start;
  after it the learner *consolidates*: ``updates_per_block`` minibatch steps, each on
  ``replay_batch`` successes drawn uniformly with replacement from the *replay memory*, the
  latest ``replay_capacity`` successes (first in, first out). Not all of them: replaying every
  success since the start kept the learner at chance (three of three seeds to 10^6 events in
  ``benchmarks/bench_passive.py``'s world; 100% with the latest 10^3 or 10^4). VF's early random
  pairings and the LM's captures of whatever toy lay near where it landed are each
  self-consistent; kept for ever they outvote the captures of her toy that pull a shift toward
  it, so the learner has to forget them. With ``replay=False`` it makes one step per block on
  the block's own successes, each used once (the online baseline; ``block_events=1``,
  ``replay=False`` and an infinite ``rate_decay_updates`` give back the per-event learner).
- *Step size*: ``learning_rate / (1 + u / rate_decay_updates)`` for the u-th update of the
  learner's life (Robbins-Monro: the steps sum to infinity, their squares do not), so the
  weights settle instead of following the latest minibatches for ever. It has to stay high until
  the learner has found her toys: 10^4 instead of 3x10^4 updates froze it at chance.
- *Answer at test time* (``name_toys``): the LM's shift applied from the face; the toy nearest
  in angle to where it lands. No gate, no feedback, no learning.
- *Where the information comes from*: the evaluator's verdict and VF's pick do not depend on
  which toy she looks at, so her head pose is associated with her toy more often than with any
  other only if the other toys are *not in the same places every time* -- Nagai et al. placed
  objects anew; Doniec et al. (2006, sec. II) put it as "the random spatial distribution of
  negative examples tend[s] to cancel each other out". With one fixed layout every toy is
  paired with every pose equally often and the learner stays at chance. ``gaze_events``
  therefore takes the toys Nico perceives at each event (default: the layout given at
  construction).
- *Controls*: ``training_pairs`` hands out the successes as gaze-following labels (for another
  learner), and ``PassiveLearner.trained_on`` fits the same network offline, with the same
  steps and rate, on given pairs (e.g. Nico's pointing samples).

Nagai et al. report > 2x10^5 learning steps for a success rate of about 0.8 with three
objects, less with more (Doniec et al. 2006, sec. II and Fig. 8). No network sizes, learning
rate, gate constants or d_th are given in the text available to us: every such value below is
chosen here and marked "not in the source". A short search on the per-event learner (noiseless
caregiver, six toys placed anew each event) set the network and the gate: ``capture_deg`` 5
learnt far slower than 10 or 20, unscaled inputs (gain 1) stalled, the gate's midpoint moved
the curve little. The schedule was set the same way, one factor at a time on three to six seeds
(``benchmarks/bench_passive.py`` prints the figures). The number of updates decides the speed:
with 20 updates of 16 successes per 1000 events the learner is at 83-100% by 3x10^5 events and
at 100% by 10^6 (six of six seeds); with 10, slower; with 100, at 100% by 10^5 but for five
times the compute (the per-event learner: 100% by 6x10^4 events, at ~100 us an event). Then
come a short memory (10^3 rather than 3x10^3 or 10^4) and a larger initial weight scale (0.5
or 1 rather than 0.1), which speed the start.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from jattn.learning.passive_kernel import replay_steps

_INITIAL_MEMORY = 1024  # successes the replay memory holds before it first doubles


@dataclass(frozen=True)
class PassiveParameters:
    """Constants of the passive learner (events are gaze events, updates minibatch steps)."""

    hidden_units: int = 12  # not in the source ([EpiRob] 2.2.4: a three-layer network, size not given)
    learning_rate: float = 0.3  # not in the source (back-propagation, rate not given): the first step's
    initial_weight_scale: float = 0.5  # not in the source: sd of the initial weights
    input_gain: float = 4.0  # not in the source: unit-vector inputs scaled into the sigmoids' slope
    gate_midpoint_events: float = 20_000.0  # not in the source ([EpiRob] Fig. 6a: a sigmoid of time)
    gate_width_events: float = 4_000.0  # not in the source: 1/slope of the gate's log-odds
    capture_deg: float = 10.0  # not in the source ([EpiRob] eq. 3: d_th, in pixels, value not given)
    block_events: int = 1000  # not in the source: events decided on one set of weights, then consolidated
    replay: bool = True  # not in the source: consolidate on remembered successes, not the block's alone
    replay_capacity: int = 1000  # not in the source: the latest successes replay draws from (FIFO)
    updates_per_block: int = 20  # not in the source: minibatch steps per consolidation (with replay)
    replay_batch: int = 16  # not in the source: successes per minibatch step (with replay)
    rate_decay_updates: float = 30_000.0  # not in the source: updates after which the rate has halved

    def __post_init__(self) -> None:
        for name in ("hidden_units", "block_events", "replay_capacity", "updates_per_block", "replay_batch"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
                raise ValueError(f"{name} must be an integer >= 1, got {value!r}")
        for name in ("learning_rate", "input_gain", "gate_width_events", "capture_deg", "rate_decay_updates"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be > 0, got {getattr(self, name)}")
        if self.initial_weight_scale < 0:
            raise ValueError(f"initial_weight_scale must be >= 0, got {self.initial_weight_scale}")
        if not isinstance(self.replay, (bool, np.bool_)):
            raise ValueError(f"replay must be True or False, got {self.replay!r}")


def gaze_angles_rad(directions: np.ndarray) -> np.ndarray:
    """(yaw, pitch) in rad of unit vectors (..., 3), robot frame: yaw about Y, pitch toward +Y."""
    x, y, z = directions[..., 0], directions[..., 1], directions[..., 2]
    return np.stack([np.arctan2(x, z), np.arctan2(y, np.hypot(x, z))], axis=-1)


def gaze_directions(angles_rad: np.ndarray) -> np.ndarray:
    """Unit vectors (..., 3) from (yaw, pitch) in rad (..., 2): the inverse of ``gaze_angles_rad``."""
    yaw, pitch = angles_rad[..., 0], angles_rad[..., 1]
    return np.stack([np.cos(pitch) * np.sin(yaw), np.sin(pitch), np.cos(pitch) * np.cos(yaw)], axis=-1)


class PassiveLearner:
    """Nagai et al.'s gate, visual attention, internal evaluator and learning module.

    Args:
        parameters: the learner's constants.
        toy_directions: (K, 3) unit vectors from Nico's eyes to the toys (robot frame), as Nico
            perceives them: the layout ``name_toys`` answers in and the default for ``gaze_events``.
        face_direction: (3,) unit vector from Nico's eyes to her face, where every event starts.
        rng: the only source of randomness (initial weights, the gate, VF's pick, the replay).

    Attributes:
        events: gaze events so far (the gate's learning time).
        successes: events that ended with a toy at the fovea (each went into the replay memory).
        updates: minibatch steps so far (the decaying rate's time).
    """

    def __init__(self, parameters: PassiveParameters, toy_directions: np.ndarray,
                 face_direction: np.ndarray, rng: np.random.Generator):
        self.parameters = parameters
        self.toy_directions = _toys(toy_directions)
        self.face_direction = np.asarray(face_direction, dtype=float).reshape(3)
        self._rng = rng
        self._face_rad = gaze_angles_rad(self.face_direction)
        self._gaze_input = parameters.input_gain * self._face_rad  # the current-gaze inputs, always the face
        self._cos_capture = np.cos(np.radians(parameters.capture_deg))
        inputs, hidden = 5, parameters.hidden_units  # head pose (3) + current gaze (yaw, pitch)
        scale = parameters.initial_weight_scale
        self.hidden_weights = rng.normal(0.0, scale, size=(hidden, inputs))
        self.hidden_bias = np.zeros(hidden)
        self.output_weights = rng.normal(0.0, scale, size=(2, hidden))
        self.output_bias = np.zeros(2)
        self.events = 0
        self.successes = 0
        self.updates = 0
        # Every success in event order: her pose and the direction of the toy fixated.
        self._memory_poses = np.empty((_INITIAL_MEMORY, 3))
        self._memory_toys = np.empty((_INITIAL_MEMORY, 3))
        self._block_first_success = 0  # where the current block's successes begin in the memory
        self._block_draws = np.empty((0, 2))  # the current block's (gate, salient) uniforms

    @classmethod
    def trained_on(cls, parameters: PassiveParameters, toy_directions: np.ndarray,
                   face_direction: np.ndarray, head_poses: np.ndarray, target_directions: np.ndarray,
                   rng: np.random.Generator, updates: int | None = None) -> PassiveLearner:
        """A learner whose network is fitted offline on given pairs instead of gaze events.

        The target of a pair is the shift from the face to its direction, as for a success;
        the fit is the consolidation's: minibatches of ``replay_batch`` pairs drawn with
        replacement, the decaying rate. No events, no memory: ``name_toys`` answers as usual.

        Args:
            parameters, toy_directions, face_direction, rng: as for the constructor.
            head_poses: (M, 3) her head poses as perceived; NaN where the tracker lost her.
            target_directions: (M, 3) unit vectors from Nico's eyes to the target of each pose.
                Pairs with a NaN in either are skipped.
            updates: minibatch steps; default ``max(2000, 50 epochs)``, an epoch being
                ``ceil(M / replay_batch)`` steps (enough to settle on a few hundred pairs).
        """
        learner = cls(parameters, toy_directions, face_direction, rng)
        head_poses = np.asarray(head_poses, dtype=float).reshape(-1, 3)
        target_directions = np.asarray(target_directions, dtype=float).reshape(-1, 3)
        if len(head_poses) != len(target_directions):
            raise ValueError(f"{len(head_poses)} head poses but {len(target_directions)} targets")
        tracked = np.all(np.isfinite(head_poses) & np.isfinite(target_directions), axis=1)
        if not np.any(tracked):
            raise ValueError("no tracked head pose to train on")
        if updates is None:
            updates = max(2000, 50 * -(-int(np.sum(tracked)) // parameters.replay_batch))
        learner._replay(head_poses[tracked], target_directions[tracked], updates)
        return learner

    def gate(self, events: float | np.ndarray) -> float | np.ndarray:
        """Probability that the learning module, not visual attention, makes the shift."""
        p = self.parameters
        return _sigmoid((np.asarray(events, dtype=float) - p.gate_midpoint_events) / p.gate_width_events)

    def gaze_events(self, head_poses: np.ndarray, toy_directions: np.ndarray | None = None) -> np.ndarray:
        """Gaze events in turn: choose VF or LM, shift, evaluate, remember successes; after each
        block (every ``block_events`` events since construction, however the calls split them)
        consolidate. Within a block the decisions use the weights of its start.

        Args:
            head_poses: (N, 3) her head's facing direction as Nico's tracker perceives it; a NaN
                row when the tracker lost her (that event then teaches nothing and fixates
                nothing, but counts for the gate and uses its random draws).
            toy_directions: (N, K, 3) the toys Nico perceives at each event, if they have moved
                since construction; never which one she looks at.

        Returns:
            (N,) the index of the toy fixated at each event (-1: none).
        """
        head_poses = np.asarray(head_poses, dtype=float).reshape(-1, 3)
        count = len(head_poses)
        if toy_directions is not None:
            toy_directions = np.asarray(toy_directions, dtype=float)
            if toy_directions.ndim != 3 or toy_directions.shape[0] != count or toy_directions.shape[2] != 3:
                raise ValueError(f"toy_directions must be ({count}, K, 3), got shape {toy_directions.shape}")
        block = self.parameters.block_events
        fixated = np.empty(count, dtype=int)
        start = 0
        while start < count:
            into_block = self.events % block
            if into_block == 0:
                # The whole block's draws at its start, whatever happens and however the
                # events are handed over: the random stream does not depend on either.
                self._block_draws = self._rng.random((block, 2))
            stop = min(count, start + block - into_block)
            toys = self.toy_directions if toy_directions is None else toy_directions[start:stop]
            fixated[start:stop] = self._decide(head_poses[start:stop], toys,
                                               self._block_draws[into_block:into_block + stop - start])
            self.events += stop - start
            if self.events % block == 0:
                self._consolidate()
            start = stop
        return fixated

    def training_pairs(self) -> tuple[np.ndarray, np.ndarray]:
        """The successes so far, in event order: (M, 3) her head poses as perceived and (M, 3)
        unit directions from Nico's eyes to the toy that ended at the fovea (copies)."""
        return self._memory_poses[:self.successes].copy(), self._memory_toys[:self.successes].copy()

    def name_toy(self, head_pose: np.ndarray) -> int:
        """The toy the learning module's shift lands nearest to (-1 for a NaN head pose)."""
        return int(self.name_toys(np.asarray(head_pose, dtype=float).reshape(1, 3))[0])

    def name_toys(self, head_poses: np.ndarray) -> np.ndarray:
        """``name_toy`` for each row of (N, 3) head poses, vectorised: (N,) toy indices."""
        head_poses = np.asarray(head_poses, dtype=float).reshape(-1, 3)
        valid = np.all(np.isfinite(head_poses), axis=1)
        shifts_rad = self._lm_shifts_rad(np.where(valid[:, None], head_poses, 0.0))
        landed = gaze_directions(self._face_rad + shifts_rad)
        return np.where(valid, np.argmax(landed @ self.toy_directions.T, axis=1), -1)

    def weights(self) -> dict[str, np.ndarray]:
        """Copies of the learning module's weights and biases."""
        return {"hidden_weights": self.hidden_weights.copy(), "hidden_bias": self.hidden_bias.copy(),
                "output_weights": self.output_weights.copy(), "output_bias": self.output_bias.copy()}

    def _decide(self, head_poses: np.ndarray, toys: np.ndarray, draws: np.ndarray) -> np.ndarray:
        """Events of one block on its weights: (n,) toys fixated; the successes remembered.

        ``toys`` is (K, 3) for every event or (n, K, 3) per event; ``draws`` (n, 2) uniforms.
        """
        count, toy_count = len(head_poses), toys.shape[-2]
        tracked = np.all(np.isfinite(head_poses), axis=1)
        use_learning_module = draws[:, 0] < self.gate(self.events + np.arange(count))
        # floor(u K) is uniform on 0..K-1 and takes one draw whatever K is.
        fixated = np.minimum((draws[:, 1] * toy_count).astype(int), toy_count - 1)
        fixated[~tracked] = -1
        shifted = np.flatnonzero(use_learning_module & tracked)
        if len(shifted):
            landed = gaze_directions(self._face_rad + self._lm_shifts_rad(head_poses[shifted]))
            seen = toys if toys.ndim == 2 or len(shifted) == count else toys[shifted]
            cosines = landed @ seen.T if toys.ndim == 2 else np.einsum("nkd,nd->nk", seen, landed)
            nearest = np.argmax(cosines, axis=1)
            # Nothing in the central view: nothing at the fovea, nothing learned.
            captured = np.take_along_axis(cosines, nearest[:, None], axis=1)[:, 0] >= self._cos_capture
            fixated[shifted] = np.where(captured, nearest, -1)
        won = np.flatnonzero(fixated >= 0)
        self._remember(head_poses[won], toys[fixated[won]] if toys.ndim == 2 else toys[won, fixated[won]])
        return fixated

    def _remember(self, head_poses: np.ndarray, toy_directions: np.ndarray) -> None:
        """Append successes to the memory, doubling its arrays when full."""
        end = self.successes + len(head_poses)
        if end > len(self._memory_poses):
            capacity = max(end, 2 * len(self._memory_poses))
            for name in ("_memory_poses", "_memory_toys"):
                grown = np.empty((capacity, 3))
                grown[:self.successes] = getattr(self, name)[:self.successes]
                setattr(self, name, grown)
        self._memory_poses[self.successes:end] = head_poses
        self._memory_toys[self.successes:end] = toy_directions
        self.successes = end

    def _consolidate(self) -> None:
        """After a block: minibatch steps on the replay memory, or one on the block's successes."""
        p = self.parameters
        if p.replay:
            if self.successes:
                recent = slice(max(0, self.successes - p.replay_capacity), self.successes)
                self._replay(self._memory_poses[recent], self._memory_toys[recent], p.updates_per_block)
        elif self.successes > self._block_first_success:
            block = slice(self._block_first_success, self.successes)
            self._step(self._memory_poses[block], self._target_shifts_rad(self._memory_toys[block]))
        self._block_first_success = self.successes

    def _replay(self, head_poses: np.ndarray, toy_directions: np.ndarray, updates: int) -> None:
        """``updates`` steps, each on ``replay_batch`` (pose, toy) pairs drawn uniformly with
        replacement; the draws, gathers and targets for up to a chunk of steps at once, the steps
        compiled (``passive_kernel``: ``_step``'s arithmetic, equal to it to rounding)."""
        p = self.parameters
        batch, chunk = p.replay_batch, 1000
        for first in range(0, updates, chunk):
            rows = self._rng.integers(len(head_poses), size=(min(chunk, updates - first), batch))
            targets_rad = self._target_shifts_rad(toy_directions[rows])
            replay_steps(self.hidden_weights, self.hidden_bias, self.output_weights, self.output_bias,
                         self._gaze_input, head_poses[rows], targets_rad, p.input_gain, p.learning_rate,
                         p.rate_decay_updates, self.updates)
            self.updates += len(rows)

    def _target_shifts_rad(self, toy_directions: np.ndarray) -> np.ndarray:
        """The shifts (..., 2) in rad from the face to toys (..., 3): the learning targets."""
        return gaze_angles_rad(toy_directions) - self._face_rad

    def _step(self, head_poses: np.ndarray, shifts_rad: np.ndarray) -> None:
        """One back-propagation step on half the mean squared error of the shifts (n, 2) in rad.

        The gaze input is the same for every event (the face), so it enters as a constant
        added to the hidden layer: the same network and gradient as feeding it row by row.
        """
        p = self.parameters
        rate = p.learning_rate / (1.0 + self.updates / p.rate_decay_updates) / len(head_poses)
        poses_in = p.input_gain * head_poses
        pose_weights, gaze_weights = self.hidden_weights[:, :3], self.hidden_weights[:, 3:]  # views
        hidden = _sigmoid(poses_in @ pose_weights.T + (gaze_weights @ self._gaze_input + self.hidden_bias))
        # The output error times the step size: every gradient below is linear in it.
        error = rate * (hidden @ self.output_weights.T + (self.output_bias - shifts_rad))
        hidden_error = (error @ self.output_weights) * (hidden - hidden * hidden)
        hidden_error_sum = hidden_error.sum(axis=0)
        self.output_weights -= error.T @ hidden
        self.output_bias -= error.sum(axis=0)
        pose_weights -= hidden_error.T @ poses_in
        gaze_weights -= np.outer(hidden_error_sum, self._gaze_input)
        self.hidden_bias -= hidden_error_sum
        self.updates += 1

    def _lm_shifts_rad(self, head_poses: np.ndarray) -> np.ndarray:
        """The learning module's (yaw, pitch) shifts (n, 2) for tracked head poses (n, 3)."""
        gaze_weights = self.hidden_weights[:, 3:]
        hidden = _sigmoid((self.parameters.input_gain * head_poses) @ self.hidden_weights[:, :3].T
                          + (gaze_weights @ self._gaze_input + self.hidden_bias))
        return hidden @ self.output_weights.T + self.output_bias


def _sigmoid(x: np.ndarray) -> np.ndarray:
    # The logistic function. exp rather than tanh: numpy vectorises it and it is the bulk of a
    # forward pass; where it overflows (x < -709) the result is 0, as it should be.
    with np.errstate(over="ignore"):
        return 1.0 / (1.0 + np.exp(-x))


def _toys(toy_directions: np.ndarray) -> np.ndarray:
    toys = np.asarray(toy_directions, dtype=float)
    if toys.ndim != 2 or toys.shape[1] != 3 or len(toys) == 0:
        raise ValueError(f"toy_directions must be (K, 3) with K >= 1, got shape {toys.shape}")
    return toys
