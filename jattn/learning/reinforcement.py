"""A reinforcement learner of gaze following, after Triesch, Teuscher, Deak & Carlson (2006).

The comparison model. Triesch et al. ("Gaze following: why (not) learn it?", Developmental
Science 9(2):125-147) propose that an infant learns to follow gaze because the caregiver's
head direction predicts where something rewarding is to be seen: from a "Basic Set" of
perceptual preferences, habituation, reward-driven (temporal-difference) learning and a
caregiver who tends to look at what the infant will find interesting. Here Nico is the
infant and the table's toys are the locations.

**The agent** (:class:`GazeFollowingAgent`) is tabular TD learning -- SARSA by default,
Q-learning as an option -- with softmax (Boltzmann) action selection.

- *States.* While Nico looks at her: her perceived head pose, its yaw and pitch binned
  on a grid spanning the directions her head can face (the ``pose_range_directions``
  given to the constructor, plus a margin), one state for a pose off that grid and one
  for a lost pose (NaN). While Nico looks at toy k: one state "looking at toy k" (what
  Nico looks at is part of Triesch's infant state; what it sees there is not: whether a
  toy is interesting is learned only through the reward).
- *Actions.* Stay (keep looking), look at her, look at toy k. The action that would
  repeat the current target (looking at her while looking at her, toy k while on toy k)
  is masked out, so that staying is not counted twice in the softmax.
- *Answer.* ``name_toy``: in the state of a head pose, the toy action of highest Q value
  (deterministic, the lower toy on ties); NaN -> -1.

**The environment** -- the caregiver, habituation, the reward, and ``run`` that drives the
agent through them -- is ``learning/gaze_session``; its constants are
:class:`ReinforcementParameters`'s, beside the agent's.

**Interpretations** (the full text of Triesch et al. was not at hand while writing; the
structure follows the paper's abstract and Doniec et al. 2006, sec. II; every number below
is marked "not in the source" and was chosen here, or by ``jattn tune-learners``):
- Triesch's infant, as we recall it, decides *when* to shift gaze (driven by habituation)
  and *where* to look (learned) separately; here both are one TD action set, with "stay"
  an action (jattn's design).

The environment's readings (a saccade's frame, habituation per toy, the synthetic caregiver)
are listed in ``learning/gaze_session``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from jattn.learning.pose_grid import PoseGrid

LOOKING_AT_HER = -1  # ``looking_at`` when Nico looks at the caregiver; 0..K-1 are the toys
STAY, LOOK_AT_HER = 0, 1  # actions; toy k is action TOY_ACTION_OFFSET + k
TOY_ACTION_OFFSET = 2
_UNIFORM_BLOCK = 4096  # uniforms drawn at a time for action selection (speed only)


@dataclass(frozen=True)
class ReinforcementParameters:
    """The learner's and the synthetic environment's constants (one frame = 0.1 s)."""

    # The learner. Triesch et al. 2006: TD learning with softmax action selection (SARSA, as we
    # read it); the numbers are not in the source (full text not checked), chosen here.
    algorithm: Literal["sarsa", "q_learning"] = "sarsa"
    learning_rate: float = 0.1  # the first visit's step; not in the source
    # The step of Q(s, a) decays with its visits n(s, a): learning_rate / (1 + n / rate_decay_visits),
    # a Robbins-Monro schedule, so that the table settles instead of following the last few
    # events (a constant step forgets: its curve falls again); not in the source.
    rate_decay_visits: float = 1000.0
    discount: float = 0.8  # per frame: a horizon of ~5 frames, enough for "look at her, then
    # follow" to pay back the look; not in the source
    temperature: float = 0.1  # softmax, reward units: a learned 0.3 lead is ~20:1 odds; not in the source
    initial_q: float = 0.0  # not in the source
    # Her head pose's grid (Triesch et al.: one head direction per location, as we recall it).
    yaw_bins: int = 10  # ~5 deg per bin on the default table; not in the source
    pitch_bins: int = 10  # ~4 deg per bin; not in the source
    pose_margin_deg: float = 5.0  # around the range of her head's directions; not in the source
    # Rewards per frame, each times 1 - habituation. Triesch et al.: the interesting object and
    # her face reward, the face less (our reading); the values are not in the source.
    reward_interesting_toy: float = 1.0  # the unit of reward; not in the source
    reward_other_toy: float = 0.0  # not in the source
    reward_face: float = 0.2  # not in the source
    habituation_time_steps: float = 10.0  # rise time constant while looked at (1 s); not in the source
    recovery_time_steps: float = 100.0  # recovery time constant while not (10 s); not in the source
    # The synthetic caregiver (``SyntheticCaregiver``; the real one brings its own).
    p_valid: float = 0.75  # she looks at the interesting toy (Triesch's p_valid); value not in the source
    dwell_time_steps: int = 20  # one gaze event, 2 s (inside jattn's 0.7-3.5 s population of
    # dwells); not in the source

    def __post_init__(self) -> None:
        if self.algorithm not in ("sarsa", "q_learning"):
            raise ValueError(f"algorithm must be 'sarsa' or 'q_learning', not {self.algorithm!r}")
        if not 0 < self.learning_rate <= 1 or not 0 <= self.discount < 1 or self.temperature <= 0:
            raise ValueError("need 0 < learning_rate <= 1, 0 <= discount < 1, temperature > 0")
        if not self.rate_decay_visits > 0:
            raise ValueError(f"rate_decay_visits must be > 0, got {self.rate_decay_visits}")
        if self.yaw_bins < 1 or self.pitch_bins < 1 or self.pose_margin_deg < 0:
            raise ValueError("need yaw_bins >= 1, pitch_bins >= 1, pose_margin_deg >= 0")
        if self.habituation_time_steps < 1 or self.recovery_time_steps < 1:
            raise ValueError("habituation time constants are at least one time step")
        if not 0 <= self.p_valid <= 1 or self.dwell_time_steps < 1:
            raise ValueError("need 0 <= p_valid <= 1 and dwell_time_steps >= 1")


class GazeFollowingAgent:
    """Tabular SARSA / Q-learning over (what Nico sees) x (where it looks next).

    ``toy_directions`` (K, 3): from Nico's eyes to the toys -- the targets of its toy actions
    (only their number matters to the table). ``pose_range_directions`` (M, 3): the
    directions her head can face (at least from her head to each toy; add the one towards
    Nico's eyes when her head turns only part of the way) -- the pose grid spans their yaw
    and pitch plus ``pose_margin_deg``. ``rng``: the agent's own (action selection).
    """

    def __init__(self, parameters: ReinforcementParameters, toy_directions: np.ndarray,
                 rng: np.random.Generator, *, pose_range_directions: np.ndarray):
        toy_directions = np.asarray(toy_directions, dtype=float)
        if toy_directions.ndim != 2 or toy_directions.shape[1] != 3 or len(toy_directions) < 2:
            raise ValueError("toy_directions must be (K, 3) with K >= 2")
        self.parameters = parameters
        self.toy_directions = toy_directions
        self.toys = len(toy_directions)
        self.grid = PoseGrid(parameters.yaw_bins, parameters.pitch_bins, parameters.pose_margin_deg,
                             pose_range_directions)
        self.yaw_range_deg, self.pitch_range_deg = self.grid.yaw_range_deg, self.grid.pitch_range_deg
        self._yaw_bin_deg, self._pitch_bin_deg = self.grid.yaw_bin_deg, self.grid.pitch_bin_deg
        grid = self.grid.cells
        self.off_grid_state, self.lost_state = self.grid.off_grid, self.grid.lost
        self._first_toy_state = grid + 2
        self.states = grid + 2 + self.toys
        self.actions = TOY_ACTION_OFFSET + self.toys
        self.q = np.full((self.states, self.actions), parameters.initial_q)
        self.visits = np.zeros((self.states, self.actions), dtype=np.int64)  # updates of each Q(s, a)
        # The action that would repeat the current target, per state (masked in the softmax).
        self._repeat = [LOOK_AT_HER] * self._first_toy_state + [TOY_ACTION_OFFSET + k for k in range(self.toys)]
        self.repeat_actions = np.array(self._repeat, dtype=np.int64)  # the same, for the compiled loop
        self._rng = rng
        self._uniforms = rng.random(_UNIFORM_BLOCK)
        self._next_uniform = 0
        self.steps = 0  # learning updates so far

    # --- what Nico perceives -------------------------------------------------------------------

    def state_of(self, head_pose: np.ndarray | None, looking_at: int) -> int:
        """The state: her binned head pose while looking at her, else "looking at toy k"."""
        if looking_at != LOOKING_AT_HER:
            if not 0 <= looking_at < self.toys:
                raise ValueError(f"looking_at {looking_at} is neither her ({LOOKING_AT_HER}) nor a toy")
            return self._first_toy_state + looking_at
        return self.grid.cell_of(head_pose)

    def states_at_her(self, head_poses: np.ndarray) -> np.ndarray:
        """``state_of(pose, LOOKING_AT_HER)`` for each row of ``head_poses`` (N, 3), bit for bit
        (compiled; the few poses at a bin's edge through ``state_of`` itself)."""
        return self.grid.cells_exact(head_poses)

    def pose_states(self, head_poses: np.ndarray) -> np.ndarray:
        """``state_of(pose, LOOKING_AT_HER)`` for each row of ``head_poses`` (N, 3)."""
        return self.grid.cells_of(head_poses)

    # --- acting and learning ---------------------------------------------------------------------

    def act(self, state: int) -> int:
        """An action by softmax over the state's Q values (the repeat of the target masked)."""
        values = self.q[state].tolist()
        values[self._repeat[state]] = -math.inf
        top = max(values)
        temperature = self.parameters.temperature
        weights = [math.exp((value - top) / temperature) for value in values]
        if self._next_uniform == _UNIFORM_BLOCK:
            self._uniforms = self._rng.random(_UNIFORM_BLOCK)
            self._next_uniform = 0
        threshold = self._uniforms[self._next_uniform] * sum(weights)
        self._next_uniform += 1
        cumulative = 0.0
        for action, weight in enumerate(weights):
            cumulative += weight
            if threshold < cumulative:
                return action
        return max(action for action, weight in enumerate(weights) if weight > 0)  # float rounding

    def uniform_block(self) -> tuple[np.ndarray, int]:
        """The uniforms ``act`` draws from and the index of its next one, a fresh block drawn first
        when this one is used up (as ``act`` draws it)."""
        if self._next_uniform == _UNIFORM_BLOCK:
            self._uniforms = self._rng.random(_UNIFORM_BLOCK)
            self._next_uniform = 0
        return self._uniforms, self._next_uniform

    def used_uniforms(self, count: int) -> None:
        """``count`` uniforms of ``uniform_block`` taken, as ``count`` calls of ``act`` take them."""
        self._next_uniform += count

    def learn(self, state: int, action: int, reward: float, next_state: int, next_action: int) -> None:
        """One TD update of Q(state, action) towards reward + discount * (SARSA: Q of the next
        action taken; Q-learning: the best allowed next action), its step decayed with the
        pair's visits."""
        if self.parameters.algorithm == "sarsa":
            following = self.q[next_state, next_action]
        else:
            row = self.q[next_state].tolist()
            row[self._repeat[next_state]] = -math.inf
            following = max(row)
        error = reward + self.parameters.discount * following - self.q[state, action]
        visits = self.visits[state, action]
        rate = self.parameters.learning_rate / (1.0 + visits / self.parameters.rate_decay_visits)
        self.q[state, action] += rate * error
        self.visits[state, action] = visits + 1
        self.steps += 1

    def target_of(self, action: int, looking_at: int) -> int:
        """What Nico looks at after ``action`` (``LOOKING_AT_HER`` or a toy)."""
        if action == STAY:
            return looking_at
        return LOOKING_AT_HER if action == LOOK_AT_HER else action - TOY_ACTION_OFFSET

    # --- the test-time answer --------------------------------------------------------------------

    def name_toy(self, head_pose: np.ndarray) -> int:
        """The toy of highest Q value in the state of ``head_pose`` (Nico looking at her); -1 if NaN."""
        return int(self.name_toys(np.asarray(head_pose, dtype=float)[None, :])[0])

    def name_toys(self, head_poses: np.ndarray) -> np.ndarray:
        """``name_toy`` for each row of ``head_poses`` (N, 3)."""
        states = self.pose_states(head_poses)
        toys = np.argmax(self.q[states, TOY_ACTION_OFFSET:], axis=1)
        return np.where(states == self.lost_state, -1, toys)
