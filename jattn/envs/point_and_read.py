"""``jattn/PointAndRead-v0``: the active setting, a point per step (docs/envs.md).

Its caregivers are ``jattn active``'s (``episodes.visits.Visits``: the survey rendered once, each
caregiver engaged, her tracker calibrated, Nico's points by ``episodes.robot_led.point_for``), from
the same generators: uniform toy choice through this environment gives the samples ``jattn
active`` takes with its uniform policy (all of them with ``active.policies: [uniform]``; with
other policies too, ``jattn active`` points for a caregiver by each policy in turn before it
calibrates the next, so from the second caregiver on its scene is elsewhere).

- **Action**: the toy Nico points at (0..K-1, the toys of its survey).
- **Observation** (what Nico learns from): ``head_pose`` and ``head_tracked`` -- her head pose
  as Nico's tracker reports it ``collect.extraction_delay_s`` after the arm stops (lost:
  ``head_tracked`` 0, ``head_pose`` zeros); ``toy_m`` -- where Nico recorded the toy it pointed
  at (its sighting, robot frame, m). The first observation, before any point, is all zeros.
- **Reward**: none (0.0). Active learning has no reward in the paper: a rule chooses the toy
  from its own samples, and is judged by what it learns per point.
- **Arguments**: ``envs.options.PointAndReadOptions``.
- **Episode**: ``budget`` points (``active.budget``) for one caregiver (truncated). Successive
  episodes are the caregivers in turn; after the last, the caregivers of the next seed.
- **info** (scoring only): ``attended`` (the toy she looked at), ``caregiver``, ``point_s`` (the
  episode's length in s of her time), ``true_head_direction`` at the extraction time.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from jattn.config import Config
from jattn.core.streams import ActiveStreams
from jattn.core.timing import FRAME_S
from jattn.envs import common
from jattn.envs.options import PointAndReadOptions
from jattn.episodes.robot_led import point_for
from jattn.episodes.visits import Visits
from jattn.race.course import people_of


class PointAndReadEnv(gym.Env):
    metadata = {"render_modes": ["rgb_array"], "render_fps": 1}

    def __init__(self, config: str | Path | Config | None = None, render_mode: str | None = None,
                 **options: Any):
        """``options``: those of ``PointAndReadOptions`` (config, overrides, reach_model, people,
        toys, perception, budget [default: ``active.budget``]), as ``GazeFollowingEnv``'s."""
        chosen = PointAndReadOptions(config=config, render_mode=render_mode, **options)
        cfg, self.reach_model = common.load(chosen.config, chosen.overrides, chosen.reach_model, chosen.toys)
        self.config = common.with_people(cfg, chosen.people_mode())
        self.options, self.perception, self.render_mode = chosen, chosen.perception, render_mode
        self.budget = chosen.budget or self.config.active.budget
        self.toys = len(self.config.world.toys)
        self.observation_space = spaces.Dict({**common.head_space(),
                                              "toy_m": spaces.Box(-10.0, 10.0, (3,), np.float64)})
        self.action_space = spaces.Discrete(self.toys)
        self.visits: Visits | None = None
        self._seed, self.caregiver, self._points = 0, -1, 0
        self._last = None

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        if seed is not None or self.visits is None:
            self._start(0 if seed is None else int(seed))
        elif self.caregiver + 1 == len(self.subjects):
            self._start(self._seed + 1)
        self.caregiver += 1
        index = self.caregiver
        self.audience, self.tracker = self.visits.engage(index)
        streams = ActiveStreams(self._seed)
        self.world_rng, self.noise = streams.episodes(index), streams.tracker(index)
        self._points, self._last = 0, None
        return {"head_pose": np.zeros(3), "head_tracked": 0, "toy_m": np.zeros(3)}, {"caregiver": index,
                                                                                     "seed": self._seed}

    def _start(self, seed: int) -> None:
        self.close()
        self._seed, self.caregiver = seed, -1
        self.subjects = people_of(self.config, seed)  # named, or drawn for the seed
        streams = ActiveStreams(seed)
        self.visits = Visits(self.config, self.subjects, streams.calibration(), self.reach_model,
                             streams.camera, calibrate=self.perception == "statistical")

    def step(self, action):
        if self.visits is None:
            raise RuntimeError("call reset() before step()")
        if not self.action_space.contains(action):
            raise ValueError(f"action {action!r} is not in {self.action_space}")
        statistical = (self.tracker, self.noise) if self.perception == "statistical" else None
        visits, settings = self.visits, self.config
        episode = point_for(visits.robot, self.audience, visits.table, self.world_rng, settings.collect,
                            settings.caregiver, statistical=statistical, toy=int(action))
        when_s = episode.complete_s + self.config.collect.extraction_delay_s
        pose = episode.pose_at(when_s)
        self._points += 1
        self._last = episode
        frame = min(int(round(when_s / FRAME_S)), len(episode.truth) - 1)
        observation = {**common.head_observation(pose), "toy_m": np.asarray(episode.toy_position_m, np.float64)}
        info = {"attended": int(episode.attended), "caregiver": self.caregiver, "seed": self._seed,
                "point_s": float(episode.times_s[-1] + FRAME_S),
                "true_head_direction": np.array(episode.truth[frame])}
        return observation, 0.0, False, self._points >= self.budget, info

    def render(self):
        if self.render_mode != "rgb_array" or self.visits is None or self.caregiver < 0:
            return None
        names = list(self.config.world.toys)
        if self._last is None:
            caption = (f"PointAndRead-v0: caregiver {self.caregiver}", "Nico looks at her")
        else:
            pointed, hers = names[self._last.toy], names[self._last.attended]
            caption = (f"PointAndRead-v0: caregiver {self.caregiver}, point {self._points}",
                       f"Nico pointed at toy {pointed}; she looked at toy {hers}")
        # The visits' own scene as it stands: her head where the last episode left it.
        return common.picture(self.config, self.visits.robot, self.visits.person, np.full(3, np.nan),
                              self.audience.face_m, caption)

    def close(self) -> None:
        if self.visits is not None:
            self.visits.close()
            self.visits = None
