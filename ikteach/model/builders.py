"""Skeletons built in code: a planar n-link arm and a serial chain (for deriving the Jacobian)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..errors import InputError
from .bone import Bone
from .skeleton import Skeleton


def serial_chain(lengths: Sequence[float], directions: Sequence[Sequence[float]] | None = None,
                 dofs: Sequence[Sequence[str]] | None = None,
                 limits: Sequence[Sequence[tuple[float, float]]] | None = None,
                 names: Sequence[str] | None = None, name: str = "chain") -> Skeleton:
    """A fixed root followed by bones ``link1 … linkN`` in a line.

    ``lengths[i]`` in any length unit; ``directions[i]`` (normalised; default +x) in the rest frame;
    ``dofs[i]`` such as ``("rx", "ry", "rz")`` in ASF order (``M = Rz Ry Rx``; default ``("rz",)``);
    ``limits[i]`` ``(lo, hi)`` radians per DOF.
    """
    n = len(lengths)
    directions = directions if directions is not None else [(1.0, 0.0, 0.0)] * n
    dofs = dofs if dofs is not None else [("rz",)] * n
    names = names if names is not None else [f"link{i + 1}" for i in range(n)]
    if not (len(directions) == len(dofs) == len(names) == n):
        raise InputError("lengths, directions, dofs and names must have the same length")
    bones = [Bone(name="root", parent=None)]
    prev = "root"
    prev_vec = np.zeros(3)
    for i in range(n):
        d = np.asarray(directions[i], dtype=float)
        if d.shape != (3,) or not np.linalg.norm(d) > 0:
            raise InputError(f"direction {i} must be a non-zero 3-vector, got {directions[i]!r}")
        if not lengths[i] >= 0:
            raise InputError(f"length {i} must be >= 0, got {lengths[i]!r}")
        d = d / np.linalg.norm(d)
        lim = tuple(tuple(map(float, x)) for x in limits[i]) if limits is not None else ()
        bones.append(Bone(name=names[i], parent=prev, direction=tuple(d), length=float(lengths[i]),
                          dof=tuple(dofs[i]), limits=lim, offset=tuple(prev_vec)))  # type: ignore[arg-type]
        prev = names[i]
        prev_vec = float(lengths[i]) * d
    return Skeleton(bones, name=name, fmt="code")


def planar_arm(lengths: Sequence[float] = (1.0, 1.0), name: str = "planar arm") -> Skeleton:
    """An arm in the x–y plane: each link rotates about z (``rz``), at rest along +x.

    The end point of a 2-link arm is ``(l1 cos θ1 + l2 cos(θ1+θ2), l1 sin θ1 + l2 sin(θ1+θ2), 0)``.
    """
    return serial_chain(lengths, name=name)
