"""Random targets that a chain surely reaches: the end points of seeded random joint angles.

Each chain DOF is drawn uniformly inside its joint limits (or ``pose ± spread``), so every target
is reachable by construction (length units, angles in radians).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..kinematics.chain import Chain
from ..kinematics.fk import forward_kinematics
from ..kinematics.kernel import ChainKinematics
from ..model.skeleton import Pose, Skeleton, theta_of

Array = NDArray[np.float64]


def random_reachable_targets(sk: Skeleton, pose: Pose | ArrayLike, chain: Chain, n: int, *, seed: int = 0,
                             spread: float | None = None) -> Array:
    """``n`` targets ``(n, 3)`` that the chain surely reaches: end points of seeded random angles.

    Each chain DOF is drawn uniformly in its joint limits (where finite) or, with ``spread``
    (radians), in ``pose ± spread`` clipped to the limits; unlimited DOF without ``spread`` are
    drawn in ``[−π, π]``. Targets of the first end bone only.
    """
    th = theta_of(sk, pose)
    rng = np.random.default_rng(seed)
    lo, hi = chain.lower.copy(), chain.upper.copy()
    q0 = th[chain.dof]
    if spread is not None:
        lo = np.maximum(lo, q0 - spread)
        hi = np.minimum(hi, q0 + spread)
    lo = np.where(np.isfinite(lo), lo, -np.pi)
    hi = np.where(np.isfinite(hi), hi, np.pi)
    Q = rng.uniform(lo, hi, size=(n, chain.n_dof))
    kin = ChainKinematics(chain, th)
    x, _ = kin.evaluate(Q, jac=False)
    return np.array(x[:, 0, :])


def reachable_target(sk: Skeleton, pose: Pose, start: str, end: str, seed: int = 7,
                     spread: float = 0.35) -> Array:
    """One target the chain ``start → end`` surely reaches: the end point of ``end`` after a
    seeded random change of the chain's angles (uniform in ``± spread`` radians, kept inside the
    joint limits); length units of the skeleton."""
    ch = Chain(sk, start=start, end=end)
    rng = np.random.default_rng(seed)
    th = np.array(pose.theta)
    q = th[ch.dof] + rng.uniform(-spread, spread, ch.n_dof)
    th[ch.dof] = np.clip(q, ch.lower, ch.upper)
    return np.array(forward_kinematics(sk, th).end_of(end))
