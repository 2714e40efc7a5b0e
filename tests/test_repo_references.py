"""The package, the docs and the notebooks refer only to files in the repository.

No ``DESIGN.md`` / ``TOOLCHAIN.md`` (the design and the conventions are ``docs/design.md`` and
``docs/conventions.md``), no absolute path of a machine, and every repository path they name
(``tools/…``, ``benchmarks/…``, ``docs/…``, ``tests/…``, ``ikteach/…``, ``notebooks/…``) exists.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
SUFFIXES = {".py", ".md", ".ipynb", ".js", ".css", ".html", ".rst", ".txt"}
SKIP = {"reach_view.bundle.js"}  # built from reach_view.js (minified three.js)
FORBIDDEN = re.compile(r"\b(?:DESIGN|TOOLCHAIN)\.md\b|/work/|/home/\w|\.\./shared\b")
REPO_PATH = re.compile(r"(?<![\w./-])(?:ikteach|tools|benchmarks|tests|docs|notebooks)/"
                       r"[\w./-]*\w\.(?:py|md|ipynb|js|sh|toml|css)\b")


def _files() -> list[Path]:
    roots = [REPO / "ikteach", REPO / "docs", REPO / "notebooks"]
    out: list[Path] = []
    for root in roots:
        out += [p for p in root.rglob("*") if p.suffix in SUFFIXES and p.name not in SKIP
                and "_build" not in p.parts and "_generated" not in p.parts and ".ipynb_checkpoints" not in p.parts]
    return sorted(out)


@pytest.mark.parametrize("path", _files(), ids=lambda p: p.relative_to(REPO).as_posix())
def test_refers_only_to_files_in_the_repository(path: Path) -> None:
    text = path.read_text(encoding="utf-8", errors="replace")
    bad = FORBIDDEN.findall(text)
    assert not bad, f"{path.relative_to(REPO)} refers to {sorted(set(bad))} (docs/design.md, docs/conventions.md?)"
    missing = sorted({m for m in REPO_PATH.findall(text) if not (REPO / m).exists()})
    assert not missing, f"{path.relative_to(REPO)} names files the repository does not have: {missing}"
