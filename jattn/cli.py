"""The ``jattn`` command line: a command per stage of ``jattn.registry`` (docs/design.md §7), and ``draw``.

Every stage command takes the same options (config, run, overrides, seed, verbose,
quiet) and its own from the registry; it loads the config and the upstream
artifacts, calls the stage, writes its artifact and draws its figures. Heavy
modules (numpy, pybullet, cv2, matplotlib) are imported only once a command runs,
so that ``jattn --help`` stays fast.
"""

from __future__ import annotations

import inspect
import sys
import traceback
from pathlib import Path
from typing import Annotated, Any

import typer

from jattn.core.errors import InputError
from jattn.registry import STAGES, Stage, stage

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    rich_markup_mode=None,  # help texts say "[default: ...]", which rich markup would swallow
    help="Learning joint attention by pointing (Doniec, Sun & Scassellati 2006) in PyBullet.",
)

ConfigOpt = Annotated[Path | None, typer.Option("--config", help="Config file [default: the project's "
                                                 "configs/default.yaml].")]
RunOpt = Annotated[str | None, typer.Option("--run", help="Run folder under runs/ "
                                                "[default: run.name from the config].")]
SetOpt = Annotated[list[str] | None, typer.Option(
    "--set", help="Override a config value: dotted.key=value (repeatable).")]
SeedOpt = Annotated[int | None, typer.Option("--seed", min=0, help="Seed [default: run.seed].")]
# main() reads --verbose from the raw arguments, so that it also covers errors raised
# before a command runs; the option is declared per command for --help and parsing.
VerboseOpt = Annotated[bool, typer.Option("--verbose", help="Tracebacks on errors.")]
QuietOpt = Annotated[bool, typer.Option("--quiet", help="No progress or summary output.")]
COMMON = {"config": (ConfigOpt, None), "run": (RunOpt, None), "set_": (SetOpt, None),
          "seed": (SeedOpt, None), "verbose": (VerboseOpt, False), "quiet": (QuietOpt, False)}


def _load_config(options: dict[str, Any], overrides: list[tuple[str, str]]):
    """The config of ``options``; ``overrides``: (a stage option as typed, its override) pairs."""
    from jattn.config import load_config
    from jattn.core.paths import default_config

    return load_config(options["config"] or default_config(), overrides=list(options["set_"] or []),
                       option_overrides=overrides, seed=options["seed"], run=options["run"])


def _run_stage(item: Stage, options: dict[str, Any]) -> None:
    """Parse the stage's own options, run it, write its artifact, draw its figures."""
    from jattn.core.paths import run_folder
    from jattn.core.progress import progress_bar
    from jattn.execution import run_stage

    overrides, keywords = [], {}
    for option in item.options:
        value = options[option.name]
        if value is None or value == []:
            continue
        if option.overrides:
            overrides += [(f"{option.flag} {value}", override) for override in option.overrides(value)]
        if option.keyword:
            keywords[option.keyword] = option.parse(value)
    cfg = _load_config(options, overrides)
    quiet = options["quiet"]
    run_stage(item, cfg, run_folder(cfg.run.name), keywords, progress_bar(item.command, quiet),
              say=lambda text: _say(quiet, text), warn=lambda text: typer.echo(text, err=True))


def _say(quiet: bool, text: str) -> None:
    if not quiet:
        typer.echo(text)


def _command(item: Stage):
    """A typer command for ``item``: its own options first, then the common ones."""
    parameters = []
    for option in item.options:
        if option.kind is bool:  # a flag: present or not
            flag = Annotated[bool, typer.Option(option.flag, help=option.help)]
            parameters.append((option.name, flag, False))
            continue
        kind = list[str] | None if option.repeatable else option.kind | None
        extra = {"min": option.minimum} if option.minimum is not None else {}
        parameters.append((option.name, Annotated[kind, typer.Option(option.flag, help=option.help, **extra)],
                           None))
    parameters += [(name, annotation, default) for name, (annotation, default) in COMMON.items()]

    def command(**options: Any) -> None:
        _run_stage(item, options)

    command.__signature__ = inspect.Signature([
        inspect.Parameter(name, inspect.Parameter.KEYWORD_ONLY, default=default, annotation=annotation)
        for name, annotation, default in parameters])
    command.__annotations__ = {name: annotation for name, annotation, _ in parameters}
    command.__doc__ = item.help
    return command


for _item in STAGES:
    app.command(_item.command)(_command(_item))


@app.command()
def draw(
    command: Annotated[str, typer.Argument(help="The stage whose figures to draw again, e.g. point.")],
    config: ConfigOpt = None, run: RunOpt = None, set_: SetOpt = None, seed: SeedOpt = None,
    verbose: VerboseOpt = False, quiet: QuietOpt = False,
) -> None:
    """Draw a stage's figures again from its artifacts (as ``make`` does when only their config
    changed)."""
    from jattn.core.paths import run_folder
    from jattn.execution import draw_figures, load_inputs

    known = [item.command for item in STAGES if item.figures]
    if command not in known:
        raise InputError(f"draw {command!r}: no such stage with figures (one of {', '.join(known)})")
    item = stage(command)
    cfg = _load_config({"config": config, "set_": set_, "seed": seed, "run": run}, [])
    run_dir = run_folder(cfg.run.name)
    artifacts = load_inputs(item, cfg, run_dir)
    if item.kind:
        artifacts[item.artifact] = item.kind.load(run_dir, cfg)
    draw_figures(item, cfg, run_dir, artifacts, lambda text: _say(quiet, text))


@app.command()
def sweep(
    file: Annotated[Path | None, typer.Argument(help="Sweep file (configs/sweeps/*.yaml) [default: the "
                                                "whole pipeline of --config over --seeds].")] = None,
    config: Annotated[Path | None, typer.Option("--config", help="Base config [default: the file's "
                                                "config:, else configs/default.yaml]; given, it "
                                                "replaces the file's.")] = None,
    seeds: Annotated[str | None, typer.Option("--seeds", help="Seeds, e.g. 0-3 or 0,2,5 [default: the "
                                              "file's, else 0].")] = None,
    jobs: Annotated[int, typer.Option("--jobs", min=1, help="Points run in parallel processes.")] = 1,
    name: Annotated[str | None, typer.Option("--name", help="runs/<name>/ [default: the file's name, "
                                             "else 'sweep'].")] = None,
    scheduler: Annotated[str | None, typer.Option("--scheduler", help="A Dask scheduler's address "
                                                  "(tcp://host:8786) to run the points on its workers; "
                                                  "needs `pip install jattn[cluster]`.")] = None,
    set_: SetOpt = None, verbose: VerboseOpt = False, quiet: QuietOpt = False,
) -> None:
    """Run stages over a grid of config overrides x seeds, sharing upstream work; sweep.csv/.yaml."""
    import time

    from jattn.config import RUN_NAME
    from jattn.core.progress import progress_bar
    from jattn.sweep.results import unknown_metrics, write_results
    from jattn.sweep.runner import run_sweep
    from jattn.sweep.spec import load_sweep, parse_seeds

    began = time.perf_counter()
    if name is not None and not RUN_NAME.fullmatch(name) or (name and "/" in name):
        raise InputError(f"--name {name!r}: one plain folder name under runs/")
    plan = load_sweep(file, config, parse_seeds(seeds) if seeds else None, list(set_ or []), name)
    client = _dask_client(scheduler) if scheduler else None
    try:
        outcomes = run_sweep(plan, jobs, progress_bar("sweep", quiet), client)
    finally:
        if client is not None:
            client.close()
    for path in write_results(plan, outcomes, time.perf_counter() - began):
        _say(quiet, f"wrote {path}")
    failed = [o for o in outcomes if o.failed]
    work = sum(len(o.computed) for o in outcomes)
    _say(quiet, f"{len(outcomes) - len(failed)} of {len(outcomes)} points complete; {work} stage runs, "
                f"{sum(len(o.reused) for o in outcomes)} shared, {sum(len(o.skipped) for o in outcomes)} "
                "already current")
    for outcome in failed:
        typer.echo(f"failed: {outcome.point.name} in {outcome.failed[0]}: {outcome.failed[1]}", err=True)
    # A metric's name is known only once an artifact holds it: the results are written, the
    # mistake is one error line (exit 2), after any failed points.
    unknown = unknown_metrics(plan, outcomes)
    if unknown:
        raise InputError(unknown)
    if failed:
        raise typer.Exit(1)


@app.command()
def calibrate(
    file: Annotated[Path, typer.Argument(help="Calibration file [default: the project's "
                                         "configs/calibrations/doniec2006.yaml].")] = None,
    jobs: Annotated[int, typer.Option("--jobs", min=1, help="Design points run in parallel processes.")] = 1,
    scheduler: Annotated[str | None, typer.Option("--scheduler", help="A Dask scheduler's address "
                                                  "(tcp://host:8786) to run the design points on its "
                                                  "workers; needs `pip install jattn[cluster]`.")] = None,
    verbose: VerboseOpt = False, quiet: QuietOpt = False,
) -> None:
    """History-match the invented parameters against the paper's numbers (docs/calibration.md):
    runs/<name>/calibration.npz/.yaml, figures/calibration.png, fitted.yaml, worlds.yaml."""
    from jattn.calibration.history import run_calibration
    from jattn.calibration.record import write
    from jattn.calibration.spec import load_calibration
    from jattn.core.paths import calibration_file, run_folder
    from jattn.core.progress import progress_bar

    calibration = load_calibration(file or calibration_file())
    client = _dask_client(scheduler) if scheduler else None
    try:
        found = run_calibration(calibration, jobs, progress_bar("calibrate", quiet), client,
                                lambda text: _say(quiet, text))
    finally:
        if client is not None:
            client.close()
    for path in write(calibration, found, run_folder(calibration.name)):
        _say(quiet, f"wrote {path}")


def _dask_client(address: str):
    """A client of the Dask scheduler at ``address``, or one clear line why not. A ``tls://``
    address takes its certificates from Dask's config (``distributed.comm.tls.*``; docs/sweeps.md)."""
    try:
        from distributed import Client
        from distributed.security import Security
    except ImportError:
        raise InputError("--scheduler needs dask's distributed package: pip install 'jattn[cluster]'") from None
    security = Security()
    if address.startswith("tls://") and not (security.tls_ca_file and security.tls_client_cert):
        raise InputError(f"--scheduler {address!r}: a tls:// scheduler needs Dask's TLS settings "
                         "distributed.comm.tls.ca-file, .client.cert and .client.key (in ~/.config/dask/, or "
                         "DASK_DISTRIBUTED__COMM__TLS__CA_FILE=... and so on); see docs/sweeps.md")
    try:
        return Client(address, timeout="10s")  # its security from the same config
    except (OSError, TimeoutError, ValueError) as exc:
        raise InputError(f"--scheduler {address!r}: cannot reach a Dask scheduler there "
                         f"({str(exc).splitlines()[0] if str(exc) else type(exc).__name__})") from None


@app.command("export-headpose")
def export_headpose(
    out: Annotated[Path | None, typer.Option("--out", help="The CSV to write [default: "
                                             "runs/<run>/headpose.csv]; "
                                             "its toys go beside it as <name>_toys.yaml.")] = None,
    traces: Annotated[bool, typer.Option("--traces", help="Also every episode's 10 Hz head track, as "
                                         "<name>_traces.csv.")] = False,
    config: ConfigOpt = None, run: RunOpt = None, set_: SetOpt = None, seed: SeedOpt = None,
    verbose: VerboseOpt = False, quiet: QuietOpt = False,
) -> None:
    """Write a run's head-pose samples as CSV (one row per episode) and its toys as YAML."""
    from jattn.artifacts import headpose_csv
    from jattn.artifacts.kinds import HEADPOSE
    from jattn.core.paths import run_folder

    cfg = _load_config({"config": config, "set_": set_, "seed": seed, "run": run}, [])
    run_dir = run_folder(cfg.run.name)
    headpose = HEADPOSE.load(run_dir)
    out = out or run_dir / "headpose.csv"
    toys = out.with_name(f"{out.stem}_toys.yaml")
    if traces and "frame_start" not in headpose.arrays:
        raise InputError(f"--traces: {run_dir / 'headpose.npz'} holds no 10 Hz traces (it was imported "
                         "from a file)")
    rows = headpose_csv.export(headpose.arrays, out, toys)
    _say(quiet, f"wrote {out} ({rows} rows) and {toys}")
    if traces:
        path = out.with_name(f"{out.stem}_traces.csv")
        _say(quiet, f"wrote {path} ({headpose_csv.export_traces(headpose.arrays, path)} frames)")


@app.command("import-headpose")
def import_headpose(
    file: Annotated[Path, typer.Argument(help="A headpose CSV (the columns export-headpose writes).")],
    toys: Annotated[Path | None, typer.Option("--toys", help="The toys file [default: <FILE stem>_toys.yaml "
                                              "beside it].")] = None,
    config: ConfigOpt = None, run: RunOpt = None, set_: SetOpt = None, seed: SeedOpt = None,
    verbose: VerboseOpt = False, quiet: QuietOpt = False,
) -> None:
    """Turn a headpose CSV (e.g. recorded from real people) into a run's headpose artifact, for
    train-rbfn and evaluate (which then skip what needs the simulator)."""
    import numpy as np

    from jattn.artifacts import headpose_csv
    from jattn.artifacts.digests import sha256_file
    from jattn.artifacts.kinds import HEADPOSE
    from jattn.artifacts.run_folder import writing
    from jattn.artifacts.store import write_artifact
    from jattn.core.paths import run_folder

    cfg = _load_config({"config": config, "set_": set_, "seed": seed, "run": run}, [])
    toys = toys or file.with_name(f"{file.stem}_toys.yaml")
    settings = cfg.evaluate
    arrays = headpose_csv.read(file, toys, settings.same_subject_train + settings.same_subject_test)
    valid = arrays["sample_valid"]
    delays = arrays["delay_estimated_s"][np.isfinite(arrays["delay_estimated_s"])]
    metrics = {"source": "file", "source_csv": str(file), "source_csv_sha256": sha256_file(file),
               "source_toys": str(toys), "source_toys_sha256": sha256_file(toys),
               "episodes": int(len(valid)), "samples": int(valid.sum()),
               "delay_mean_s": float(delays.mean()) if len(delays) else None,
               "delay_sd_s": float(delays.std()) if len(delays) else None}
    run_dir = run_folder(cfg.run.name)
    with writing(run_dir, HEADPOSE.name, "jattn import-headpose"):
        path = write_artifact(run_dir, HEADPOSE.name, arrays, schema=HEADPOSE.schema, seed=cfg.run.seed,
                              config=cfg.section(*HEADPOSE.sections), metrics=metrics)
    _say(quiet, f"wrote {path}: {metrics['samples']} samples of {len(arrays['subject_names'])} subjects "
                f"from {file}")


@app.command()
def video(
    episode: Annotated[int | None, typer.Option("--episode", min=0, help="The episode to film (its index in "
                                                "headpose.npz, as in headpose.csv).")] = None,
    subject: Annotated[str | None, typer.Option("--subject", help="Film her first episode (with --toy: her "
                                                "first at that toy).")] = None,
    toy: Annotated[str | None, typer.Option("--toy", help="A toy's name in world.toys (e.g. M).")] = None,
    out: Annotated[Path | None, typer.Option("--out", help="The MP4 to write, for one episode; its folders "
                                             "are created [default: "
                                             "runs/<run>/videos/<subject>_episode<K>.mp4].")] = None,
    closed_loop: Annotated[bool, typer.Option("--closed-loop", help="Then one caregiver-led trial with the "
                                              "same caregiver (needs rbfn.npz).")] = False,
    gif: Annotated[bool, typer.Option("--gif", help="Also a half-size GIF beside each MP4.")] = False,
    still: Annotated[float | None, typer.Option("--still", min=0.0, help="Also the frame this many s into "
                                                "the film as a PNG beside each MP4.")] = None,
    gui: Annotated[bool, typer.Option("--gui", help="Show it in PyBullet's window too, in real time "
                                      "(needs a display).")] = False,
    config: ConfigOpt = None, run: RunOpt = None, set_: SetOpt = None, seed: SeedOpt = None,
    verbose: VerboseOpt = False, quiet: QuietOpt = False,
) -> None:
    """Film robot-led episodes of a run as MP4 (10 frames per simulated second): the observer's view,
    Nico's eyes with what it detects, her head speed as in Fig. 4 [default: one episode per
    caregiver style, the one Fig. 4 shows]."""
    from jattn.artifacts.kinds import HEADPOSE, RBFN, REACH_MODEL
    from jattn.core.paths import run_folder
    from jattn.core.progress import progress_bar
    from jattn.figures import video as films
    from jattn.world.bullet import require_display

    if gui:
        require_display()
    if out is not None:
        films.check_out(out)
    cfg = _load_config({"config": config, "set_": set_, "seed": seed, "run": run}, [])
    run_dir = run_folder(cfg.run.name)
    headpose = HEADPOSE.load(run_dir, cfg)
    reach_model = REACH_MODEL.load(run_dir, cfg, ("world",))
    rbfn = RBFN.load(run_dir, cfg) if closed_loop else None
    chosen = films.episodes_to_film(headpose.arrays, list(cfg.world.toys), episode, subject, toy)
    for path in films.film(cfg, run_dir, headpose, reach_model, rbfn, chosen, out, gif, gui, still,
                           progress_bar("video", quiet), lambda text: _say(quiet, text)):
        _say(quiet, f"wrote {path}")


def main(argv: list[str] | None = None) -> int:
    """Entry point: runs the app and turns bad input into one ``error:`` line and exit 2."""
    args = sys.argv[1:] if argv is None else argv
    verbose = "--verbose" in args
    from typer.exceptions import TyperException

    command = typer.main.get_command(app)
    try:
        # Without standalone mode, an Exit (as a failed sweep raises) comes back as its code.
        code = command.main(args, prog_name="jattn", standalone_mode=False)
    except TyperException as exc:
        code = getattr(exc, "exit_code", 2)
        message = exc.format_message() if hasattr(exc, "format_message") else str(exc)
        if code:
            typer.echo(f"error: {message.strip().splitlines()[0]} (see jattn --help)", err=True)
        return int(code)
    except InputError as exc:
        if verbose:
            traceback.print_exc()
        typer.echo(f"error: {exc}", err=True)
        return 2
    except KeyboardInterrupt:
        typer.echo("error: interrupted; nothing was written for the unfinished stage", err=True)
        return 130
    except OSError as exc:  # what the filesystem refused where no check could know it before
        if verbose:
            traceback.print_exc()
        where = f"{exc.filename}: " if exc.filename else ""
        typer.echo(f"error: {where}{exc.strerror or type(exc).__name__} (--verbose for where)", err=True)
        return 2
    return code if isinstance(code, int) else 0


if __name__ == "__main__":
    sys.exit(main())
