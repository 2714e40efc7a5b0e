"""Jacobians of effector end points with respect to a chain's DOF (DESIGN.md §2).

For rotational DOF ``θ_k`` of bone ``i`` with world axis ``a_k`` and pivot ``p_i = start_i``::

    ∂e/∂θ_k = a_k × (e − p_i)

and for a translation DOF ``∂e/∂τ_k = W_p · e_k``. For Euler angles ``M = R(o_0) R(o_1) R(o_2)``
(matrix order) acting in ``G = W_p · C_i`` the axes are ``a_0 = G e_o0``, ``a_1 = G R_o0 e_o1``,
``a_2 = G R_o0 R_o1 e_o2`` — not the columns of the bone's world rotation. Columns of bones that
are not ancestors of an effector are zero. Several effectors stack row-wise: ``J`` is
``(3 · n_effectors, n_dof)``. Reference: Buss, *Introduction to Inverse Kinematics with Jacobian
Transpose, Pseudoinverse and Damped Least Squares methods* (2004), §2.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..model.skeleton import Pose, Skeleton
from .chain import Chain
from .fk import forward_kinematics
from .kernel import ChainKinematics


def _theta(sk: Skeleton, pose: Pose | ArrayLike) -> NDArray[np.float64]:
    th = pose.theta if isinstance(pose, Pose) else np.asarray(pose, dtype=float)
    if th.shape != (sk.n_dof,):
        raise ValueError(f"pose has shape {th.shape}; this skeleton has {sk.n_dof} DOF")
    return th


def jacobian(sk: Skeleton, pose: Pose | ArrayLike, chain: Chain) -> NDArray[np.float64]:
    """Analytic Jacobian :math:`J = ∂e/∂θ` ``(3·n_effectors, chain.n_dof)`` at ``pose``.

    Column ``k`` is :math:`a_k × (e − p_i)` (rotations, radians) or :math:`W_p e_k` (translations); units:
    skeleton length per radian.
    """
    th = _theta(sk, pose)
    _, J = ChainKinematics(chain, th).evaluate(th[chain.dof])
    assert J is not None
    return J


def effector_points(sk: Skeleton, pose: Pose | ArrayLike, chain: Chain) -> NDArray[np.float64]:
    """End points of the chain's effectors, ``(n_effectors, 3)``, by full FK."""
    fk = forward_kinematics(sk, _theta(sk, pose))
    return np.stack([fk.end_of(b) for b in chain.effectors])


def numerical_jacobian(sk: Skeleton, pose: Pose | ArrayLike, chain: Chain, h: float = 1e-6) -> NDArray[np.float64]:
    """Central finite differences ``(e(q + h u_k) − e(q − h u_k)) / 2h`` through full FK.

    A teaching and checking tool: independent of :func:`jacobian` (it only calls
    :func:`ikteach.forward_kinematics`). Error ``O(h²)``; ``h`` in radians / length units.
    """
    th = _theta(sk, pose)
    n = chain.n_dof
    T = np.repeat(th[None, :], 2 * n, axis=0)
    for j, k in enumerate(chain.dof):
        T[2 * j, k] += h
        T[2 * j + 1, k] -= h
    fk = forward_kinematics(sk, T)
    idx = [sk.index(b) for b in chain.effectors]
    pts = fk.end[:, idx, :].reshape(2 * n, -1)  # (2n, 3·n_eff)
    return ((pts[0::2] - pts[1::2]) / (2 * h)).T
