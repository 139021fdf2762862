"""The 2x2 control's labels where she chose the toy (episodes/robot_led.her_choice_after): beside a
point of Nico's, the same caregiver, timeline, response model, tracker and extraction; only who
chose the toy differs."""

from types import SimpleNamespace

import numpy as np

from jattn.config import CaregiverConfig, CollectConfig
from jattn.core.timing import FRAME_S
from jattn.episodes import robot_led
from jattn.world import subjects as behaviour

TOYS_M = np.array([(-0.2, 0.2, 0.4), (0.0, 0.2, 0.4), (0.2, 0.2, 0.4)])


def _point(start_s=1.5, complete_s=3.2, end_s=10.0, toy=1):
    times = np.arange(0.0, end_s + 1e-9, FRAME_S)
    tracked = np.tile([0.0, 0.0, -1.0], (len(times), 1))
    return robot_led.Episode(0, 0, toy, toy, TOYS_M[toy], True, times, tracked, tracked, start_s, complete_s,
                             complete_s + 2, 0.0, 0.0, 0.0, 0.0)


def test_her_choice_is_nicos_point_but_for_who_chose_the_toy(monkeypatch):
    calls = []

    def response(settings, subject, head_m, eyes_m, toy_m, toy, start_s, complete_s, end_s, rng):
        calls.append((settings, subject, tuple(head_m), tuple(eyes_m), tuple(toy_m), toy, start_s, complete_s,
                      end_s))
        times = np.arange(0.0, end_s + 1e-9, FRAME_S)
        turned = np.where(times[:, None] >= complete_s + 1.0, toy_m - head_m, eyes_m - head_m)
        return behaviour.Episode(times, turned / np.linalg.norm(turned, axis=1, keepdims=True), toy,
                                 1.0, 0.0, 0.0, 0.0, 0.0)

    monkeypatch.setattr(behaviour, "episode", response)
    caregiver, subject, collect = CaregiverConfig(), object(), CollectConfig(extraction_delay_s=2.0)
    audience = SimpleNamespace(subject=subject, head_m=np.array([0.0, -0.2, 1.0]), eyes_m=np.zeros(3))
    table = SimpleNamespace(true_m=TOYS_M, perceived_m=TOYS_M + 0.003)
    tracker = SimpleNamespace(observe=lambda truth, noise: truth + 0.0)  # perfect: only timing matters
    point = _point()
    toy, pose, label_m = robot_led.her_choice_after(point, audience, table, collect, caregiver,
                                                    np.random.default_rng(4), tracker, np.random.default_rng(5))
    (settings, whom, head, eyes, toy_m, attended, start_s, complete_s, end_s), = calls
    # Her response: the same caregiver and subject, the same timeline as Nico's point...
    assert settings is caregiver and whom is subject and head == tuple(audience.head_m)
    assert (start_s, complete_s, end_s) == (point.start_s, point.complete_s, point.times_s[-1])
    # ... to the toy she chose, read at the same delay after the arm stopped, labelled by the survey.
    assert attended == toy and toy_m == tuple(TOYS_M[toy])
    expected = (TOYS_M[toy] - audience.head_m) / np.linalg.norm(TOYS_M[toy] - audience.head_m)
    np.testing.assert_allclose(pose, expected)  # 2 s after the arm stops: her head is on her toy
    np.testing.assert_array_equal(label_m, table.perceived_m[toy])
    # Her choices are uniform over the table, drawn from her own stream.
    drawn = [robot_led.her_choice_after(point, audience, table, collect, caregiver, np.random.default_rng(seed),
                                        tracker, np.random.default_rng(0))[0] for seed in range(300)]
    assert set(drawn) == {0, 1, 2} and min(np.bincount(drawn)) > 70


def test_the_pose_is_read_as_nicos_points_read_it():
    tracked = np.full((50, 3), np.nan)
    tracked[21] = [0.0, 0.0, -1.0]  # the frame nearest 2.0 s is lost; the next one is tracked
    np.testing.assert_array_equal(robot_led.tracked_pose_at(tracked, 2.0), tracked[21])
    assert np.isnan(robot_led.tracked_pose_at(tracked, 4.0)).all()  # none within 0.2 s
