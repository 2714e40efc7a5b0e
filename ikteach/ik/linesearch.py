"""Step size: a backtracking line search and the numbers that describe a step-size experiment.

The driver :func:`ikteach.solve` takes a fixed ``step``: ``θ ← θ + step · Δθ``. Near the solution
the error of the pseudoinverse update obeys the linear model ``e_{k+1} ≈ (1 − step) e_k``, so a
fixed step converges for ``0 < step < 2`` and is fastest at ``step = 1`` (Gauss–Newton); far from
the solution the model is only approximate and large steps overshoot. A backtracking line search
(Nocedal & Wright, *Numerical Optimization*, 2nd ed. 2006, Algorithm 3.1) tries a step ``s`` and
halves it until the error has dropped enough (the Armijo condition)::

    |e(θ + s Δθ)| ≤ |e(θ)| + c · s · g,    g = −eᵀ (J Δθ) / |e|   (the slope of |e| along Δθ at s = 0)

so every accepted iteration decreases the error, whatever step it started from. The driver runs
it with ``ikteach.solve(..., line_search=True)`` (its accepted steps in ``result.history.step``).

Lengths in skeleton units, angles in radians, ``step`` / ``s`` dimensionless.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

if TYPE_CHECKING:
    from ..kinematics.chain import Chain
    from ..model.skeleton import Pose, Skeleton
    from .solve import IKResult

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
                       *, method: str | Callable[..., Array] = "pinv", step: float = 1.0, shrink: float = 0.5,
                       c: float = 1e-4, min_step: float = 1e-8, **kw: Any) -> tuple[IKResult, Array]:
    """``ikteach.solve(..., line_search=True)``, returning the result and its accepted steps.

    Kept for older code: the line search lives in :func:`ikteach.solve` (``line_search=True``,
    ``armijo=c``, ``shrink=``, ``min_step=``; the steps are in ``result.history.step``).
    """
    from .solve import solve  # the driver imports backtracking from here

    res = solve(sk, pose, target, chain, method=method, step=step, line_search=True, armijo=c, shrink=shrink,
                min_step=min_step, **kw)
    assert res.history.step is not None
    return res, res.history.step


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
