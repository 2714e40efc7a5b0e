"""Many targets for one chain at once: Levenberg–Marquardt / DLS vectorised over targets.

For every target ``n`` (one row of ``targets``) the same iteration as :func:`ikteach.solve`::

    e_n  = t_n − x(θ_n)
    Δθ_n = J_nᵀ (J_n J_nᵀ + d_n I)⁻¹ e_n,   d_n = ½|e_n|² + w̄  (lm, Sugihara 2011)
                                            d_n = μ ½|e_n|²    (lm_chan, Chan & Lawrence 1988)
                                            d_n = λ²           (dls, Wampler 1986)
    θ_n  ← θ_n + step · Δθ_n  (clipped to the joint limits when limits=True)

run as array code over all targets still iterating (the finished ones drop out). ``d_n`` is the
rule's own damping formula (:attr:`ikteach.ik.rules.Rule.damping`, evaluated on an array of
``|e_n|²``), the problem is checked by :mod:`ikteach.ik.problem`, and the stop rules are the
array form of :func:`ikteach.solve`'s (:meth:`ikteach.ik.stopping.StopRule.after_step_many`):
converged, max_iter, stalled, diverged, unreachable, limits, singular and numerical mean the same
for both. Each target keeps the best pose it saw (the last one when it converged).
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import ParameterError
from ..kinematics.chain import Chain
from ..model.skeleton import Pose, Skeleton
from .problem import IKProblem, ik_problem
from .registry import DEFAULT_METHOD, REGISTRY, Method, MethodSetting
from .rules import Rule
from .settings import PLAIN, Stepping, split
from .stopping import GO_ON, Reasons, StopRule, at_limit_many, improves_many

Array = NDArray[np.float64]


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


class _BatchTrace:
    """The batch's record. For the targets still iterating (all at the same iteration ``k``), kept
    compact: their rows ``act``, poses, best poses and errors, start errors, iterations since a
    new best, the last ``window + 1`` errors, reach gaps and targets; for every target, the
    outputs: pose, error, iterations and reason (written when it finishes)."""

    def __init__(self, Q: Array, err: Array, gap: Array, beyond: NDArray[np.bool_], Tf: Array, window: int) -> None:
        N = len(err)
        self.theta, self.error = Q.copy(), err.copy()
        self.iters = np.zeros(N, dtype=np.int64)
        self.reason = np.full(N, GO_ON, dtype="<U11")
        self.act = np.arange(N)
        self.Q, self.best_q, self.best, self.err0 = Q, Q.copy(), err.copy(), err.copy()
        self.since = np.zeros(N, dtype=np.int64)
        self.gap, self.beyond, self.Tf = np.array(gap), np.array(beyond), Tf
        self.window = window
        self.ring = np.full((window + 1, N), np.inf)
        self.ring[0] = err
        self.it = 0

    def record(self, Q: Array, err: Array) -> Array:
        """The next iteration reached ``Q`` with ``err`` (every active row); returns ``|e_{k−window}|``."""
        self.it += 1
        self.Q = Q
        better = improves_many(err, self.best)  # NaN is never better
        self.best[better] = err[better]
        self.best_q[better] = Q[better]
        self.since = np.where(better, 0, self.since + 1)
        self.ring[self.it % (self.window + 1)] = err
        if self.it < self.window:
            return np.full(len(err), np.inf)
        return np.asarray(self.ring[(self.it - self.window) % (self.window + 1)])

    def finish(self, why: NDArray[np.str_], err: Array) -> NDArray[np.bool_] | None:
        """Write out the rows that stop (``why != ""``; a converged row keeps its last pose) and drop
        them from the active ones; returns which active rows stay (``None``: all of them)."""
        done = why != GO_ON
        if not done.any():
            return None
        conv = why == "converged"
        self.best_q[conv], self.best[conv] = self.Q[conv], err[conv]
        rows = self.act[done]
        self.reason[rows], self.iters[rows] = why[done], self.it
        self.theta[rows], self.error[rows] = self.best_q[done], self.best[done]
        keep = ~done
        self.act, self.Q, self.best_q, self.best = self.act[keep], self.Q[keep], self.best_q[keep], self.best[keep]
        self.err0, self.since, self.gap = self.err0[keep], self.since[keep], self.gap[keep]
        self.beyond, self.Tf, self.ring = self.beyond[keep], self.Tf[keep], self.ring[:, keep]
        return np.asarray(keep)


def damped_steps(rule: Rule, params: dict[str, object], J: Array, e: Array, e2: Array) -> tuple[Array, Reasons | None]:
    """``Δθ_n = J_nᵀ (J_n J_nᵀ + d_n I)⁻¹ e_n`` for every row, ``d_n`` the rule's damping of
    ``|e_n|² = e2``; and, when some row cannot step (else ``None``), per row why: ``singular``
    (``J_n J_nᵀ + d_n I`` exactly singular, possible only with ``d_n = 0``), ``numerical``
    (``Δθ_n`` not finite) or :data:`~ikteach.ik.stopping.GO_ON` -- the reasons of
    :class:`ikteach.ik.step.JacobianStep`."""
    assert rule.damping is not None
    d = np.broadcast_to(np.asarray(rule.damping(e2, **params), dtype=float), e2.shape)
    A = np.matmul(J, J.transpose(0, 2, 1))
    A += d[:, None, None] * np.eye(A.shape[1])
    singular = np.zeros(len(e), dtype=bool)
    try:
        y = np.linalg.solve(A, e[:, :, None])
    except np.linalg.LinAlgError:  # some row exactly singular: solve row by row
        y = np.zeros(e[:, :, None].shape)
        for n in range(len(A)):
            try:
                y[n] = np.linalg.solve(A[n], e[n][:, None])
            except np.linalg.LinAlgError:
                singular[n] = True
    dq = np.matmul(J.transpose(0, 2, 1), y)[:, :, 0]
    if np.isfinite(dq).all() and not singular.any():
        return dq, None
    why = np.where(singular, "singular", np.where(np.isfinite(dq).all(axis=1), GO_ON, "numerical"))
    return dq, why


def iterate_many(problem: IKProblem, rule: Rule, params: dict[str, object], step: float,
                 stop: StopRule) -> _BatchTrace:
    """The batch loop: :func:`ikteach.ik.solve.iterate` on arrays, with the same stop rules."""
    kin, ch = problem.kinematics, problem.chain
    N, m = problem.target.shape[0], 3 * ch.n_effectors
    Q = np.repeat(problem.q0[None, :], N, axis=0)
    x, J = kin.evaluate_many(Q)
    assert J is not None
    Tf = problem.target.reshape(N, m)
    e = Tf - x.reshape(N, m)
    e2 = np.einsum("nm,nm->n", e, e)
    tr = _BatchTrace(Q, np.sqrt(e2), np.broadcast_to(problem.gap, (N,)), np.broadcast_to(problem.beyond, (N,)), Tf,
                     stop.window)
    keep = tr.finish(stop.at_start_many(tr.err0, tr.beyond), tr.err0)
    while tr.act.size:
        if keep is not None:
            e, e2, J = e[keep], e2[keep], J[keep]
        dq, why = damped_steps(rule, params, J, e, e2)
        if why is not None and (ok := tr.finish(why, np.sqrt(e2))) is not None:
            dq = dq[ok]
            if not tr.act.size:
                break
        Qa = tr.Q + step * dq
        if problem.limits:
            Qa = np.clip(Qa, ch.lower, ch.upper)
        dQ = Qa - tr.Q if problem.limits else step * dq
        x, J = kin.evaluate_many(Qa)
        assert J is not None
        e = tr.Tf - x.reshape(len(Qa), m)
        e2 = np.einsum("nm,nm->n", e, e)
        err = np.sqrt(e2)
        ago = tr.record(Qa, err)
        held = at_limit_many(Qa, ch.lower, ch.upper) if problem.limits else np.zeros(len(Qa), dtype=bool)
        why = stop.after_step_many(err, tr.it, ago, tr.gap, tr.beyond, tr.since, np.sqrt(np.einsum("nk,nk->n", dQ, dQ)),
                                   Qa, held, tr.err0)
        keep = tr.finish(why, err)
    return tr


def solve_batch(sk: Skeleton, pose: Pose | ArrayLike | None, targets: ArrayLike, chain: Chain | None = None, *,
                method: str | Method | MethodSetting = DEFAULT_METHOD, stop: StopRule | None = None,
                stepping: Stepping | None = None, limits: bool = False, **kw: object) -> BatchResult:
    """Solve IK for ``N`` targets ``(N, 3)`` (or ``(N, n_eff, 3)``) from the same start pose.

    ``method``: a damped method of the registry (:attr:`~ikteach.ik.registry.Method.damped`):
    ``"dls"`` (``lam²``, default ``lam = 0.1`` length units; the library's one default), ``"lm"``
    (Sugihara's damping ``½|e|² + wbar``, length²) or ``"lm_chan"`` (``mu · ½|e|²``, ``mu`` a pure
    number, default 1). ``stop``, ``limits`` and the flat keywords (``tol=``, ``max_iter=``,
    ``start=``/``end=``, the method's parameters) as :func:`ikteach.solve`, whose stop rules it
    shares; of the step settings only ``step`` applies. Returns a frozen :class:`BatchResult`; no
    NaN ever (a target whose step goes non-finite keeps its best pose, reason ``numerical``).
    """
    t0 = time.perf_counter()
    st = split(method, stop, stepping, kw, where="solve_batch")
    m = st.method.method
    if not m.damped:
        raise ParameterError(f"solve_batch runs the damped methods ({', '.join(batch_methods())}), not {m.name!r}")
    if dataclasses.replace(st.stepping, step=1.0) != PLAIN:
        raise ParameterError("solve_batch takes step= only; clamp_error, clamp_angle, line_search and jacobian "
                             "are settings of ikteach.solve")
    problem = ik_problem(sk, pose, targets, chain, limits=limits, batch=True, **st.chain_kw)
    assert m.rule is not None
    tr = iterate_many(problem, m.rule, st.method.params, float(st.stepping.step), st.stop)
    return BatchResult(tr.theta, tr.reason == "converged", tr.iters, tr.error, tr.reason, problem.target,
                       problem.chain, m.name, problem.theta, time.perf_counter() - t0)


def batch_methods() -> tuple[str, ...]:
    """The registered methods :func:`solve_batch` runs: those of the damped form ``Jᵀ (J Jᵀ + d I)⁻¹ e``."""
    return tuple(name for name, m in REGISTRY.items() if m.damped)
