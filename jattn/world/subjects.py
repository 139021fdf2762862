"""How a simulated person answers Nico's point: a generative model of head movement.

Per episode (all times in s from the episode start, 10 Hz frames):

1. **Which toy.** The person follows the robot's actual arm: the toy whose direction
   from Nico's shoulder is nearest in angle to the ray through its hand -- observers
   read a point as a direction, with a bias of about 3 deg (Bangerter & Oppenheimer
   2006). When a second toy is within ``ambiguity_deg`` of as near, it is a coin flip
   (docs/design.md §5). (Distance from the ray instead would favour near toys: a few degrees
   of pointing error at the far rabbit would hand it to the pig in front.)
2. **How far.** The head covers only ``head_share`` of the gaze shift from Nico's
   eyes to the toy; the eyes do the rest (Guitton & Volle 1987; head movers and
   non-movers, Fuller 1992; Goossens & Van Opstal 1997), with within-person
   spread ``head_share_sd``. Together with each person's seat, this is what makes
   head poses cluster per toy within a subject and shift between subjects (Fig. 6).
3. **How fast.** Every head turn is one minimum-jerk movement (Flash & Hogan 1985)
   whose duration follows the head-movement main sequence for its amplitude --
   ``turn_base_s + turn_s_per_deg * amplitude``, times a lognormal per-movement
   spread (``caregiver`` in the config gives the sources) -- so a 30 deg turn
   takes about half a second and peaks above 100 deg/s, as people's do.
4. **When (Fig. 4's styles).** A latency per response, drawn from the subject's
   N(latency_mean_s, latency_sd_s) (never under ``min_latency_s``), after the cue
   the style waits for: M turns that long after the arm *starts* and is on the toy
   before it stops; P starts with the arm (``follow_onset_s`` after it starts, the
   head covering ``follow_share`` of its turn) and finishes the turn that long after
   the arm stops; L follows the arm with the eyes only and turns the head that long
   after the arm stops. She dwells ``dwell_s`` (+-20%; M long, L short -- paper IV-A),
   then turns back to Nico's eyes (main sequence again).
5. **Never quite still.** On top of all that, her head sways (``world/sway.py``): a small
   random turn that goes on through every movement and every dwell.

**The delay** (Fig. 5) is the paper's: from the arm stopping to the moment "the
subject exhibits a minimum amount of head movement", measured on the head speed
smoothed by a 20-frame box filter. The smoothed speed of a head that holds still
between its turn and its look back is least in the middle of that still spell
(flat there when the spell outlasts the filter, V-shaped when it is shorter), so
the delay of a response is the middle of its dwell minus the arm's stop
(``HeadPlan.delay_s``). Reading "minimum" as the speed's minimum is what
reconciles Fig. 4 with Fig. 5: M is at rest *before* the arm stops (Fig. 4a), yet
no delay in Fig. 5's single peak (mean 2.08 s, sd 0.67 s) is near zero -- M's long
dwell puts the middle of its stillness over a second after the stop. It is also
why the paper extracts its sample 2 s after the stop: the middle of a typical
dwell. The latencies of the five default subjects are set so that their delays
pool to Fig. 5; nothing here reads the robot's estimator or is tuned toward the
paper's accuracies.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from jattn.config import CaregiverConfig, SubjectConfig
from jattn.core.geometry import angles_from_ray_deg, slerp, unit
from jattn.core.timing import FRAME_S
from jattn.world.sway import Sway, at_rad_each
from jattn.world.sway import apply as apply_sway


@dataclass(frozen=True)
class Episode:
    """The true head directions of one episode and the facts behind them (scoring only)."""

    times_s: np.ndarray  # (T,)
    directions: np.ndarray  # (T, 3) unit, robot frame
    attended_toy: int
    delay_s: float  # the arm stops -> the middle of her dwell: the paper's delay (Fig. 5)
    onset_s: float  # her head starts to turn
    rest_s: float  # her head comes to rest on the toy
    turn_s: float  # duration of her main turn (the largest towards the toy)
    peak_speed_deg_s: float  # its peak angular speed
    plan: HeadPlan | None = None  # what the directions were drawn from (her eyes follow it)


def generate_subjects(settings: CaregiverConfig, count: int,
                      rng: np.random.Generator) -> dict[str, SubjectConfig]:
    """``count`` new subjects drawn from ``settings.population`` (named G1, G2, ...)."""
    population = settings.population
    subjects = {}
    for index in range(count):
        style = str(rng.choice(["M", "P", "L"]))
        subjects[f"G{index + 1}"] = SubjectConfig(
            style=style,
            latency_mean_s=float(max(rng.normal(population.latency_mean_s[style],
                                                population.latency_between_sd_s), settings.min_latency_s)),
            latency_sd_s=population.latency_within_sd_s,
            head_share=float(rng.uniform(*population.head_share_range)),
            dwell_s=float(rng.uniform(*population.dwell_range_s[style])),
            seat_offset_m=tuple(float(v) for v in rng.normal(0, population.seat_jitter_m)),
        )
    return subjects


def seat(settings: CaregiverConfig, subject: SubjectConfig) -> np.ndarray:
    """The subject's head centre (robot frame, m)."""
    return np.asarray(settings.head_centre_m) + np.asarray(subject.seat_offset_m)


_PARAMETERS = ("latency_mean_s", "latency_sd_s", "head_share", "head_share_sd", "dwell_s")


def subjects_to_arrays(people: dict[str, SubjectConfig]) -> dict[str, np.ndarray]:
    """The subjects' parameters as artifact arrays (``subject_<parameter>``), so that what the
    data were drawn from travels with the data (the Bayes bound of ``evaluate`` needs it)."""
    arrays = {"subject_style": np.array([p.style for p in people.values()])}
    for name in _PARAMETERS:
        arrays[f"subject_{name}"] = np.array([getattr(p, name) for p in people.values()], dtype=float)
    arrays["subject_seat_offset_m"] = np.array([p.seat_offset_m for p in people.values()], dtype=float)
    return arrays


def subject_from_arrays(arrays: dict[str, np.ndarray], index: int) -> SubjectConfig:
    """Subject ``index`` back from ``subjects_to_arrays``."""
    return SubjectConfig(style=str(arrays["subject_style"][index]),
                         seat_offset_m=tuple(float(v) for v in arrays["subject_seat_offset_m"][index]),
                         **{name: float(arrays[f"subject_{name}"][index]) for name in _PARAMETERS})


def observed_toy(shoulder_m: np.ndarray, hand_m: np.ndarray, points_m: np.ndarray) -> int:
    """Index of the point nearest in angle to the ray from the shoulder through the hand: what
    an observer reads from an arm (``attended_toy`` without its coin flip)."""
    return int(np.argmin(angles_from_ray_deg(shoulder_m, hand_m, points_m)))


def attended_toy(shoulder_m: np.ndarray, hand_m: np.ndarray, toys_m: np.ndarray, ambiguity_deg: float,
                 rng: np.random.Generator) -> int:
    """The toy a person picks from the arm: nearest the pointing direction in angle, a coin
    flip between the two nearest when they are within ``ambiguity_deg`` of each other."""
    angle = angles_from_ray_deg(shoulder_m, hand_m, toys_m)
    order = np.argsort(angle)
    if len(order) > 1 and angle[order[1]] - angle[order[0]] < ambiguity_deg:
        return int(order[rng.integers(2)])
    return int(order[0])


@dataclass(frozen=True)
class Turn:
    """One minimum-jerk head movement, from ``from_share`` to ``to_share`` of the way from
    Nico's eyes to the head's target."""

    onset_s: float
    duration_s: float
    from_share: float
    to_share: float

    @property
    def end_s(self) -> float:
        return self.onset_s + self.duration_s


@dataclass(frozen=True)
class HeadPlan:
    """One response, drawn: where the head turns and when (times in s from the episode start).
    ``turns``: towards the toy (one, or two for P), then the last one back to Nico's eyes."""

    neutral: np.ndarray  # unit, towards Nico's eyes
    target: np.ndarray  # unit, where the head comes to rest (head_share of the shift)
    turns: tuple[Turn, ...]
    complete_s: float  # the arm stopped
    sway: Sway | None = None  # her postural sway through the response (None: none)

    @property
    def onset_s(self) -> float:
        return self.turns[0].onset_s

    @property
    def rest_s(self) -> float:
        """The head comes to rest on the toy."""
        return self.turns[-2].end_s

    @property
    def leave_s(self) -> float:
        """The head starts back towards Nico's eyes."""
        return self.turns[-1].onset_s

    @property
    def delay_s(self) -> float:
        """The paper's social delay: the arm stops -> the middle of the dwell (module docstring)."""
        return (self.rest_s + self.leave_s) / 2 - self.complete_s

    @property
    def amplitude_deg(self) -> float:
        """The head's whole turn towards the toy."""
        return float(np.degrees(np.arccos(np.clip(self.neutral @ self.target, -1.0, 1.0))))

    @property
    def main_turn(self) -> Turn:
        """The largest turn towards the toy."""
        return max(self.turns[:-1], key=lambda t: abs(t.to_share - t.from_share))

    @property
    def peak_speed_deg_s(self) -> float:
        """Peak angular speed of the main turn (a minimum-jerk peak: 1.875 x mean speed)."""
        turn = self.main_turn
        return 1.875 * abs(turn.to_share - turn.from_share) * self.amplitude_deg / turn.duration_s

    def directions_at(self, times_s: np.ndarray) -> np.ndarray:
        """The true head directions (T, 3) at ``times_s``, sway included."""
        times_s = np.atleast_1d(np.asarray(times_s, dtype=float))
        share = np.zeros_like(times_s)
        for turn in self.turns:  # in order; each starts where the one before ended
            progress = min_jerk((times_s - turn.onset_s) / turn.duration_s)
            share = np.where(times_s >= turn.onset_s,
                             turn.from_share + (turn.to_share - turn.from_share) * progress, share)
        directions = slerp(self.neutral, self.target, share)
        return directions if self.sway is None else apply_sway(directions, self.sway.at_rad(times_s))


def directions_of(plans: Sequence[HeadPlan], times_s: np.ndarray, counts: np.ndarray) -> np.ndarray:
    """(sum(counts), 3): ``plans[e].directions_at`` the next ``counts[e]`` (>= 1) of ``times_s`` for
    each plan in turn -- the same directions bit for bit (the same operations, element by
    element), computed for all plans at once."""
    times_s = np.asarray(times_s, dtype=float)
    counts = np.asarray(counts)
    plan_of = np.repeat(np.arange(len(plans)), counts)

    def each(values: list[float]) -> np.ndarray:  # one value per plan -> one per time
        return np.array(values, dtype=float)[plan_of]

    share = np.zeros_like(times_s)
    for index in range(max(len(plan.turns) for plan in plans)):
        never = Turn(np.inf, 1.0, 0.0, 0.0)  # in a plan of fewer turns
        turns = [plan.turns[index] if index < len(plan.turns) else never for plan in plans]
        onset = each([turn.onset_s for turn in turns])
        progress = min_jerk((times_s - onset) / each([turn.duration_s for turn in turns]))
        share = np.where(times_s >= onset, each([turn.from_share for turn in turns])
                         + each([turn.to_share - turn.from_share for turn in turns]) * progress, share)
    neutral = np.array([plan.neutral for plan in plans])[plan_of]
    target = np.array([plan.target for plan in plans])[plan_of]
    angle = np.arccos(np.clip([plan.neutral @ plan.target for plan in plans], -1.0, 1.0))  # slerp's, per plan
    with np.errstate(divide="ignore", invalid="ignore"):  # a plan of no turn: its neutral (below)
        directions = ((np.sin((1 - share) * angle[plan_of])[:, None] * neutral
                       + np.sin(share * angle[plan_of])[:, None] * target) / np.sin(angle)[plan_of][:, None])
    directions = np.where((angle < 1e-9)[plan_of][:, None], neutral, directions)
    swaying = np.array([plan.sway is not None for plan in plans])
    if swaying.any():
        rows = swaying[plan_of]
        offsets = at_rad_each([plan.sway for plan in plans if plan.sway is not None], times_s[rows],
                              counts[swaying])
        directions[rows] = apply_sway(directions[rows], offsets)
    return directions


def turn_duration_s(settings: CaregiverConfig, amplitude_deg: float, rng: np.random.Generator) -> float:
    """A head turn's duration from the main sequence, with its per-movement spread."""
    typical = settings.turn_base_s + settings.turn_s_per_deg * amplitude_deg
    return float(typical * np.exp(rng.normal(0.0, settings.turn_spread)))


def plan_response(settings: CaregiverConfig, subject: SubjectConfig, head_m: np.ndarray,
                  eyes_m: np.ndarray, toy_m: np.ndarray, start_s: float, complete_s: float,
                  rng: np.random.Generator) -> HeadPlan:
    """Draw the subject's head response to a point (arm from ``start_s`` to ``complete_s``),
    looking from Nico's eyes (``eyes_m``) to the toy at ``toy_m``."""
    neutral = unit(eyes_m - head_m)
    # min and max: np.clip's value (np.clip of a scalar costs microseconds, per response).
    share = min(max(float(rng.normal(subject.head_share, subject.head_share_sd)), 0.05), 1.0)
    target = slerp(neutral, unit(toy_m - head_m), share)
    amplitude_deg = float(np.degrees(np.arccos(min(max(neutral @ target, -1.0), 1.0))))
    latency = max(float(rng.normal(subject.latency_mean_s, subject.latency_sd_s)), settings.min_latency_s)
    turns: list[Turn] = []
    if subject.style == "M":
        steps = [(start_s + latency, 1.0)]
    elif subject.style == "P":
        steps = [(start_s + settings.follow_onset_s, settings.follow_share), (complete_s + latency, 1.0)]
    else:
        steps = [(complete_s + latency, 1.0)]
    reached = 0.0
    for onset, to_share in steps:
        onset = max(onset, turns[-1].end_s if turns else onset)
        turns.append(Turn(onset, turn_duration_s(settings, (to_share - reached) * amplitude_deg, rng),
                          reached, to_share))
        reached = to_share
    leave = turns[-1].end_s + subject.dwell_s * float(rng.uniform(0.8, 1.2))
    turns.append(Turn(leave, turn_duration_s(settings, amplitude_deg, rng), 1.0, 0.0))
    return HeadPlan(neutral, target, tuple(turns), complete_s, Sway.draw(settings, rng))


def episode(settings: CaregiverConfig, subject: SubjectConfig, head_m: np.ndarray,
            eyes_m: np.ndarray, toy_m: np.ndarray, toy: int, start_s: float, complete_s: float,
            end_s: float, rng: np.random.Generator) -> Episode:
    """The subject's true head directions at 10 Hz for one point, up to ``end_s``."""
    plan = plan_response(settings, subject, head_m, eyes_m, toy_m, start_s, complete_s, rng)
    times = np.arange(0.0, end_s + 1e-9, FRAME_S)
    return Episode(times, plan.directions_at(times), toy, plan.delay_s, plan.onset_s, plan.rest_s,
                   plan.main_turn.duration_s, plan.peak_speed_deg_s, plan)


def min_jerk(s: np.ndarray) -> np.ndarray:
    """The minimum-jerk profile (Flash & Hogan 1985) at progress ``s`` (clipped to [0, 1])."""
    s = np.clip(s, 0.0, 1.0)
    return 10 * s**3 - 15 * s**4 + 6 * s**5
