"""Every random stream whose name is made from more than a stage's name, in one place.

A stream is a generator named by (seed, what it draws) (``core/seeding``). The names are the
draws: renaming one changes every number drawn from it, so they are spelled here once, and the
stages, the race, the films and the Gymnasium environments ask for them by what they draw (a
stage's single stream, ``generator(seed, "train-rbfn")``, is named where it is drawn).

- ``RaceStreams``: ``compare-learners``' and ``tune-learners``' (and ``GazeFollowing-v0``'s,
  which replays the race's sessions). Some keep the words of their first race (``rl-`` for the
  reinforcement learner's): they stay as they are, for the same draws.
- ``ActiveStreams``: ``jattn active``'s (and ``PointAndRead-v0``'s).
- ``CollectStreams``: ``collect-headpose``'s, per caregiver (and the films' walk through it).
- ``camera_exposure``, ``reach_curve_seed``, ``evaluate_repeat``, ``bayes_references``,
  ``input_networks``, ``closed_loop_trials``, ``closed_loop_film``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from jattn.core.seeding import generator


@dataclass(frozen=True)
class _Streams:
    """The streams of one seed under one prefix: ``<prefix>/<what it draws>``."""

    seed: int
    PREFIX: ClassVar[str] = ""

    def _named(self, name: str) -> np.random.Generator:
        return generator(self.seed, f"{self.PREFIX}/{name}")

    @property
    def camera(self) -> tuple[int, str]:
        """The seed of Nico's camera noise in its scene (``Scene(camera_seed=...)``)."""
        return self.seed, self.PREFIX


@dataclass(frozen=True)
class RaceStreams(_Streams):
    """The streams of one seed of the learners' race."""

    PREFIX: ClassVar[str] = "compare-learners"

    def people(self) -> np.random.Generator:
        """Her population draws: the seed's caregivers."""
        return self._named("people")

    def tracker(self) -> np.random.Generator:
        """The tracker's noise while the people are calibrated and Nico points for them."""
        return self._named("tracker")

    def points(self) -> np.random.Generator:
        """The active learner's points: toys, arm starts, her responses."""
        return self._named("points")

    def test(self) -> np.random.Generator:
        """The held-out test: her toys and her rest poses."""
        return self._named("test")

    def test_tracker(self) -> np.random.Generator:
        """The tracker's noise on the test."""
        return self._named("test-tracker")

    def active(self, setting: str, index: int) -> np.random.Generator:
        """The active learner's cross-validation folds, of the ``index``-th group of a setting."""
        return self._named(f"active-{setting}-{index}")

    def passive_learner(self, layout: str, setting: str, first: int) -> np.random.Generator:
        """The passive learner's own draws (gate, visual attention, replay), of the group whose
        first caregiver is ``first``."""
        return self._named(f"passive-{layout}-{setting}-{first}/learner")

    def passive_block(self, layout: str, setting: str, first: int, block: int) -> np.random.Generator:
        """Her gaze events of one block of the passive learner's stream."""
        return self._named(f"passive-{layout}-{setting}-{first}/block-{block}")

    def reinforcement_agent(self, setting: str, first: int) -> np.random.Generator:
        """The reinforcement learner's action selection, of the group whose first caregiver is ``first``."""
        return self._named(f"rl-{setting}-{first}/agent")

    def reinforcement_session(self, setting: str, first: int, session: int
                              ) -> tuple[np.random.Generator, np.random.Generator]:
        """A session of the reinforcement learner's: (her gaze events, the tracker's noise)."""
        name = f"rl-{setting}-{first}/session-{session}"
        return self._named(name), self._named(f"{name}/tracker")

    def her_choices(self) -> tuple[np.random.Generator, np.random.Generator]:
        """The 2x2 control's labels where she chose the toy: (her toys and responses, the
        tracker's noise)."""
        return self._named("control-labels"), self._named("control-labels/tracker")

    def control_rbfn(self) -> np.random.Generator:
        """The 2x2 control's RBFN on gaze-following labels: its cross-validation."""
        return self._named("control-rbfn-gazefollowing")

    def control_network(self, source: str) -> np.random.Generator:
        """The 2x2 control's passive network trained offline on ``source``'s samples."""
        return self._named(f"control-network-{source}")


@dataclass(frozen=True)
class ActiveStreams(_Streams):
    """The streams of one seed of ``jattn active``: Nico choosing its toys."""

    PREFIX: ClassVar[str] = "active"

    def calibration(self) -> np.random.Generator:
        """The tracker's noise while the people are calibrated and watched sitting still."""
        return self._named("calibration")

    def episodes(self, index: int) -> np.random.Generator:
        """Caregiver ``index``'s episodes: arm starts, toys' sightings, her responses (named
        ``world/`` since the first ``jattn active``)."""
        return self._named(f"world/{index}")

    def tracker(self, index: int) -> np.random.Generator:
        """The tracker's noise on caregiver ``index``'s episodes."""
        return self._named(f"tracker/{index}")

    def choice(self, policy: str, index: int) -> np.random.Generator:
        """A toy-choice policy's own draws with caregiver ``index``."""
        return self._named(f"choice/{policy}/{index}")

    def test(self) -> np.random.Generator:
        """The held-out caregiver-led trials: her toys and her rest poses."""
        return self._named("test")

    def test_tracker(self) -> np.random.Generator:
        """The tracker's noise on the test."""
        return self._named("test-tracker")

    def scoring(self, policy: str) -> np.random.Generator:
        """The cross-validation folds of the network scoring ``policy``'s samples."""
        return self._named(f"scoring/{policy}")


@dataclass(frozen=True)
class CollectStreams(_Streams):
    """The streams of ``collect-headpose``'s session, each caregiver's her own (so that caregivers
    can be visited in any process and order)."""

    PREFIX: ClassVar[str] = "collect-headpose"

    def subjects(self) -> np.random.Generator:
        """The generated subjects (``collect.extra_subjects``)."""
        return generator(self.seed, self.PREFIX)

    @property
    def survey_camera(self) -> tuple[int, str]:
        """The seed of Nico's camera noise in the scene of its survey of the table."""
        return self.seed, f"{self.PREFIX}/survey"

    def subject_camera(self, index: int) -> tuple[int, str]:
        """The seed of Nico's camera noise in caregiver ``index``'s scene."""
        return self.seed, f"{self.PREFIX}/subject/{index}"

    def subject(self, index: int) -> np.random.Generator:
        """Caregiver ``index``'s episodes: toys, arm starts, her responses."""
        return self._named(f"subject/{index}")

    def tracker(self, index: int) -> np.random.Generator:
        """The statistical tracker's noise on caregiver ``index``."""
        return self._named(f"tracker/{index}")

    def still(self, index: int) -> np.random.Generator:
        """Her sway while she sits still for Nico to learn how still she is."""
        return self._named(f"still/{index}")

    def toy_choice(self, index: int) -> np.random.Generator:
        """``collect.toy_choice``'s own draws with caregiver ``index``."""
        return self._named(f"toy-choice/{index}")

    def gaze_tracker(self, index: int) -> np.random.Generator:
        """The statistical mode's gaze-reading calibration and noise on caregiver ``index`` (eyes.read)."""
        return self._named(f"gaze-tracker/{index}")

    def moved_gaze_tracker(self, index: int) -> np.random.Generator:
        """The same at her moved seat."""
        return self._named(f"moved-seat/gaze-tracker/{index}")

    def moved_seat(self, index: int) -> np.random.Generator:
        """Where caregiver ``index`` sits for the moved-seat set (``eyes.moved_seat_samples``)."""
        return self._named(f"moved-seat/{index}")

    def moved_tracker(self, index: int) -> np.random.Generator:
        """The statistical tracker's calibration and noise on caregiver ``index`` at her moved seat."""
        return self._named(f"moved-seat/tracker/{index}")


def camera_exposure(camera_seed: tuple[int, str], frame: int) -> np.random.Generator:
    """The sensor noise of one 10 Hz frame of a scene whose camera was seeded with ``camera_seed``."""
    seed, purpose = camera_seed
    return generator(seed, f"{purpose}/camera/{frame}")


def _in_its_scene(seed: int, name: str) -> tuple[np.random.Generator, tuple[int, str]]:
    """A stream and the camera seed of the scene of its own it is drawn in, both of one name."""
    return generator(seed, name), (seed, name)


def reach_curve_seed(seed: int, index: int) -> tuple[np.random.Generator, tuple[int, str]]:
    """``reach-curve``'s babbling seed ``index``: (its models' draws, its scene's camera seed)."""
    return _in_its_scene(seed, f"reach-curve/seed-{index}")


def evaluate_repeat(seed: int, repeat: int) -> np.random.Generator:
    """``evaluate``'s ``repeat``-th resplit of the samples."""
    return generator(seed, f"evaluate/repeat-{repeat}")


def bayes_references(seed: int, kind: str) -> np.random.Generator:
    """``evaluate``'s Bayes references for network input ``kind`` (the head's, the stream it always had)."""
    return generator(seed, "evaluate/bayes" if kind == "head" else f"evaluate/bayes/{kind}")


def input_networks(seed: int, kind: str) -> np.random.Generator:
    """``evaluate``'s per-caregiver networks for the closed loop with network input ``kind``
    (``eyes.read``; the head's are train-rbfn's)."""
    return generator(seed, f"evaluate/input-networks/{kind}")


def closed_loop_trials(seed: int, index: int) -> tuple[np.random.Generator, tuple[int, str]]:
    """``evaluate``'s closed-loop trials with caregiver ``index``: (her draws, its scene's camera seed)."""
    return _in_its_scene(seed, f"evaluate/closed-loop/{index}")


def closed_loop_film(seed: int, subject: str) -> tuple[np.random.Generator, tuple[int, str]]:
    """``jattn video``'s closed-loop trial with ``subject``: (her draws, its scene's camera seed)."""
    return _in_its_scene(seed, f"video/closed-loop/{subject}")

