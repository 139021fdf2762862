"""A radial-basis-function network grown like MATLAB's ``newrb``, as a scikit-learn regressor.

Gaussian units phi(x) = exp(-(b |x - c|)^2) with bias b = sqrt(ln 2) / spread, so a
unit answers 0.5 at distance ``spread`` from its centre (DESIGN §7). Training
starts from the output bias alone and, round by round, adds as a centre the
training input whose unit most reduces the squared error -- found by orthogonal
least squares (Chen, Cowan & Grant 1991) over all remaining candidates -- until
the mean squared error is at most ``goal`` or ``max_units`` units are in. The
linear output layer is then solved by least squares on the chosen units.
"""

from __future__ import annotations

import numpy as np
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
        X, y = validate_data(self, X, y, multi_output=True, y_numeric=True)
        if not self.spread > 0:
            raise ValueError(f"spread must be > 0, got {self.spread}")
        if self.max_units is not None and self.max_units < 0:
            raise ValueError(f"max_units must be >= 0, got {self.max_units}")
        self._single_output = y.ndim == 1
        targets = y.reshape(len(y), -1).astype(float)
        candidates = self._activations(X, X)  # (n_samples, n_candidates)
        limit = len(X) if self.max_units is None else min(self.max_units, len(X))
        chosen = _orthogonal_least_squares(candidates, targets, self.goal, limit)
        self.centers_ = X[chosen["units"]].copy()
        self.training_mse_ = chosen["mse"]
        design = np.hstack([candidates[:, chosen["units"]], np.ones((len(X), 1))])
        solution, *_ = np.linalg.lstsq(design, targets, rcond=None)
        self.weights_, self.intercept_ = solution[:-1], solution[-1]
        return self

    def predict(self, X):
        check_is_fitted(self)
        X = validate_data(self, X, reset=False)
        output = self._activations(X, self.centers_) @ self.weights_ + self.intercept_
        return output[:, 0] if self._single_output else output

    def _activations(self, X: np.ndarray, centers: np.ndarray) -> np.ndarray:
        bias = np.sqrt(np.log(2.0)) / self.spread
        squared = ((X[:, None, :] - centers[None, :, :]) ** 2).sum(axis=2)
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
        remaining = remaining - np.outer(q, q @ remaining)
        mse.append(float(np.mean(residual**2)))
    return {"units": units, "mse": mse}
