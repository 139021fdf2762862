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

**The environment** (:func:`run`): the caregiver is a :class:`CaregiverStream` giving,
per 10 Hz frame, her perceived head pose, the toy she looks at and the toy that is
interesting now. The agent is given the pose only while it looks at her, and never the
two toys: they decide the reward (interest) and the counters. Reward, per frame, for
what Nico is looking at: the interesting toy ``reward_interesting_toy``, another toy
``reward_other_toy``, her face ``reward_face``, each times ``1 - h`` with h the
habituation to that stimulus (:class:`Habituation`: h rises towards 1 while the stimulus
is looked at and recovers towards 0 while it is not, exponentially -- habituation is in
Triesch's Basic Set; this form is our reading, its constants are ours).

**Interpretations** (the full text of Triesch et al. was not at hand while writing; the
structure follows the paper's abstract and Doniec et al. 2006, sec. II; every number below
is marked "not in the source" and was chosen here, or by ``jattn tune-learners``):
- Triesch's infant, as we recall it, decides *when* to shift gaze (driven by habituation)
  and *where* to look (learned) separately; here both are one TD action set, with "stay"
  an action (jattn's design).
- A saccade takes one frame: the action chosen at frame t sets what is seen (and
  rewarded) at frame t+1.
- Habituation is per toy identity (and her face), not per "interesting event": a toy
  that becomes interesting again soon after a long look is still partly habituated.
- :class:`SyntheticCaregiver`: each gaze event (a fixed dwell) the interest moves to a
  new toy, chosen uniformly among the others; she looks at it with probability
  ``p_valid``, else at a uniformly chosen other toy; her head points exactly from her
  head to her toy (or is held at one fixed pose, the uninformative caregiver).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal, Protocol

import numpy as np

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


def yaw_pitch_deg(directions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Yaw and pitch (deg) of head-facing directions (N, 3) in the robot frame.

    Her head faces Nico (-Z) when neutral: yaw is the turn towards +X (Nico's right),
    pitch the tilt down (+Y) from the horizontal."""
    directions = np.atleast_2d(directions)
    x, y, z = directions[:, 0], directions[:, 1], directions[:, 2]
    return np.degrees(np.arctan2(x, -z)), np.degrees(np.arctan2(y, np.hypot(x, z)))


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
        yaw, pitch = yaw_pitch_deg(np.asarray(pose_range_directions, dtype=float))
        margin = parameters.pose_margin_deg
        self.yaw_range_deg = (float(yaw.min()) - margin, float(yaw.max()) + margin)
        self.pitch_range_deg = (float(pitch.min()) - margin, float(pitch.max()) + margin)
        self._yaw_bin_deg = (self.yaw_range_deg[1] - self.yaw_range_deg[0]) / parameters.yaw_bins
        self._pitch_bin_deg = (self.pitch_range_deg[1] - self.pitch_range_deg[0]) / parameters.pitch_bins
        grid = parameters.yaw_bins * parameters.pitch_bins
        self.off_grid_state, self.lost_state = grid, grid + 1
        self._first_toy_state = grid + 2
        self.states = grid + 2 + self.toys
        self.actions = TOY_ACTION_OFFSET + self.toys
        self.q = np.full((self.states, self.actions), parameters.initial_q)
        self.visits = np.zeros((self.states, self.actions), dtype=np.int64)  # updates of each Q(s, a)
        # The action that would repeat the current target, per state (masked in the softmax).
        self._repeat = [LOOK_AT_HER] * self._first_toy_state + [TOY_ACTION_OFFSET + k for k in range(self.toys)]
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
        if head_pose is None:
            return self.lost_state
        x, y, z = head_pose.tolist()
        if not (math.isfinite(x) and math.isfinite(y) and math.isfinite(z)):
            return self.lost_state
        yaw_bin = math.floor((math.degrees(math.atan2(x, -z)) - self.yaw_range_deg[0]) / self._yaw_bin_deg)
        pitch_bin = math.floor((math.degrees(math.atan2(y, math.hypot(x, z))) - self.pitch_range_deg[0])
                               / self._pitch_bin_deg)
        if 0 <= yaw_bin < self.parameters.yaw_bins and 0 <= pitch_bin < self.parameters.pitch_bins:
            return yaw_bin * self.parameters.pitch_bins + pitch_bin
        return self.off_grid_state

    def pose_states(self, head_poses: np.ndarray) -> np.ndarray:
        """``state_of(pose, LOOKING_AT_HER)`` for each row of ``head_poses`` (N, 3)."""
        yaw, pitch = yaw_pitch_deg(np.asarray(head_poses, dtype=float))
        lost = ~(np.isfinite(yaw) & np.isfinite(pitch))
        with np.errstate(invalid="ignore"):
            yaw_bin = np.floor((yaw - self.yaw_range_deg[0]) / self._yaw_bin_deg)
            pitch_bin = np.floor((pitch - self.pitch_range_deg[0]) / self._pitch_bin_deg)
            on_grid = ((yaw_bin >= 0) & (yaw_bin < self.parameters.yaw_bins)
                       & (pitch_bin >= 0) & (pitch_bin < self.parameters.pitch_bins))
        states = np.where(on_grid, yaw_bin * self.parameters.pitch_bins + pitch_bin, self.off_grid_state)
        return np.where(lost, self.lost_state, states).astype(int)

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


class Habituation:
    """Habituation h in [0, 1] to each stimulus: rises towards 1 while looked at (time constant
    ``rise_time_steps``), recovers towards 0 while not (``recovery_time_steps``)."""

    def __init__(self, stimuli: int, rise_time_steps: float, recovery_time_steps: float):
        self.levels = [0.0] * stimuli
        self._rise = 1.0 / rise_time_steps
        self._keep = 1.0 - 1.0 / recovery_time_steps

    def look(self, stimulus: int) -> float:
        """One frame of looking at ``stimulus`` (or at none, -1): returns its ``1 - h`` at this
        frame, then habituates it and lets the others recover."""
        levels, rise, keep = self.levels, self._rise, self._keep
        fresh = 1.0 - levels[stimulus] if stimulus >= 0 else 0.0
        for index, level in enumerate(levels):
            levels[index] = level + (1.0 - level) * rise if index == stimulus else level * keep
        return fresh


class CaregiverStream(Protocol):
    """The caregiver, one 10 Hz frame per ``step``: (her perceived head pose (3,), unit or NaN;
    the toy she looks at, -1 for none; the toy that is interesting now, -1 for none). The two
    toys are the truth: for the environment's reward and counters, never for the agent."""

    def step(self, rng: np.random.Generator) -> tuple[np.ndarray, int, int]: ...


class SyntheticCaregiver:
    """A noiseless caregiver for tests: gaze events of ``dwell_time_steps`` frames; per event the
    interest moves to a new toy (uniform among the others), she looks at it with probability
    ``p_valid`` and else at a uniform other toy; her head points exactly from ``head_m`` to her
    toy, or is always ``fixed_head_pose`` (uninformative) when that is given."""

    def __init__(self, head_m: np.ndarray, toys_m: np.ndarray, p_valid: float, dwell_time_steps: int,
                 fixed_head_pose: np.ndarray | None = None):
        offsets = np.asarray(toys_m, dtype=float) - np.asarray(head_m, dtype=float)
        self.poses = offsets / np.linalg.norm(offsets, axis=1, keepdims=True)
        if fixed_head_pose is not None:
            self.poses[:] = np.asarray(fixed_head_pose, dtype=float) / np.linalg.norm(fixed_head_pose)
        self.poses.flags.writeable = False
        self.toys = len(self.poses)
        self.p_valid = p_valid
        self.dwell_time_steps = dwell_time_steps
        self._left = 0
        self.attended, self.interesting = -1, -1

    def step(self, rng: np.random.Generator) -> tuple[np.ndarray, int, int]:
        if self._left == 0:
            self._left = self.dwell_time_steps
            previous = self.interesting
            choices = [k for k in range(self.toys) if k != previous]
            self.interesting = choices[int(rng.integers(len(choices)))]
            if rng.random() < self.p_valid:
                self.attended = self.interesting
            else:
                others = [k for k in range(self.toys) if k != self.interesting]
                self.attended = others[int(rng.integers(len(others)))]
        self._left -= 1
        return self.poses[self.attended], self.attended, self.interesting


class GazeSession:
    """The environment of one session, without the agent: the caregiver's frames, what Nico looks
    at, habituation and the reward. ``Interaction`` drives it with the project's agent; the
    Gymnasium environment ``jattn/GazeFollowing-v0`` (``jattn.envs``) with anyone's.

    Made, it draws the first frame (Nico looking at her): ``pose`` is her perceived head pose
    then. ``step(target)``: Nico's saccade to ``target`` (``LOOKING_AT_HER`` or a toy) takes
    effect, the caregiver steps, and the frame's reward for what Nico now sees is returned.
    ``attended`` and ``interesting`` are the truth of the frame, for the reward and the
    counters only. ``rng`` drives the caregiver only."""

    def __init__(self, parameters: ReinforcementParameters, toys: int, stream: CaregiverStream,
                 rng: np.random.Generator, habituation: Habituation | None = None):
        self.parameters, self.toys, self.stream, self.rng = parameters, toys, stream, rng
        self.habituation = habituation or Habituation(toys + 1, parameters.habituation_time_steps,
                                                      parameters.recovery_time_steps)
        self.looking_at = LOOKING_AT_HER
        self.pose, self.attended, self.interesting = stream.step(rng)

    def step(self, target: int) -> float:
        if not (target == LOOKING_AT_HER or 0 <= target < self.toys):
            raise ValueError(f"target {target} is neither her ({LOOKING_AT_HER}) nor a toy 0..{self.toys - 1}")
        parameters = self.parameters
        self.looking_at = target
        self.pose, self.attended, self.interesting = self.stream.step(self.rng)
        if target == LOOKING_AT_HER:
            return parameters.reward_face * self.habituation.look(self.toys)  # her face: the last stimulus
        full = parameters.reward_interesting_toy if target == self.interesting else parameters.reward_other_toy
        return full * self.habituation.look(target)


class Interaction:
    """Nico and one caregiver, frame by frame, learning as it goes: ``advance(steps)`` resumes
    where the last call stopped (what Nico looks at, its pending action, habituation), so that
    splitting a session at a checkpoint does not change it.

    Nico starts looking at her. Each frame: the action chosen last frame takes effect (one
    frame per saccade), the caregiver steps, Nico is rewarded for what it now sees
    (``GazeSession``) and learns. ``habituation`` (K toys then her face): a fresh one unless
    given; ``rng`` drives the caregiver only.
    """

    def __init__(self, agent: GazeFollowingAgent, stream: CaregiverStream, rng: np.random.Generator,
                 habituation: Habituation | None = None):
        self.agent = agent
        self.session = GazeSession(agent.parameters, agent.toys, stream, rng, habituation)
        self.state = agent.state_of(self.session.pose, LOOKING_AT_HER)
        self.action = agent.act(self.state)

    def advance(self, steps: int) -> dict:
        """``steps`` more frames; their counters (as ``run`` returns them)."""
        agent, session = self.agent, self.session
        state, action = self.state, self.action
        reward_total = 0.0
        at_her = at_interesting = shifts = followed = 0
        for _ in range(steps):
            looking_at = session.looking_at
            target = agent.target_of(action, looking_at)
            if looking_at == LOOKING_AT_HER and target != LOOKING_AT_HER:
                shifts += 1
                followed += target == session.attended  # her gaze as it was when Nico left her face
            reward = session.step(target)
            if target == LOOKING_AT_HER:
                at_her += 1
                next_state = agent.state_of(session.pose, target)
            else:
                at_interesting += target == session.interesting
                next_state = agent.state_of(None, target)
            next_action = agent.act(next_state)
            agent.learn(state, action, reward, next_state, next_action)
            reward_total += reward
            state, action = next_state, next_action
        self.state, self.action = state, action
        return {
            "steps": steps,
            "reward_total": reward_total,
            "reward_mean": reward_total / steps if steps else math.nan,
            "share_looking_at_her": at_her / steps if steps else math.nan,
            "share_looking_at_interesting": at_interesting / steps if steps else math.nan,
            "shifts_her_to_toy": shifts,
            "share_followed": followed / shifts if shifts else math.nan,
        }


def run(agent: GazeFollowingAgent, stream: CaregiverStream, steps: int, rng: np.random.Generator,
        habituation: Habituation | None = None) -> dict:
    """``steps`` frames of interaction from a fresh start (``Interaction``), learning as it goes;
    returns counters.

    Counters: ``steps``; ``reward_total``, ``reward_mean``; ``share_looking_at_her``,
    ``share_looking_at_interesting`` (of frames); ``shifts_her_to_toy`` (saccades from her
    face to a toy) and ``share_followed`` (of those, to the toy she looked at).
    """
    return Interaction(agent, stream, rng, habituation).advance(steps)
