"""Forward models of the arm, joint angles (6, rad) -> hand position (3, m, robot frame).

Network families, each with an analytic Jacobian (3 x 6):

- ``RBFNet``: Gaussian units centred on the training poses, a linear output layer
  solved by ridge regression (Sun & Scassellati's reaching work used an RBF net);
  one width for all joints, chosen with the ridge from a grid;
- ``EvidenceRBFNet``: the same network with one width per joint, widths and ridge
  set by the marginal likelihood (it is stored as an ``RBFNet``);
- ``MLPNet``: one tanh hidden layer trained by L-BFGS on squared error + L2.

Inputs are scaled to [-1, 1] over the babbling ranges, outputs standardised;
both scalings are folded into ``jacobian``. A model is stored as plain arrays
(``to_arrays`` / ``model_from_arrays``) so artifacts stay pickle-free.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize


@dataclass(frozen=True)
class Scaling:
    """x_scaled = (x - offset) / scale, per column."""

    offset: np.ndarray
    scale: np.ndarray

    @classmethod
    def fit_range(cls, lower: np.ndarray, upper: np.ndarray) -> Scaling:
        return cls(offset=(upper + lower) / 2, scale=(upper - lower) / 2)

    @classmethod
    def fit_standard(cls, values: np.ndarray) -> Scaling:
        return cls(offset=values.mean(axis=0), scale=np.maximum(values.std(axis=0), 1e-12))

    def apply(self, values: np.ndarray) -> np.ndarray:
        return (values - self.offset) / self.scale

    def invert(self, scaled: np.ndarray) -> np.ndarray:
        return scaled * self.scale + self.offset


class RBFNet:
    """Gaussian RBF network: f(x) = sum_k w_k exp(-sum_j (x_j - c_kj)^2 / (2 s_j^2)) + b, x scaled.

    ``width`` is one width for every joint, or one per joint (6,).
    """

    kind = "rbf"

    def __init__(self, width: float | np.ndarray, ridge: float):
        self.width, self.ridge = np.asarray(width, dtype=float), float(ridge)

    def fit(self, joint_angles: np.ndarray, hand_m: np.ndarray, input_scaling: Scaling,
            rng: np.random.Generator | None = None) -> RBFNet:
        self.input_scaling = input_scaling
        self.output_scaling = Scaling.fit_standard(hand_m)
        self.centres = input_scaling.apply(joint_angles)
        design = self._design(self.centres)
        targets = self.output_scaling.apply(hand_m)
        gram = design.T @ design + self.ridge * np.eye(design.shape[1])
        self.weights = np.linalg.solve(gram, design.T @ targets)
        return self

    def _activations(self, scaled: np.ndarray) -> np.ndarray:
        squared = (((scaled[:, None, :] - self.centres[None, :, :]) / self.width) ** 2).sum(axis=2)
        return np.exp(-squared / 2)

    def _design(self, scaled: np.ndarray) -> np.ndarray:
        return np.hstack([self._activations(scaled), np.ones((len(scaled), 1))])

    def predict(self, joint_angles: np.ndarray) -> np.ndarray:
        scaled = self.input_scaling.apply(np.atleast_2d(joint_angles))
        return self.output_scaling.invert(self._design(scaled) @ self.weights)

    def jacobian(self, joint_angles: np.ndarray) -> np.ndarray:
        """d hand / d theta (3, 6) at one pose."""
        scaled = self.input_scaling.apply(np.asarray(joint_angles, dtype=float)[None, :])
        phi = self._activations(scaled)[0]  # (K,)
        # d phi_k / d x_j = -phi_k (x_j - c_kj) / s_j^2, in scaled units.
        dphi = -(phi[:, None] * (scaled[0][None, :] - self.centres)) / self.width**2  # (K, 6)
        scaled_jacobian = self.weights[:-1].T @ dphi  # (3, 6)
        return self.output_scaling.scale[:, None] * scaled_jacobian / self.input_scaling.scale[None, :]

    def to_arrays(self) -> dict[str, np.ndarray]:
        return {"kind": np.array(RBFNet.kind), "width": self.width,
                "ridge": np.array(self.ridge), "centres": self.centres, "weights": self.weights,
                **_scaling_arrays(self.input_scaling, self.output_scaling)}

    @classmethod
    def from_arrays(cls, arrays: dict[str, np.ndarray]) -> RBFNet:
        model = RBFNet(arrays["width"], float(arrays["ridge"]))
        model.centres, model.weights = arrays["centres"], arrays["weights"]
        model.input_scaling, model.output_scaling = _scalings(arrays)
        return model


class EvidenceRBFNet(RBFNet):
    """The RBF network with one width per joint, widths and ridge chosen by the evidence.

    A Gaussian RBF network with a unit on every sample and a ridge-solved output layer is
    the posterior mean of a Gaussian process with a squared-exponential kernel, so its free
    parameters can be set by maximising the marginal likelihood of the (standardised)
    outputs (type-II maximum likelihood, Rasmussen & Williams 2006, ch. 5) rather than by a
    grid: one width per joint ("automatic relevance determination", MacKay 1994; Neal 1996),
    a signal scale and a noise level. Joints that barely move the hand (the wrists) get wide
    units; those that move it most get narrow ones. The result is an ordinary ``RBFNet``
    (saved and reloaded as one): weights = signal scale x the GP's dual coefficients, no bias.
    """

    kind = "rbf_ard"

    def __init__(self, restarts: int = 2, width_bounds: tuple[float, float] = (0.05, 100.0)):
        super().__init__(1.0, 0.0)
        self.restarts, self.width_bounds = int(restarts), width_bounds

    def fit(self, joint_angles: np.ndarray, hand_m: np.ndarray, input_scaling: Scaling,
            rng: np.random.Generator | None = None) -> EvidenceRBFNet:
        from sklearn.exceptions import ConvergenceWarning
        from sklearn.gaussian_process import GaussianProcessRegressor
        from sklearn.gaussian_process.kernels import RBF, ConstantKernel, WhiteKernel

        rng = rng if rng is not None else np.random.default_rng(0)
        self.input_scaling = input_scaling
        self.output_scaling = Scaling.fit_standard(hand_m)
        self.centres = input_scaling.apply(joint_angles)
        kernel = (ConstantKernel(1.0, (1e-2, 1e2))
                  * RBF(np.ones(self.centres.shape[1]), length_scale_bounds=self.width_bounds)
                  + WhiteKernel(1e-4, noise_level_bounds=(1e-10, 1e-1)))
        process = GaussianProcessRegressor(kernel, n_restarts_optimizer=self.restarts,
                                           random_state=int(rng.integers(2**31)))
        with warnings.catch_warnings():
            # A width at its upper bound says that joint hardly moves the hand: an answer.
            warnings.simplefilter("ignore", ConvergenceWarning)
            process.fit(self.centres, self.output_scaling.apply(hand_m))
        signal, shape = process.kernel_.k1.k1.constant_value, process.kernel_.k1.k2
        self.width = np.asarray(shape.length_scale, dtype=float)
        self.ridge = float(process.kernel_.k2.noise_level / signal)
        self.weights = np.vstack([signal * process.alpha_, np.zeros((1, hand_m.shape[1]))])
        return self


class MLPNet:
    """One-hidden-layer tanh network: f(x) = W2 tanh(W1 x + b1) + b2, x scaled."""

    kind = "mlp"

    def __init__(self, hidden: int, l2: float, restarts: int = 2, max_iterations: int = 3000):
        self.hidden, self.l2 = int(hidden), float(l2)
        self.restarts, self.max_iterations = int(restarts), int(max_iterations)

    def fit(self, joint_angles: np.ndarray, hand_m: np.ndarray, input_scaling: Scaling,
            rng: np.random.Generator | None = None) -> MLPNet:
        rng = rng if rng is not None else np.random.default_rng(0)
        self.input_scaling = input_scaling
        self.output_scaling = Scaling.fit_standard(hand_m)
        x, y = input_scaling.apply(joint_angles), self.output_scaling.apply(hand_m)
        n_in, n_out = x.shape[1], y.shape[1]
        best = None
        for _ in range(self.restarts):
            start = np.concatenate([
                rng.normal(0, 1 / np.sqrt(n_in), self.hidden * n_in), np.zeros(self.hidden),
                rng.normal(0, 1 / np.sqrt(self.hidden), n_out * self.hidden), np.zeros(n_out)])
            result = minimize(self._loss, start, args=(x, y), jac=True, method="L-BFGS-B",
                              options={"maxiter": self.max_iterations})
            if best is None or result.fun < best.fun:
                best = result
        self._unpack(best.x, n_in, n_out)
        return self

    def _unpack(self, params: np.ndarray, n_in: int, n_out: int) -> None:
        h = self.hidden
        self.w1 = params[:h * n_in].reshape(h, n_in)
        self.b1 = params[h * n_in:h * n_in + h]
        self.w2 = params[h * n_in + h:h * n_in + h + n_out * h].reshape(n_out, h)
        self.b2 = params[h * n_in + h + n_out * h:]

    def _loss(self, params: np.ndarray, x: np.ndarray, y: np.ndarray) -> tuple[float, np.ndarray]:
        self._unpack(params, x.shape[1], y.shape[1])
        hidden = np.tanh(x @ self.w1.T + self.b1)
        residual = hidden @ self.w2.T + self.b2 - y
        n = len(x)
        loss = 0.5 * (residual**2).sum() / n + 0.5 * self.l2 * ((self.w1**2).sum() + (self.w2**2).sum())
        d_out = residual / n
        g_w2 = d_out.T @ hidden + self.l2 * self.w2
        g_b2 = d_out.sum(axis=0)
        d_hidden = (d_out @ self.w2) * (1 - hidden**2)
        g_w1 = d_hidden.T @ x + self.l2 * self.w1
        g_b1 = d_hidden.sum(axis=0)
        return float(loss), np.concatenate([g_w1.ravel(), g_b1, g_w2.ravel(), g_b2])

    def predict(self, joint_angles: np.ndarray) -> np.ndarray:
        x = self.input_scaling.apply(np.atleast_2d(joint_angles))
        return self.output_scaling.invert(np.tanh(x @ self.w1.T + self.b1) @ self.w2.T + self.b2)

    def jacobian(self, joint_angles: np.ndarray) -> np.ndarray:
        """d hand / d theta (3, 6) at one pose: W2 diag(1 - h^2) W1, with the scalings."""
        x = self.input_scaling.apply(np.asarray(joint_angles, dtype=float))
        hidden = np.tanh(self.w1 @ x + self.b1)
        scaled_jacobian = self.w2 @ ((1 - hidden**2)[:, None] * self.w1)
        return self.output_scaling.scale[:, None] * scaled_jacobian / self.input_scaling.scale[None, :]

    def to_arrays(self) -> dict[str, np.ndarray]:
        return {"kind": np.array(self.kind), "hidden": np.array(self.hidden),
                "l2": np.array(self.l2), "w1": self.w1, "b1": self.b1, "w2": self.w2, "b2": self.b2,
                **_scaling_arrays(self.input_scaling, self.output_scaling)}

    @classmethod
    def from_arrays(cls, arrays: dict[str, np.ndarray]) -> MLPNet:
        model = cls(int(arrays["hidden"]), float(arrays["l2"]))
        model.w1, model.b1, model.w2, model.b2 = (arrays[k] for k in ("w1", "b1", "w2", "b2"))
        model.input_scaling, model.output_scaling = _scalings(arrays)
        return model


ForwardModel = RBFNet | MLPNet
FAMILIES = {"rbf": RBFNet, "mlp": MLPNet}  # how each is stored (an EvidenceRBFNet is an RBFNet)


def model_from_arrays(arrays: dict[str, np.ndarray]) -> ForwardModel:
    """Rebuild a forward model from ``to_arrays`` output (keys may carry a ``model_`` prefix)."""
    plain = {k.removeprefix("model_"): v for k, v in arrays.items() if k.startswith("model_")}
    plain = plain or arrays
    return FAMILIES[str(plain["kind"])].from_arrays(plain)


def finite_difference_jacobian(model: ForwardModel, joint_angles: np.ndarray,
                               step_rad: float = 1e-6) -> np.ndarray:
    """Central-difference Jacobian of the model itself (3, 6), to check ``jacobian``."""
    columns = []
    for index in range(len(joint_angles)):
        delta = np.zeros(len(joint_angles))
        delta[index] = step_rad
        columns.append((model.predict(joint_angles + delta)[0] - model.predict(joint_angles - delta)[0])
                       / (2 * step_rad))
    return np.stack(columns, axis=1)


def _scaling_arrays(inputs: Scaling, outputs: Scaling) -> dict[str, np.ndarray]:
    return {"input_offset": inputs.offset, "input_scale": inputs.scale,
            "output_offset": outputs.offset, "output_scale": outputs.scale}


def _scalings(arrays: dict[str, np.ndarray]) -> tuple[Scaling, Scaling]:
    return (Scaling(arrays["input_offset"], arrays["input_scale"]),
            Scaling(arrays["output_offset"], arrays["output_scale"]))
