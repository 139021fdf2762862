"""The one way randomness enters jattn: a seed becomes per-purpose generators.

Every stage derives its generators from ``(seed, stage name)`` through
``numpy.random.SeedSequence``, so that stages are independent of each other and
of the order they run in, and nothing touches numpy's global RNG.
"""

from __future__ import annotations

import zlib

import numpy as np


def generator(seed: int, purpose: str) -> np.random.Generator:
    """A generator for one purpose (e.g. ``"babble"``) of a run seeded with ``seed``.

    The purpose string is hashed with CRC-32 (stable across Python runs, unlike
    ``hash``) into the SeedSequence's spawn key.
    """
    if seed < 0:
        raise ValueError(f"seed must be >= 0, got {seed}")
    key = zlib.crc32(purpose.encode("utf-8"))
    return np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed, spawn_key=(key,))))
