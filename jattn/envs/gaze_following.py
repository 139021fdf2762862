"""``jattn/GazeFollowing-v0``: the caregiver-led setting, a 10 Hz frame per step (docs/envs.md).

Its course is the learner race's (``race.course.build``: the same seed, the same people,
trackers and test), and a session is the race's reinforcement-learning session
(``learning.gaze_session.GazeSession`` over ``episodes.caregiver_frames.CaregiverFrames``, from
the same streams, ``core.streams.RaceStreams``): the project's reinforcement learner driven
through this environment learns the curve ``compare-learners`` reports, bit for bit.

- **Observation** (what Nico perceives): ``fovea`` -- what Nico looks at, 0 her face, k+1 toy
  k; ``head_pose`` and ``head_tracked`` -- her head pose as Nico's tracker reports it while
  Nico looks at her (lost frames: ``head_tracked`` 0, ``head_pose`` zeros; while Nico looks at
  a toy it does not see her: the same).
- **Action**: where Nico looks next: 0 her face, k+1 toy k (the toys of Nico's survey). The
  saccade takes one frame: what it brings to the fovea is seen, and rewarded, at the next.
- **Reward**, per frame: ``reward_interesting_toy`` for the toy that is interesting now,
  ``reward_other_toy`` for another, ``reward_face`` for her face, each times one minus Nico's
  habituation to it.
- **Arguments**: ``envs.options.GazeFollowingOptions`` (each checked there, before anything
  renders).
- **Episode**: one session of ``session_steps`` frames with one caregiver (truncated; never
  terminated). Successive episodes are the race's successive sessions: its caregivers in turn
  (``setting="mixed"``), or one of them (``"same"``, ``subject=``). ``reset(seed=s)`` starts
  seed s's course at its first session.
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
from jattn.core.streams import RaceStreams
from jattn.envs import common
from jattn.envs.options import GazeFollowingOptions
from jattn.episodes.caregiver_frames import CaregiverFrames
from jattn.learning.gaze_session import GazeSession
from jattn.learning.reinforcement import LOOKING_AT_HER
from jattn.race import course as courses
from jattn.race import registry
from jattn.race.course import Course


class GazeFollowingEnv(gym.Env):
    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, config: str | Path | Config | None = None, render_mode: str | None = None,
                 **options: Any):
        """``options``: those of ``GazeFollowingOptions`` (config, overrides, reach_model,
        people, setting, subject, toys, perception, session_steps, pause_s, and the reward and
        habituation constants); every one left None is the learner race's."""
        self.options = chosen = GazeFollowingOptions(config=config, render_mode=render_mode, **options)
        people_mode, count = chosen.people_mode()
        cfg, self.reach_model = common.load(chosen.config, chosen.overrides, chosen.reach_model, chosen.toys)
        self.config = common.with_people(cfg, (people_mode, count))
        caregivers = len(self.config.caregiver.subjects) if people_mode == "named" else (
            count or self.config.learners.caregivers)
        if chosen.setting == "same" and chosen.subject >= caregivers:
            raise ValueError(f"subject={chosen.subject}: there are {caregivers} caregivers "
                             f"(0 to {caregivers - 1})")
        overridden = {**self.config.learners.reinforcement, **chosen.parameters()}
        try:
            self.parameters = registry.parameters(registry.entry("reinforcement"), overridden, self.config,
                                                  "GazeFollowingEnv")
        except Exception as exc:  # InputError: one sentence naming the parameter
            raise ValueError(str(exc)) from None
        self.setting, self.subject = chosen.setting, chosen.subject
        self.perception, self.render_mode = chosen.perception, render_mode
        learners = self.config.learners
        self.session_steps = chosen.session_steps or learners.reinforcement_session_steps
        self.pause_s = learners.reinforcement_pause_s if chosen.pause_s is None else float(chosen.pause_s)
        self.toys = len(self.config.world.toys)
        self.observation_space = spaces.Dict({"fovea": spaces.Discrete(self.toys + 1), **common.head_space()})
        self.action_space = spaces.Discrete(self.toys + 1)
        self._courses: dict[int, Course] = {}
        self.course: Course | None = None
        self._live: common.LiveScene | None = None
        self._seed, self._session_index, self._steps = 0, -1, 0
        self.session: GazeSession | None = None

    # --- the course -----------------------------------------------------------------------------

    @property
    def group(self) -> list[int]:
        """The caregivers of this env's learner: all of them (mixed), or one (same)."""
        return list(range(len(self.course.people.subjects))) if self.setting == "mixed" else [self.subject]

    def _course_of(self, seed: int) -> Course:
        if seed not in self._courses:
            self._courses = {seed: courses.build(self.config, seed, self.reach_model)}
        return self._courses[seed]

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        if seed is not None or self.course is None:
            self._seed = 0 if seed is None else int(seed)
            self.course = self._course_of(self._seed)
            self._session_index = -1
            self.close()  # a live scene starts anew with the seed: its camera noise and tracker too
        self._session_index += 1
        session, group = self._session_index, self.group
        caregiver = group[session % len(group)]
        her_stream, tracker = RaceStreams(self._seed).reinforcement_session(self.setting, group[0], session)
        observe, block = None, CaregiverFrames.BLOCK_EVENTS
        if self.perception == "rendered":  # her frames rendered and tracked an event at a time
            live = self._scene()
            live.seat(caregiver, self.course.people.heads_m[caregiver])
            observe, block = live.track, 1
        self.stream = CaregiverFrames(self.config, self.course.people, caregiver, self.parameters.p_valid,
                                      self.pause_s, tracker, observe, block)
        self.session = GazeSession(self.parameters, self.toys, self.stream, her_stream)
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
        people = self.course.people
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
