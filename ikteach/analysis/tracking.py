"""Following a moving target with a fixed number of IK iterations per frame.

:func:`track` is the real-time setting of Buss 2004, §6: each frame starts from the last frame's
pose and gets at most ``iterations`` iterations, so what it shows is what a real-time loop shows
(the last iterate, not the best one). Per frame it records the error left ``|t_f − x_f|``
(length units), the joint motion ``|q_f − q_{f−1}|`` (radians) and the conditioning of ``J``;
the jitter is the RMS of the second difference ``|q_{f+1} − 2 q_f + q_{f−1}|`` (radians per
frame²).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..ik.result import IKResult
from ..ik.solve import solve
from ..kinematics.chain import Chain
from ..kinematics.jacobian import jacobian
from ..model.skeleton import Pose, Skeleton, theta_of
from .conditioning import condition_number, manipulability

Array = NDArray[np.float64]


@dataclass(frozen=True)
class TrackResult:
    """A target followed frame by frame.

    ``theta`` ``(frames, sk.n_dof)`` is the pose after each frame's iterations, ``error``
    ``(frames,)`` the distance ``|t_f − x_f|`` left (length units), ``dtheta`` ``(frames,)`` the
    joint motion ``|q_f − q_{f−1}|`` per frame (radians), ``cond`` and ``manip`` the condition
    number and manipulability of ``J`` at each frame's pose, ``jitter`` the RMS of the second
    difference ``|q_{f+1} − 2 q_f + q_{f−1}|`` (radians per frame², 0 for a steady motion).
    """

    theta: Array
    error: Array
    dtheta: Array
    cond: Array
    manip: Array
    results: tuple[IKResult, ...]

    @property
    def mean_error(self) -> float:
        return float(np.mean(self.error))

    @property
    def jitter(self) -> float:
        chain = self.results[0].chain
        q = self.theta[:, chain.dof]
        if len(q) < 3:
            return 0.0
        acc = q[2:] - 2 * q[1:-1] + q[:-2]
        return float(np.sqrt(np.mean(np.sum(acc * acc, axis=1))))

    @property
    def max_dtheta(self) -> float:
        return float(np.max(self.dtheta)) if self.dtheta.size else 0.0


def track(sk: Skeleton, pose: Pose | ArrayLike, chain: Chain, targets: ArrayLike, *,
          method: str | Callable[..., Array] = "dls", iterations: int = 1, **solve_kw: object) -> TrackResult:
    """Follow ``targets`` ``(frames, 3)`` (or ``(frames, n_ends, 3)``), warm-starting each frame
    from the last, with at most ``iterations`` IK iterations per frame (``solve_kw`` go to
    :func:`ikteach.solve`, e.g. ``lam=``, ``step=``, ``tol=``)."""
    th = np.array(theta_of(sk, pose), dtype=float)
    T = np.asarray(targets, dtype=float)
    run: Callable[..., IKResult] = solve  # solve_kw go to solve unchanged (it checks them)
    solve_kw.setdefault("tol", 1e-12)
    out, errs, dth, cond, manip, res = [], [], [], [], [], []
    prev = th[chain.dof].copy()
    for t in T:
        r = run(sk, th, t, chain=chain, method=method, max_iter=iterations, record_poses=True, **solve_kw)
        # keep the last iterate (not the best one seen) so the motion is what a real-time loop shows
        assert r.history.poses is not None
        th = np.array(r.history.poses[-1])
        J = jacobian(sk, th, chain)
        out.append(th)
        errs.append(float(r.history.error[-1]))
        dth.append(float(np.linalg.norm(th[chain.dof] - prev)))
        prev = th[chain.dof].copy()
        cond.append(condition_number(J))
        manip.append(manipulability(J))
        res.append(r)
    return TrackResult(np.array(out), np.array(errs), np.array(dth), np.array(cond), np.array(manip), tuple(res))
