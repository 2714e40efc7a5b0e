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
