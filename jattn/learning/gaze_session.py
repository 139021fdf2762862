"""The environment of the reinforcement learner of gaze following, after Triesch, Teuscher, Deak
& Carlson (2006): the caregiver, habituation and the reward; the agent is
``learning/reinforcement``.

**The environment** (:func:`run`): the caregiver is a :class:`CaregiverStream` giving,
per 10 Hz frame, her perceived head pose, the toy she looks at and the toy that is
interesting now. The agent is given the pose only while it looks at her, and never the
two toys: they decide the reward (interest) and the counters. Reward, per frame, for
what Nico is looking at: the interesting toy ``reward_interesting_toy``, another toy
``reward_other_toy``, her face ``reward_face``, each times ``1 - h`` with h the
habituation to that stimulus (:class:`Habituation`: h rises towards 1 while the stimulus
is looked at and recovers towards 0 while it is not, exponentially -- habituation is in
Triesch's Basic Set; this form is our reading, its constants are ours). The constants are
``ReinforcementParameters``'s.

**Interpretations** (as for the agent: the full text of Triesch et al. was not at hand while
writing; the structure follows the paper's abstract and Doniec et al. 2006, sec. II; every
number, in ``ReinforcementParameters``, is marked "not in the source" and was chosen there, or
by ``jattn tune-learners``):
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
from typing import Protocol, runtime_checkable

import numpy as np

from jattn.learning import reinforcement_kernel
from jattn.learning.reinforcement import LOOKING_AT_HER, GazeFollowingAgent, ReinforcementParameters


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


@runtime_checkable
class PlannedStream(Protocol):
    """A ``CaregiverStream`` that plans her frames ahead and shows them, so that ``Interaction``
    runs a block of them at a time, compiled (``learning/reinforcement_kernel``)."""

    def step(self, rng: np.random.Generator) -> tuple[np.ndarray, int, int]: ...

    def ahead(self, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The frames ``step`` returns next, in order, as (poses (n, 3), attended (n,), interesting
        (n,)), n >= 1: those planned, more planned first (from ``rng``, as ``step`` would) when
        none are left."""
        ...

    def skip(self, frames: int) -> None:
        """Past the first ``frames`` of ``ahead``, as that many ``step`` calls would go."""
        ...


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
        """``steps`` more frames; their counters (as ``run`` returns them). Compiled when the agent,
        habituation and stream are the project's own and the stream plans ahead
        (``PlannedStream``); the plain loop below is the reference it reproduces bit for bit."""
        if (type(self.agent) is GazeFollowingAgent and type(self.session.habituation) is Habituation
                and isinstance(self.session.stream, PlannedStream)):
            return self._advance_planned(steps)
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
        return counters_of(steps, reward_total, at_her, at_interesting, shifts, followed)

    def _advance_planned(self, steps: int) -> dict:
        """``advance`` through ``reinforcement_kernel.run_frames``, a block of the stream's frames
        at a time: each block ends where the planned frames or the agent's uniforms do, and the
        next are drawn as the plain loop draws them (frames first, then uniforms, in the frame
        that needs them)."""
        agent, session, stream = self.agent, self.session, self.session.stream
        parameters, habituation = agent.parameters, session.habituation
        constants = tuple(float(value) for value in (
            parameters.learning_rate, parameters.rate_decay_visits, parameters.discount, parameters.temperature,
            parameters.reward_face, parameters.reward_interesting_toy, parameters.reward_other_toy,
            habituation._rise, habituation._keep))
        levels = np.array(habituation.levels, dtype=float)
        counters = np.zeros(4, dtype=np.int64)  # at her, at the interesting toy, shifts, followed
        reward_total, done = 0.0, 0
        while done < steps:
            poses, attended, interesting = stream.ahead(session.rng)
            uniforms, next_uniform = agent.uniform_block()
            count = min(steps - done, len(attended), len(uniforms) - next_uniform)
            ran, self.state, self.action, session.looking_at, _, reward_total = reinforcement_kernel.run_frames(
                agent.q, agent.visits, agent.repeat_actions, levels, agent.states_at_her(poses[:count]),
                attended[:count], interesting[:count], uniforms, next_uniform, self.state, self.action,
                session.looking_at, session.attended, constants, parameters.algorithm == "q_learning",
                agent.state_of(None, 0), counters, reward_total, reinforcement_kernel.COMPENSATED_SUM)
            stream.skip(ran)
            agent.used_uniforms(ran)
            agent.steps += ran
            session.pose, session.attended, session.interesting = (
                poses[ran - 1], int(attended[ran - 1]), int(interesting[ran - 1]))
            done += ran
        habituation.levels[:] = levels.tolist()
        at_her, at_interesting, shifts, followed = counters.tolist()
        return counters_of(steps, reward_total, at_her, at_interesting, shifts, followed)


def counters_of(steps: int, reward_total: float, at_her: int, at_interesting: int, shifts: int,
              followed: int) -> dict:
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
