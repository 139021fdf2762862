"""What the section modules share: ``bounded``, a dataclass field with bounds checked on load,
and ``INT64``, the range every int key must fit besides its own bounds."""

from __future__ import annotations

from dataclasses import field
from typing import Any


def bounded(*, ge: float | None = None, gt: float | None = None, le: float | None = None,
            lt: float | None = None, length: int | None = None, min_length: int | None = None,
            **kwargs: Any) -> Any:
    """A dataclass field with bounds (checked on load) for numbers or each item of a list."""
    bounds = {"ge": ge, "gt": gt, "le": le, "lt": lt, "length": length, "min_length": min_length}
    return field(metadata={k: v for k, v in bounds.items() if v is not None}, **kwargs)


INT64 = (-2**63, 2**63 - 1)
