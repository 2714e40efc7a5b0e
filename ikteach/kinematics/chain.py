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

from ..errors import ChainError
from ..model.skeleton import Skeleton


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


def _ends(end: str | Sequence[str] | None) -> list[str]:
    if end is None:
        raise ChainError("a chain needs an end bone (end=...)")
    ends = [end] if isinstance(end, str) else list(end)
    if not ends:
        raise ChainError("a chain needs at least one end bone")
    return ends


def _path_bones(sk: Skeleton, start: str, ends: Sequence[str]) -> list[str]:
    """The bones on the tree paths from ``start`` to every end, each once (first end's path first)."""
    bones: list[str] = []
    for e in ends:
        bones += [b for b in tree_path(sk, start, e) if b not in bones]
    return bones


def _excluded(sk: Skeleton, exclude: Sequence[str | tuple[str, str]]) -> tuple[set[str], set[tuple[str, str]]]:
    """``exclude`` split into whole bones and single ``(bone, dof)`` pairs."""
    bones = {x for x in exclude if isinstance(x, str)}
    for b in bones:
        sk.index(b)  # raises BoneNameError listing the valid names
    return bones, {(str(x[0]), str(x[1])) for x in exclude if not isinstance(x, str)}


def _chain_dofs(sk: Skeleton, bones: Sequence[str], exclude: Sequence[str | tuple[str, str]],
                root_translation: bool) -> NDArray[np.intp]:
    """The ``theta`` indices a chain moves, sorted: every rotation of the path bones that is not
    excluded, and with ``root_translation`` the root's ``tx ty tz`` (the only translations a chain
    may move, on the path or not)."""
    excl_bones, excl_dofs = _excluded(sk, exclude)
    rotations = {int(k) for b in bones if b not in excl_bones for k in sk.bone_dofs[sk.index(b)] if sk.dof_is_rot[k]}
    root_moves = root_translation and sk.root not in excl_bones
    translations = {int(k) for k in sk.bone_dofs[0] if not sk.dof_is_rot[k]} if root_moves else set()
    chosen = {k for k in rotations | translations if sk.dof_names[k] not in excl_dofs}
    return np.array(sorted(chosen), dtype=np.intp)


def _reach(sk: Skeleton, end: str, movable: set[str]) -> float:
    """``|end of end − first pivot| ≤`` the lengths of the offsets from the first movable pivot
    down to ``end`` plus ``end``'s own bone vector (skeleton units)."""
    anc = sk.ancestors(end)
    on_path = [b for b in anc if b in movable]
    top = on_path[-1] if on_path else end
    below_top = anc[: anc.index(top)]
    return float(sum(np.linalg.norm(sk.offset[sk.index(b)]) for b in below_top)
                 + np.linalg.norm(sk.vector[sk.index(end)]))


class Chain:
    """The DOF an IK solve may change and the effector bones it drives.

    ``chain.dof`` are indices into ``theta`` (``sk.dof_names``), ``chain.n_dof`` their number,
    ``chain.bones`` the path bones (end first), ``chain.effectors`` the end bones followed by the
    pinned ones. ``chain.reach`` is the summed length of the bones between the first pivot and
    each effector's end (the longest), in skeleton units. Raises :class:`~ikteach.errors.ChainError`
    for a chain without an end or without DOF, :class:`~ikteach.errors.BoneNameError` for a bone
    the skeleton does not have.
    """

    def __init__(self, sk: Skeleton, start: str | None = None, end: str | Sequence[str] | None = None, *,
                 root_translation: bool = False, exclude: Sequence[str | tuple[str, str]] = (),
                 pin: Sequence[str] = ()) -> None:
        ends = _ends(end)
        start = sk.root if start is None else start
        for b in [start, *ends, *pin]:
            sk.index(b)  # raises BoneNameError listing the valid names
        self.skeleton = sk
        self.start = start
        self.ends = ends
        self.end = ends[0]
        self.pinned = list(pin)
        self.effectors = ends + [p for p in pin if p not in ends]
        self.bones = _path_bones(sk, start, ends)
        self.root_translation = root_translation
        self.dof = _chain_dofs(sk, self.bones, exclude, root_translation)
        if len(self.dof) == 0:
            raise ChainError(f"the chain {start} → {', '.join(ends)} has no DOF to move")
        self.lower = sk.lower[self.dof]
        self.upper = sk.upper[self.dof]
        self.reach = max(_reach(sk, e, set(self.bones)) for e in ends)
        moving = {name for name, _ in self.dof_names}
        on_path = [b for b in sk.ancestors(self.end) if b in moving]
        self.first_pivot = on_path[-1] if on_path else self.end
        """The movable bone nearest the root on the path to the first end (its start is the pivot)."""

    @property
    def n_dof(self) -> int:
        return int(len(self.dof))

    @property
    def n_effectors(self) -> int:
        return len(self.effectors)

    @property
    def dof_names(self) -> list[tuple[str, str]]:
        return [self.skeleton.dof_names[k] for k in self.dof]

    def __repr__(self) -> str:
        return (f"Chain({self.start} → {', '.join(self.ends)}: {len(self.bones)} bones, {self.n_dof} DOF"
                + (f", pinned {self.pinned}" if self.pinned else "") + ")")
