"""The tuning's winners as a config file: ``python -m jattn.make.tuned RUN_DIR OUT`` reads
``RUN_DIR/learners_tuning.npz/.yaml`` (checked, as every artifact is loaded) and writes ``OUT``
(``data/learners_tuned.yaml``, which ``configs/default.yaml`` extends): its ``tuned:`` section
holds the tuning's npz digest, the world it ran on (``race/tuning.world_digest``) and each
learner's winner, so that ``compare-learners`` never runs on numbers typed by hand and its report
names the search behind them. ``make tune-learners`` runs it after the search.
"""

from __future__ import annotations

import sys
from pathlib import Path

import yaml

from jattn.artifacts.kinds import LEARNERS_TUNING
from jattn.core.errors import InputError
from jattn.race.tuning import LEARNERS

HEADER = """\
# The winners of `jattn tune-learners` ({source}), written by `make tune-learners`
# (python -m jattn.make.tuned): rerun the search instead of editing. configs/default.yaml extends
# this file; learners.<name> in a config overrides a winner key by key (docs/learners.md, Tuning).
# {trials}
"""


def tuned_section(run_dir: Path) -> tuple[dict, dict]:
    """The ``tuned:`` section from the tuning artifact in ``run_dir``, and its metrics."""
    artifact = LEARNERS_TUNING.load(run_dir)
    metrics = artifact.metrics
    section = {"tuning": artifact.meta["npz_sha256"], "world": metrics["world_digest"]}
    for name in LEARNERS:
        section[name] = dict(metrics[f"best_{name}"])
    return section, metrics


def write(run_dir: Path, out: Path) -> None:
    section, metrics = tuned_section(run_dir)
    trials = ", ".join(f"{name} {metrics[f'trials_{name}']}" for name in LEARNERS)
    edges = [f"# {name}.{key}: {why}" for name in LEARNERS
             for key, why in metrics[f"best_on_edge_{name}"].items()]
    text = HEADER.format(source=run_dir / "learners_tuning.yaml",
                         trials=f"Trials per learner ({len(metrics['seeds'])} seeds each): {trials}.")
    if edges:
        text += "# Winners at an end of the ground searched (flagged: the range was too narrow):\n"
        text += "\n".join(edges) + "\n"
    text += yaml.safe_dump({"tuned": section}, sort_keys=False, default_flow_style=None, width=100)
    part = out.with_name(f".{out.name}.part")
    part.write_text(text)
    part.replace(out)


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print("usage: python -m jattn.make.tuned RUN_DIR OUT", file=sys.stderr)
        return 2
    try:
        write(Path(argv[0]), Path(argv[1]))
    except InputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
