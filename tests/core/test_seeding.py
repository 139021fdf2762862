import numpy as np
import pytest

from jattn.core.seeding import generator


def test_same_seed_and_purpose_repeat():
    assert np.array_equal(generator(3, "babble").random(5), generator(3, "babble").random(5))


def test_purposes_and_seeds_differ():
    base = generator(3, "babble").random(5)
    assert not np.array_equal(base, generator(3, "point").random(5))
    assert not np.array_equal(base, generator(4, "babble").random(5))


def test_negative_seed_refused():
    with pytest.raises(ValueError):
        generator(-1, "babble")
