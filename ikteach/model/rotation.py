"""Elementary rotations and their products (vectorised over leading axes), and the ASF ``axis`` rotation.

``Rx(a)``, ``Ry(a)``, ``Rz(a)`` are the right-handed rotations about the fixed x, y, z axes by ``a``
radians (column vectors, ``v' = R v``). A bone's joint rotation is their product in *matrix*
order, ``M = R(o_0) · R(o_1) · …`` (see :mod:`ikteach.model.bone`).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

AXIS_INDEX = {"x": 0, "y": 1, "z": 2}


def axis_rotation(axis: int, angle: ArrayLike) -> NDArray[np.float64]:
    """Rotation about coordinate axis ``axis`` (0 = x, 1 = y, 2 = z) by ``angle`` radians.

    ``angle`` may be an array of shape ``S``; the result has shape ``S + (3, 3)``.
    """
    a = np.asarray(angle, dtype=float)
    c, s = np.cos(a), np.sin(a)
    R = np.zeros(a.shape + (3, 3))
    i, j = (axis + 1) % 3, (axis + 2) % 3
    R[..., axis, axis] = 1.0
    R[..., i, i] = c
    R[..., j, j] = c
    R[..., i, j] = -s
    R[..., j, i] = s
    return R


def Rx(a: ArrayLike) -> NDArray[np.float64]:
    """``Rx(a) = [[1,0,0],[0,cos a,-sin a],[0,sin a,cos a]]``."""
    return axis_rotation(0, a)


def Ry(a: ArrayLike) -> NDArray[np.float64]:
    """``Ry(a) = [[cos a,0,sin a],[0,1,0],[-sin a,0,cos a]]``."""
    return axis_rotation(1, a)


def Rz(a: ArrayLike) -> NDArray[np.float64]:
    """``Rz(a) = [[cos a,-sin a,0],[sin a,cos a,0],[0,0,1]]``."""
    return axis_rotation(2, a)


def euler(axes: Sequence[int], angles: ArrayLike) -> NDArray[np.float64]:
    """Product ``R(axes[0], angles[..., 0]) · R(axes[1], angles[..., 1]) · …`` (matrix order).

    ``angles`` has shape ``S + (len(axes),)``; the result ``S + (3, 3)``. No axes gives identity.
    ``euler([2, 1, 0], [g, b, a]) = Rz(g) · Ry(b) · Rx(a)``: a bone's ``M`` from its ``rot_axes``.
    """
    ang = np.asarray(angles, dtype=float)
    R = np.broadcast_to(np.eye(3), ang.shape[:-1] + (3, 3)).copy()
    for k, ax in enumerate(axes):
        R = R @ axis_rotation(ax, ang[..., k])
    return R


def order_matrix(order: str, angles: Sequence[float]) -> NDArray[np.float64]:
    """Rotation for an ASF ``axis ax ay az ORDER`` line: the fixed-axis rotations apply in ``ORDER``.

    ``order_matrix("XYZ", (ax, ay, az)) = Rz(az) · Ry(ay) · Rx(ax)`` (angles in radians, indexed
    by axis x, y, z whatever the order).
    """
    idx = [AXIS_INDEX[ch] for ch in order.lower()]
    R = np.eye(3)
    for ax in idx:  # each later rotation multiplies on the left
        R = axis_rotation(ax, angles[ax]) @ R
    return R
