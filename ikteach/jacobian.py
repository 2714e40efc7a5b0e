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

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .chain import Chain
from .fk import forward_kinematics, local_rotations
from .rotation import axis_rotation
from .skeleton import Pose, Skeleton


@dataclass(frozen=True)
class _Step:
    bone: int          # topological index
    parent: int        # index into the step list, -1 for the root
    offset: NDArray[np.float64]
    vector: NDArray[np.float64]
    C: NDArray[np.float64]
    Cinv: NDArray[np.float64]
    L_fixed: NDArray[np.float64] | None   # local rotation when no rotational DOF of this bone moves
    rot: tuple[tuple[int, int, int], ...]  # (axis, q column or -1, theta index) in matrix order
    trans: tuple[tuple[int, int, int], ...]  # (axis, q column or -1, theta index)
    drives: NDArray[np.bool_]              # (n_effectors,) is this bone an ancestor-or-self of effector l


class ChainKinematics:
    """FK of the effectors and the analytic Jacobian as functions of the chain DOF ``q`` only.

    Built once for a chain and a base pose (the DOF outside the chain stay as in ``theta``); then
    :meth:`evaluate` gives effector points ``x`` ``(…, n_eff, 3)`` and ``J`` ``(…, 3·n_eff, n_dof)``
    for any batch of ``q`` ``(…, n_dof)``. Only the bones between the root and the effectors are
    visited.
    """

    def __init__(self, chain: Chain, theta: ArrayLike) -> None:
        sk = chain.skeleton
        theta = np.array(theta, dtype=float)
        self.chain = chain
        self.theta = theta
        col = {int(k): j for j, k in enumerate(chain.dof)}
        eff = [sk.index(b) for b in chain.effectors]
        need: set[int] = set()
        for i in eff:
            while i >= 0:
                need.add(i)
                i = int(sk.parent[i])
        order = sorted(need)  # topological order = index order
        pos = {b: n for n, b in enumerate(order)}
        L0 = local_rotations(sk, theta)
        steps = []
        for b in order:
            rot = tuple((int(ax), col.get(int(k), -1), int(k)) for ax, k in zip(sk.rot_axes[b], sk.rot_idx[b], strict=False))
            trans = tuple((int(ax), col.get(int(k), -1), int(k)) for ax, k in zip(sk.trans_axes[b], sk.trans_idx[b], strict=False))
            moving = any(c >= 0 for _, c, _ in rot)
            drives = np.array([sk.names[b] in sk.ancestors(sk.names[e]) for e in eff])
            steps.append(_Step(b, pos.get(int(sk.parent[b]), -1), sk.offset[b], sk.vector[b], sk.C[b], sk.Cinv[b],
                               None if moving else L0[b], rot, trans, drives))
        self.steps = steps
        self.eff_steps = [pos[i] for i in eff]
        self.n_dof = chain.n_dof
        self.n_eff = len(eff)

    def full_theta(self, q: ArrayLike) -> NDArray[np.float64]:
        """``theta`` with the chain DOF replaced by ``q`` (``(…, sk.n_dof)``)."""
        q = np.asarray(q, dtype=float)
        th = np.broadcast_to(self.theta, q.shape[:-1] + self.theta.shape).copy()
        th[..., self.chain.dof] = q
        return th

    def evaluate(self, q: ArrayLike, jac: bool = True) -> tuple[NDArray[np.float64], NDArray[np.float64] | None]:
        """Effector points ``x`` ``(…, n_eff, 3)`` and, if ``jac``, ``J`` ``(…, 3·n_eff, n_dof)``."""
        q = np.asarray(q, dtype=float)
        lead = q.shape[:-1]
        eye = np.eye(3)
        Ws: list[NDArray[np.float64]] = []
        Ps: list[NDArray[np.float64]] = []
        axes: list[tuple[int, int, NDArray[np.float64]]] = []   # (step, column, axis (…,3))
        taxes: list[tuple[int, int, NDArray[np.float64]]] = []
        for s, st in enumerate(self.steps):
            Wp = Ws[st.parent] if st.parent >= 0 else np.broadcast_to(eye, lead + (3, 3))
            Pp = Ps[st.parent] if st.parent >= 0 else np.zeros(lead + (3,))
            t = np.broadcast_to(st.offset, lead + (3,)).copy()
            for ax, c, k in st.trans:
                t[..., ax] += q[..., c] if c >= 0 else self.theta[k]
                if c >= 0 and jac:
                    taxes.append((s, c, Wp[..., :, ax]))
            P = Pp + np.einsum("...ij,...j->...i", Wp, t)
            if st.L_fixed is not None:
                W = Wp @ st.L_fixed
            else:
                G = Wp @ st.C
                for ax, c, k in st.rot:
                    ang = q[..., c] if c >= 0 else np.broadcast_to(self.theta[k], lead)
                    if c >= 0 and jac:
                        axes.append((s, c, G[..., :, ax]))
                    G = G @ axis_rotation(ax, ang)
                W = G @ st.Cinv
            Ws.append(W)
            Ps.append(P)
        x = np.stack([Ps[s] + Ws[s] @ self.steps[s].vector for s in self.eff_steps], axis=-2)
        if not jac:
            return x, None
        J = np.zeros(lead + (3 * self.n_eff, self.n_dof))
        for s, c, a in axes:
            st = self.steps[s]
            for l, _s_eff in enumerate(self.eff_steps):
                if st.drives[l]:
                    J[..., 3 * l:3 * l + 3, c] = np.cross(a, x[..., l, :] - Ps[s])
        for s, c, a in taxes:
            st = self.steps[s]
            for l in range(self.n_eff):
                if st.drives[l]:
                    J[..., 3 * l:3 * l + 3, c] = a
        return x, J


def _theta(sk: Skeleton, pose: Pose | ArrayLike) -> NDArray[np.float64]:
    th = pose.theta if isinstance(pose, Pose) else np.asarray(pose, dtype=float)
    if th.shape != (sk.n_dof,):
        raise ValueError(f"pose has shape {th.shape}; this skeleton has {sk.n_dof} DOF")
    return th


def jacobian(sk: Skeleton, pose: Pose | ArrayLike, chain: Chain) -> NDArray[np.float64]:
    """Analytic Jacobian ``J = ∂e/∂q`` ``(3·n_effectors, chain.n_dof)`` at ``pose``.

    Column ``k`` is ``a_k × (e − p_i)`` (rotations, radians) or ``W_p e_k`` (translations); units:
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
