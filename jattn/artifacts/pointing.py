"""Reading a ``pointing`` artifact: what each record's target was."""

from __future__ import annotations

import numpy as np

REACHABLE, TOY, FAR, GIVEN = 0, 1, 2, 3  # ``kind``: a reachable target, a toy, beyond reach, given


def given_targets(arrays: dict[str, np.ndarray]) -> np.ndarray:
    """Indices of the records for targets given on the command line."""
    return np.flatnonzero(arrays["kind"] == GIVEN)


def final_poses(arrays: dict[str, np.ndarray], records: np.ndarray) -> np.ndarray:
    """The joint angles (rad) each of these records' reach or point ended in."""
    return arrays["trajectory_joint_angles"][arrays["trajectory_start"][records + 1] - 1]
