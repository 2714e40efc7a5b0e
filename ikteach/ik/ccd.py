"""Cyclic coordinate descent (CCD): a step that needs no Jacobian.

One sweep (Wang & Chen 1991; Buss 2004, §6) visits each DOF from the end of the chain to its
start and sets it exactly to the angle (about its world axis ``a``, through its pivot ``p``) that
brings the effectors closest to their targets::

    δ = atan2(Σ_l a·(r_e × r_t), Σ_l r_e⊥·r_t⊥),   r_e = x_l − p,  r_t = t_l − p

(``⊥``: the part perpendicular to ``a``; ``l`` over the effectors the DOF moves), and ``δ = 0`` when
``|(num, den)| ≤ 10⁻⁹ Σ_l |r_e| |r_t|``: the axis points along the lever arms (e.g. the twist of
the end bone about itself), where both sums are rounding noise and their ``atan2`` a random
angle that does not move the effectors. A translation
DOF moves by the mean error along its axis. With joint limits each DOF is clipped as it is set.
Lengths in skeleton units, angles in radians.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..kinematics.kernel import ChainKinematics

if TYPE_CHECKING:
    from .problem import IKProblem

Array = NDArray[np.float64]
Point = Sequence[float]


NOISE = 1e-9
"""``δ = 0`` when ``|(num, den)|`` is at most this fraction of ``Σ |r_e| |r_t|`` (no direction to turn)."""


def rotation_delta(a: Array, p: Array, points: Sequence[tuple[Point, Point]]) -> float:
    """``δ = atan2(Σ a·(r_e × r_t), Σ r_e⊥·r_t⊥)`` over the (effector, target) pairs ``points``
    (``0`` when both sums are noise, see the module docstring)."""
    num = den = scale = 0.0
    for x, t in points:
        re = np.array(x) - p
        rt = np.array(t) - p
        scale += math.hypot(*re) * math.hypot(*rt)
        re = re - (re @ a) * a
        rt = rt - (rt @ a) * a
        num += float(a @ np.cross(re, rt))
        den += float(re @ rt)
    if math.hypot(num, den) <= NOISE * scale:
        return 0.0
    return math.atan2(num, den)


def translation_delta(a: Array, points: Sequence[tuple[Point, Point]]) -> float:
    """The mean error ``(t − x)·a`` along the axis ``a`` (0 when the DOF moves no effector)."""
    if not points:
        return 0.0
    return float(np.mean([(np.array(t) - np.array(x)) @ a for x, t in points]))


def ccd_sweep(kin: ChainKinematics, q: Array, target: Array, lower: Array, upper: Array, limits: bool) -> Array:
    """One CCD sweep from ``q`` (chain DOF) towards ``target`` ``(n_eff, 3)``; returns the new ``q``."""
    q = np.array(q, dtype=float)
    for c in reversed(range(kin.n_dof)):
        xs, axes, taxes, P = kin.frames(q)
        rot = [(s, a) for cc, s, a, _ in axes if cc == c]
        trans = [(s, a) for cc, s, a in taxes if cc == c]
        if not rot and not trans:  # a bone on the path that moves no effector (start on another branch)
            continue
        s, a_t = rot[0] if rot else trans[0]
        drives = kin.drives_of[s]  # the effectors this DOF's bone moves
        pairs = [(x, t) for l, (x, t) in enumerate(zip(xs, target, strict=True)) if l in drives]
        a = np.array(a_t)
        q[c] += rotation_delta(a, np.array(P[s]), pairs) if rot else translation_delta(a, pairs)
        if limits:
            q[c] = min(max(q[c], lower[c]), upper[c])
    return q


class CCDStep:
    """One CCD sweep (:func:`ccd_sweep`) per iteration: the step of the registry's ``ccd`` entry
    (no Jacobian; the driver's step settings do not apply)."""

    name = "ccd"
    needs_jacobian = False

    def __init__(self, problem: IKProblem) -> None:
        self.problem = problem

    def __call__(self, q: list[float], e: list[float], err: float, J: list[list[float]] | None
                 ) -> tuple[list[float], float, float]:
        p = self.problem
        q_new: list[float] = ccd_sweep(p.kinematics, np.array(q), p.target, p.chain.lower, p.chain.upper,
                                       p.limits).tolist()
        return q_new, math.dist(q_new, q), 1.0
