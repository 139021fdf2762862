"""Statistical caregivers without rendering, for the streams' tests: people drawn from the
population, each with a tracker model of made-up calibration frames around her toys."""

import numpy as np

from jattn.config import Config
from jattn.episodes.people import People
from jattn.perception.tracker_model import TrackerModel
from jattn.world.subjects import generate_subjects, seat
from tests.learning.table import TOYS_M

EYES_M = np.array([0.0, 0.0, 0.05])


def people(config: Config, count: int, seed: int) -> People:
    rng = np.random.default_rng(seed)
    subjects = list(generate_subjects(config.caregiver, count, rng).values())
    heads = np.array([seat(config.caregiver, subject) for subject in subjects])
    trackers = []
    for head in heads:
        ends = np.concatenate([TOYS_M, EYES_M[None]])
        directions = ends[rng.integers(len(ends), size=300)] - head + rng.normal(0, 0.05, (300, 3))
        directions /= np.linalg.norm(directions, axis=1, keepdims=True)
        trackers.append(TrackerModel(directions, rng.normal(0, 0.01, directions.shape), 0.005, 0.05, 5))
    return People(subjects, heads, np.tile(EYES_M, (count, 1)), trackers, TOYS_M, TOYS_M + 0.004, EYES_M,
                  caregiver=config.caregiver, faces_m=heads + 0.01, stereo_error_sd_m=np.full(3, 0.004))
