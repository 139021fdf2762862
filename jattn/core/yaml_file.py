"""Reading one YAML file a user named, each way it can fail said as a one-line ``InputError``.

The config loader (``jattn/config/loader.py``) and the sweep loader (``jattn/sweep/spec.py``)
read their files here; each keeps its own words through a ``Wording``. What the file holds
(a mapping, which keys) is the caller's to check.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from jattn.core.errors import InputError


@dataclass(frozen=True)
class Wording:
    """What a caller says when its file cannot be read: ``str.format`` templates.

    Each is given ``path`` (the file as named), ``hint`` (what to pass instead) and the
    caller's ``details`` (``read_yaml(..., **details)``); ``unreadable`` also ``reason`` (the
    system's), ``malformed`` ``reason`` (PyYAML's first line) and ``at_line`` (`` at line N``
    where PyYAML knows it, else empty), ``bad_value`` ``reason`` (why the value cannot be had).
    The defaults are the sweep file's words, but for ``missing``.
    """

    hint: str = ""
    folder: str = "{path} is a folder; {hint}"
    missing: str = "{path}: no such file; {hint}"
    not_utf8: str = "{path}: not a UTF-8 text file; {hint}"
    unreadable: str = "{path}: cannot read it ({reason}); {hint}"
    malformed: str = "{path} is not valid YAML ({reason})"
    bad_value: str = "{path}: a value cannot be read ({reason}); fix the file"


def safe_load(text: str) -> Any:
    """``yaml.safe_load`` through libyaml's parser when PyYAML has it (the same values, ~9x faster
    on a config: every command and test reads several)."""
    return yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


def read_yaml(path: Path, wording: Wording, *, encoding: str = "utf-8", regular_file: bool = False,
              **details: str) -> Any:
    """The YAML document in ``path`` (None for an empty one), or an ``InputError`` said as ``wording``.

    Args:
        path: the file.
        wording: the caller's messages.
        encoding: ``"utf-8-sig"`` also accepts a byte order mark.
        regular_file: anything but a regular file (a broken link, a device, a pipe) is
            ``missing`` before it is read; without it, only a file that is not there is.
        details: more fields for the caller's templates.
    """
    def say(template: str, **fields: Any) -> InputError:
        return InputError(template.format(path=path, hint=wording.hint, **details, **fields))

    if path.is_dir():
        raise say(wording.folder)
    if regular_file and not path.is_file():
        raise say(wording.missing)
    try:
        return safe_load(path.read_text(encoding=encoding))
    except FileNotFoundError:
        raise say(wording.missing) from None
    except OSError as exc:
        raise say(wording.unreadable, reason=exc.strerror or str(exc) or type(exc).__name__) from None
    except UnicodeDecodeError as exc:
        raise say(wording.not_utf8) from exc
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        raise say(wording.malformed, reason=str(exc).splitlines()[0] if str(exc) else type(exc).__name__,
                  at_line=f" at line {mark.line + 1}" if mark is not None else "") from exc
    except ValueError as exc:  # YAML, but no value (a date out of range, an int of 4300+ digits)
        raise say(wording.bad_value, reason=str(exc).split(";")[0]) from None
