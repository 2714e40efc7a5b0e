"""Where the numbers of an AMC bone line go: one :class:`AmcSlot` per bone, in a :class:`AmcLayout`.

A bone line ``name v1 v2 …`` carries the bone's DOF values in the order of its ASF ``dof`` line
(the root's in ``:root order``). Under ``:FORCE-ALL-JOINTS-BE-3DOF`` (written by CMU's
mocapPlayer) every bone that has any DOF carries three more rotations: its own DOF first, then
each of ``rx ry rz`` it does not have, in that order (mocapPlayer's
``Skeleton::enableAllRotationalDOFs``); those extra values have no place in the skeleton and are
dropped (they are zero, or round-off, in the files mocapPlayer writes).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..model.skeleton import ROT_DOFS, Skeleton
from .asf_link import Names


@dataclass(frozen=True)
class AmcHeader:
    """The keywords before the first frame."""

    degrees: bool = True
    fully_specified: bool = False
    force_3dof: bool = False


@dataclass(frozen=True)
class AmcSlot:
    """One bone's line: ``width`` values; value ``k`` goes to column ``cols[k]`` of ``theta``
    (``n_dof`` — one column past the skeleton's — for a dropped value)."""

    name: str
    width: int
    cols: tuple[int, ...]


@dataclass(frozen=True)
class AmcLayout:
    """All bones' slots; arrays for the vectorised scatter of a chunk of lines into frames."""

    slots: tuple[AmcSlot, ...]
    n_dof: int
    widths: NDArray[np.intp]
    colmap: NDArray[np.intp]
    is_rot: NDArray[np.bool_]
    expected: int

    def index(self) -> dict[str, int]:
        return {s.name: k for k, s in enumerate(self.slots)}


def _slot(sk: Skeleton, i: int, force_3dof: bool) -> AmcSlot:
    bone = sk.bones[i]
    cols = tuple(int(c) for c in sk.bone_dofs[i])
    extra = [d for d in ROT_DOFS if d not in bone.dof] if (force_3dof and bone.dof) else []
    return AmcSlot(bone.name, len(cols) + len(extra), cols + (sk.n_dof,) * len(extra))


def layout(sk: Skeleton, header: AmcHeader) -> AmcLayout:
    """The slots of every bone of ``sk`` for a file with this ``header``."""
    slots = tuple(_slot(sk, i, header.force_3dof) for i in range(sk.n_bones))
    widths = np.array([s.width for s in slots], dtype=np.intp)
    colmap = np.full((len(slots), max(1, int(widths.max(initial=0)))), sk.n_dof, dtype=np.intp)
    for k, s in enumerate(slots):
        colmap[k, : s.width] = s.cols
    is_rot = np.append(sk.dof_is_rot, False)
    return AmcLayout(slots, sk.n_dof, widths, colmap, is_rot, int(np.count_nonzero(widths)))


class BoneIndex:
    """Bone name → slot: exact names from a dict (the fast path), else case-insensitively when
    that is unambiguous (remembered, so the next line with that spelling is fast too)."""

    def __init__(self, lay: AmcLayout) -> None:
        self.exact = lay.index()
        self.names = Names(list(self.exact))

    def lookup(self, name: str) -> int | None:
        k = self.exact.get(name)
        if k is None:
            real = self.names.resolve(name)
            k = self.exact.get(real) if real is not None else None
            if k is not None:
                self.exact[name] = k
        return k
