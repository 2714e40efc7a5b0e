"""The site's configurable parts, from quick builds that do not run the notebooks
(``-D nb_execution_mode=off``): launch buttons from the teacher's settings, the teachers' build
with the reference solutions, the generated exercises page.

The full site (notebooks executed) is checked in a browser by ``tests/browser/test_docs.py``.
"""

from __future__ import annotations

import fcntl
import html
import inspect
import os
import re
import subprocess
import sys
from pathlib import Path
from urllib.parse import parse_qs, urlparse

import pytest

REPO = Path(__file__).resolve().parent.parent
DOCS = REPO / "docs"
sys.path.insert(0, str(DOCS))

pytest.importorskip("sphinx")
pytest.importorskip("myst_nb")
course_pages = pytest.importorskip("course_pages")

NOTEBOOKS = sorted((REPO / "notebooks").glob("[0-9]*.ipynb"))


def _build(out: Path, *args: str, **env: str) -> Path:
    full_env = {k: v for k, v in os.environ.items() if not k.startswith("IKTEACH_")}
    full_env.update(env)
    cmd = [sys.executable, "-m", "sphinx", "-W", "-q", "-b", "html", "-D", "nb_execution_mode=off", *args,
           str(DOCS), str(out)]
    proc = subprocess.run(cmd, cwd=REPO, env=full_env, capture_output=True, text=True, timeout=600, check=False)
    assert proc.returncode == 0, f"{' '.join(cmd)}:\n{proc.stdout[-2000:]}\n{proc.stderr[-3000:]}"
    return out


def _once(tmp_path_factory: pytest.TempPathFactory, name: str, *args: str, **env: str) -> Path:
    """:func:`_build` once per test run: under pytest-xdist the workers share the build (a file
    lock in the run's common temporary folder), so a module-scoped site is not built per worker."""
    run = os.environ.get("PYTEST_XDIST_TESTRUNUID")
    if run is None:
        return _build(tmp_path_factory.mktemp(name) / "html", *args, **env)
    root = tmp_path_factory.getbasetemp().parent / f"sites-{run}" / name
    root.mkdir(parents=True, exist_ok=True)
    with (root / ".lock").open("w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        if not (root / "built").is_file():
            _build(root / "html", *args, **env)
            (root / "built").touch()
    return root / "html"


@pytest.fixture(scope="module")
def teacher_site(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return _once(tmp_path_factory, "teacher", "-t", "teacher",
                 IKTEACH_REPOSITORY_URL="https://github.com/example-school/ik-course",
                 IKTEACH_REPOSITORY_BRANCH="spring", IKTEACH_JUPYTERHUB_URL="https://hub.example.edu",
                 IKTEACH_JUPYTERLAB_URL="http://localhost:8899/lab/tree/course/")


@pytest.fixture(scope="module")
def student_site(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return _once(tmp_path_factory, "student")


def test_launch_buttons_follow_the_teachers_settings(teacher_site: Path) -> None:
    for nb in NOTEBOOKS:
        page = html.unescape((teacher_site / "notebooks" / f"{nb.stem}.html").read_text())
        path = f"notebooks/{nb.name}"
        assert f"https://mybinder.org/v2/gh/example-school/ik-course/spring?urlpath=lab/tree/{path}" in page
        assert f"https://colab.research.google.com/github/example-school/ik-course/blob/spring/{path}" in page
        (hub,) = re.findall(r'href="(https://hub\.example\.edu/[^"]+)"', page)
        assert urlparse(hub).path == "/hub/user-redirect/git-pull"
        assert parse_qs(urlparse(hub).query) == {"repo": ["https://github.com/example-school/ik-course"],
                                                 "urlpath": [f"lab/tree/ik-course/{path}"], "branch": ["spring"]}
        assert f"http://localhost:8899/lab/tree/course/{nb.name}" in page


def test_without_a_repository_a_notebook_page_has_the_download_and_the_local_jupyterlab(student_site: Path) -> None:
    for nb in NOTEBOOKS:
        page = (student_site / "notebooks" / f"{nb.stem}.html").read_text()
        assert "mybinder.org" not in page and "colab.research" not in page
        assert f'href="http://localhost:8888/lab/tree/{nb.name}"' in page
        assert f'href="../_sources/notebooks/{nb.name}"' in page
        assert (student_site / "_sources" / "notebooks" / nb.name).read_bytes() == nb.read_bytes()


def _text(path: Path) -> str:
    """A page's text: tags dropped (code is highlighted span by span), entities and Sphinx's
    typographic quotes undone."""
    text = html.unescape(re.sub(r"<[^>]+>", "", path.read_text()))
    return text.replace("\u2019", "'").replace("\u2018", "'").replace("\u201c", '"').replace("\u201d", '"')


def test_teachers_build_shows_every_reference_solution(teacher_site: Path) -> None:
    rows = course_pages.exercises(NOTEBOOKS)
    page = _text(teacher_site / "teacher" / "solutions.html")
    missing = [e.checker for e in rows if e.solution is None]
    assert not missing, f"no reference solution passes {missing}"
    own = {f.__module__ for f in course_pages.solutions()}
    for e in rows:  # a checker module with a solutions module of its own name takes its answer from there
        mine = f"ikteach.course.exercises.solutions_{e.module.rsplit('.', 1)[-1]}"
        if mine in own:
            assert e.solution.__module__ == mine, f"{e.checker}: shown with {e.solution.__module__}"
    for e in rows:
        assert e.checker in page
        body = inspect.getsource(e.solution).rstrip().splitlines()[-1].strip()
        assert body in page, f"the solution of {e.checker} ({e.solution.__name__}) is not on the page"
    index = (teacher_site / "index.html").read_text()
    assert 'href="teacher/solutions.html"' in index


def test_students_build_has_no_teacher_pages(student_site: Path) -> None:
    assert not (student_site / "teacher").exists()
    assert "teacher/solutions" not in (student_site / "index.html").read_text()


def test_exercises_page_is_generated_from_the_checkers(student_site: Path) -> None:
    rows = course_pages.exercises(NOTEBOOKS)
    names = {n for n, _, _ in course_pages.checkers()}
    assert {e.checker for e in rows} == names and len(names) >= 20
    raw = (student_site / "exercises.html").read_text()
    page = _text(student_site / "exercises.html")
    for e in rows:
        assert e.notebook is not None, f"{e.checker}: no notebook calls it"
        assert e.title and e.title.startswith("Exercise"), f"{e.checker}: no exercise title above its call"
        assert e.checker in page and e.title in page
        assert f'href="notebooks/{Path(e.notebook).stem}.html' in raw
    positions = [page.index(e.checker) for e in rows]
    assert positions == sorted(positions), "the exercises are not in course order"
