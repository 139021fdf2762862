import os

from jattn.make.stamps import main, stamp
from tests.conftest import CI_CONFIG


def test_stamps_are_rewritten_only_for_the_sections_that_changed(tmp_path):
    run_dir = tmp_path / "runs" / "ci"
    first = stamp(CI_CONFIG, run_dir)
    assert {path.stem for path in first} >= {"run", "world", "collect", "rbfn", "evaluate"}
    assert stamp(CI_CONFIG, run_dir) == []  # nothing changed: nothing touched
    before = {path.name: path.stat().st_mtime_ns for path in first}
    edited = tmp_path / "edited.yaml"
    edited.write_text(f"extends: {CI_CONFIG}\nevaluate:\n  repeats: 3\n")
    assert [path.name for path in stamp(edited, run_dir)] == ["evaluate.yaml"]
    assert "repeats: 3" in (run_dir / ".config" / "evaluate.yaml").read_text()
    after = {path.name: path.stat().st_mtime_ns for path in first}
    assert {name for name in before if before[name] != after[name]} == {"evaluate.yaml"}


def test_a_bad_config_is_one_error_line_and_exit_2(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(f"extends: {CI_CONFIG}\nevaluate:\n  repeats: -1\n")
    assert main([str(bad), str(tmp_path / "run")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: ") and "evaluate.repeats" in err[0]
    assert not os.path.exists(tmp_path / "run" / ".config")
