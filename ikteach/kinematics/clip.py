"""Forward kinematics of a whole clip in blocks of frames: a fixed memory budget, however long the clip.

:func:`clip_bounds` gives the bounding box of every bone's start and end point over all frames,
the numbers ``forward_kinematics(sk, frames).bounding_box()`` gives (tested equal), without ever
holding more than one block of world rotations. The formulas are those of
:mod:`ikteach.kinematics.fk`::

    W_i     = W_p · C_i · R(o_0, θ_o0) · R(o_1, θ_o1) · … · C_i⁻¹
    start_i = start_p + W_p · (t_i + τ_i)
    end_i   = start_i + W_i · v_i

written with the frames on the *last* axis (a rotation is a ``(3, 3, n)`` array), so every step is
an elementwise product of contiguous rows. Multiplying by an axis rotation only mixes two
columns: with ``(i, j)`` the two other axes, ``(W·R)[:, i] = c·W[:, i] + s·W[:, j]`` and
``(W·R)[:, j] = c·W[:, j] − s·W[:, i]`` (``c = cos θ``, ``s = sin θ``).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..model.skeleton import Skeleton

F64 = NDArray[np.float64]
BUDGET = 64 * 2**20  # bytes of world rotations and points per block


def _times_axis(W: F64, axis: int, c: F64, s: F64, inplace: bool) -> F64:
    """``W · R(axis, θ)`` for ``W`` of shape ``(3, 3, n)``, with ``c = cos θ``, ``s = sin θ`` ``(n,)``
    (in place when ``inplace``): column ``axis`` stays, the other two mix."""
    i, j = (axis + 1) % 3, (axis + 2) % 3
    wi, wj = W[:, i], W[:, j]
    if inplace:
        out, wi = W, wi.copy()
    else:
        out = np.empty_like(W)
        out[:, axis] = W[:, axis]
    out[:, i] = wi * c + wj * s
    out[:, j] = wj * c - wi * s
    return out


def _apply(W: F64, v: F64) -> F64:
    """``W · v`` for ``W`` ``(3, 3, n)`` and ``v`` ``(3,)`` or ``(3, n)``: ``(3, n)``."""
    out: F64 = W[:, 0] * v[0] + W[:, 1] * v[1] + W[:, 2] * v[2]
    return out


def _world_rotation(sk: Skeleton, i: int, Wp: F64, cos: F64, sin: F64) -> F64:
    """``W_i = W_p C_i M_i C_i⁻¹`` for one block (``cos``, ``sin``: of every DOF, ``(n_dof, n)``)."""
    C = sk.C[i]
    identity = bool(np.array_equal(C, np.eye(3)))
    W = Wp if identity else np.einsum("rkn,kc->rcn", Wp, C)
    for m, (axis, k) in enumerate(zip(sk.rot_axes[i], sk.rot_idx[i], strict=True)):
        W = _times_axis(W, int(axis), cos[k], sin[k], inplace=m > 0 or not identity)
    return W if identity else np.einsum("rkn,kc->rcn", W, sk.Cinv[i])


def block_points(sk: Skeleton, theta: F64) -> tuple[F64, F64]:
    """``(start, end)`` of every bone for a block of poses ``theta`` ``(n, n_dof)``, each ``(bones, 3, n)``."""
    th = np.ascontiguousarray(theta.T)
    n = th.shape[1]
    cos, sin = np.cos(th), np.sin(th)
    start = np.empty((sk.n_bones, 3, n))
    end = np.empty((sk.n_bones, 3, n))
    W: list[F64] = []
    eye = np.broadcast_to(np.eye(3)[:, :, None], (3, 3, n))
    for i in range(sk.n_bones):
        p = int(sk.parent[i])
        Wp = eye if p < 0 else W[p]
        t: F64 = sk.offset[i]  # (3,), or (3, n) with translation DOF: t_i + τ_i
        if len(sk.trans_idx[i]):
            t = np.repeat(sk.offset[i][:, None], n, axis=1)
            for axis, k in zip(sk.trans_axes[i], sk.trans_idx[i], strict=True):
                t[int(axis)] += th[k]
        start[i] = (t if t.ndim == 2 else t[:, None]) if p < 0 else start[p] + _apply(Wp, t)
        W.append(_world_rotation(sk, i, Wp, cos, sin))
        end[i] = start[i] + _apply(W[i], sk.vector[i])
    return start, end


def clip_bounds(sk: Skeleton, frames: F64, budget: int = BUDGET) -> tuple[F64, F64]:
    """``(lo, hi)``: the corners of the box around every bone's start and end over all ``frames``
    (``(n_frames, n_dof)``, at least one), computed ``budget`` bytes at a time."""
    per_frame = sk.n_bones * 8 * (9 * 3 + 3 * 4)  # W, its temporaries, start, end, t
    block = max(1, budget // per_frame)
    lo = np.full(3, np.inf)
    hi = np.full(3, -np.inf)
    for a in range(0, len(frames), block):
        start, end = block_points(sk, frames[a: a + block])
        for pts in (start, end):
            lo = np.minimum(lo, pts.min(axis=(0, 2)))
            hi = np.maximum(hi, pts.max(axis=(0, 2)))
    return lo, hi
