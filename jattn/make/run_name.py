"""A config's ``run.name`` without PyYAML: ``python -m jattn.make.run_name CONFIG`` prints it.

The Makefile names its run folder with it (``RUN``), as ``jattn`` does, before the virtual
environment that holds PyYAML exists: on a fresh clone ``make -n all`` must plan without
installing anything. So this reads only the part of YAML a config's ``run:`` section and
``extends:`` line are written in (a block or a one-line flow mapping, plain or quoted
scalars, comments), follows ``extends:``, and says so when a file uses anything else rather
than guess. ``jattn.make.stamps``, which runs in the environment before any stage, checks the
answer against the full loader, so a misreading stops make before it writes a run.
Standard library only: this module must import without the project's dependencies.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

from jattn.core.names import DEFAULT_RUN, RUN_NAME, RUN_NAME_RULE

_TOP_KEY = re.compile(r"([A-Za-z_][\w-]*)\s*:(?:\s+(.*))?$")
_NESTED_KEY = re.compile(r"(\s+)([A-Za-z_][\w-]*)\s*:(?:\s+(.*))?$")


class Unreadable(Exception):
    """The file says something this reader does not parse; the message says what."""


def run_name(path: Path, chain: tuple[Path, ...] = ()) -> str:
    """The ``run.name`` the config at ``path`` resolves to (after ``extends:``)."""
    if path.resolve() in chain:
        raise Unreadable(f"{path}: extends itself")
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise Unreadable(f"{path}: cannot read it ({getattr(exc, 'strerror', None) or exc})") from None
    extends, name = _scan(text, path)
    if name is None and extends is not None:
        return run_name(path.parent / extends, (*chain, path.resolve()))
    name = DEFAULT_RUN if name is None else name
    if not RUN_NAME.fullmatch(name):
        raise Unreadable(f"{path}: run.name {name!r}: {RUN_NAME_RULE}")
    return name


def _scan(text: str, path: Path) -> tuple[str | None, str | None]:
    """(``extends``, ``run.name``) as this file gives them, each None when it does not."""
    extends = name = None
    in_run = False
    run_indent = None
    for number, raw in enumerate(text.splitlines(), 1):
        line = _uncomment(raw).rstrip()
        if not line.strip():
            continue
        where = f"{path}:{number}"
        if line.startswith(("---", "...", "%")) or "\t" in raw[: len(raw) - len(raw.lstrip())]:
            raise Unreadable(f"{where}: a document marker, directive or tab indent")
        if not line[0].isspace():
            in_run = False
            match = _TOP_KEY.match(line)
            if match is None:
                continue  # a top-level line of another kind (a list item, a continuation)
            key, value = match.group(1), (match.group(2) or "").strip()
            if key == "extends":
                extends = _scalar(value, where)
            elif key == "run":
                if value.startswith("{"):
                    name = _flow_name(value, where, name)
                elif value:
                    raise Unreadable(f"{where}: run: is not a mapping this reader parses")
                else:
                    in_run, run_indent = True, None
            continue
        if in_run:
            match = _NESTED_KEY.match(line)
            if match is None:
                continue
            indent, key, value = len(match.group(1)), match.group(2), (match.group(3) or "").strip()
            run_indent = indent if run_indent is None else run_indent
            if indent == run_indent and key == "name":
                name = _scalar(value, where)
    return extends, name


def _uncomment(line: str) -> str:
    """The line without a trailing ``# comment`` (a ``#`` at the start or after a space,
    outside quotes)."""
    quote = None
    for index, char in enumerate(line):
        if quote:
            quote = None if char == quote else quote
        elif char in "'\"":
            quote = char
        elif char == "#" and (index == 0 or line[index - 1].isspace()):
            return line[:index]
    return line


def _scalar(value: str, where: str) -> str:
    """A plain or quoted scalar as a string; anything fancier is said, not guessed."""
    if len(value) >= 2 and value[0] == value[-1] and value[0] in "'\"":
        inner = value[1:-1]
        if "\\" in inner or "''" in inner:
            raise Unreadable(f"{where}: an escaped quoted value")
        return inner
    if not value or value[0] in "&*!|>[{'\"@`%?,":
        raise Unreadable(f"{where}: the value {value!r} is not a plain or quoted name")
    return value


def _flow_name(value: str, where: str, name: str | None) -> str | None:
    """``run.name`` from a one-line flow mapping, ``{name: mine, seed: 3}``."""
    if not value.endswith("}"):
        raise Unreadable(f"{where}: a flow mapping over several lines")
    for item in value[1:-1].split(","):
        key, sep, text = item.partition(":")
        if sep and key.strip().strip("'\"") == "name":
            name = _scalar(text.strip(), where)
    return name


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print("usage: python -m jattn.make.run_name CONFIG", file=sys.stderr)
        return 2
    try:
        print(run_name(Path(argv[0])))
    except Unreadable as exc:
        print(f"error: cannot read run.name: {exc}; pass the run's name to make as RUN=NAME", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
