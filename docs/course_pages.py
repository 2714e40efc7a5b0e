"""The site's generated course pages: the index of exercises and the teachers' solutions.

Both are written from the code at every build, so they cannot go stale:

* an exercise is a public ``check_<name>`` function of a module in ``ikteach.course.exercises``;
  what it practises is the first paragraph of its docstring;
* its notebook is the course notebook whose code calls ``check_<name>(``; its title is the nearest
  markdown line above that call that names an exercise ("## Exercise 4a · …",
  "**Exercise 6.1 — …**");
* its reference solution is the function of ``ikteach.course.exercises.solutions*`` that the
  checker accepts (by name, by module, by shared words, then any: :func:`solution_for`).

``docs/conf.py`` calls :func:`write_pages`; ``docs/exercises.md`` and ``docs/teacher/solutions.md``
include the generated Markdown.
"""

from __future__ import annotations

import importlib
import inspect
import json
import pkgutil
import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

EXERCISES_PACKAGE = "ikteach.course.exercises"
TITLE = re.compile(r"^[ \t]*(?:#+[ \t]*|\*\*)[ \t]*(Exercises?\b[^*\n]*?)[ \t]*(?:\*\*.*)?$", re.MULTILINE)
BOOK_REFERENCE = re.compile(r"\s*\(DESIGN\.md[^)]*\)")  # the project's private notes are not cited


@dataclass(frozen=True)
class Exercise:
    """One checker, where the course uses it and the reference solution it accepts."""

    checker: str
    module: str
    practises: str
    notebook: str | None  # file name, e.g. "04_pseudoinverse_variants.ipynb"
    notebook_title: str | None
    title: str | None
    solution: Callable[..., Any] | None


def _first_paragraph(obj: Any) -> str:
    doc = inspect.getdoc(obj) or ""
    para = doc.split("\n\n")[0].replace("\n", " ").strip()
    return BOOK_REFERENCE.sub("", para)


def checkers() -> list[tuple[str, str, Callable[..., Any]]]:
    """``(name, module, function)`` of every public ``check_*`` in the exercises package."""
    pkg = importlib.import_module(EXERCISES_PACKAGE)
    found = []
    for info in pkgutil.iter_modules(pkg.__path__):
        if info.name.startswith("_") or info.name.startswith("solutions"):
            continue
        mod = importlib.import_module(f"{EXERCISES_PACKAGE}.{info.name}")
        for name, fn in inspect.getmembers(mod, inspect.isfunction):
            if name.startswith("check_") and fn.__module__ == mod.__name__:
                found.append((name, mod.__name__, fn))
    return found


def solutions() -> list[Callable[..., Any]]:
    """Every public function of the ``solutions*`` modules, in source order."""
    pkg = importlib.import_module(EXERCISES_PACKAGE)
    out = []
    for info in sorted(pkgutil.iter_modules(pkg.__path__), key=lambda i: i.name):
        if info.name.startswith("solutions"):
            mod = importlib.import_module(f"{EXERCISES_PACKAGE}.{info.name}")
            fns = [f for n, f in inspect.getmembers(mod, inspect.isfunction)
                   if not n.startswith("_") and f.__module__ == mod.__name__]
            out += sorted(fns, key=lambda f: f.__code__.co_firstlineno)
    return out


def _accepted(check: Callable[..., Any], candidate: Callable[..., Any]) -> bool:
    try:
        return bool(check(candidate, quiet=True))
    except Exception:  # noqa: BLE001 - a checker that breaks on a wrong candidate means "no"
        return False


def solution_for(name: str, check: Callable[..., Any], pool: list[Callable[..., Any]],
                 module: str = "") -> Callable[..., Any] | None:
    """The reference solution ``check`` accepts, tried in this order: the same name without
    ``check_``; functions of the solutions module named after the checker's module
    (``exercises.homework_pinv`` → ``solutions_homework``); functions sharing a word of the name
    (``check_homework_pinv`` → ``pinv_tol``); then the rest."""
    stem = name.removeprefix("check_")
    words = set(stem.split("_"))
    suffix = module.rsplit(".", 1)[-1].split("_")[0]  # exercises.homework_pinv → homework

    def rank(fn: Callable[..., Any]) -> tuple[int, int, int]:
        same_module = fn.__module__.endswith(f"solutions_{suffix}")
        return (fn.__name__ != stem, not same_module, -len(words & set(fn.__name__.split("_"))))

    return next((fn for fn in sorted(pool, key=rank) if _accepted(check, fn)), None)


Use = tuple[str, str | None, str | None, int]


def notebook_uses(notebooks: list[Path]) -> dict[str, Use]:
    """``check_name -> (notebook file, notebook title, exercise title, cell index)`` from the
    notebooks' code (the first call of each checker)."""
    uses: dict[str, Use] = {}
    for nb in notebooks:
        cells = json.loads(nb.read_text())["cells"]
        nb_title, last_title = None, None
        for index, cell in enumerate(cells):
            src = "".join(cell["source"])
            if cell["cell_type"] == "markdown":
                if nb_title is None and src.lstrip().startswith("# "):
                    nb_title = src.lstrip()[2:].splitlines()[0].strip()
                titles = [m.group(1).rstrip(" .:—-") for m in TITLE.finditer(src)]
                titles = [t for t in titles if not re.fullmatch(r"Exercises?", t)] or titles
                last_title = titles[-1] if titles else last_title
                continue
            for name in re.findall(r"\b(check_\w+)\(", src):
                uses.setdefault(name, (nb.name, nb_title, last_title, index))
    return uses


def exercises(notebooks: list[Path]) -> list[Exercise]:
    """Every exercise, in course order (by notebook, then by place in the notebook)."""
    uses = notebook_uses(notebooks)
    pool = solutions()
    order = {nb.name: i for i, nb in enumerate(notebooks)}
    rows = []
    for name, module, fn in checkers():
        nb, nb_title, title, index = uses.get(name, (None, None, None, 0))
        ex = Exercise(name, module, _first_paragraph(fn), nb, nb_title, title, solution_for(name, fn, pool, module))
        rows.append(((order.get(nb or "", len(order)), index, name), ex))
    return [ex for _, ex in sorted(rows, key=lambda r: r[0])]


def _markdown_text(text: str) -> str:
    """A docstring's reST inline markup as Markdown (``x`` is already a code span in MyST)."""
    return re.sub(r":(?:func|class|mod|meth|attr):`~?([^`]+)`", r"`\1`", text)


def exercises_markdown(rows: list[Exercise]) -> str:
    parts: list[str] = []
    current = None
    for e in rows:
        if e.notebook != current:
            current = e.notebook
            if e.notebook:
                stem = Path(e.notebook).stem
                parts += ["", f"## {e.notebook_title or stem}", "",
                          f"Notebook {{doc}}`notebooks/{stem}` (`{e.notebook}`).", ""]
            else:
                parts += ["", "## Not yet in a notebook", ""]
        parts += [f"**{e.title or e.checker}** (checker `{e.checker}`)", f": {_markdown_text(e.practises)}", ""]
    return "\n".join(parts).lstrip() + "\n" + mistakes_section()


def mistakes_section() -> str:
    """The course's numbered mistakes (``ikteach.course.exercises.MISTAKES``) as a section: the
    numbers notebooks 10 and 11 and the checkers' messages use."""
    table = importlib.import_module(EXERCISES_PACKAGE).mistakes_markdown()
    return ("\n## The numbered mistakes\n\nA checker that recognises a mistake starts its message with its "
            "number, `mistake N (…)`; notebook 10 measures 1–7 "
            "(its sections carry these numbers).\n\n" + table + "\n")


def solutions_markdown(rows: list[Exercise]) -> str:
    parts: list[str] = []
    for e in rows:
        where = f"notebook `{e.notebook}`" if e.notebook else "no notebook yet"
        parts += [f"## {e.title or e.checker}", "",
                  f"{where}; checker `{e.checker}`: {_markdown_text(e.practises)}", ""]
        if e.solution is None:
            parts += [":::{warning}", f"No reference solution in `{EXERCISES_PACKAGE}.solutions*` passes "
                      f"`{e.checker}`.", ":::", ""]
            continue
        src = inspect.getsource(e.solution).rstrip()
        parts += [f"`{e.solution.__module__}.{e.solution.__name__}`, accepted by `{e.checker}`:", "",
                  "```python", src, "```", ""]
    return "\n".join(parts)


def write_pages(out_dir: Path, notebooks: list[Path], teacher: bool) -> list[Exercise]:
    """Write ``exercises.md`` (and with ``teacher`` ``solutions.md``) into ``out_dir``."""
    rows = exercises(notebooks)
    out_dir.mkdir(parents=True, exist_ok=True)
    pages = {"exercises.md": exercises_markdown(rows)}
    if teacher:
        pages["solutions.md"] = solutions_markdown(rows)
    for name, text in pages.items():
        path = out_dir / name
        if not path.exists() or path.read_text() != text:
            path.write_text(text)
    return rows
