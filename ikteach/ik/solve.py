"""The iterative IK driver ``solve(...)``: a problem, a step, a stop rule and a trace, in one loop.

Each iteration (Buss 2004, §4)::

    e  = t − x(θ)                      (stacked over effectors)
    θ  ← step(θ, e, J(θ))              (a Jacobian rule's Δθ, sized and clipped; a CCD sweep; FABRIK)

until a stop rule ends it. The parts, each in its own module of :mod:`ikteach.ik`:

* :mod:`~ikteach.ik.problem` — the chain, the start pose, the target(s), the limits, checked once;
* :mod:`~ikteach.ik.step` — the move (:mod:`~ikteach.ik.rules` for ``Δθ``, :mod:`~ikteach.ik.ccd`,
  :mod:`~ikteach.ik.fabrik`, :mod:`~ikteach.ik.linesearch`);
* :mod:`~ikteach.ik.stopping` — converged, max_iter, stalled, diverged, unreachable, limits,
  singular, numerical: the one definition, shared with :func:`ikteach.solve_batch`;
* :mod:`~ikteach.ik.trace` — the history and the best pose (a NaN/inf pose is never returned).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..kinematics.chain import Chain
from ..model.skeleton import Pose, Skeleton
from .linesearch import Armijo
from .problem import IKProblem, ik_problem
from .result import IKResult
from .step import Halt, JacobianFn, Step, make_step
from .stopping import REASONS, Reason, StopRule, held, stop_rule, stuck
from .trace import Trace

Array = NDArray[np.float64]


def iterate(problem: IKProblem, step: Step, stop: StopRule, record_poses: bool = False,
            line_search: bool = False) -> tuple[Reason, str, int, Trace]:
    """Run the loop: ``(reason, message, iterations, trace)``."""
    kin, tl, gap, beyond = problem.kinematics, problem.target.reshape(-1).tolist(), float(problem.gap), \
        bool(problem.beyond)
    bounds = (problem.chain.lower.tolist(), problem.chain.upper.tolist()) if problem.limits else None
    q, jac = problem.q0.tolist(), step.needs_jacobian
    x, J = kin.point_rows(q, jac=jac)
    e = [a - b for a, b in zip(tl, x, strict=True)]
    err = math.hypot(*e)
    trace = Trace(q, err, x, n_eff=problem.chain.n_effectors, steps=line_search,
                  full_theta=kin.full_theta if record_poses else None, window=stop.window)
    it, err0 = 0, err
    reason = stop.at_start(err, beyond)
    while reason is None:
        try:
            q, moved, s = step(q, e, err, J)
        except Halt as halt:
            if halt.reason is not None:
                return halt.reason, halt.message, it, trace
            why = stuck(beyond, held(q, bounds), err, err0)
            return why, halt.message if why == "stalled" else "", it, trace
        it += 1
        x, J = kin.point_rows(q, jac=jac)
        e = [a - b for a, b in zip(tl, x, strict=True)]
        err = math.hypot(*e)
        trace.record(q, err, moved, x, s)
        reason = stop.after_step(err, it, trace.error_ago, gap, beyond, trace.since_best, moved, q, bounds, err0)
    if reason == "numerical":
        return reason, "the pose became non-finite", it, trace
    if reason == "converged":
        trace.converged_at(q, err)
    return reason, "", it, trace


def solve(sk: Skeleton, pose: Pose | ArrayLike | None, target: ArrayLike, chain: Chain | None = None, *,
          start: str | None = None, end: str | Sequence[str] | None = None,
          method: str | Callable[..., Array] = "dls", step: float = 1.0, tol: float = 1e-3,
          max_iter: int = 200, lam: float | None = None, clamp_error: float | None = None,
          clamp_angle: float | None = None, limits: bool = False, record_poses: bool = False,
          secondary: Callable[[Array], Array] | None = None, jacobian: JacobianFn | None = None,
          stall_tol: float = 1e-12, patience: int | None = 20, window: int = 10,
          progress_tol: float = 1e-4, line_search: bool | str = False, armijo: float = 1e-4,
          shrink: float = 0.5, min_step: float = 1e-8, **params: object) -> IKResult:
    """Solve IK: move the chain's DOF so that its end point(s) reach ``target``.

    Each iteration takes the error :math:`e = t − x(θ)`, asks the rule for :math:`Δθ(J, e)` and
    updates :math:`θ ← θ + s · Δθ` (``s = step``), until :math:`|e| < tol` or ``max_iter``.

    Parameters
    ----------
    sk, pose : the skeleton and the start pose (``None``: rest pose).
    target : ``(3,)`` for one effector, ``(n_effectors, 3)`` for several; pinned bones are filled
        in from the start pose, so give targets for ``chain.ends`` only or for all effectors.
    chain : a :class:`Chain`, or give ``start=`` / ``end=``.
    method : a name in :data:`ikteach.SOLVERS`, ``"ccd"`` or ``"fabrik"``, or a function
        ``rule(J, e, **params)``.
    step : the factor on Δθ (dimensionless). tol : stop when ``|e| < tol`` (length units).
    lam : damping λ for ``dls``/``dls_svd`` (length units; default 0.1) and ``lm_chan`` (default 1).
    clamp_error : Buss's clamp, ``e ← e · min(1, D_max/|e|)``. clamp_angle : max ``|Δθ_k|`` (rad).
    limits : keep every angle inside the ASF ``limits`` (clamp each iteration).
    record_poses : keep every iteration's pose (for animations).
    secondary : ``φ(θ_chain) → Δθ`` wish for ``pinv_nullspace`` (projected into the null space).
    jacobian : your own ``J(sk, theta, chain)`` in place of the analytic one (for experiments).
    stall_tol : "the pose stopped changing": ``|Δθ| ≤ stall_tol · (1 + |θ|)`` (radians).
    patience : stop after this many iterations without a new lowest error (``stalled``, or
        ``diverged`` when the error ends above where it started); ``None`` runs to ``max_iter``, so
        an oscillating or diverging step size shows in full in the history.
    window, progress_tol : for a target beyond the chain's reach (farther than ``chain.reach``
        from its first pivot): stop as ``unreachable`` once the error fell by less than
        ``progress_tol · |e|`` over the last ``window`` iterations, or is within ``tol`` of the
        lower bound ``|t − p_0| − reach`` (the chain stretched out, pointing at the target). With
        ``limits=True``, the same test with a DOF at its limit stops as ``limits``.
    line_search : ``True`` or ``"backtracking"``: choose each iteration's step by a backtracking
        (Armijo) line search instead of taking ``step`` as it is (Nocedal & Wright 2006, Alg. 3.1;
        :func:`ikteach.ik.linesearch.backtracking`). From ``s = step`` (shortened so that
        ``max |s Δθ_k| ≤ clamp_angle``) it tries ``s, shrink·s, shrink²·s, …`` and accepts the
        first with ``|e(θ + s Δθ)| ≤ |e| + armijo · s · g``, ``g = −eᵀ J Δθ / |e|`` (the slope
        of ``|e|`` along Δθ), so every iteration lowers the error. No step ``≥ min_step`` that
        does, or ``g ≥ 0`` (Δθ not a descent direction), ends the solve (``stalled``, or
        ``unreachable``/``limits``). The accepted steps are in ``history.step``.
    **params : passed to the rule (``tol`` is reserved for the driver; use ``pinv_tol=``).

    Returns
    -------
    IKResult
        Its ``pose`` is the best pose seen and ``reason`` (a :data:`ikteach.Reason`) one of
        ``converged``, ``max_iter``, ``stalled``, ``diverged``, ``unreachable``, ``limits``,
        ``singular``, ``numerical`` (:mod:`ikteach.ik.stopping` defines each).
    """
    t0 = time.perf_counter()
    problem = ik_problem(sk, pose, target, chain, start=start, end=end, limits=limits)
    mover = make_step(problem, method, step=step, lam=lam, clamp_error=clamp_error, clamp_angle=clamp_angle,
                      secondary=secondary, jacobian=jacobian, line_search=line_search,
                      search=Armijo(armijo, shrink, min_step) if line_search else None, params=params)
    stop = stop_rule(tol, max_iter, stall_tol, patience, window, progress_tol)
    reason, message, it, trace = iterate(problem, mover, stop, record_poses, bool(line_search))
    theta = problem.theta.copy()  # the start pose with the chain DOF of the best pose found
    theta[problem.chain.dof] = trace.best_q
    best = Pose(sk, theta)
    return IKResult(best, reason == "converged", reason, it, float(trace.best_err), trace.history(), problem.target,
                    problem.chain, mover.name, time.perf_counter() - t0, message or REASONS[reason])
