"""The checkers name the course's numbered mistakes and never contradict themselves.

``MISTAKES`` is a table of plausible student code, one wrong function per row, written as a student
would write it (not built from the checkers' own candidates): the checker must reject it with a
message that starts with the mistake's number (``mistake N (title)``, from
:mod:`ikteach.course.exercises.catalogue`) and contains the words given. Every mistake of the
catalogue has at least one row. ``ALTERNATIVES`` are correct answers written differently (lstsq,
full SVD, scipy, finite differences, a for loop, ``≤`` in the stop test): each must pass.
A rejected Jacobian's message always counts at least one failing column (one test decides and
explains), and a finite-difference Jacobian within its own error passes and says so.
"""

from __future__ import annotations

import ast
import re
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import scipy.linalg

import ikteach
from ikteach.course import exercises as X
from ikteach.course.exercises import _check, homework, homework_jacobian, homework_loop, homework_pinv
from ikteach.course.exercises import catalogue as CAT
from ikteach.course.exercises import solutions_homework as SH
from ikteach.course.exercises.homework import problem


# -- a student's Jacobians ---------------------------------------------------------------------------
def _euler_axes(sk, theta, chain):
    return ikteach.dof_axes(sk, theta, chain)[0]


def jac_bone_lever(sk, theta, chain):  # 2: the bone's own vector
    fk = ikteach.forward_kinematics(sk, theta)
    J = np.zeros((3, chain.n_dof))
    for k, (name, _) in enumerate(chain.dof_names):
        J[:, k] = np.cross(_euler_axes(sk, theta, chain)[k], fk.end_of(name) - fk.start_of(name))
    return J


def jac_matrix_columns(sk, theta, chain):  # 3: the report's axes, column x/y/z of R = W_p C M
    fk = ikteach.forward_kinematics(sk, theta)
    e = fk.end_of(chain.end)
    J = np.zeros((3, chain.n_dof))
    for k, (name, dof) in enumerate(chain.dof_names):
        R = fk.rotation_of(name) @ sk.bone(name).C
        J[:, k] = np.cross(R[:, "xyz".index(dof[1])], e - fk.start_of(name))
    return J


def jac_report(sk, theta, chain):  # 2 and 3 together: the report's code
    fk = ikteach.forward_kinematics(sk, theta)
    J = np.zeros((3, chain.n_dof))
    for k, (name, dof) in enumerate(chain.dof_names):
        R = fk.rotation_of(name) @ sk.bone(name).C
        J[:, k] = np.cross(R[:, "xyz".index(dof[1])], fk.end_of(name) - fk.start_of(name))
    return J


def jac_local_axes(sk, theta, chain):  # 3: the report's listing, columns of the bone's own M
    fk = ikteach.forward_kinematics(sk, theta)
    e = fk.end_of(chain.end)
    pose = ikteach.Pose(sk, theta)
    J = np.zeros((3, chain.n_dof))
    for k, (name, dof) in enumerate(chain.dof_names):
        g, b, a = (pose[name, d] if d in sk.bone(name).dof else 0.0 for d in ("rz", "ry", "rx"))
        M = ikteach.Rz(g) @ ikteach.Ry(b) @ ikteach.Rx(a)
        J[:, k] = np.cross(M[:, "xyz".index(dof[1])], e - fk.start_of(name))
    return J


def jac_float32(sk, theta, chain):  # 21
    return SH.chain_jacobian(sk, theta, chain).astype(np.float32)


def pinv_float32(J, tol):  # 21: the report's MatrixXf
    U, s, Vt = np.linalg.svd(J.astype(np.float32), full_matrices=False)
    return Vt.T @ np.diag([1 / x if x > tol else 0 for x in s]) @ U.T


def pinv_float32_back(J, tol):  # 21, cast back to float64
    return pinv_float32(J, tol).astype(np.float64)


def jac_per_degree(sk, theta, chain):  # 4
    return SH.chain_jacobian(sk, theta, chain) * np.pi / 180


def jac_three_per_bone(sk, theta, chain):  # 7
    fk = ikteach.forward_kinematics(sk, theta)
    e = fk.end_of(chain.end)
    cols = []
    for name in dict.fromkeys(n for n, _ in chain.dof_names):
        G = fk.rotation_of(name)
        cols += [np.cross(G[:, k], e - fk.start_of(name)) for k in range(3)]
    return np.array(cols).T


def jac_reversed_cross(sk, theta, chain):  # 14
    fk = ikteach.forward_kinematics(sk, theta)
    e = fk.end_of(chain.end)
    a = _euler_axes(sk, theta, chain)
    return np.array([np.cross(e - fk.start_of(n), a[k]) for k, (n, _) in enumerate(chain.dof_names)]).T


def jac_pivot_next(sk, theta, chain):  # 15: the pivot one bone down
    fk = ikteach.forward_kinematics(sk, theta)
    e = fk.end_of(chain.end)
    a = _euler_axes(sk, theta, chain)
    return np.array([np.cross(a[k], e - fk.end_of(n)) for k, (n, _) in enumerate(chain.dof_names)]).T


def jac_pivot_parent(sk, theta, chain):  # 15: the pivot one bone up
    fk = ikteach.forward_kinematics(sk, theta)
    e = fk.end_of(chain.end)
    a = _euler_axes(sk, theta, chain)
    cols = []
    for k, (n, _) in enumerate(chain.dof_names):
        parent = sk.bone(n).parent
        cols.append(np.cross(a[k], e - fk.start_of(parent if parent else n)))
    return np.array(cols).T


def jac_lever_to_target(sk, theta, chain):  # 8: the target instead of the end point
    fk = ikteach.forward_kinematics(sk, theta)
    a = _euler_axes(sk, theta, chain)
    t = problem()[3]
    return np.array([np.cross(a[k], t - fk.start_of(n)) for k, (n, _) in enumerate(chain.dof_names)]).T


def jac_one_pivot(sk, theta, chain):  # 15: the chain's first bone as every pivot
    fk = ikteach.forward_kinematics(sk, theta)
    r = fk.end_of(chain.end) - fk.start_of(chain.start)
    return np.cross(_euler_axes(sk, theta, chain), r).T


def jac_frame_columns(sk, theta, chain):  # 3: the columns of G = W_p C
    fk = ikteach.forward_kinematics(sk, theta)
    e = fk.end_of(chain.end)
    J = np.zeros((3, chain.n_dof))
    for k, (name, dof) in enumerate(chain.dof_names):
        b = sk.bone(name)
        G = (fk.rotation_of(b.parent) if b.parent else np.eye(3)) @ b.C
        J[:, k] = np.cross(G[:, "xyz".index(dof[1])], e - fk.start_of(name))
    return J


def jac_matrix_order(sk, theta, chain):  # 16: each bone's columns in matrix order rz, ry, rx
    J = SH.chain_jacobian(sk, theta, chain)
    order: list[int] = []
    for name in dict.fromkeys(n for n, _ in chain.dof_names):
        order += [k for k, (n, _) in enumerate(chain.dof_names) if n == name][::-1]
    return J[:, order]


def _difference(kind: str, h: float) -> Callable[..., Any]:
    def jac(sk, theta, chain):
        def x(q):
            return ikteach.forward_kinematics(sk, q).end_of(chain.end)
        cols = []
        for k in chain.dof:
            u = np.zeros_like(theta)
            u[k] = h
            if kind == "forward":
                cols.append((x(theta + u) - x(theta)) / h)
            elif kind == "backward":
                cols.append((x(theta) - x(theta - u)) / h)
            else:
                cols.append((x(theta + u) - x(theta - u)) / (2 * h))
        return np.array(cols).T
    jac.__name__ = f"{kind}_h{h:g}"
    return jac


# -- a student's pseudoinverses ----------------------------------------------------------------------
def pinv_no_transpose(J, tol):  # 1
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    return Vt.T @ np.diag([1 / x if x > tol else 0 for x in s]) @ U


def pinv_normal(J, tol):  # 5
    return np.linalg.inv(J.T @ J) @ J.T


def pinv_report(J, tol):  # 5 and 1: (JᵀJ)⁻¹ by an SVD without the transpose
    return pinv_no_transpose(J.T @ J, tol) @ J.T


def pinv_right_no_tol(J, tol):  # 11
    return J.T @ np.linalg.inv(J @ J.T)


def pinv_right_solve(J, tol):  # 11, written with solve
    return np.linalg.solve(J @ J.T, J).T


def pinv_sigma_squared(J, tol):  # 12
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    return Vt.T @ np.diag([1 / x if x**2 > tol else 0 for x in s]) @ U.T


def pinv_of_normal(J, tol):  # 12 (the cut on the singular values of JᵀJ)
    U, s, Vt = np.linalg.svd(J.T @ J)
    return Vt.T @ np.diag([1 / x if x > tol else 0 for x in s]) @ U.T @ J.T


def pinv_rcond(J, tol):  # 13
    return np.linalg.pinv(J, rcond=tol)


def pinv_every_sigma(J, tol):  # 18
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    return Vt.T @ np.diag(1 / s) @ U.T


# -- a student's loops -------------------------------------------------------------------------------
def _loop(mistake: str = "") -> Callable[..., Any]:
    """The homework loop with one mistake written into it, as a student would."""

    def ik_loop(sk, theta0, target, chain, jacobian, pinv, step, tol, max_iter):
        theta = np.array(theta0, dtype=float)
        x = ikteach.forward_kinematics(sk, theta).end_of(chain.end)
        e = target - x
        errors = [float(np.linalg.norm(e))]
        J = jacobian(sk, theta, chain)
        while errors[-1] >= tol and len(errors) <= max_iter:
            if mistake != "stale":
                J = jacobian(sk, theta, chain)
            used = {"target": target, "sign": x - target}.get(mistake, e)
            s = 1.0 if mistake == "full" else step
            dtheta = s * (pinv(J) @ used)
            if mistake == "radians":
                dtheta = np.radians(dtheta)  # "theta_deg += dtheta"
            if mistake == "degrees":
                dtheta = np.degrees(dtheta)
            if mistake == "first":
                theta[chain.dof[0]] += dtheta[0]
            elif mistake == "entries":
                theta[: chain.n_dof] += dtheta
            else:
                theta[chain.dof] += dtheta
            if mistake == "linear":
                e = e - J @ dtheta
            elif mistake != "no_fk":
                x = ikteach.forward_kinematics(sk, theta).end_of(chain.end)
                e = target - x
            errors.append(float(np.linalg.norm(e if mistake != "sign" else target - x)))
        return theta, errors

    ik_loop.__name__ = f"loop_{mistake or 'right'}"
    return ik_loop


def loop_one_joint_last(sk, theta0, target, chain, jacobian, pinv, step, tol, max_iter):  # 10
    theta = np.array(theta0, dtype=float)
    e = target - ikteach.forward_kinematics(sk, theta).end_of(chain.end)
    errors = [float(np.linalg.norm(e))]
    for _ in range(max_iter):
        if errors[-1] < tol:
            break
        dtheta = step * pinv(jacobian(sk, theta, chain)) @ e
        for k in range(chain.n_dof):  # noqa: B007 - the mistake: the update is outside the loop
            pass
        theta[chain.dof[k]] += dtheta[k]
        e = target - ikteach.forward_kinematics(sk, theta).end_of(chain.end)
        errors.append(float(np.linalg.norm(e)))
    return theta, errors


def loop_one_joint_middle(sk, theta0, target, chain, jacobian, pinv, step, tol, max_iter):  # 10
    theta = np.array(theta0, dtype=float)
    e = target - ikteach.forward_kinematics(sk, theta).end_of(chain.end)
    errors = [float(np.linalg.norm(e))]
    while errors[-1] >= tol and len(errors) <= max_iter:
        J = jacobian(sk, theta, chain)[:, [3]]  # one angle alone
        theta[chain.dof[3]] += step * (np.linalg.pinv(J) @ e)[0]
        e = target - ikteach.forward_kinematics(sk, theta).end_of(chain.end)
        errors.append(float(np.linalg.norm(e)))
    return theta, errors


def loop_for_break(sk, theta0, target, chain, jacobian, pinv, step, tol, max_iter):  # right: a for loop
    theta = np.array(theta0, dtype=float)
    errors = []
    for _ in range(max_iter + 1):
        e = target - ikteach.forward_kinematics(sk, theta).end_of(chain.end)
        errors.append(float(np.linalg.norm(e)))
        if errors[-1] < tol or len(errors) > max_iter:
            break
        theta[chain.dof] = theta[chain.dof] + step * (pinv(jacobian(sk, theta, chain)) @ e)
    return theta, errors


def loop_le_stop(sk, theta0, target, chain, jacobian, pinv, step, tol, max_iter):  # right: ≤ in the test
    theta = np.array(theta0, dtype=float)
    e = target - ikteach.forward_kinematics(sk, theta).end_of(chain.end)
    errors = [float(np.linalg.norm(e))]
    k = 0
    while True:
        if errors[-1] <= tol or k >= max_iter:
            break
        theta[chain.dof] += step * pinv(jacobian(sk, theta, chain)) @ e
        e = target - ikteach.forward_kinematics(sk, theta).end_of(chain.end)
        errors.append(float(np.linalg.norm(e)))
        k += 1
    return theta, errors


# -- the table ---------------------------------------------------------------------------------------
JAC, PINV, PINV4, LOOP = X.check_chain_jacobian, X.check_homework_pinv, X.check_pinv, X.check_ik_loop
Row = tuple[Callable[..., Any], Callable[..., Any], tuple[int, ...], str]
MISTAKES: list[Row] = [
    (PINV, pinv_no_transpose, (1,), "J·J⁺ should be the identity"),
    (PINV4, pinv_no_transpose, (1,), "V Σ⁺ Uᵀ (U.T)"),
    (JAC, jac_bone_lever, (2,), "a × (e − p_i)"),
    (JAC, jac_matrix_columns, (3,), "first-applied angle"),
    (JAC, jac_report, (3, 2), "two mistakes together"),
    (JAC, jac_per_degree, (4,), "per radian, not per degree"),
    (X.check_update_degrees, lambda th, d: th + d, (4,), "np.degrees(dtheta_rad)"),
    (LOOP, _loop("radians"), (4,), "np.radians"),
    (LOOP, _loop("degrees"), (4,), "57 times too long"),
    (PINV, pinv_normal, (5,), "19 × 19 of rank 3"),
    (PINV, pinv_report, (5, 1), "V Σ⁺ U"),
    (X.check_right_pinv, lambda J: np.linalg.inv(J.T @ J) @ J.T, (5,), "JᵀJ"),
    (LOOP, _loop("stale"), (6,), "compute J(θ) again"),
    (JAC, jac_three_per_bone, (7,), "one column per DOF"),
    (LOOP, _loop("target"), (8,), "e = t − x(θ)"),
    (LOOP, _loop("sign"), (9,), "e = t − x"),
    (X.check_error_vector, lambda x, t: x - t, (9,), "e = t − x"),
    (LOOP, _loop("first"), (10,), "first angle moves"),
    (LOOP, loop_one_joint_last, (10,), "last angle moves"),
    (LOOP, loop_one_joint_middle, (10,), "one angle"),
    (PINV, pinv_right_no_tol, (11, 18), "right for the three full-rank Jacobians"),
    (PINV, pinv_right_solve, (11,), "σ = 1e-08 ≤ tol"),
    (PINV4, pinv_right_no_tol, (11,), "full-rank J"),
    (PINV, pinv_sigma_squared, (12,), "σ > √tol"),
    (PINV, pinv_of_normal, (12, 5), "σ²"),
    (PINV4, pinv_sigma_squared, (12,), "σ² > tol"),
    (PINV, pinv_rcond, (13,), "rcond"),
    (PINV4, pinv_rcond, (13,), "tol·σ_max"),
    (JAC, jac_reversed_cross, (14,), "not (e − p) × a"),
    (X.check_jacobian_column, lambda a, p, e: np.cross(e - p, a), (14,), "(e − p) × a"),
    (JAC, jac_pivot_next, (15,), "the bone's end"),
    (JAC, jac_pivot_parent, (15,), "parent bone's start"),
    (JAC, jac_matrix_order, (16,), "chain.dof_names"),
    (JAC, jac_lever_to_target, (8,), "runs to the target"),
    (JAC, jac_one_pivot, (15,), "chain's first bone"),
    (JAC, jac_frame_columns, (3,), "G = W_p·C"),
    (LOOP, _loop("no_fk"), (17,), "never changes"),
    (LOOP, _loop("linear"), (17,), "linear model"),
    (PINV4, pinv_every_sigma, (18,), "set 1/σ to 0"),
    (LOOP, _loop("full"), (19,), "full steps"),
    (LOOP, _loop("entries"), (20,), "theta[chain.dof]"),
    (JAC, jac_local_axes, (3,), "turned into the world"),
    (JAC, jac_float32, (21,), "float32"),
    (PINV, pinv_float32, (21,), "float32"),
    (PINV, pinv_float32_back, (21,), "6 significant digits"),
]


def _id(row: Row) -> str:
    check, fn, nums, _ = row
    return f"{'+'.join(map(str, nums))}-{check.__name__.removeprefix('check_')}-{getattr(fn, '__name__', 'lambda')}"


@pytest.mark.parametrize("row", MISTAKES, ids=[_id(r) for r in MISTAKES])
def test_mistake_is_named(row: Row) -> None:
    check, fn, numbers, words = row
    res = check(fn, quiet=True)
    assert not res
    for n in numbers:
        assert CAT.ref(n) in res.hint, res.hint
    assert words in res.hint, res.hint


def test_every_catalogued_mistake_has_a_student_fixture() -> None:
    covered = {n for *_, nums, _ in MISTAKES for n in nums}
    assert covered == {m.number for m in CAT.MISTAKES}


def test_right_pinv_is_never_recommended_for_a_singular_J() -> None:
    for fn in (pinv_right_no_tol, pinv_right_solve, pinv_normal, pinv_every_sigma):
        hint = PINV(fn, quiet=True).hint
        assert "use V Σ⁺ Uᵀ or Jᵀ(JJᵀ)⁻¹" not in hint and "Use Jᵀ (J Jᵀ)⁻¹" not in hint, hint
    assert "which is J⁺ while J has full row rank" in PINV(pinv_right_no_tol, quiet=True).hint


# -- correct alternatives ----------------------------------------------------------------------------
def pinv_lstsq(J, tol):
    s = np.linalg.svd(J, compute_uv=False)
    return np.linalg.lstsq(J, np.eye(J.shape[0]), rcond=tol / s.max())[0]


def pinv_full_svd(J, tol):
    U, s, Vt = np.linalg.svd(J)  # full: Vt is n × n
    S = np.zeros((J.shape[1], J.shape[0]))
    for i, si in enumerate(s):
        if si > tol:
            S[i, i] = 1 / si
    return Vt.T @ S @ U.T


def pinv_scipy(J, tol):
    return scipy.linalg.pinv(J, atol=tol, rtol=0)


def pinv_numpy_relative_rescaled(J, tol):
    return np.linalg.pinv(J, rcond=tol / np.linalg.norm(J, 2))


ALTERNATIVES: list[tuple[Callable[..., Any], Callable[..., Any]]] = [
    (JAC, SH.chain_jacobian),
    (JAC, lambda sk, th, ch: ikteach.numerical_jacobian(sk, th, ch)),
    (JAC, lambda sk, th, ch: np.cross(*[ikteach.dof_axes(sk, th, ch)[0],
                                        ikteach.forward_kinematics(sk, th).end_of(ch.end)
                                        - ikteach.dof_axes(sk, th, ch)[1]]).T),
    (JAC, _difference("forward", 1e-6)),
    (JAC, _difference("forward", 1e-4)),
    (JAC, _difference("backward", 1e-6)),
    (JAC, _difference("central", 1e-5)),
    (JAC, _difference("central", 1e-7)),
    (JAC, _difference("central", 1e-3)),
    (PINV, SH.pinv_tol),
    (PINV, pinv_lstsq),
    (PINV, pinv_full_svd),
    (PINV, pinv_scipy),
    (PINV, lambda J, tol: scipy.linalg.pinv(J, atol=tol)),
    (PINV, pinv_numpy_relative_rescaled),
    (PINV4, pinv_lstsq),
    (PINV4, pinv_full_svd),
    (PINV4, pinv_scipy),
    (LOOP, SH.ik_loop),
    (LOOP, _loop()),
    (LOOP, loop_for_break),
    (LOOP, loop_le_stop),
]


@pytest.mark.parametrize(("check", "fn"), ALTERNATIVES,
                         ids=[f"{c.__name__.removeprefix('check_')}-{getattr(f, '__name__', 'lambda')}-{i}"
                              for i, (c, f) in enumerate(ALTERNATIVES)])
def test_correct_alternative_passes(check, fn) -> None:
    res = check(fn, quiet=True)
    assert res, res.hint


@pytest.mark.parametrize("fn", [_difference("forward", 1e-6), _difference("central", 1e-7),
                                _difference("central", 1e-5)], ids=["forward-1e-6", "central-1e-7", "central-1e-5"])
def test_a_finite_difference_jacobian_says_it_was_accepted_as_numerical(fn) -> None:
    res = JAC(fn, quiet=True)
    assert res and "accepted as a numerical Jacobian" in res.hint, res.hint


def test_a_coarse_finite_difference_is_rejected_with_its_step() -> None:
    res = JAC(_difference("forward", 1e-2), quiet=True)
    assert not res
    assert "forward differences with h ≈ 0.01" in res.hint and "0.1 %" in res.hint, res.hint


def _noisy(scale: float, seed: int) -> Callable[..., Any]:
    def jac(sk, theta, chain):
        J = SH.chain_jacobian(sk, theta, chain)
        return J * (1 + scale * np.random.default_rng(seed).normal(size=J.shape))
    return jac


@pytest.mark.parametrize(("scale", "seed"), [(s, k) for s in (1e-5, 1e-4, 1e-2, 0.3) for k in range(3)])
def test_a_rejected_jacobian_names_at_least_one_failing_column(scale, seed) -> None:
    """The verdict and the hint read one test: a failure never says "0 of 19 columns"."""
    res = JAC(_noisy(scale, seed), quiet=True)
    counts = [int(n) for n in re.findall(r"(\d+) of \d+ columns", res.hint)]
    assert res.passed or (counts and min(counts) >= 1), res.hint
    assert "(worst: )" not in res.hint


# -- every hint of the homework checkers is reached ------------------------------------------------------
HOMEWORK = [Path(m.__file__) for m in (homework, homework_jacobian, homework_pinv, homework_loop)]


def _sites(path: Path) -> set[tuple[str, int]]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    return {(str(path), n.lineno) for n in ast.walk(tree)
            if isinstance(n, ast.Call) and isinstance(n.func, ast.Name) and n.func.id == "Hint"}


def test_every_hint_of_the_homework_checkers_is_reached() -> None:
    _check.RAISED.clear()
    for check, fn, _, _ in MISTAKES:
        check(fn, quiet=True)
    for check in (JAC, PINV, LOOP):
        check(lambda *a: (_ for _ in ()).throw(NotImplementedError()), quiet=True)
    JAC(_difference("forward", 1e-2), quiet=True)
    JAC(lambda sk, th, ch: 1.1 * SH.chain_jacobian(sk, th, ch), quiet=True)
    assert "theta you are given" in JAC(lambda sk, th, ch: SH.chain_jacobian(sk, problem()[1], ch), quiet=True).hint
    JAC(lambda sk, th, ch: np.degrees(SH.chain_jacobian(sk, th, ch)), quiet=True)
    JAC(lambda sk, th, ch: homework_jacobian.wrong_jacobian(sk, th, ch, "W"), quiet=True)
    PINV(lambda J, tol: 2 * SH.pinv_tol(J, tol), quiet=True)
    PINV(lambda J, tol: SH.pinv_tol(J, tol) @ ikteach.Rz(0.3), quiet=True)
    PINV(lambda J, tol: (_ for _ in ()).throw(np.linalg.LinAlgError()), quiet=True)
    PINV(lambda J, tol: np.full((J.shape[1], 3), np.nan), quiet=True)
    PINV(lambda J, tol: np.full((J.shape[1], 3), np.nan) if np.linalg.svd(J, compute_uv=False).min() < 1e-6
         else SH.pinv_tol(J, tol), quiet=True)
    PINV(lambda J, tol: (_ for _ in ()).throw(np.linalg.LinAlgError()) if np.linalg.svd(
        J, compute_uv=False).min() < 1e-6 else SH.pinv_tol(J, tol), quiet=True)
    PINV(lambda J, tol: SH.pinv_tol(J, tol) * 1e9, quiet=True)
    sk, theta0, chain, _ = problem()
    LOOP(lambda *a: (np.array(a[1], float), SH.ik_loop(*a)[1]), quiet=True)
    LOOP(lambda *a: SH.ik_loop(*a[:8], a[8] + 1), quiet=True)
    LOOP(lambda *a: (a[1].__iadd__(1.0), SH.ik_loop(*a)), quiet=True)
    LOOP(lambda *a: SH.ik_loop(*a)[0], quiet=True)
    LOOP(lambda *a: SH.ik_loop(*a[:6], 0.9 * a[6], *a[7:]), quiet=True)
    LOOP(lambda *a: _past_tol(*a), quiet=True)
    LOOP(lambda *a: _loop("sign")(*a[:6], 1.3 * a[6], *a[7:]), quiet=True)  # grows, not the listed run
    LOOP(lambda *a: (SH.ik_loop(*a)[0], SH.ik_loop(*a)[1][1:]), quiet=True)
    LOOP(lambda *a: (SH.ik_loop(*a)[0], np.repeat(SH.ik_loop(*a)[1], 3)), quiet=True)
    missed = sorted(set().union(*map(_sites, HOMEWORK)) - _check.RAISED)
    lines = [f"{Path(f).name}:{n}: {Path(f).read_text().splitlines()[n - 1].strip()}" for f, n in missed]
    assert not missed, "hint branches no wrong answer reaches:\n" + "\n".join(lines)


def _past_tol(sk, th0, t, ch, jac, pinv, step, tol, mi):
    theta, errors = SH.ik_loop(sk, th0, t, ch, jac, pinv, step, tol, mi)
    if errors[-1] < tol:
        _, more = SH.ik_loop(sk, theta, t, ch, jac, pinv, step, 0.0, 1)
        errors = np.append(errors, more[-1])
    return theta, errors


# -- one numbering in the notebooks ------------------------------------------------------------------
NOTEBOOK_10 = Path(__file__).resolve().parent.parent / "notebooks" / "10_common_mistakes.ipynb"


def test_notebook_10_numbers_its_mistakes_as_the_catalogue_and_prints_it() -> None:
    import nbformat

    cells = nbformat.read(NOTEBOOK_10, as_version=4).cells
    heads = [re.match(r"## Mistake (\d+) · ", c.source) for c in cells if c.cell_type == "markdown"]
    numbers = [int(m.group(1)) for m in heads if m]
    assert numbers == list(range(1, 8))
    code = "\n".join(c.source for c in cells if c.cell_type == "code")
    assert code.count("ex.mistakes_markdown(") == 2
    shown = set(range(1, 8)) | {m.number for m in CAT.MISTAKES if m.number > 7}
    assert shown == {m.number for m in CAT.MISTAKES}


def test_the_catalogue_table_has_one_row_per_mistake() -> None:
    rows = CAT.mistakes_markdown().splitlines()[2:]
    assert [int(r.split("|")[1]) for r in rows] == [m.number for m in CAT.MISTAKES]
    assert all(r.count("|") == 5 for r in rows)
    assert [m.number for m in CAT.MISTAKES] == list(range(1, len(CAT.MISTAKES) + 1))
    with pytest.raises(KeyError):
        CAT.mistake(99)


def test_the_exercises_page_lists_the_numbered_mistakes() -> None:
    import sys

    sys.path.insert(0, str(NOTEBOOK_10.parent.parent / "docs"))
    course_pages = pytest.importorskip("course_pages")
    page = course_pages.exercises_markdown([])
    assert "## The numbered mistakes" in page
    for m in CAT.MISTAKES:
        assert f"| {m.number} | {m.title} |" in page


def _words(text: str) -> set[str]:
    return set(re.findall(r"[\w⁺]+", text.lower())) - {"the", "of", "a", "as", "for", "in", "code", "text"}


@pytest.mark.filterwarnings("ignore::nbformat.validator.MissingIDFieldWarning")
def test_notebook_11_labels_its_mistakes_with_the_catalogue_numbers() -> None:
    """Notebook 11 names mistakes by catalogue key (``mistake(key).number``), every key it uses
    exists, every literal "N · label" of its code is a catalogue mistake whose title shares a word
    with the label, and every "mistake N" of its text exists (the numbering cannot drift apart)."""
    import nbformat

    cells = nbformat.read(NOTEBOOK_10.with_name("11_homework_reproduced.ipynb"), as_version=4).cells
    code = "\n".join(c.source for c in cells if c.cell_type == "code")
    text = "\n".join(c.source for c in cells if c.cell_type == "markdown")
    keys = set(re.findall(r'mistake\("(\w+)"\)', code))
    for tup in re.findall(r"KEYS = \(([^)]*)\)", code):
        keys |= set(re.findall(r'"(\w+)"', tup))
    for key in keys:
        CAT.mistake(key)
    labels = re.findall(r'"(\d+) · ([^"]+)"', code) + re.findall(r"'(\d+) · ([^']+)'", code)
    assert keys or labels, "notebook 11 names no mistake of the catalogue"
    for n, label in labels:
        m = CAT.mistake(int(n))
        assert _words(label) & _words(m.title + " " + m.symptom), (n, label, m.title)
    for n in re.findall(r"[Mm]istakes? \**(\d+)", text):
        CAT.mistake(int(n))
