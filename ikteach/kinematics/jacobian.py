"""Jacobians of effector end points with respect to a chain's DOF: the reference, as notebook 3
derives it.

Turning a rigid body about a unit axis ``a_k`` through a pivot ``p_i`` moves every point ``e``
with velocity ``a_k × (e − p_i)`` per radian, so for a rotational DOF ``θ_k`` of bone ``i``::

    ∂e/∂θ_k = a_k × (e − p_i),        p_i = start_i

and a translation DOF ``τ_k`` moves ``e`` along the parent's axis: ``∂e/∂τ_k = W_p e_k``.
The axes of Euler angles ``M_i = R(o_0) R(o_1) R(o_2)`` (matrix order) acting in the frame
``G = W_p C_i`` are ``a_0 = G e_o0``, ``a_1 = G R(o_0) e_o1``, ``a_2 = G R(o_0) R(o_1) e_o2``:
each angle turns about its axis as already turned by the rotations to its left, which are *not*
the columns of the bone's world rotation (only the innermost one is). Bones that are not
ancestors of an effector (or the effector itself) do not move it: their columns are zero.
Several effectors stack row-wise, so ``J`` is ``(3 · n_effectors, n_dof)``. Reference: Buss,
*Introduction to Inverse Kinematics with Jacobian Transpose, Pseudoinverse and Damped Least
Squares methods* (2004), §2.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..model.rotation import axis_rotation
from ..model.skeleton import Pose, Skeleton, theta_of
from .chain import Chain
from .fk import FKResult, forward_kinematics


def world_axes(sk: Skeleton, fk: FKResult, theta: NDArray[np.float64], bone: int) -> dict[int, NDArray[np.float64]]:
    """``{k: a_k}``: the world axis of every DOF ``k`` of bone ``bone`` at the pose ``theta`` of ``fk``.

    Rotations: ``G = W_p C_i``, then for each rotation in matrix order ``a = G e_axis`` and
    ``G ← G R(axis, θ_k)``. Translations: ``a = W_p e_axis``.
    """
    p = sk.parent[bone]
    W_p = fk.rotation[p] if p >= 0 else np.eye(3)
    axes = {int(k): W_p[:, axis] for axis, k in zip(sk.trans_axes[bone], sk.trans_idx[bone], strict=True)}
    G = W_p @ sk.C[bone]
    for axis, k in zip(sk.rot_axes[bone], sk.rot_idx[bone], strict=True):
        axes[int(k)] = G[:, axis]
        G = G @ axis_rotation(int(axis), theta[k])
    return axes


def jacobian(sk: Skeleton, pose: Pose | ArrayLike | None, chain: Chain) -> NDArray[np.float64]:
    """Analytic Jacobian :math:`J = ∂e/∂θ` ``(3·n_effectors, chain.n_dof)`` at ``pose``.

    Column ``k`` of effector ``e`` is :math:`a_k × (e − p_i)` (rotations) or :math:`W_p e_k`
    (translations) when bone ``i`` of the DOF is an ancestor of the effector, else zero; units:
    skeleton length per radian (rotations), none (translations).
    """
    theta = theta_of(sk, pose)
    fk = forward_kinematics(sk, theta)
    bones = [int(i) for i in sk.dof_bone[chain.dof]]
    a = {k: a_k for i in set(bones) for k, a_k in world_axes(sk, fk, theta, i).items()}
    J = np.zeros((3 * chain.n_effectors, chain.n_dof))
    for l, effector in enumerate(chain.effectors):
        e = fk.end_of(effector)
        moves_e = {sk.index(b) for b in sk.ancestors(effector)}
        for col, (k, i) in enumerate(zip(chain.dof.tolist(), bones, strict=True)):
            if i not in moves_e:
                continue
            if sk.dof_is_rot[k]:
                J[3 * l:3 * l + 3, col] = np.cross(a[k], e - fk.start[i])   # a_k × (e − p_i)
            else:
                J[3 * l:3 * l + 3, col] = a[k]                              # W_p e_k
    return J


def effector_points(sk: Skeleton, pose: Pose | ArrayLike | None, chain: Chain) -> NDArray[np.float64]:
    """End points of the chain's effectors, ``(n_effectors, 3)``, by full FK."""
    fk = forward_kinematics(sk, theta_of(sk, pose))
    return np.stack([fk.end_of(b) for b in chain.effectors])


def numerical_jacobian(sk: Skeleton, pose: Pose | ArrayLike | None, chain: Chain, h: float = 1e-6
                       ) -> NDArray[np.float64]:
    """Central finite differences ``(e(q + h u_k) − e(q − h u_k)) / 2h`` through full FK.

    A teaching and checking tool: independent of :func:`jacobian` (it only calls
    :func:`ikteach.forward_kinematics`). Error ``O(h²)``; ``h`` in radians / length units.
    """
    theta = theta_of(sk, pose)
    n = chain.n_dof
    T = np.repeat(theta[None, :], 2 * n, axis=0)
    for j, k in enumerate(chain.dof):
        T[2 * j, k] += h
        T[2 * j + 1, k] -= h
    fk = forward_kinematics(sk, T)
    idx = [sk.index(b) for b in chain.effectors]
    pts = fk.end[:, idx, :].reshape(2 * n, -1)  # (2n, 3·n_eff)
    J: NDArray[np.float64] = ((pts[0::2] - pts[1::2]) / (2 * h)).T
    return J
