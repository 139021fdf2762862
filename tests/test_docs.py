"""The docs the code cites exist: every ``docs/<page>.md`` named in the repository's code,
configs, Makefile and docs is a page, and every ``docs/design.md §N`` a section of it."""

import re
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
