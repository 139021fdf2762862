"""A radial-basis-function network grown like MATLAB's ``newrb``, as a scikit-learn regressor.

Gaussian units phi(x) = exp(-(b |x - c|)^2) with bias b = sqrt(ln 2) / spread, so a
unit answers 0.5 at distance ``spread`` from its centre (docs/design.md §6). Training
starts from the output bias alone and, round by round, adds as a centre the
training input whose unit most reduces the squared error -- found by orthogonal
least squares (Chen, Cowan & Grant 1991) over all remaining candidates -- until
the mean squared error is at most ``goal`` or ``max_units`` units are in. The
linear output layer is then solved by least squares on the chosen units.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
from sklearn.base import BaseEstimator, RegressorMixin
from sklearn.utils.validation import check_is_fitted, validate_data


class RBFNetworkRegressor(RegressorMixin, BaseEstimator):
    """newrb-style RBF network.

    Parameters
    ----------
    spread : float, default=1.0
        Distance (input units) at which a unit's response falls to 0.5.
    goal : float, default=0.0
        Stop growing once the training mean squared error is at most this.
    max_units : int or None, default=None
        Most units to add (None: as many as training samples).

    Attributes
    ----------
    centers_ : ndarray of shape (n_units, n_features)
    unit_rows_ : ndarray of shape (n_units,)
        The training rows that are the centres.
    weights_ : ndarray of shape (n_units, n_outputs)
    intercept_ : ndarray of shape (n_outputs,)
    training_mse_ : list of float
        Training MSE after each round (the bias alone first).
    n_features_in_ : int

    References
    ----------
    S. Chen, C. F. N. Cowan and P. M. Grant, "Orthogonal least squares learning algorithm
    for radial basis function networks", IEEE Trans. Neural Networks 2(2), 1991.

    Examples
    --------
    >>> import numpy as np
    >>> X = np.linspace(0, 1, 20)[:, None]
    >>> net = RBFNetworkRegressor(spread=0.2, goal=1e-6).fit(X, np.sin(6 * X[:, 0]))
    >>> bool(np.abs(net.predict(X) - np.sin(6 * X[:, 0])).max() < 0.01)
    True
    """

    def __init__(self, spread: float = 1.0, goal: float = 0.0, max_units: int | None = None):
        self.spread = spread
        self.goal = goal
        self.max_units = max_units

    def fit(self, X, y):
        X, targets = self._validate(X, y)
        candidates = self._activations(X, X)  # (n_samples, n_candidates)
        path = _orthogonal_least_squares(candidates, targets, self.goal, self._limit(len(X)))
        return self._solve(X, targets, candidates, path["units"], path["mse"])

    def _validate(self, X, y) -> tuple[np.ndarray, np.ndarray]:
        X, y = validate_data(self, X, y, multi_output=True, y_numeric=True)
        if not self.spread > 0:
            raise ValueError(f"spread must be > 0, got {self.spread}")
        if self.max_units is not None and self.max_units < 0:
            raise ValueError(f"max_units must be >= 0, got {self.max_units}")
        self._single_output = y.ndim == 1
        return X, y.reshape(len(y), -1).astype(float)

    def _limit(self, samples: int) -> int:
        return samples if self.max_units is None else min(self.max_units, samples)

    def _solve(self, X: np.ndarray, targets: np.ndarray, candidates: np.ndarray, units: list[int],
               mse: list[float], layer: tuple[np.ndarray, np.ndarray] | None = None) -> RBFNetworkRegressor:
        """Set the fitted state: the chosen centres and the output layer by least squares (``layer``
        when already solved for these units)."""
        self.centers_ = X[units].copy()
        self.unit_rows_ = np.array(units, dtype=int)  # the training rows that are its centres
        self.training_mse_ = list(mse)
        self.weights_, self.intercept_ = layer or _output_layer(candidates, targets, units)
        return self

    def predict(self, X):
        check_is_fitted(self)
        X = validate_data(self, X, reset=False)
        return self.predict_at(squared_distances(X, self.centers_))

    def predict_at(self, squared: np.ndarray) -> np.ndarray:
        """``predict`` for inputs given by their squared distances (n, n_units) to ``centers_``:
        cross-validation has them at hand for every spread and goal (no input validation)."""
        output = self._response(squared) @ self.weights_ + self.intercept_
        return output[:, 0] if self._single_output else output

    def _activations(self, X: np.ndarray, centers: np.ndarray) -> np.ndarray:
        return self._response(squared_distances(X, centers))

    def _response(self, squared: np.ndarray) -> np.ndarray:
        bias = np.sqrt(np.log(2.0)) / self.spread
        return np.exp(-(bias**2) * squared)

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        tags.target_tags.multi_output = True
        return tags


def _orthogonal_least_squares(candidates: np.ndarray, targets: np.ndarray, goal: float,
                              limit: int) -> dict:
    """Greedy forward selection of candidate columns by error reduction, after a bias column."""
    n = len(targets)
    basis = [np.ones(n) / np.sqrt(n)]  # orthonormal columns chosen so far: the bias first
    residual = targets - basis[0][:, None] * (basis[0] @ targets)
    mse = [float(np.mean(residual**2))]
    remaining = candidates - np.outer(basis[0], basis[0] @ candidates)
    units: list[int] = []
    while len(units) < limit and mse[-1] > goal:
        norms = np.einsum("ij,ij->j", remaining, remaining)
        usable = norms > 1e-10 * n
        usable[units] = False
        if not usable.any():
            break
        gains = np.where(usable, ((remaining.T @ residual) ** 2).sum(axis=1) / np.where(usable, norms, 1),
                         -np.inf)
        best = int(np.argmax(gains))
        q = remaining[:, best] / np.sqrt(norms[best])
        units.append(best)
        residual = residual - np.outer(q, q @ residual)
        remaining -= np.outer(q, q @ remaining)  # in place: the same values, one (n, n) array fewer
        mse.append(float(np.mean(residual**2)))
    return {"units": units, "mse": mse}


def squared_distances(X: np.ndarray, centers: np.ndarray) -> np.ndarray:
    """(n, m) squared Euclidean distances from each row of ``X`` (n, d) to each of ``centers`` (m, d).
    Each entry is computed on its own, so a block of a larger matrix equals the smaller matrix."""
    return ((X[:, None, :] - centers[None, :, :]) ** 2).sum(axis=2)


def _output_layer(candidates: np.ndarray, targets: np.ndarray, units: list[int]
                  ) -> tuple[np.ndarray, np.ndarray]:
    """The output weights (units, outputs) and intercept (outputs,) by least squares on the chosen units."""
    design = np.hstack([candidates[:, units], np.ones((len(candidates), 1))])
    # QR with column pivoting (LAPACK gelsy): the minimum-norm solution as SVD's gelsd gives
    # it to ~1e-13, 2-3x faster at the sizes cross-validation fits hundreds of (400x100: 1.6 vs
    # 3.7 ms; 400x300: 5.0 vs 15.3 ms, one thread).
    solution, *_ = scipy.linalg.lstsq(design, targets, lapack_driver="gelsy", check_finite=False)
    return solution[:-1], solution[-1]


def fit_goal_path(X, y, spread: float, goals, max_units: int | None = None,
                  squared: np.ndarray | None = None) -> list[RBFNetworkRegressor]:
    """One fitted network per goal, as ``RBFNetworkRegressor(spread, goal).fit(X, y)`` would give,
    from a single growth: the units are added in the same order whatever the goal, and a goal
    only decides where growth stops, so each network is a prefix of the smallest goal's. Goals
    that stop at the same unit share one output layer (the same least squares).

    ``squared``: ``squared_distances(X, X)`` when already at hand (it does not depend on the
    spread, so cross-validation computes it once for every spread). The input is validated once."""
    goals = [float(goal) for goal in goals]
    grower = RBFNetworkRegressor(spread=spread, goal=min(goals), max_units=max_units)
    X, targets = grower._validate(X, y)
    candidates = grower._response(squared_distances(X, X) if squared is None else squared)
    path = _orthogonal_least_squares(candidates, targets, min(goals), grower._limit(len(X)))
    networks, layers = [], {}
    for goal in goals:
        reached = [k for k, value in enumerate(path["mse"]) if value <= goal]
        count = reached[0] if reached else len(path["units"])
        units = path["units"][:count]
        if count not in layers:
            layers[count] = _output_layer(candidates, targets, units)
        network = RBFNetworkRegressor(spread=spread, goal=goal, max_units=max_units)
        # What validating the same input would set.
        network.n_features_in_, network._single_output = grower.n_features_in_, grower._single_output
        networks.append(network._solve(X, targets, candidates, units, path["mse"][:count + 1], layers[count]))
    return networks


def restore(spread: float, goal: float, centers: np.ndarray, weights: np.ndarray,
            intercept: np.ndarray) -> RBFNetworkRegressor:
    """A fitted multi-output network from its saved parts (an artifact's arrays)."""
    network = RBFNetworkRegressor(spread=float(spread), goal=float(goal))
    network.centers_ = np.asarray(centers, dtype=float)
    network.intercept_ = np.asarray(intercept, dtype=float)
    # Shaped by the outputs, not -1: a network whose goal the bias alone met has no units.
    network.weights_ = np.asarray(weights, dtype=float).reshape(len(network.centers_), len(network.intercept_))
    network.training_mse_ = []
    network.n_features_in_ = network.centers_.shape[1]
    network._single_output = False
    return network
