"""The code a Makefile rule runs: the ``jattn/**/*.py`` files its commands can execute, found by
reading the sources (``ast``), never by importing them (the registry needs no numpy or PyBullet).

A rule starts from *roots*: ``"package.module"`` (the whole module: every function in it may
run) or ``"package.module:name"`` (the module as imported, and the function or class ``name``
in it). From a root the walk follows

- the module's import-time code: every statement at module level, with the imports in it
  (``import a.b``, ``from a import b`` where ``b`` may be the submodule ``a/b.py``, relative
  imports), and the package ``__init__.py`` files on each module's path;
- a function or class once something that runs names it: its body, with the imports inside it
  (``from a import f`` there brings ``f``'s body; ``import a`` or a submodule brings all of
  ``a``), and the module-level functions and classes it names, in turn. A decorated function
  is not run by its decoration: ``jattn.cli``'s ``sweep`` or ``video`` command is not part of
  what ``jattn babble`` runs, though the same module holds both;
- not ``if TYPE_CHECKING:`` blocks (an import only for type checkers is never executed, so it
  cannot change what a command does) nor the ``if __name__ == "__main__":`` block (the rules
  run the ``jattn`` console script, not ``python -m`` of a module).

Names are matched by spelling, so a local variable named like a module-level function counts
that function too: the walk can take too much, not too little -- but for code reached through
strings (the registry's ``"module:function"``), which the caller gives as roots.

Data: a module reads ``data/<file>`` when one of its string constants (without spaces) is that
file's name (or ``data/<name>``), or a ``*`` glob with a suffix that matches it -- as
``jattn.figures.report`` names ``"paper.yaml"`` (``PAPER = "paper.yaml"``); a rule
that reaches the module lists the file.
"""

from __future__ import annotations

import ast
import fnmatch
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

from jattn.core.paths import PACKAGE

ROOT = PACKAGE.parent  # the source tree: the package and the data/ beside it
PACKAGE = "jattn"

# What the walk asks for: the module as imported, one of its names, or all of it.
_MODULE, _NAME, _ALL = "module", "name", "all"


@dataclass
class _Scope:
    """Of one module or one function/class: the modules it imports and the names it mentions."""

    needs: set[tuple[str, ...]] = field(default_factory=set)  # (kind, module[, name])
    mentions: set[str] = field(default_factory=set)


@dataclass
class _Module:
    path: Path
    top: _Scope  # what importing it runs
    bodies: dict[str, _Scope]  # module-level function or class -> what running it needs
    bound: dict[str, tuple[str, ...]]  # a module-level name an import binds -> what it is
    strings: set[str]


def _is_type_checking(node: ast.AST) -> bool:
    test = getattr(node, "test", None)
    return isinstance(node, ast.If) and (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING" or
                                         isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _is_main_block(node: ast.AST) -> bool:
    test = getattr(node, "test", None)
    return (isinstance(node, ast.If) and isinstance(test, ast.Compare) and isinstance(test.left, ast.Name)
            and test.left.id == "__name__" and len(test.comparators) == 1
            and isinstance(test.comparators[0], ast.Constant) and test.comparators[0].value == "__main__")


def _walk(node: ast.AST) -> Iterator[ast.AST]:
    """``ast.walk`` without the bodies of ``if TYPE_CHECKING:`` (their ``else:`` does run)."""
    todo = [node]
    while todo:
        node = todo.pop()
        yield node
        if _is_type_checking(node):
            todo.extend(node.orelse)
            continue
        todo.extend(ast.iter_child_nodes(node))


class Imports:
    """The import graph of the package under ``root``, each file read once."""

    def __init__(self, root: Path = ROOT) -> None:
        self.root = root
        self._modules: dict[str, _Module | None] = {}

    def path(self, module: str) -> Path | None:
        """``jattn/a/b.py`` or ``jattn/a/b/__init__.py`` for ``jattn.a.b``; None outside the package."""
        if module.split(".")[0] != PACKAGE:
            return None
        base = self.root.joinpath(*module.split("."))
        for path in (base / "__init__.py", base.with_suffix(".py")):
            if path.is_file():
                return path
        return None

    def sources(self, roots: Iterable[str]) -> list[Path]:
        """The package files the roots run, and the ``data/`` files those read, sorted."""
        todo = [(_ALL, root) if ":" not in root else (_NAME, *root.split(":", 1)) for root in roots]
        seen: set[tuple[str, ...]] = set()
        files: set[Path] = set()
        while todo:
            need = todo.pop()
            if need in seen:
                continue
            seen.add(need)
            kind, module = need[0], need[1]
            parsed = self._module(module)
            if parsed is None:
                continue
            files.add(parsed.path)
            files.update(self._data(parsed))
            parent = module.rpartition(".")[0]
            if kind == _MODULE:
                todo += [(_MODULE, parent)] if parent else []
                todo += self._expand(module, parsed, parsed.top)
            elif kind == _ALL:
                todo += [(_MODULE, module)] + [(_NAME, module, name) for name in parsed.bodies]
            else:
                todo.append((_MODULE, module))
                name = need[2]
                if name in parsed.bodies:
                    todo += self._expand(module, parsed, parsed.bodies[name])
                elif name in parsed.bound:
                    todo.append(parsed.bound[name])
                elif self.path(f"{module}.{name}"):
                    todo.append((_ALL, f"{module}.{name}"))
        return sorted(files)

    def _expand(self, module: str, parsed: _Module, scope: _Scope) -> list[tuple[str, ...]]:
        """A scope's imports, and the module-level functions, classes and imported names it
        mentions."""
        known = parsed.bodies.keys() | parsed.bound.keys()
        return [*scope.needs, *((_NAME, module, name) for name in scope.mentions & known)]

    def _data(self, parsed: _Module) -> list[Path]:
        folder = self.root / "data"
        names = sorted(path.name for path in folder.iterdir() if path.is_file()) if folder.is_dir() else []
        found = set()
        for text in parsed.strings:
            pattern = text.removeprefix("data/")
            if "." in pattern and not set("?[]") & set(pattern):  # a name, or a glob such as *_world.yaml
                found.update(name for name in names if fnmatch.fnmatchcase(name, pattern))
        return [folder / name for name in sorted(found)]

    def _module(self, module: str) -> _Module | None:
        if module not in self._modules:
            path = self.path(module)
            self._modules[module] = None if path is None else self._parse(module, path)
        return self._modules[module]

    def _parse(self, module: str, path: Path) -> _Module:
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        package = module if path.name == "__init__.py" else module.rpartition(".")[0]
        top, bodies, bound = _Scope(), {}, {}
        for statement in tree.body:
            if _is_main_block(statement):
                continue
            if isinstance(statement, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                body = _Scope()
                self._scan(statement, package, body, body=True)
                bodies[statement.name] = body
                # Run at definition: decorators, defaults, bases, a class body's own statements.
                for part in self._at_definition(statement):
                    self._scan(part, package, top)
                continue
            self._scan(statement, package, top)
            for node in _walk(statement):  # also those under a module-level try: or if:
                if isinstance(node, (ast.Import, ast.ImportFrom)):
                    bound.update(self._bindings(node, package))
        strings = {node.value for node in ast.walk(tree) if isinstance(node, ast.Constant)
                   and isinstance(node.value, str) and node.value and not any(c.isspace() for c in node.value)}
        return _Module(path, top, bodies, bound, strings)

    @staticmethod
    def _at_definition(node: ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef) -> list[ast.AST]:
        parts: list[ast.AST] = list(node.decorator_list)
        if isinstance(node, ast.ClassDef):
            parts += node.bases + node.keywords
            for statement in node.body:
                if isinstance(statement, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    parts += statement.decorator_list + statement.args.defaults + \
                        [d for d in statement.args.kw_defaults if d is not None]
                else:
                    parts.append(statement)
        else:
            parts += node.args.defaults + [d for d in node.args.kw_defaults if d is not None]
        return parts

    def _scan(self, node: ast.AST, package: str, scope: _Scope, body: bool = False) -> None:
        """Collect into ``scope`` the names ``node`` mentions and the modules it imports; in a
        function's or class's ``body``, also what each import binds (it is there to be used; at
        module level a bound name counts once running code mentions it)."""
        for child in _walk(node):
            if isinstance(child, ast.Name):
                scope.mentions.add(child.id)
            elif isinstance(child, (ast.Import, ast.ImportFrom)):
                for target in self._bindings(child, package).values():
                    scope.needs.update(self._parents(target[1]))
                    if body:
                        scope.needs.add(target)

    def _bindings(self, node: ast.Import | ast.ImportFrom, package: str) -> dict[str, tuple[str, ...]]:
        """Each name an import statement binds -> what it stands for."""
        if isinstance(node, ast.Import):
            # ``import a.b.c`` binds ``a`` and runs a, a.b, a.b.c; code then reaches into a.b.c.
            return {alias.asname or alias.name.split(".")[0]: (_ALL, alias.name) for alias in node.names}
        if node.level:
            parts = package.split(".")
            base = ".".join(parts[:len(parts) - node.level + 1] + ([node.module] if node.module else []))
        else:
            base = node.module or ""
        bound = {}
        for alias in node.names:
            if alias.name == "*":
                bound[f"*{base}"] = (_ALL, base)
            elif self.path(f"{base}.{alias.name}"):
                bound[alias.asname or alias.name] = (_ALL, f"{base}.{alias.name}")
            else:
                bound[alias.asname or alias.name] = (_NAME, base, alias.name)
        return bound

    @staticmethod
    def _parents(module: str) -> list[tuple[str, ...]]:
        parts = module.split(".")
        return [(_MODULE, ".".join(parts[:end])) for end in range(1, len(parts) + 1)]
