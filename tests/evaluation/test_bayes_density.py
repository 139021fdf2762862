"""The Bayes references' kernel densities (distances once per pose set, shared by the bandwidths and
the mixed score) against the plain formula, kept here: a kernel sum per toy and per bandwidth."""

import numpy as np
import pytest
from scipy.special import logsumexp

from jattn.config import CaregiverConfig
from jattn.evaluation import bayes
from tests.evaluation.fake import fake_headpose, movers

# Log-likelihoods agree to rounding: the largest difference measured on the default run's draws
# (3000 poses, 400 draws per toy, all widths) is 4.6e-13.
TOLERANCE = 1e-9


def _plain_log_likelihood(poses, models):
    """log p(x | c) (N, toys) of kernel densities (per-toy means, bandwidth), averaged over
    ``models`` in probability: each toy's distances and kernel sum computed on their own."""
    per_model = []
    for means_by_toy, bandwidth in models:
        variance = bandwidth**2
        columns = []
        for means in means_by_toy:
            squared = ((poses[:, None, :] - means[None, :, :]) ** 2).sum(axis=2)
            columns.append(logsumexp(-squared / (2 * variance), axis=1) - np.log(len(means))
                           - np.log(2 * np.pi * variance))
        per_model.append(np.stack(columns, axis=1))
    return logsumexp(np.stack(per_model), axis=0) - np.log(len(models))


def _plain_score(subjects, noise, rng, bandwidths=bayes.BANDWIDTHS_RAD, unit=True):
    """The references' scoring with every density computed afresh where it is needed."""
    models = []
    for draws in subjects:
        sigma = draws.noise_rad[noise]
        labels, poses = bayes._add_noise(draws.validation, sigma, rng, unit)
        widths = [max(h, sigma) for h in bandwidths]
        scores = [np.mean(np.argmax(_plain_log_likelihood(poses, [(draws.means, h)]), axis=1) == labels)
                  for h in widths]
        models.append((draws.means, widths[int(np.argmax(scores))]))
    count = len(subjects)
    same, cross, mixed_hits, mixed_count = np.zeros(count), np.full((count, count), np.nan), 0, 0
    for k, draws in enumerate(subjects):
        labels, poses = bayes._add_noise(draws.test, draws.noise_rad[noise], rng, unit)
        for a, model in enumerate(models):
            hits = np.mean(np.argmax(_plain_log_likelihood(poses, [model]), axis=1) == labels)
            if a == k:
                same[k] = hits
            else:
                cross[a, k] = hits
        mixed_hits += int(np.sum(np.argmax(_plain_log_likelihood(poses, models), axis=1) == labels))
        mixed_count += len(labels)
    return bayes.Bayes(same, mixed_hits / mixed_count, cross)


def _unit(rng, centre, spread_rad, count):
    poses = np.asarray(centre) + rng.normal(0.0, spread_rad, size=(count, 3))
    return poses / np.linalg.norm(poses, axis=1, keepdims=True)


def test_the_densities_are_the_plain_formulas():
    rng = np.random.default_rng(0)
    toward = np.array([0.0, 0.3, -1.0])
    # Six toys' draws a few degrees apart, two subjects; test poses among them and far off (where
    # a kernel of the narrowest width underflows unless shifted).
    subjects = [[_unit(rng, toward + [0.03 * toy, 0.01 * k, 0.0], 0.01, 50) for toy in range(6)]
                for k in range(2)]
    poses = np.vstack([_unit(rng, toward + [0.08, 0.0, 0.0], 0.05, 150), _unit(rng, [1.0, 0.0, 0.0], 0.1, 10)])
    for width in (0.002, 0.01, 0.05):
        fast = bayes._Density(poses, subjects[0]).log_likelihood(width)
        plain = _plain_log_likelihood(poses, [(subjects[0], width)])
        np.testing.assert_allclose(fast, plain, rtol=0, atol=TOLERANCE)
        np.testing.assert_array_equal(np.argmax(fast, axis=1), np.argmax(plain, axis=1))
    models = [(means, width) for means, width in zip(subjects, (0.005, 0.02), strict=True)]
    mixed = bayes._mixture([bayes._Density(poses, means).log_likelihood(width) for means, width in models])
    plain = _plain_log_likelihood(poses, models)
    np.testing.assert_allclose(mixed, plain, rtol=0, atol=TOLERANCE)
    np.testing.assert_array_equal(np.argmax(mixed, axis=1), np.argmax(plain, axis=1))


@pytest.mark.parametrize("noise_rad", [0.005, 0.03])  # 0.03: the noise floor makes widths equal
def test_the_references_are_those_of_the_plain_scoring(monkeypatch, noise_rad):
    arrays = fake_headpose(movers(), own=30, mixed=0, noise_rad=noise_rad)
    fast = bayes.bayes_accuracy(arrays, CaregiverConfig(), 60, 300, np.random.default_rng(4))
    monkeypatch.setattr(bayes, "_score", _plain_score)
    plain = bayes.bayes_accuracy(arrays, CaregiverConfig(), 60, 300, np.random.default_rng(4))
    for noise in bayes.NOISES:
        np.testing.assert_array_equal(fast[noise].same_subject, plain[noise].same_subject)
        np.testing.assert_array_equal(fast[noise].cross_subject, plain[noise].cross_subject)
        assert fast[noise].mixed == plain[noise].mixed
