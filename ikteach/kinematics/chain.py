"""Chains and effectors: which DOF the IK may move, and which points it drives.

A chain is given by a start bone and one or more end bones (the effectors). Its movable bones are
those on the tree path between them, as the course framework builds it: end → … → start, going
through the root when ``start`` is on another branch. Under the fixed-root convention only the
ancestors of an end bone move its end point, so path bones that are not ancestors (the branch
from the root down to ``start``) get zero Jacobian columns. Options:

* ``root_translation=True`` adds the root's ``tx ty tz`` as three prismatic DOF (columns
  ``e_x, e_y, e_z``);
* ``exclude=[("rhumerus", "ry"), "rwrist", …]`` switches DOF (or whole bones) off;
* ``pin=["ltoes"]`` keeps bones where they stand: each is an extra effector whose target is its
  position at the start of a solve. Effectors stack their Jacobians and errors row-wise.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from ..errors import IKTeachError
from ..model.skeleton import TRANS_DOFS, Skeleton


def tree_path(sk: Skeleton, start: str, end: str) -> list[str]:
    """Bones on the tree path from ``end`` up to ``start`` (both included), end first.

    When ``start`` is not an ancestor of ``end`` the path climbs from ``end`` to their lowest
    common ancestor and then descends to ``start``.
    """
    up_end = sk.ancestors(end)
    up_start = sk.ancestors(start)
    common = next(b for b in up_end if b in set(up_start))
    a = up_end[: up_end.index(common) + 1]
    b = up_start[: up_start.index(common)]
    return a + list(reversed(b))


def default_chain_bones(sk: Skeleton, start: str | None = "lowerback", end: str | None = "rfingers") -> tuple[str, str]:
    """``(start, end)``: the asked bones when the skeleton has them, else the root's child on the
    way to the deepest leaf, and that leaf (e.g. a BVH skeleton's finger or toe)."""
    if start in sk.names and end in sk.names:
        return str(start), str(end)
    deepest = max(sk.names, key=sk.depth)  # first of the deepest, in file order
    anc = sk.ancestors(deepest)
    s = start if start in sk.names and start in anc else (anc[-2] if len(anc) >= 2 else deepest)
    e = end if end in sk.names else deepest
    return str(s), str(e)


class Chain:
    """The DOF an IK solve may change and the effector bones it drives.

    ``chain.dof`` are indices into ``theta`` (``sk.dof_names``), ``chain.n_dof`` their number,
    ``chain.bones`` the path bones (end first), ``chain.effectors`` the end bones followed by the
    pinned ones. ``chain.reach`` is the summed length of the bones between the first pivot and
    each effector's end (the longest), in skeleton units.
    """

    def __init__(self, sk: Skeleton, start: str | None = None, end: str | Sequence[str] | None = None, *,
                 root_translation: bool = False, exclude: Sequence[str | tuple[str, str]] = (),
                 pin: Sequence[str] = ()) -> None:
        if end is None:
            raise IKTeachError("a chain needs an end bone (end=...)")
        ends = [end] if isinstance(end, str) else list(end)
        if not ends:
            raise IKTeachError("a chain needs at least one end bone")
        start = sk.root if start is None else start
        for b in [start, *ends, *pin]:
            sk.index(b)  # raises BoneNameError listing the valid names
        self.skeleton = sk
        self.start = start
        self.ends = ends
        self.pinned = list(pin)
        self.effectors = ends + [p for p in pin if p not in ends]
        paths = [tree_path(sk, start, e) for e in ends]
        bones: list[str] = []
        for p in paths:
            bones += [b for b in p if b not in bones]
        self.bones = bones
        self.end = ends[0]
        excl_bones = {x for x in exclude if isinstance(x, str)}
        excl_dofs = {tuple(x) for x in exclude if not isinstance(x, str)}
        for b in excl_bones:
            sk.index(b)
        chosen = []
        for name in bones:
            if name in excl_bones:
                continue
            for k in sk.bone_dofs[sk.index(name)]:
                bname, d = sk.dof_names[k]
                if (bname, d) in excl_dofs:
                    continue
                if d in TRANS_DOFS:
                    if not (root_translation and bname == sk.root):
                        continue
                chosen.append(int(k))
        if root_translation and sk.root not in bones:
            chosen += [int(k) for k in sk.bone_dofs[0] if sk.dof_names[k][1] in TRANS_DOFS]
        self.root_translation = root_translation
        self.dof = np.array(sorted(set(chosen)), dtype=np.intp)
        if len(self.dof) == 0:
            raise IKTeachError(f"the chain {start} → {', '.join(ends)} has no DOF to move")
        self.lower = sk.lower[self.dof]
        self.upper = sk.upper[self.dof]
        # reach: |pivot -> end| <= sum of the offsets below the first movable pivot + the end bone
        reaches = []
        for e in ends:
            anc = sk.ancestors(e)
            movable = [b for b in anc if b in bones]
            top = movable[-1] if movable else e
            seg = anc[: anc.index(top)]
            reaches.append(float(sum(np.linalg.norm(sk.offset[sk.index(b)]) for b in seg)
                                 + np.linalg.norm(sk.vector[sk.index(e)])))
        self.reach = max(reaches)

    @property
    def n_dof(self) -> int:
        return int(len(self.dof))

    @property
    def n_effectors(self) -> int:
        return len(self.effectors)

    @property
    def dof_names(self) -> list[tuple[str, str]]:
        return [self.skeleton.dof_names[k] for k in self.dof]

    @property
    def first_pivot(self) -> str:
        """The movable bone nearest the root on the path to the first end (its start is the pivot)."""
        cached = self.__dict__.get("_first_pivot")
        if cached is None:
            anc = self.skeleton.ancestors(self.end)
            names = {self.skeleton.dof_names[k][0] for k in self.dof}
            movable = [b for b in anc if b in names]
            cached = self.__dict__["_first_pivot"] = movable[-1] if movable else self.end
        return cached

    def __repr__(self) -> str:
        return (f"Chain({self.start} → {', '.join(self.ends)}: {len(self.bones)} bones, {self.n_dof} DOF"
                + (f", pinned {self.pinned}" if self.pinned else "") + ")")


def chain_theta(chain: Chain, theta: NDArray[np.float64]) -> NDArray[np.float64]:
    """The chain's DOF values ``q = theta[chain.dof]``."""
    return np.asarray(theta)[..., chain.dof]
