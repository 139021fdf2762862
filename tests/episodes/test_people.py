import numpy as np

from jattn.episodes.people import People

TOYS_M = np.array([[-0.25, 0.21, 0.35], [0.0, 0.21, 0.35], [0.25, 0.21, 0.75]])


def _people() -> People:
    return People([], np.zeros((1, 3)), np.zeros((1, 3)), [], TOYS_M, TOYS_M + 0.01, np.array([0.0, 0.0, 0.05]))


def test_toy_directions_are_unit_vectors_from_the_eyes_for_one_layout_or_a_layout_per_event():
    people = _people()
    survey = people.toy_directions()
    offsets = TOYS_M + 0.01 - [0.0, 0.0, 0.05]
    expected = offsets / np.linalg.norm(offsets, axis=1)[:, None]
    np.testing.assert_allclose(survey, expected)
    layouts = np.stack([TOYS_M, TOYS_M[::-1], TOYS_M * 1.5])  # (events, K, 3)
    per_event = people.toy_directions(layouts)
    assert per_event.shape == (3, 3, 3)
    np.testing.assert_allclose(np.linalg.norm(per_event, axis=-1), 1.0)
    for event, layout in enumerate(layouts):
        np.testing.assert_allclose(per_event[event], people.toy_directions(layout))
