"""How a simulated person answers Nico's point: a generative model of head movement.

Per episode (all times in s from the episode start, 10 Hz frames):

1. **Which toy.** The person follows the robot's actual arm: the toy whose direction
   from Nico's shoulder is nearest in angle to the ray through its hand -- observers
   read a point as a direction, with a bias of about 3 deg (Bangerter & Oppenheimer
   2006). When a second toy is within ``ambiguity_deg`` of as near, it is a coin flip
   (DESIGN §6). (Distance from the ray instead would favour near toys: a few degrees
   of pointing error at the far rabbit would hand it to the pig in front.)
2. **When.** The response delay -- from arm completion until the head comes to
   rest on the toy, "rest" meaning within ``rest_threshold_deg`` of its final
   direction and staying there -- is drawn per episode from the subject's
   N(delay_mean_s, delay_sd_s) (floored at 0.1 s). The five default subjects
   pool to the paper's Fig. 5 (mean 2.08 s, sd 0.67 s); generated ones are drawn
   from ``population``, whose between- and within-subject spreads pool to the same.
3. **How (Fig. 4's styles).** The head starts ``head_onset_s[style]`` after the
   arm starts (M, P) or after it stops (L: eyes first, head after completion), and
   moves on one minimum-jerk profile (Flash & Hogan 1985) placed so that it comes
   to rest exactly at the drawn delay (never faster than ``min_move_s``). It
   dwells ``dwell_s`` (+-20%; M long, L short -- paper IV-A), then returns to
   Nico's eyes in ``return_move_s``.
4. **How far.** The head covers only ``head_share`` of the gaze shift from Nico's
   eyes to the toy; the eyes do the rest (Guitton & Volle 1987; head movers and
   non-movers, Fuller 1992; Goossens & Van Opstal 1997), with within-person
   spread ``head_share_sd``. Together with each person's seat, this is what makes
   head poses cluster per toy within a subject and shift between subjects (Fig. 6).

Nothing here is tuned toward the paper's accuracies.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from jattn.config import CaregiverConfig, SubjectConfig
from jattn.core.geometry import angles_from_ray_deg
from jattn.core.timing import FRAME_S


@dataclass(frozen=True)
class Episode:
    """The true head directions of one episode and the facts behind them (scoring only)."""

    times_s: np.ndarray  # (T,)
    directions: np.ndarray  # (T, 3) unit, robot frame
    attended_toy: int
    delay_s: float  # completion -> rest, the quantity of Fig. 5
    onset_s: float
    rest_s: float


def generate_subjects(settings: CaregiverConfig, count: int,
                      rng: np.random.Generator) -> dict[str, SubjectConfig]:
    """``count`` new subjects drawn from ``settings.population`` (named G1, G2, ...)."""
    population = settings.population
    subjects = {}
    for index in range(count):
        subjects[f"G{index + 1}"] = SubjectConfig(
            style=str(rng.choice(["M", "P", "L"])),
            delay_mean_s=float(max(rng.normal(population.delay_mean_s, population.delay_between_sd_s),
                                   0.3)),
            delay_sd_s=population.delay_within_sd_s,
            head_share=float(rng.uniform(*population.head_share_range)),
            dwell_s=float(rng.uniform(*population.dwell_range_s)),
            seat_offset_m=tuple(float(v) for v in rng.normal(0, population.seat_jitter_m)),
        )
    return subjects


def seat(settings: CaregiverConfig, subject: SubjectConfig) -> np.ndarray:
    """The subject's head centre (robot frame, m)."""
    return np.asarray(settings.head_centre_m) + np.asarray(subject.seat_offset_m)


_PARAMETERS = ("delay_mean_s", "delay_sd_s", "head_share", "head_share_sd", "dwell_s")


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
class HeadPlan:
    """One response, drawn: where the head turns and when (times in s from the episode start)."""

    neutral: np.ndarray  # unit, towards Nico's eyes
    target: np.ndarray  # unit, where the head comes to rest (head_share of the shift)
    onset_s: float
    duration_s: float  # of the minimum-jerk turn
    leave_s: float  # the head starts back towards Nico's eyes
    return_s: float  # duration of the way back
    delay_s: float  # completion -> rest, the quantity of Fig. 5
    rest_s: float

    def directions_at(self, times_s: np.ndarray) -> np.ndarray:
        """The true head directions (T, 3) at ``times_s``."""
        times_s = np.atleast_1d(np.asarray(times_s, dtype=float))
        share_of_shift = np.where(
            times_s < self.leave_s,
            _min_jerk((times_s - self.onset_s) / self.duration_s),
            1 - _min_jerk((times_s - self.leave_s) / self.return_s))
        return np.array([_slerp(self.neutral, self.target, f) for f in share_of_shift])


def plan_response(settings: CaregiverConfig, subject: SubjectConfig, head_m: np.ndarray,
                  eyes_m: np.ndarray, toy_m: np.ndarray, start_s: float, complete_s: float,
                  rng: np.random.Generator) -> HeadPlan:
    """Draw the subject's head response to a point (arm from ``start_s`` to ``complete_s``),
    looking from Nico's eyes (``eyes_m``) to the toy at ``toy_m``."""
    neutral = _unit(eyes_m - head_m)
    share = float(np.clip(rng.normal(subject.head_share, subject.head_share_sd), 0.05, 1.0))
    target = _slerp(neutral, _unit(toy_m - head_m), share)
    amplitude_deg = float(np.degrees(np.arccos(np.clip(neutral @ target, -1, 1))))
    rest_deg = settings.rest_threshold_deg
    wanted_delay = max(float(rng.normal(subject.delay_mean_s, subject.delay_sd_s)), 0.1)
    onset = (complete_s if subject.style == "L" else start_s) + settings.head_onset_s[subject.style]
    # Minimum jerk: remaining share 1 - m(s); it is within rest_deg of the end when m(s) = s_rest.
    s_rest = _min_jerk_inverse(max(1 - rest_deg / amplitude_deg, 0.0)) if amplitude_deg > rest_deg else 0.0
    duration = (complete_s + wanted_delay - onset) / s_rest if s_rest > 0 else settings.min_move_s
    duration = max(duration, settings.min_move_s)
    rest = onset + s_rest * duration
    dwell = subject.dwell_s * float(rng.uniform(0.8, 1.2))
    return HeadPlan(neutral, target, onset, duration, onset + duration + dwell,
                    settings.return_move_s, rest - complete_s, rest)


def episode(settings: CaregiverConfig, subject: SubjectConfig, head_m: np.ndarray,
            eyes_m: np.ndarray, toy_m: np.ndarray, toy: int, start_s: float, complete_s: float,
            end_s: float, rng: np.random.Generator) -> Episode:
    """The subject's true head directions at 10 Hz for one point, up to ``end_s``."""
    plan = plan_response(settings, subject, head_m, eyes_m, toy_m, start_s, complete_s, rng)
    times = np.arange(0.0, end_s + 1e-9, FRAME_S)
    return Episode(times, plan.directions_at(times), toy, plan.delay_s, plan.onset_s, plan.rest_s)


def _min_jerk(s: np.ndarray) -> np.ndarray:
    s = np.clip(s, 0.0, 1.0)
    return 10 * s**3 - 15 * s**4 + 6 * s**5


def _min_jerk_inverse(fraction: float) -> float:
    """s in [0, 1] with m(s) = fraction (bisection; m is monotone)."""
    low, high = 0.0, 1.0
    for _ in range(60):
        middle = (low + high) / 2
        if _min_jerk(np.array(middle)) < fraction:
            low = middle
        else:
            high = middle
    return (low + high) / 2


def _unit(vector: np.ndarray) -> np.ndarray:
    return vector / np.linalg.norm(vector)


def _slerp(a: np.ndarray, b: np.ndarray, fraction: float) -> np.ndarray:
    """The direction ``fraction`` of the way from unit ``a`` to unit ``b`` along the great circle."""
    angle = np.arccos(np.clip(a @ b, -1.0, 1.0))
    if angle < 1e-9:
        return a.copy()
    return (np.sin((1 - fraction) * angle) * a + np.sin(fraction * angle) * b) / np.sin(angle)
