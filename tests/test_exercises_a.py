"""Exercise checkers of notebooks 1–5 and 11: the reference solution passes; every hint branch is
reached by a wrong answer that gets that hint.

``WRONG`` lists, per checker, wrong answers with a piece of the hint each must get. The test
``test_every_hint_branch_is_reached`` runs them all and compares the ``Hint(...)`` calls found in
the checker modules' source (``ast``) with the ones that ran (``_check.RAISED``); the tables of
recognised mistakes (``_axis_candidates``, ``_pinv_candidates``, ``_jacobian_candidates``) are
checked message by message.
"""

from __future__ import annotations

import ast
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from ikteach import Rx, Ry, Rz
from ikteach.course import exercises as X
from ikteach.course.exercises import _check
from ikteach.course.exercises import homework_jacobian as HJ
from ikteach.course.exercises import jacobian as JAC
from ikteach.course.exercises import solutions as S
from ikteach.course.exercises import solutions_homework as SH

MODULES = [Path(m.__file__) for m in (_check, JAC)] + [
    Path(_check.__file__).with_name(f"{n}.py") for n in ("fk", "pinv", "step")]


def _stub(*_: Any) -> Any:
    raise NotImplementedError


# -- notebook 3 helpers ------------------------------------------------------------------------------
def _planar_rows_swapped(t1, t2, l1, l2):
    return S.planar_jacobian(t1, t2, l1, l2)[::-1]


def _planar_x_row_flipped(t1, t2, l1, l2):
    return S.planar_jacobian(t1, t2, l1, l2) * np.array([[-1.0], [1.0]])


def _col(J, k, factor):
    J = J.copy()
    J[:, k] *= factor
    return J


E = np.eye(3)


def _axes(ax=None, ay=None):
    def fn(G, g, b, a):
        rx, ry, rz = S.euler_axes(G, g, b, a)
        return (rx if ax is None else ax(G, g, b, a), ry if ay is None else ay(G, g, b, a), rz)
    return fn


# -- notebook 4 helpers ------------------------------------------------------------------------------
def _svd_parts(J):
    return np.linalg.svd(J, full_matrices=False)


def _svd_bug(J, tol):  # V Σ⁺ U: the missing transpose
    U, s, Vt = _svd_parts(J)
    return Vt.T @ np.diag(np.where(s > tol, 1 / s, 0.0)) @ U


def _svd_no_tol(J, tol):
    U, s, Vt = _svd_parts(J)
    return Vt.T @ np.diag(1 / s) @ U.T


def _svd_sigma_squared(J, tol):
    U, s, Vt = _svd_parts(J)
    return Vt.T @ np.diag(np.where(s**2 > tol, 1 / s, 0.0)) @ U.T


def _svd_sigma(J, tol):
    U, s, Vt = _svd_parts(J)
    return Vt.T @ np.diag(s) @ U.T


def _svd_tol_sigma(J, tol):
    U, s, Vt = _svd_parts(J)
    return Vt.T @ np.diag(np.where(s > tol, s, 0.0)) @ U.T


def _svd_full(J, tol):  # full_matrices=True: Vt is n × n, the product fails
    U, s, Vt = np.linalg.svd(J)
    return Vt.T @ np.diag(np.where(s > tol, 1 / s, 0.0)) @ U.T


def _raises_runtime(*_):
    raise RuntimeError("boom")


def _normal_exactly_singular(J):
    A = J.T @ J
    A[0, :] = 0.0
    A[:, 0] = 0.0
    return np.linalg.inv(A) @ J.T


def _right_plus_nullspace(J):
    Jp = J.T @ np.linalg.inv(J @ J.T)
    N = np.eye(J.shape[1]) - Jp @ J
    return Jp + N @ np.ones((J.shape[1], J.shape[0]))


# -- notebook 11 helpers -----------------------------------------------------------------------------
def _raise_linalg(J, tol):
    raise np.linalg.LinAlgError("Singular matrix")


def _pinv_rotated(J, tol):
    return SH.pinv_tol(J, tol) @ Rz(0.3)


def _loop_x_minus_t(sk, th0, t, ch, jac, pinv, step, tol, mi):
    return SH.ik_loop(sk, th0, t, ch, jac, pinv, -step, tol, min(mi, 5))


def _loop_never_updates(sk, th0, t, ch, jac, pinv, step, tol, mi):
    theta, errors = SH.ik_loop(sk, th0, t, ch, jac, pinv, step, tol, 0)
    return theta, [errors[0]] * (mi + 1)


def _loop_full_steps(sk, th0, t, ch, jac, pinv, step, tol, mi):
    return SH.ik_loop(sk, th0, t, ch, jac, pinv, 1.0, tol, mi)


def _loop_one_more_update(sk, th0, t, ch, jac, pinv, step, tol, mi):
    return SH.ik_loop(sk, th0, t, ch, jac, pinv, step, tol, mi + 1)


def _loop_past_tol(sk, th0, t, ch, jac, pinv, step, tol, mi):
    theta, errors = SH.ik_loop(sk, th0, t, ch, jac, pinv, step, tol, mi)
    if errors[-1] < tol:  # one update too many after converging
        _, more = SH.ik_loop(sk, theta, t, ch, jac, pinv, step, 0.0, 1)
        errors = np.append(errors, more[-1])
    return theta, errors


def _loop_wrong_step(sk, th0, t, ch, jac, pinv, step, tol, mi):
    return SH.ik_loop(sk, th0, t, ch, jac, pinv, 0.9 * step, tol, mi)


def _loop_mutates(sk, th0, t, ch, jac, pinv, step, tol, mi):
    th0[ch.dof] += 0.0 * th0[ch.dof] + 1e-3
    return SH.ik_loop(sk, th0, t, ch, jac, pinv, step, tol, mi)


def _loop_returns_start(sk, th0, t, ch, jac, pinv, step, tol, mi):
    _, errors = SH.ik_loop(sk, th0, t, ch, jac, pinv, step, tol, mi)
    return np.array(th0, float), errors


def _jac_three_per_bone(sk, theta, chain):
    return np.zeros((3, 3 * len(chain.bones)))


def R_COLUMNS(sk, th, ch):  # the report's axes: columns of R = W_p C M
    return HJ.wrong_jacobian(sk, th, ch, "R")


def W_COLUMNS(sk, th, ch):
    return HJ.wrong_jacobian(sk, th, ch, "W")


def BONE_LEVER(sk, th, ch):
    return HJ.wrong_jacobian(sk, th, ch, lever_to="bone")


Wrong = list[tuple[Callable[..., Any], str]]
WRONG: dict[str, tuple[Callable[..., Any], Callable[..., Any], Wrong]] = {
    "error_vector": (X.check_error_vector, S.error_vector, [
        (lambda x, t: x - t, "sign is flipped"),
        (lambda x, t: np.linalg.norm(t - x), "single number"),
        (lambda x, t: (t - x) / np.linalg.norm(t - x), "normalised"),
        (lambda x, t: t - 2 * x, "expected t − x"),
        (lambda x, t: None, "returned None"),
        (lambda x, t: ["e", "x", "y"], "not numbers"),
        (lambda x, t: np.zeros(4), "expected (3,)"),
        (lambda x, t: np.full(3, np.nan), "NaN or inf"),
        (lambda x, t: 1 / 0, "raised ZeroDivisionError"),
    ]),
    "local_rotation": (X.check_local_rotation, S.local_rotation, [
        (lambda a, b, c: Rx(a) @ Ry(b) @ Rz(c), "file order Rx·Ry·Rz"),
        (lambda a, b, c: (Rz(c) @ Ry(b) @ Rx(a)).T, "inverse (transpose)"),
        (lambda a, b, c: Rz(np.radians(c)) @ Ry(np.radians(b)) @ Rx(np.radians(a)), "already radians"),
        (lambda a, b, c: Rz(np.degrees(c)) @ Ry(np.degrees(b)) @ Rx(np.degrees(a)), "as degrees"),
        (lambda a, b, c: Rz(c) * Ry(b) * Rx(a), "not a rotation"),
        (lambda a, b, c: Rz(c) @ Ry(b) @ Rx(-a), "differs from Rz·Ry·Rx"),
    ]),
    "world_rotation": (X.check_world_rotation, S.world_rotation, [
        (lambda Wp, C, M: Wp @ C @ M, "forgot C⁻¹"),
        (lambda Wp, C, M: Wp @ C.T @ M @ C, "swapped"),
        (lambda Wp, C, M: C @ M @ C.T @ Wp, "wrong side"),
        (lambda Wp, C, M: Wp @ M, "left out the axis rotation C"),
        (lambda Wp, C, M: Wp @ C @ M.T @ C.T, "differs from W_p·C·M·C⁻¹"),
    ]),
    "planar_jacobian": (X.check_planar_jacobian, S.planar_jacobian, [
        (lambda t1, t2, l1, l2: S.planar_jacobian(t1, t2, l1, l2).T, "rows and columns are swapped"),
        (lambda t1, t2, l1, l2: -S.planar_jacobian(t1, t2, l1, l2), "every sign is flipped"),
        (lambda t1, t2, l1, l2: np.column_stack([S.planar_jacobian(t1, t2, l1, l2)[:, 0],
                                                 [-l2 * np.sin(t2), l2 * np.cos(t2)]]), "column 2 uses θ2 alone"),
        (lambda t1, t2, l1, l2: _col(S.planar_jacobian(t1, t2, l1, l2), 1, 2.0), "column 1 is right"),
        (lambda t1, t2, l1, l2: np.column_stack([[-l1 * np.sin(t1), l1 * np.cos(t1)],
                                                 S.planar_jacobian(t1, t2, l1, l2)[:, 1]]),
         "column 1 forgets the second link"),
        (lambda t1, t2, l1, l2: _col(S.planar_jacobian(t1, t2, l1, l2), 0, 2.0), "column 2 is right"),
        (lambda t1, t2, l1, l2: S.planar_jacobian(np.radians(t1), np.radians(t2), l1, l2), "np.radians"),
        (_planar_x_row_flipped, "some signs are not"),
        (_planar_rows_swapped, "the rows are swapped"),
        (lambda t1, t2, l1, l2: S.planar_jacobian(t1, t2, l1, l2) + 1, "of the 4 entries are wrong"),
    ]),
    "euler_axes": (X.check_euler_axes, S.euler_axes, [
        (lambda G, g, b, a: tuple((G @ Rz(g) @ Ry(b) @ Rx(a))[:, k] for k in range(3)),
         "is column 2 of the rotation matrix R = G·M"),
        (lambda G, g, b, a: (G[:, 0], G[:, 1], G[:, 2]), "your a_x is G·e_x"),
        (lambda G, g, b, a: tuple(-v for v in S.euler_axes(G, g, b, a)), "points the wrong way"),
        (lambda G, g, b, a: 5.0, "return three vectors (a_x, a_y, a_z), e.g. as a tuple"),
        (lambda G, g, b, a: S.euler_axes(G, g, b, a)[:2], "got 2 items"),
        (_axes(ay=lambda G, g, b, a: G @ Rz(g).T @ E[1]), "Rz(γ)ᵀ (the inverse)"),
        (_axes(ay=lambda G, g, b, a: G @ Rz(a) @ E[1]), "you turned e_y by α"),
        (_axes(ay=lambda G, g, b, a: G @ Rz(np.degrees(g)) @ E[1]), "in radians"),
        (_axes(ax=lambda G, g, b, a: G @ Ry(b) @ Rz(g) @ E[0]), "wrong order"),
        (_axes(ax=lambda G, g, b, a: G @ Rz(g) @ E[0]), "you left out Ry(β)"),
        (_axes(ax=lambda G, g, b, a: G @ Ry(b) @ E[0]), "you left out Rz(γ)"),
        (_axes(ax=lambda G, g, b, a: G @ Rz(np.degrees(g)) @ Ry(np.degrees(b)) @ E[0]), "in radians"),
        (_axes(ax=lambda G, g, b, a: G @ Rx(0.3) @ Rz(g) @ E[0]), "° away from the axis"),
    ]),
    "jacobian_column": (X.check_jacobian_column, S.jacobian_column, [
        (lambda a, p, e: np.cross(e - p, a), "sign is flipped"),
        (lambda a, p, e: np.cross(a, e), "lever arm must start at the pivot"),
        (lambda a, p, e: a * np.dot(a, e - p), "projection onto the axis"),
        (lambda a, p, e: 2 * np.cross(a, e - p), "expected a × (e − p)"),
    ]),
    "pinv": (X.check_pinv, S.pinv_svd, [
        (_svd_bug, "you forgot the transpose: V Σ⁺ U"),
        (lambda J, tol: np.linalg.pinv(J, rcond=tol), "your cut-off is relative"),
        (_svd_no_tol, "set 1/σ to 0 for σ ≤ tol"),
        (_svd_sigma_squared, "mistake 12"),
        (lambda J, tol: J.T @ np.linalg.inv(J @ J.T), "mistake 11"),
        (_svd_sigma, "Σ⁺ holds 1/σ_i, not σ_i"),
        (_svd_tol_sigma, "Σ⁺ holds 1/σ_i, not σ_i"),
        (lambda J, tol: 2 * S.pinv_svd(J, tol), "your J⁺ differs from V Σ⁺ Uᵀ"),
        (_svd_full, "Vt is Vᵀ, so V = Vt.T"),
        (lambda J, tol: J, "transpose of the expected"),
        (_raises_runtime, "raised RuntimeError"),
    ]),
    "right_pinv": (X.check_right_pinv, S.right_pinv, [
        (lambda J: np.linalg.inv(J.T @ J) @ J.T, "mistake 5"),  # refused, NaN or off: LAPACK decides
        (lambda J: J.T @ J, "n × n matrix"),
        (lambda J: J.T / np.linalg.norm(J) ** 2, "should be the"),
        (_normal_exactly_singular, "J Jᵀ"),
        (lambda J: np.full((J.shape[1], J.shape[0]), np.nan), "your result has NaN or inf: (JᵀJ)⁻¹Jᵀ"),
        (_right_plus_nullspace, "your matrix differs from Jᵀ (J Jᵀ)⁻¹"),
        (lambda J: J, "transpose of the expected"),
    ]),
    "clamp_error": (X.check_clamp_error, S.clamp_error, [
        (lambda e, d: np.clip(e, -d, d), "np.clip clamps each component"),
        (lambda e, d: e * d / np.linalg.norm(e), "leave short errors unchanged"),
        (lambda e, d: e, "must be shortened"),
        (lambda e, d: 0.5 * e, "expected e · min(1, d_max/|e|)"),
    ]),
    "backtracking": (X.check_backtracking, S.backtracking_step, [
        (lambda f, s0: s0, "without testing it"),
        (lambda f, s0: s0 / 2, "does not decrease the error"),
        (lambda f, s0: [s0], "return the step s"),
        (lambda f, s0: f(S.backtracking_step(f, s0)), "you returned f(s)"),
        (lambda f, s0: S.backtracking_step(f, s0) / 2, "you halved too often"),
        (lambda f, s0: 0.6 * s0, "expected s ="),
    ]),
    "chain_jacobian": (X.check_chain_jacobian, SH.chain_jacobian, [
        (R_COLUMNS, "the symptom of taking the columns of the bone's rotation matrix"),
        (W_COLUMNS, "columns of the bone's world rotation W_i"),
        (lambda sk, th, ch: -SH.chain_jacobian(sk, th, ch), "wrong sign"),
        (lambda sk, th, ch: np.radians(SH.chain_jacobian(sk, th, ch)), "per radian, not per degree"),
        (BONE_LEVER, "the lever arm must run from the bone's pivot"),
        (lambda sk, th, ch: 1.1 * SH.chain_jacobian(sk, th, ch), "columns differ from the library's"),
        (_jac_three_per_bone, "3 columns per bone"),
        (lambda sk, th, ch: None, "returned None"),
    ]),
    "homework_pinv": (X.check_homework_pinv, SH.pinv_tol, [
        (_svd_bug, "V Σ⁺ U without the transpose"),
        (lambda J, tol: _svd_bug(J.T @ J, tol) @ J.T, "two mistakes together"),
        (lambda J, tol: SH.pinv_tol(J.T @ J, tol) @ J.T, "mistake 12"),
        (lambda J, tol: np.linalg.pinv(J, rcond=tol), "your cut-off is relative"),
        (lambda J, tol: SH.pinv_tol(J, 0.0), "mistake 18"),
        (lambda J, tol: np.linalg.inv(J.T @ J) @ J.T, "you inverted a singular matrix"),
        (_raise_linalg, "numpy refused to invert"),
        (lambda J, tol: J.T @ np.linalg.inv(J @ J.T), "mistake 11"),
        (lambda J, tol: np.full((J.shape[1], 3), np.nan), "your J⁺ has NaN or inf"),
        (_pinv_rotated, "J·J⁺ is a rotation but not the identity"),
        (lambda J, tol: 2 * SH.pinv_tol(J, tol), "J·J⁺ should be the"),
        (_raises_runtime, "raised RuntimeError"),
    ]),
    "ik_loop": (X.check_ik_loop, SH.ik_loop, [
        (_loop_x_minus_t, "your error grows"),
        (_loop_never_updates, "your error never changes"),
        (_loop_full_steps, "your loop takes full steps"),
        (_loop_one_more_update, "stop after max_iter = 12"),
        (_loop_past_tol, "your errors are right but you made"),
        (_loop_wrong_step, "first differ from the library's at iteration 1"),
        (_loop_mutates, "changed the theta0"),
        (_loop_returns_start, "not the pose after the last update"),
        (lambda *a: SH.ik_loop(*a)[0], "return a pair (theta, errors)"),
    ]),
}

IDS = list(WRONG)
FLAT = [(name, i) for name, (_, _, wrong) in WRONG.items() for i in range(len(wrong))]


@pytest.mark.parametrize("name", IDS)
def test_right_answer_passes(name, capsys) -> None:
    check, right, _ = WRONG[name]
    res = check(right)
    assert res and res.passed
    assert "✔ passed" in capsys.readouterr().out


@pytest.mark.parametrize(("name", "which"), FLAT, ids=[f"{n}-{i}" for n, i in FLAT])
def test_wrong_answer_fails_with_hint(name, which, capsys) -> None:
    check, _, wrong = WRONG[name]
    fn, hint = wrong[which]
    res = check(fn)
    assert not res
    assert hint in res.hint, res.hint
    assert "✘ not yet" in capsys.readouterr().out


@pytest.mark.parametrize("name", IDS)
def test_unfinished_stub_gets_a_hint_not_an_exception(name) -> None:
    check, _, _ = WRONG[name]
    res = check(_stub, quiet=True)
    assert not res and "NotImplementedError" in res.hint


def _hint_sites(path: Path) -> set[tuple[str, int]]:
    """Every ``Hint(...)`` call in a module's source: ``(file, line)``."""
    tree = ast.parse(path.read_text())
    return {(str(path), n.lineno) for n in ast.walk(tree)
            if isinstance(n, ast.Call) and isinstance(n.func, ast.Name) and n.func.id == "Hint"}


def _candidate_messages() -> list[str]:
    """The messages of the tables of recognised mistakes (each must be produced by a wrong answer)."""
    G, gba = Rz(0.2), (0.3, 0.4, 0.5)
    msgs = [w for ws in JAC._axis_candidates(G, gba).values() for _, w in ws]
    return msgs


def test_every_hint_branch_is_reached() -> None:
    _check.RAISED.clear()
    hints = []
    for check, _, wrong in WRONG.values():
        hints += [check(fn, quiet=True).hint for fn, _ in wrong]
        hints.append(check(_stub, quiet=True).hint)
    sites = set().union(*(_hint_sites(p) for p in MODULES))
    missed = sorted(sites - _check.RAISED)
    lines = [f"{Path(f).name}:{n}: {Path(f).read_text().splitlines()[n - 1].strip()}" for f, n in missed]
    assert not missed, "hint branches no wrong answer reaches:\n" + "\n".join(lines)
    unmatched = [m for m in _candidate_messages() if not any(m[:25] in h for h in hints)]
    assert not unmatched, f"recognised mistakes no wrong answer produces: {unmatched}"


def test_the_instrument_sees_a_branch_that_is_not_reached() -> None:
    """The coverage test can fail: a checker run on right answers only leaves its hint sites unreached."""
    _check.RAISED.clear()
    X.check_jacobian_column(S.jacobian_column, quiet=True)
    assert not (_hint_sites(Path(JAC.__file__)) & _check.RAISED)
