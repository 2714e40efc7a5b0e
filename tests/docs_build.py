"""The one docs build the tests share: ``python -m sphinx -W -j N -b html docs docs/_build/html``.

The build executes every course notebook from a fresh kernel on the bundled skeleton (myst-nb,
``nb_execution_raise_on_error``: a cell error fails it) and keeps each executed copy in
``docs/_build/jupyter_execute/notebooks/``. Two kinds of tests use it:

- the browser tests serve ``docs/_build/html`` (``tests/browser/conftest.py``, ``docs_site``);
- ``tests/test_notebooks.py`` takes the bundled skeleton's run of each notebook from the build's
  executed copy (the same fresh-kernel run, so it is not done twice), when the copy is current:
  the build is newer than every source and the copy's code cells are the committed ones, each
  executed.

:func:`build_if_needed` builds (or rebuilds) under a file lock, so pytest-xdist workers share one
build; ``.ci/run`` builds the site before pytest, so in CI it is already current.
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parent.parent
DOCS = REPO / "docs"
DOCS_HTML = DOCS / "_build" / "html"
EXECUTED = DOCS / "_build" / "jupyter_execute" / "notebooks"
NOTEBOOKS = REPO / "notebooks"
#: ``-j`` twice the cores: Sphinx reads in chunks of (documents / processes) in name order and the
#: notebooks sort together, so ``-j auto`` on 2 cores gave one process 10 of the 11 notebooks
BUILD_CMD = ["-m", "sphinx", "-W", "--keep-going", "-j", str(2 * (os.cpu_count() or 1)), "-q", "-b", "html", "docs",
             "docs/_build/html"]
#: what a site page is built from: a change to any of these makes the build out of date
SOURCE_SUFFIXES = (".py", ".js", ".css", ".json", ".html", ".asf", ".amc", ".bvh")


class DocsUnavailable(Exception):
    """The site cannot be built here (Sphinx or myst-nb missing)."""


class DocsBuildFailed(Exception):
    """``sphinx -W`` exited non-zero; the message ends with the log's last lines."""


def notebooks() -> list[Path]:
    """The course notebooks, as the docs build and the site see them."""
    return sorted(NOTEBOOKS.glob("[0-9]*.ipynb"))


def _sources() -> list[Path]:
    package = [p for p in (REPO / "ikteach").rglob("*") if p.suffix in SOURCE_SUFFIXES and p.is_file()]
    return [*notebooks(), *DOCS.glob("*.md"), *DOCS.glob("*.py"), *DOCS.glob("teacher/*.md"),
            *(DOCS / "_static").glob("*.*"), *(DOCS / "_templates").glob("*.*"), *package]


def out_of_date() -> str | None:
    """Why ``docs/_build/html`` must be (re)built, or ``None`` when it is newer than its sources."""
    index = DOCS_HTML / "index.html"
    if not index.is_file():
        return f"{index.relative_to(REPO)} is missing"
    missing = [nb.name for nb in notebooks() if not (DOCS_HTML / "notebooks" / f"{nb.stem}.html").is_file()]
    if missing:
        return f"the site has no page for {missing}"
    built = index.stat().st_mtime
    newer = [p.relative_to(REPO).as_posix() for p in _sources() if p.stat().st_mtime > built]
    return f"{newer[:3]} changed since the site was built" if newer else None


@contextlib.contextmanager
def _lock() -> Iterator[None]:
    """An exclusive lock on ``docs/_build/.build.lock`` (held while one worker checks and builds)."""
    lock = DOCS_HTML.parent / ".build.lock"
    lock.parent.mkdir(parents=True, exist_ok=True)
    with lock.open("w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def build_if_needed(log: Path) -> None:
    """Build the site when :func:`out_of_date` says so (one worker at a time); the log goes to ``log``.

    Raises :class:`DocsUnavailable` without Sphinx/myst-nb and :class:`DocsBuildFailed` when the
    build fails."""
    with _lock():
        why = out_of_date()
        if why is None:
            return
        try:
            import myst_nb  # noqa: F401
            import sphinx  # noqa: F401
        except ImportError:
            raise DocsUnavailable(f"the docs need building ({why}) but Sphinx/myst-nb are not installed "
                                  '(pip install -e ".[docs]")') from None
        log.parent.mkdir(parents=True, exist_ok=True)
        with log.open("wb") as out:
            proc = subprocess.run([sys.executable, *BUILD_CMD], cwd=REPO, stdout=out, stderr=subprocess.STDOUT,
                                  stdin=subprocess.DEVNULL, timeout=1500, check=False)
        if proc.returncode != 0:
            tail = "\n".join(log.read_text(errors="replace").splitlines()[-40:])
            raise DocsBuildFailed(f"building the docs ({why}) failed with exit {proc.returncode}:\n{tail}")


def _code(nb: Any) -> list[str]:
    return [c.source for c in nb.cells if c.cell_type == "code"]


def executed_copy(path: Path) -> Any | None:
    """The docs build's executed copy of notebook ``path`` (an ``nbformat`` node), or ``None`` when
    there is no current one: the site out of date, no copy, other code than the committed
    notebook's, a build that did not run every notebook afresh (``IKTEACH_DOCS_EXECUTION=cache``),
    or a code cell that did not run."""
    import nbformat

    copy = EXECUTED / path.name
    stamp = DOCS_HTML / ".nb_execution_mode"   # written by docs/conf.py when a build finishes
    if out_of_date() is not None or not copy.is_file() or not stamp.is_file():
        return None
    if stamp.read_text().strip() != "force":   # "cache" may hold a run of older library code
        return None
    ran = nbformat.read(copy, as_version=4)
    if _code(ran) != _code(nbformat.read(path, as_version=4)):
        return None
    if any(c.get("execution_count") is None for c in ran.cells if c.cell_type == "code" and c.source.strip()):
        return None
    return ran
