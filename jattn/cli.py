"""The ``jattn`` command line: one thin command per pipeline stage (DESIGN §9).

Commands parse their options, load the config, call the stage and write its
outputs. Heavy modules (pybullet, cv2, matplotlib) are imported inside the
commands so that ``jattn --help`` stays fast.
"""

from __future__ import annotations

import sys
import traceback
from pathlib import Path
from typing import Annotated

import typer

from jattn.errors import InputError

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    help="Learning joint attention by pointing (Doniec, Sun & Scassellati 2006) in PyBullet.",
)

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
DEFAULT_CONFIG = Path("configs/default.yaml")
RUNS = Path("runs")


def _load(config: Path, overrides: list[str] | None, seed: int | None, run: str | None):
    from jattn.config import load_config

    return load_config(config, overrides=overrides, seed=seed, run=run)


def _save(cfg, stage, name: str, arrays: dict, metrics: dict, quiet: bool,
          upstream: tuple[str, ...] = ()) -> Path:
    """Write a stage's artifact (its schema, sections and upstream digests) and say so (the
    stage's ``SUMMARY`` metrics, if it names some, else all of them)."""
    from jattn.artifacts import write_artifact

    run_dir = RUNS / cfg.run.name
    path = write_artifact(run_dir, name, arrays, schema=stage.SCHEMA, seed=cfg.run.seed,
                          config=cfg.section(*stage.SECTIONS), metrics=metrics,
                          inputs={item: run_dir / f"{item}.npz" for item in upstream})
    shown = getattr(stage, "SUMMARY", None)
    _summary(quiet, path, {key: metrics[key] for key in shown} if shown else metrics)
    for warning in metrics.get("warnings", []):
        typer.echo(f"warning: {warning}", err=True)
    return path


def _summary(quiet: bool, path: Path, metrics: dict) -> None:
    if quiet:
        return
    shown = ", ".join(f"{key}={value:.4g}" if isinstance(value, float) else f"{key}={value}"
                      for key, value in metrics.items() if not isinstance(value, (dict, list)))
    typer.echo(f"wrote {path}: {shown}")


@app.command()
def babble(
    samples: Annotated[int | None, typer.Option(
        "--samples", min=1, help="Babbling samples [default: babble.samples].")] = None,
    config: ConfigOpt = DEFAULT_CONFIG, run: RunOpt = None, set_: SetOpt = None,
    seed: SeedOpt = None, verbose: VerboseOpt = False, quiet: QuietOpt = False,
) -> None:
    """Motor babbling: random arm poses, the hand located by stereo vision."""
    overrides = list(set_ or []) + ([f"babble.samples={samples}"] if samples is not None else [])
    cfg = _load(config, overrides, seed, run)
    from jattn.progress import progress_bar
    from jattn.stages import babble as stage

    arrays, metrics = stage.run(cfg, progress_bar("babble", quiet))
    _save(cfg, stage, "babble", arrays, metrics, quiet)


@app.command("train-reach")
def train_reach(
    config: ConfigOpt = DEFAULT_CONFIG, run: RunOpt = None, set_: SetOpt = None,
    seed: SeedOpt = None, verbose: VerboseOpt = False, quiet: QuietOpt = False,
) -> None:
    """Learn the arm's forward model from babbling (network chosen by cross-validation)."""
    cfg = _load(config, set_, seed, run)
    from jattn.artifacts import load_artifact
    from jattn.progress import progress_bar
    from jattn.stages import babble as upstream
    from jattn.stages import train_reach as stage

    babble_data = load_artifact(RUNS / cfg.run.name, "babble", upstream.SCHEMA, cfg.section("world"))
    arrays, metrics = stage.run(cfg, babble_data, progress_bar("train-reach", quiet))
    _save(cfg, stage, "reach_model", arrays, metrics, quiet, upstream=("babble",))


@app.command()
def point(
    target: Annotated[list[str] | None, typer.Option(
        "--target", help="Also reach/point at X,Y,Z (m, robot frame; repeatable).")] = None,
    config: ConfigOpt = DEFAULT_CONFIG, run: RunOpt = None, set_: SetOpt = None,
    seed: SeedOpt = None, verbose: VerboseOpt = False, quiet: QuietOpt = False,
) -> None:
    """Reach for targets in reach, point at the toys and at targets beyond reach; Fig. 2."""
    extra_targets = [_parse_point("--target", text) for text in target or []]
    cfg = _load(config, set_, seed, run)
    from jattn.artifacts import load_artifact
    from jattn.figures import fig2
    from jattn.progress import progress_bar
    from jattn.stages import point as stage
    from jattn.stages import train_reach as upstream

    run_dir = RUNS / cfg.run.name
    model = load_artifact(run_dir, "reach_model", upstream.SCHEMA, cfg.section("world"))
    arrays, metrics = stage.run(cfg, model, progress_bar("point", quiet), extra_targets)
    _save(cfg, stage, "pointing", arrays, metrics, quiet, upstream=("reach_model",))
    figures = fig2.render(cfg, load_artifact(run_dir, "pointing", stage.SCHEMA), run_dir / "figures")
    if not quiet:
        for index in stage.given_targets(arrays):
            typer.echo(f"target {arrays['target_m'][index].round(3).tolist()}: "
                       f"{'visual feedback' if arrays['feedback'][index] else 'model only'}, "
                       f"hand {arrays['final_error_mm'][index]:.1f} mm from it, "
                       f"pointing {arrays['pointing_error_deg'][index]:.1f} deg off, "
                       f"elbow cut {'yes' if arrays['elbow_cut_tick'][index] >= 0 else 'no'}")
        typer.echo(f"wrote {figures[-1]} and {len(figures) - 1} per-toy images")


@app.command("reach-curve")
def reach_curve(
    config: ConfigOpt = DEFAULT_CONFIG, run: RunOpt = None, set_: SetOpt = None,
    seed: SeedOpt = None, verbose: VerboseOpt = False, quiet: QuietOpt = False,
) -> None:
    """Forward-model and reaching error against the babbling budget (figures/reach_curve.png)."""
    cfg = _load(config, set_, seed, run)
    from jattn.artifacts import load_artifact
    from jattn.figures import reach_curve as figure
    from jattn.progress import progress_bar
    from jattn.stages import reach_curve as stage

    run_dir = RUNS / cfg.run.name
    arrays, metrics = stage.run(cfg, progress_bar("reach-curve", quiet))
    _save(cfg, stage, "reach_curve", arrays, metrics, quiet)
    plot = figure.render(load_artifact(run_dir, "reach_curve", stage.SCHEMA),
                         run_dir / "figures" / "reach_curve.png")
    if not quiet:
        typer.echo(f"wrote {plot}")


@app.command("collect-headpose")
def collect_headpose(
    delay: Annotated[str | None, typer.Option(
        "--delay", help="Extract the head pose this many s after the arm stops, or 'learned' "
                        "[default: collect.extraction_delay_s].")] = None,
    subjects: Annotated[str | None, typer.Option(
        "--subjects", help="Comma-separated subject names [default: all of caregiver.subjects].")] = None,
    config: ConfigOpt = DEFAULT_CONFIG, run: RunOpt = None, set_: SetOpt = None,
    seed: SeedOpt = None, verbose: VerboseOpt = False, quiet: QuietOpt = False,
) -> None:
    """Point for simulated caregivers, track their heads, measure the social delay; Figs 4-5."""
    overrides = list(set_ or []) + _delay_overrides(delay)
    only = [name.strip() for name in subjects.split(",") if name.strip()] if subjects else None
    cfg = _load(config, overrides, seed, run)
    from jattn.artifacts import load_artifact
    from jattn.figures import social_delay as figures
    from jattn.progress import progress_bar
    from jattn.stages import collect_headpose as stage
    from jattn.stages import point as upstream_point
    from jattn.stages import train_reach as upstream_model

    run_dir = RUNS / cfg.run.name
    load_artifact(run_dir, "pointing", upstream_point.SCHEMA, cfg.section("world"))
    model = load_artifact(run_dir, "reach_model", upstream_model.SCHEMA, cfg.section("world"))
    arrays, metrics = stage.run(cfg, model, only, progress_bar("collect-headpose", quiet))
    _save(cfg, stage, "headpose", arrays, metrics, quiet, upstream=("reach_model", "pointing"))
    saved = load_artifact(run_dir, "headpose", stage.SCHEMA)
    for plot in (figures.fig4(saved, run_dir / "figures" / "fig4.png", cfg.collect.box_filter_frames),
                 figures.fig5(saved, run_dir / "figures" / "fig5.png")):
        if not quiet:
            typer.echo(f"wrote {plot}")


@app.command("train-rbfn")
def train_rbfn(
    config: ConfigOpt = DEFAULT_CONFIG, run: RunOpt = None, set_: SetOpt = None,
    seed: SeedOpt = None, verbose: VerboseOpt = False, quiet: QuietOpt = False,
) -> None:
    """Train the joint-attention networks (head pose -> toy), spread and goal by CV; Fig. 6."""
    cfg = _load(config, set_, seed, run)
    from jattn.artifacts import load_artifact
    from jattn.figures import attention as figures
    from jattn.progress import progress_bar
    from jattn.stages import collect_headpose as upstream
    from jattn.stages import train_rbfn as stage

    run_dir = RUNS / cfg.run.name
    headpose = load_artifact(run_dir, "headpose", upstream.SCHEMA, cfg.section("world"))
    arrays, metrics = stage.run(cfg, headpose, progress_bar("train-rbfn", quiet))
    _save(cfg, stage, "rbfn", arrays, metrics, quiet, upstream=("headpose",))
    saved = load_artifact(run_dir, "rbfn", stage.SCHEMA)
    plot = figures.fig6(headpose, saved, run_dir / "figures" / "fig6.png")
    if not quiet:
        typer.echo(f"wrote {plot}")


@app.command()
def evaluate(
    config: ConfigOpt = DEFAULT_CONFIG, run: RunOpt = None, set_: SetOpt = None,
    seed: SeedOpt = None, verbose: VerboseOpt = False, quiet: QuietOpt = False,
) -> None:
    """The paper's protocols with peers and the Bayes bound, the closed loop; Figs 7-8, report.md."""
    cfg = _load(config, set_, seed, run)
    from jattn.artifacts import load_artifact
    from jattn.evaluation import report
    from jattn.figures import attention as figures
    from jattn.progress import progress_bar
    from jattn.stages import babble, collect_headpose, point, train_rbfn, train_reach
    from jattn.stages import evaluate as stage

    run_dir = RUNS / cfg.run.name
    world = cfg.section("world")
    # The Bayes bound and the closed loop re-enact the caregivers: with the model the data
    # came from, or not at all. The protocols retrain with the networks' own procedure.
    loaded = {
        "headpose": load_artifact(run_dir, "headpose", collect_headpose.SCHEMA,
                                  cfg.section("world", "caregiver")),
        "rbfn": load_artifact(run_dir, "rbfn", train_rbfn.SCHEMA, cfg.section("rbfn")),
        "reach_model": load_artifact(run_dir, "reach_model", train_reach.SCHEMA, world),
        "pointing": load_artifact(run_dir, "pointing", point.SCHEMA, world),  # for the report
        "babble": load_artifact(run_dir, "babble", babble.SCHEMA, world),
    }
    paper = report.load_paper()
    arrays, metrics = stage.run(cfg, loaded["headpose"], loaded["rbfn"], loaded["reach_model"],
                                progress_bar("evaluate", quiet))
    _save(cfg, stage, "evaluation", arrays, metrics, quiet, upstream=("headpose", "rbfn", "reach_model"))
    loaded["evaluation"] = load_artifact(run_dir, "evaluation", stage.SCHEMA)
    figures_dir = run_dir / "figures"
    per_subject = loaded["headpose"].meta["config"]["collect"]["samples_per_subject"]  # as collected
    total_samples = loaded["babble"].metrics["samples"] + per_subject
    written = [figures.fig7(loaded["headpose"], loaded["evaluation"], figures_dir / "fig7.png"),
               figures.fig8(loaded["evaluation"], total_samples, paper, figures_dir / "fig8.png"),
               report.write(run_dir, cfg, loaded, paper)]
    if not quiet:
        for path in written:
            typer.echo(f"wrote {path}")


@app.command()
def render(
    config: ConfigOpt = DEFAULT_CONFIG, run: RunOpt = None, set_: SetOpt = None,
    seed: SeedOpt = None, verbose: VerboseOpt = False, quiet: QuietOpt = False,
) -> None:
    """PNGs of the scene: an observer's view, each of Nico's eyes, and Nico's preview."""
    cfg = _load(config, set_, seed, run)
    from jattn.stages import render as stage

    paths = stage.run(cfg, RUNS / cfg.run.name / "figures")
    if not quiet:
        for path in paths:
            typer.echo(f"wrote {path}")


def _delay_overrides(delay: str | None) -> list[str]:
    """``--delay 2.0`` / ``--delay learned`` as config overrides, refusing anything else."""
    if delay is None:
        return []
    if delay.strip() == "learned":
        return ["collect.extraction=learned"]
    try:
        seconds = float(delay)
    except ValueError:
        seconds = float("nan")
    if not (seconds >= 0 and seconds < 20):
        raise InputError(f"--delay {delay!r}: expected seconds in [0, 20) or 'learned'")
    return ["collect.extraction=fixed", f"collect.extraction_delay_s={seconds}"]


def _parse_point(flag: str, text: str) -> tuple[float, float, float]:
    """``"x,y,z"`` -> three finite floats, or a bad-input error naming the flag."""
    parts = text.split(",")
    try:
        values = tuple(float(part) for part in parts)
    except ValueError:
        values = ()
    if len(values) != 3 or not all(value == value and abs(value) != float("inf") for value in values):
        raise InputError(f"{flag} {text!r}: expected three finite numbers X,Y,Z (m, robot frame)")
    return values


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
