"""The Jacobian's columns by hand: the world axis and pivot of every DOF, and the 3-per-bone layout.

For a rotation DOF ``k`` of bone ``i`` the column of one effector ``e`` is ``a_k × (e − p_i)``
(the world rotation axis ``a_k`` through the bone's pivot ``p_i``); :func:`dof_axes` gives the
``a_k`` and ``p_i`` so a notebook can build ``J`` piece by piece. :func:`with_all_rotations`
widens bones to all three rotational DOF (the "3 columns per bone" layout of some course
frameworks) without changing any pose's forward kinematics.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import replace

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import ParameterError
from ..kinematics.chain import Chain
from ..kinematics.fk import forward_kinematics
from ..model.rotation import axis_rotation
from ..model.skeleton import Pose, Skeleton, theta_of

Array = NDArray[np.float64]


def dof_axes(sk: Skeleton, pose: Pose | ArrayLike, chain: Chain) -> tuple[Array, Array]:
    """World rotation axes ``a_k`` and pivots ``p_k`` of the chain's DOF, each ``(n_dof, 3)``.

    For Euler angles ``M = R(o_0) R(o_1) R(o_2)`` (matrix order) acting in ``G = W_p C_i``::

        a_0 = G e_o0,   a_1 = G R_o0 e_o1,   a_2 = G R_o0 R_o1 e_o2,   p = start_i

    (the axis of each angle is read off after the rotations before it in the matrix order, in the
    frame of the parent times the bone's axis matrix). A translation DOF gets its world direction
    ``W_p e_k`` and a NaN pivot. With these, ``J[:, k] = a_k × (e − p_k)`` is
    :func:`ikteach.jacobian` for one effector, written out so the notebooks can change one piece
    of it and measure the mistake.
    """
    th = theta_of(sk, pose)
    fk = forward_kinematics(sk, th)
    axes = np.zeros((chain.n_dof, 3))
    piv = np.full((chain.n_dof, 3), np.nan)
    col = {int(k): j for j, k in enumerate(chain.dof)}
    eye = np.eye(3)
    for k, j in col.items():
        b = int(sk.dof_bone[k])
        p = int(sk.parent[b])
        Wp = fk.rotation[p] if p >= 0 else eye
        if not sk.dof_is_rot[k]:
            axes[j] = Wp[:, sk.trans_axes[b][list(sk.trans_idx[b]).index(k)]]
            continue
        G = Wp @ sk.C[b]
        for ax, kk in zip(sk.rot_axes[b], sk.rot_idx[b], strict=True):
            if int(kk) == k:
                axes[j] = G[:, int(ax)]
                break
            G = G @ axis_rotation(int(ax), th[kk])
        piv[j] = fk.start[b]
    return axes, piv


def with_all_rotations(sk: Skeleton, bones: Iterable[str]) -> Skeleton:
    """A copy of ``sk`` in which each of ``bones`` has all three rotational DOF ``rx ry rz``
    (the ones it lacked fixed at 0, so the FK of every pose is unchanged), without limits.

    ``Pose.from_dict(sk3, pose.as_dict())`` carries a pose across. This is the "3 columns per
    bone" Jacobian layout (e.g. 3 × 27 for a 9-bone chain) of some course frameworks.
    """
    names = set(bones)
    out = []
    for b in sk.bones:
        if b.name in names and any(d in ("rx", "ry", "rz") for d in b.dof):
            if b.rotation_order is not None or any(d.startswith("t") for d in b.dof):
                raise ParameterError(f"bone {b.name!r}: only ASF-style rotational bones can be widened")
            out.append(replace(b, dof=("rx", "ry", "rz"), limits=()))
        else:
            out.append(b)
    return sk.with_bones(out)
