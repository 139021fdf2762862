"""export-headpose / import-headpose at ci size: the round trip, and every bad file refused."""

import os
import shutil

import pytest
import yaml

from jattn.artifacts.kinds import EVALUATION, HEADPOSE, RBFN
from jattn.cli import main
from tests.stages.conftest import CI


@pytest.fixture(scope="module")
def exported(run_dir, tmp_path_factory):
    """The ci run's samples as CSV + toys YAML."""
    folder = tmp_path_factory.mktemp("csv")
    cwd = os.getcwd()
    os.chdir(run_dir.parent.parent)
    try:
        assert main(["export-headpose", *CI, "--out", str(folder / "headpose.csv")]) == 0
    finally:
        os.chdir(cwd)
    return folder / "headpose.csv", folder / "headpose_toys.yaml"


def test_a_run_exported_and_imported_again_trains_and_scores_the_same_bit_for_bit(own_run, exported):
    csv_path, _ = exported
    header = csv_path.read_text().splitlines()[0]
    assert header == ("subject,split,head_x,head_y,head_z,toy,toy_x_m,toy_y_m,toy_z_m,extraction_s,"
                      "delay_estimated_s")
    assert main(["import-headpose", str(csv_path), *CI, "--run", "imported"]) == 0
    imported = own_run.parent / "imported"
    headpose = HEADPOSE.load(imported)
    assert headpose.metrics["source"] == "file" and len(headpose.metrics["source_csv_sha256"]) == 64
    assert main(["train-rbfn", *CI, "--run", "imported"]) == 0
    assert (imported / "rbfn.npz").read_bytes() == (own_run / "rbfn.npz").read_bytes()
    assert main(["evaluate", *CI, "--run", "imported"]) == 0
    ours = EVALUATION.load(imported).metrics
    theirs = EVALUATION.load(own_run).metrics
    for protocol in ("same_subject", "cross_subject", "mixed"):
        for suffix in ("", "_knn", "_svc", "_logistic", "_ci_low", "_ci_high"):
            assert ours[f"{protocol}_accuracy{suffix}"] == theirs[f"{protocol}_accuracy{suffix}"]
        assert ours[f"{protocol}_accuracy_bayes"] is None and ours[f"{protocol}_accuracy_vs_attended"] is None
    assert ours["closed_loop_trials"] == 0 and len(ours["warnings"]) == 4
    report = (imported / "report.md").read_text()
    assert "head poses from a file" in report and str(csv_path) in report and "skipped" in report
    assert RBFN.load(imported)


def _bad(exported, tmp_path, edit) -> tuple:
    """A copy of the exported CSV (and toys) with ``edit(lines) -> lines`` applied."""
    csv_path, toys = exported
    lines = csv_path.read_text().splitlines()
    bad = tmp_path / "bad.csv"
    bad.write_text("\n".join(edit(lines)) + "\n")
    shutil.copy(toys, tmp_path / "bad_toys.yaml")
    return bad


def _cells(line: str, column: int, value: str) -> str:
    cells = line.split(",")
    cells[column] = value
    return ",".join(cells)


@pytest.mark.parametrize("edit, expect", [
    (lambda lines: [lines[0].replace(",toy_y_m", ",toy_ym")] + lines[1:], ":1: missing column 'toy_y_m'"),
    (lambda lines: [lines[0], _cells(lines[1], 6, "far")] + lines[2:], ":2: toy_x_m is not a number: 'far'"),
    (lambda lines: [lines[0], lines[1], _cells(lines[2], 2, "0.9")] + lines[3:],
     ":3: the head pose is not a unit"),
    (lambda lines: lines[:3] + [_cells(lines[3], 5, "giraffe")] + lines[4:], ":4: unknown toy label 'giraffe'"),
    (lambda lines: lines[:4], "has 3 usable own samples (split 0); the protocols need at least 10"),
    (lambda lines: [lines[0], _cells(lines[1], 1, "2")] + lines[2:], ":2: split must be 0"),
    (lambda lines: [lines[0], _cells(lines[1], 6, "inf")] + lines[2:], ":2: toy_x_m must be finite, got 'inf'"),
    (lambda lines: lines[:2] + [_cells(lines[2], 9, "-Infinity")] + lines[3:],
     ":3: extraction_s must be finite, got '-Infinity'"),
    (lambda lines: lines[:2] + [_cells(lines[2], 2, "1e999")] + lines[3:],
     ":3: head_x must be finite, got '1e999'"),
    (lambda lines: lines[:3] + [_cells(lines[3], 10, "nan")] + lines[4:],
     ":4: delay_estimated_s must be finite, got 'nan'"),
    # A cell over csv's limit of 131,072 characters (a file that is not a headpose CSV).
    (lambda lines: lines[:2] + [_cells(lines[2], 0, "x" * 131_073)] + lines[3:],
     ":3: not readable as CSV (field larger than field limit (131072))"),
])
def test_a_bad_file_is_one_line_naming_the_line_and_nothing_is_written(own_run, exported, tmp_path,
                                                                       capsys, edit, expect):
    bad = _bad(exported, tmp_path, edit)
    assert main(["import-headpose", str(bad), *CI, "--run", "refused"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"error: {bad}") and expect in err[0], err
    assert not (own_run.parent / "refused").exists()


@pytest.mark.parametrize("position", ["[0.1, 0.2]", "[.nan, 0.2, 0.6]", "[0.1, .inf, 0.6]", "[0.1, 0.2, -.inf]",
                                      "[0.1, near, 0.6]", "[0.1, 0.2, 1" + "0" * 400 + "]", "[true, 0.2, 0.6]"])
def test_a_bad_toys_file_is_refused(own_run, exported, tmp_path, capsys, position):
    bad = _bad(exported, tmp_path, lambda lines: lines)
    toys = yaml.safe_load(exported[1].read_text())["toys"]
    text = "toys:\n" + "".join(f"  {name}: {position if name == 'M' else list(xyz)}\n"
                               for name, xyz in toys.items())
    (tmp_path / "bad_toys.yaml").write_text(text)
    assert main(["import-headpose", str(bad), *CI, "--run", "refused"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"error: {tmp_path / 'bad_toys.yaml'}: toys.M must be [x, y, z] "
                                               "in m, three finite numbers, got "), err
    assert len(err[0]) < 300
    assert not (own_run.parent / "refused").exists()


def test_a_csv_and_toys_with_a_byte_order_mark_read_as_without(exported, tmp_path):
    """Spreadsheet programs start UTF-8 files with a byte-order mark: the same samples."""
    import numpy as np

    from jattn.artifacts import headpose_csv

    csv_path, toys = exported
    marked = tmp_path / "marked.csv"
    marked.write_bytes(b"\xef\xbb\xbf" + csv_path.read_bytes())
    (tmp_path / "marked_toys.yaml").write_bytes(b"\xef\xbb\xbf" + toys.read_bytes())
    ours = headpose_csv.read(csv_path, toys)
    theirs = headpose_csv.read(marked, tmp_path / "marked_toys.yaml")
    assert ours.keys() == theirs.keys() and len(ours["subject"]) > 10
    for key in ours:
        np.testing.assert_array_equal(theirs[key], ours[key], err_msg=key)


def test_the_traces_are_every_frame_as_nico_tracked_it(own_run, tmp_path):
    import csv

    import numpy as np

    assert main(["export-headpose", *CI, "--out", str(tmp_path / "hp.csv"), "--traces"]) == 0
    arrays = HEADPOSE.load(own_run).arrays
    with open(tmp_path / "hp_traces.csv") as handle:
        rows = list(csv.DictReader(handle))
    assert len(rows) == len(arrays["times_s"])
    tracked = np.array([[float(r[f"tracked_{c}"]) if r[f"tracked_{c}"] else np.nan for c in "xyz"]
                        for r in rows])
    np.testing.assert_array_equal(tracked, arrays["tracked_head_pose"])  # NaN where lost, bits elsewhere
    first = int(arrays["frame_start"][1])
    assert rows[first]["episode"] == "1" and rows[first - 1]["episode"] == "0"


def test_an_imported_run_has_no_traces_to_export(own_run, exported, tmp_path, capsys):
    assert main(["import-headpose", str(exported[0]), *CI, "--run", "no-traces"]) == 0
    capsys.readouterr()
    assert main(["export-headpose", *CI, "--run", "no-traces", "--out", str(tmp_path / "x.csv"),
                 "--traces"]) == 2
    assert "holds no 10 Hz traces" in capsys.readouterr().err and not (tmp_path / "x.csv").exists()
