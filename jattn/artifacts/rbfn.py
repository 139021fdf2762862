"""Reading an ``rbfn`` artifact: which network is which, and what each was trained on."""

from __future__ import annotations

import numpy as np

MIXED = "mixed"  # the network trained on samples drawn from every subject (Figs 6c, 7)


def training_rows(arrays: dict[str, np.ndarray], name: str) -> np.ndarray:
    """The headpose rows network ``name`` was trained on."""
    k = list(arrays["network_name"]).index(name)
    return arrays["train_rows"][arrays["train_start"][k]:arrays["train_start"][k + 1]]
