"""Running one stage of the registry for a config into a run folder: what every ``jattn <stage>``
command does, and what a sweep does for each of its points."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager, nullcontext
from pathlib import Path
from typing import Any

from jattn.artifacts.run_folder import writing
from jattn.artifacts.store import Artifact, write_artifact
from jattn.config import Config
from jattn.core.cores import lease
from jattn.core.progress import Progress, no_progress
from jattn.registry import Stage, resolve


def load_inputs(item: Stage, config: Config, run_dir: Path) -> dict[str, Artifact | None]:
    """The stage's upstream artifacts, each checked against the config sections it must match
    (an optional one that is absent: None)."""
    loaded: dict[str, Artifact | None] = {}
    for inp in item.inputs:
        name = inp.kind.name
        if not inp.required and not (run_dir / f"{name}.npz").is_file():
            loaded[name] = None
            continue
        loaded[name] = inp.kind.load(run_dir, config, inp.match)
    return loaded


def draw_figures(item: Stage, config: Config, run_dir: Path, artifacts: dict[str, Artifact],
         say: Callable[[str], None]) -> None:
    """Draw the stage's figures from its (loaded) artifacts, under a core lease: drawing is compute
    too, and a stage's workers' cores are kept for it a moment (``core/cores``), not taken by a
    stage beside it for the length of one of its tasks."""
    with lease():
        for figure in item.figures:
            for path in resolve(figure.draw)(config, artifacts, run_dir):
                say(f"wrote {path}")


@contextmanager
def _computing(item: Stage, keywords: dict[str, Any]) -> Iterator[None]:
    """One BLAS thread in this process and in each worker it starts, and this process's core
    lease. The stages run in parallel by processes (``--jobs``, and make's two at once); a second
    BLAS thread per process on two cores only contends with them (measured beside another
    process, a 400x300 least squares: SVD 15 ms with one thread, 19 ms with two; QR 8 ms vs
    50 ms), and results do not depend on how many threads a machine would give.

    A stage in one process computes under a core lease (``core/cores``: make's stages side by
    side share the cores); one with workers leases per task in them instead, and its own
    process, which mostly waits for them, holds none."""
    from joblib import parallel_config
    from threadpoolctl import threadpool_limits

    # A stage with workers (``--jobs``, unless given as 1) leases per task; holding one here too
    # would keep a core from its own workers -- and two such stages side by side from both.
    with_workers = any(option.keyword == "jobs" for option in item.options) and keywords.get("jobs") != 1
    own = nullcontext() if with_workers else lease()
    with own, threadpool_limits(limits=1), parallel_config(backend="loky", inner_max_num_threads=1):
        yield


def run_stage(item: Stage, config: Config, run_dir: Path, keywords: dict[str, Any] | None = None,
              progress: Progress = no_progress, say: Callable[[str], None] = lambda _: None,
              warn: Callable[[str], None] = lambda _: None) -> dict:
    """Run ``item`` on the artifacts in ``run_dir``, write its artifact there and draw its figures;
    its metrics ({} for a stage without an artifact). Once its inputs are loaded, the artifact's
    writer lock is held (a second writer of it is refused at once) and the run folder checked
    writable, before the compute."""
    artifacts = load_inputs(item, config, run_dir)
    if not item.artifact:
        draw_figures(item, config, run_dir, artifacts, say)
        return {}
    module = item.load()
    with writing(run_dir, item.artifact, f"jattn {item.command}"):
        data = {inp.kind.name: artifacts[inp.kind.name] for inp in item.inputs if inp.to_run}
        keywords = {**data, **(keywords or {})}
        with _computing(item, keywords):
            began = time.perf_counter()  # once it holds its core: the wall of its own compute
            arrays, metrics = module.run(config, **keywords, progress=progress)
            wall_s = time.perf_counter() - began
        # The inputs as loaded (a file replaced since would be recorded as what was not used).
        path = write_artifact(run_dir, item.artifact, arrays, schema=item.kind.schema, seed=config.run.seed,
                              config=config.section(*item.sections), metrics=metrics,
                              inputs={name: art.meta["npz_sha256"] for name, art in artifacts.items()
                                      if art is not None}, wall_s=wall_s)
    shown = {key: metrics[key] for key in item.summary if key in metrics} if item.summary else metrics
    say(f"wrote {path}: " + ", ".join(
        f"{key}={value:.4g}" if isinstance(value, float) else f"{key}={value}"
        for key, value in shown.items() if not isinstance(value, (dict, list))))
    for warning in metrics.get("warnings", []):
        warn(f"warning: {warning}")
    artifacts[item.artifact] = item.kind.load(run_dir)
    if item.afterword:
        for line in resolve(item.afterword)(arrays):
            say(line)
    draw_figures(item, config, run_dir, artifacts, say)
    return metrics
