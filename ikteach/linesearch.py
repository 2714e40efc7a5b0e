"""Step size: a backtracking line search and the numbers that describe a step-size experiment.

The driver :func:`ikteach.solve` takes a fixed ``step``: ``θ ← θ + step · Δθ``. Near the solution
the error of the pseudoinverse update obeys the linear model ``e_{k+1} ≈ (1 − step) e_k``, so a
fixed step converges for ``0 < step < 2`` and is fastest at ``step = 1`` (Gauss–Newton); far from
the solution the model is only approximate and large steps overshoot. A backtracking line search
(Nocedal & Wright, *Numerical Optimization*, 2nd ed. 2006, Algorithm 3.1) tries a step ``s`` and
halves it until the error has dropped enough (the Armijo condition)::

    |e(θ + s Δθ)| ≤ |e(θ)| + c · s · g,    g = −eᵀ (J Δθ) / |e|   (the slope of |e| along Δθ at s = 0)

so every accepted iteration decreases the error, whatever step it started from.

Lengths in skeleton units, angles in radians, ``step`` / ``s`` dimensionless.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .chain import Chain
from .driver import REASONS, IKHistory, IKResult, _as_pose, check_target, resolve_chain
from .jacobian import ChainKinematics
from .skeleton import Pose, Skeleton
from .solvers import SOLVERS, SingularJacobianError

Array = NDArray[np.float64]

__all__ = ["LineSearch", "backtracking", "solve_backtracking", "overshoot", "path_length",
           "predicted_iterations"]


@dataclass(frozen=True)
class LineSearch:
    """One backtracking search: the accepted step ``s``, the error ``f(s)`` there, how many times
    ``f`` was evaluated, and whether the Armijo condition held (``False``: gave up at ``min_step``)."""

    s: float
    f: float
    evaluations: int
    accepted: bool


def backtracking(f: Callable[[float], float], f0: float, slope: float, s0: float = 1.0, *,
                 shrink: float = 0.5, c: float = 1e-4, min_step: float = 1e-8) -> LineSearch:
    """Backtracking (Armijo) line search on a scalar function ``f(s)`` of the step ``s``.

    Tries ``s = s0, shrink·s0, shrink²·s0, …`` and returns the first ``s`` with
    ``f(s) ≤ f0 + c · s · slope`` (``slope < 0``: the derivative of ``f`` at ``s = 0``). Gives up
    (``accepted=False``) once ``s < min_step``, returning the smallest step tried.
    """
    if not (0.0 < shrink < 1.0):
        raise ValueError(f"shrink must be in (0, 1), got {shrink!r}")
    if not (s0 > 0 and math.isfinite(s0)):
        raise ValueError(f"s0 must be a positive finite number, got {s0!r}")
    s = float(s0)
    n = 0
    while True:
        fs = float(f(s))
        n += 1
        if math.isfinite(fs) and fs <= f0 + c * s * slope:
            return LineSearch(s, fs, n, True)
        if s * shrink < min_step:
            return LineSearch(s, fs, n, False)
        s *= shrink


def solve_backtracking(sk: Skeleton, pose: Pose | ArrayLike | None, target: ArrayLike, chain: Chain | None = None,
                       *, start: str | None = None, end: str | Sequence[str] | None = None,
                       method: str | Callable[..., Array] = "pinv", step: float = 1.0, shrink: float = 0.5,
                       c: float = 1e-4, min_step: float = 1e-8, tol: float = 1e-3, max_iter: int = 200,
                       limits: bool = False, record_poses: bool = False,
                       **params: Any) -> tuple[IKResult, Array]:
    """Solve IK like :func:`ikteach.solve`, but choose each iteration's step by backtracking.

    Each iteration: ``Δθ = rule(J, e)``; then :func:`backtracking` on ``f(s) = |t − x(θ + s Δθ)|``
    from ``s = step``. Stops when ``|e| < tol`` (``converged``), after ``max_iter`` iterations, or
    when no step ``≥ min_step`` decreases the error (``stalled``: ``Δθ`` is not a descent direction
    any more). Returns the :class:`ikteach.IKResult` and the accepted steps ``s_k`` (one per
    iteration). ``**params`` go to the rule (``pinv_tol=`` for the pseudoinverse tolerance).
    """
    t0 = time.perf_counter()
    ch = resolve_chain(sk, chain, start, end)
    theta = _as_pose(sk, pose)
    if isinstance(method, str):
        if method not in SOLVERS:
            raise ValueError(f"unknown method {method!r}; choose one of {', '.join(SOLVERS)}")
        rule, mname = SOLVERS[method], method
    else:
        rule, mname = method, getattr(method, "__name__", "custom")
    if "pinv_tol" in params:
        params["tol"] = params.pop("pinv_tol")
    kin = ChainKinematics(ch, theta)
    q = theta[ch.dof].copy()
    lo, hi = ch.lower, ch.upper
    if limits:
        q = np.clip(q, lo, hi)
    x, J = kin.evaluate(q)
    t = check_target(target, ch.n_effectors) if not ch.pinned else np.concatenate(
        [check_target(target, len(ch.ends)), x[len(ch.ends):]], axis=0)

    def err_at(qq: Array) -> float:
        xx, _ = kin.evaluate(qq, jac=False)
        return float(np.linalg.norm(t - xx))

    def moved(qq: Array, dq: Array, s: float) -> Array:
        qn = qq + s * dq
        return np.clip(qn, lo, hi) if limits else qn

    errs = [float(np.linalg.norm(t - x))]
    dnorms: list[float] = []
    steps: list[float] = []
    poses = [kin.full_theta(q)] if record_poses else None
    effs = [x.copy()] if record_poses else None
    reason, message = "max_iter", ""
    it = 0
    while True:
        if errs[-1] < tol:
            reason = "converged"
            break
        if it >= max_iter:
            break
        assert J is not None
        e = (t - x).reshape(-1)
        try:
            dq = np.asarray(rule(J, e, **params), dtype=float)
        except (SingularJacobianError, np.linalg.LinAlgError) as exc:
            reason, message = "singular", str(exc)
            break
        if not np.all(np.isfinite(dq)):
            reason, message = "numerical", "the solver returned NaN or inf"
            break
        f0 = errs[-1]
        slope = -float(e @ (J @ dq)) / f0
        if not slope < 0:
            reason, message = "stalled", "Δθ is not a descent direction for |e| (slope ≥ 0)"
            break
        ls = backtracking(lambda s: err_at(moved(q, dq, s)), f0, slope, step, shrink=shrink, c=c,  # noqa: B023
                          min_step=min_step)
        if not ls.accepted:
            reason, message = "stalled", f"no step ≥ {min_step:g} decreases the error"
            break
        q_new = moved(q, dq, ls.s)
        dnorms.append(float(np.linalg.norm(q_new - q)))
        steps.append(ls.s)
        q = q_new
        it += 1
        x, J = kin.evaluate(q)
        errs.append(float(np.linalg.norm(t - x)))
        if record_poses:
            poses.append(kin.full_theta(q))  # type: ignore[union-attr]
            effs.append(x.copy())  # type: ignore[union-attr]
    hist = IKHistory(np.array(errs), np.array(dnorms), None if poses is None else np.array(poses),
                     None if effs is None else np.array(effs))
    res = IKResult(Pose(sk, kin.full_theta(q)), reason == "converged", reason, it, errs[-1], hist, t, ch,
                   f"{mname} + backtracking", time.perf_counter() - t0, message or REASONS[reason])
    return res, np.array(steps)


def _effector_path(result: IKResult) -> Array:
    eff = result.history.effector
    if eff is None:
        raise ValueError("this result has no recorded end points: solve with record_poses=True")
    return np.asarray(eff, dtype=float)[:, 0, :]


def overshoot(result: IKResult) -> float:
    """How far the end point went *past* the target, at most (skeleton length units).

    With ``d_k = t − x_k``: ``max_k max(0, −d_{k+1} · d_k / |d_k|)``, the part of the next error
    that points back against the current one. Zero for a solve that only approaches the target.
    Needs ``record_poses=True``.
    """
    d = result.target[0] - _effector_path(result)
    if len(d) < 2:
        return 0.0
    n = np.linalg.norm(d[:-1], axis=1)
    ok = n > 0
    back = -np.einsum("ij,ij->i", d[1:][ok], d[:-1][ok]) / n[ok]
    return float(max(0.0, back.max())) if back.size else 0.0


def path_length(result: IKResult) -> float:
    """Length of the polyline the end point travelled over the iterations (length units)."""
    p = _effector_path(result)
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())


def predicted_iterations(e0: float, tol: float, step: float) -> float:
    """Iterations the linear model ``|e_k| = |1 − step|^k |e_0|`` needs to reach ``|e_k| < tol``.

    ``ceil(ln(e0 / tol) / −ln|1 − step|)``; ``inf`` when ``step ≥ 2`` or ``step ≤ 0`` (no
    convergence), ``1`` at ``step = 1``.
    """
    if e0 < tol:
        return 0.0
    r = abs(1.0 - step)
    if step <= 0 or r >= 1.0:
        return math.inf
    if r == 0.0:
        return 1.0
    return float(math.ceil(math.log(e0 / tol) / -math.log(r)))
