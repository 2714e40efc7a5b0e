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
from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..kinematics.chain import Chain
from ..model.skeleton import Pose, Skeleton
from .problem import IKProblem, ik_problem
from .registry import DEFAULT_METHOD, Method, MethodSetting
from .result import IKResult
from .settings import Stepping, make_step, split
from .step import Halt, Step
from .stopping import REASONS, Reason, Start, StopRule, held, stuck
from .trace import Trace

Array = NDArray[np.float64]
MethodChoice = str | Method | MethodSetting | Callable[..., Array]
"""What ``method=`` takes: a registered name, an entry, an entry with parameter values, or a function."""


def iterate(problem: IKProblem, step: Step, stop: StopRule, record_poses: bool = False,
            line_search: bool = False) -> tuple[Reason, str, int, Trace]:
    """Run the loop: ``(reason, message, iterations, trace)``."""
    kin, tl = problem.kinematics, problem.target.reshape(-1).tolist()
    bounds = (problem.chain.lower.tolist(), problem.chain.upper.tolist()) if problem.limits else None
    q, jac = problem.q0.tolist(), step.needs_jacobian
    x, J = kin.point_rows(q, jac=jac)
    e = [a - b for a, b in zip(tl, x, strict=True)]
    err = math.hypot(*e)
    trace = Trace(q, err, x, n_eff=problem.chain.n_effectors, steps=line_search,
                  full_theta=kin.full_theta if record_poses else None, window=stop.window)
    it, start = 0, Start(float(problem.gap), bool(problem.beyond), bounds, err)
    reason = stop.at_start(err, start.beyond)
    while reason is None:
        try:
            q, moved, s = step(q, e, err, J)
        except Halt as halt:
            if halt.reason is not None:
                return halt.reason, halt.message, it, trace
            why = stuck(start.beyond, held(q, bounds), err, start.err0)
            return why, halt.message if why == "stalled" else "", it, trace
        it += 1
        x, J = kin.point_rows(q, jac=jac)
        e = [a - b for a, b in zip(tl, x, strict=True)]
        err = math.hypot(*e)
        trace.record(q, err, moved, x, s)
        reason = stop.after_step(err, moved, q, trace, start)
    if reason == "numerical":
        return reason, "the pose became non-finite", it, trace
    if reason == "converged":
        trace.converged_at(q, err)
    return reason, "", it, trace


def solve(sk: Skeleton, pose: Pose | ArrayLike | None, target: ArrayLike, chain: Chain | None = None, *,
          method: MethodChoice = DEFAULT_METHOD, stop: StopRule | None = None, stepping: Stepping | None = None,
          limits: bool = False, record_poses: bool = False, **kw: object) -> IKResult:
    """Solve IK: move the chain's DOF so that its end point(s) reach ``target``.

    Each iteration takes the error :math:`e = t − x(θ)`, asks the method for :math:`Δθ(J, e)` and
    updates :math:`θ ← θ + s · Δθ` (``s = step``), until a stop rule ends it (:math:`|e| < tol`,
    ``max_iter``, …; :mod:`ikteach.ik.stopping`).

    Parameters
    ----------
    sk, pose : the skeleton and the start pose (``None``: rest pose).
    target : ``(3,)`` for one effector, ``(n_effectors, 3)`` for several; pinned bones are filled
        in from the start pose, so give targets for ``chain.ends`` only or for all effectors.
    chain : a :class:`Chain`, or give ``start=`` / ``end=`` (bone names) as keywords.
    method : a name in :data:`ikteach.METHODS` (default ``"dls"``, the one default of the library),
        a :class:`~ikteach.ik.registry.MethodSetting` (``ikteach.method("dls", lam=0.5)``), or your
        own function ``rule(J, e, **params)`` (its keywords pass unchecked).
    stop : the stop settings, a :class:`ikteach.Stop` (``tol`` length units, ``max_iter``,
        ``patience``, ``stall_tol`` radians, ``window``, ``progress_tol``), default ``Stop()``.
    stepping : the step settings of a Jacobian method, a :class:`ikteach.Stepping` (``step``,
        ``clamp_error`` length units, ``clamp_angle`` radians, ``line_search`` an ``Armijo`` or
        ``None``, ``jacobian`` your own ``J(sk, theta, chain)``), default ``Stepping()``.
    limits : keep every angle inside the ASF ``limits`` (clamp each iteration).
    record_poses : keep every iteration's pose (for animations).
    **kw : the same settings flat, for readability: the fields of ``Stop`` (``tol=1e-4``) and of
        ``Stepping`` (``step=0.5``; ``line_search=True`` with ``armijo=``, ``shrink=``,
        ``min_step=`` builds the ``Armijo``), ``start=``/``end=``, and the method's own parameters
        (``lam=`` of dls, ``wbar=`` of lm, ``mu=`` of lm_chan, ``pinv_tol=``, ``gamma_max=``,
        ``secondary=`` of pinv_nullspace: :data:`ikteach.REGISTRY` lists each with its unit and
        bounds). An unknown keyword, another method's parameter or a value out of its bounds is a
        :class:`~ikteach.errors.ParameterError` that says so.

    The stop settings: ``tol`` stops when ``|e| < tol``; ``patience`` after this many iterations
    without a new lowest error (``stalled``, or ``diverged`` when the error ends above where it
    started; ``None`` runs to ``max_iter``); ``stall_tol``: "the pose stopped changing",
    ``|Δθ| ≤ stall_tol · (1 + |θ|)``; ``window``, ``progress_tol``: for a target beyond the
    chain's reach, stop as ``unreachable`` once the error fell by less than ``progress_tol · |e|``
    over the last ``window`` iterations, or is within ``tol`` of the lower bound
    ``|t − p_0| − reach``; with ``limits=True`` the same test with a DOF at its limit stops as
    ``limits``. ``line_search``: each iteration's step by a backtracking (Armijo) search from
    ``s = step`` (Nocedal & Wright 2006, Alg. 3.1), accepting the first ``s`` with
    ``|e(θ + s Δθ)| ≤ |e| + armijo · s · g``, ``g = −eᵀ J Δθ / |e|``; the accepted steps are in
    ``history.step``.

    Returns
    -------
    IKResult
        Its ``pose`` is the best pose seen and ``reason`` (a :data:`ikteach.Reason`) one of
        ``converged``, ``max_iter``, ``stalled``, ``diverged``, ``unreachable``, ``limits``,
        ``singular``, ``numerical`` (:mod:`ikteach.ik.stopping` defines each).
    """
    t0 = time.perf_counter()
    st = split(method, stop, stepping, kw)
    problem = ik_problem(sk, pose, target, chain, limits=limits, **st.chain_kw)
    mover = make_step(problem, st.method, st.stepping)
    reason, message, it, trace = iterate(problem, mover, st.stop, record_poses, st.stepping.line_search is not None)
    theta = problem.theta.copy()  # the start pose with the chain DOF of the best pose found
    theta[problem.chain.dof] = trace.best_q
    best = Pose(sk, theta)
    return IKResult(best, reason == "converged", reason, it, float(trace.best_err), trace.history(), problem.target,
                    problem.chain, mover.name, time.perf_counter() - t0, message or REASONS[reason])
