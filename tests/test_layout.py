"""The house rules of docs/layout.md that no import contract can see: modules of a readable size, no
import circle, an artifact's schema read from its kind, the environments reaching no stage even by
name, every parameterized random stream named in one place, one name per learner."""

import ast
import re
import sys

import grimp
import pytest

from jattn.race import registry
from tests.conftest import ROOT

PACKAGE = ROOT / "jattn"
MODULES = sorted(PACKAGE.rglob("*.py"))
MAX_LINES = 400


def _relative(path):
    return str(path.relative_to(ROOT))


@pytest.mark.parametrize("path", MODULES, ids=_relative)
def test_no_module_is_over_400_lines(path):
    lines = len(path.read_text().splitlines())
    assert lines <= MAX_LINES, f"{_relative(path)} has {lines} lines: split it by what it does"


def test_no_module_imports_itself_back_through_others():
    graph = grimp.build_graph("jattn")
    sys.setrecursionlimit(max(sys.getrecursionlimit(), 10_000))
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    circles: list[list[str]] = []

    def visit(module: str) -> None:  # Tarjan's strongly connected components
        index[module] = low[module] = len(index)
        stack.append(module)
        for imported in graph.find_modules_directly_imported_by(module):
            if imported not in index:
                visit(imported)
                low[module] = min(low[module], low[imported])
            elif imported in stack:
                low[module] = min(low[module], index[imported])
        if low[module] == index[module]:
            component = []
            while True:
                member = stack.pop()
                component.append(member)
                if member == module:
                    break
            if len(component) > 1:
                circles.append(sorted(component))

    for module in sorted(graph.modules):
        if module not in index:
            visit(module)
    assert not circles, f"import circles: {circles}"


def test_a_schema_is_read_from_its_artifact_kind_never_from_a_stage():
    for path in MODULES:
        text = path.read_text()
        assert ".SCHEMA" not in text and not re.search(r"^SCHEMA\s*=", text, re.M), \
            f"{_relative(path)}: read the schema from jattn/artifacts/kinds.py"


@pytest.mark.parametrize("path", sorted((PACKAGE / "envs").glob("*.py")), ids=_relative)
def test_the_environments_reach_no_stage_even_by_name(path):
    """import-linter sees imports; this sees what it cannot: a module imported by its name."""
    text = path.read_text()
    for word in ("importlib", "import_module", "__import__", "jattn.stages", "jattn.registry"):
        assert word not in text, f"{_relative(path)} names {word}"


def _stream_names(tree: ast.AST):
    """Every ``generator(seed, name)`` call and ``camera_seed=(seed, name)`` keyword: its name."""
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and getattr(node.func, "id", None) == "generator" and len(node.args) == 2:
            yield node.lineno, node.args[1]
        for keyword in getattr(node, "keywords", []):
            value = keyword.value
            if keyword.arg == "camera_seed" and isinstance(value, ast.Tuple) and len(value.elts) == 2:
                yield value.lineno, value.elts[1]


def test_every_stream_name_made_of_more_than_a_word_is_spelled_in_core_streams():
    """A stream named from parts (an f-string, a variable) is spelled once, in core/streams.py;
    elsewhere a stream is a plain string: the stage's own single stream."""
    allowed = {PACKAGE / "core" / "streams.py", PACKAGE / "core" / "seeding.py"}
    for path in MODULES:
        if path in allowed:
            continue
        for line, name in _stream_names(ast.parse(path.read_text())):
            assert isinstance(name, ast.Constant), \
                f"{_relative(path)}:{line}: a stream's name made here; ask jattn/core/streams.py for it"


def test_each_learner_of_the_race_has_one_name_and_each_curve_one_key():
    names = [item.name for item in registry.LEARNERS]
    keys = [item.artifact_key for item in registry.LEARNERS]
    runs = [run.key for _, run in registry.runs()]
    assert len(set(names)) == len(names) and len(set(keys)) == len(keys) and len(set(runs)) == len(runs)
    for item, run in registry.runs():
        assert registry.entry(item.name) is item is registry.of_run(run.key)
    with pytest.raises(KeyError):
        registry.entry("rl")  # an artifact's key is not a second name of the learner
