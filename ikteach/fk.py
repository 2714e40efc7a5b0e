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

from .rotation import axis_rotation
from .skeleton import Motion, Pose, Skeleton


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


def local_rotations(sk: Skeleton, theta: NDArray[np.float64]) -> NDArray[np.float64]:
    """``L_i = C_i M_i C_i⁻¹`` for every bone: ``(…, bones, 3, 3)``."""
    lead = theta.shape[:-1]
    L = np.broadcast_to(np.eye(3), lead + (sk.n_bones, 3, 3)).copy()
    for i in range(sk.n_bones):
        idx = sk.rot_idx[i]
        if len(idx) == 0:
            continue
        M = axis_rotation(int(sk.rot_axes[i][0]), theta[..., idx[0]])
        for k in range(1, len(idx)):
            M = M @ axis_rotation(int(sk.rot_axes[i][k]), theta[..., idx[k]])
        L[..., i, :, :] = sk.C[i] @ M @ sk.Cinv[i]
    return L


def forward_kinematics(sk: Skeleton, pose: Pose | Motion | ArrayLike) -> FKResult:
    """World rotation and start/end point of every bone for one pose or a whole clip.

    ``pose``: a :class:`Pose`, a :class:`Motion`, or ``theta`` of shape ``(n_dof,)`` or
    ``(frames, n_dof)``. Units: those of the skeleton (file units times ``scale``).
    """
    theta = _theta_of(sk, pose)
    lead = theta.shape[:-1]
    L = local_rotations(sk, theta)
    W = np.empty_like(L)
    start = np.empty(lead + (sk.n_bones, 3))
    for i in range(sk.n_bones):
        p = int(sk.parent[i])
        t = np.broadcast_to(sk.offset[i], lead + (3,)).copy()
        ti = sk.trans_idx[i]
        if len(ti):
            t[..., sk.trans_axes[i]] += theta[..., ti]
        if p < 0:
            W[..., i, :, :] = L[..., i, :, :]
            start[..., i, :] = t
        else:
            W[..., i, :, :] = W[..., p, :, :] @ L[..., i, :, :]
            start[..., i, :] = start[..., p, :] + np.einsum("...ij,...j->...i", W[..., p, :, :], t)
    end = start + np.einsum("...bij,bj->...bi", W, sk.vector)
    return FKResult(sk, start, end, W)
