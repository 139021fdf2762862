"""jattn video at ci size: the film decodes to the episode's frames, the replay is the recorded
episode, bad choices and a replay that differs are refused; --gui without a display is refused."""

import dataclasses

import cv2
import numpy as np
import pytest

from jattn.artifacts.kinds import HEADPOSE, RBFN, REACH_MODEL
from jattn.cli import main
from jattn.config import load_config
from jattn.core.errors import InputError
from jattn.figures import video
from jattn.robot.face import FaceTracker
from tests.conftest import CI_CONFIG
from tests.stages.conftest import CI


def _decode(path) -> list[np.ndarray]:
    capture = cv2.VideoCapture(str(path))
    frames = []
    while True:
        ok, frame = capture.read()
        if not ok:
            return frames
        frames.append(frame)


def _headpose(run_dir):
    return HEADPOSE.load(run_dir)


def _second_subjects_last_episode(arrays) -> int:
    """An episode of the second caregiver, reached past the first one's whole session."""
    return int(np.flatnonzero(arrays["subject"] == 1)[-1])


def test_an_episode_is_filmed_frame_for_frame_from_its_replay(own_run):
    arrays = _headpose(own_run).arrays
    k = _second_subjects_last_episode(arrays)
    assert main(["video", *CI, "--episode", str(k), "--gif", "--still", "0.5"]) == 0
    name = str(arrays["subject_names"][1])
    path = own_run / "videos" / f"{name}_episode{k}.mp4"
    frames = _decode(path)
    # One frame per 10 Hz frame of the recorded episode, at the composed size.
    assert len(frames) == arrays["frame_start"][k + 1] - arrays["frame_start"][k]
    config = load_config(CI_CONFIG)
    eyes_px = config.world.camera.width_px * config.render.height_px // (2 * config.world.camera.height_px)
    width = (config.render.width_px + eyes_px) // 2 * 2
    height = (video.draw.CAPTION_HEIGHT_PX + config.render.height_px + video.draw.STRIP_HEIGHT_PX) // 2 * 2
    assert frames[0].shape == (height, width, 3)
    ok, gif = cv2.imreadanimation(str(path.with_suffix(".gif")))
    assert ok and len(gif.frames) == len(frames)
    assert cv2.imread(str(path.with_suffix(".png"))).shape == frames[0].shape
    assert not list((own_run / "videos").glob(".*partial*")), "no partial file is left behind"


def test_the_closed_loop_trial_follows_the_episode_and_a_film_is_the_same_alone(own_run):
    arrays = _headpose(own_run).arrays
    config = load_config(CI_CONFIG)
    # The first two of the default's films (one caregiver per style): k is filmed after j.
    j, k = video.episodes_to_film(arrays, list(config.world.toys), None, None, None)[:2]
    assert arrays["subject"][j] != arrays["subject"][k]
    out = own_run / "videos" / "loop.mp4"
    assert main(["video", *CI, "--episode", str(k), "--closed-loop", "--out", str(out)]) == 0
    episode_frames = arrays["frame_start"][k + 1] - arrays["frame_start"][k]
    # She turns after the onset; Nico watches until her head settles (or gives up), then points.
    assert len(_decode(out)) > episode_frames + config.evaluate.closed_loop_onset_s * 10
    # Filmed after another caregiver's episode and closed-loop trial, the film is the same:
    # nothing carries over.
    headpose, reach = _headpose(own_run), REACH_MODEL.load(own_run)
    rbfn = RBFN.load(own_run)
    video.film(config, own_run, headpose, reach, rbfn, [j, k], None, False)
    name = str(arrays["subject_names"][arrays["subject"][k]])
    assert (own_run / "videos" / f"{name}_episode{k}.mp4").read_bytes() == out.read_bytes()


def test_a_replay_that_differs_from_the_record_is_refused_and_nothing_written(own_run, monkeypatch, capsys):
    track = FaceTracker.track
    monkeypatch.setattr(FaceTracker, "track", lambda self: track(self) + 1e-12)
    out = own_run / "videos" / "differs.mp4"
    assert main(["video", *CI, "--episode", "0", "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "does not replay as it was recorded" in err[0]
    assert not out.exists() and not list(out.parent.glob(".differs*"))


@pytest.mark.parametrize(("args", "expect"), [
    (["--episode", "100000"], "--episode 100000"),
    (["--subject", "Z"], "--subject 'Z'"),
    (["--toy", "XX"], "--toy 'XX'"),
    (["--out", "one.mp4"], "--out names one file"),  # the default films one episode per style
])
def test_bad_choices_are_refused(own_run, capsys, args, expect):
    assert main(["video", *CI, *args]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: ") and expect in err[0]


def test_by_default_one_episode_per_caregiver_style_the_one_fig4_shows(run_dir):
    arrays = _headpose(run_dir).arrays
    chosen = video.episodes_to_film(arrays, list(load_config(CI_CONFIG).world.toys), None, None, None)
    styles = [str(arrays["subject_style"][arrays["subject"][k]]) for k in chosen]
    assert sorted(styles) == sorted(set(arrays["subject_style"].tolist()))
    for k in chosen:  # her episode whose true delay is nearest her median
        mine = arrays["subject"] == arrays["subject"][k]
        median = np.median(arrays["delay_true_s"][mine])
        assert np.abs(arrays["delay_true_s"][k] - median) == np.abs(arrays["delay_true_s"][mine] - median).min()


def test_runs_that_cannot_be_replayed_are_refused(run_dir):
    config = load_config(CI_CONFIG)
    headpose, reach = _headpose(run_dir), REACH_MODEL.load(run_dir)
    modelled = dataclasses.replace(config.collect, perception="statistical")
    statistical = dataclasses.replace(config, collect=modelled)
    with pytest.raises(InputError, match="drawn from a model"):
        video.film(statistical, run_dir, headpose, reach, None, [0], None, False)
    imported = dataclasses.replace(headpose, meta={**headpose.meta, "metrics": {"source": "file"}})
    with pytest.raises(InputError, match="imported from a file"):
        video.film(config, run_dir, imported, reach, None, [0], None, False)


@pytest.mark.parametrize("command", ["babble", "point", "collect-headpose", "video"])
def test_gui_without_a_display_is_refused_before_anything_runs(capsys, in_tmp, monkeypatch, command):
    monkeypatch.delenv("DISPLAY", raising=False)
    assert main([command, "--gui", "--config", str(CI_CONFIG)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: --gui: no display")
    assert not (in_tmp / "runs").exists()
