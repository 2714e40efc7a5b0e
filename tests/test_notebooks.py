"""Every course notebook runs top to bottom from a fresh kernel on five skeletons, with no error
output; and committed notebooks carry no outputs or execution counts.

The skeletons (``SKELETONS``; each is a set of ``IKTEACH_*`` variables that ``course_setup()``
reads): ``bundled`` (the humanoid shipped with the package, no variable set), ``course`` (the
homework files ``nycu_skeleton.asf`` + ``nycu_IK.amc`` at scale 0.4), ``cmu07`` (CMU subject 07's
ASF with its walk, ``07_05-walk.amc``), ``bvh02`` (the BVH conversion of CMU 02_01) and ``wild``
(a BVH of another writer: pymo's ``AV_8Walk_Meredith``, see ``tests/data/README.md``). The last
four ship in ``tests/data`` (CMU data: mocap.cs.cmu.edu, NSF EIA-0196217). Every notebook runs on
all five: a notebook's claims that depend on the data state their condition and print what they
found instead of failing.

The claims of each notebook are checks inside it, so running it is testing them. A notebook runs
in a temporary working directory (nothing it writes lands in the repository) with
``MPLBACKEND=Agg``. No test here asserts how long a notebook takes (CI runs on busy machines):
``benchmarks/bench_notebooks.py`` measures that; a cell that hangs is stopped after
``CELL_TIMEOUT`` seconds.
On ``bundled`` a notebook is not run twice: when the docs build (``tests/docs_build.py``; ``.ci/run``
builds the site before the tests) is current and ran every notebook from a fresh kernel, the test
checks the build's executed copy instead (its code cells are the committed ones, each executed,
no error output); otherwise it runs the notebook itself.
``IKTEACH_NB_SKELETONS`` (comma-separated ids, default all) runs a subset. A notebook whose
metadata says ``"ikteach": {"skeleton_independent": true}`` (it always loads its own files, as
notebook 11 loads the homework's) runs once, on ``bundled``.

Notebook 11 also runs with the reference solutions in place of its exercise placeholders: its
"yours" column then equals the library's. ``READABLE`` notebooks are checked for what a student
reads: at most two ``assert`` lines in cells shown on the site (the others are in cells tagged
``remove-cell``) and no code line longer than 79 characters.
"""

from __future__ import annotations

import os
import re
import time
from pathlib import Path

import docs_build
import nbformat
import pytest
from nbclient import NotebookClient

REPO = Path(__file__).resolve().parent.parent
# the course files ship with the repository (CMU data: mocap.cs.cmu.edu, NSF EIA-0196217)
DATA = REPO / "tests" / "data"
DATA_MISSING_REASON = f"course data not found at {DATA} (it ships with the repository)"
NOTEBOOKS = sorted((REPO / "notebooks").glob("*.ipynb"))
IDS = [p.stem for p in NOTEBOOKS]
CELL_TIMEOUT = 900  # a hang guard, not a budget

COURSE_ENV = {
    "IKTEACH_ASF": str(DATA / "asf" / "nycu_skeleton.asf"),
    "IKTEACH_AMC": str(DATA / "amc" / "nycu_IK.amc"),
    "IKTEACH_SCALE": "0.4",
}

#: id → the IKTEACH_* variables of that skeleton ({} = the bundled humanoid).
SKELETONS: dict[str, dict[str, str]] = {
    "bundled": {},
    "course": COURSE_ENV,
    "cmu07": {"IKTEACH_ASF": str(DATA / "asf" / "07-walk.asf"),
              "IKTEACH_AMC": str(DATA / "amc" / "07_05-walk.amc")},
    "bvh02": {"IKTEACH_ASF": str(DATA / "bvh" / "02_01.bvh")},
    "wild": {"IKTEACH_ASF": str(DATA / "wild" / "bvh" / "pymo_AV_8Walk_Meredith_HVHA_Rep1.bvh")},
}
_ONLY = [k for k in os.environ.get("IKTEACH_NB_SKELETONS", "").split(",") if k]
SKELETON_IDS = [k for k in SKELETONS if not _ONLY or k in _ONLY]


def skeleton_env(skeleton: str, monkeypatch: pytest.MonkeyPatch) -> None:
    """A clean environment with the IKTEACH_* variables of ``skeleton`` (skip when its files are missing)."""
    env = SKELETONS[skeleton]
    missing = [v for v in env.values() if v.startswith(str(DATA)) and not Path(v).is_file()]
    if missing:
        pytest.skip(f"{skeleton}: {DATA_MISSING_REASON} ({missing[0]})")
    _clean_env(monkeypatch)
    for k, v in env.items():
        monkeypatch.setenv(k, v)


def _clean_env(monkeypatch: pytest.MonkeyPatch) -> None:
    for k in list(os.environ):
        if k.startswith("IKTEACH_"):
            monkeypatch.delenv(k)
    monkeypatch.setenv("MPLBACKEND", "Agg")


def _errors(nb: nbformat.NotebookNode) -> list[str]:
    out = []
    for i, cell in enumerate(nb.cells):
        for o in cell.get("outputs", []) if cell.cell_type == "code" else []:
            if o.output_type == "error":
                out.append(f"cell {i}: {o.ename}: {o.evalue}\n{cell.source[:300]}")
            elif o.output_type == "stream" and o.get("name") == "stderr" and "Traceback" in o.text:
                out.append(f"cell {i}: traceback on stderr\n{o.text[-500:]}")
    return out


def _run(path: Path, tmp_path: Path) -> float:
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(nb, timeout=CELL_TIMEOUT, kernel_name="python3", allow_errors=True,
                            resources={"metadata": {"path": str(tmp_path)}})
    t0 = time.perf_counter()
    client.execute()
    seconds = time.perf_counter() - t0
    errs = _errors(nb)
    assert not errs, f"{path.name} has error outputs:\n" + "\n\n".join(errs)
    print(f"{path.name}: {seconds:.1f} s")
    return seconds


def _skeleton_independent(path: Path) -> bool:
    meta = nbformat.read(path, as_version=4).metadata.get("ikteach", {})
    return bool(meta.get("skeleton_independent"))


def test_there_are_notebooks() -> None:
    assert len(NOTEBOOKS) >= 5, NOTEBOOKS


@pytest.mark.parametrize("skeleton", SKELETON_IDS)
@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_notebook_runs(path: Path, skeleton: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    if skeleton != "bundled" and _skeleton_independent(path):
        pytest.skip(f"{path.name} loads its own files: it runs once, on 'bundled'")
    if skeleton == "bundled" and (ran := docs_build.executed_copy(path)) is not None:
        # the docs build ran it from a fresh kernel on the bundled skeleton: check that run
        errs = _errors(ran)
        assert not errs, f"{path.name} (the docs build's run) has error outputs:\n" + "\n\n".join(errs)
        print(f"{path.name}: the docs build's run ({docs_build.EXECUTED.relative_to(REPO)})")
        return
    skeleton_env(skeleton, monkeypatch)
    _run(path, tmp_path)


def _with_solutions(nb: nbformat.NotebookNode, module: str) -> list[str]:
    """Replace each exercise's placeholder function by the reference solution of the same name."""
    done = []
    for cell in nb.cells:
        lines = cell.source.splitlines()
        if cell.cell_type != "code" or not lines or not lines[0].startswith("def ") \
                or "raise NotImplementedError" not in cell.source:
            continue
        name = lines[0][4:lines[0].index("(")]
        end = next(i for i, ln in enumerate(lines) if "raise NotImplementedError" in ln)
        cell.source = "\n".join([f"from {module} import {name}"] + lines[end + 1:])
        done.append(name)
    return done


CAPSTONE = REPO / "notebooks" / "11_homework_reproduced.ipynb"


@pytest.mark.skipif(not CAPSTONE.is_file(), reason="no capstone notebook")
def test_capstone_with_the_reference_solutions(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """With the teachers' solutions filled in, every checker passes and "yours" equals the library's."""
    _clean_env(monkeypatch)
    nb = nbformat.read(CAPSTONE, as_version=4)
    names = _with_solutions(nb, "ikteach.course.exercises.solutions_homework")
    assert names == ["chain_jacobian", "pinv_tol", "ik_loop"], names
    NotebookClient(nb, timeout=CELL_TIMEOUT, kernel_name="python3", allow_errors=True,
                   resources={"metadata": {"path": str(tmp_path)}}).execute()
    assert not _errors(nb), _errors(nb)
    text = "\n".join(o.get("text", "") for c in nb.cells if c.cell_type == "code" for o in c.outputs)
    assert text.count("✔ passed") == 3, text
    tables = [o.data["text/markdown"] for c in nb.cells if c.cell_type == "code" for o in c.outputs
              if "text/markdown" in o.get("data", {})]
    row = next(r for t in tables for r in t.splitlines() if r.startswith("| step 0.5 "))  # the last table
    _, _, report, yours, library, _ = (x.strip() for x in re.split(r"(?<!\\)\|", row))
    assert yours.split(", ")[1:] == library.split(", ")[1:], row   # same iterations and |e|
    diffs = [float(d) for d in re.findall(r"largest difference to the library: (\S+)", text)]
    assert len(diffs) == 2 and max(diffs) < 1e-9, text   # steps 0.5 and 0.0001, iteration by iteration


#: notebooks held to the reading rules (the other notebooks' owners add theirs)
READABLE = ["01_start_here", "02_skeletons_and_fk", "03_deriving_the_jacobian",
            "04_pseudoinverse_variants", "05_step_size", "06_singularities_and_damping",
            "07_interactive_reaching", "08_whole_body", "09_benchmark_table", "10_common_mistakes",
            "11_homework_reproduced"]


@pytest.mark.parametrize("stem", READABLE)
def test_notebook_reads_like_a_course(stem: str) -> None:
    path = REPO / "notebooks" / f"{stem}.ipynb"
    if not path.is_file():
        pytest.skip(f"no {path.name}")
    nb = nbformat.read(path, as_version=4)
    code = [c for c in nb.cells if c.cell_type == "code"]
    shown = [c for c in code if "remove-cell" not in c.metadata.get("tags", [])]
    asserts = [ln for c in shown for ln in c.source.splitlines() if ln.lstrip().startswith("assert")]
    assert len(asserts) <= 2, f"{path.name}: {len(asserts)} asserts a student sees:\n" + "\n".join(asserts)
    long = [ln for c in code for ln in c.source.splitlines() if len(ln) > 79]
    assert not long, f"{path.name}: code lines longer than 79 characters:\n" + "\n".join(long)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_committed_notebook_has_no_outputs(path: Path) -> None:
    nb = nbformat.read(path, as_version=4)
    nbformat.validate(nb)
    assert nb.metadata.get("kernelspec", {}).get("name") == "python3"
    dirty = [i for i, c in enumerate(nb.cells)
             if c.cell_type == "code" and (c.get("outputs") or c.get("execution_count") is not None)]
    assert not dirty, f"{path.name}: cells {dirty} carry outputs or execution counts (clear them before committing)"


def test_the_docs_builds_run_is_taken_only_when_current(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """``bundled`` reuses the docs build's executed copy only for the same code, every cell run,
    a ``force`` build newer than every source; anything else runs the notebook again."""
    html, executed = tmp_path / "html", tmp_path / "jupyter_execute"
    (html / "notebooks").mkdir(parents=True)
    executed.mkdir()
    monkeypatch.setattr(docs_build, "DOCS_HTML", html)
    monkeypatch.setattr(docs_build, "EXECUTED", executed)
    for nb in docs_build.notebooks():
        (html / "notebooks" / f"{nb.stem}.html").write_text("page")
    (html / "index.html").write_text("index")
    (html / ".nb_execution_mode").write_text("force")
    path = NOTEBOOKS[0]
    nb = nbformat.read(path, as_version=4)
    for i, cell in enumerate(c for c in nb.cells if c.cell_type == "code"):
        cell.execution_count = i + 1

    def taken(copy: nbformat.NotebookNode) -> bool:
        nbformat.write(copy, executed / path.name)
        return docs_build.executed_copy(path) is not None

    assert taken(nb)
    other = nbformat.from_dict(nb)
    next(c for c in other.cells if c.cell_type == "code").source += "\nx = 1"
    assert not taken(other)                       # other code than the committed notebook's
    unrun = nbformat.from_dict(nb)
    next(c for c in unrun.cells if c.cell_type == "code" and c.source.strip()).execution_count = None
    assert not taken(unrun)                       # a cell that did not run
    (html / ".nb_execution_mode").write_text("cache")
    assert not taken(nb)                          # a build that may hold older runs
    (html / ".nb_execution_mode").write_text("force")
    assert taken(nb)
    os.utime(html / "index.html", (0, 0))
    assert not taken(nb)                          # a source changed after the build
