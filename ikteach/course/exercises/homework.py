"""Exercises of notebook 11, "Homework 3, reproduced": the chain's Jacobian, an SVD pseudoinverse
with a tolerance, and the IK loop — each compared with the library on the homework's problem.

The checkers diagnose the homework report's three mistakes by their symptoms, alone or together:
the columns of the bone's rotation matrix taken as Euler axes (the columns of the angle applied
first are right, the later ones wrong wherever an earlier angle is non-zero), ``V Σ⁺ U`` without
the transpose (``J J⁺`` is a rotation, not ``I``) and ``(JᵀJ)⁻¹Jᵀ`` for a wide ``J`` (``JᵀJ`` is
singular: huge numbers, or — pseudo-inverted — a tolerance that acts on ``σ²``).
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import Any, NoReturn

import numpy as np
from numpy.typing import NDArray

from ...errors import IKFileError
from ...ik.rules import pinv_matrix
from ...ik.solve import solve
from ...kinematics.chain import Chain
from ...kinematics.fk import forward_kinematics
from ...kinematics.jacobian import jacobian
from ...model.skeleton import Skeleton
from ..homework import homework_setup
from ..setup import course_setup
from ._check import Array, Check, Hint, array, call, close, verdict

__all__ = ["check_chain_jacobian", "check_homework_pinv", "check_ik_loop"]

AXIS = {"rx": 0, "ry": 1, "rz": 2}


@functools.lru_cache(maxsize=1)
def _problem() -> tuple[Skeleton, Array, Chain, Array]:
    """The homework's problem (the class's own, via ``course_setup()``, if its files are missing)."""
    try:
        c = homework_setup()
    except IKFileError:
        c = course_setup()
    return c.sk, c.pose.theta.copy(), c.chain, c.target.copy()


def _poses() -> list[Array]:
    """The homework's start pose and two seeded changes of the chain's angles (±0.6 rad)."""
    sk, theta, chain, _ = _problem()
    out = [theta.copy()]
    for seed in (11, 12):
        th = theta.copy()
        th[chain.dof] += np.random.default_rng(seed).uniform(-0.6, 0.6, chain.n_dof)
        out.append(th)
    return out


# -- the chain's Jacobian ---------------------------------------------------------------------------
def _with_axes(sk: Skeleton, theta: Array, chain: Chain, rotation: str, lever: str = "end") -> Array:
    """A wrong Jacobian for diagnosis: axes = column ``rx/ry/rz`` of ``rotation`` (``"R"`` = W_p C M,
    ``"W"`` = W_i = W_p C M C⁻¹); lever arm ``"end"`` (e − p) or ``"bone"`` (end_i − p)."""
    fk = forward_kinematics(sk, theta)
    e = fk.end_of(chain.end)
    b = sk.dof_bone[chain.dof]
    k = np.array([AXIS.get(d, 0) for _, d in chain.dof_names])
    W = fk.rotation[b]
    R = {"W": W, "R": W @ sk.C[b]}[rotation]
    a = R[np.arange(len(b)), :, k]
    r = e - fk.start[b] if lever == "end" else fk.end[b] - fk.start[b]
    return np.cross(a, r).T


def _column_errors(got: Array, want: Array) -> Array:
    n = np.linalg.norm(want, axis=0)
    return np.asarray(np.linalg.norm(got - want, axis=0) / np.maximum(n, 1e-6 * n.max()))


def _first_applied(sk: Skeleton, chain: Chain) -> NDArray[np.bool_]:
    """True for the columns of each bone's first-applied angle (last in matrix order)."""
    return np.array([d == sk.bone(b).matrix_order()[-1] for b, d in chain.dof_names], dtype=bool)


def _worst(chain: Chain, err: Array, n: int = 3) -> str:
    idx = np.argsort(err)[::-1][:n]
    names = [f"{chain.dof_names[i][0]}.{chain.dof_names[i][1]}" for i in idx]
    return ", ".join(f"{nm} {100 * err[i]:.3g} %" for nm, i in zip(names, idx, strict=True) if err[i] > 1e-6)


def _jacobian_candidates(sk: Skeleton, theta: Array, chain: Chain, want: Array) -> list[tuple[Array, str]]:
    """Typical wrong Jacobians, each with the reason it is wrong."""
    return [(-want, "every column has the wrong sign: the column is a × (e − p), the velocity of e, "
                    "not (e − p) × a"),
            (np.radians(want), "your columns are π/180 of the right ones: J is per radian, not per degree"),
            (_with_axes(sk, theta, chain, "R", "bone"), "the lever arm must run from the bone's pivot to the "
                                                        "chain's end point e: a × (e − p_i), not a × (end_i − p_i)")]


def _jacobian_reason(sk: Skeleton, theta: Array, chain: Chain, got: Array, want: Array) -> NoReturn:
    err = _column_errors(got, want)
    first = _first_applied(sk, chain)
    for cand, why in _jacobian_candidates(sk, theta, chain, want):
        if close(got, cand):
            raise Hint(why)
    if close(got, _with_axes(sk, theta, chain, "W")):
        raise Hint("your axes are columns of the bone's world rotation W_i = W_p·C·M·C⁻¹; the angles turn about "
                   "their Euler axes in G = W_p·C: a_z = G·e_z, a_y = G·Rz(γ)·e_y, a_x = G·Rz(γ)·Ry(β)·e_x")
    if np.all(err[first] < 1e-6) and np.any(err[~first] > 1e-6):
        raise Hint("the columns of each bone's first-applied angle (rx) are right and the others are wrong — the "
                   "symptom of taking the columns of the bone's rotation matrix R = W_p·C·M as axes (worst: "
                   f"{_worst(chain, err)}). Column y of R also carries Rx(α), applied before ry; the axis of an "
                   "angle carries only the rotations applied after it: a_y = G·Rz(γ)·e_y, a_x = G·Rz(γ)·Ry(β)·e_x")
    raise Hint(f"{int(np.sum(err > 1e-6))} of {chain.n_dof} columns differ from the library's (worst: "
               f"{_worst(chain, err)}); compare each column with ikteach.numerical_jacobian (finite differences)")


def check_chain_jacobian(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(sk, theta, chain) → J`` (``3 × chain.n_dof``), compared with ``ikteach.jacobian`` on the
    homework chain at its start pose and at two changed poses."""

    def run() -> str:
        sk, _, chain, _ = _problem()
        for theta in _poses():
            want = jacobian(sk, theta, chain)
            raw = call(fn, sk, theta.copy(), chain)
            if raw is not None and np.shape(raw) == (3, 3 * len(chain.bones)) != want.shape:
                raise Hint(f"your J has 3 columns per bone ({np.shape(raw)}); the chain has {chain.n_dof} DOF: one "
                           "column per DOF in chain.dof_names (a bone such as rradius turns about one axis only)")
            got = array(raw, want.shape, f"the 3 × {chain.n_dof} Jacobian, one column per chain.dof_names entry")
            if not close(got, want, rtol=1e-6, atol=1e-9):
                _jacobian_reason(sk, theta, chain, got, want)
        return f"the 3 × {chain.n_dof} Jacobian of {chain.start} → {chain.end} at three poses equals the library's"

    return verdict("check_chain_jacobian", run, quiet)


# -- the pseudoinverse with a tolerance -------------------------------------------------------------
def _svd_pinv(A: Array, tol: float, transpose: bool = True, relative: bool = False) -> Array:
    U, s, Vt = np.linalg.svd(A, full_matrices=False)
    cut = tol * s.max() if relative else tol
    s_inv = np.where(s > cut, 1.0 / np.where(s > cut, s, 1.0), 0.0)
    return np.asarray((Vt.T * s_inv) @ (U.T if transpose else U), dtype=float)


_NO_T = ("V Σ⁺ U without the transpose: J·J⁺ should be the identity, yours is a rotation U·U (off by {off:.3g}); "
         "J⁺ = V Σ⁺ Uᵀ (U.T)")
_NORMAL = ("(JᵀJ)⁻¹Jᵀ is the pseudoinverse of a tall J; this J is {m} × {n}, so JᵀJ is {n} × {n} of rank {m}: "
           "singular")
_SQUARED = ("its singular values are σ², in (length/rad)², so tol = {tol:g} acted on σ² and dropped σ = {s:.3g} > tol; "
            "decompose J itself: J⁺ = V Σ⁺ Uᵀ with σ_i > tol")


def _pinv_candidates(J: Array, tol: float) -> list[tuple[Array, str]]:
    m, n = J.shape
    A = J.T @ J
    s = np.linalg.svd(J, compute_uv=False)
    off = float(np.linalg.norm(J @ _svd_pinv(J, tol, transpose=False) - np.eye(m)))
    normal = _NORMAL.format(m=m, n=n)
    return [
        (_svd_pinv(J, tol, transpose=False), _NO_T.format(off=off)),
        (_svd_pinv(A, tol, transpose=False) @ J.T, f"two mistakes together: (1) {normal}; (2) your SVD inverse of "
                                                   "JᵀJ is V Σ⁺ U without the transpose (U.T). Decompose J itself: "
                                                   "J⁺ = V Σ⁺ Uᵀ"),
        (_svd_pinv(A, tol) @ J.T, f"{normal}; you pseudo-inverted JᵀJ by its SVD, but " + _SQUARED.format(
            tol=tol, s=s.min())),
        (_svd_pinv(J, tol, relative=True), f"your cut-off is relative (σ ≤ tol·σ_max = {tol * s.max():.3g}, what "
                                           "np.linalg.pinv(J, rcond=tol) does); tol is absolute, in the units of σ "
                                           "(those of J, length per radian): keep σ_i > tol"),
        (_svd_pinv(J, 0.0), f"you inverted every σ, even σ = {s.min():.3g} ≤ tol = {tol:g}: set 1/σ to 0 there"),
    ]


def _pinv_symptom(J: Array, got: Array) -> NoReturn:
    m, n = J.shape
    JJp = J @ got
    if not np.all(np.isfinite(got)) or np.abs(got).max() > 1e6 * np.abs(pinv_matrix(J)).max():
        raise Hint(f"your J⁺ has entries up to {np.abs(got).max():.3g}: you inverted a singular matrix — "
                   + _NORMAL.format(m=m, n=n) + "; use V Σ⁺ Uᵀ or Jᵀ(JJᵀ)⁻¹")
    if np.allclose(JJp @ JJp.T, np.eye(m), atol=1e-6) and not np.allclose(JJp, np.eye(m), atol=1e-6):
        raise Hint("J·J⁺ is a rotation but not the identity: the symptom of " + _NO_T.format(
               off=float(np.linalg.norm(JJp - np.eye(m)))))
    raise Hint(f"your J⁺ differs from V Σ⁺ Uᵀ by {np.abs(got - pinv_matrix(J)).max():.3g}; J·J⁺ should be the "
               f"{m} × {m} identity and is off by {np.linalg.norm(JJp - np.eye(m)):.3g}")


def check_homework_pinv(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(J, tol) → J⁺`` (``n × 3``): ``V Σ⁺ Uᵀ`` with ``1/σ_i`` only for ``σ_i > tol`` (absolute),
    on the homework's Jacobian and three made-up ones that tell the report's mistakes apart."""

    def run() -> str:
        sk, theta, chain, _ = _problem()
        rng = np.random.default_rng(5)
        cases = [(jacobian(sk, theta, chain), 1e-6)]
        for sv, tol in (([3.0, 1.5, 5e-4], 1e-6), ([40.0, 3.0, 1.0], 0.5), ([2.0, 1e-8, 0.7], 1e-6)):
            U, _ = np.linalg.qr(rng.normal(size=(3, 3)))
            V, _ = np.linalg.qr(rng.normal(size=(chain.n_dof, 3)))
            cases.append(((U * np.array(sv)) @ V.T, tol))
        for J, tol in cases:
            try:
                with np.errstate(all="ignore"):
                    raw = fn(J.copy(), tol)
            except np.linalg.LinAlgError:
                raise Hint("numpy refused to invert: " + _NORMAL.format(m=3, n=J.shape[1])) from None
            except Exception:  # noqa: BLE001 - any other error becomes call()'s hint
                raw = call(fn, J.copy(), tol)
            got = np.asarray(raw, dtype=float) if raw is not None else raw
            if got is not None and got.shape == (J.shape[1], 3) and not np.all(np.isfinite(got)):
                raise Hint("your J⁺ has NaN or inf: " + _NORMAL.format(m=3, n=J.shape[1]))
            got = array(raw, (J.shape[1], 3), f"the {J.shape[1]} × 3 pseudoinverse")
            if close(got, pinv_matrix(J, tol)):
                continue
            why = next((w for cand, w in _pinv_candidates(J, tol) if close(got, cand)), None)
            if why:
                raise Hint(why)
            _pinv_symptom(J, got)
        return "V Σ⁺ Uᵀ with an absolute tol on the homework's J and three test matrices"

    return verdict("check_homework_pinv", run, quiet)


# -- the IK loop ------------------------------------------------------------------------------------
def _reference(step: float, max_iter: int) -> tuple[Array, Array]:
    sk, theta, chain, target = _problem()
    r = solve(sk, theta, target, chain=chain, method="pinv", step=step, tol=1e-3, max_iter=max_iter,
              patience=None, stall_tol=0.0)
    return r.history.error, r.pose.theta


def _loop_reason(errors: Array, want: Array, step: float, max_iter: int) -> NoReturn:
    if len(errors) > 1 and errors[1] > errors[0] and errors[-1] > errors[0]:
        raise Hint("your error grows: e = t − x points from the end point to the target, and the update is "
                   "θ ← θ + step · J⁺ e")
    if len(errors) > 2 and np.ptp(errors) < 1e-12:
        raise Hint("your error never changes: after each update compute x = FK(θ) again (and update the chain's "
                   "entries θ[chain.dof] of the array you pass to FK)")
    ref1, _ = _reference(1.0, max_iter)
    if len(errors) == len(ref1) and close(errors, ref1, rtol=1e-6):
        raise Hint(f"your loop takes full steps (step 1): multiply J⁺e by step = {step:g}")
    if len(errors) > max_iter + 1:
        raise Hint(f"you made {len(errors) - 1} updates; stop after max_iter = {max_iter}")
    if abs(len(errors) - len(want)) == 1 and close(errors[: min(len(errors), len(want))], want[: len(errors)]):
        raise Hint(f"your errors are right but you made {len(errors) - 1} updates instead of {len(want) - 1}: "
                   "stop as soon as |e| < tol, and after at most max_iter updates (errors holds |e| before each "
                   "update and after the last: iterations + 1 values)")
    k = next((i for i in range(min(len(errors), len(want))) if not close(errors[i], want[i], rtol=1e-6)),
             min(len(errors), len(want)))
    raise Hint(f"your errors first differ from the library's at iteration {k} (step {step:g}): yours "
               f"{np.round(errors[k:k + 3], 5).tolist()}, the library's {np.round(want[k:k + 3], 5).tolist()}")


def check_ik_loop(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(sk, theta0, target, chain, jacobian, pinv, step, tol, max_iter) → (theta, errors)``: the
    homework's loop, compared with ``ikteach.solve(method="pinv")`` at step 0.5 (converges) and step
    0.05 with ``max_iter = 12`` (stops at the cap)."""

    def run() -> str:
        sk, theta0, chain, target = _problem()
        for step, max_iter in ((0.5, 100), (0.05, 12)):
            want, want_theta = _reference(step, max_iter)
            th0 = theta0.copy()
            raw = call(fn, sk, th0, target.copy(), chain, jacobian, lambda J: pinv_matrix(J, 1e-6), step, 1e-3,
                       max_iter)
            if not isinstance(raw, tuple) or len(raw) != 2:
                raise Hint("return a pair (theta, errors): the final pose's theta and the list of |e|")
            if not np.array_equal(th0, theta0):
                raise Hint("your loop changed the theta0 it was given: start with theta = np.array(theta0, float)")
            errors = np.asarray(raw[1], dtype=float).ravel()
            if len(errors) != len(want) or not close(errors, want, rtol=1e-6, atol=1e-9):
                _loop_reason(errors, want, step, max_iter)
            got_theta = array(raw[0], want_theta.shape, f"the full pose vector theta ({sk.n_dof} values)")
            if not close(got_theta, want_theta, rtol=1e-6, atol=1e-9):
                raise Hint("your errors are right but the theta you return is not the pose after the last update")
        return ("the same |e| at every iteration as ikteach.solve: step 0.5 converges, step 0.05 stops at "
                "max_iter")

    return verdict("check_ik_loop", run, quiet)
