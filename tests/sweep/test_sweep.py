"""jattn sweep: grid expansion, shared upstream work, resume, failure isolation, bad input."""

import csv
from pathlib import Path

import pytest
import yaml

from jattn.cli import main
from jattn.core.errors import InputError
from jattn.sweep.spec import load_sweep, parse_seeds
from tests.conftest import CI_CONFIG

STAGES = "[babble, train-reach]"
# The sweeps' points at the smallest size that babbles and trains (what is tested is the sweep:
# its grid, the work it shares, resumes, isolates and hands to a cluster, not the models):
# 12 babbling samples, the plain RBF family only (no evidence-tuned ARD networks).
SMALL = ["babble.samples=12", "forward_model.families=[rbf]"]


def _sweep_file(tmp_path, axes="{forward_model.fresh_poses: [20, 30]}", seeds="[0, 1]", extra=""):
    path = tmp_path / "tiny.yaml"
    path.write_text(f"config: {CI_CONFIG}\naxes: {axes}\nseeds: {seeds}\nstages: {STAGES}\nset: {SMALL}\n"
                    f"metrics: [reach_model.cv_rmse_mm, babble.hand_error_mm_median]\n{extra}")
    return path


def test_the_grid_is_every_combination_of_axis_values_and_seeds(tmp_path):
    path = _sweep_file(tmp_path, axes="{babble.samples: [20, 30], caregiver.ambiguity_deg: [0.0, 3.0, 6.0]}",
                       seeds="[4, 5]")
    sweep = load_sweep(path, CI_CONFIG)
    assert len(sweep.points) == 2 * 3 * 2
    assert len({p.name for p in sweep.points}) == 12
    point = sweep.points[0]
    assert point.name == "samples-20_ambiguity_deg-0.0_seed-4"
    assert point.config.babble.samples == 20 and point.config.caregiver.ambiguity_deg == 0.0
    assert point.config.run.seed == 4 and point.config.run.name == f"tiny/{point.name}"
    assert load_sweep(path, CI_CONFIG, seeds=(7,)).points[0].seed == 7  # --seeds wins
    assert parse_seeds("0-3") == (0, 1, 2, 3) and parse_seeds("0,2,5") == (0, 2, 5)


ONE_AT_A_TIME = """design: one-at-a-time
axes:
  caregiver.ambiguity_deg: [0.0, 3.0, 6.0]
  seat_spread:
    - {value: 0.0, set: {caregiver.population.seat_jitter_m: [0.0, 0.0, 0.0]}}
    - {value: 1.0, set: {caregiver.population.seat_jitter_m: [0.05, 0.04, 0.05]}}
"""


def test_one_at_a_time_varies_each_axis_alone_around_the_base(tmp_path):
    path = tmp_path / "oat.yaml"
    path.write_text(f"config: {CI_CONFIG}\n{ONE_AT_A_TIME}seeds: [0, 1]\n")
    sweep = load_sweep(path, CI_CONFIG)
    # The base (ambiguity 3, jitter 1x: the ci config's own values) once per seed, then the
    # two other ambiguities and the one other seat spread: (1 + 2 + 1) x 2 seeds.
    assert [p.name for p in sweep.points[::2]] == ["base_seed-0", "ambiguity_deg-0.0_seed-0",
                                                   "ambiguity_deg-6.0_seed-0", "seat_spread-0.0_seed-0"]
    assert sweep.base_values == {"caregiver.ambiguity_deg": 3.0, "seat_spread": 1.0}
    seat = next(p for p in sweep.points if p.name == "seat_spread-0.0_seed-1")
    assert seat.config.caregiver.population.seat_jitter_m == (0.0, 0.0, 0.0)
    assert seat.config.caregiver.ambiguity_deg == 3.0 and seat.on_axes == ("seat_spread",)
    assert seat.values == {"caregiver.ambiguity_deg": 3.0, "seat_spread": 0.0}
    assert sweep.points[0].on_axes == ("caregiver.ambiguity_deg", "seat_spread")


def test_one_at_a_time_summaries_use_only_the_points_on_each_axis(tmp_path):
    from jattn.sweep.results import _summaries
    from jattn.sweep.runner import Outcome

    path = tmp_path / "oat.yaml"
    path.write_text(f"config: {CI_CONFIG}\n{ONE_AT_A_TIME}seeds: [0, 1]\n")
    sweep = load_sweep(path, CI_CONFIG)
    metric = sweep.metrics[0]
    # A metric equal to the point's index: the base's two seeds are 0 and 1.
    rows = [(Outcome(p, [], [], []), {m: float(k) for m in sweep.metrics}) for k, p in enumerate(sweep.points)]
    summary = _summaries(sweep, rows)
    assert summary["seat_spread"]["1.0"][metric]["mean"] == 0.5  # the base alone, not the ambiguities
    assert summary["seat_spread"]["0.0"][metric]["mean"] == 6.5
    assert summary["caregiver.ambiguity_deg"]["3.0"][metric]["n"] == 2


@pytest.mark.parametrize(("text", "expect"), [
    ("design: one-at-a-time\naxes: {caregiver.ambiguity_deg: [0.0, 6.0]}\n",
     "lists the base config's own value"),
    ("design: random\n", "design must be one of grid, one-at-a-time"),
    ("axes: {seat: [{value: 1.0}]}\n", "each value is {value: V, set:"),
    ("axes: {nope.key: [1, 2]}\n", "unknown key nope"),
    ("axes: {babble.samples: [ten]}\n", "babble.samples must be int"),
    ("axes: {babble.samples: []}\n", "axes.babble.samples must be a non-empty list"),
    ("stages: [babble, fly]\n", "unknown stage 'fly'"),
    ("axes: [oops\n", "is not valid YAML"),
    ("colour: red\n", "unknown key 'colour'"),
])
def test_bad_sweep_files_exit_2_with_one_line_and_write_nothing(tmp_path, capsys, monkeypatch, text, expect):
    monkeypatch.chdir(tmp_path)
    path = tmp_path / "bad.yaml"
    path.write_text(f"config: {CI_CONFIG}\n{text}")
    assert main(["sweep", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: ") and expect in err[0]
    assert not (tmp_path / "runs").exists()


def test_bad_seeds_are_refused():
    with pytest.raises(InputError, match="--seeds 'a-b'"):
        parse_seeds("a-b")


def test_a_sweep_shares_upstream_work_resumes_and_reruns_only_what_is_missing(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    path = _sweep_file(tmp_path)
    assert main(["sweep", str(path), "--jobs", "2"]) == 0
    # babble does not read forward_model: one babbling per seed, shared by both fresh_poses values.
    assert "6 stage runs, 2 shared, 0 already current" in capsys.readouterr().out
    folder = tmp_path / "runs" / "tiny"
    for seed in (0, 1):
        shared = [folder / f"fresh_poses-{n}_seed-{seed}" / "babble.npz" for n in (20, 30)]
        assert shared[0].read_bytes() == shared[1].read_bytes()
    rows = list(csv.DictReader((folder / "sweep.csv").open()))
    assert len(rows) == 4 and all(row["status"] == "complete" for row in rows)
    summary = yaml.safe_load((folder / "sweep.yaml").read_text())
    assert summary["over_seeds"]["forward_model.fresh_poses"]["20"]["reach_model.cv_rmse_mm"]["n"] == 2
    assert (folder / "figures" / "forward_model.fresh_poses.png").is_file()
    # A rerun does no work; a deleted artifact is made again, for its point only.
    stamps = {p: p.stat().st_mtime_ns for p in folder.glob("*/*.npz")}
    assert main(["sweep", str(path), "--jobs", "2"]) == 0
    assert "0 stage runs, 0 shared, 8 already current" in capsys.readouterr().out
    assert {p: p.stat().st_mtime_ns for p in folder.glob("*/*.npz")} == stamps
    (folder / "fresh_poses-30_seed-1" / "reach_model.npz").unlink()
    assert main(["sweep", str(path)]) == 0
    assert "1 stage runs, 0 shared, 7 already current" in capsys.readouterr().out
    # Each point is an ordinary run: the normal stages work on it.
    assert main(["train-reach", "--config", str(CI_CONFIG), "--run", "tiny/fresh_poses-20_seed-0",
                 "--seed", "0", "--set", "forward_model.fresh_poses=20",
                 *[item for override in SMALL for item in ("--set", override)], "--quiet"]) == 0


def test_a_failing_point_is_recorded_and_the_others_go_on(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    path = _sweep_file(tmp_path, axes="{babble.samples: [1, 12]}", seeds="[0]")
    assert main(["sweep", str(path), "--jobs", "2"]) == 1
    captured = capsys.readouterr()
    assert "1 of 2 points complete" in captured.out
    assert "failed: samples-1_seed-0 in train-reach: babble.npz has 1 sample" in captured.err
    rows = {row["point"]: row for row in csv.DictReader((tmp_path / "runs/tiny/sweep.csv").open())}
    assert rows["samples-1_seed-0"]["status"] == "failed in train-reach"
    assert rows["samples-12_seed-0"]["status"] == "complete"
    assert float(rows["samples-12_seed-0"]["reach_model.cv_rmse_mm"]) > 0


def test_a_dask_cluster_gives_the_same_artifacts_as_local_processes(tmp_path, monkeypatch, capsys):
    distributed = pytest.importorskip("distributed")
    monkeypatch.chdir(tmp_path)
    path = _sweep_file(tmp_path)
    assert main(["sweep", str(path), "--jobs", "2", "--name", "local", "--quiet"]) == 0
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        assert main(["sweep", str(path), "--scheduler", cluster.scheduler_address, "--name", "dask"]) == 0
    assert "6 stage runs, 2 shared" in capsys.readouterr().out
    local = sorted((tmp_path / "runs" / "local").glob("*/*.npz"))
    assert len(local) == 8
    for npz in local:
        assert (tmp_path / "runs" / "dask" / npz.parent.name / npz.name).read_bytes() == npz.read_bytes()


def test_an_unreachable_scheduler_is_one_line(tmp_path, monkeypatch, capsys):
    distributed = pytest.importorskip("distributed")
    client = distributed.Client
    # Nothing listens on port 9: the CLI's 10 s wait for a scheduler ends the same after 1 s.
    monkeypatch.setattr(distributed, "Client", lambda address, timeout: client(address, timeout="1s"))
    monkeypatch.chdir(tmp_path)
    assert main(["sweep", str(_sweep_file(tmp_path)), "--scheduler", "tcp://127.0.0.1:9"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: --scheduler 'tcp://127.0.0.1:9': cannot reach")
    assert not (tmp_path / "runs").exists()


def test_a_stage_marks_its_point_when_it_finishes_not_at_the_end_of_its_wave(tmp_path):
    # A sweep killed in the middle of a wave must keep the points that finished: the worker
    # marks its point itself, before the wave's results come back.
    from jattn.config import load_config
    from jattn.sweep.runner import _run_one

    run_dir = tmp_path / "runs" / "tiny" / "seed-0"
    config = load_config(CI_CONFIG, overrides=["babble.samples=5"], run="tiny/seed-0")
    assert _run_one("babble", config, run_dir, "0123456789abcdef") == ""
    assert (run_dir / ".sweep" / "babble.key").read_text() == "0123456789abcdef\n"
    assert (run_dir / "babble.npz").is_file()
    # A failed stage marks nothing.
    assert _run_one("train-reach", config, tmp_path / "runs" / "tiny" / "empty", "fedcba9876543210")
    assert not (tmp_path / "runs" / "tiny" / "empty" / ".sweep").exists()


@pytest.mark.parametrize("path", sorted(Path(__file__).resolve().parents[2].glob("configs/sweeps/*.yaml")),
                         ids=lambda path: path.name)
def test_every_shipped_sweep_file_loads_and_checks_every_point(path):
    sweep = load_sweep(path, path)
    assert sweep.points and all(point.config is not None for point in sweep.points)
