"""The learners' race (``compare-learners``, ``tune-learners``): one seed's world and each learner's
learning curve on it, in both settings, scored on the same held-out trials.

- ``build_world``: the statistical world of ``episodes/learner_world`` for a seed -- its people
  (drawn from the population, or the named subjects), Nico's points for the active learner (in
  the order it made them), the test.
- ``active_curve``, ``passive_curve``, ``reinforcement_curve``: a learner's accuracy at each of
  its checkpoints, in one setting: ``mixed`` (one learner of all caregivers, the subjects in
  turn) or ``same`` (one learner per caregiver on her experience alone, the paper's Fig. 8
  setting; the accuracy over all of them).
- ``control_curves``: the 2x2 control -- (Nico's pointing, passive gaze-following labels) x (the
  paper's RBFN, the passive learner's network) -- at the active learner's checkpoints.
- ``parameters`` / ``make``: the learners' constants from the config's overrides.

**What a learner receives** is what Nico perceives, never the simulator's state: her head pose
as Nico's tracker reports it (``rest_poses``, ``CaregiverFrames``), her face where Nico found it
(``People.face_direction``), toys where Nico's stereo put them (the survey; toys placed anew
with the survey's error, ``People.seen_toys_m``), the reinforcement learner's state grid from
the directions between those. Her true seat, her toy and the toys' true places decide what she
does and score the answers.

**Streams.** Every random draw comes from a generator named by (seed, what it draws): the
people, the active learner's points, the test, each learner's own, and -- for the event
streams -- one per block of events (passive) or per session (reinforcement), so that no curve
depends on its checkpoints, on another learner or on another setting, and the test does not
depend on any learner's budget.

**The test** (the same trials for every learner and checkpoint): per subject,
``learners.test_trials_per_subject`` times she looks at a toy of her choosing (uniform); the
learner, given her perceived resting head pose, names a toy; correct when it is hers.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from jattn.artifacts import Artifact
from jattn.config import Config
from jattn.core.errors import InputError
from jattn.core.seeding import generator
from jattn.core.timing import FRAME_S
from jattn.episodes.learner_world import CaregiverFrames, People, calibrate_people, rest_poses
from jattn.learning.active import ActiveLearner, ActiveParameters
from jattn.learning.passive import PassiveLearner, PassiveParameters
from jattn.learning.reinforcement import GazeFollowingAgent, Interaction, ReinforcementParameters
from jattn.world.subjects import generate_subjects

# The table's margin around the toys where the moving condition places them anew (m).
MOVING_MARGIN_M = 0.1
# Passive gaze events are drawn in blocks of this many, each block whole and from its own
# generator (a checkpoint inside a block takes part of it: the draws stay the same).
EVENT_BLOCK = 10_000


@dataclass(frozen=True)
class Parameters:
    """The three learners' constants (each module says which come from its source)."""

    active: ActiveParameters
    passive: PassiveParameters
    reinforcement: ReinforcementParameters


def parameters(config: Config) -> Parameters:
    """The learners' parameters: their modules' defaults, overridden by ``learners.active``,
    ``learners.passive`` and ``learners.reinforcement``."""
    return Parameters(**{key: make(key, getattr(config.learners, key), config, f"learners.{key}")
                         for key in ("active", "passive", "reinforcement")})


def make(key: str, values: dict, config: Config, where: str):
    """One learner's parameters from ``values`` over its module's defaults; an ``InputError``
    naming ``where`` for an unknown name or a value out of range."""
    cls = {"active": ActiveParameters, "passive": PassiveParameters,
           "reinforcement": ReinforcementParameters}[key]
    extra = {"algorithm": config.learners.reinforcement_algorithm} if key == "reinforcement" else {}
    counts = {f.name for f in dataclasses.fields(cls) if f.type == "int"}  # YAML numbers come as floats
    values = {name: int(value) if name in counts and float(value).is_integer() else value
              for name, value in values.items()}
    try:
        return cls(**values, **extra)
    except (TypeError, ValueError) as exc:
        raise InputError(f"{where}: {exc}") from None


def checkpoints(config: Config, learner: str, setting: str) -> tuple[int, ...]:
    """A learner's checkpoints in a setting (experience: all caregivers' in mixed, hers in same)."""
    settings, key = config.learners, {"rl": "reinforcement"}.get(learner, learner)
    return getattr(settings, f"{key}_checkpoints" if setting == "mixed" else f"{key}_same_checkpoints")


@dataclass(frozen=True)
class World:
    """One seed's world: the people, the active learner's samples (in the order Nico took them)
    and the test every learner and checkpoint is scored on."""

    seed: int
    people: People
    point_subjects: np.ndarray  # (N,) whom Nico pointed for
    point_head_poses: np.ndarray  # (N, 3) perceived, NaN where lost
    point_targets_m: np.ndarray  # (N, 3) the pointed toy's recorded position
    point_s: float  # the mean length of one point, from the arm's start to her next point (s)
    test_subjects: np.ndarray  # (T,)
    test_toys: np.ndarray  # (T,) the toy she looked at (scoring only)
    test_poses: np.ndarray  # (T, 3) her perceived resting head pose

    def points_of(self, subjects: list[int], count: int) -> tuple[np.ndarray, np.ndarray]:
        """The first ``count`` of Nico's samples for these caregivers, in the order it took them."""
        rows = np.flatnonzero(np.isin(self.point_subjects, subjects))[:count]
        return self.point_head_poses[rows], self.point_targets_m[rows]


def people_of(config: Config, seed: int) -> list:
    """The caregivers of a seed: drawn from the population, or the named subjects."""
    if config.learners.people == "named":
        subjects = list(config.caregiver.subjects.values())
        if not subjects:
            raise InputError("caregiver.subjects is empty: learners.people: named needs the people to learn "
                             "from (or set learners.people: population)")
        return subjects
    drawn = generate_subjects(config.caregiver, config.learners.caregivers,
                              generator(seed, "compare-learners/people"))
    return list(drawn.values())


def build_world(config: Config, seed: int, reach_model: Artifact | dict) -> World:
    """Render the survey and the calibrations, point for the active learner, draw the test."""
    settings = config.learners
    subjects = people_of(config, seed)
    arrays = reach_model.arrays if isinstance(reach_model, Artifact) else reach_model
    points = max(settings.active_checkpoints[-1], settings.active_same_checkpoints[-1] * len(subjects))
    people, samples, point_s = calibrate_people(
        config, subjects, generator(seed, "compare-learners/tracker"), arrays, points,
        generator(seed, "compare-learners/points"), (seed, "compare-learners"))
    test_rng = generator(seed, "compare-learners/test")
    test_noise = generator(seed, "compare-learners/test-tracker")
    whom, toys, poses = [], [], []
    for subject in range(len(subjects)):
        chosen = test_rng.integers(len(people.toys_true_m), size=settings.test_trials_per_subject)
        perceived, _ = rest_poses(people, subject, people.toys_true_m[chosen], test_rng, test_noise)
        whom.append(np.full(len(chosen), subject))
        toys.append(chosen)
        poses.append(perceived)
    whom_points, poses_points, toys_points = (np.array(column) for column in zip(*samples, strict=True))
    return World(seed, people, whom_points, poses_points, toys_points, point_s,
                 np.concatenate(whom), np.concatenate(toys), np.concatenate(poses))


def _groups(world: World, setting: str) -> list[list[int]]:
    """The caregivers each learner of a setting learns from: all of them, or one each."""
    subjects = list(range(len(world.people.subjects)))
    return [subjects] if setting == "mixed" else [[subject] for subject in subjects]


def _score(world: World, named_by_group: list[np.ndarray], groups: list[list[int]]) -> float:
    """The share of test trials named right, each group's learner answering its caregivers'."""
    correct = 0
    for named, group in zip(named_by_group, groups, strict=True):
        rows = np.isin(world.test_subjects, group)
        correct += int(np.sum(named == world.test_toys[rows]))
    return correct / len(world.test_toys)


def _test_poses(world: World, group: list[int]) -> np.ndarray:
    return world.test_poses[np.isin(world.test_subjects, group)]


# --- the active learner (the paper) ---------------------------------------------------------------

def _fit_active(settings, toys_m: np.ndarray, rng: np.random.Generator, poses: np.ndarray,
                targets_m: np.ndarray, test_poses: np.ndarray) -> np.ndarray:
    """The RBFN's answers after training on these samples; none (-1) with fewer than two usable."""
    if np.sum(np.all(np.isfinite(poses), axis=1)) < 2:
        return np.full(len(test_poses), -1)
    return ActiveLearner(settings, toys_m, rng).fit(poses, targets_m).name_toys(test_poses)


def active_curve(config: Config, world: World, parameters: ActiveParameters, setting: str) -> list[float]:
    """Accuracy of the RBFN trained on Nico's first n points (per caregiver in ``same``), per
    checkpoint n."""
    groups, settings = _groups(world, setting), parameters.settings(config.rbfn)
    rngs = [generator(world.seed, f"compare-learners/active-{setting}-{index}") for index in range(len(groups))]
    curve = []
    for count in checkpoints(config, "active", setting):
        named = [_fit_active(settings, world.people.toys_perceived_m, rng, *world.points_of(group, count),
                             _test_poses(world, group)) for group, rng in zip(groups, rngs, strict=True)]
        curve.append(_score(world, named, groups))
    return curve


# --- the passive learner (after Nagai et al. 2003) ------------------------------------------------

def passive_events(world: World, group: list[int], layout: str, setting: str, block: int
                   ) -> tuple[np.ndarray, np.ndarray | None, np.ndarray | None]:
    """Her gaze events of one block (``EVENT_BLOCK`` from ``block * EVENT_BLOCK``), the caregivers
    of ``group`` in turn: what Nico perceives -- (her resting head pose (n, 3), the toys where
    Nico's stereo puts them (n, K, 3) or None when they stay where surveyed) -- and, for the
    2x2 control's labels, the same toys' perceived positions (None likewise)."""
    people = world.people
    rng = generator(world.seed, f"compare-learners/passive-{layout}-{setting}-{group[0]}/block-{block}")
    toys, count = len(people.toys_true_m), EVENT_BLOCK
    if layout == "moving":
        low = people.toys_true_m.min(axis=0) - MOVING_MARGIN_M
        high = people.toys_true_m.max(axis=0) + MOVING_MARGIN_M
        toys_m = np.stack([rng.uniform(low[0], high[0], (count, toys)),
                           np.broadcast_to(people.toys_true_m[:, 1], (count, toys)),
                           rng.uniform(low[2], high[2], (count, toys))], axis=-1)
    else:
        toys_m = np.broadcast_to(people.toys_true_m, (count, toys, 3))
    hers = rng.integers(toys, size=count)
    who = np.asarray(group)[(block * EVENT_BLOCK + np.arange(count)) % len(group)]
    poses = np.empty((count, 3))
    for subject in group:
        rows = np.flatnonzero(who == subject)
        poses[rows], _ = rest_poses(people, subject, toys_m[rows, hers[rows]], rng, rng)
    if layout != "moving":
        return poses, None, None
    seen_m = people.seen_toys_m(toys_m, rng)
    return poses, people.toy_directions(seen_m), seen_m


def _passive_learners(world: World, parameters: PassiveParameters, layout: str, setting: str
                      ) -> list[PassiveLearner]:
    people, name = world.people, f"compare-learners/passive-{layout}-{setting}"
    return [PassiveLearner(parameters, people.toy_directions(), people.face_direction(group),
                           generator(world.seed, f"{name}-{group[0]}/learner"))
            for group in _groups(world, setting)]


def _feed(learner: PassiveLearner, world: World, group: list[int], layout: str, setting: str,
          done: int, until: int, labels: list | None = None) -> None:
    """Her events ``done`` to ``until`` into ``learner``, block by block (the draws of a block do
    not depend on where a checkpoint cuts it). ``labels``: collects (pose, fixated toy's
    perceived position) of its successes, for the 2x2 control."""
    while done < until:
        block, offset = divmod(done, EVENT_BLOCK)
        stop = min(until - block * EVENT_BLOCK, EVENT_BLOCK)
        poses, seen, seen_m = passive_events(world, group, layout, setting, block)
        poses, seen = poses[offset:stop], None if seen is None else seen[offset:stop]
        fixated = learner.gaze_events(poses, seen)
        if labels is not None:
            hit = np.flatnonzero(fixated >= 0)
            where_m = (world.people.toys_perceived_m[fixated[hit]] if seen_m is None
                       else seen_m[offset:stop][hit, fixated[hit]])
            labels.append((poses[hit], where_m))
        done = block * EVENT_BLOCK + stop


def passive_curve(config: Config, world: World, parameters: PassiveParameters, layout: str,
                  setting: str) -> list[float]:
    """Accuracy after each checkpoint's number of gaze events (per caregiver in ``same``); the
    toys where they are (``fixed``) or placed anew on the table every event (``moving``)."""
    groups = _groups(world, setting)
    learners = _passive_learners(world, parameters, layout, setting)
    curve, done = [], 0
    for checkpoint in checkpoints(config, "passive", setting):
        for learner, group in zip(learners, groups, strict=True):
            _feed(learner, world, group, layout, setting, done, checkpoint)
        done = max(done, checkpoint)
        curve.append(_score(world, [learner.name_toys(_test_poses(world, group))
                                    for learner, group in zip(learners, groups, strict=True)], groups))
    return curve


# --- the reinforcement learner (after Triesch et al. 2006) ----------------------------------------

def range_directions(people: People, group: list[int]) -> np.ndarray:
    """The directions her head can face as Nico perceives them: from where it found her face to
    each toy of its survey and to its own eyes -- the span of the reinforcement learner's grid."""
    ends = np.concatenate([people.toys_perceived_m, people.eyes_centre_m[None]])
    offsets = (ends[None] - people.found_faces_m()[group][:, None]).reshape(-1, 3)
    return offsets / np.linalg.norm(offsets, axis=1, keepdims=True)


def reinforcement_curve(config: Config, world: World, parameters: ReinforcementParameters, setting: str
                        ) -> tuple[list[float], list[float]]:
    """Accuracy after each checkpoint's number of 10 Hz steps (per caregiver in ``same``), one
    caregiver per session of ``rl_session_steps`` (in turn in ``mixed``); and the gaze events
    begun by each checkpoint, per learner (in ``same``: per caregiver, on average)."""
    settings, people, groups = config.learners, world.people, _groups(world, setting)
    agents, sessions = [], []
    for group in groups:
        rng = generator(world.seed, f"compare-learners/rl-{setting}-{group[0]}/agent")
        agents.append(GazeFollowingAgent(parameters, people.toy_directions(), rng,
                                         pose_range_directions=range_directions(people, group)))
        sessions.append([])  # (its caregiver's stream, its interaction), one per session so far
    accuracy, events, done = [], [], 0
    for checkpoint in checkpoints(config, "rl", setting):
        for agent, group, held in zip(agents, groups, sessions, strict=True):
            steps = done
            while steps < checkpoint:
                session, into = divmod(steps, settings.rl_session_steps)
                if into == 0:
                    subject = group[session % len(group)]
                    name = f"compare-learners/rl-{setting}-{group[0]}/session-{session}"
                    stream = CaregiverFrames(config, people, subject, parameters.p_valid, settings.rl_pause_s,
                                             generator(world.seed, f"{name}/tracker"))
                    held.append((stream, Interaction(agent, stream, generator(world.seed, name))))
                advance = min(checkpoint - steps, settings.rl_session_steps - into)
                held[-1][1].advance(advance)
                steps += advance
        done = max(done, checkpoint)
        accuracy.append(_score(world, [agent.name_toys(_test_poses(world, group))
                                       for agent, group in zip(agents, groups, strict=True)], groups))
        events.append(sum(stream.events for held in sessions for stream, _ in held) / len(groups))
    return accuracy, events


# --- the 2x2 control: where does the gain come from? ---------------------------------------------

def gaze_following_labels(config: Config, world: World, parameters: PassiveParameters, count: int
                          ) -> tuple[np.ndarray, np.ndarray]:
    """The first ``count`` (perceived head pose, perceived position of the toy at Nico's fovea)
    pairs the passive learner learns from in the mixed setting, toys placed anew (its own
    events: the same stream as ``passive_curve``'s)."""
    group = list(range(len(world.people.subjects)))
    learner = _passive_learners(world, parameters, "moving", "mixed")[0]
    labels: list = []
    done = 0
    while sum(len(poses) for poses, _ in labels) < count:
        _feed(learner, world, group, "moving", "mixed", done, done + EVENT_BLOCK // 10, labels)
        done += EVENT_BLOCK // 10
    poses = np.concatenate([poses for poses, _ in labels])[:count]
    return poses, np.concatenate([where for _, where in labels])[:count]


def control_curves(config: Config, world: World, chosen: Parameters,
                   rbfn_pointing: list[float] | None = None) -> dict[str, list[float]]:
    """Mixed setting, at the active learner's checkpoints: each of the two learners (the
    paper's RBFN with its cross-validation; the passive learner's network trained offline to
    convergence) on each of the two data (Nico's points; the passive learner's gaze-following
    labels), on the first n samples. The RBFN on Nico's points is the active learner's mixed
    curve (``rbfn_pointing``, when already measured, is it)."""
    steps = checkpoints(config, "active", "mixed")
    people, group = world.people, list(range(len(world.people.subjects)))
    data = {"pointing": world.points_of(group, steps[-1]),
            "gazefollowing": gaze_following_labels(config, world, chosen.passive, steps[-1])}
    rbfn = chosen.active.settings(config.rbfn)
    curves = {"rbfn_pointing": rbfn_pointing or active_curve(config, world, chosen.active, "mixed")}
    poses, targets_m = data["gazefollowing"]
    rng = generator(world.seed, "compare-learners/control-rbfn-gazefollowing")
    curves["rbfn_gazefollowing"] = [
        _score(world, [_fit_active(rbfn, people.toys_perceived_m, rng, poses[:n], targets_m[:n],
                                   world.test_poses)], [group]) for n in steps]
    for source, (poses, targets_m) in data.items():
        rng = generator(world.seed, f"compare-learners/control-network-{source}")
        named = []
        for n in steps:
            valid = np.all(np.isfinite(poses[:n]), axis=1)
            network = PassiveLearner.trained_on(chosen.passive, people.toy_directions(),
                                                people.face_direction(group), poses[:n][valid],
                                                people.toy_directions(targets_m[:n][valid]), rng)
            named.append(_score(world, [network.name_toys(world.test_poses)], [group]))
        curves[f"network_{source}"] = named
    return curves


def event_s(events: list[float], steps: tuple[int, ...]) -> float:
    """Her mean gaze-event length (s) from a reinforcement run: its time over the events begun."""
    return steps[-1] * FRAME_S / max(events[-1], 1)
