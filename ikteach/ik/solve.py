"""The iterative IK driver: ``solve(...)`` and its frozen result record.

Each iteration (Buss 2004, §4)::

    e  = t − x(θ)                      (stacked over effectors; clamped to |e| ≤ clamp_error)
    Δθ = rule(J(θ), e, **params)       (a rule from SOLVERS, or your own function)
    Δθ ← step · Δθ                     (then scaled so max |Δθ_k| ≤ clamp_angle, radians)
    θ  ← clip(θ + Δθ, lower, upper)    (joint limits from the ASF, when limits=True)

or, with ``line_search=True``, ``θ ← clip(θ + s Δθ)`` with the step ``s ≤ step`` that a
backtracking (Armijo) line search accepts (every iteration lowers ``|e|``).

It stops when ``|e| < tol`` (converged), when nothing moves any more (stalled; ``limits`` when
the joint limits hold it; ``unreachable`` when the target lies beyond the chain's reach), when
the solver's formula does not exist (``singular``) or returns non-finite numbers (``numerical``),
or after ``max_iter`` iterations. The returned pose is the best one seen (lowest error); a
NaN/inf pose is never returned.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from operator import mul
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..kinematics.chain import Chain
from ..kinematics.kernel import ChainKinematics
from ..model.skeleton import Pose, Skeleton
from .linesearch import backtracking
from .rules import DAMPING, SOLVERS, SingularJacobianError, damped_step3

Array = NDArray[np.float64]

REASONS = {
    "converged": "the end point is within tol of the target",
    "max_iter": "stopped after max_iter iterations without reaching tol",
    "stalled": "the pose stopped changing before reaching tol (a local minimum or too small a step)",
    "diverged": "the error grew and did not come back down (the step is too large for this method?)",
    "unreachable": "the target is beyond the chain's reach; the pose found is the closest one",
    "limits": "the joint limits hold the chain away from the target",
    "singular": "the solver's formula does not exist at this Jacobian",
    "numerical": "the solver returned a non-finite Δθ; the last finite pose is returned",
}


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


@dataclass(frozen=True)
class IKResult:
    """The outcome of :func:`solve`; says honestly whether it succeeded and why not."""

    pose: Pose
    success: bool
    reason: str
    iterations: int
    error: float
    history: IKHistory
    target: Array
    chain: Chain
    method: str
    seconds: float = 0.0
    message: str = field(default="")

    @property
    def theta(self) -> Array:
        return self.pose.theta

    def __repr__(self) -> str:
        return (f"IKResult({'success' if self.success else 'failure'}: {self.reason}, "
                f"{self.iterations} iterations, |e| = {self.error:.3g}, method {self.method!r})")


def check_target(target: ArrayLike, n_eff: int) -> Array:
    """The target(s) as ``(n_eff, 3)`` floats, or a ``ValueError`` saying what is wrong."""
    try:
        t = np.array(target, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"target must be numbers (x, y, z), got {target!r}") from None
    if t.shape == (3,) and n_eff == 1:
        t = t[None, :]
    if t.shape != (n_eff, 3):
        raise ValueError(f"target must have shape ({n_eff}, 3) for {n_eff} effector(s), got {t.shape}")
    if not np.isfinite(t).all():
        raise ValueError(f"target must be finite (no NaN or inf), got {target!r}")
    return t


def _as_pose(sk: Skeleton, pose: Pose | ArrayLike | None) -> Array:
    if pose is None:
        return np.zeros(sk.n_dof)
    th = pose.theta if isinstance(pose, Pose) else np.asarray(pose, dtype=float)
    if th.shape != (sk.n_dof,):
        raise ValueError(f"pose has shape {th.shape}; this skeleton has {sk.n_dof} DOF")
    if not np.isfinite(th).all():
        raise ValueError("the start pose contains NaN or inf")
    return np.array(th, dtype=float)


def resolve_chain(sk: Skeleton, chain: Chain | None, start: str | None, end: str | Sequence[str] | None,
                  **kw: Any) -> Chain:
    if chain is not None:
        if chain.skeleton is not sk:
            raise ValueError("the chain was built for another skeleton")
        return chain
    return Chain(sk, start=start, end=end, **kw)


def _ccd_sweep(kin: ChainKinematics, q: Array, target: Array, lo: Array, hi: Array, limits: bool) -> Array:
    """One CCD sweep (Wang & Chen 1991; Buss 2004, §6): each DOF from the end of the chain to its
    start is set exactly to the angle (about its world axis ``a``, through its pivot ``p``) that
    brings the effectors closest to their targets::

        δ = atan2(Σ_l a·(r_e × r_t), Σ_l r_e⊥·r_t⊥),   r_e = x_l − p,  r_t = t_l − p

    (``⊥``: the part perpendicular to ``a``); a translation DOF moves by the mean error along its
    axis."""
    q = q.copy()
    drives = kin._prog.drives_of
    for c in reversed(range(kin.n_dof)):
        xs, axes, taxes, P = kin.frames(q)
        hit = [(s, a) for cc, s, a, _ in axes if cc == c]
        if hit:
            s, a_t = hit[0]
            a = np.array(a_t)
            p = np.array(P[s])
            num = den = 0.0
            for l, (xl, tl) in enumerate(zip(xs, target, strict=True)):
                if l not in drives[s]:
                    continue
                re = np.array(xl) - p
                rt = tl - p
                re = re - (re @ a) * a
                rt = rt - (rt @ a) * a
                num += float(a @ np.cross(re, rt))
                den += float(re @ rt)
            delta = math.atan2(num, den)
        else:
            s, a_t = next((s, a) for cc, s, a in taxes if cc == c)
            a = np.array(a_t)
            ls = [l for l in range(len(xs)) if l in drives[s]]
            delta = float(np.mean([(target[l] - np.array(xs[l])) @ a for l in ls])) if ls else 0.0
        q[c] += delta
        if limits:
            q[c] = min(max(q[c], lo[c]), hi[c])
    return q


def _rule_of(method: str | Callable[..., Array]) -> tuple[Callable[..., Array] | None, str]:
    """The Δθ rule and its name for ``method=`` (``None`` for CCD)."""
    if isinstance(method, str):
        if method != "ccd" and method not in SOLVERS:
            raise ValueError(f"unknown method {method!r}; choose one of {', '.join([*SOLVERS, 'ccd'])}")
        return SOLVERS.get(method), method
    if callable(method):
        return method, getattr(method, "__name__", "custom")
    raise ValueError(f"method must be a name or a function, got {method!r}")


def _delta_theta(rule: Callable[..., Array], damping: Callable[..., float] | None, J: Any, e: list[float],
                 q: list[float], params: dict[str, Any], secondary: Callable[[Array], Array] | None) -> list[float]:
    """``Δθ = rule(J, e, **params)`` as a list of floats.

    For the damped rules ``Δθ = Jᵀ (J Jᵀ + d I)⁻¹ e`` of one effector (``damping`` gives ``d``)
    the 3×3 solve runs on floats (:func:`ikteach.solvers.damped_step3`); every other rule gets
    NumPy arrays ``J`` ``(m, n)`` and ``e`` ``(m,)``, and ``phi = secondary(θ_chain)`` when given.
    """
    if damping is not None:
        dq = damped_step3(J, e, damping(e[0] * e[0] + e[1] * e[1] + e[2] * e[2], **params))
        if dq is not None:
            return dq
    kw = params if secondary is None else {**params, "phi": np.asarray(secondary(np.array(q)), dtype=float)}
    out = np.asarray(rule(np.asarray(J, dtype=float), np.array(e), **kw), dtype=float)
    if out.shape != (len(q),):
        raise ValueError(f"the solver returned Δθ of shape {out.shape}; expected {(len(q),)}")
    return out.tolist()  # type: ignore[no-any-return]


def _clip(q: list[float], lo: list[float], hi: list[float]) -> list[float]:
    """``clip(q, lower, upper)`` on floats (the ASF limits; ``±inf`` where a DOF has none)."""
    return [min(max(v, a), b) for v, a, b in zip(q, lo, hi, strict=True)]


def _at_limit(q: list[float], lo: list[float], hi: list[float]) -> bool:
    return any(v <= a + 1e-12 or v >= b - 1e-12 for v, a, b in zip(q, lo, hi, strict=True))


def _error_after(kin: ChainKinematics, t: list[float], q: list[float], dq: list[float], s: float,
                 lo: list[float] | None, hi: list[float] | None) -> tuple[list[float], float]:
    """The pose ``clip(θ + s Δθ)`` (no clip when ``lo`` is ``None``) and its error ``|t − x|``."""
    q_new = [a + s * b for a, b in zip(q, dq, strict=True)]
    if lo is not None and hi is not None:
        q_new = _clip(q_new, lo, hi)
    x, _ = kin.point_rows(q_new, jac=False)
    return q_new, math.hypot(*[a - b for a, b in zip(t, x, strict=True)])


def _stuck(beyond: bool, at_limit: bool, err: float, err0: float) -> str:
    """Why a solve that stopped moving (or improving) ended where it did."""
    if beyond:
        return "unreachable"
    if at_limit:
        return "limits"
    return "diverged" if err > err0 else "stalled"


def solve(sk: Skeleton, pose: Pose | ArrayLike | None, target: ArrayLike, chain: Chain | None = None, *,
          start: str | None = None, end: str | Sequence[str] | None = None,
          method: str | Callable[..., Array] = "dls", step: float = 1.0, tol: float = 1e-3,
          max_iter: int = 200, lam: float | None = None, clamp_error: float | None = None,
          clamp_angle: float | None = None, limits: bool = False, record_poses: bool = False,
          secondary: Callable[[Array], Array] | None = None,
          jacobian: Callable[[Skeleton, Array, Chain], Array] | None = None,
          stall_tol: float = 1e-12, patience: int | None = 20, window: int = 10,
          progress_tol: float = 1e-4, line_search: bool | str = False, armijo: float = 1e-4,
          shrink: float = 0.5, min_step: float = 1e-8, **params: Any) -> IKResult:
    """Solve IK: move the chain's DOF so that its end point(s) reach ``target``.

    Each iteration takes the error :math:`e = t − e(θ)`, asks the rule for :math:`Δθ(J, e)` and
    updates :math:`θ ← θ + s · Δθ` (``s = step``), until :math:`|e| < tol` or ``max_iter``.

    Parameters
    ----------
    sk, pose : the skeleton and the start pose (``None``: rest pose).
    target : ``(3,)`` for one effector, ``(n_effectors, 3)`` for several; pinned bones are filled
        in from the start pose, so give targets for ``chain.ends`` only or for all effectors.
    chain : a :class:`Chain`, or give ``start=`` / ``end=``.
    method : a name in :data:`ikteach.SOLVERS` or ``"ccd"``, or a function ``rule(J, e, **params)``.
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
        :func:`ikteach.linesearch.backtracking`). From ``s = step`` (shortened so that
        ``max |s Δθ_k| ≤ clamp_angle``) it tries ``s, shrink·s, shrink²·s, …`` and accepts the
        first with ``|e(θ + s Δθ)| ≤ |e| + armijo · s · g``, ``g = −eᵀ J Δθ / |e|`` (the slope
        of ``|e|`` along Δθ), so every iteration lowers the error. No step ``≥ min_step`` that
        does, or ``g ≥ 0`` (Δθ not a descent direction), ends the solve (``stalled``, or
        ``unreachable``/``limits``). The accepted steps are in ``history.step``.
    **params : passed to the rule (``tol`` is reserved for the driver; use ``pinv_tol=``).

    Returns
    -------
    IKResult
        Its ``pose`` is the best pose seen and ``reason`` one of ``converged``, ``max_iter``,
        ``stalled``, ``diverged``, ``unreachable``, ``limits``, ``singular``, ``numerical``.
    """
    t0 = time.perf_counter()
    ch = resolve_chain(sk, chain, start, end)
    theta = _as_pose(sk, pose)
    rule, mname = _rule_of(method)
    for name, v in (("step", step), ("tol", tol)):
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be a positive finite number, got {v!r}")
    if not (isinstance(max_iter, (int, np.integer)) and max_iter >= 0):
        raise ValueError(f"max_iter must be a non-negative integer, got {max_iter!r}")
    if lam is not None:
        if not (math.isfinite(lam) and lam >= 0):
            raise ValueError(f"lam must be a finite number >= 0, got {lam!r}")
        params["lam"] = lam
    if "pinv_tol" in params:
        params["tol"] = params.pop("pinv_tol")
    if line_search not in (False, None, True, "backtracking"):
        raise ValueError(f"line_search must be False, True or 'backtracking', got {line_search!r}")
    search = bool(line_search)
    if search:
        if rule is None:
            raise ValueError("line_search needs a Jacobian method (Δθ along which to search), not 'ccd'")
        if not (0.0 < shrink < 1.0 and 0.0 < armijo < 1.0 and min_step > 0):
            raise ValueError(f"need 0 < shrink < 1, 0 < armijo < 1, min_step > 0; got {shrink!r}, {armijo!r}, "
                             f"{min_step!r}")
        mname = f"{mname} + backtracking"

    # everything below works on Python floats: q (chain DOF), x and e (3·n_eff), J (rows)
    kin = ChainKinematics.for_pose(ch, theta)
    n_eff = ch.n_effectors
    lo, hi = (ch.lower.tolist(), ch.upper.tolist()) if limits else (None, None)
    q = theta[ch.dof].tolist()
    if lo is not None and hi is not None:
        q = _clip(q, lo, hi)
    analytic = rule is not None and jacobian is None
    x, J = kin.point_rows(q, jac=analytic)
    n_end = len(ch.ends)
    tgt_in = target if isinstance(target, np.ndarray) else _as_array(target)
    if ch.pinned and np.shape(tgt_in) in ((3,), (n_end, 3)) and np.shape(tgt_in) != (n_eff, 3):
        t = np.concatenate([check_target(tgt_in, n_end), np.reshape(x, (n_eff, 3))[n_end:]], axis=0)
    else:
        t = check_target(tgt_in, n_eff)
    tl = t.reshape(-1).tolist()
    damping = next((d for r, d in DAMPING.items() if r is rule), None) if n_eff == 1 and analytic else None

    # reachability: distance from the first pivot against the chain's reach (no root translation)
    gap = -math.inf  # lower bound of |e| for a target beyond reach
    if not ch.root_translation:
        gap = math.dist(tl[:3], kin.pivot(ch.first_pivot).tolist()) - ch.reach
    beyond = gap > ch.reach * 1e-9

    e = [a - b for a, b in zip(tl, x, strict=True)]
    err = math.hypot(*e)
    errs = [err]
    dnorms: list[float] = []
    steps: list[float] = []
    poses = [kin.full_theta(q)] if record_poses else None
    effs = [np.reshape(x, (n_eff, 3))] if record_poses else None
    best_q, best_err = q, err
    reason = "max_iter"
    message = ""
    since_best = 0
    it = 0
    while True:
        if err < tol:
            reason = "converged"
            break
        if it >= max_iter:
            reason = "unreachable" if beyond else "max_iter"
            break
        if rule is None:
            q_new = _ccd_sweep(kin, np.array(q), t, ch.lower, ch.upper, limits).tolist()
            moved = math.dist(q_new, q)
        else:
            if jacobian is not None:
                J = np.asarray(jacobian(sk, kin.full_theta(q), ch), dtype=float)
            e_rule = e if clamp_error is None or err <= clamp_error else [v * (clamp_error / err) for v in e]
            try:
                dq = _delta_theta(rule, damping, J, e_rule, q, params, secondary)
            except (SingularJacobianError, np.linalg.LinAlgError) as exc:
                reason, message = "singular", str(exc)
                break
            if not math.isfinite(math.hypot(*dq)):
                reason, message = "numerical", "the solver returned NaN or inf"
                break
            s = step                                   # θ ← θ + s Δθ, with max |s Δθ_k| ≤ clamp_angle
            if clamp_angle is not None:
                mx = s * max(map(abs, dq))
                if mx > clamp_angle:
                    s *= clamp_angle / mx
            if search:  # backtracking from s: the first of s, shrink·s, … that lowers |e| enough
                Jdq = [sum(map(mul, row, dq)) for row in J]   # how x moves along Δθ
                slope = -sum(map(mul, e, Jdq)) / err          # g = d|e(θ + s Δθ)|/ds at s = 0
                failed = ""
                if not slope < 0:
                    failed = "Δθ is not a descent direction for |e| (slope ≥ 0)"
                else:
                    ls = backtracking(lambda s_: _error_after(kin, tl, q, dq, s_, lo, hi)[1],  # noqa: B023
                                      err, slope, s, shrink=shrink, c=armijo, min_step=min_step)
                    if not ls.accepted:
                        failed = f"no step ≥ {min_step:g} decreases the error enough (Armijo condition)"
                    s = ls.s
                if failed:
                    reason = _stuck(beyond, limits and _at_limit(q, lo, hi), err, errs[0])  # type: ignore[arg-type]
                    message = failed if reason == "stalled" else ""
                    break
                steps.append(s)
            if s == 1.0:
                q_new = [a + b for a, b in zip(q, dq, strict=True)]
            else:
                q_new = [a + s * b for a, b in zip(q, dq, strict=True)]
            if lo is not None and hi is not None:
                q_new = _clip(q_new, lo, hi)
                moved = math.dist(q_new, q)
            else:
                moved = abs(s) * math.hypot(*dq)
        dnorms.append(moved)
        q = q_new
        it += 1
        x, J = kin.point_rows(q, jac=analytic)
        e = [a - b for a, b in zip(tl, x, strict=True)]
        err = math.hypot(*e)
        if not math.isfinite(err):
            reason, message = "numerical", "the pose became non-finite"
            break
        errs.append(err)
        if poses is not None and effs is not None:
            poses.append(kin.full_theta(q))
            effs.append(np.reshape(x, (n_eff, 3)))
        if err < best_err * (1 - 1e-9) - 1e-15:
            best_err, best_q = err, q
            since_best = 0
        else:
            since_best += 1
        if err < tol:
            continue
        slow = it >= window and errs[-1 - window] - err <= progress_tol * err
        if beyond and (err - gap < tol or slow):
            reason = "unreachable"
            break
        if slow and limits and _at_limit(q, lo, hi):  # type: ignore[arg-type]
            reason = "limits"
            break
        still = moved <= stall_tol * 1e6 and moved <= stall_tol * (1 + math.hypot(*q))
        if still or (patience is not None and since_best >= patience):
            reason = _stuck(beyond, limits and _at_limit(q, lo, hi), err, errs[0])  # type: ignore[arg-type]
            break
    if reason == "converged":
        best_q, best_err = q, err
    hist = IKHistory(np.array(errs), np.array(dnorms), None if poses is None else np.array(poses),
                     None if effs is None else np.array(effs), np.array(steps) if search else None)
    return IKResult(Pose(sk, kin.full_theta(best_q)), reason == "converged", reason, it, float(best_err), hist, t,
                    ch, mname, time.perf_counter() - t0, message or REASONS[reason])


def _as_array(target: ArrayLike) -> Any:
    try:
        return np.array(target, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"target must be numbers (x, y, z), got {target!r}") from None
