"""Many targets for one chain at once: Levenberg–Marquardt / DLS vectorised over targets.

For every target ``n`` (one row of ``targets``) the same iteration as :func:`ikteach.solve`::

    e_n  = t_n − x(θ_n)
    Δθ_n = J_nᵀ (J_n J_nᵀ + d_n I)⁻¹ e_n,   d_n = ½|e_n|² + w̄  (lm, Sugihara 2011)
                                            d_n = λ ½|e_n|²    (lm_chan, Chan & Lawrence 1988)
                                            d_n = λ²           (dls, Wampler 1986)
    θ_n  ← θ_n + step · Δθ_n  (clipped to the joint limits when limits=True)

run as array code over all targets still iterating (the converged ones drop out). The stop rules
are :func:`ikteach.solve`'s: ``converged`` when ``|e_n| < tol``; for a target beyond the chain's
reach ``unreachable`` once the error fell by less than ``progress_tol · |e_n|`` over ``window``
iterations (or reached the bound ``|t − p_0| − reach``); ``stalled`` after ``patience``
iterations without a new best; else ``max_iter``. Each target keeps the best pose it saw.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..kinematics.chain import Chain
from ..kinematics.kernel import ChainKinematics
from ..model.skeleton import Pose, Skeleton
from .solve import _as_pose, resolve_chain

Array = NDArray[np.float64]
BATCH_METHODS = ("lm", "lm_chan", "dls")


@dataclass(frozen=True)
class BatchResult:
    """The outcome of :func:`solve_batch`, one row per target.

    ``theta`` ``(N, chain.n_dof)`` chain DOF values (radians / length units), ``success``,
    ``iterations``, ``error`` (``|e|`` of the returned pose, length units) and ``reason`` (as in
    :class:`ikteach.IKResult`) per target; ``target`` ``(N, n_eff, 3)``; ``base`` the full start
    pose the chain DOF are inserted into."""

    theta: Array
    success: NDArray[np.bool_]
    iterations: NDArray[np.int64]
    error: Array
    reason: NDArray[np.str_]
    target: Array
    chain: Chain
    method: str
    base: Array
    seconds: float = 0.0

    def __len__(self) -> int:
        return int(self.theta.shape[0])

    @property
    def success_rate(self) -> float:
        return float(np.mean(self.success)) if len(self) else 1.0

    def full_theta(self) -> Array:
        """``(N, sk.n_dof)``: the start pose with each target's chain DOF."""
        th = np.repeat(self.base[None, :], len(self), axis=0)
        th[:, self.chain.dof] = self.theta
        return th

    def pose(self, i: int) -> Pose:
        """The pose found for target ``i``."""
        th = self.base.copy()
        th[self.chain.dof] = self.theta[i]
        return Pose(self.chain.skeleton, th)

    def __repr__(self) -> str:
        return (f"BatchResult({len(self)} targets, {100 * self.success_rate:.1f} % converged, method "
                f"{self.method!r}, median {np.median(self.iterations) if len(self) else 0:g} iterations)")


def _check_targets(targets: ArrayLike, n_eff: int) -> Array:
    try:
        T = np.array(targets, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"targets must be numbers, shape (N, 3) or (N, {n_eff}, 3)") from None
    if T.ndim == 2 and T.shape[1] == 3 and n_eff == 1:
        T = T[:, None, :]
    if T.ndim != 3 or T.shape[1:] != (n_eff, 3):
        raise ValueError(f"targets must have shape (N, 3) for one effector or (N, {n_eff}, 3); got {T.shape}")
    bad = ~np.isfinite(T).all(axis=(1, 2))
    if bad.any():
        raise ValueError(f"targets must be finite: {int(bad.sum())} row(s) contain NaN or inf "
                         f"(first: row {int(np.argmax(bad))})")
    return T


def solve_batch(sk: Skeleton, pose: Pose | ArrayLike | None, targets: ArrayLike, chain: Chain | None = None, *,
                start: str | None = None, end: str | Sequence[str] | None = None, method: str = "lm",
                step: float = 1.0, tol: float = 1e-3, max_iter: int = 200, lam: float | None = None,
                wbar: float = 1e-3, limits: bool = False, window: int = 10, progress_tol: float = 1e-4,
                patience: int | None = 20) -> BatchResult:
    """Solve IK for ``N`` targets ``(N, 3)`` (or ``(N, n_eff, 3)``) from the same start pose.

    ``method``: ``"lm"`` (Sugihara's damping ``½|e|² + wbar``, length²), ``"lm_chan"``
    (``lam · ½|e|²``, default ``lam = 1``) or ``"dls"`` (``lam²``, default ``lam = 0.1`` length
    units). Other parameters as :func:`ikteach.solve`. Returns a frozen :class:`BatchResult`; no
    NaN ever (a target whose step goes non-finite keeps its best pose, reason ``numerical``).
    """
    t0 = time.perf_counter()
    if method not in BATCH_METHODS:
        raise ValueError(f"unknown batch method {method!r}; choose one of {', '.join(BATCH_METHODS)}")
    for name, v in (("step", step), ("tol", tol)):
        if not (isinstance(v, (int, float)) and np.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be a positive finite number, got {v!r}")
    ch = resolve_chain(sk, chain, start, end)
    base = _as_pose(sk, pose)
    kin = ChainKinematics(ch, base)
    T = _check_targets(targets, ch.n_effectors)
    N, m = T.shape[0], 3 * ch.n_effectors
    Tf = T.reshape(N, m)
    lam = (1.0 if method == "lm_chan" else 0.1) if lam is None else float(lam)
    lo, hi = ch.lower, ch.upper
    q0 = base[ch.dof].copy()
    if limits:
        q0 = np.clip(q0, lo, hi)
    Q = np.repeat(q0[None, :], N, axis=0)
    best_q = Q.copy()
    best = np.full(N, np.inf)
    iters = np.zeros(N, dtype=np.int64)
    reason = np.full(N, "max_iter", dtype="<U11")
    since = np.zeros(N, dtype=np.int64)
    gap = np.full(N, -np.inf)
    if not ch.root_translation:
        gap = np.linalg.norm(T[:, 0, :] - kin.pivot(ch.first_pivot), axis=1) - ch.reach
    beyond = gap > ch.reach * 1e-9
    ring = np.full((window + 1, N), np.inf)  # the last window+1 errors of each target

    act = np.arange(N)
    x, J = kin.evaluate_many(Q) if N else (np.zeros((0, ch.n_effectors, 3)), np.zeros((0, m, ch.n_dof)))
    eye = np.eye(m)
    it = 0
    while act.size:
        e = Tf[act] - x.reshape(len(act), m)
        err = np.sqrt(np.einsum("nm,nm->n", e, e))
        finite = np.isfinite(err)
        improved = finite & (err < best[act] * (1 - 1e-9) - 1e-15)
        best[act[improved]] = err[improved]
        best_q[act[improved]] = Q[act[improved]]
        since[act] = np.where(improved, 0, since[act] + 1)
        ring[it % (window + 1), act] = err
        done = np.zeros(len(act), dtype=bool)
        conv = finite & (err < tol)
        reason[act[conv]] = "converged"
        done |= conv
        num = ~finite
        reason[act[num]] = "numerical"
        done |= num
        if it >= window:
            old = ring[(it - window) % (window + 1), act]
            settled = beyond[act] & ((err - gap[act] < tol) | (old - err <= progress_tol * err)) & ~done
            reason[act[settled]] = "unreachable"
            done |= settled
            if limits:
                at = ((Q[act] <= lo + 1e-12) | (Q[act] >= hi - 1e-12)).any(axis=1)
                held = at & (old - err <= progress_tol * err) & ~done
                reason[act[held]] = "limits"
                done |= held
        if patience is not None:
            st = (since[act] >= patience) & ~done
            reason[act[st]] = np.where(beyond[act[st]], "unreachable", "stalled")
            done |= st
        if it >= max_iter:
            left = ~done
            reason[act[left & beyond[act]]] = "unreachable"
            done |= left
        if done.any():
            keep = ~done
            act, e, err, x, J = act[keep], e[keep], err[keep], x[keep], J[keep]
            if not act.size:
                break
        # Δθ = Jᵀ (J Jᵀ + d I)⁻¹ e, all active targets at once
        E = 0.5 * err * err
        d = E + wbar if method == "lm" else (lam * E if method == "lm_chan" else np.full(len(act), lam * lam))
        A = np.matmul(J, J.transpose(0, 2, 1)) + d[:, None, None] * eye
        y = np.linalg.solve(A, e[:, :, None])
        dq = np.matmul(J.transpose(0, 2, 1), y)[:, :, 0]
        Qa = Q[act] + step * dq
        if limits:
            Qa = np.clip(Qa, lo, hi)
        Q[act] = Qa
        iters[act] += 1
        it += 1
        x, J = kin.evaluate_many(Qa)
    conv = reason == "converged"
    # a converged target returns its last pose (which is within tol); the others their best
    err_out = np.where(np.isfinite(best), best, np.inf)
    return BatchResult(best_q, conv, iters, err_out, reason, T, ch, method, base, time.perf_counter() - t0)
