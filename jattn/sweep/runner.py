"""Running a sweep's points locally, in parallel processes (joblib), sharing upstream work.

The stages run in pipeline order, one wave per stage. In a wave, each point's
stage has a key: the digest of the config sections the stage reads (``run.name``
left out: it names a folder, it changes no number) and of its inputs' keys, which are
their producers' keys in turn -- so a key covers the sections of every stage upstream,
whether or not the sweep runs it. Points whose keys agree need the stage once: one of
them computes it -- or, on a rerun, already has it -- and the others get its files (hard
links, else copies). Each point's keys are kept in ``runs/<sweep>/<point>/.sweep/``: a
stage whose key and artifact are current is skipped, so a rerun does only what is missing
or changed. An input the sweep does not make must already be in the point, current for its
key (made by an earlier sweep with the same upstream sections), else the stage fails there
rather than run on a stale input. A stage that fails fails its point (its one-line error is
recorded) and nothing downstream of it runs there; the other points go on. On a Dask
cluster (``--scheduler``) the stages run on its workers, which need no access to this
filesystem: each gets its inputs' bytes and returns the files it wrote, which are kept
only if they are the stage's own output files.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from jattn.artifacts.store import atomic_write_bytes, commit_files, link_artifact, link_file
from jattn.config import Config
from jattn.core.cores import Leased
from jattn.core.errors import InputError
from jattn.core.paths import runs
from jattn.core.progress import Progress, no_progress
from jattn.execution import run_stage
from jattn.registry import Stage, producer, stage
from jattn.sweep.spec import Point, Sweep


@dataclass
class Outcome:
    """What became of one point: ``failed`` names the stage and the error, if any."""

    point: Point
    computed: list[str]  # stages run for this point
    reused: list[str]  # stages whose files came from another point
    skipped: list[str]  # stages already current
    failed: tuple[str, str] | None = None


def run_sweep(sweep: Sweep, jobs: int, progress: Progress = no_progress,
              client: Any = None) -> list[Outcome]:
    """Every point of ``sweep`` through its stages; what happened to each. With a Dask
    ``client``, the stages run on its cluster's workers instead of in local processes."""
    outcomes = {point.name: Outcome(point, [], [], []) for point in sweep.points}
    keys: dict[str, dict[str, str]] = {point.name: {} for point in sweep.points}
    done, total = 0, len(sweep.points) * len(sweep.stages)
    for command in sweep.stages:
        item = stage(command)
        groups: dict[str, list[Point]] = {}
        for point in sweep.points:
            if outcomes[point.name].failed:
                continue
            absent, stale = _outside_inputs(item, point, sweep, keys[point.name])
            if stale:
                outcomes[point.name].failed = (command, stale)
                done += 1
                continue
            key = _key(item, point.config, keys[point.name], absent)
            keys[point.name][command] = key
            groups.setdefault(key, []).append(point)
        # Whether each point already holds its key's output: checked once (it reads the npz).
        current = {p.name: _is_current(item, p, sweep.name, key) for key, ps in groups.items() for p in ps}
        todo = [(key, members[0]) for key, members in groups.items()
                if not any(current[p.name] for p in members)]
        tasks = [(p.config, _dir(sweep.name, p).resolve(), key) for key, p in todo]
        if client is not None:
            results = _on_cluster(client, item, tasks)
        elif len(tasks) > 1 and jobs > 1:
            from joblib import Parallel, delayed

            workers = Parallel(n_jobs=min(jobs, len(tasks)))
            # Each point computes in its worker under that worker's core lease, its stage in one
            # process (--jobs 1): workers of its own would wait for the leases the points hold.
            results = workers(delayed(Leased(_run_one))(command, *task, in_one_process=True) for task in tasks)
        else:
            results = [_run_one(command, *task) for task in tasks]
        for (key, point), error in zip(todo, results, strict=True):
            if error:
                for member in groups[key]:
                    outcomes[member.name].failed = (command, error)
            else:
                _mark(sweep.name, point, command, key)
                outcomes[point.name].computed.append(command)
                current[point.name] = True
        for key, members in groups.items():
            if not outcomes[members[0].name].failed:
                _share(item, sweep.name, key, members, current, outcomes)
            done += len(members)
            progress(done, total)
    return list(outcomes.values())


def _share(item: Stage, sweep: str, key: str, members: list[Point], current: dict[str, bool],
           outcomes: dict[str, Outcome]) -> None:
    """Give every point of a key the stage's files of one that has them (just computed or
    already current); points that had them already are recorded as skipped."""
    source = next(p for p in members if current[p.name])
    for member in members:
        if item.command in outcomes[member.name].computed:
            continue
        if current[member.name]:
            outcomes[member.name].skipped.append(item.command)
        else:
            _copy(item, _dir(sweep, source), _dir(sweep, member))
            _mark(sweep, member, item.command, key)
            outcomes[member.name].reused.append(item.command)


def _run_one(command: str, config: Config, run_dir: Path, key: str | None = None,
             in_one_process: bool = False) -> str:
    """Run one stage of one point (in a worker process, whose working directory may be another
    sweep's: ``run_dir`` is absolute); its one-line error, or ''. With its ``key``, the point is
    marked as soon as the stage is done, so that a sweep killed in the middle of a wave keeps
    what finished."""
    item = stage(command)
    one = {"jobs": 1} if in_one_process and any(option.keyword == "jobs" for option in item.options) else None
    try:
        run_stage(item, config, run_dir, one)
        if key is not None:
            _mark_dir(run_dir, command, key)
        return ""
    except InputError as exc:
        return str(exc)
    except Exception as exc:  # a point must not take the sweep down: record it, go on
        return _one_line(exc)


def _one_line(exc: Exception) -> str:
    return f"{type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}".rstrip(": ")


def _on_cluster(client: Any, item: Stage, tasks: list[tuple[Config, Path, str]]) -> list[str]:
    """Run the tasks on a Dask cluster: no shared filesystem -- each worker gets the stage's
    input files from here and sends back the files it wrote, which are written (and the point
    marked) here as each arrives."""
    from distributed import as_completed

    futures = [client.submit(_run_remote, item.command, config, _read_files(_inputs(item), run_dir),
                             pure=False) for config, run_dir, _ in tasks]
    errors: dict[int, str] = {}
    index = {future.key: k for k, future in enumerate(futures)}
    for future in as_completed(futures):
        k = index[future.key]
        _, run_dir, key = tasks[k]
        try:
            result = future.result()
        except Exception as exc:  # a worker lost, or the task's own error: that point's failure
            errors[k] = _one_line(exc)
            continue
        errors[k] = _receive(item, run_dir, key, result)
    return [errors[k] for k in range(len(tasks))]


def _receive(item: Stage, run_dir: Path, key: str, result: Any) -> str:
    """Keep what a worker sent back for one point -- ``(error, {name: bytes})`` -- and mark the
    point if the stage succeeded; the point's error, or ''. The names must be the stage's own
    output files (``_outputs``): anything else (another file, a path out of the point's
    folder) fails the point and nothing is written."""
    if not (isinstance(result, tuple) and len(result) == 2 and isinstance(result[0], str)
            and isinstance(result[1], dict)):
        return f"the worker sent back {type(result).__name__}, not (error, files)"
    error, files = result
    expected = set(_outputs(item))
    for name, data in files.items():
        if name not in expected:
            return (f"the worker sent back a file {str(name)!r}, which is not one of {item.command}'s "
                    f"outputs ({', '.join(sorted(expected))}); nothing of it was written")
        if not isinstance(data, bytes):
            return f"the worker sent back {name} as {type(data).__name__}, not bytes; nothing of it was written"
    artifact = {f"{item.artifact}.npz", f"{item.artifact}.yaml"} if item.artifact else set()
    if artifact & set(files):
        if not artifact <= set(files):
            return f"the worker sent back only {', '.join(sorted(artifact & set(files)))}; nothing was written"
        try:
            commit_files(run_dir, item.artifact, files[f"{item.artifact}.npz"], files[f"{item.artifact}.yaml"])
        except InputError as exc:
            return f"the worker's artifact was refused: {exc}".splitlines()[0]
    for name, data in files.items():
        if name not in artifact:
            atomic_write_bytes(run_dir / name, data)
    if not error:
        _mark_dir(run_dir, item.command, key)
    return error


def _run_remote(command: str, config: Config, inputs: dict[str, bytes]) -> tuple[str, dict[str, bytes]]:
    """On a worker: the stage in a scratch run folder holding ``inputs``; its error and files."""
    import tempfile

    with tempfile.TemporaryDirectory(prefix="jattn-sweep-") as scratch:
        run_dir = Path(scratch)
        for name, data in inputs.items():
            (run_dir / name).parent.mkdir(parents=True, exist_ok=True)
            (run_dir / name).write_bytes(data)
        error = _run_one(command, config, run_dir)
        return error, ({} if error else _read_files(_outputs(stage(command)), run_dir))


def _inputs(item: Stage) -> list[str]:
    return [f"{inp.kind.name}.{ext}" for inp in item.inputs for ext in ("npz", "yaml")]


def _outputs(item: Stage) -> list[str]:
    names = [f"{item.artifact}.npz", f"{item.artifact}.yaml"] if item.artifact else []
    return names + [name for figure in item.figures for name in figure.files]


def _read_files(names: list[str], run_dir: Path) -> dict[str, bytes]:
    return {name: (run_dir / name).read_bytes() for name in names if (run_dir / name).is_file()}


def _key(item: Stage, config: Config, upstream: dict[str, str] | None = None,
         absent: frozenset[str] = frozenset()) -> str:
    """The stage's key for ``config``: its sections and those its figures read beyond them (a
    figure is an output too), and each input's key -- ``upstream``'s (this sweep's keys so far)
    where given, else its producer's key for ``config``, and so on up: every upstream stage's
    sections count, run by the sweep or not. ``absent``: optional inputs the point does not hold."""
    upstream = upstream or {}
    sections = config.section(*item.sections, *(name for f in item.figures for name in f.sections))
    if "run" in sections:
        sections["run"] = {k: v for k, v in dict(sections["run"]).items() if k != "name"}
    inputs = {inp.kind.name: "absent" if inp.kind.name in absent else
              upstream.get(inp.kind.writer) or _key(producer(inp.kind), config, upstream)
              for inp in item.inputs}
    text = json.dumps({"stage": item.command, "sections": sections, "inputs": inputs},
                      sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _outside_inputs(item: Stage, point: Point, sweep: Sweep,
                    upstream: dict[str, str]) -> tuple[frozenset[str], str]:
    """The stage's inputs that no stage of the sweep makes must already be in the point, made for
    this point's config: (the optional ones it does not hold, the error if one is stale or missing)."""
    absent = set()
    for inp in item.inputs:
        writer = producer(inp.kind)
        if writer.command in sweep.stages:
            continue
        if _holds(writer, point, sweep.name, _key(writer, point.config, upstream)):
            continue
        if not inp.required and not (_dir(sweep.name, point) / f"{inp.kind.name}.npz").exists():
            absent.add(inp.kind.name)
            continue
        return frozenset(), (f"{inp.kind.name}.npz is not {writer.command}'s output for this point's config "
                             "(missing, made with other config sections, or not by a sweep); add "
                             f"{writer.command} to the sweep's stages")
    return frozenset(absent), ""


def _dir(sweep: str, point: Point) -> Path:
    return runs() / sweep / point.name


def _key_file(sweep: str, point: Point, command: str) -> Path:
    return _dir(sweep, point) / ".sweep" / f"{command}.key"


def _is_current(item: Stage, point: Point, sweep: str, key: str) -> bool:
    """Whether the point already holds this stage's output for ``key`` (files present, intact)."""
    return _holds(item, point, sweep, key) and all(
        (_dir(sweep, point) / name).is_file() for figure in item.figures for name in figure.files)


def _holds(item: Stage, point: Point, sweep: str, key: str) -> bool:
    """Whether the point holds this stage's artifact for ``key`` (marked, and intact)."""
    marker = _key_file(sweep, point, item.command)
    if not marker.is_file() or marker.read_text().strip() != key:
        return False
    if item.kind:
        try:
            item.kind.load(_dir(sweep, point))
        except InputError:
            return False
    return True


def _mark(sweep: str, point: Point, command: str, key: str) -> None:
    _mark_dir(_dir(sweep, point), command, key)


def _mark_dir(run_dir: Path, command: str, key: str) -> None:
    """Record that ``run_dir`` holds ``command``'s output for ``key`` (after the files are written)."""
    atomic_write_bytes(run_dir / ".sweep" / f"{command}.key", (key + "\n").encode())


def _copy(item: Stage, source: Path, target: Path) -> None:
    """The stage's files from one point to another (hard links where the filesystem allows): its
    artifact replaced as a whole, as a write replaces it, then its figures."""
    if item.artifact:
        link_artifact(source, target, item.artifact)
    for name in _outputs(item):
        if not name.startswith(f"{item.artifact}."):
            link_file(source / name, target / name)
