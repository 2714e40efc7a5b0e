"""The trace of a running solve: the error and step of every iteration, the best pose seen.

After iteration ``k`` the trace holds ``|e_k|`` (skeleton length units), ``|Δθ_k|`` (what the
pose moved, radians), optionally the pose ``θ_k`` and the effector points ``x_k`` (for
animations) and the line search's accepted step ``s_k``, and the best pose so far: the one with
the lowest error, which a solve returns unless it converged (then the last one, within ``tol``).
Only finite errors enter the history, so a NaN/inf pose is never recorded or returned.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .stopping import improves

Array = NDArray[np.float64]


@dataclass(frozen=True)
class IKHistory:
    """Per-iteration record: ``error[k]`` is ``|e|`` before iteration ``k`` (``iterations + 1``
    values), ``dtheta_norm[k]`` is ``|step · Δθ|`` of iteration ``k``; ``poses`` ``(iterations + 1,
    sk.n_dof)`` when ``record_poses=True``, else ``None``; ``step[k]`` the step ``s`` that the line
    search accepted in iteration ``k`` (``θ ← θ + s Δθ``) with ``line_search=True``, else ``None``."""

    error: Array
    dtheta_norm: Array
    poses: Array | None = None
    effector: Array | None = None  # (iterations + 1, n_eff, 3) when record_poses
    step: Array | None = None      # (iterations,) accepted steps when line_search


class Trace:
    """The mutable record a solve writes as it goes (:meth:`history` freezes it).

    ``full_theta`` turns the chain DOF ``q`` into a full pose (for ``poses``); ``n_eff`` is the
    number of effectors (``x`` comes as ``3 · n_eff`` floats); ``error_ago`` is ``|e_{k−window}|``
    for the last iteration ``k`` (``inf`` while ``k < window``), for the *slow* stop test."""

    def __init__(self, q0: list[float], err0: float, x0: list[float], *, n_eff: int,
                 full_theta: Callable[[list[float]], Array] | None, steps: bool, window: int = 10) -> None:
        self.window = window
        self.error_ago = math.inf  # |e_{k−window}| for the last iteration k (inf while k < window)
        self.errors = [err0]
        self.moved: list[float] = []
        self.steps: list[float] | None = [] if steps else None
        self.full_theta = full_theta
        self.n_eff = n_eff
        self.poses = [full_theta(q0)] if full_theta is not None else None
        self.effectors = [np.reshape(x0, (n_eff, 3))] if full_theta is not None else None
        self.best_q, self.best_err = q0, err0
        self.since_best = 0
        self.iterations = 0

    def record(self, q: list[float], err: float, moved: float, x: list[float], s: float) -> None:
        """One iteration: the pose ``q`` it reached, its error, ``|Δθ|`` and the step ``s``."""
        self.iterations += 1
        self.moved.append(moved)
        if self.steps is not None:
            self.steps.append(s)
        if not math.isfinite(err):
            return
        self.errors.append(err)
        k = len(self.errors) - 1
        if k >= self.window:
            self.error_ago = self.errors[k - self.window]
        if self.poses is not None:
            self._record_pose(q, x)
        if improves(err, self.best_err):
            self.best_q, self.best_err, self.since_best = q, err, 0
        else:
            self.since_best += 1

    def _record_pose(self, q: list[float], x: list[float]) -> None:
        assert self.effectors is not None and self.full_theta is not None and self.poses is not None
        self.poses.append(self.full_theta(q))
        self.effectors.append(np.reshape(x, (self.n_eff, 3)))

    def converged_at(self, q: list[float], err: float) -> None:
        """A converged solve returns its last pose (within ``tol``), not the best one seen."""
        self.best_q, self.best_err = q, err

    def history(self) -> IKHistory:
        return IKHistory(np.array(self.errors), np.array(self.moved),
                         None if self.poses is None else np.array(self.poses),
                         None if self.effectors is None else np.array(self.effectors),
                         None if self.steps is None else np.array(self.steps))
