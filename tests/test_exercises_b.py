"""Exercise checkers of notebooks 6–10: the reference solution passes, two typical wrong answers fail
with a hint that says what is wrong, and a placeholder that raises gets a hint instead of a crash."""

from __future__ import annotations

import numpy as np
import pytest

import ikteach.course.exercises as ex
from ikteach.course.exercises import solutions_b as S


def _dls_lam_not_squared(J, e, lam):
    return J.T @ np.linalg.solve(J @ J.T + lam * np.eye(J.shape[0]), e)


def _nullspace_unprojected(J, e, phi):
    return np.linalg.pinv(J) @ e + phi


def _nullspace_wrong_projector(J, e, phi):
    P = np.linalg.pinv(J)
    return P @ e + P @ (J @ phi)


def _blend_step(n, a, b, r):
    f = np.arange(n)
    return ((f > a) & (f < b)).astype(float)


def _forward_difference(f, q, h):
    return np.array([(f(q + h * np.eye(len(q))[k]) - f(q)) / h for k in range(len(q))]).T


def _over_h(f, q, h):
    return np.array([(f(q + h * np.eye(len(q))[k]) - f(q - h * np.eye(len(q))[k])) / h for k in range(len(q))]).T


CASES = [
    # checker, right, (wrong, expected words in the hint), (wrong, words)
    ("check_dls", S.dls,
     (_dls_lam_not_squared, "λ²"),
     (lambda J, e, lam: np.linalg.pinv(J) @ e, "does not depend on λ")),
    ("check_manipulability", S.manipulability,
     (lambda J: np.linalg.det(J @ J.T), "square root"),
     (lambda J: float(np.sqrt(abs(np.linalg.det(J.T @ J)))), "det(Jᵀ J) is always 0")),
    ("check_reachable", S.reachable,
     (lambda p, t, r: bool(np.linalg.norm(t - p) < r), "use ≤"),
     (lambda p, t, r: bool(np.linalg.norm(t) <= r), "from the pivot")),
    ("check_step_converges", S.step_converges,
     (lambda s: 0 < s <= 1, "only step ≥ 2 diverges"),
     (lambda s: 0 < s <= 2, "at step 2")),
    ("check_nullspace_step", S.nullspace_step,
     (_nullspace_unprojected, "Project it first"),
     (_nullspace_wrong_projector, "I − J⁺J")),
    ("check_blend_weights", S.blend_weights,
     (_blend_step, "jumps from 0 to 1"),
     (lambda n, a, b, r: np.ones(n), "must be 0 up to")),
    ("check_success_rate", S.success_rate,
     (lambda e, t: float(np.mean(e < t)), "fraction"),
     (lambda e, t: 100.0 * float(np.mean(~(e < t))), "counted the failures")),
    ("check_ranking", S.ranking,
     (lambda rows: [m for m, _, t in sorted(rows, key=lambda r: r[2])], "time only"),
     (lambda rows: [m for m, _, _ in sorted(rows, key=lambda r: (-r[1], r[2]))][::-1], "reversed")),
    ("check_central_difference", S.central_difference,
     (_forward_difference, "forward difference"),
     (_over_h, "divide")),
    ("check_update_degrees", S.update_degrees,
     (lambda th, d: th + d, "added radians to degrees"),
     (lambda th, d: th + np.radians(d), "np.degrees")),
]


@pytest.mark.parametrize("name, right", [(c[0], c[1]) for c in CASES], ids=[c[0] for c in CASES])
def test_reference_solution_passes(name, right):
    res = getattr(ex, name)(right, quiet=True)
    assert res, res.hint
    assert res.passed and res.name == name


@pytest.mark.parametrize("name, wrong, words", [(c[0], *w) for c in CASES for w in c[2:]],
                         ids=[f"{c[0]}-{i}" for c in CASES for i in (1, 2)])
def test_wrong_answer_gets_a_hint(name, wrong, words):
    res = getattr(ex, name)(wrong, quiet=True)
    assert not res
    assert words in res.hint, res.hint


@pytest.mark.parametrize("name", [c[0] for c in CASES])
def test_placeholder_gets_a_hint_not_an_exception(name, capsys):
    def placeholder(*args):
        raise NotImplementedError

    res = getattr(ex, name)(placeholder)
    assert not res and "NotImplementedError" in res.hint
    assert "not yet" in capsys.readouterr().out


def test_returning_none_is_explained():
    res = ex.check_dls(lambda J, e, lam: None, quiet=True)
    assert not res and "None" in res.hint
    res = ex.check_dls(lambda J, e, lam: np.linalg.solve(J @ J.T + lam**2 * np.eye(J.shape[0]), e), quiet=True)
    assert not res and "multiply by Jᵀ" in res.hint


# -- every hint branch of the checkers of notebooks 6–10 is reached by some wrong answer ---------------
def _nullspace_half(J, e, phi):
    P = np.linalg.pinv(J)
    return P @ e + 0.5 * (phi - P @ (J @ phi))


def _blend_wobble(n, a, b, r):
    w = S.blend_weights(n, a, b, r)
    w[a + 1:a + r] = w[a + 1:a + r][::-1].copy()
    return w


def _blend_linear(n, a, b, r):
    f = np.arange(n, dtype=float)
    return np.minimum(np.clip((f - a) / r, 0, 1), np.clip((b - f) / r, 0, 1))


def _dist(p, t):
    return float(np.linalg.norm(t - p))


def _central_in_place(f, q, h):
    J = S.central_difference(f, q.copy(), h)
    q[0] += 1.0
    return J


def _success_nan(e, t):
    return float("nan") if np.isnan(e).any() else 100.0 * float(np.mean(e < t))


BRANCHES = [
    ("check_dls", lambda J, e, lam: -S.dls(J, e, lam), "sign is flipped"),
    ("check_dls", lambda J, e, lam: J.T @ e, "that is Jᵀ e"),
    ("check_dls", lambda J, e, lam: 2 * S.dls(J, e, lam), "differs from Jᵀ(JJᵀ+λ²I)⁻¹e"),
    ("check_dls", lambda J, e, lam: np.linalg.solve(J @ J.T + lam**2 * np.eye(J.shape[0]), e), "multiply by Jᵀ"),
    ("check_manipulability", lambda J: np.linalg.cond(J), "condition number"),
    ("check_manipulability", lambda J: np.linalg.svd(J, compute_uv=False).sum(), "added the singular values"),
    ("check_manipulability", lambda J: 2 * S.manipulability(J) + 1, "expected sqrt(det(J Jᵀ))"),
    ("check_nullspace_step", lambda J, e, phi: np.linalg.pinv(J) @ e, "φ has no effect"),
    ("check_nullspace_step", lambda J, e, phi: J.T @ e, "J Δθ should equal e"),
    ("check_nullspace_step", _nullspace_half, "reaches the target but differs"),
    ("check_blend_weights", lambda n, a, b, r: 2 * S.blend_weights(n, a, b, r), "between 0"),
    ("check_blend_weights", lambda n, a, b, r: 0.5 * S.blend_weights(n, a, b, r), "must be 1 from"),
    ("check_blend_weights", _blend_wobble, "must rise"),
    ("check_blend_weights", _blend_linear, "not smooth"),
    ("check_reachable", lambda p, t, r: "yes", "return True or False"),
    ("check_reachable", lambda p, t, r: _dist(p, t) < r, "use ≤, not <"),
    ("check_reachable", lambda p, t, r: bool(np.sum((t - p) ** 2) <= r), "squared distance"),
    ("check_reachable", lambda p, t, r: bool(np.linalg.norm(t) <= r), "not from the origin"),
    ("check_reachable", lambda p, t, r: _dist(p, t) >= r, "wrong way round"),
    ("check_reachable", lambda p, t, r: abs(_dist(p, t) - 0.999 * r) > 1e-9 and _dist(p, t) <= r,
     "is reachable; yours says no"),
    ("check_reachable", lambda p, t, r: _dist(p, t) <= 1.02 * r, "is NOT reachable; yours says it is"),
    ("check_step_converges", lambda s: s < 2, "does not move towards the target"),
    ("check_step_converges", lambda s: 0.5 < s < 2, "it converges iff that is below 1"),
    ("check_success_rate", lambda e, t: "50 %", "return one number"),
    ("check_success_rate", _success_nan, "NaN error made your result NaN"),
    ("check_success_rate", lambda e, t: 100.0 * float(np.mean(e[np.isfinite(e)] < t)), "left the NaN"),
    ("check_success_rate", lambda e, t: 42.0, "the success rate is"),
    ("check_ranking", lambda rows: 5, "return a list of method names"),
    ("check_ranking", lambda rows: sorted(rows, key=lambda r: (-r[1], r[2])), "not the rows"),
    ("check_ranking", lambda rows: [m for m, _, _ in sorted(rows, key=lambda r: -r[1])], "ordered by time"),
    ("check_ranking", lambda rows: [r[0] for r in rows], "expected"),
    ("check_central_difference", _central_in_place, "changed q in place"),
    ("check_central_difference", lambda f, q, h: -S.central_difference(f, q, h), "sign is flipped"),
    ("check_central_difference", lambda f, q, h: S.central_difference(f, q, h) + 1, "the exact derivative"),
    ("check_update_degrees", lambda th, d: np.radians(th) + d, "must stay in degrees"),
    ("check_update_degrees", lambda th, d: np.degrees(d), "returned only the step"),
    ("check_update_degrees", lambda th, d: th - np.degrees(d), "expected theta_deg + degrees"),
]


@pytest.mark.parametrize("name, wrong, words", BRANCHES, ids=[f"{b[0]}-{b[2][:24]}" for b in BRANCHES])
def test_hint_branch(name, wrong, words):
    res = getattr(ex, name)(wrong, quiet=True)
    assert not res
    assert words in res.hint, res.hint


MODULES = ("damping", "whole_body", "interactive", "benchmark", "mistakes")


def _hint_sites():
    """``(file, line)`` of every ``raise Hint(...)`` in the checker modules of notebooks 6–10."""
    import ast
    import importlib

    sites = set()
    for mod in MODULES:
        path = importlib.import_module(f"ikteach.course.exercises.{mod}").__file__
        tree = ast.parse(open(path, encoding="utf-8").read())
        for node in ast.walk(tree):
            if (isinstance(node, ast.Raise) and isinstance(node.exc, ast.Call)
                    and getattr(node.exc.func, "id", "") == "Hint"):
                sites.add((path, node.exc.lineno))
    return sites


def test_every_hint_branch_is_reached():
    from ikteach.course.exercises import _check

    for name, right in [(c[0], c[1]) for c in CASES]:
        getattr(ex, name)(right, quiet=True)
        getattr(ex, name)(lambda *a: (_ for _ in ()).throw(NotImplementedError()), quiet=True)
    for c in CASES:
        for wrong, _ in c[2:]:
            getattr(ex, c[0])(wrong, quiet=True)
    for name, wrong, _ in BRANCHES:
        getattr(ex, name)(wrong, quiet=True)
    ex.check_dls(lambda J, e, lam: None, quiet=True)
    sites = _hint_sites()
    assert len(sites) >= 50
    missed = sorted(s for s in sites if s not in _check.RAISED)
    assert not missed, "hint branches no wrong answer reaches: " + ", ".join(
        f"{p.rsplit('/', 1)[-1]}:{n}" for p, n in missed)
