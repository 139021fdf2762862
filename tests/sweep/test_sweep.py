"""jattn sweep: grid expansion, shared upstream work, resume, failure isolation, bad input."""

import csv
from pathlib import Path

import numpy as np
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
    # ... and keeps the wall time of the run that computed them (its own is run_wall_s).
    again = yaml.safe_load((folder / "sweep.yaml").read_text())
    assert again["wall_s"] == summary["wall_s"] and again["run_wall_s"] <= summary["wall_s"]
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
    sweep = load_sweep(path, None)
    assert sweep.points and all(point.config is not None for point in sweep.points)


# --- issue 24: nothing lost, bad inputs one line ------------------------------------------------

def _write(tmp_path, text, name="x.yaml"):
    path = tmp_path / name
    path.write_text(f"config: {CI_CONFIG}\n{text}")
    return path


@pytest.mark.parametrize(("design", "camera", "render"), [
    ("grid", "camera.width_px-640_render.width_px-320_samples-40_seed-0",
     "camera.width_px-320_render.width_px-640_samples-40_seed-0"),
    ("one-at-a-time", "camera.width_px-640_seed-0", "render.width_px-640_seed-0"),
])
def test_axes_with_the_same_last_key_get_points_of_their_own(tmp_path, design, camera, render):
    path = _write(tmp_path, f"design: {design}\naxes: {{world.camera.width_px: [320, 640], "
                            "render.width_px: [320, 640], babble.samples: [40, 50]}\n")
    points = {p.name: p for p in load_sweep(path, CI_CONFIG).points}
    assert len(points) == (8 if design == "grid" else 4)
    assert points[camera].config.world.camera.width_px == 640 and points[camera].config.render.width_px == 320
    assert points[render].config.world.camera.width_px == 320 and points[render].config.render.width_px == 640
    assert ("samples-50_seed-0" if design != "grid" else
            "camera.width_px-320_render.width_px-320_samples-50_seed-0") in points  # unique: its last part


def test_points_that_would_share_a_folder_are_refused_before_any_config_is_loaded(tmp_path, monkeypatch):
    import jattn.sweep.spec as spec

    # 'a b' is no folder name: its index stands for it -- as the value 0 does for itself.
    path = _write(tmp_path, "axes: {caregiver.ambiguity_deg: ['a b', 0]}\n")
    monkeypatch.setattr(spec, "load_config", lambda *args, **kwargs: pytest.fail("a config was loaded"))
    with pytest.raises(InputError, match=r"x.yaml: two points would both be runs/x/ambiguity_deg-0_seed-0 "
                                         r"\(caregiver.ambiguity_deg='a b' and caregiver.ambiguity_deg=0\)"):
        load_sweep(path, CI_CONFIG)


def test_a_point_config_is_the_one_its_overrides_and_seed_load(tmp_path):
    from jattn.config import load_config

    path = _sweep_file(tmp_path, axes="{babble.samples: [20, 30]}", seeds="[3, 4]")
    for point in load_sweep(path, CI_CONFIG).points:
        assert point.config == load_config(CI_CONFIG, overrides=list(point.overrides), seed=point.seed,
                                           run=f"tiny/{point.name}")


def test_the_stages_run_in_pipeline_order_and_default_metrics_are_those_the_stages_write(tmp_path):
    sweep = load_sweep(_write(tmp_path, "stages: [train-reach, babble]\n"), CI_CONFIG)
    assert sweep.stages == ("babble", "train-reach") and sweep.metrics == ()
    default = load_sweep(_write(tmp_path, "seeds: [0]\n"), CI_CONFIG)
    assert default.metrics[0] == "evaluation.same_subject_accuracy"


@pytest.mark.parametrize(("text", "expect"), [
    ("stages: [babble]\nmetrics: [evaluation.same_subject_accuracy]\n",
     "x.yaml: metrics: 'evaluation.same_subject_accuracy': no stage of the sweep writes 'evaluation' "
     "(its artifacts: babble)"),
    ("stages: [babble]\nmetrics: [hand_error_mm_median]\n", "a metric is <artifact>.<metric>"),
    ("axes: {caregiver.ambiguity_deg: [3.0, 3.0]}\n",
     "x.yaml: axes.caregiver.ambiguity_deg: the value 3.0 is listed twice; list each value once"),
    ("axes: {caregiver.ambiguity_deg: [3, 6, 3.0]}\n", "the value 3.0 is listed twice (as 3)"),
    ("axes: {s: [{value: 1, set: {babble.samples: 3}}, {value: 1, set: {babble.samples: 4}}]}\n",
     "axes.s: the value 1 is listed twice"),
    ("seeds: [0, 1, 0]\n", "seeds: 0 is listed twice"),
    ("axes: {world.camera.nope: [1, 2]}\n", "x.yaml: axes.world.camera.nope: unknown key world.camera.nope"),
    ("axes: {babble.samples: [10, ten]}\n", "x.yaml: axes.babble.samples: babble.samples must be int, got str"),
    ("axes: {s: [{value: 1, set: {babble.samples: 3.5}}]}\n",
     "x.yaml: axes.s (value 1): babble.samples must be int"),
    ("set: [babble.samples=3, babble.nope=1]\n", "x.yaml: set[1] 'babble.nope=1': unknown key babble.nope"),
    ("set: [babble]\n", "x.yaml: set[0] 'babble': expected dotted.key=value"),
    ("axes: {world.camera.near_m: [0.01, 2.0], world.camera.far_m: [3.0, 1.5]}\n",
     "x.yaml: point near_m-2.0_far_m-1.5: world.camera.near_m (2) must be below world.camera.far_m (1.5)"),
    ("axes: {run.seed: [1, 2]}\n", "axes.run.seed: run.seed: run.* is each point's own"),
    ("config: nope.yaml\n", "x.yaml: config: 'nope.yaml': no such config file"),
    ("name: a b\n", "x.yaml: name 'a b': one plain folder name under runs/"),
])
def test_bad_sweep_files_name_the_sweep_file_and_its_key(tmp_path, capsys, monkeypatch, text, expect):
    monkeypatch.chdir(tmp_path)
    path = tmp_path / "x.yaml"
    path.write_text(text if text.startswith("config:") else f"config: {CI_CONFIG}\n{text}")
    assert main(["sweep", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"error: {path}: ") and expect in err[0], err
    assert str(CI_CONFIG) not in err[0]  # not blamed on the base config
    assert not (tmp_path / "runs").exists()


def test_a_bad_set_flag_is_blamed_on_the_flag(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["sweep", "--config", str(CI_CONFIG), "--set", "babble.nope=3"]) == 2
    assert capsys.readouterr().err.startswith("error: --set 'babble.nope=3': unknown key babble.nope (known:")


@pytest.mark.parametrize(("make", "expect"), [
    (lambda tmp: tmp, "is a folder; pass a sweep file (configs/sweeps/*.yaml)"),
    (lambda tmp: tmp / "none.yaml", "none.yaml: no such sweep file; pass a sweep file (configs/sweeps/*.yaml)"),
    (lambda tmp: (tmp / "latin1.yaml").write_bytes("name: caf\xe9\n".encode("latin-1")) and tmp / "latin1.yaml",
     "latin1.yaml: not a UTF-8 text file; pass a sweep file"),
], ids=["folder", "missing", "not-utf8"])
def test_a_sweep_file_that_is_no_file_is_one_line(tmp_path, capsys, monkeypatch, make, expect):
    monkeypatch.chdir(tmp_path)
    assert main(["sweep", str(make(tmp_path))]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: ") and expect in err[0], err


# A billion seeds, in a process with 1 GiB of address space: listing them would not fit in it.
BILLION = """
import resource, sys
resource.setrlimit(resource.RLIMIT_AS, (2**30, 2**30))
from jattn.core.errors import InputError
from jattn.sweep.spec import parse_seeds
try:
    parse_seeds("0-1000000000")
except InputError as exc:
    sys.exit(str(exc))
"""


def test_seed_ranges_are_checked_from_their_bounds(tmp_path, monkeypatch, capsys):
    import subprocess
    import sys

    import jattn.sweep.spec as spec

    refused = subprocess.run([sys.executable, "-c", BILLION], capture_output=True, text=True, timeout=60)
    assert refused.stderr.strip() == ("--seeds '0-1000000000': 1000000001 seeds; a sweep has at most 10000 "
                                      "points")
    for text, expect in (("0-9999,10000", "10001 seeds"), ("3-1", "--seeds '3-1': 3-1: a range goes low-high"),
                         ("0,5-2", "5-2: a range goes low-high"), ("-1", "0,2,5 (not negative)"),
                         ("2--1", "(not negative)"), ("x", "expected seeds like 0-3 or 0,2,5")):
        with pytest.raises(InputError) as caught:
            parse_seeds(text)
        assert expect in str(caught.value)
    assert len(parse_seeds("0-9999,5000-9999,7")) == 10000  # overlaps count once
    assert parse_seeds("5,0-2,1") == (5, 0, 1, 2)
    # The points are counted from the axes and seeds before any config is loaded.
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(spec, "load_config", lambda *args, **kwargs: pytest.fail("a config was loaded"))
    path = _write(tmp_path, "axes: {babble.samples: [10, 20, 30]}\n")
    assert main(["sweep", str(path), "--seeds", "0-3333"]) == 2
    assert capsys.readouterr().err.strip() == (f"error: {path}: the sweep would have 10002 points (3 x 3334 "
                                               "seeds); at most 10000: fewer --seeds or axis values")
    path = _write(tmp_path, "design: one-at-a-time\naxes: {babble.samples: [10, 20, 30], "
                            f"babble.max_attempts_per_sample: [1, 2]}}\nseeds: {list(range(2501))}\n")
    with pytest.raises(InputError, match="10004 points .4 axis points x 2501 seeds"):
        load_sweep(path, CI_CONFIG)


def test_a_metric_no_point_has_is_an_error_after_the_results_are_written(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    path = _write(tmp_path, "stages: [babble]\nset: [babble.samples=2]\nmetrics: [babble.hand_error_mm_median, "
                            "babble.nope, babble.found_by_look]\n", "metric.yaml")
    assert main(["sweep", str(path)]) == 2
    captured = capsys.readouterr()
    err = captured.err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"error: {path}: metrics: 'babble.nope' is not a metric of "
                                               "babble.yaml (its numbers: ")
    assert "hand_error_mm_median" in err[0] and "'babble.found_by_look' is list, not a number" in err[0]
    assert "1 of 1 points complete" in captured.out  # the results are written all the same
    rows = list(csv.DictReader((tmp_path / "runs/metric/sweep.csv").open()))
    assert float(rows[0]["babble.hand_error_mm_median"]) >= 0 and rows[0]["babble.nope"] == ""


def test_a_metric_that_no_complete_point_holds_is_not_blamed_when_none_is_complete(tmp_path):
    from jattn.sweep.results import unknown_metrics
    from jattn.sweep.runner import Outcome

    sweep = load_sweep(_write(tmp_path, "stages: [babble]\nmetrics: [babble.nope]\n"), CI_CONFIG)
    assert unknown_metrics(sweep, [Outcome(sweep.points[0], [], [], [], ("babble", "boom"))]) == ""


def test_a_stage_key_covers_its_upstream_sections_whether_or_not_the_sweep_runs_them():
    from jattn.config import load_config
    from jattn.registry import stage
    from jattn.sweep.runner import _key

    config = load_config(CI_CONFIG)
    more = load_config(CI_CONFIG, overrides=["babble.samples=41"])
    for command in ("train-reach", "point", "evaluate"):  # babble is upstream of each
        assert _key(stage(command), config) != _key(stage(command), more)
    assert _key(stage("train-rbfn"), config) != _key(stage("train-rbfn"), more)  # through headpose
    assert _key(stage("train-reach"), config, {"babble": "0123"}) != _key(stage("train-reach"), config)


def test_a_sweep_never_takes_a_stage_as_current_over_a_stale_input_it_does_not_run(tmp_path, monkeypatch):
    from jattn.sweep.runner import run_sweep

    monkeypatch.chdir(tmp_path)

    def sweep(stages, samples):
        return {o.point.name: o for o in run_sweep(load_sweep(_write(
            tmp_path, f"name: stale\nstages: {stages}\nset: {[f'babble.samples={samples}', *SMALL[1:]]}\n"
                      "metrics: [reach_model.cv_rmse_mm]\n"), CI_CONFIG), 1)}["seed-0"]

    first = sweep("[babble, train-reach]", 12)
    assert first.computed == ["babble", "train-reach"]
    again = sweep("[train-reach]", 12)  # babble not run, but current: so is train-reach
    assert again.skipped == ["train-reach"] and not again.failed
    # babble's sections changed: train-reach is not current, and its input is stale: it fails.
    stale = sweep("[train-reach]", 13)
    assert stale.skipped == [] and stale.computed == []
    assert stale.failed == ("train-reach", "babble.npz is not babble's output for this point's config "
                                           "(missing, made with other config sections, or not by a sweep); "
                                           "add babble to the sweep's stages")
    assert sweep("[babble, train-reach]", 13).computed == ["babble", "train-reach"]


class _Future:
    def __init__(self, key, result):
        self.key, self._result = key, result

    def result(self):
        if isinstance(self._result, Exception):
            raise self._result
        return self._result


class _Client:
    """A Dask client whose workers send back what the test says."""

    def __init__(self, results):
        self.results, self.submitted = list(results), []

    def submit(self, function, *args, pure):
        self.submitted.append(args)
        return _Future(len(self.submitted), self.results[len(self.submitted) - 1])


@pytest.mark.parametrize("name", ["../escaped.npz", "/tmp/escaped.npz", "figures/../../escaped.png",
                                  "reach_model.npz", ".sweep/babble.key", "babble.npz/../x"])
def test_a_file_a_worker_sends_back_that_is_not_the_stage_s_is_refused(tmp_path, monkeypatch, name):
    import sys
    import types

    from jattn.config import load_config
    from jattn.registry import stage
    from jattn.sweep.runner import _on_cluster

    monkeypatch.setitem(sys.modules, "distributed", types.SimpleNamespace(as_completed=iter))
    from jattn.artifacts.digests import npz_bytes, sha256_bytes

    payload = npz_bytes({"a": np.arange(3)})
    header = f"schema: jattn.babble/1\nnpz_sha256: {sha256_bytes(payload)}\n".encode()
    good = {"babble.npz": payload, "babble.yaml": header}
    client = _Client([("", good), ("", {**good, name: b"evil"}), ("", {"babble.npz": "text"}),
                      RuntimeError("worker lost\ntraceback"), "garbage",
                      ("", {**good, "babble.npz": npz_bytes({"a": np.arange(4)})})])
    config = load_config(CI_CONFIG)
    points = [tmp_path / "runs" / "s" / f"p{k}" for k in range(6)]
    errors = _on_cluster(client, stage("babble"), [(config, p, f"key{k}") for k, p in enumerate(points)])
    assert errors[0] == "" and (points[0] / "babble.npz").read_bytes() == payload
    assert (points[0] / ".sweep" / "babble.key").read_text() == "key0\n"
    assert errors[1].startswith(f"the worker sent back a file {name!r}, which is not one of babble's outputs "
                                "(babble.npz, babble.yaml); nothing of it was written")
    assert "not bytes" in errors[2] and errors[3] == "RuntimeError: worker lost"
    assert errors[4] == "the worker sent back str, not (error, files)"
    assert errors[5] == ("the worker's artifact was refused: babble.yaml does not record the sha256 of the "
                         "babble.npz sent with it")
    written = sorted(str(p.relative_to(tmp_path)) for p in tmp_path.rglob("*")
                     if p.is_file() and not p.name.endswith(".lock"))
    assert written == ["runs/s/p0/.sweep/babble.key", "runs/s/p0/babble.npz", "runs/s/p0/babble.yaml"]


KILLED = """
import sys, time
from pathlib import Path

import jattn.sweep.runner as runner
from jattn.cli import main

run_stage = runner.run_stage


def stalls_after_the_first_point(item, config, run_dir, *args, **kwargs):
    if run_dir.name != "seed-0":  # the second point of the wave: in its stage when it is killed
        (run_dir.parent / "stalled").touch()
        time.sleep(600)
    return run_stage(item, config, run_dir, *args, **kwargs)


runner.run_stage = stalls_after_the_first_point
sys.exit(main(sys.argv[1:]))
"""


def test_a_sweep_killed_in_a_wave_redoes_only_the_points_that_did_not_finish(tmp_path, monkeypatch):
    import os
    import signal
    import subprocess
    import sys
    import time

    from jattn.sweep.runner import run_sweep

    path = _write(tmp_path, "stages: [babble]\nset: [babble.samples=2]\nseeds: [0, 1, 2]\n"
                            "metrics: [babble.hand_error_mm_median]\n", "killed.yaml")
    folder = tmp_path / "runs" / "killed"
    process = subprocess.Popen([sys.executable, "-c", KILLED, "sweep", str(path), "--jobs", "1", "--quiet"],
                               cwd=tmp_path, start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while not (folder / "stalled").exists() and process.poll() is None and time.monotonic() < deadline:
            time.sleep(0.05)
        assert (folder / "seed-0" / ".sweep" / "babble.key").is_file()
    finally:
        os.killpg(process.pid, signal.SIGKILL)
        process.wait()
    assert process.returncode == -signal.SIGKILL
    assert not (folder / "seed-1" / "babble.npz").exists() and not (folder / "sweep.csv").exists()
    monkeypatch.chdir(tmp_path)
    outcomes = {o.point.name: o for o in run_sweep(load_sweep(path, CI_CONFIG), 1)}
    assert outcomes["seed-0"].skipped == ["babble"] and outcomes["seed-0"].computed == []
    assert outcomes["seed-1"].computed == outcomes["seed-2"].computed == ["babble"]


def test_an_upstream_change_reruns_that_stage_and_what_is_downstream_of_it_and_nothing_else(tmp_path,
                                                                                            monkeypatch):
    from jattn.sweep.runner import run_sweep

    monkeypatch.chdir(tmp_path)
    learners = ["learners.seeds=[0]", "learners.caregivers=1", "learners.test_trials_per_subject=2",
                "learners.active_checkpoints=[2]", "learners.active_same_checkpoints=[2]",
                "learners.passive_checkpoints=[1]", "learners.passive_same_checkpoints=[1]",
                "learners.reinforcement_checkpoints=[1]", "learners.reinforcement_same_checkpoints=[1]",
                "learners.reinforcement_session_steps=1", "collect.calibration_frames=20"]

    def sweep(fresh_poses):
        path = _write(tmp_path, f"name: chain\nstages: [babble, train-reach, compare-learners]\nseeds: [0, 1]\n"
                                f"set: {[*SMALL, *learners, f'forward_model.fresh_poses={fresh_poses}']}\n"
                                "metrics: [reach_model.cv_rmse_mm]\n")
        return run_sweep(load_sweep(path, CI_CONFIG), 1)

    assert all(o.computed == ["babble", "train-reach", "compare-learners"] for o in sweep(20))
    assert all(o.skipped == ["babble", "train-reach", "compare-learners"] for o in sweep(20))
    for outcome in sweep(30):  # train-reach's section: it and compare-learners, in every point
        assert not outcome.failed and outcome.skipped == ["babble"]
        assert outcome.computed == ["train-reach", "compare-learners"] and outcome.reused == []


def test_a_tls_scheduler_without_certificates_is_one_line(tmp_path, monkeypatch, capsys):
    pytest.importorskip("distributed")
    import dask

    monkeypatch.chdir(tmp_path)
    with dask.config.set({"distributed.comm.tls.ca-file": None, "distributed.comm.tls.client.cert": None}):
        assert main(["sweep", str(_sweep_file(tmp_path)), "--scheduler", "tls://127.0.0.1:9"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: --scheduler 'tls://127.0.0.1:9': a tls:// scheduler "
                                               "needs Dask's TLS settings distributed.comm.tls.ca-file")
    assert not (tmp_path / "runs").exists()


def test_an_explicit_config_replaces_the_files_and_names_the_sweeps_folder(tmp_path):
    """`make seeds CONFIG=...` sweeps that config (`--config` wins over the file's `config:`), into
    runs/<run>-seeds for a run other than default, where its report looks."""
    from jattn.figures.sweep_report import folder

    path = _write(tmp_path, f"config: {CI_CONFIG}\nseeds: [0]\nstages: [babble]\n")
    assert load_sweep(path, None).base == CI_CONFIG.resolve()
    default = CI_CONFIG.parent / "default.yaml"
    assert load_sweep(path, default).base == default
    assert load_sweep(path, default).points[0].config.run.name == "x/seed-0"
    assert (folder("seeds", "default"), folder("seeds", "ci")) == ("seeds", "ci-seeds")
    with pytest.raises(InputError, match="no such config file"):  # the file's config: is checked either way
        load_sweep(_write(tmp_path, "config: nope.yaml\n", "y.yaml"), default)


def test_points_run_side_by_side_compute_their_stage_in_one_process(monkeypatch, tmp_path):
    """A point computes under its worker's core lease: a stage of its own workers (--jobs) would
    wait for the leases the points hold, so it runs with --jobs 1 there (the same artifact)."""
    from jattn.config import load_config
    from jattn.sweep import runner

    calls = []
    monkeypatch.setattr(runner, "run_stage", lambda item, config, run_dir, keywords=None: calls.append(
        (item.command, keywords)))
    config = load_config(CI_CONFIG)
    for command in ("collect-headpose", "babble"):
        assert runner._run_one(command, config, tmp_path, in_one_process=True) == ""
        assert runner._run_one(command, config, tmp_path) == ""
    assert calls == [("collect-headpose", {"jobs": 1}), ("collect-headpose", None), ("babble", None),
                     ("babble", None)]
