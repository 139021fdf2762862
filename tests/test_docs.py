"""The docs the code cites exist: every ``docs/<page>.md`` named in the repository's code,
configs, Makefile and docs is a page, and every ``docs/design.md §N`` a section of it."""

import re
import shlex
import subprocess

from tests.conftest import ROOT

PAGE = re.compile(r"docs/([A-Za-z0-9_-]+\.md)")
SECTION = re.compile(r"docs/design\.md §(\d+)")
OLD = "DESIGN" + " §"  # the design document that was never in the repository (spelt apart: not a citation)


def _tracked() -> list:
    listed = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True)
    return [ROOT / name for name in listed.stdout.split()
            if name.endswith((".py", ".md", ".yaml", ".toml", ".mk", "Makefile", ".cff"))]


def test_every_page_and_design_section_cited_exists():
    sections = set(re.findall(r"^## (\d+)\. ", (ROOT / "docs" / "design.md").read_text(), re.M))
    assert sections, "docs/design.md has numbered sections"
    cited_pages, cited_sections = set(), set()
    for path in _tracked():
        text = path.read_text(encoding="utf-8", errors="replace")
        assert OLD not in text, f"{path}: cites a design document that is not in the repository"
        cited_pages |= {(page, path) for page in PAGE.findall(text)}
        cited_sections |= {(number, path) for number in SECTION.findall(text)}
    missing = [f"{path}: docs/{page}" for page, path in cited_pages if not (ROOT / "docs" / page).is_file()]
    assert not missing, missing
    unknown = [f"{path}: §{number}" for number, path in cited_sections if number not in sections]
    assert not unknown, unknown
    assert cited_sections, "the code cites the design"


# --- the commands the docs show exist ---------------------------------------------------------

FENCE = re.compile(r"^```([\w-]*)\n(.*?)^```", re.M | re.S)
SHELL = {"", "bash", "sh", "shell", "console"}
INLINE = re.compile(r"`((?:make|jattn|\.venv/bin/jattn) [^`]+)`")
OPTION = re.compile(r"(?<![\w-])(--[a-z][a-z0-9-]*)")


def _doc_pages() -> list:
    return [path for path in _tracked() if path.suffix == ".md" and path.name != "CHANGELOG.md"]


def _commands(text: str) -> list:
    """Each command line of the shell blocks and of inline `make ...` / `jattn ...` spans."""
    lines = []
    for language, body in FENCE.findall(text):
        if language in SHELL:
            lines += [line.removeprefix("$ ") for line in body.splitlines()]
    lines += INLINE.findall(text)
    commands = []
    for line in lines:
        line = re.sub(r"(^|\s)#.*$", "", line)
        commands += [_words(part) for part in re.split(r"&&|\|\||;|\|", line) if part.split()]
    return commands


def _words(command: str) -> list:
    try:
        return shlex.split(command)
    except ValueError:  # an unbalanced quote in prose: words as they stand
        return command.split()


def _make_targets() -> set:
    """Every target the Makefile and stages.mk define, for the default run (make's database)."""
    listed = subprocess.run(["make", "-pnq", "RUN=default", "--no-print-directory"], cwd=ROOT,
                            capture_output=True, text=True)
    targets = set()
    for line in listed.stdout.splitlines():
        match = re.match(r"^([^#%\s=][^:=]*?):(?!=)", line)
        if match:
            targets |= set(match.group(1).split())
    return targets


def _jattn_options() -> dict:
    import typer.main

    from jattn.cli import app

    group = typer.main.get_command(app)
    return {name: {opt for param in command.params for opt in param.opts}
            for name, command in group.commands.items()}


def test_every_make_target_and_jattn_command_the_docs_show_exists():
    targets, options = _make_targets(), _jattn_options()
    assert {"all", "test", "measurements", "docs-check", "runs/default/evaluation.npz"} <= targets
    problems = []
    for path in _doc_pages():
        for words in _commands(path.read_text(encoding="utf-8")):
            where = f"{path.relative_to(ROOT)}: `{' '.join(words)}`"
            if words[0] == "make":
                for word in words[1:]:
                    if word.startswith("-") or "=" in word or word.startswith(("<", "[")) or "/" in word and \
                            not word.startswith("runs/"):
                        continue  # a flag, a variable, a placeholder, a file given to -W
                    name = re.sub(r"^runs/[^/]+/", "runs/default/", word)
                    if name not in targets:
                        problems.append(f"{where}: no make target {word}")
            elif words[0] in ("jattn", ".venv/bin/jattn") and len(words) > 1:
                command = words[1]
                if command.startswith(("<", "[", "-")):
                    continue  # `jattn <stage> [--config FILE]`: the common options, checked below
                if command not in options:
                    problems.append(f"{where}: no jattn command {command}")
                    continue
                for option in OPTION.findall(" ".join(words[2:])):
                    if option not in options[command] | {"--help"}:
                        problems.append(f"{where}: jattn {command} has no option {option}")
    assert not problems, "\n".join(problems)


def test_the_docs_check_finds_what_it_should():
    """The command check is not vacuous: a made-up target, command and option are each caught."""
    text = "```\nmake no-such-target\njattn babble --no-such-flag\njattn nope\n```\n`make all`\n"
    found = _commands(text)
    assert [words[:2] for words in found] == [["make", "no-such-target"], ["jattn", "babble"],
                                              ["jattn", "nope"], ["make", "all"]]
    targets, options = _make_targets(), _jattn_options()
    assert "no-such-target" not in targets and "all" in targets
    assert "--no-such-flag" not in options["babble"] and "nope" not in options


LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s#]+)(?:#[^)]*)?\)")


def test_every_relative_link_and_picture_in_the_docs_exists():
    missing = []
    for path in _tracked():
        if path.suffix != ".md":
            continue
        for target in LINK.findall(path.read_text(encoding="utf-8")):
            if "://" in target or target.startswith("mailto:"):
                continue
            if not (path.parent / target).exists():
                missing.append(f"{path.relative_to(ROOT)}: {target}")
    assert not missing, missing
