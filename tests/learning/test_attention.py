import numpy as np

from jattn.learning.attention import nearest_toy, select_spread_goal

TOYS = np.array([[-0.25, 0.21, 0.35], [0.0, 0.21, 0.35], [0.25, 0.21, 0.35], [0.0, 0.21, 0.75]])


def _head_poses(rng, labels, spread=0.01):
    """Head poses clustered per toy: unit vectors in four directions, with a little scatter."""
    directions = np.array([[-0.2, 0.4, -1.0], [0.0, 0.4, -1.0], [0.2, 0.4, -1.0], [0.0, 0.25, -1.0]])
    poses = directions[labels] + rng.normal(0, spread, size=(len(labels), 3))
    return poses / np.linalg.norm(poses, axis=1, keepdims=True)


def test_nearest_toy():
    assert nearest_toy(TOYS + 0.01, TOYS).tolist() == [0, 1, 2, 3]


def test_selection_uses_only_its_data_picks_the_best_pair_and_refits_on_all():
    rng = np.random.default_rng(0)
    labels = rng.integers(4, size=80)
    poses = _head_poses(rng, labels)
    spreads, goals = (0.005, 0.05, 0.5), (0.0, 1e-3)
    selection = select_spread_goal(poses, TOYS[labels], TOYS, spreads, goals, 5, rng)
    assert selection.accuracy_surface.shape == selection.mse_surface.shape == (3, 2)
    best = selection.accuracy_surface.max()
    i, j = spreads.index(selection.spread), goals.index(selection.goal)
    assert selection.accuracy_surface[i, j] == best
    assert best > 0.95  # well-separated clusters
    # The returned network was fitted on all 80 samples, with the chosen pair.
    assert selection.network.n_features_in_ == 3 and selection.network.spread == selection.spread
    test_labels = rng.integers(4, size=40)
    predicted = nearest_toy(selection.network.predict(_head_poses(rng, test_labels)), TOYS)
    assert np.mean(predicted == test_labels) > 0.95
