"""Gaussian-process emulators of the simulator's summaries, and the implausibility of a world.

History matching (Craig et al. 1997; Vernon, Goldstein & Bower 2010, Bayesian Analysis 5(4)):
for each of the paper's numbers z, an emulator gives the simulator's expected summary at a world
x, E[f(x)], and its uncertainty there, Var_em(x). A world is implausible where

    I(x) = |z - E[f(x)]| / sqrt(Var_em(x) + Var_obs + Var_run)

exceeds a cutoff (3: Pukelsheim's three-sigma rule, which holds for any unimodal distribution)
for any of the numbers. ``Var_obs`` is the paper's own sampling error at its sample size;
``Var_run`` the spread of one run of the simulator about its expectation at a world (what seeds
give: the paper's experiment was one run), fitted by the emulator's white-noise term from the
seeds at each design point. No model discrepancy term is added: the question is whether the
simulator can give the paper's numbers, not how far it may be trusted away from them.

Each emulator is scikit-learn's ``GaussianProcessRegressor`` on the parameters scaled to [0, 1]:
a constant times an anisotropic squared-exponential kernel plus white noise, its
hyperparameters by maximum marginal likelihood with a fixed restart seed, so that the same
runs give the same emulator.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np


@dataclass
class Emulator:
    """One summary's emulator: ``predict`` gives the expected summary and its variance (the
    emulator's own, not a run's); ``run_var`` is a run's variance about that expectation."""

    model: object
    run_var: float

    def predict(self, unit: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        mean, sd = self.model.predict(np.atleast_2d(unit), return_std=True)
        return mean, np.maximum(sd ** 2 - self.run_var, 1e-12)

    @property
    def length_scales(self) -> np.ndarray:
        return np.atleast_1d(self.model.kernel_.k1.k2.length_scale)


def fit(unit: np.ndarray, values: np.ndarray, restarts: int = 3) -> Emulator:
    """An emulator of ``values`` (one per run; several runs at a design point are seeds) at the
    design points ``unit`` (runs x parameters, in [0, 1])."""
    from sklearn.exceptions import ConvergenceWarning
    from sklearn.gaussian_process import GaussianProcessRegressor
    from sklearn.gaussian_process.kernels import RBF, ConstantKernel, WhiteKernel

    keep = np.isfinite(values)
    dims = unit.shape[1]
    kernel = (ConstantKernel(1.0, (1e-3, 1e3)) * RBF(np.full(dims, 0.5), (0.05, 20.0))
              + WhiteKernel(0.1, (1e-6, 1.0)))
    model = GaussianProcessRegressor(kernel, normalize_y=True, n_restarts_optimizer=restarts, random_state=0)
    with warnings.catch_warnings():
        # A length scale at its upper bound is a parameter the summary does not depend on: a
        # finding (calibration.yaml's length scales), not a failure.
        warnings.simplefilter("ignore", ConvergenceWarning)
        model.fit(unit[keep], values[keep])
    # normalize_y scales the kernel by the values' variance: the white term's variance in
    # the values' own units.
    run_var = float(model.kernel_.k2.noise_level) * (float(np.var(values[keep])) or 1.0)
    return Emulator(model, run_var)


def implausibility(emulator: Emulator, unit: np.ndarray, paper: float, paper_sd: float) -> np.ndarray:
    """I(x) at each row of ``unit``."""
    mean, em_var = emulator.predict(unit)
    return np.abs(paper - mean) / np.sqrt(em_var + paper_sd ** 2 + emulator.run_var)
