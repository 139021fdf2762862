"""docs/measurements.md is made from the artifacts, and says when it is older than them."""

import yaml

from jattn.docs import measurements
from tests.conftest import ROOT


def _world(root, accuracy=0.807):
    run = root / "runs" / "default"
    run.mkdir(parents=True)
    metrics = {
        "same_subject_accuracy": accuracy,
        "same_subject_accuracy_ci_low": 0.74,
        "same_subject_accuracy_ci_high": 0.865,
    }
    (run / "evaluation.yaml").write_text(
        yaml.safe_dump(
            {
                "git": {"commit": "abc1234def", "dirty": False},
                "seed": 7,
                "created_utc": "2026-12-18T00:00:00Z",
                "versions": {"numpy": "2.0"},
                "compute_wall_s": 342.0,
                "metrics": metrics,
            }
        )
    )
    (run / "report.md").write_text(
        "# jattn run `default`\n\n## Recognition\n\n| a | b |\n\n## Figures\n\n![x](y)\n"
    )
    (root / "benchmarks" / "results").mkdir(parents=True)
    (root / "benchmarks" / "results" / "fresh_clone.yaml").write_text(
        yaml.safe_dump(
            {
                "machine": {
                    "cores": 2,
                    "cpu": "a CPU",
                    "memory_gb": 8.0,
                    "os": "Linux",
                    "make": "GNU Make 4.3",
                },
                "targets": {
                    "all": {"wall_s": 1500.0, "exit_code": 0},
                    "test": {"wall_s": 400.0, "exit_code": 1},
                },
            }
        )
    )
    (root / "docs").mkdir()
    (root / "README.md").write_text(
        "intro\n<!-- measurements:results -->\nSTALE\n<!-- /measurements:results -->\n"
        "<!-- measurements:targets -->\n<!-- /measurements:targets -->\nend\n"
    )
    return run


def test_the_page_and_the_readme_tables_carry_the_recorded_numbers(tmp_path):
    _world(tmp_path)
    measurements.write(tmp_path)
    page = (tmp_path / "docs" / "measurements.md").read_text()
    readme = (tmp_path / "README.md").read_text()
    assert "80.7% [74.0, 86.5]" in page and "80.7% [74.0, 86.5]" in readme
    assert "STALE" not in readme and readme.startswith("intro\n") and readme.endswith("end\n")
    assert "| `make all` |" in readme and "25 min" in readme  # 1500 s, from the fresh clone
    assert "| `make test` |" in readme and "400" not in readme and "7 min" not in readme  # exit 1: not a time
    assert "| `evaluation` | 6 min |" in page  # compute_wall_s 342
    assert "### Recognition" in page and "## Figures" not in page  # the report, demoted, without figures
    assert "`abc1234`" in page and "numpy 2.0" in page and "2 cores (a CPU)" in page
    assert "this run (seed 7) [95%] | over seeds:" in page and "this run (seed 7)" in readme
    assert measurements.check(tmp_path) == []


def test_a_page_older_than_its_sources_is_found(tmp_path):
    run = _world(tmp_path)
    measurements.write(tmp_path)
    (run / "babble.yaml").write_text(yaml.safe_dump({"metrics": {"samples": 120}}))
    assert measurements.check(tmp_path) == [
        "runs/default/babble.yaml exists but docs/measurements.md was not made from it"
    ]
    measurements.write(tmp_path)
    assert measurements.check(tmp_path) == []
    _world_again = (run / "evaluation.yaml").read_text().replace("0.807", "0.81")
    (run / "evaluation.yaml").write_text(_world_again)
    assert measurements.check(tmp_path) == [
        "runs/default/evaluation.yaml changed after docs/measurements.md was made"
    ]
    (tmp_path / "benchmarks" / "results" / "fresh_clone.yaml").unlink()
    assert (
        "docs/measurements.md was made from benchmarks/results/fresh_clone.yaml, which is gone"
        in measurements.check(tmp_path)
    )
    (tmp_path / "docs" / "measurements.md").unlink()
    assert measurements.check(tmp_path) == ["docs/measurements.md is missing: run `make measurements`"]


def test_a_fresh_clone_has_no_runs_and_the_committed_page_matches_the_committed_benchmarks():
    """What a clone can check: the benchmark results the page was made from are the committed
    ones (runs/ is not committed; `make docs-check` checks those where they exist)."""
    problems = [
        p for p in measurements.check(ROOT) if "benchmarks/results" in p or "docs/measurements.md is" in p
    ]
    assert problems == []
