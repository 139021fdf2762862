"""Per-section config stamps for the Makefile: ``python -m jattn.make.stamps CONFIG RUN_DIR [RUN]``.

Writes ``RUN_DIR/.config/<section>.yaml`` for every top-level config section (the
resolved values, after ``extends:``), rewriting a file only when its section changed.
Make targets depend on the stamps of the sections their stage reads, so editing one
section reruns only the stages downstream of it. With ``RUN`` (the run name make read from
the config without PyYAML, ``jattn.make.run_name``), it first checks that the full loader agrees,
so make never writes a run folder ``jattn --config CONFIG`` would not.
"""

from __future__ import annotations

import dataclasses
import json
import sys
from pathlib import Path

import yaml

from jattn.artifacts.store import atomic_write_bytes
from jattn.config import Config, load_config
from jattn.core.errors import InputError


def stamp(config_path: Path, run_dir: Path, run_name: str | None = None) -> list[Path]:
    """Write the changed section stamps; return the paths written."""
    config = load_config(config_path)
    if run_name is not None and run_name != config.run.name:
        raise InputError(f"{config_path}: make read run.name as {run_name!r}, the config loader as "
                         f"{config.run.name!r}; pass RUN={config.run.name} to make")
    folder = run_dir / ".config"
    written = []
    for field in dataclasses.fields(Config):
        plain = json.loads(json.dumps(config.section(field.name)))  # tuples -> lists
        text = yaml.safe_dump(plain, sort_keys=True).encode()
        path = folder / f"{field.name}.yaml"
        if not path.is_file() or path.read_bytes() != text:
            atomic_write_bytes(path, text)
            written.append(path)
    return written


def main(argv: list[str]) -> int:
    if len(argv) not in (2, 3):
        print("usage: python -m jattn.make.stamps CONFIG RUN_DIR [RUN]", file=sys.stderr)
        return 2
    try:
        stamp(Path(argv[0]), Path(argv[1]), argv[2] if len(argv) == 3 else None)
    except InputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
