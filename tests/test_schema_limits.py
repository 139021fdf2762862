"""What the schema refuses before any stage starts (issue 39's table): empty grids, nested
mappings where a value belongs, a sweep without metrics, an artifact with non-finite arrays, a
sweep's seed listed twice. Each is one ``error:`` line naming the key or file, exit 2, nothing
written."""

import pytest

from jattn.cli import main
from tests.conftest import CI_CONFIG

# Every list a stage searches over or reads from needs an item: an empty one would fail inside
# the stage (a worker's traceback after seconds of compute).
EMPTY_GRIDS = ["rbfn.goals", "rbfn.spreads", "collect.choice.goals", "collect.choice.spreads",
               "forward_model.rbf_widths", "forward_model.rbf_ridges", "forward_model.mlp_hidden",
               "forward_model.mlp_l2", "evaluate.svc_c", "evaluate.svc_gamma", "evaluate.logistic_c",
               "evaluate.knn_neighbours", "active.policies"]


def _one_line(capsys) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: "), err
    assert "Traceback" not in err[0]
    return err[0]


@pytest.mark.parametrize("key", EMPTY_GRIDS)
def test_an_empty_grid_is_refused_before_the_stage(capsys, in_tmp, key):
    assert main(["evaluate", "--config", str(CI_CONFIG), "--set", f"{key}=[]"]) == 2
    assert f"{key} must have at least 1 item(s)" in _one_line(capsys)
    assert not (in_tmp / "runs").exists()


DEEP = 900  # inside libyaml's depth limit (1000), beyond what a repr or PyYAML's parser recurses


@pytest.mark.parametrize(("args", "said"), [
    # a mapping nested deep where a number belongs, from --set (PyYAML's parser) and from a file
    (["--set", "babble.samples=" + "{a: " * 5000 + "1" + "}" * 5000],  # beyond any parser's recursion
     "the value is nested too deeply; give a number, a string or a flat list"),
    (["--config", "deep_value.yaml"], "babble.samples must be int, got a mapping "),
    # ... and where a section belongs
    (["--config", "deep_section.yaml"], "unknown key babble.a (known: "),
    # a long value is echoed cut short
    (["--set", "babble.samples=[" + ", ".join(["1"] * 5000) + "]"],
     "babble.samples must be int, got a list [1, 1,"),
])
def test_a_nested_or_huge_value_is_one_short_line(capsys, in_tmp, args, said):
    nested = "{a: " * DEEP + "1" + "}" * DEEP
    (in_tmp / "deep_value.yaml").write_text(f"extends: {CI_CONFIG}\nbabble:\n  samples: {nested}\n")
    (in_tmp / "deep_section.yaml").write_text(f"extends: {CI_CONFIG}\nbabble: {nested}\n")
    args = ["babble", *(["--config", str(CI_CONFIG)] if "--config" not in args else []), *args]
    assert main(args) == 2
    line = _one_line(capsys)
    assert said in line and len(line) < 400, line
    assert not (in_tmp / "runs").exists()


def _sweep(tmp, text: str):
    path = tmp / "sweep.yaml"
    path.write_text(f"config: {CI_CONFIG}\nstages: [babble]\nset: [babble.samples=12]\n{text}")
    return path


@pytest.mark.parametrize(("text", "said"), [
    ("axes: {babble.samples: [12, 14]}\n", "metrics: the stages (babble) write none of the default metrics"),
    ("axes: {babble.samples: [12, 14]}\nmetrics: []\n", "write none of the default metrics"),
    ("seeds: [0, 0]\nmetrics: [babble.hand_error_mm_median]\n", "seeds: 0 is listed twice"),
    ("seeds: [1, 0x1]\nmetrics: [babble.hand_error_mm_median]\n", "seeds: 1 is listed twice"),
])
def test_a_sweep_without_metrics_or_with_a_seed_twice_is_refused_before_it_runs(capsys, in_tmp, text, said):
    assert main(["sweep", str(_sweep(in_tmp, text))]) == 2
    assert said in _one_line(capsys)
    assert not (in_tmp / "runs").exists()
