"""Where the numbers of an AMC bone line go: one :class:`AmcSlot` per bone, in a :class:`AmcLayout`.

A bone line ``name v1 v2 …`` carries the bone's DOF values in the order of its ASF ``dof`` line
(the root's in ``:root order``).

**:FORCE-ALL-JOINTS-BE-3DOF** (written by CMU's mocapPlayer, ``Motion::writeAMCfile``) is read as
mocapPlayer reads it: ``Motion::readAMCfile`` calls ``Skeleton::enableAllRotationalDOFs`` on that
keyword, which gives every bone with any DOF the rotations it lacks (``rx``, ``ry``, ``rz``, in
that order, each appended after the bone's own DOF), and every value of the line is applied;
mocapPlayer's ``DisplaySkeleton::DrawBone`` composes the rotation as ``M = Rz · Ry · Rx``.
:func:`all_rotations` builds that skeleton: each bone that lacks a rotation gets DOF
``(own translations…, rx, ry, rz)`` (the Acclaim composition of ``rx ry rz`` is ``Rz · Ry · Rx``;
an added rotation has no limits), the others are unchanged, and the slot of such a bone maps the
values in the file's order (own DOF, then the added rotations) onto those DOF. Reference:
CMU Graphics Lab mocapPlayer (``skeleton.cpp``, ``motion.cpp``, ``displaySkeleton.cpp``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from ..model.skeleton import ROT_DOFS, Bone, Skeleton
from .asf_link import Names


@dataclass(frozen=True)
class AmcHeader:
    """The keywords before the first frame."""

    degrees: bool = True
    fully_specified: bool = False
    force_3dof: bool = False


@dataclass(frozen=True)
class AmcSlot:
    """One bone's line: ``width`` values; value ``k`` goes to column ``cols[k]`` of ``theta``."""

    name: str
    width: int
    cols: tuple[int, ...]


@dataclass(frozen=True)
class AmcLayout:
    """All bones' slots; arrays for the vectorised scatter of a chunk of lines into frames.
    ``skeleton`` is the skeleton of the motion (under :FORCE-ALL-JOINTS-BE-3DOF: :func:`all_rotations`)."""

    skeleton: Skeleton
    slots: tuple[AmcSlot, ...]
    n_dof: int
    widths: NDArray[np.intp]
    colmap: NDArray[np.intp]
    is_rot: NDArray[np.bool_]
    expected: int

    def index(self) -> dict[str, int]:
        return {s.name: k for k, s in enumerate(self.slots)}


def added_rotations(bone: Bone) -> tuple[str, ...]:
    """The rotations mocapPlayer's ``enableAllRotationalDOFs`` adds to ``bone`` (x, y, z order):
    those it lacks, if it has any DOF at all."""
    return tuple(d for d in ROT_DOFS if d not in bone.dof) if bone.dof else ()


def _three_rotations(bone: Bone) -> Bone:
    added = added_rotations(bone)
    if not added:
        return bone
    dof = tuple(d for d in bone.dof if d not in ROT_DOFS) + ROT_DOFS
    limits = dict(zip(bone.dof, bone.limits, strict=False))
    lim = tuple(limits.get(d, (-math.inf, math.inf)) for d in dof) if bone.limits else ()
    return replace(bone, dof=dof, limits=lim, rotation_order=None)


def all_rotations(sk: Skeleton) -> Skeleton:
    """``sk`` as mocapPlayer's ``Skeleton::enableAllRotationalDOFs`` leaves it: every bone with DOF
    gets the rotations it lacks, and each such bone becomes ``dof (translations…) rx ry rz`` with
    ``M = Rz · Ry · Rx``. ``meta["added_dof"]`` names the added DOF (``{bone: ("ry", "rz")}``) and
    ``meta["amc_3dof_order"]`` keeps the order of the values on that bone's lines (own DOF, then the
    added ones), so the same file read with this skeleton gives the same motion. ``sk`` itself when
    no bone lacks a rotation."""
    added = {b.name: added_rotations(b) for b in sk.bones if added_rotations(b)}
    if not added:
        return sk
    order = {b.name: b.dof + added[b.name] for b in sk.bones if b.name in added}
    return Skeleton([_three_rotations(b) for b in sk.bones], name=sk.name, source=sk.source, scale=sk.scale,
                    fmt=sk.fmt, meta={**dict(sk.meta), "added_dof": added, "amc_3dof_order": order})


def _line_dof(sk: Skeleton, bone: Bone, force_3dof: bool) -> tuple[str, ...]:
    """The DOF of the values on ``bone``'s lines, in file order."""
    if not force_3dof:
        return bone.dof
    known = sk.meta.get("amc_3dof_order")
    if isinstance(known, dict) and bone.name in known:
        return tuple(known[bone.name])
    return bone.dof + added_rotations(bone)


def _slot(sk: Skeleton, out: Skeleton, i: int, force_3dof: bool) -> AmcSlot:
    bone = sk.bones[i]
    line = _line_dof(sk, bone, force_3dof)
    return AmcSlot(bone.name, len(line), tuple(out.dof_index(bone.name, d) for d in line))


def layout(sk: Skeleton, header: AmcHeader) -> AmcLayout:
    """The slots of every bone of ``sk`` for a file with this ``header``."""
    out = all_rotations(sk) if header.force_3dof else sk
    slots = tuple(_slot(sk, out, i, header.force_3dof) for i in range(sk.n_bones))
    widths = np.array([s.width for s in slots], dtype=np.intp)
    colmap = np.full((len(slots), max(1, int(widths.max(initial=0)))), out.n_dof, dtype=np.intp)
    for k, s in enumerate(slots):
        colmap[k, : s.width] = s.cols
    is_rot = np.append(out.dof_is_rot, False)
    return AmcLayout(out, slots, out.n_dof, widths, colmap, is_rot, int(np.count_nonzero(widths)))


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
