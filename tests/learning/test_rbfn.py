import numpy as np
import pytest
from sklearn.base import clone
from sklearn.model_selection import GridSearchCV
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import StandardScaler
from sklearn.utils.estimator_checks import parametrize_with_checks

from jattn.learning.rbfn import RBFNetworkRegressor, fit_goal_path, restore, squared_distances


@parametrize_with_checks([RBFNetworkRegressor(spread=1.0)])
def test_scikit_learn_estimator_checks(estimator, check):
    check(estimator)


def test_interpolates_a_smooth_function():
    rng = np.random.default_rng(0)
    X = rng.uniform(-1, 1, size=(80, 2))
    f = np.sin(2 * X[:, 0]) * np.cos(X[:, 1])
    net = RBFNetworkRegressor(spread=0.6, goal=1e-5).fit(X, f)
    fresh = rng.uniform(-0.9, 0.9, size=(200, 2))
    error = net.predict(fresh) - np.sin(2 * fresh[:, 0]) * np.cos(fresh[:, 1])
    assert np.sqrt(np.mean(error**2)) < 0.02
    assert net.training_mse_[-1] <= 1e-5 and len(net.centers_) < 80  # stopped at the goal


def test_grows_until_the_goal_and_error_falls_every_round():
    rng = np.random.default_rng(1)
    X = rng.normal(size=(50, 3))
    y = X @ [1.0, -2.0, 0.5]
    net = RBFNetworkRegressor(spread=2.0, goal=0.01).fit(X, y)
    assert np.all(np.diff(net.training_mse_) <= 1e-12)
    assert net.training_mse_[-1] <= 0.01 < net.training_mse_[-2]
    assert len(net.centers_) == len(net.training_mse_) - 1
    capped = RBFNetworkRegressor(spread=2.0, goal=0.0, max_units=3).fit(X, y)
    assert len(capped.centers_) == 3


def test_separates_well_separated_clusters_into_their_positions():
    rng = np.random.default_rng(2)
    centres = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    targets = np.array([[-0.25, 0.2, 0.35], [0.0, 0.2, 0.35], [0.25, 0.2, 0.35]])
    labels = rng.integers(3, size=150)
    X = centres[labels] + rng.normal(0, 0.05, size=(150, 2))
    net = RBFNetworkRegressor(spread=0.3, goal=1e-4).fit(X, targets[labels])
    test_labels = rng.integers(3, size=60)
    predicted = net.predict(centres[test_labels] + rng.normal(0, 0.05, size=(60, 2)))
    nearest = np.argmin(np.linalg.norm(predicted[:, None, :] - targets[None], axis=2), axis=1)
    assert np.all(nearest == test_labels)


def test_works_in_clone_pipeline_and_grid_search():
    rng = np.random.default_rng(3)
    X = rng.normal(size=(60, 2))
    y = np.column_stack([X[:, 0] ** 2, X[:, 1]])
    search = GridSearchCV(make_pipeline(StandardScaler(), RBFNetworkRegressor()),
                          {"rbfnetworkregressor__spread": [0.5, 1.0, 2.0],
                           "rbfnetworkregressor__goal": [0.0, 0.01]}, cv=3)
    search.fit(X, y)
    assert search.best_estimator_.predict(X).shape == (60, 2)
    copy = clone(RBFNetworkRegressor(spread=0.7, goal=0.1, max_units=5))
    assert copy.get_params() == {"spread": 0.7, "goal": 0.1, "max_units": 5}


def test_bad_spread_is_refused():
    with pytest.raises(ValueError, match="spread"):
        RBFNetworkRegressor(spread=0).fit(np.zeros((3, 1)), np.zeros(3))


def test_the_goal_path_gives_the_networks_single_fits_give():
    rng = np.random.default_rng(4)
    X = rng.uniform(-1, 1, size=(60, 2))
    y = np.column_stack([np.sin(3 * X[:, 0]), np.cos(2 * X[:, 1]), X[:, 0] * X[:, 1]])
    goals = (0.0, 1e-4, 1e-2, 0.1)
    for network, goal in zip(fit_goal_path(X, y, 0.4, goals), goals, strict=True):
        single = RBFNetworkRegressor(spread=0.4, goal=goal).fit(X, y)
        assert len(network.centers_) == len(single.centers_)
        np.testing.assert_allclose(network.predict(X), single.predict(X), atol=1e-9)


def test_a_restored_network_predicts_as_the_fitted_one():
    rng = np.random.default_rng(5)
    X, y = rng.normal(size=(30, 3)), rng.normal(size=(30, 3))
    fitted = RBFNetworkRegressor(spread=0.8, goal=1e-3).fit(X, y)
    again = restore(0.8, 1e-3, fitted.centers_, fitted.weights_, fitted.intercept_)
    np.testing.assert_allclose(again.predict(X), fitted.predict(X))


def test_a_network_the_bias_alone_satisfies_has_no_units_and_restores():
    # Every target the same toy: the bias meets any goal, so growth adds no unit (it happened
    # with a 1 s extraction delay, heads not yet turned). Its saved parts are (0, 3) arrays.
    X = np.random.default_rng(6).normal(size=(8, 3))
    y = np.tile([0.1, 0.25, 0.5], (8, 1))
    fitted = RBFNetworkRegressor(spread=0.8, goal=1e-3).fit(X, y)
    assert fitted.centers_.shape == (0, 3)
    again = restore(0.8, 1e-3, fitted.centers_, fitted.weights_.reshape(0, 3), fitted.intercept_)
    np.testing.assert_allclose(again.predict(X), y)


def test_the_goal_path_on_given_distances_is_the_same_to_the_bit():
    # Cross-validation hands over the distances it computed once for every spread: the same
    # networks, and their predictions from distances the same as from inputs.
    rng = np.random.default_rng(7)
    X, y = rng.normal(size=(70, 3)), rng.normal(size=(70, 3))
    goals = (0.0, 1e-3, 1e-2, 0.3, 0.31)
    given = fit_goal_path(X, y, 0.6, goals, squared=squared_distances(X, X))
    for network, plain in zip(given, fit_goal_path(X, y, 0.6, goals), strict=True):
        for name in ("centers_", "unit_rows_", "weights_", "intercept_"):
            assert np.array_equal(getattr(network, name), getattr(plain, name)), name
        assert network.training_mse_ == plain.training_mse_ and network.goal == plain.goal
        fresh = rng.normal(size=(20, 3))
        assert np.array_equal(network.predict_at(squared_distances(fresh, X[network.unit_rows_])),
                              plain.predict(fresh))
        assert np.array_equal(network.centers_, X[network.unit_rows_])


def test_squared_distances_of_a_block_are_the_block_of_the_squared_distances():
    rng = np.random.default_rng(8)
    X = rng.normal(size=(40, 3))
    rows, columns = rng.permutation(40)[:15], rng.permutation(40)[:25]
    block = squared_distances(X, X)[np.ix_(rows, columns)]
    assert np.array_equal(block, squared_distances(X[rows], X[columns]))
