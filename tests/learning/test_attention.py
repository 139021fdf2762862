import numpy as np

from jattn.learning.attention import nearest_toy, select_spread_goal
from jattn.learning.rbfn import RBFNetworkRegressor, fit_goal_path

TOYS = np.array([[-0.25, 0.21, 0.35], [0.0, 0.21, 0.35], [0.25, 0.21, 0.35], [0.0, 0.21, 0.75]])


def _head_poses(rng, labels, spread=0.01):
    """Head poses clustered per toy: unit vectors in four directions, with a little scatter."""
    directions = np.array([[-0.2, 0.4, -1.0], [0.0, 0.4, -1.0], [0.2, 0.4, -1.0], [0.0, 0.25, -1.0]])
    poses = directions[labels] + rng.normal(0, spread, size=(len(labels), 3))
    return poses / np.linalg.norm(poses, axis=1, keepdims=True)


def test_nearest_toy():
    assert nearest_toy(TOYS + 0.01, TOYS).tolist() == [0, 1, 2, 3]


def test_selection_scores_held_out_folds_picks_the_best_pair_and_refits_on_all():
    rng = np.random.default_rng(0)
    labels = rng.integers(4, size=80)
    poses = _head_poses(rng, labels)
    noisy = labels.copy()
    flipped = rng.random(80) < 0.2  # a fifth of the labels wrong: no rule can predict those
    noisy[flipped] = (labels[flipped] + 1) % 4
    spreads, goals = (0.005, 0.05, 0.5), (0.0, 1e-3)
    selection = select_spread_goal(poses, TOYS[noisy], TOYS, spreads, goals, 5, rng)
    assert selection.accuracy_surface.shape == selection.mse_surface.shape == (3, 2)
    # The finest spread with goal 0 memorises its training rows (all 80 right when scored on
    # them); scored on held-out folds, it gets the flipped labels wrong, as every pair does.
    memoriser = RBFNetworkRegressor(spread=0.005, goal=0.0).fit(poses, TOYS[noisy])
    assert np.mean(nearest_toy(memoriser.predict(poses), TOYS) == noisy) == 1.0
    assert selection.accuracy_surface.max() <= 1 - flipped.mean() + 0.05
    best = selection.accuracy_surface.max()
    i, j = spreads.index(selection.spread), goals.index(selection.goal)
    assert selection.accuracy_surface[i, j] == best
    # The returned network is the chosen pair fitted on all 80 rows.
    refit = RBFNetworkRegressor(spread=selection.spread, goal=selection.goal).fit(poses, TOYS[noisy])
    test_poses = _head_poses(rng, rng.integers(4, size=40))
    np.testing.assert_allclose(selection.network.predict(test_poses), refit.predict(test_poses))


def _plain_surfaces(poses, targets, toys, spreads, goals, folds, rng):
    """The cross-validation fitted fold by fold from the inputs, each network asked with predict."""
    parts = np.array_split(rng.permutation(len(poses)), folds)
    labels, hits, squared = nearest_toy(targets, toys), np.zeros((len(spreads), len(goals))), np.zeros(
        (len(spreads), len(goals)))
    for k, test in enumerate(parts):
        train = np.concatenate([part for m, part in enumerate(parts) if m != k])
        for i, spread in enumerate(spreads):
            for j, net in enumerate(fit_goal_path(poses[train], targets[train], spread, goals)):
                predicted = net.predict(poses[test])
                hits[i, j] += np.sum(nearest_toy(predicted, toys) == labels[test])
                squared[i, j] += np.sum((predicted - targets[test]) ** 2)
    return hits / len(poses), squared / len(poses)


def test_the_selection_scores_every_pair_as_fitting_each_fold_anew_would():
    rng = np.random.default_rng(1)
    labels = rng.integers(4, size=90)
    poses, targets = _head_poses(rng, labels, spread=0.03), TOYS[labels] + rng.normal(0, 0.02, (90, 3))
    spreads, goals = (0.01, 0.03, 0.1, 0.4), (0.0, 1e-4, 1e-3, 1e-2)
    selection = select_spread_goal(poses, targets, TOYS, spreads, goals, 5, np.random.default_rng(2))
    accuracy, mse = _plain_surfaces(poses, targets, TOYS, spreads, goals, 5, np.random.default_rng(2))
    assert np.array_equal(selection.accuracy_surface, accuracy) and np.array_equal(selection.mse_surface, mse)
