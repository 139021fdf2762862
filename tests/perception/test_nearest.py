"""The compiled nearest-neighbour lookup against scipy's kd-tree: the same neighbours in the same
order, near ties left to the kd-tree, and the tracker model's bias to the bit."""

import numpy as np
import pytest
from scipy.spatial import cKDTree

from jattn.perception.nearest import GridIndex, neighbour_mean
from jattn.perception.tracker_model import TrackerModel


def _directions(count, rng):
    """Head directions over a 70 x 45 deg patch around facing -Z, denser toward its middle."""
    yaw, pitch = np.radians(rng.normal(0, 15, count).clip(-35, 35)), np.radians(rng.uniform(5, 50, count))
    return np.column_stack([np.sin(yaw) * np.cos(pitch), np.sin(pitch), -np.cos(yaw) * np.cos(pitch)])


def _held(rng, count=1500):
    """Calibration directions with some frames held at one direction (exact duplicates)."""
    directions = _directions(count, rng)
    held = rng.integers(count, size=60)
    directions[rng.integers(count, size=60)] = directions[held]
    return directions


@pytest.mark.parametrize("k", [1, 5, 8])
def test_the_grid_finds_the_kd_trees_neighbours_in_its_order(k):
    rng = np.random.default_rng(k)
    points = _held(rng)
    # Queries among the points, far outside them and on them (a tie with itself's duplicates).
    queries = np.vstack([_directions(3000, rng), rng.normal(0, 1, (200, 3)), points[:300]])
    found, ambiguous = GridIndex.build(points).query(queries, k)
    _, expected = cKDTree(points).query(queries, k=k)
    expected = expected.reshape(len(queries), k)
    assert np.array_equal(found[~ambiguous], expected[~ambiguous])
    # Ambiguous: the queries with a tie among their k + 1 nearest, and only those.
    distances = np.sort(((queries[:, None] - points[None]) ** 2).sum(axis=2), axis=1)[:, :k + 1]
    gaps = np.diff(distances, axis=1)
    assert np.all(ambiguous[np.any(gaps == 0, axis=1)])
    assert not np.any(ambiguous & np.all(gaps > 1e-6 * distances[:, 1:], axis=1))
    assert 0 < ambiguous.mean() < 0.5


def test_a_non_finite_query_is_ambiguous_and_k_is_checked():
    index = GridIndex.build(_directions(50, np.random.default_rng(1)))
    _, ambiguous = index.query(np.array([[0.0, 0.3, -1.0], [np.nan, 0.0, -1.0], [0.0, np.inf, -1.0]]), 3)
    assert ambiguous.tolist() == [False, True, True]
    with pytest.raises(ValueError, match="k must be"):
        index.query(np.zeros((1, 3)), 51)


def test_every_point_is_a_neighbour_when_k_is_all_of_them():
    rng = np.random.default_rng(2)
    points, queries = _directions(7, rng), _directions(40, rng)
    found, ambiguous = GridIndex.build(points).query(queries, 7)
    _, expected = cKDTree(points).query(queries, k=7)
    assert np.array_equal(found[~ambiguous], expected[~ambiguous]) and not ambiguous.all()


def test_the_neighbour_mean_is_numpys_to_the_bit():
    rng = np.random.default_rng(3)
    values = rng.normal(size=(300, 3)) * rng.uniform(1e-3, 10, (300, 1))
    for k in (1, 5, 9, 17):
        index = rng.integers(300, size=(1000, k))
        assert np.array_equal(neighbour_mean(values, index), values[index].mean(axis=1))


def test_the_tracker_models_bias_is_the_kd_trees_to_the_bit():
    rng = np.random.default_rng(4)
    truth = _held(rng)
    tracked = truth + rng.normal(0, 0.01, truth.shape)
    model = TrackerModel.fit(truth, tracked, neighbours=5, rng=rng)
    fresh = np.vstack([_directions(5000, rng), truth[:500]])  # on held frames too: their ties
    _, index = cKDTree(model.directions).query(fresh, k=5)
    assert np.array_equal(model.bias(fresh), model.errors[index].mean(axis=1))
    assert np.any(model._grid.query(fresh, 5)[1])  # the kd-tree answered some
