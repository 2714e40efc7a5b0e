"""The numbers that describe a step-size experiment: overshoot, path length, predicted iterations.

With a fixed ``step`` the pseudoinverse update near the solution follows the linear model
``|e_k| = |1 − step|^k |e_0|`` (:func:`predicted_iterations`); far from it large steps overshoot
(:func:`overshoot`) and the end point travels a longer way (:func:`path_length`).
:func:`solve_backtracking` is the solve with a line search instead (:mod:`ikteach.ik.linesearch`).
Lengths in skeleton units, ``step`` dimensionless.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import ParameterError
from ..kinematics.chain import Chain
from ..model.skeleton import Pose, Skeleton
from .result import IKResult
from .solve import solve

Array = NDArray[np.float64]


def solve_backtracking(sk: Skeleton, pose: Pose | ArrayLike | None, target: ArrayLike, chain: Chain | None = None,
                       *, method: str | Callable[..., Array] = "pinv", step: float = 1.0, shrink: float = 0.5,
                       c: float = 1e-4, min_step: float = 1e-8, **kw: object) -> tuple[IKResult, Array]:
    """``ikteach.solve(..., line_search=True)``, returning the result and its accepted steps.

    Kept for older code: the line search lives in :func:`ikteach.solve` (``line_search=True``,
    ``armijo=c``, ``shrink=``, ``min_step=``; the steps are in ``result.history.step``).
    """
    forward: Callable[..., IKResult] = solve  # the other keywords go to solve unchanged (it checks them)
    res = forward(sk, pose, target, chain, method=method, step=step, line_search=True, armijo=c, shrink=shrink,
                  min_step=min_step, **kw)
    assert res.history.step is not None
    return res, res.history.step


def _effector_path(result: IKResult) -> Array:
    eff = result.history.effector
    if eff is None:
        raise ParameterError("this result has no recorded end points: solve with record_poses=True")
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
