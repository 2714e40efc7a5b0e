"""The iterative IK driver: ``solve(...)`` and its frozen result record.

Each iteration (Buss 2004, §4)::

    e  = t − x(θ)                      (stacked over effectors; clamped to |e| ≤ clamp_error)
    Δθ = rule(J(θ), e, **params)       (a rule from SOLVERS, or your own function)
    Δθ ← step · Δθ                     (then scaled so max |Δθ_k| ≤ clamp_angle, radians)
    θ  ← clip(θ + Δθ, lower, upper)    (joint limits from the ASF, when limits=True)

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
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .chain import Chain
from .jacobian import ChainKinematics
from .skeleton import Pose, Skeleton
from .solvers import SOLVERS, SingularJacobianError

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
    sk.n_dof)`` when ``record_poses=True``, else ``None``."""

    error: Array
    dtheta_norm: Array
    poses: Array | None = None
    effector: Array | None = None  # (iterations + 1, n_eff, 3) when record_poses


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
        hit = [(s, a) for cc, s, a in axes if cc == c]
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


def _norm(v: Array) -> float:
    """``|v|`` of a 1-D array (``math.sqrt(v·v)``: cheaper than ``numpy.linalg.norm`` for small ``v``)."""
    return math.sqrt(float(v @ v))


def solve(sk: Skeleton, pose: Pose | ArrayLike | None, target: ArrayLike, chain: Chain | None = None, *,
          start: str | None = None, end: str | Sequence[str] | None = None,
          method: str | Callable[..., Array] = "dls", step: float = 1.0, tol: float = 1e-3,
          max_iter: int = 200, lam: float | None = None, clamp_error: float | None = None,
          clamp_angle: float | None = None, limits: bool = False, record_poses: bool = False,
          secondary: Callable[[Array], Array] | None = None,
          jacobian: Callable[[Skeleton, Array, Chain], Array] | None = None,
          stall_tol: float = 1e-12, patience: int | None = 20, window: int = 10,
          progress_tol: float = 1e-4, **params: Any) -> IKResult:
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
    if isinstance(method, str):
        if method != "ccd" and method not in SOLVERS:
            raise ValueError(f"unknown method {method!r}; choose one of {', '.join([*SOLVERS, 'ccd'])}")
        rule = SOLVERS.get(method)
        mname = method
    elif callable(method):
        rule = method
        mname = getattr(method, "__name__", "custom")
    else:
        raise ValueError(f"method must be a name or a function, got {method!r}")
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

    kin = ChainKinematics(ch, theta)
    q = theta[ch.dof].copy()
    lo, hi = ch.lower, ch.upper
    if limits:
        q = np.clip(q, lo, hi)
    use_rule = not (mname == "ccd" and rule is None)
    own_jac = jacobian is not None
    x, J = kin.point_jacobian(q, jac=use_rule and not own_jac)
    n_end = len(ch.ends)
    tgt_in = target if isinstance(target, np.ndarray) else _as_array(target)
    if ch.pinned and np.shape(tgt_in) in ((3,), (n_end, 3)) and np.shape(tgt_in) != (ch.n_effectors, 3):
        t = np.concatenate([check_target(tgt_in, n_end), x[n_end:]], axis=0)
    else:
        t = check_target(tgt_in, ch.n_effectors)

    # reachability: distance from the first pivot against the chain's reach (no root translation)
    gap = -math.inf  # lower bound of |e| for a target beyond reach
    if not ch.root_translation:
        gap = _norm(t[0] - kin.pivot(ch.first_pivot)) - ch.reach
    beyond = gap > ch.reach * 1e-9

    e = (t - x).reshape(-1)
    err = _norm(e)
    errs = [err]
    dnorms: list[float] = []
    poses = [kin.full_theta(q)] if record_poses else None
    effs = [x.copy()] if record_poses else None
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
        if not use_rule:
            q_new = _ccd_sweep(kin, q, t, lo, hi, limits)
        else:
            if own_jac:
                J = np.asarray(jacobian(sk, kin.full_theta(q), ch), dtype=float)  # type: ignore[misc]
            if clamp_error is not None and err > clamp_error:
                e = e * (clamp_error / err)
            kw = dict(params)
            if secondary is not None:
                kw["phi"] = np.asarray(secondary(q), dtype=float)
            try:
                dq = np.asarray(rule(J, e, **kw), dtype=float)  # type: ignore[misc]
            except (SingularJacobianError, np.linalg.LinAlgError) as exc:
                reason, message = "singular", str(exc)
                break
            if dq.shape != q.shape:
                raise ValueError(f"the solver returned Δθ of shape {dq.shape}; expected {q.shape}")
            dd = float(dq @ dq)
            if not math.isfinite(dd):
                reason, message = "numerical", "the solver returned NaN or inf"
                break
            if step != 1.0:
                dq = step * dq
                dd *= step * step
            if clamp_angle is not None:
                mx = float(np.max(np.abs(dq)))
                if mx > clamp_angle:
                    dq = dq * (clamp_angle / mx)
                    dd = float(dq @ dq)
            q_new = q + dq
            if limits:
                q_new = np.clip(q_new, lo, hi)
                dd = -1.0
        moved = math.sqrt(dd) if use_rule and dd >= 0 else _norm(q_new - q)
        dnorms.append(moved)
        q = q_new
        it += 1
        x, J = kin.point_jacobian(q, jac=use_rule and not own_jac)
        e = (t - x).reshape(-1)
        err = _norm(e)
        if not math.isfinite(err):
            reason, message = "numerical", "the pose became non-finite"
            break
        errs.append(err)
        if record_poses:
            poses.append(kin.full_theta(q))  # type: ignore[union-attr]
            effs.append(x.copy())  # type: ignore[union-attr]
        if err < best_err * (1 - 1e-9) - 1e-15:
            best_err, best_q = err, q
            since_best = 0
        else:
            since_best += 1
        if err < tol:
            continue
        if beyond and (err - gap < tol or (it >= window and errs[-1 - window] - err <= progress_tol * err)):
            reason = "unreachable"
            break
        if limits and it >= window and errs[-1 - window] - err <= progress_tol * err \
                and bool(np.any((q <= lo + 1e-12) | (q >= hi - 1e-12))):
            reason = "limits"
            break
        still = moved <= stall_tol * 1e6 and moved <= stall_tol * (1 + _norm(q))
        if still or (patience is not None and since_best >= patience):
            at_limit = limits and bool(np.any((q <= lo + 1e-12) | (q >= hi - 1e-12)))
            if beyond:
                reason = "unreachable"
            elif at_limit:
                reason = "limits"
            elif err > errs[0]:
                reason = "diverged"
            else:
                reason = "stalled"
            break
    if reason == "converged":
        best_q, best_err = q, err
    final = kin.full_theta(best_q)
    hist = IKHistory(np.array(errs), np.array(dnorms), None if poses is None else np.array(poses),
                     None if effs is None else np.array(effs))
    return IKResult(Pose(sk, final), reason == "converged", reason, it, float(best_err), hist, t, ch, mname,
                    time.perf_counter() - t0, message or REASONS[reason])


def _as_array(target: ArrayLike) -> Any:
    try:
        return np.array(target, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"target must be numbers (x, y, z), got {target!r}") from None
