"""``ik.js`` (the solver the page runs) is pinned to ``ikteach.solve``, as the kernel fast path is.

The same problems go through :func:`ikteach.solve` and through ``ikteach/viz/static/ik.js`` under
Node (one process per batch, JSON over stdin/stdout; ``tests/ikjs.py`` builds them), and for each:
the same stop reason, the same iteration count, the pose to 1e-9 rad (translations to 1e-9 × the
skeleton's size) and the error history to 1e-9 × the skeleton's size (its bounding-box diagonal).
Over 1,000 problems on every method of :data:`ikteach.METHODS`, on more than five skeletons
(bundled humanoid, course files, CMU ASF and BVH, a Bandai-style six-channel BVH, files of other
writers), with reachable and unreachable targets, joint limits, straight (singular) start poses,
clamps, line search and short runs; NaN/inf targets, wrong shapes, unknown methods and bad settings
are refused by both. Then copies of ``ik.js`` with one deliberate mistake each (a sign, an axis
order, a stop threshold, …) must each be caught by the same comparison.

Without Node the tests skip and say why; ``IKTEACH_REQUIRE_BROWSER=1`` (CI) makes them fail.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from ikjs import BAD_OPTIONS, BAD_TARGETS, IK_JS, REQUIRE, Case, cases, node_or_reason, problems, run_node

import ikteach
from ikteach.errors import IKTeachError

TOL = 1e-9        # rad for the pose's angles; × the skeleton's size for its translations and the errors
SENSITIVE = 1e-11  # Python's own change under a one-ulp move of the target that explains a difference


@pytest.fixture(scope="module")
def node() -> str:
    exe, why = node_or_reason()
    if exe is None:
        if REQUIRE:
            pytest.fail(f"{why} (IKTEACH_REQUIRE_BROWSER=1: the ik.js tests must run)", pytrace=False)
        pytest.skip(why)
    return exe


@pytest.fixture(scope="module")
def all_cases(tmp_path_factory: pytest.TempPathFactory) -> list[Case]:
    return cases(tmp_path_factory.mktemp("ikjs"))


def _python(case: Case, target: object, options: dict[str, object]) -> dict[str, object]:
    try:
        r = ikteach.solve(case.chain.skeleton, case.pose, target, case.chain, **options)  # type: ignore[arg-type]
    except IKTeachError as exc:
        return {"fail": str(exc), "kind": type(exc).__name__}
    return {"theta": r.theta, "reason": r.reason, "iterations": r.iterations, "errors": r.history.error}


def _models(cs: list[Case]) -> dict[str, dict[str, object]]:
    return {c.name: ikteach.page_model(c.chain, c.pose) for c in cs}


def _batch(cs: list[Case], methods: list[str]) -> list[tuple[Case, object, dict[str, object]]]:
    out = []
    for k, c in enumerate(cs):
        out += [(c, t, o) for t, o in problems(c, methods, seed=k)]
    return out


def _deviation(case: Case, py: dict[str, object], js: dict[str, object]) -> tuple[float, str]:
    """``(deviation, in words)``: the largest of the pose's (rad; translations ÷ size) and the error
    history's (÷ size) differences; ``inf`` when one raised and the other did not, or the reason,
    the iteration count or the history's length differ; ``0`` when both raised."""
    if "fail" in py or "fail" in js:
        if "fail" in py and "fail" in js:
            return 0.0, "both refused it"
        return math.inf, f"python {py.get('fail', py.get('reason'))!r} vs ik.js {js.get('fail', js.get('reason'))!r}"
    if py["reason"] != js["reason"] or py["iterations"] != js["iterations"]:
        return math.inf, f"{py['reason']}/{py['iterations']} vs ik.js {js['reason']}/{js['iterations']}"
    e_py, e_js = np.asarray(py["errors"], dtype=float), np.asarray(js["errors"], dtype=float)
    if e_py.shape != e_js.shape:
        return math.inf, f"error histories of {e_py.size} and {e_js.size} values"
    sk = case.chain.skeleton
    d = np.abs(np.asarray(js["theta"], dtype=float) - np.asarray(py["theta"], dtype=float))
    rot = float(d[sk.dof_is_rot].max(initial=0.0))
    trans = float(d[~sk.dof_is_rot].max(initial=0.0)) / case.size
    de = float(np.abs(e_js - e_py).max(initial=0.0)) / case.size
    return max(rot, trans, de), f"pose off by {rot:.2e} rad / {trans:.2e} × size, errors by {de:.2e} × size"


def _sensitivity(case: Case, target: object, options: dict[str, object], py: dict[str, object]) -> float:
    """How far Python's own answer moves when the target moves by one rounding error (× (1 ± 2⁻⁵²)):
    :func:`_deviation` between the two Python solves, the worse of the two."""
    worst = 0.0
    for f in (1 + 2.0**-52, 1 - 2.0**-52):
        moved = (np.asarray(target, dtype=float) * f).tolist()
        worst = max(worst, _deviation(case, py, _python(case, moved, options))[0])
    return worst


def _judge(rows: list[tuple[Case, object, dict[str, object], dict[str, object], dict[str, object]]],
           first: bool = False) -> tuple[list[str], list[str], list[float]]:
    """``(failures, sensitive, deviations of the equal ones)``. A problem differs when the deviation
    exceeds the tolerance; that is *explained* (sensitive, not a failure) when Python's own answer
    moves by more than 1 % of the tolerance under a one-ulp change of the target: such a problem
    amplifies rounding (a chaotic jump between poses, a singular value at rounding level), so no
    second implementation, nor Python on another BLAS, can agree with it to 1e-9."""
    failures: list[str] = []
    sensitive: list[str] = []
    equal: list[float] = []
    for c, t, o, py, js in rows:
        dev, words = _deviation(c, py, js)
        if dev <= TOL:
            equal.append(dev)
            continue
        own = _sensitivity(c, t, o, py)
        line = f"{c.name} {o} target {t}: {words} (python moves by {own:.1e} under one ulp)"
        (sensitive if own > SENSITIVE else failures).append(line)
        if first and failures:  # a broken copy: one unexplained difference is enough
            break
    return failures, sensitive, equal


Row = tuple[Case, object, dict[str, object], dict[str, object], dict[str, object]]


def _run(node: str, cs: list[Case], batch: list[tuple[Case, object, dict[str, object]]], ik_js: Path = IK_JS,
         python: list[dict[str, object]] | None = None) -> list[Row]:
    """``(case, target, options, Python's answer, ik.js's answer)`` for every problem of ``batch``."""
    got = run_node(node, _models(cs), [{"model": c.name, "target": t, "options": o} for c, t, o in batch], ik_js)
    js = got["results"]
    assert isinstance(js, list) and len(js) == len(batch)
    py = python if python is not None else [_python(c, t, o) for c, t, o in batch]
    return [(c, t, o, p, r) for (c, t, o), p, r in zip(batch, py, js, strict=True)]


def test_page_model_is_json(all_cases: list[Case]) -> None:
    for c in all_cases:
        model = ikteach.page_model(c.chain, c.pose)
        text = json.dumps(model, allow_nan=False)
        back = json.loads(text)
        assert back["chain"]["dof"] == c.chain.dof.tolist()
        assert back["theta"] == c.pose.tolist()
        assert [m["name"] for m in back["methods"]] == list(ikteach.METHODS)
        assert len(back["bones"]["names"]) == c.chain.skeleton.n_bones


def test_ik_js_equals_python(node: str, all_cases: list[Case]) -> None:
    batch = _batch(all_cases, list(ikteach.METHODS))
    rows = _run(node, all_cases, batch)
    failures, sensitive, equal = _judge(rows)
    assert not failures, f"{len(failures)} of {len(rows)} problems differ:\n" + "\n".join(failures[:40])
    assert len(equal) >= 1000, f"only {len(equal)} problems compared equal"
    assert len(sensitive) <= 0.05 * len(rows), "\n".join(sensitive)
    same = [(c.name, str(o["method"])) for c, _, o, py, js in rows if _deviation(c, py, js)[0] <= TOL]
    equal_cases = {name for name, _ in same}
    assert len(equal_cases) >= 5
    assert {m for _, m in same} == set(ikteach.METHODS)
    reasons: dict[str, int] = {}
    for *_, py, _js in rows:
        reasons[str(py.get("reason", "refused"))] = reasons.get(str(py.get("reason", "refused")), 0) + 1
    # the problems reach the ways a solve can end under these settings
    assert {"converged", "unreachable", "max_iter", "limits"} <= set(reasons), reasons
    print(f"\n{len(rows)} problems on {len(equal_cases)} chains: {len(equal)} equal (max deviation "
          f"{max(equal):.2e}), {len(sensitive)} rounding-sensitive; reasons {reasons}")
    for line in sensitive:
        print("  sensitive:", line)


def test_bad_input_is_refused_by_both(node: str, all_cases: list[Case]) -> None:
    c = all_cases[0]
    good = c.chain.skeleton and ikteach.effector_points(c.chain.skeleton, c.pose, c.chain)[0].tolist()
    batch: list[tuple[Case, object, dict[str, object]]] = [(c, t, {"method": "dls"}) for t in BAD_TARGETS]
    batch += [(c, good, o) for o in BAD_OPTIONS]
    for _, _, _, py, js in _run(node, all_cases[:1], batch):
        assert "fail" in py and "fail" in js, (py, js)
        assert "\n" not in str(js["fail"])
        # (an unknown method is an UnknownMethodError, a ParameterError)
        kind = {"TargetError": "target", "ParameterError": "parameter",
                "UnknownMethodError": "parameter"}[str(py["kind"])]
        assert js["kind"] == kind, (py, js)


# -- deliberately broken copies of ik.js: each one is caught -------------------------------------------

MUTANTS: dict[str, tuple[str, str]] = {
    "sign of a Jacobian column": ("J0[c] = u[1] * r2 - u[2] * r1;", "J0[c] = u[2] * r1 - u[1] * r2;"),
    "rotation sense of G R(axis, θ)": ("row[i] = gi * cs + gj * sn;", "row[i] = gi * cs - gj * sn;"),
    "Euler axes in the wrong order": ("for (const [k, axis, c] of prog.rot[b]) {",
                                      "for (const [k, axis, c] of [...prog.rot[b]].reverse()) {"),
    "axis x read as y": ("const i = (axis + 1) % 3, j = (axis + 2) % 3;\n  for (const row of G)",
                         "const i = (axis + 2) % 3, j = (axis + 1) % 3;\n  for (const row of G)"),
    "C⁻¹ left out": ("W[b] = prep.plainC[b] ? G : matmul3(G, prep.Cinv[b]);", "W[b] = G;"),
    "converged at 2 tol": ('if (err < this.tol) return "converged";\n    const slow',
                           'if (err < 2 * this.tol) return "converged";\n    const slow'),
    "beyond reach at 1e-3": ("export const BEYOND_REL = 1e-9;", "export const BEYOND_REL = 1e-3;"),
    "patience off by one": ("sinceBest >= this.patience", "sinceBest > this.patience"),
    "pinv tolerance relative": ("return svdApply(svd(J), e, (s) => (s > tol ? 1 / s : 0));",
                                "const f = svd(J);\n  return svdApply(f, e, (s) => (s > tol * f.s[0] ? 1 / s : 0));"),
    "damping λ instead of λ²": ("export const dls_damping = (e2, { lam = 0.1 } = {}) => lam * lam;",
                                "export const dls_damping = (e2, { lam = 0.1 } = {}) => lam;"),
    "no clip into the limits": ("if (P.limits) { const qc = clip(qn, P.lo, P.hi);", "if (P.limits) { const qc = qn;"),
    "slow test without progress_tol": ("const slow = errAgo - err <= this.progress_tol * err;",
                                       "const slow = errAgo - err <= 0;"),
}


MutantBatch = tuple[list[Case], list[tuple[Case, object, dict[str, object]]], list[dict[str, object]]]


@pytest.fixture(scope="module")
def mutant_batch(all_cases: list[Case]) -> MutantBatch:
    cs = [c for c in all_cases if c.name in ("humanoid", "course nycu", "cmu 02_01 bvh", "planar arm straight")]
    batch = []
    for k, c in enumerate(cs):
        batch += [(c, t, o) for t, o in problems(c, list(ikteach.METHODS), seed=k, n_reach=1)]
    return cs, batch, [_python(c, t, o) for c, t, o in batch]


@pytest.mark.parametrize("name", list(MUTANTS))
def test_a_broken_copy_is_caught(node: str, name: str, tmp_path: Path, mutant_batch: MutantBatch) -> None:
    old, new = MUTANTS[name]
    src = IK_JS.read_text(encoding="utf-8")
    assert src.count(old) == 1, f"the mutant's text is not in ik.js exactly once: {old!r}"
    broken = tmp_path / "ik.js"
    broken.write_text(src.replace(old, new), encoding="utf-8")
    cs, batch, python = mutant_batch
    rows = _run(node, cs, batch, broken, python)
    failures, _, _ = _judge(rows, first=True)
    assert failures, f"the broken copy ({name}) passed all {len(rows)} problems"
