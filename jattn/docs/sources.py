"""The sources ``docs/measurements.md`` is made from: finding and reading them, the sha256 of
each that the page ends with, and ``--check`` (``make docs-check``), which fails when a source on
this machine is not the one the page was made from: the page is older than the artifacts.

Its sources are the default run's artifact headers and ``report.md`` (``runs/default/``), the
two sweeps around it (``runs/seeds/``, ``runs/caregiver/``), the eyes run and its seeds
(``runs/eyes/``, ``runs/eyes-seeds/``), the calibration and its two checks (``runs/calibration/``,
``runs/paper-seeds/``, ``runs/calibration-worlds/``) and the committed benchmark results
(``benchmarks/results/*.yaml``).
"""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parents[2]
PAGE = Path("docs/measurements.md")
README = Path("README.md")
RUN = Path("runs/default")
STAGE_HEADERS = (
    "babble",
    "reach_model",
    "pointing",
    "reach_curve",
    "headpose",
    "rbfn",
    "evaluation",
    "learners",
    "learners_tuning",
    "active",
)
SWEEPS = {"seeds": Path("runs/seeds/sweep.yaml"), "caregiver": Path("runs/caregiver/sweep.yaml"),
          "eyes-seeds": Path("runs/eyes-seeds/sweep.yaml"), "paper-seeds": Path("runs/paper-seeds/sweep.yaml"),
          "calibration-worlds": Path("runs/calibration-worlds/sweep.yaml")}
CALIBRATION_RUN = Path("runs/calibration/calibration.yaml")  # `make calibration` (docs/calibration.md)
WORLDS = Path("runs/calibration-worlds")  # its points' learners.yaml: Fig. 8 across worlds
EYES_RUN = Path("runs/eyes")  # `make eyes` (docs/eyes.md)
EYES_HEADERS = ("headpose", "evaluation")
BENCHMARKS = Path("benchmarks/results")
FRESH_CLONE = BENCHMARKS / "fresh_clone.yaml"
SOURCES_MARK = "<!-- sources: the files this page was made from, and their sha256 -->"


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def candidate_sources(root: Path) -> list[Path]:
    """Every file this page reads, relative to ``root``, that exists there."""
    paths = [RUN / f"{name}.yaml" for name in STAGE_HEADERS] + [RUN / "report.md", *SWEEPS.values()]
    paths += [EYES_RUN / f"{name}.yaml" for name in EYES_HEADERS]
    worlds = (root / WORLDS).glob("world-*/learners.yaml")
    paths += [*fitted_runs(root), CALIBRATION_RUN, *sorted(p.relative_to(root) for p in worlds)]
    paths += sorted(p.relative_to(root) for p in (root / BENCHMARKS).glob("*.yaml"))
    return [p for p in paths if (root / p).is_file()]


def fitted_runs(root: Path) -> list[Path]:
    """The calibration's fitted world's evaluation and collection headers: its statistical design
    point's (one per seed) and the same world rendered (``runs/paper-seeds/``), seed by seed."""
    fitted = ((read_yaml(root, CALIBRATION_RUN) or {}).get("metrics") or {}).get("fitted_point")
    if not fitted:
        return []
    statistical = sorted((root / CALIBRATION_RUN.parent).glob(f"world-{fitted}_seed-*"))
    rendered = sorted((root / "runs" / "paper-seeds").glob("seed-*"))
    return [(folder / f"{name}.yaml").relative_to(root) for folder in (*statistical, *rendered)
            for name in ("headpose", "evaluation")]


def read_yaml(root: Path, path: Path) -> Any:
    try:
        return yaml.safe_load((root / path).read_text())
    except (OSError, yaml.YAMLError):
        return None


class Sources:
    """The sources found under ``root``, read once."""

    def __init__(self, root: Path):
        self.root = root
        self.paths = candidate_sources(root)
        self.headers = {
            name: read_yaml(root, RUN / f"{name}.yaml")
            for name in STAGE_HEADERS
            if RUN / f"{name}.yaml" in self.paths
        }
        self.sweeps = {name: read_yaml(root, path) for name, path in SWEEPS.items() if path in self.paths}
        self.eyes = {name: read_yaml(root, EYES_RUN / f"{name}.yaml") for name in EYES_HEADERS
                     if EYES_RUN / f"{name}.yaml" in self.paths}
        self.clone = read_yaml(root, FRESH_CLONE) if FRESH_CLONE in self.paths else None
        self.calibration = read_yaml(root, CALIBRATION_RUN) if CALIBRATION_RUN in self.paths else None
        # The fitted world seed by seed: (statistical or rendered, seed) -> artifact -> header.
        self.fitted: dict[tuple[str, int], dict[str, Any]] = {}
        for path in (p for p in fitted_runs(root) if p in self.paths):
            mode = "statistical" if path.parts[1] == CALIBRATION_RUN.parts[1] else "rendered"
            seed = int(path.parent.name.rpartition("seed-")[2])
            self.fitted.setdefault((mode, seed), {})[path.stem] = read_yaml(root, path)
        # Fig. 8's race in each world of the calibration's check, by its label (base, drawn-0, ...).
        self.worlds = {p.parent.name.removeprefix("world-").removesuffix("_seed-0"): read_yaml(root, p)
                       for p in self.paths if p.parent.parent == WORLDS}

    def metric(self, artifact: str, key: str) -> Any:
        header = self.headers.get(artifact) or {}
        return (header.get("metrics") or {}).get(key)


def sources_section(s: Sources) -> str:
    """The page's last section: the source -> sha256 listing that ``check`` reads back."""
    listing = {str(path): sha256(s.root / path) for path in s.paths}
    return "## Sources\n\n" + SOURCES_MARK + "\n```yaml\n" + yaml.safe_dump(listing, sort_keys=True) + "```"


def recorded_sources(text: str) -> dict[str, str]:
    """The source -> sha256 listing a page ends with ({} when it has none)."""
    _, mark, rest = text.partition(SOURCES_MARK)
    if not mark:
        return {}
    block = rest.split("```yaml\n", 1)[-1].split("```", 1)[0]
    loaded = yaml.safe_load(block) or {}
    return {str(k): str(v) for k, v in loaded.items()} if isinstance(loaded, dict) else {}


def check(root: Path = ROOT) -> list[str]:
    """Why the page is older than its sources on this machine ([] when it is not)."""
    page_path = root / PAGE
    if not page_path.is_file():
        return [f"{PAGE} is missing: run `make measurements`"]
    recorded = recorded_sources(page_path.read_text())
    problems = []
    for path in candidate_sources(root):
        if str(path) not in recorded:
            problems.append(f"{path} exists but {PAGE} was not made from it")
        elif sha256(root / path) != recorded[str(path)]:
            problems.append(f"{path} changed after {PAGE} was made")
    for name in recorded:
        if Path(name).parent == BENCHMARKS and not (root / name).is_file():
            problems.append(f"{PAGE} was made from {name}, which is gone")
    return problems
