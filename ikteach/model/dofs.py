"""Where every degree of freedom (DOF) of a skeleton sits in the flat pose vector ``theta``.

Entry ``k`` of ``theta`` is DOF ``names[k] = (bone, dof)``: bones in topological order, each
bone's DOF in file order. For bone ``i``, ``rot_idx[i]`` are the ``theta`` indices of its
rotations in *matrix* order (``M_i = R(rot_axes[i][0], θ[rot_idx[i][0]]) · …``) and
``trans_idx[i]`` those of its translations (``τ_i[trans_axes[i][j]] = θ[trans_idx[i][j]]``).
Rotations are in radians, translations in skeleton length units; limits ``(lower, upper)`` in
the same units, ``∓inf`` where the file gives none.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from .bone import DOF_AXIS, ROT_DOFS, TRANS_DOFS, Bone


@dataclass(frozen=True)
class BoneDofs:
    """One bone's DOF: their ``theta`` indices (file order), rotations in matrix order, translations."""

    dofs: NDArray[np.intp]
    rot_idx: NDArray[np.intp]
    rot_axes: NDArray[np.intp]
    trans_idx: NDArray[np.intp]
    trans_axes: NDArray[np.intp]


def bone_dofs(b: Bone, start: int) -> BoneDofs:
    """The DOF of bone ``b`` whose first DOF is entry ``start`` of ``theta``."""
    pos: dict[str, int] = {}
    for k, d in enumerate(b.dof):
        if d not in DOF_AXIS:
            raise InputError(f"bone {b.name!r}: unknown DOF {d!r}")
        if d in pos:
            raise InputError(f"bone {b.name!r}: DOF {d!r} listed twice")
        pos[d] = start + k
    rot = list(b.matrix_order())
    if not set(rot) <= set(pos) & set(ROT_DOFS):
        raise InputError(f"bone {b.name!r}: rotation order {rot} names rotations it does not have (DOF {b.dof})")
    trans = [d for d in b.dof if d in TRANS_DOFS]
    return BoneDofs(np.arange(start, start + len(b.dof), dtype=np.intp),
                    np.array([pos[d] for d in rot], dtype=np.intp), np.array([DOF_AXIS[d] for d in rot], dtype=np.intp),
                    np.array([pos[d] for d in trans], dtype=np.intp),
                    np.array([DOF_AXIS[d] for d in trans], dtype=np.intp))


def _limits(b: Bone) -> list[tuple[float, float]]:
    if not b.limits:
        return [(-np.inf, np.inf)] * len(b.dof)
    if len(b.limits) < len(b.dof):
        raise InputError(f"bone {b.name!r} has {len(b.limits)} limits for {len(b.dof)} DOF")
    return [(float(lo), float(hi)) for lo, hi in b.limits[:len(b.dof)]]


@dataclass(frozen=True)
class DofLayout:
    """The DOF of a whole skeleton (bones in topological order): per bone (lists over bones, as in
    :class:`BoneDofs`) and per ``theta`` entry (``names``, ``is_rot``, ``lower``, ``upper``)."""

    names: list[tuple[str, str]]
    bone_dofs: list[NDArray[np.intp]]
    rot_idx: list[NDArray[np.intp]]
    rot_axes: list[NDArray[np.intp]]
    trans_idx: list[NDArray[np.intp]]
    trans_axes: list[NDArray[np.intp]]
    is_rot: NDArray[np.bool_]
    lower: NDArray[np.float64]
    upper: NDArray[np.float64]

    @classmethod
    def of(cls, bones: Sequence[Bone]) -> DofLayout:
        names: list[tuple[str, str]] = []
        per_bone: list[BoneDofs] = []
        limits: list[tuple[float, float]] = []
        for b in bones:
            per_bone.append(bone_dofs(b, len(names)))
            names += [(b.name, d) for d in b.dof]
            limits += _limits(b)
        lim = np.array(limits, dtype=float).reshape(len(names), 2)
        return cls(names, [d.dofs for d in per_bone], [d.rot_idx for d in per_bone], [d.rot_axes for d in per_bone],
                   [d.trans_idx for d in per_bone], [d.trans_axes for d in per_bone],
                   np.array([d in ROT_DOFS for _, d in names], dtype=bool), lim[:, 0].copy(), lim[:, 1].copy())
