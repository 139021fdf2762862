"""``jattn/GazeFollowing-v0``: the caregiver-led setting, a 10 Hz frame per step (docs/envs.md).

The world is the learner race's (``evaluation.learner_race.build_world``: the same seed, the
same people, trackers and test), and a session is the race's reinforcement-learning session
(``learning.reinforcement.GazeSession`` over ``episodes.learner_world.CaregiverFrames``, from
the same generators): the project's reinforcement learner driven through this environment
learns the curve ``compare-learners`` reports, bit for bit.

- **Observation** (what Nico perceives): ``fovea`` -- what Nico looks at, 0 her face, k+1 toy
  k; ``head_pose`` and ``head_tracked`` -- her head pose as Nico's tracker reports it while
  Nico looks at her (lost frames: ``head_tracked`` 0, ``head_pose`` zeros; while Nico looks at
  a toy it does not see her: the same).
- **Action**: where Nico looks next: 0 her face, k+1 toy k (the toys of Nico's survey). The
  saccade takes one frame: what it brings to the fovea is seen, and rewarded, at the next.
- **Reward**, per frame: ``reward_interesting_toy`` for the toy that is interesting now,
  ``reward_other_toy`` for another, ``reward_face`` for her face, each times one minus Nico's
  habituation to it.
- **Episode**: one session of ``session_steps`` frames with one caregiver (truncated; never
  terminated). Successive episodes are the race's successive sessions: its caregivers in turn
  (``setting="mixed"``), or one of them (``"same"``, ``subject=``). ``reset(seed=s)`` starts
  seed s's world at its first session.
- **info** (scoring only, never in the observation): ``attended`` (the toy her head is on, -1
  none), ``interesting``, ``true_head_direction``, ``caregiver``, ``session``, ``seed`` and
  ``events`` (her gaze events begun this session: the race's unit of experience).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from jattn.config import Config
from jattn.core.seeding import generator
from jattn.envs import common
from jattn.episodes.learner_world import CaregiverFrames
from jattn.evaluation import learner_race
from jattn.learning.reinforcement import LOOKING_AT_HER, GazeSession

SETTINGS = ("mixed", "same")


class GazeFollowingEnv(gym.Env):
    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, config: str | Path | Config = "configs/default.yaml", overrides: tuple[str, ...] = (),
                 reach_model: str | Path | None = None, people: str = "population", setting: str = "mixed",
                 subject: int = 0, toys: int | None = None, perception: str = "statistical",
                 render_mode: str | None = None, session_steps: int | None = None, pause_s: float | None = None,
                 p_valid: float | None = None, reward_interesting_toy: float | None = None,
                 reward_other_toy: float | None = None, reward_face: float | None = None,
                 habituation_time_steps: float | None = None, recovery_time_steps: float | None = None):
        """Every parameter left None is the learner race's (``learners`` section and
        ``learning.reinforcement.ReinforcementParameters`` with the section's overrides).
        ``config``: a config file (with ``overrides``, dotted.key=value) or a ``Config``;
        ``reach_model``: Nico's forward model (default ``runs/<run.name>/reach_model.npz``);
        ``people``: 'named', 'population' or 'population:N'; ``toys``: the first N toys."""
        common.check_choice("setting", setting, SETTINGS)
        common.check_choice("perception", perception, common.PERCEPTIONS)
        if render_mode is not None:
            common.check_choice("render_mode", render_mode, tuple(self.metadata["render_modes"]))
        common.check_count("session_steps", session_steps, 1)
        for name, value in (("pause_s", pause_s), ("habituation_time_steps", habituation_time_steps),
                            ("recovery_time_steps", recovery_time_steps)):
            least = 0 if name == "pause_s" else 1
            if value is not None and not (np.isfinite(value) and value >= least):
                raise ValueError(f"{name}={value!r}: expected a finite number >= {least}")
        people_mode, count = common.people_option(people)
        cfg, self.reach_model = common.load(config, overrides, reach_model, toys)
        self.config = common.with_people(cfg, people)
        caregivers = len(self.config.caregiver.subjects) if people_mode == "named" else (
            count or self.config.learners.caregivers)
        common.check_count("subject", subject, 0)
        if setting == "same" and subject >= caregivers:
            raise ValueError(f"subject={subject}: there are {caregivers} caregivers (0 to {caregivers - 1})")
        chosen = {key: value for key, value in (
            ("p_valid", p_valid), ("reward_interesting_toy", reward_interesting_toy),
            ("reward_other_toy", reward_other_toy), ("reward_face", reward_face),
            ("habituation_time_steps", habituation_time_steps),
            ("recovery_time_steps", recovery_time_steps)) if value is not None}
        for name, value in chosen.items():
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value):
                raise ValueError(f"{name}={value!r}: expected a finite number")
        overridden = {**self.config.learners.reinforcement, **chosen}
        try:
            self.parameters = learner_race.make("reinforcement", overridden, self.config, "GazeFollowingEnv")
        except Exception as exc:  # InputError: one sentence naming the parameter
            raise ValueError(str(exc)) from None
        self.setting, self.subject = setting, subject
        self.perception, self.render_mode = perception, render_mode
        self.session_steps = session_steps or self.config.learners.rl_session_steps
        self.pause_s = self.config.learners.rl_pause_s if pause_s is None else float(pause_s)
        self.toys = len(self.config.world.toys)
        self.observation_space = spaces.Dict({"fovea": spaces.Discrete(self.toys + 1), **common.head_space()})
        self.action_space = spaces.Discrete(self.toys + 1)
        self._worlds: dict[int, learner_race.World] = {}
        self.world: learner_race.World | None = None
        self._live: common.LiveScene | None = None
        self._seed, self._session_index, self._steps = 0, -1, 0
        self.session: GazeSession | None = None

    # --- the world ------------------------------------------------------------------------------

    @property
    def group(self) -> list[int]:
        """The caregivers of this env's learner: all of them (mixed), or one (same)."""
        return list(range(len(self.world.people.subjects))) if self.setting == "mixed" else [self.subject]

    def _world_of(self, seed: int) -> learner_race.World:
        if seed not in self._worlds:
            self._worlds = {seed: learner_race.build_world(self.config, seed, self.reach_model)}
        return self._worlds[seed]

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        if seed is not None or self.world is None:
            self._seed = 0 if seed is None else int(seed)
            self.world = self._world_of(self._seed)
            self._session_index = -1
            self.close()  # a live scene starts anew with the seed: its camera noise and tracker too
        self._session_index += 1
        session, group = self._session_index, self.group
        caregiver = group[session % len(group)]
        name = f"compare-learners/rl-{self.setting}-{group[0]}/session-{session}"
        observe, block = None, CaregiverFrames.BLOCK_EVENTS
        if self.perception == "rendered":  # her frames rendered and tracked an event at a time
            live = self._scene()
            live.seat(caregiver, self.world.people.heads_m[caregiver])
            observe, block = live.track, 1
        self.stream = CaregiverFrames(self.config, self.world.people, caregiver, self.parameters.p_valid,
                                      self.pause_s, generator(self._seed, f"{name}/tracker"), observe, block)
        self.session = GazeSession(self.parameters, self.toys, self.stream, generator(self._seed, name))
        self.caregiver, self._steps = caregiver, 0
        return self._observation(), self._info()

    def step(self, action):
        if self.session is None:
            raise RuntimeError("call reset() before step()")
        if not self.action_space.contains(action):
            raise ValueError(f"action {action!r} is not in {self.action_space}")
        reward = self.session.step(LOOKING_AT_HER if int(action) == 0 else int(action) - 1)
        self._steps += 1
        return self._observation(), float(reward), False, self._steps >= self.session_steps, self._info()

    def _observation(self) -> dict:
        looking_at = self.session.looking_at
        seen = self.session.pose if looking_at == LOOKING_AT_HER else None
        return {"fovea": looking_at + 1, **common.head_observation(seen)}

    def _info(self) -> dict:
        return {"attended": self.session.attended, "interesting": self.session.interesting,
                "true_head_direction": np.array(self.stream.true_direction), "caregiver": self.caregiver,
                "session": self._session_index, "seed": self._seed, "events": self.stream.events}

    # --- pictures -------------------------------------------------------------------------------

    def _scene(self) -> common.LiveScene:
        if self._live is None:
            self._live = common.LiveScene(self.config, self.reach_model, (self._seed, "gaze-following-env"))
        return self._live

    def render(self):
        if self.render_mode != "rgb_array" or self.session is None:
            return None
        live = self._scene()
        people = self.world.people
        live.seat(self.caregiver, people.heads_m[self.caregiver])
        looking_at = self.session.looking_at
        target = live.audience.face_m if looking_at == LOOKING_AT_HER else people.toys_perceived_m[looking_at]
        names = list(self.config.world.toys)
        seen = "her face" if looking_at == LOOKING_AT_HER else f"toy {names[looking_at]}"
        hers = "Nico" if self.session.attended < 0 else f"toy {names[self.session.attended]}"
        return live.picture(self.stream.true_direction, target,
                            (f"GazeFollowing-v0: caregiver {self.caregiver}, session {self._session_index}, "
                             f"frame {self._steps}", f"Nico looks at {seen}; she looks at {hers}"))

    def close(self) -> None:
        if self._live is not None:
            self._live.close()
            self._live = None
