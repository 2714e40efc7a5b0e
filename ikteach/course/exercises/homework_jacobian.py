"""Exercise 11a: the homework chain's Jacobian, column by column against ``ikteach.jacobian``.

One test decides and explains (:func:`.column_test.column_test`): a column is right when it equals
the library's to ``1e-10`` of its length, or when the whole matrix is a finite difference within its
own truncation and round-off error (then the verdict says it was accepted as a numerical Jacobian).
A rejected Jacobian is compared with the wrong Jacobians of the course's list of mistakes
(:mod:`.catalogue`: 2, 3, 4, 7, 8, 14, 15, 16, 21), else described by the columns that fail.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NoReturn

import numpy as np
from numpy.typing import NDArray

from ...analysis.columns import dof_axes
from ...kinematics.chain import Chain
from ...kinematics.fk import forward_kinematics
from ...kinematics.jacobian import jacobian
from ...model.skeleton import Skeleton
from ._check import Array, Check, Hint, array, call, verdict
from .catalogue import named
from .column_test import ColumnTest, column_test
from .homework import poses, problem, single

__all__ = ["check_chain_jacobian", "wrong_jacobian"]

AXIS = {"rx": 0, "ry": 1, "rz": 2}


def wrong_jacobian(sk: Skeleton, theta: Array, chain: Chain, axes: str = "euler", pivot: str = "own",
                   lever_to: str = "end") -> Array:
    """A Jacobian built with a chosen mistake, for diagnosis: ``axes`` ``"euler"`` (right),
    ``"R"`` (column rx/ry/rz of ``R = W_p C M``, mistake 3), ``"W"`` (of ``W_i = W_p C M C⁻¹``) or
    ``"M"`` (of the local ``M``, 3 too) or ``"G"`` (of ``G = W_p C``, 3); ``pivot`` ``"own"``
    (right), ``"next"`` (the bone's end), ``"parent"`` (the parent's start) or ``"first"`` (the
    chain's first bone for all), mistake 15; ``lever_to`` ``"end"`` (``e``, right), ``"bone"`` (the
    bone's end, mistake 2) or ``"target"`` (the homework's target, 8)."""
    fk = forward_kinematics(sk, theta)
    b = sk.dof_bone[chain.dof]
    if axes == "euler":
        a = dof_axes(sk, theta, chain)[0]
    else:
        k = np.array([AXIS.get(d, 0) for _, d in chain.dof_names])
        W = fk.rotation[b]
        par = sk.parent[b]
        G = np.where((par >= 0)[:, None, None], fk.rotation[np.maximum(par, 0)], np.eye(3)) @ sk.C[b]
        R = {"R": W @ sk.C[b], "W": W, "G": G}.get(axes)
        if R is None:  # "M": the local rotation, M = (W_p C)ᵀ · W_p C M
            R = np.transpose(G, (0, 2, 1)) @ W @ sk.C[b]
        a = R[np.arange(len(b)), :, k]
    parent = np.where(sk.parent[b] >= 0, sk.parent[b], b)
    first = fk.start_of(chain.start)[None, :]
    p = {"own": fk.start[b], "next": fk.end[b], "parent": fk.start[parent], "first": first}[pivot]
    tip = {"bone": fk.end[b], "target": problem()[3][None, :]}.get(lever_to, fk.end_of(chain.end)[None, :])
    return np.asarray(np.cross(a, tip - p).T, dtype=float)


def _test(sk: Skeleton, theta: Array, chain: Chain, got: Array, J: Array) -> ColumnTest:
    a = dof_axes(sk, theta, chain)[0] * sk.dof_is_rot[chain.dof][:, None]
    fk = forward_kinematics(sk, theta)
    return column_test(got, J, a, float(max(np.abs(fk.end).max(), chain.reach)))


def _first_applied(sk: Skeleton, chain: Chain) -> NDArray[np.bool_]:
    """True for the columns of each bone's first-applied angle (last in matrix order)."""
    return np.array([d == sk.bone(b).matrix_order()[-1] for b, d in chain.dof_names], dtype=bool)


def _worst(chain: Chain, t: ColumnTest, n: int = 3) -> str:
    rel = t.err / np.maximum(t.allowed, 1e-300)
    idx = [i for i in np.argsort(rel)[::-1][:n] if t.bad[i]]
    return ", ".join(f"{'.'.join(chain.dof_names[i])} off by {t.err[i]:.3g} (allowed {t.allowed[i]:.2g})"
                     for i in idx)


def _candidates(sk: Skeleton, theta: Array, chain: Chain, J: Array) -> list[tuple[Array, str]]:
    """The wrong Jacobians of the course's list, each with the message that names it."""
    w = wrong_jacobian
    return [
        (-J, named("reversed_cross", "every column has the wrong sign: the column is a × (e − p), the "
                                     "velocity of e, not (e − p) × a")),
        (np.radians(J), named("degrees", "your columns are π/180 of the right ones: J is per radian, "
                                         "not per degree")),
        (np.degrees(J), named("degrees", "your columns are 180/π of the right ones: the angles are in "
                                         "radians, do not convert them")),
        (w(sk, theta, chain, lever_to="bone"), named("bone_lever", "the lever arm must run from the bone's "
                                                     "pivot to the chain's end point e: a × (e − p_i), not "
                                                     "a × (end_i − p_i)")),
        (w(sk, theta, chain, "R", lever_to="bone"), "two mistakes together: " + named(
            "matrix_columns", "axes from the columns of R = W_p·C·M") + "; and " + named(
            "bone_lever", "a × (end_i − p_i) instead of a × (e − p_i)")),
        (w(sk, theta, chain, "W"), named("matrix_columns", "your axes are columns of the bone's world "
                                         "rotation W_i = W_p·C·M·C⁻¹; the angles turn about their Euler axes "
                                         "in G = W_p·C: a_z = G·e_z, a_y = G·Rz(γ)·e_y, a_x = G·Rz(γ)·Ry(β)·e_x")),
        (w(sk, theta, chain, "M"), named("matrix_columns", "your axes are columns of the bone's local rotation "
                                         "M: they must be turned into the world by G = W_p·C and carry only the "
                                         "rotations applied after their angle: a_z = G·e_z, a_y = G·Rz(γ)·e_y, "
                                         "a_x = G·Rz(γ)·Ry(β)·e_x")),
        (w(sk, theta, chain, "G"), named("matrix_columns", "your axes are the columns of G = W_p·C: right for "
                                         "the angle applied last (rz) only; the outer rotations turn the inner "
                                         "axes: a_y = G·Rz(γ)·e_y, a_x = G·Rz(γ)·Ry(β)·e_x")),
        (w(sk, theta, chain, lever_to="target"), named("target_for_error", "your lever arm runs to the target "
                                                       "t; the column is the velocity of the end point: "
                                                       "a × (e − p_i) with e = the chain's end")),
        (w(sk, theta, chain, pivot="first"), named("pivot_off_by_one", "every lever arm starts at the chain's "
                                                   "first bone; each DOF turns about its own bone's start p_i")),
        (w(sk, theta, chain, pivot="next"), named("pivot_off_by_one", "your lever arm starts at the bone's "
                                                  "end (the next bone's start); the DOF turns about its own "
                                                  "bone's start p_i = fk.start_of(bone)")),
        (w(sk, theta, chain, pivot="parent"), named("pivot_off_by_one", "your lever arm starts at the "
                                                    "parent bone's start; the DOF turns about its own bone's "
                                                    "start p_i = fk.start_of(bone)")),
    ]


def _permutation(sk: Skeleton, theta: Array, chain: Chain, got: Array, J: Array) -> str | None:
    """If every column of ``got`` is some DOF's right column but not all in their place: which."""
    base = 1e-6 * np.linalg.norm(J, axis=0) + 1e-9
    fits = np.linalg.norm(got[:, :, None] - J[:, None, :], axis=0) <= base[None, :]  # [got k, right j]
    if not fits.all(axis=1).any() and fits.any(axis=1).all() and not np.all(np.diag(fits)):
        k = int(np.flatnonzero(~np.diag(fits))[0])
        j = int(np.flatnonzero(fits[k])[0])
        return named("column_order", f"your column {k} is the column of {'.'.join(chain.dof_names[j])}, "
                                     f"but column {k} belongs to {'.'.join(chain.dof_names[k])}: every "
                                     "column is right, not every one is in its place (chain.dof_names "
                                     "order)")
    return None


def _reason(sk: Skeleton, theta: Array, chain: Chain, got: Array, J: Array, t: ColumnTest) -> NoReturn:
    for cand, why in _candidates(sk, theta, chain, J):
        if _test(sk, theta, chain, got, cand).passed:
            raise Hint(why)
    if (moved := _permutation(sk, theta, chain, got, J)) is not None:
        raise Hint(moved)
    start = problem()[1]
    if not np.array_equal(theta, start) and _test(sk, theta, chain, got, jacobian(sk, start, chain)).passed:
        raise Hint("your J is right at the homework's start pose but it stays that J at the other poses: "
                   "compute it at the theta you are given (not a pose from outside the function)")
    first, bad = _first_applied(sk, chain), t.bad
    n_bad = f"{int(bad.sum())} of {chain.n_dof} columns"
    if t.numerical:
        raise Hint(f"your J looks like {t.scheme} differences with h ≈ {t.h:.1g}, but their own error is too "
                   f"large: {n_bad} are off by more than 0.1 % (worst: {_worst(chain, t)}); use h ≈ 1e-6 "
                   "(central differences: ≈ 1e-5), or the analytic a_k × (e − p_i)")
    if not bad[first].any() and bad[~first].any():
        raise Hint(named("matrix_columns", "the columns of each bone's first-applied angle (rx) are right "
                         f"and {n_bad} are wrong (worst: {_worst(chain, t)}) — the symptom of taking the "
                         "columns of the bone's rotation matrix R = W_p·C·M as axes. Column y of R also "
                         "carries Rx(α), applied before ry; the axis of an angle carries only the rotations "
                         "applied after it: a_y = G·Rz(γ)·e_y, a_x = G·Rz(γ)·Ry(β)·e_x"))
    raise Hint(f"{n_bad} differ from the library's (worst: {_worst(chain, t)}); compare each column with "
               "ikteach.numerical_jacobian (finite differences)")


def check_chain_jacobian(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(sk, theta, chain) → J`` (``3 × chain.n_dof``), compared with ``ikteach.jacobian`` on the
    homework chain at its start pose and at two changed poses; a finite-difference ``J`` within its
    own error passes too (:mod:`.column_test`)."""

    def run() -> str:
        sk, _, chain, _ = problem()
        numerical: list[ColumnTest] = []
        for theta in poses():
            want = jacobian(sk, theta, chain)
            raw = call(fn, sk, theta.copy(), chain)
            if raw is not None and np.shape(raw) == (3, 3 * len(chain.bones)) != want.shape:
                raise Hint(named("three_per_bone", f"your J has 3 columns per bone ({np.shape(raw)}); the "
                                 f"chain has {chain.n_dof} DOF: one column per DOF in chain.dof_names (a bone "
                                 "such as rradius turns about one axis only)"))
            got = array(raw, want.shape, f"the 3 × {chain.n_dof} Jacobian, one column per chain.dof_names entry")
            single(raw, "J")
            t = _test(sk, theta, chain, got, want)
            if not t.passed:
                _reason(sk, theta, chain, got, want, t)
            if t.numerical:
                numerical.append(t)
        head = f"the 3 × {chain.n_dof} Jacobian of {chain.start} → {chain.end} at three poses"
        if not numerical:
            return head + " equals the library's"
        worst = max(numerical, key=lambda r: r.worst_model)
        return (f"{head}: accepted as a numerical Jacobian — within the truncation and round-off error of "
                f"{worst.scheme} differences with h ≈ {worst.h:.1g} (at most {100 * worst.worst_model:.2g} % "
                "of a column); the analytic a_k × (e − p_i) is exact and needs no h")

    return verdict("check_chain_jacobian", run, quiet)
