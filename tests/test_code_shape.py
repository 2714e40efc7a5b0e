"""The shape of the code: layers whose imports point one way, and functions short enough to read.

* Layers (lowest first): ``errors`` < ``model`` < ``io`` < ``kinematics`` < ``ik`` < ``analysis``
  < ``viz`` < ``course`` < the top (``cli``, ``app``, ``__main__``, ``__init__``). A module may
  import its own layer and the layers below it, never one above; the modules' imports make no
  cycle (imports inside functions count too: they are the same dependency, only later).
* Every function and method: cyclomatic complexity (radon's count, the measure the redesign issue
  used) at most 15, and a body (docstring excluded) of at most 60 lines. The one exception is the
  private fast kernel ``ikteach/kinematics/kernel.py``, which ``tests/test_kernel.py`` pins to
  the readable reference on every bone of every skeleton.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parent.parent / "ikteach"
LAYERS = ["errors", "model", "io", "kinematics", "ik", "analysis", "viz", "course", "top"]
TOP = {"cli", "app", "app_static", "voila_launch", "__main__", "__init__"}
KERNEL_EXCEPTION = {"kinematics/kernel.py"}
MAX_COMPLEXITY = 15
MAX_BODY_LINES = 60


def _modules() -> dict[str, Path]:
    """Dotted module name (without ``ikteach.``) -> file, for every module of the package."""
    out = {}
    for path in sorted(PKG.rglob("*.py")):
        rel = path.relative_to(PKG).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__" and len(parts) > 1:
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def _layer(mod: str) -> int:
    head = mod.split(".")[0]
    if head in TOP:
        return LAYERS.index("top")
    assert head in LAYERS, f"module ikteach.{mod} is in no layer; add its folder to LAYERS"
    return LAYERS.index(head)


def _imports(mod: str, path: Path, known: set[str]) -> set[str]:
    """The ikteach modules that ``mod`` imports (relative or absolute), anywhere in the file."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    is_pkg = path.name == "__init__.py"
    here = mod.split(".") if is_pkg else mod.split(".")[:-1]
    found: set[str] = set()
    for node in ast.walk(tree):
        names: list[str] = []
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = here[: len(here) - (node.level - 1)] if node.level > 1 else here
                prefix = ".".join([*base, node.module] if node.module else base)
            elif node.module and (node.module == "ikteach" or node.module.startswith("ikteach.")):
                prefix = node.module[len("ikteach."):] if node.module != "ikteach" else ""
            else:
                continue
            for alias in node.names:
                full = f"{prefix}.{alias.name}" if prefix else alias.name
                names.append(full if full in known else prefix)
        elif isinstance(node, ast.Import):
            names = [a.name[len("ikteach."):] for a in node.names if a.name.startswith("ikteach.")]
        for n in names:
            while n and n not in known:
                n = n.rpartition(".")[0]
            if n and n != mod:
                found.add(n)
    return found


def _graph() -> dict[str, set[str]]:
    mods = _modules()
    known = set(mods) | {""}
    return {m: _imports(m, p, known) - {""} for m, p in mods.items()}


def test_every_module_is_in_a_layer() -> None:
    for mod in _modules():
        if mod:
            _layer(mod)


def test_imports_point_down() -> None:
    upward = []
    for mod, deps in _graph().items():
        if not mod or mod.split(".")[0] in TOP:
            continue
        for dep in deps:
            if _layer(dep) > _layer(mod):
                upward.append(f"ikteach.{mod} imports ikteach.{dep} ({LAYERS[_layer(dep)]} is above "
                              f"{LAYERS[_layer(mod)]})")
    assert not upward, "upward imports:\n" + "\n".join(sorted(upward))


def test_no_import_cycle() -> None:
    graph = {m: {d for d in deps if not d.endswith("__init__")} for m, deps in _graph().items() if m}
    # a package's __init__ that re-exports nothing makes no edge; a cycle is a path back to itself
    state: dict[str, int] = {}
    stack: list[str] = []
    cycles: list[str] = []

    def visit(m: str) -> None:
        state[m] = 1
        stack.append(m)
        for d in sorted(graph.get(m, ())):
            if d not in graph:
                continue
            if state.get(d) == 1:
                cycles.append(" -> ".join(stack[stack.index(d):] + [d]))
            elif d not in state:
                visit(d)
        stack.pop()
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m)
    assert not cycles, "import cycles:\n" + "\n".join(cycles)


def _functions() -> list[tuple[str, ast.FunctionDef | ast.AsyncFunctionDef]]:
    out = []
    for path in sorted(PKG.rglob("*.py")):
        rel = str(path.relative_to(PKG))
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                out.append((rel, node))
    return out


def _body_lines(fn: ast.FunctionDef | ast.AsyncFunctionDef) -> int:
    body = fn.body
    if body and isinstance(body[0], ast.Expr) and isinstance(getattr(body[0], "value", None), ast.Constant) \
            and isinstance(body[0].value.value, str):
        body = body[1:]
    if not body:
        return 0
    return int(body[-1].end_lineno or body[-1].lineno) - body[0].lineno + 1


def test_functions_are_short() -> None:
    long = [f"ikteach/{rel}:{fn.lineno} {fn.name}: {_body_lines(fn)} lines"
            for rel, fn in _functions() if rel not in KERNEL_EXCEPTION and _body_lines(fn) > MAX_BODY_LINES]
    assert not long, f"function bodies over {MAX_BODY_LINES} lines:\n" + "\n".join(long)


def test_functions_are_simple() -> None:
    cc = pytest.importorskip("radon.complexity", reason="radon (in the test extra) measures complexity")
    high = []
    for path in sorted(PKG.rglob("*.py")):
        rel = str(path.relative_to(PKG))
        if rel in KERNEL_EXCEPTION:
            continue
        for block in cc.cc_visit(path.read_text(encoding="utf-8")):
            items = [block, *getattr(block, "closures", [])]
            for b in items:
                if b.complexity > MAX_COMPLEXITY:
                    high.append(f"ikteach/{rel}:{b.lineno} {b.fullname}: complexity {b.complexity}")
    assert not high, f"functions above complexity {MAX_COMPLEXITY}:\n" + "\n".join(high)
