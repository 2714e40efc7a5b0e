"""Forward kinematics (DESIGN.md §2), one code path for ASF/AMC, BVH and skeletons built in code.

For bone ``i`` with parent ``p`` (root: ``W_p = I``, ``P_p = 0``)::

    M_i     = R(o_0, θ_o0) · R(o_1, θ_o1) · …        (rotational DOF in matrix order)
    W_i     = W_p · C_i · M_i · C_i⁻¹                  (world rotation)
    start_i = start_p + W_p · (t_i + τ_i)             (t_i = offset, τ_i = translation DOF)
    end_i   = start_i + W_i · v_i                     (v_i = length_i · d_i)

For ASF, ``t_i = v_p`` so ``start_i = end_p``. Vectorised over any number of poses.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..model.rotation import axis_rotation
from ..model.skeleton import Motion, Pose, Skeleton


@dataclass(frozen=True)
class FKResult:
    """World pose of every bone: ``start``/``end`` ``(…, bones, 3)``, ``rotation`` ``(…, bones, 3, 3)``.

    ``…`` is empty for one pose and ``(frames,)`` for a motion or a 2-D ``theta``.
    """

    skeleton: Skeleton
    start: NDArray[np.float64]
    end: NDArray[np.float64]
    rotation: NDArray[np.float64]

    def end_of(self, bone: str) -> NDArray[np.float64]:
        """End point of ``bone`` (``(3,)``, or ``(frames, 3)``)."""
        return self.end[..., self.skeleton.index(bone), :]

    def start_of(self, bone: str) -> NDArray[np.float64]:
        return self.start[..., self.skeleton.index(bone), :]

    def rotation_of(self, bone: str) -> NDArray[np.float64]:
        return self.rotation[..., self.skeleton.index(bone), :, :]

    def bounding_box(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """``(lo, hi)`` corners over all bone points (and frames)."""
        pts = np.concatenate([self.start.reshape(-1, 3), self.end.reshape(-1, 3)])
        return pts.min(axis=0), pts.max(axis=0)


def _theta_of(sk: Skeleton, pose: Pose | Motion | ArrayLike) -> NDArray[np.float64]:
    if isinstance(pose, Pose):
        return pose.theta
    if isinstance(pose, Motion):
        return pose.frames
    th = np.asarray(pose, dtype=float)
    if th.shape[-1:] != (sk.n_dof,) or th.ndim > 2:
        raise ValueError(f"theta has shape {th.shape}; expected ({sk.n_dof},) or (frames, {sk.n_dof})")
    return th


@dataclass(frozen=True)
class _Plan:
    """Index arrays that make FK a few batched array operations (no Python loop over frames).

    ``c_identity[i]``: bone ``i``'s ``C`` is the identity (BVH, built in code), so ``C M C⁻¹ = M``.
    ``trans_*``: bone, axis and theta index of every translational DOF. ``levels``: the bones
    grouped by depth in the tree (with their parents), so a whole level is composed at once.
    """

    c_identity: NDArray[np.bool_]
    trans_bone: NDArray[np.intp]
    trans_axis: NDArray[np.intp]
    trans_dof: NDArray[np.intp]
    levels: tuple[tuple[NDArray[np.intp], NDArray[np.intp]], ...]


def _plan(sk: Skeleton) -> _Plan:
    B = sk.n_bones
    c_identity = np.all(sk.C == np.eye(3), axis=(1, 2))
    tb = [i for i in range(B) for _ in sk.trans_idx[i]]
    ta = [int(a) for i in range(B) for a in sk.trans_axes[i]]
    td = [int(j) for i in range(B) for j in sk.trans_idx[i]]
    depth = np.zeros(B, dtype=np.intp)
    for i in range(1, B):  # topological order: the parent's depth is already known
        depth[i] = depth[sk.parent[i]] + 1
    levels = []
    for d in range(1, int(depth.max(initial=0)) + 1):
        idx = np.flatnonzero(depth == d)
        levels.append((idx, sk.parent[idx].astype(np.intp)))
    return _Plan(c_identity, np.array(tb, dtype=np.intp), np.array(ta, dtype=np.intp),
                 np.array(td, dtype=np.intp), tuple(levels))


def local_rotations(sk: Skeleton, theta: NDArray[np.float64], plan: _Plan | None = None) -> NDArray[np.float64]:
    """``L_i = C_i M_i C_i⁻¹`` for every bone: ``(…, bones, 3, 3)``; ``M_i`` in matrix order.

    One batched product per (bone, rotation) over all frames at once; bones with fewer rotations
    do no identity products (cheaper than padding every bone to three rotations).
    """
    plan = plan or _plan(sk)
    lead = theta.shape[:-1]
    L = np.empty(lead + (sk.n_bones, 3, 3))
    for i in range(sk.n_bones):
        idx = sk.rot_idx[i]
        if len(idx) == 0:
            L[..., i, :, :] = np.eye(3)
            continue
        M = axis_rotation(int(sk.rot_axes[i][0]), theta[..., idx[0]])
        for k in range(1, len(idx)):
            M = M @ axis_rotation(int(sk.rot_axes[i][k]), theta[..., idx[k]])
        L[..., i, :, :] = M if plan.c_identity[i] else sk.C[i] @ M @ sk.Cinv[i]
    return L


def forward_kinematics(sk: Skeleton, pose: Pose | Motion | ArrayLike) -> FKResult:
    """World rotation and start/end point of every bone for one pose or a whole clip.

    ``pose``: a :class:`Pose`, a :class:`Motion`, or ``theta`` of shape ``(n_dof,)`` or
    ``(frames, n_dof)``. Units: those of the skeleton (file units times ``scale``).
    Vectorised: the Python loops run over bones and tree depth levels, never over frames.
    """
    theta = _theta_of(sk, pose)
    plan = _plan(sk)
    lead = theta.shape[:-1]
    L = local_rotations(sk, theta, plan)
    t = np.broadcast_to(sk.offset, lead + (sk.n_bones, 3)).copy()  # t_i + τ_i
    if len(plan.trans_dof):
        t[..., plan.trans_bone, plan.trans_axis] += theta[..., plan.trans_dof]
    W = np.empty_like(L)
    start = np.empty(lead + (sk.n_bones, 3))
    W[..., 0, :, :] = L[..., 0, :, :]
    start[..., 0, :] = t[..., 0, :]
    for idx, par in plan.levels:
        Wp = W[..., par, :, :]
        W[..., idx, :, :] = Wp @ L[..., idx, :, :]
        start[..., idx, :] = start[..., par, :] + (Wp @ t[..., idx, :, None])[..., 0]
    end = start + (W @ sk.vector[:, :, None])[..., 0]
    return FKResult(sk, start, end, W)
