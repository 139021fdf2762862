"""jattn calibrate: the calibration file, the parameters' settings, the emulator's implausibility,
history matching on a known function, and the whole command on the sweep engine (locally and on
a Dask cluster)."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from jattn.calibration import emulator
from jattn.calibration.history import _spread
from jattn.calibration.spec import load_calibration
from jattn.cli import main
from tests.conftest import CI_CONFIG, ROOT

PAPER_CALIBRATION = ROOT / "configs" / "calibrations" / "doniec2006.yaml"

# The smallest pipeline that has a number to match: babbling and the reach model at the sweeps'
# test size, one invented knob that moves the reach model's error.
TINY = f"""name: tiny
config: {CI_CONFIG}
set: [babble.samples=12, "forward_model.families=[rbf]"]
seeds: [0, 1]
waves: [2, 1]
candidates: 200
stages: [babble, train-reach]
parameters:
  extended_share:
    range: [0.0, 0.5]
    key: babble.extended_share
    default: 0.25
    source: a test's range
targets:
  reach_model.cv_rmse_mm: {{paper: 30.0, error: mean, sd: 10.0, count: 25, source: a test's number}}
held_out:
  babble.hand_error_mm_median: {{paper: 5.0, error: mean, sd: 2.0, count: 25, source: a test's number}}
"""


def _file(tmp_path: Path, text: str = TINY, **replace: str) -> Path:
    for old, new in replace.items():
        assert old in text
        text = text.replace(old, new)
    path = tmp_path / "tiny_calibration.yaml"
    path.write_text(text)
    return path


def test_the_projects_calibration_file_loads_and_its_default_world_is_the_default_config():
    calibration = load_calibration(PAPER_CALIBRATION)
    assert [s.metric for s in calibration.held_out] == ["evaluation.cross_subject_accuracy",
                                                        "evaluation.mixed_misclassified"]
    base = calibration.base_config()
    defaults = {p.name: p.default for p in calibration.parameters}
    settings = calibration.settings(defaults, base)
    for dotted, value in settings.items():  # the defaults change nothing
        subject, key = dotted.split(".")[2:] if ".subjects." in dotted else (None, dotted.split(".")[-1])
        held = getattr(base.caregiver.subjects[subject], key) if subject else getattr(base.caregiver, key)
        assert np.allclose(value, held)


def test_settings_scale_shift_and_spread_the_subjects_values():
    calibration = load_calibration(PAPER_CALIBRATION)
    base = calibration.base_config()
    values = {p.name: p.default for p in calibration.parameters}
    values.update(seat_scale=2.0, head_share_spread=0.5, head_share_shift=0.1, latency_shift_s=-0.2)
    settings = calibration.settings(values, base)
    subjects = base.caregiver.subjects
    seat = np.array(subjects["P"].seat_offset_m)
    assert settings["caregiver.subjects.P.seat_offset_m"] == pytest.approx(2 * seat)
    shares = np.array([s.head_share for s in subjects.values()])
    expected = shares.mean() + 0.5 * (shares - shares.mean()) + 0.1
    assert [settings[f"caregiver.subjects.{n}.head_share"] for n in subjects] == pytest.approx(expected)
    assert settings["caregiver.subjects.L.latency_mean_s"] == pytest.approx(subjects["L"].latency_mean_s - 0.2)


def test_the_paper_sampling_errors():
    calibration = load_calibration(PAPER_CALIBRATION)
    errors = {s.metric: s.paper_sd for s in (*calibration.targets, *calibration.held_out)}
    assert errors["evaluation.same_subject_accuracy"] == pytest.approx(np.sqrt(0.95 * 0.05 / 100))
    assert errors["evaluation.mixed_misclassified"] == pytest.approx(np.sqrt(100 * 0.15 * 0.85))
    assert errors["headpose.delay_mean_s"] == pytest.approx(0.67 / np.sqrt(500))


@pytest.mark.parametrize(("old", "new", "said"), [
    ("range: [0.0, 0.5]", "range: [0.5, 0.0]", "extended_share: range: low 0.5 must be below high 0.0"),
    ("default: 0.25", "default: 0.9", "parameters.extended_share: default 0.9 lies outside its range"),
    ("    source: a test's range\n", "", "parameters.extended_share: source: say where the range comes from"),
    ("key: babble.extended_share", "key: babble.nope", "extended_share: babble.nope names no number"),
    ("error: mean, sd: 10.0", "error: mean", "cv_rmse_mm: error: mean needs the paper's sd"),
    ("waves: [2, 1]", "waves: [600, 1]", "waves: at least one wave, at most 1000 runs"),
    ("name: tiny", "name: ../x", "name '../x': one plain folder name under runs/"),
    ("stages: [babble, train-reach]", "stages: [babble, nope]", "stages: unknown stage 'nope'"),
])
def test_a_bad_calibration_file_is_one_line_naming_its_key(tmp_path, monkeypatch, capsys, old, new, said):
    monkeypatch.chdir(tmp_path)
    assert main(["calibrate", str(_file(tmp_path, **{old: new}))]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: ") and said in err[0], err
    assert not (tmp_path / "runs").exists()


def test_the_implausibility_of_a_known_function():
    # f(x) = 4x with runs' noise sd 0.1: the paper's 2.0 lies at x = 0.5; the region not ruled out
    # at cutoff 3 is |4x - 2| <= 3 sqrt(sd_em^2 + 0.05^2 + 0.1^2), about x in [0.41, 0.59].
    rng = np.random.default_rng(0)
    x = np.repeat(np.linspace(0, 1, 15), 2)[:, None]
    fitted = emulator.fit(x, 4 * x[:, 0] + rng.normal(0, 0.1, len(x)))
    assert np.sqrt(fitted.run_var) == pytest.approx(0.1, rel=0.5)
    grid = np.linspace(0, 1, 201)[:, None]
    passed = grid[emulator.implausibility(fitted, grid, 2.0, 0.05) <= 3.0, 0]
    assert passed.min() == pytest.approx(0.5 - 3 * 0.112 / 4, abs=0.04)
    assert passed.max() == pytest.approx(0.5 + 3 * 0.112 / 4, abs=0.04)


def test_the_next_wave_is_spread_over_the_candidates():
    candidates = np.random.default_rng(1).random((500, 2))
    chosen = _spread(candidates, 5)
    gaps = [np.linalg.norm(a - b) for i, a in enumerate(chosen) for b in chosen[i + 1:]]
    assert len(chosen) == 5 and min(gaps) > 0.3


def test_calibrate_runs_its_waves_as_sweep_points_resumes_and_writes_its_files(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    path = _file(tmp_path)
    assert main(["calibrate", str(path), "--jobs", "2", "--quiet"]) == 0
    folder = tmp_path / "runs" / "tiny"
    # The base world and two Latin-hypercube worlds, then one of the second wave: 4 x 2 seeds.
    points = sorted(p.name for p in folder.glob("world-*"))
    assert len(points) == 8 and "world-default_seed-0" in points and "world-w2-000_seed-1" in points
    meta = yaml.safe_load((folder / "calibration.yaml").read_text())["metrics"]
    assert meta["simulations"] == 8 and meta["design_points"] == 4
    held = meta["summaries"]["babble.hand_error_mm_median"]
    assert held["role"] == "held out" and held["fitted_simulated"] > 0
    assert meta["fitted_point"] in {"default", "w1-000", "w1-001", "w2-000"}
    from jattn.config import load_config

    fitted = load_config(folder / "fitted.yaml")  # a config of its own, extending the base
    assert fitted.babble.extended_share == meta["fitted_values"]["extended_share"]
    assert fitted.run.name == "tiny-fitted" and fitted.babble.samples == load_config(CI_CONFIG).babble.samples
    assert (folder / "figures" / "calibration.png").stat().st_size > 0
    assert yaml.safe_load((folder / "worlds.yaml").read_text())["axes"]["world"][0]["value"] == "base"
    # docs/measurements.md's section reads it (under runs/calibration/, where `make calibration` writes).
    from jattn.docs.calibration import section
    from jattn.docs.sources import Sources

    shown = tmp_path / "runs" / "calibration"
    shown.mkdir()
    (shown / "calibration.yaml").write_bytes((folder / "calibration.yaml").read_bytes())
    text = section(Sources(tmp_path))
    assert "| reach_model.cv_rmse_mm | target | 30.00 [26.08, 33.92] |" in text
    assert "| extended_share | 0 to 0.5 | 0.25 |" in text and "102 simulations" not in text
    # Run again: every point is current, and the calibration the same bytes.
    stamps = {p: p.stat().st_mtime_ns for p in folder.glob("world-*/*.npz")}
    before = (folder / "calibration.npz").read_bytes()
    assert main(["calibrate", str(path), "--quiet"]) == 0
    assert {p: p.stat().st_mtime_ns for p in folder.glob("world-*/*.npz")} == stamps
    assert (folder / "calibration.npz").read_bytes() == before


def test_a_dask_cluster_runs_two_design_points(tmp_path, monkeypatch):
    distributed = pytest.importorskip("distributed")
    monkeypatch.chdir(tmp_path)
    path = _file(tmp_path, **{"waves: [2, 1]": "waves: [1]", "seeds: [0, 1]": "seeds: [0]"})
    assert main(["calibrate", str(path), "--quiet"]) == 0
    local = (tmp_path / "runs" / "tiny").rename(tmp_path / "local")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        assert main(["calibrate", str(path), "--scheduler", cluster.scheduler_address, "--quiet"]) == 0
    folder = tmp_path / "runs" / "tiny"
    assert sorted(p.name for p in folder.glob("world-*")) == ["world-default_seed-0", "world-w1-000_seed-0"]
    for npz in local.glob("world-*/*.npz"):
        assert (folder / npz.parent.name / npz.name).read_bytes() == npz.read_bytes()
    assert (folder / "calibration.npz").read_bytes() == (local / "calibration.npz").read_bytes()


def test_every_design_point_failing_is_one_line(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    path = _file(tmp_path, **{"babble.samples=12": "babble.samples=1", "waves: [2, 1]": "waves: [2]"})
    assert main(["calibrate", str(path), "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "every design point failed" in err[0], err


def test_the_paper_world_differs_from_the_default_only_in_the_calibrated_keys():
    import dataclasses

    from jattn.config import load_config

    calibration = load_calibration(PAPER_CALIBRATION)
    default = load_config(ROOT / "configs" / "default.yaml")
    paper = load_config(ROOT / "configs" / "paper.yaml")
    assert paper.run.name == "paper"
    calibrated = set(calibration.settings({p.name: p.default for p in calibration.parameters}, default))
    for section in (f.name for f in dataclasses.fields(default)):
        if section not in ("run", "caregiver"):
            assert getattr(paper, section) == getattr(default, section), section
    for name, subject in paper.caregiver.subjects.items():
        for field in dataclasses.fields(subject):
            if f"caregiver.subjects.{name}.{field.name}" not in calibrated:
                assert getattr(subject, field.name) == getattr(default.caregiver.subjects[name], field.name)
    others = {f.name for f in dataclasses.fields(default.caregiver)} - {"subjects", "sway_sd_deg"}
    assert all(getattr(paper.caregiver, key) == getattr(default.caregiver, key) for key in others)
