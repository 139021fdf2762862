"""A contextual-bandit learner of gaze following: LinUCB (Li, Chu, Langford & Schapire 2010, "A
contextual-bandit approach to personalized news article recommendation", WWW; its disjoint
model, Algorithm 1) over the reinforcement learner's own features.

It is the modern baseline beside the 2006 tabular TD learner (``learning/reinforcement``): the
same environment (``learning/gaze_session``: her 10 Hz frames, habituation and the reward, with
the reinforcement learner's constants), the same perception (her head pose's cell of the same
``PoseGrid`` while Nico looks at her), the same reward -- but no credit over time: each decision
is scored by the reward of the frame it leads to.

- *Context*: the one-hot cell of her perceived head pose (``learning/pose_grid``: the grid cells,
  off the grid, lost) -- the reinforcement learner's state while Nico looks at her.
- *Arms*: keep watching her (``WATCH``), or look at toy k (arm 1 + k).
- *Reward of a pull*: the reward of the next frame, what the saccade shows (one frame per
  saccade, as for the reinforcement learner): the interesting toy's, another toy's or her
  face's, each times one minus its habituation.
- *After a toy*: Nico looks back at her the next frame (a fixed rule: the bandit decides only
  where to look from her face; how long to stay is the temporal credit it does not have).
- *LinUCB with one-hot contexts*: arm a's ridge regression has A_a = ridge I + sum x x^T, so
  A_a is diagonal and the pull's score in cell c is ``theta + exploration / sqrt(ridge + n)``
  with ``theta = rewards / (ridge + n)`` over its n pulls there (the upper confidence bound of
  Li et al.'s eq. 4, alpha = ``exploration``). Ties go to the lower arm (watching first).
- *Answer* (``name_toys``): in the cell of a head pose, the toy arm of the highest estimate
  ``theta`` (no bonus; the lower toy on ties); a lost pose names none (-1).

Its numbers (``exploration``, ``ridge`` and the grid) are not in the source for this task;
``jattn tune-learners`` searches them as it searches every learner's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from jattn.learning import bandit_kernel
from jattn.learning.gaze_session import CaregiverStream, GazeSession, PlannedStream, counters_of
from jattn.learning.pose_grid import PoseGrid
from jattn.learning.reinforcement import LOOKING_AT_HER, ReinforcementParameters

WATCH = 0  # the arm that keeps Nico on her face; toy k is arm 1 + k


@dataclass(frozen=True)
class BanditParameters:
    """The bandit's constants, and the environment it shares with the reinforcement learner."""

    exploration: float = 1.0  # LinUCB's alpha, reward units per sqrt(pseudo-count); not in the source
    ridge: float = 1.0  # LinUCB's ridge (A = ridge I at the start: pseudo-pulls); not in the source
    yaw_bins: int = 10  # the pose grid, as the reinforcement learner's; not in the source
    pitch_bins: int = 10  # not in the source
    pose_margin_deg: float = 5.0  # not in the source
    # Her frames, the rewards and habituation: the reinforcement learner's (``learners.reinforcement``;
    # the registry hands them over), so that both learn from the same world.
    environment: ReinforcementParameters = field(default_factory=ReinforcementParameters)

    def __post_init__(self) -> None:
        if not self.exploration >= 0 or not self.ridge > 0:
            raise ValueError(f"need exploration >= 0 and ridge > 0, got {self.exploration}, {self.ridge}")
        for name in ("yaw_bins", "pitch_bins"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
                raise ValueError(f"{name} must be an integer >= 1, got {value!r}")
        if not self.pose_margin_deg >= 0:
            raise ValueError(f"pose_margin_deg must be >= 0, got {self.pose_margin_deg}")


class LinUcbAgent:
    """Disjoint LinUCB over one-hot pose cells: per (cell, arm) its pulls and their rewards.

    ``toys``: the table's toys (arms 1..K); ``pose_range_directions`` (M, 3): the directions her
    head can face as Nico perceives them, the grid's span (as for ``GazeFollowingAgent``)."""

    def __init__(self, parameters: BanditParameters, toys: int, *, pose_range_directions: np.ndarray):
        if toys < 2:
            raise ValueError("need at least two toys")
        self.parameters, self.toys = parameters, toys
        self.grid = PoseGrid(parameters.yaw_bins, parameters.pitch_bins, parameters.pose_margin_deg,
                             pose_range_directions)
        contexts = self.grid.cells + 2  # the grid, off it, lost
        self.pulls = np.zeros((contexts, 1 + toys), dtype=np.int64)
        self.rewards = np.zeros((contexts, 1 + toys))

    def choose(self, cell: int) -> int:
        """The arm of the highest upper confidence bound in ``cell`` (the lower arm on ties)."""
        ridge, exploration = self.parameters.ridge, self.parameters.exploration
        best, best_score = 0, -math.inf
        for arm in range(1 + self.toys):
            count = ridge + self.pulls[cell, arm]
            score = self.rewards[cell, arm] / count + exploration / math.sqrt(count)
            if score > best_score:
                best, best_score = arm, score
        return best

    def update(self, cell: int, arm: int, reward: float) -> None:
        self.pulls[cell, arm] += 1
        self.rewards[cell, arm] += reward

    def name_toys(self, head_poses: np.ndarray) -> np.ndarray:
        """The toy of highest estimated reward in each head pose's cell; -1 for a lost pose."""
        cells = self.grid.cells_of(head_poses)
        estimates = self.rewards[cells, 1:] / (self.parameters.ridge + self.pulls[cells, 1:])
        return np.where(cells == self.grid.lost, -1, np.argmax(estimates, axis=1))


class BanditInteraction:
    """Nico (the bandit) and one caregiver, frame by frame; ``advance(steps)`` resumes where the
    last call stopped, as ``gaze_session.Interaction`` does for the reinforcement learner.
    Compiled over a stream that plans ahead (``PlannedStream``); the plain loop is the reference
    it reproduces bit for bit (tests/learning/test_bandit.py)."""

    def __init__(self, agent: LinUcbAgent, stream: CaregiverStream, rng: np.random.Generator):
        self.agent = agent
        self.session = GazeSession(agent.parameters.environment, agent.toys, stream, rng)
        self.cell = agent.grid.cell_of(self.session.pose)
        self.arm = agent.choose(self.cell)

    def advance(self, steps: int) -> dict:
        if isinstance(self.session.stream, PlannedStream):
            return self._advance_planned(steps)
        agent, session = self.agent, self.session
        cell, arm = self.cell, self.arm
        reward_total = 0.0
        at_her = at_interesting = shifts = followed = 0
        for _ in range(steps):
            looking_at = session.looking_at
            if looking_at == LOOKING_AT_HER:
                target = LOOKING_AT_HER if arm == WATCH else arm - 1
                if target != LOOKING_AT_HER:
                    shifts += 1
                    followed += target == session.attended
            else:
                target = LOOKING_AT_HER  # back to her face after a toy
            reward = session.step(target)
            if looking_at == LOOKING_AT_HER:
                agent.update(cell, arm, reward)
            if target == LOOKING_AT_HER:
                at_her += 1
                cell = agent.grid.cell_of(session.pose)
                arm = agent.choose(cell)
            else:
                at_interesting += target == session.interesting
            reward_total += reward
        self.cell, self.arm = cell, arm
        return counters_of(steps, reward_total, at_her, at_interesting, shifts, followed)

    def _advance_planned(self, steps: int) -> dict:
        agent, session, stream = self.agent, self.session, self.session.stream
        environment, habituation = agent.parameters.environment, session.habituation
        constants = tuple(float(value) for value in (
            agent.parameters.exploration, agent.parameters.ridge, environment.reward_face,
            environment.reward_interesting_toy, environment.reward_other_toy, habituation._rise,
            habituation._keep))
        levels = np.array(habituation.levels, dtype=float)
        counters = np.zeros(4, dtype=np.int64)  # at her, at the interesting toy, shifts, followed
        reward_total, done = 0.0, 0
        while done < steps:
            poses, attended, interesting = stream.ahead(session.rng)
            count = min(steps - done, len(attended))
            self.cell, self.arm, session.looking_at, reward_total = bandit_kernel.run_frames(
                agent.pulls, agent.rewards, levels, agent.grid.cells_exact(poses[:count]), attended[:count],
                interesting[:count], self.cell, self.arm, session.looking_at, session.attended, constants,
                counters, reward_total)
            stream.skip(count)
            session.pose, session.attended, session.interesting = (
                poses[count - 1], int(attended[count - 1]), int(interesting[count - 1]))
            done += count
        habituation.levels[:] = levels.tolist()
        at_her, at_interesting, shifts, followed = counters.tolist()
        return counters_of(steps, reward_total, at_her, at_interesting, shifts, followed)
