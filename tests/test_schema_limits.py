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
