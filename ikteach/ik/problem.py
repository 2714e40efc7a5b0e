"""The IK problem: a chain of a skeleton, a start pose, a target for each effector, joint limits.

Everything a solve needs before its first iteration, checked once: the chain (built from
``start=``/``end=`` or given), the start pose ``θ_0`` (one conversion,
:func:`ikteach.model.skeleton.theta_of`), the chain DOF ``q_0 = θ_0[chain.dof]`` (clipped into the
joint limits with ``limits=True``), the target(s) ``t`` (one check, :func:`check_target`; pinned
bones get their start positions as targets) and how far the target lies beyond the chain's reach::

    gap = |t_0 − p_0| − reach          (p_0: the chain's first pivot; −∞ when the root translates)

``gap`` is a lower bound of ``|e|`` (the chain stretched out, pointing at the target). Lengths in
skeleton units, angles in radians.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import ChainError, TargetError
from ..kinematics.chain import Chain
from ..kinematics.kernel import ChainKinematics
from ..model.skeleton import Pose, Skeleton, theta_of

Array = NDArray[np.float64]


def resolve_chain(sk: Skeleton, chain: Chain | None, start: str | None, end: str | Sequence[str] | None) -> Chain:
    """``chain`` (checked to belong to ``sk``), or ``Chain(sk, start=start, end=end)``."""
    if chain is not None:
        if chain.skeleton is not sk:
            raise ChainError("the chain was built for another skeleton")
        return chain
    return Chain(sk, start=start, end=end)


def check_target(target: ArrayLike, n_eff: int, *, batch: bool = False) -> Array:
    """The target(s) as ``(n_eff, 3)`` floats (``batch=True``: ``(N, n_eff, 3)``), or a
    :class:`~ikteach.errors.TargetError` saying what is wrong. For one effector ``(3,)`` (batch:
    ``(N, 3)``) is accepted too."""
    name = "targets" if batch else "target"
    try:
        t = np.array(target, dtype=float)
    except (TypeError, ValueError):
        raise TargetError(f"{name} must be numbers (x, y, z), got {target!r}") from None
    ndim = 3 if batch else 2
    if n_eff == 1 and t.ndim == ndim - 1 and t.shape[-1:] == (3,):
        t = t[..., None, :]
    if t.ndim != ndim or t.shape[-2:] != (n_eff, 3):
        want = f"(N, 3) for one effector or (N, {n_eff}, 3)" if batch else f"({n_eff}, 3) for {n_eff} effector(s)"
        raise TargetError(f"{name} must have shape {want}; got {t.shape}")
    if not np.isfinite(t).all():
        if batch:
            bad = ~np.isfinite(t).all(axis=(-2, -1))
            raise TargetError(f"targets must be finite: {int(bad.sum())} row(s) contain NaN or inf "
                              f"(first: row {int(np.argmax(bad))})")
        raise TargetError(f"target must be finite (no NaN or inf), got {target!r}")
    return t


def _targets(chain: Chain, kin: ChainKinematics, q0: Array, target: ArrayLike, batch: bool) -> Array:
    """The checked targets; for a chain with pinned bones, targets for its end bones only are
    completed with the pinned bones' positions at ``q0``."""
    n_eff, n_end = chain.n_effectors, len(chain.ends)
    if chain.pinned:
        try:
            shape = np.shape(target)
        except ValueError:  # ragged nesting: check_target says what is wrong
            shape = ()
        lead = shape[:1] if batch else ()
        if shape in (lead + (3,), lead + (n_end, 3)) and shape != lead + (n_eff, 3):
            t = check_target(target, n_end, batch=batch)
            x0 = np.reshape(kin.point_rows(q0.tolist(), jac=False)[0], (n_eff, 3))[n_end:]
            return np.concatenate([t, np.broadcast_to(x0, t.shape[:-2] + x0.shape)], axis=-2)
    return check_target(target, n_eff, batch=batch)


def reach_gap(chain: Chain, kin: ChainKinematics, target: Array) -> float | Array:
    """``|t_0 − p_0| − reach`` for the first effector's target (a float), or for each row of a
    batch ``(N, n_eff, 3)`` (an array); ``−∞`` with root translation."""
    if target.ndim == 2:  # one solve: plain floats are faster than NumPy
        if chain.root_translation:
            return -math.inf
        return math.dist(target[0].tolist(), kin.pivot(chain.first_pivot).tolist()) - chain.reach
    if chain.root_translation:
        return np.full(target.shape[0], -np.inf)
    return np.asarray(np.linalg.norm(target[:, 0, :] - kin.pivot(chain.first_pivot), axis=-1) - chain.reach)


@dataclass(frozen=True)
class IKProblem:
    """A checked IK problem: ``theta`` the full start pose ``(sk.n_dof,)``, ``q0`` its chain DOF
    (inside the limits when ``limits``), ``target`` ``(n_eff, 3)`` (a batch: ``(N, n_eff, 3)``),
    ``gap`` how far the target lies beyond the reach and ``beyond`` whether that makes it
    unreachable (``gap > 10⁻⁹ · reach``; floats, or arrays ``(N,)`` for a batch), ``kinematics``
    the chain's fast kernel at ``theta``."""

    skeleton: Skeleton
    chain: Chain
    theta: Array
    q0: Array
    target: Array
    gap: float | Array
    beyond: bool | NDArray[np.bool_]
    limits: bool
    kinematics: ChainKinematics


def ik_problem(sk: Skeleton, pose: Pose | ArrayLike | None, target: ArrayLike, chain: Chain | None = None, *,
               start: str | None = None, end: str | Sequence[str] | None = None, limits: bool = False,
               batch: bool = False) -> IKProblem:
    """Check and assemble a problem (``batch=True``: ``target`` holds ``N`` rows of targets)."""
    ch = resolve_chain(sk, chain, start, end)
    theta = np.array(theta_of(sk, pose, what="start pose"), dtype=float)
    kin = ChainKinematics.for_pose(ch, theta)
    q0 = theta[ch.dof]
    if limits:
        q0 = np.clip(q0, ch.lower, ch.upper)
    t = _targets(ch, kin, q0, target, batch)
    gap = reach_gap(ch, kin, t)
    beyond = gap > ch.reach * 1e-9  # the one test of "beyond reach", on a float or per row
    return IKProblem(sk, ch, theta, q0, t, gap, beyond, bool(limits), kin)
