"""One bone (ASF) or joint (BVH) as a record, and the names of the degrees of freedom (DOF).

A bone ``i`` has

* ``offset`` ``t_i``: where its pivot sits relative to its parent's pivot, in the parent's frame
  (ASF: the parent's bone vector ``length_p · d_p``; BVH: the joint's ``OFFSET``; root: ``position``);
* ``vector`` ``v_i = length_i · d_i``: the bone itself, in the global rest frame;
* ``C_i``: the ASF ``axis`` rotation (identity for BVH and for skeletons built in code);
* its DOF, in file order (``rx ry rz`` …, ``tx ty tz`` for translations), and ``rotation_order``:
  the rotational DOF in *matrix* order, so ``M_i = R(rotation_order[0]) · R(rotation_order[1]) · …``
  (ASF ``dof rx ry rz`` gives ``("rz", "ry", "rx")``: the first listed angle acts first, so it
  stands on the right; BVH ``Zrotation Xrotation Yrotation`` gives ``("rz", "rx", "ry")``).

Reference: the Acclaim ASF/AMC skeleton and motion format, as used by the CMU Graphics Lab
Motion Capture Database (mocap.cs.cmu.edu), and the Biovision BVH format.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .rotation import order_matrix

ROT_DOFS = ("rx", "ry", "rz")
TRANS_DOFS = ("tx", "ty", "tz")
DOF_AXIS = {"rx": 0, "ry": 1, "rz": 2, "tx": 0, "ty": 1, "tz": 2}


@dataclass(frozen=True)
class Bone:
    """One bone (ASF) or joint (BVH). Angles in radians, lengths in skeleton units."""

    name: str
    parent: str | None
    direction: tuple[float, float, float] = (0.0, 0.0, 0.0)
    length: float = 0.0
    axis: tuple[float, float, float] = (0.0, 0.0, 0.0)
    axis_order: str = "XYZ"
    dof: tuple[str, ...] = ()
    limits: tuple[tuple[float, float], ...] = ()
    offset: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rotation_order: tuple[str, ...] | None = None
    id: int | None = None

    @property
    def vector(self) -> NDArray[np.float64]:
        """``length · direction``: the bone in the global rest frame."""
        v: NDArray[np.float64] = self.length * np.asarray(self.direction, dtype=float)
        return v

    @property
    def C(self) -> NDArray[np.float64]:
        """The ``axis`` rotation ``C`` (``XYZ`` → ``Rz(az) Ry(ay) Rx(ax)``)."""
        return order_matrix(self.axis_order, self.axis)

    def matrix_order(self) -> tuple[str, ...]:
        """Rotational DOF in matrix order (default: ASF, the reverse of file order)."""
        if self.rotation_order is not None:
            return self.rotation_order
        return tuple(d for d in reversed(self.dof) if d in ROT_DOFS)
