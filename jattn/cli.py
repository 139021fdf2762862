"""The ``jattn`` command line: a command per stage of ``jattn.registry`` (DESIGN §9), and ``draw``.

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
from jattn.registry import STAGES, Stage, producer, resolve, stage

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    help="Learning joint attention by pointing (Doniec, Sun & Scassellati 2006) in PyBullet.",
)

DEFAULT_CONFIG = Path("configs/default.yaml")
RUNS = Path("runs")
ConfigOpt = Annotated[Path, typer.Option("--config", help="Config file.")]
RunOpt = Annotated[str | None, typer.Option("--run", help="Run folder under runs/ "
                                                "[default: run.name from the config].")]
SetOpt = Annotated[list[str] | None, typer.Option(
    "--set", help="Override a config value: dotted.key=value (repeatable).")]
SeedOpt = Annotated[int | None, typer.Option("--seed", min=0, help="Seed [default: run.seed].")]
# main() reads --verbose from the raw arguments, so that it also covers errors raised
# before a command runs; the option is declared per command for --help and parsing.
VerboseOpt = Annotated[bool, typer.Option("--verbose", help="Tracebacks on errors.")]
QuietOpt = Annotated[bool, typer.Option("--quiet", help="No progress or summary output.")]
COMMON = {"config": (ConfigOpt, DEFAULT_CONFIG), "run": (RunOpt, None), "set_": (SetOpt, None),
          "seed": (SeedOpt, None), "verbose": (VerboseOpt, False), "quiet": (QuietOpt, False)}


def _load_config(options: dict[str, Any], overrides: list[str]):
    from jattn.config import load_config

    return load_config(options["config"], overrides=list(options["set_"] or []) + overrides,
                       seed=options["seed"], run=options["run"])


def _inputs(item: Stage, cfg, run_dir: Path) -> dict:
    """The stage's upstream artifacts, each checked against the config sections it must match."""
    from jattn.artifacts import load_artifact

    loaded = {}
    for inp in item.inputs:
        writer = producer(inp.artifact)
        loaded[inp.artifact] = load_artifact(run_dir, inp.artifact, writer.load().SCHEMA,
                                             cfg.section(*inp.match), rerun=f"jattn {writer.command}")
    return loaded


def _draw(item: Stage, cfg, run_dir: Path, artifacts: dict, quiet: bool) -> None:
    for figure in item.figures:
        for path in resolve(figure.draw)(cfg, artifacts, run_dir):
            _say(quiet, f"wrote {path}")


def _run_stage(item: Stage, options: dict[str, Any]) -> None:
    """Parse the stage's own options, run it, write its artifact, draw its figures."""
    from jattn.artifacts import load_artifact, write_artifact
    from jattn.core.progress import progress_bar

    overrides, keywords = [], {}
    for option in item.options:
        value = options[option.name]
        if value is None or value == []:
            continue
        if option.overrides:
            overrides += option.overrides(value)
        if option.keyword:
            keywords[option.keyword] = option.parse(value)
    cfg = _load_config(options, overrides)
    quiet, run_dir = options["quiet"], RUNS / cfg.run.name
    artifacts = _inputs(item, cfg, run_dir)
    if item.artifact:
        module = item.load()
        data = {inp.artifact: artifacts[inp.artifact] for inp in item.inputs if inp.to_run}
        arrays, metrics = module.run(cfg, **data, **keywords, progress=progress_bar(item.command, quiet))
        path = write_artifact(run_dir, item.artifact, arrays, schema=module.SCHEMA, seed=cfg.run.seed,
                              config=cfg.section(*item.sections), metrics=metrics,
                              inputs={name: run_dir / f"{name}.npz" for name in artifacts})
        shown = {key: metrics[key] for key in item.summary} if item.summary else metrics
        _say(quiet, f"wrote {path}: " + ", ".join(
            f"{key}={value:.4g}" if isinstance(value, float) else f"{key}={value}"
            for key, value in shown.items() if not isinstance(value, (dict, list))))
        for warning in metrics.get("warnings", []):
            typer.echo(f"warning: {warning}", err=True)
        artifacts[item.artifact] = load_artifact(run_dir, item.artifact, module.SCHEMA)
        if item.afterword and not quiet:
            for line in resolve(item.afterword)(arrays):
                typer.echo(line)
    _draw(item, cfg, run_dir, artifacts, quiet)


def _say(quiet: bool, text: str) -> None:
    if not quiet:
        typer.echo(text)


def _command(item: Stage):
    """A typer command for ``item``: its own options first, then the common ones."""
    parameters = []
    for option in item.options:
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
    config: ConfigOpt = DEFAULT_CONFIG, run: RunOpt = None, set_: SetOpt = None, seed: SeedOpt = None,
    verbose: VerboseOpt = False, quiet: QuietOpt = False,
) -> None:
    """Draw a stage's figures again from its artifacts (as ``make`` does when only their config
    changed)."""
    from jattn.artifacts import load_artifact

    known = [item.command for item in STAGES if item.figures]
    if command not in known:
        raise InputError(f"draw {command!r}: no such stage with figures (one of {', '.join(known)})")
    item = stage(command)
    cfg = _load_config({"config": config, "set_": set_, "seed": seed, "run": run}, [])
    run_dir = RUNS / cfg.run.name
    artifacts = _inputs(item, cfg, run_dir)
    if item.artifact:
        artifacts[item.artifact] = load_artifact(run_dir, item.artifact, item.load().SCHEMA,
                                                 cfg.section(*item.sections), rerun=f"jattn {command}")
    _draw(item, cfg, run_dir, artifacts, quiet)


def main(argv: list[str] | None = None) -> int:
    """Entry point: runs the app and turns bad input into one ``error:`` line and exit 2."""
    args = sys.argv[1:] if argv is None else argv
    verbose = "--verbose" in args
    from typer.exceptions import TyperException

    command = typer.main.get_command(app)
    try:
        command.main(args, prog_name="jattn", standalone_mode=False)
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
    return 0


if __name__ == "__main__":
    sys.exit(main())
