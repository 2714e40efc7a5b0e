"""Exercise checkers of notebooks 1–5: the reference solution passes; two typical mistakes each
fail with a hint that names the mistake."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pytest

from ikteach import Rx, Ry, Rz
from ikteach.course import exercises as X
from ikteach.course.exercises import solutions as S


def _stub(*_: Any) -> Any:
    raise NotImplementedError


def _svd_bug(J, tol):  # V Σ⁺ U: the missing transpose
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    return Vt.T @ np.diag(np.where(s > tol, 1 / s, 0.0)) @ U


def _svd_no_tol(J, tol):
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    return Vt.T @ np.diag(1 / s) @ U.T


def _first_halving_only(f, s0):
    return s0 / 2


CASES: list[tuple[Callable[..., Any], Callable[..., Any], list[tuple[Callable[..., Any], str]]]] = [
    (X.check_error_vector, S.error_vector, [
        (lambda x, t: x - t, "sign is flipped"),
        (lambda x, t: np.linalg.norm(t - x), "single number"),
    ]),
    (X.check_local_rotation, S.local_rotation, [
        (lambda a, b, c: Rx(a) @ Ry(b) @ Rz(c), "file order Rx·Ry·Rz"),
        (lambda a, b, c: Rz(np.radians(c)) @ Ry(np.radians(b)) @ Rx(np.radians(a)), "already radians"),
    ]),
    (X.check_world_rotation, S.world_rotation, [
        (lambda Wp, C, M: Wp @ C @ M, "forgot C⁻¹"),
        (lambda Wp, C, M: C @ M @ C.T @ Wp, "wrong side"),
    ]),
    (X.check_planar_jacobian, S.planar_jacobian, [
        (lambda t1, t2, l1, l2: S.planar_jacobian(t1, t2, l1, l2).T, "rows and columns are swapped"),
        (lambda t1, t2, l1, l2: np.array([[-l1 * np.sin(t1) - l2 * np.sin(t1 + t2), -l2 * np.sin(t2)],
                                          [l1 * np.cos(t1) + l2 * np.cos(t1 + t2), l2 * np.cos(t2)]]),
         "column 2 uses θ2 alone"),
    ]),
    (X.check_euler_axes, S.euler_axes, [
        (lambda G, g, b, a: tuple((G @ Rz(g) @ Ry(b) @ Rx(a))[:, k] for k in range(3)),
         "is column 2 of the rotation matrix R = G·M, not the Euler axis"),
        (lambda G, g, b, a: (G[:, 0], G[:, 1], G[:, 2]), "your a_x is G·e_x"),
    ]),
    (X.check_jacobian_column, S.jacobian_column, [
        (lambda a, p, e: np.cross(e - p, a), "sign is flipped"),
        (lambda a, p, e: np.cross(a, e), "lever arm must start at the pivot"),
    ]),
    (X.check_pinv, S.pinv_svd, [
        (_svd_bug, "you forgot the transpose: V Σ⁺ U"),
        (_svd_no_tol, "set 1/σ to 0 for σ ≤ tol"),
    ]),
    (X.check_right_pinv, S.right_pinv, [
        (lambda J: np.linalg.inv(J.T @ J) @ J.T, "(JᵀJ)⁻¹Jᵀ is for tall J"),
        (lambda J: J.T @ J, "n × n matrix"),
    ]),
    (X.check_clamp_error, S.clamp_error, [
        (lambda e, d: np.clip(e, -d, d), "np.clip clamps each component"),
        (lambda e, d: e * d / np.linalg.norm(e), "leave short errors unchanged"),
    ]),
    (X.check_backtracking, S.backtracking_step, [
        (lambda f, s0: s0, "without testing it"),
        (_first_halving_only, "does not decrease the error"),
    ]),
]

IDS = [c[0].__name__ for c in CASES]


@pytest.mark.parametrize(("check", "right", "wrong"), CASES, ids=IDS)
def test_right_answer_passes(check, right, wrong, capsys) -> None:
    res = check(right)
    assert res and res.passed
    assert "✔ passed" in capsys.readouterr().out


@pytest.mark.parametrize(("check", "right", "wrong"), CASES, ids=IDS)
@pytest.mark.parametrize("which", [0, 1])
def test_wrong_answer_fails_with_hint(check, right, wrong, which, capsys) -> None:
    fn, hint = wrong[which]
    res = check(fn)
    assert not res
    assert hint in res.hint, res.hint
    assert "✘ not yet" in capsys.readouterr().out


@pytest.mark.parametrize(("check", "right", "wrong"), CASES, ids=IDS)
def test_unfinished_stub_gets_a_hint_not_an_exception(check, right, wrong) -> None:
    res = check(_stub, quiet=True)
    assert not res and "NotImplementedError" in res.hint


def test_the_linear_algebra_error_of_a_wide_normal_matrix_is_explained() -> None:
    def normal_wrong(J):
        A = J.T @ J
        A[0, 0] = 0.0
        A[:, 0] = 0.0
        A[0, :] = 0.0  # exactly singular: numpy raises
        return np.linalg.inv(A) @ J.T

    res = X.check_right_pinv(normal_wrong, quiet=True)
    assert not res and "J Jᵀ" in res.hint
