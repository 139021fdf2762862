"""Loading a sweep's configs: the base config with the sweep's overrides, and -- when one fails -- whose
mistake it is (``Loader._blame``), so that the one error line names the sweep file's key at fault."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from jattn.config import Config, load_config
from jattn.core.errors import InputError


@dataclass(frozen=True)
class Loader:
    """Loads the base config with the sweep's overrides, and says whose a failure is: the base
    config's, a ``set:`` entry's, a ``--set``'s, an axis's or a combination's."""

    base: Path
    where: str
    file_set: tuple[str, ...]
    flag_set: tuple[str, ...]

    @property
    def fixed(self) -> tuple[str, ...]:
        return (*self.file_set, *self.flag_set)

    def load(self, parts: tuple[tuple[str, Any, tuple[str, ...]], ...] = (), at: str | None = None) -> Config:
        overrides = [*self.fixed, *(item for _, _, sets in parts for item in sets)]
        try:
            return load_config(self.base, overrides=overrides, run="reference")
        except InputError as exc:
            raise self._blame(exc, parts, at) from None

    def _fails(self, overrides: tuple[str, ...]) -> InputError | None:
        try:
            load_config(self.base, overrides=list(overrides), run="reference")
        except InputError as exc:
            return exc
        return None

    def _blame(self, exc: InputError, parts: tuple, at: str | None) -> InputError:
        if (error := self._fails(())) is not None:
            return error  # the base config's own: its message names its file
        for index, item in enumerate(self.file_set):
            if (error := self._fails(self.file_set[:index + 1])) is not None:
                return InputError(f"{self.where}: set[{index}] {item!r}: {self._reason(error, item)}")
        for index, item in enumerate(self.flag_set):
            if (error := self._fails((*self.file_set, *self.flag_set[:index + 1]))) is not None:
                return InputError(f"--set {item!r}: {self._reason(error, item)}")
        for key, value, sets in parts:
            if (error := self._fails((*self.fixed, *sets))) is not None:
                named = not (len(sets) == 1 and sets[0].startswith(f"{key}="))
                return InputError(f"{self.where}: axes.{key}{f' (value {value!r})' if named else ''}: "
                                  f"{self._reason(error, *sets)}")
        return InputError(f"{self.where}: {at or 'the sweep'}: {self._reason(exc)}")

    def _reason(self, error: InputError, *items: str) -> str:
        """The config's message without its prefix (the base file, or ``--set 'item'``)."""
        text = str(error)
        shown = [item[:80] + "..." if len(item) > 80 else item for item in items]  # as load_config shows it
        for prefix in (f"{self.base}: ", *(f"--set {item!r}: " for item in [*items, *shown])):
            if text.startswith(prefix):
                return text[len(prefix):]
        return text
