import numpy as np
import pytest

from jattn.artifacts.headpose import OWN, Samples, mixed_training_rows
from jattn.config import RbfnConfig
from jattn.core.errors import InputError
from jattn.evaluation import protocols
from jattn.learning.attention import predict_toy, train_on
from tests.evaluation.fake import fake_headpose, movers

SMALL = RbfnConfig(spreads=(0.05, 0.2), goals=(0.0, 1e-3), folds=3)


@pytest.fixture(scope="module")
def samples():
    return Samples.from_arrays(fake_headpose(movers(names=("M", "P", "L")), own=30, mixed=12))


def test_same_subject_splits_are_disjoint_and_within_the_subjects_own_set(samples):
    rng = np.random.default_rng(0)
    for k in range(3):
        train, test = protocols.same_subject_split(samples, k, 24, 6, rng)
        assert len(train) == 24 and len(test) == 6
        assert not set(train) & set(test)
        assert set(train) | set(test) <= set(samples.own_rows(k))


def test_mixed_training_is_drawn_evenly_from_the_own_sets_never_from_the_mixed_test_set(samples):
    rows = mixed_training_rows(samples, 10, np.random.default_rng(1))
    assert len(rows) == len(set(rows)) == 10
    assert np.all(samples.split[rows] == OWN)
    assert not set(rows) & set(samples.mixed_test_rows())
    assert np.bincount(samples.subject[rows]).tolist() == [4, 3, 3]


def test_selection_never_sees_rows_outside_its_training_rows(samples):
    train, test = protocols.same_subject_split(samples, 0, 24, 6, np.random.default_rng(2))
    first = train_on(samples, train, SMALL, np.random.default_rng(3))
    # Scramble everything the training rows do not include: the test rows and other subjects.
    scrambled = np.random.default_rng(4).normal(size=samples.head_pose.shape)
    outside = np.setdiff1d(np.arange(len(samples.label)), train)
    head_pose = samples.head_pose.copy()
    head_pose[outside] = scrambled[outside]
    target = samples.target_m.copy()
    target[outside] = 9.0
    other = Samples(head_pose, target, samples.label, samples.truth, samples.subject, samples.split,
                    samples.valid, samples.subject_names, samples.toys_m)
    second = train_on(other, train, SMALL, np.random.default_rng(3))
    assert (first.spread, first.goal) == (second.spread, second.goal)
    np.testing.assert_array_equal(first.accuracy_surface, second.accuracy_surface)
    np.testing.assert_allclose(first.network.predict(samples.head_pose[test]),
                               second.network.predict(samples.head_pose[test]))


def test_a_subject_too_small_for_the_split_is_refused_by_name(samples):
    with pytest.raises(InputError, match=r"subject 'M' has 30 valid samples, fewer than .* = 40"):
        protocols.check_sizes(samples, 32, 8, 10)
    protocols.check_sizes(samples, 24, 6, 12)  # fits


def test_a_network_of_movers_recognises_their_toys(samples):
    train, test = protocols.same_subject_split(samples, 0, 24, 6, np.random.default_rng(5))
    network = train_on(samples, train, SMALL, np.random.default_rng(6)).network
    assert np.mean(predict_toy(network, samples, samples.own_rows(1)) ==
                   samples.label[samples.own_rows(1)]) > 0.8
