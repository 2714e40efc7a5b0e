"""Forward kinematics, one code path for ASF/AMC, BVH and skeletons built in code.

For bone ``i`` with parent ``p`` (for the root: ``W_p = I``, ``start_p = 0``)::

    M_i     = R(o_0, θ_o0) · R(o_1, θ_o1) · …        (rotational DOF in matrix order)
    W_i     = W_p · C_i · M_i · C_i⁻¹                  (world rotation)
    start_i = start_p + W_p · (t_i + τ_i)             (t_i = offset, τ_i = translation DOF)
    end_i   = start_i + W_i · v_i                     (v_i = length_i · d_i)

For ASF, ``t_i = v_p`` (and ``τ_i = 0`` below the root), so ``start_i = end_p``; for BVH,
``C_i = I`` and ``t_i`` is the joint's ``OFFSET``. Every line runs on all frames at once: the
Python loops go over bones, never over frames. Reference: notebook 2 of the course derives these
lines; Buss, *Introduction to Inverse Kinematics with Jacobian Transpose, Pseudoinverse and Damped
Least Squares methods* (2004), §2.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..model.rotation import axis_rotation
from ..model.skeleton import Motion, Pose, Skeleton, theta_of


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


def joint_rotation(sk: Skeleton, i: int, theta: NDArray[np.float64]) -> NDArray[np.float64]:
    """``M_i = R(o_0, θ_o0) · R(o_1, θ_o1) · …`` for bone ``i``: ``(…, 3, 3)`` for ``theta`` ``(…, n_dof)``
    (the identity for a bone without rotational DOF)."""
    R = [axis_rotation(int(axis), theta[..., k]) for axis, k in zip(sk.rot_axes[i], sk.rot_idx[i], strict=True)]
    if not R:
        return np.broadcast_to(np.eye(3), theta.shape[:-1] + (3, 3))
    M = R[0]
    for R_k in R[1:]:
        M = M @ R_k
    return M


def local_rotation(sk: Skeleton, i: int, theta: NDArray[np.float64]) -> NDArray[np.float64]:
    """``L_i = C_i M_i C_i⁻¹``: bone ``i``'s rotation relative to its parent, ``(…, 3, 3)``.

    Read from right to left: ``C_i⁻¹`` takes a vector into the bone's axis frame, ``M_i`` turns it
    there, ``C_i`` brings it back."""
    L_i: NDArray[np.float64] = sk.C[i] @ joint_rotation(sk, i, theta) @ sk.Cinv[i]
    return L_i


def translations(sk: Skeleton, theta: NDArray[np.float64]) -> NDArray[np.float64]:
    """``t_i + τ_i`` for every bone: ``(…, bones, 3)``, the offsets plus the translation DOF."""
    t = np.broadcast_to(sk.offset, theta.shape[:-1] + sk.offset.shape).copy()
    for i in range(sk.n_bones):
        for axis, k in zip(sk.trans_axes[i], sk.trans_idx[i], strict=True):
            t[..., i, axis] += theta[..., k]
    return t


def forward_kinematics(sk: Skeleton, pose: Pose | Motion | ArrayLike | None) -> FKResult:
    """World rotation and start/end point of every bone for one pose or a whole clip.

    ``pose``: a :class:`Pose`, a :class:`Motion`, ``theta`` of shape ``(n_dof,)`` or
    ``(frames, n_dof)``, or ``None`` (the rest pose). Units: those of the skeleton (file units
    times ``scale``). A wrong shape or a NaN raises :class:`~ikteach.errors.PoseError`.
    """
    theta = theta_of(sk, pose, frames=True)
    t = translations(sk, theta)
    W: list[NDArray[np.float64]] = []
    start: list[NDArray[np.float64]] = []
    for i in range(sk.n_bones):  # topological order: the parent is done before its children
        p = sk.parent[i]
        W_p = W[p] if p >= 0 else np.eye(3)
        start_p = start[p] if p >= 0 else np.zeros(3)
        W.append(W_p @ local_rotation(sk, i, theta))                   # W_i = W_p C_i M_i C_i⁻¹
        start.append(start_p + (W_p @ t[..., i, :, None])[..., 0])     # start_i = start_p + W_p (t_i + τ_i)
    W_all = np.stack(W, axis=-3)
    start_all = np.stack(start, axis=-2)
    end = start_all + (W_all @ sk.vector[:, :, None])[..., 0]          # end_i = start_i + W_i v_i
    return FKResult(sk, start_all, end, W_all)
