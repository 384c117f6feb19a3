"""The documentation is self-contained: every link and repository path it names exists."""

import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
DOCS = [REPO / "README.md", *sorted((REPO / "docs").rglob("*.md"))]
SOURCES = sorted((REPO / "src" / "peda").rglob("*.py"))

#: Top-level folders whose files are in git (generated outputs such as results/ are not).
TRACKED_ROOTS = ("docs", "src", "tests", "config", "studies", "workflow", "profiles",
                 "scripts", "benchmarks", "data/behavior")
_LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
_BACKTICKED = re.compile(r"`([^`\s]+)`")
#: A path with a placeholder or a pattern in it names a family of files, not one file.
_PLACEHOLDER = re.compile(r"[{}*<>\[\]|]|\.\.\.|/[A-Z][A-Z_]*(/|\.|$)")
#: The docs' names for what the reader adds: a method (docs/tutorials/add-method.md and its
#: worked example) and an environment (docs/tutorials/add-environment.md).
_EXAMPLE = re.compile(r"/(mymethod[a-z_]*|linear|toy)\.|/MO-Toy-v0/")


_CODE = re.compile(r"```.*?```|`[^`]*`", re.S)


def _relative_links(text: str):
    # Code (fenced blocks, inline spans) may look like a link: `nets["actor"](x)`.
    for target in _LINK.findall(_CODE.sub("", text)):
        if re.match(r"^[a-z]+:", target) or target.startswith("#"):
            continue  # a URL or an anchor in the same page
        yield target.split("#", 1)[0]


def _repo_paths(text: str):
    for token in _BACKTICKED.findall(text):
        path = token.rstrip(".,;:)")
        if path.startswith(tuple(r + "/" for r in TRACKED_ROOTS)) and not _PLACEHOLDER.search(path) \
                and not _EXAMPLE.search(path):
            yield path


def _exists(path: str) -> bool:
    """A repository path, or ``tests/x.py::test_name``: the file and a function of that name."""
    path, _, test = path.partition("::")
    if not (REPO / path).exists():
        return False
    return not test or re.search(rf"^def {re.escape(test)}\(", (REPO / path).read_text(),
                                 re.M) is not None


@pytest.mark.parametrize("doc", DOCS, ids=lambda p: p.relative_to(REPO).as_posix())
def test_links_and_paths_in_the_docs_exist(doc):
    text = doc.read_text()
    missing = [t for t in _relative_links(text) if not (doc.parent / t).exists()]
    missing += [p for p in _repo_paths(text) if not _exists(p)]
    if doc.name == "README.md":
        assert len(list(_relative_links(text))) >= 8  # the docs table: the check has work
    assert not missing, f"{doc.relative_to(REPO)} names missing files: {missing}"


def test_docstrings_cite_docs_pages_that_exist():
    cited = {}
    for src in SOURCES:
        for page in re.findall(r"docs/[a-z_]+\.md", src.read_text()):
            cited.setdefault(page, src.relative_to(REPO).as_posix())
    assert cited, "no docstring cites a docs page"
    missing = {page: src for page, src in cited.items() if not (REPO / page).is_file()}
    assert not missing, f"cited but missing: {missing}"


def test_nothing_points_outside_the_repository():
    pattern = re.compile(r"spec/[a-z_]+\.md|\.\./shared")
    offenders = [f"{p.relative_to(REPO)}:{i}" for p in DOCS + SOURCES
                 for i, line in enumerate(p.read_text().splitlines(), 1) if pattern.search(line)]
    assert not offenders, offenders


def test_the_link_check_catches_a_missing_file(tmp_path):
    text = "See [the guide](docs/nowhere.md) and `src/peda/not_a_module.py`, not `results/x`."
    assert list(_relative_links(text)) == ["docs/nowhere.md"]
    assert list(_repo_paths(text)) == ["src/peda/not_a_module.py"]
