"""The last bad inputs (issue 24): each refused by the CLI with one ``error:`` line naming the
flag, file or key, exit code 2, and nothing written."""

import pytest

from jattn.cli import main
from jattn.figures import video_film
from tests.conftest import CI_CONFIG

HUGE = "1" + "0" * 400  # beyond any float
INT64_MAX = 2**63 - 1


def _files(tmp):
    """Files the cases need, in the test's folder: the paths as the user would type them."""
    (tmp / "configs").mkdir()
    (tmp / "empty.yaml").write_text("# nothing yet\n")
    (tmp / "binary.yaml").write_bytes(b"\x89PNG\r\n\x1a\n\xff\xfe\x00")
    (tmp / "table.yaml").write_text("subject,split\nA,0\n")
    (tmp / "folder_base.yaml").write_text("extends: configs\n")
    (tmp / "a_file").write_text("not a folder\n")
    (tmp / "figures").mkdir()


@pytest.mark.parametrize(("args", "expect"), [
    # 1. infinity is refused as NaN is, in every float key
    (["babble", "--set", "world.toys.LL.x_m=.inf"], "world.toys.LL.x_m must be a finite number, got inf"),
    (["babble", "--set", "world.camera.far_m=.inf"], "world.camera.far_m must be a finite number, got inf"),
    (["babble", "--set", "world.camera.near_m=-.inf"], "world.camera.near_m must be a finite number, got -inf"),
    (["babble", "--set", "babble.extended_share=.nan"],
     "babble.extended_share must be a finite number, got NaN"),
    # 2. integers beyond a float, or beyond numpy's int64 for int keys without an upper bound
    (["babble", "--set", f"babble.extended_share={HUGE}"],
     "babble.extended_share must be a finite number, got an integer of 401 digits"),
    (["babble", "--set", f"run.seed={INT64_MAX + 1}"], f"run.seed must be <= {INT64_MAX}, got {INT64_MAX + 1}"),
    (["babble", "--set", f"learners.reinforcement_session_steps={HUGE}"],
     f"learners.reinforcement_session_steps must be <= {INT64_MAX}, got an integer of 401 digits"),
    (["babble", "--set", "learners.seeds=[0, .inf]"], "learners.seeds[1] must be int, got float inf"),
    (["babble", "--set", "run.seed=1" + "0" * 5000], "the value cannot be read (Exceeds the limit"),
    # 7. the override the user typed is the one named, not the stage option's
    (["babble", "--set", "babble=5", "--samples", "3"],
     "--set 'babble=5': babble is a section; set one of its keys, e.g. babble.samples=..."),
    (["babble", "--set", "world.toys.LL=0.3"], "--set 'world.toys.LL=0.3': world.toys.LL is a section"),
    (["babble", "--samples", "200000"], "--samples 200000: babble.samples must be <= 100000, got 200000"),
    # 10. a key path through a value that is not a section (in the file, or only in the schema)
    (["babble", "--set", "run.seed.x=1"], "--set 'run.seed.x=1': run.seed is not a section"),
    (["babble", "--set", "babble.samples.x=1"], "--set 'babble.samples.x=1': babble.samples is not a section"),
    # 6, 8, 10. config files that are not one
    (["babble", "--config", "empty.yaml"], "empty.yaml is empty: a config needs sections; start from "
                                           "`extends: default.yaml`"),
    (["babble", "--config", "configs"], "--config configs is a folder; pass a config file, e.g. "
                                        "configs/default.yaml"),
    (["babble", "--config", "folder_base.yaml"],
     "folder_base.yaml: extends configs, a folder; name a config file"),
    (["babble", "--config", "binary.yaml"], "binary.yaml: not a UTF-8 text file"),
    (["babble", "--config", "table.yaml"], "table.yaml: the top level must be a mapping of sections"),
    # 9. video --out, refused before any replay (there is no run here to replay)
    (["video", "--out", "figures"], "--out figures is a folder; pass a file name ending .mp4"),
    (["video", "--out", "film.avi"], "--out film.avi: the film is an MP4; pass a file name ending .mp4"),
    (["video", "--out", "film"], "--out film: the film is an MP4"),
    (["video", "--out", "a_file/film.mp4"], "a_file is a file, not a folder"),
])
def test_each_bad_input_is_one_line_naming_it(capsys, in_tmp, args, expect):
    _files(in_tmp)
    before = sorted(path.relative_to(in_tmp) for path in in_tmp.rglob("*"))
    if "--config" not in args:
        args = [*args, "--config", str(CI_CONFIG)]
    code = main([*args, "--quiet"])
    out, err = capsys.readouterr()
    lines = err.strip().splitlines()
    assert code == 2, err
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    assert expect in lines[0], lines[0]
    assert "Traceback" not in out + err
    assert len(lines[0]) < 300, "a long value is shortened"
    assert "babble.samples=3" not in lines[0], "only what the user typed is quoted"
    assert sorted(path.relative_to(in_tmp) for path in in_tmp.rglob("*")) == before, "nothing written"


def test_an_out_in_folders_not_there_yet_is_fine_and_the_help_says_so(capsys, tmp_path):
    out = tmp_path / "not" / "yet" / "film.mp4"
    video_film.check_out(out)  # the film's folders are made when it is written
    video_film.check_out(tmp_path / "FILM.MP4")
    assert not (tmp_path / "not").exists()
    assert main(["video", "--help"]) == 0
    assert "folders are created" in " ".join(capsys.readouterr().out.replace("│", " ").split())
