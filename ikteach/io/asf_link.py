"""The ASF linking step: an :class:`AsfFile` (records in file units) → a :class:`Skeleton`.

Resolves the ``:hierarchy`` names (exactly, else case-insensitively when that is unambiguous;
``root`` in any case), checks that every bone hangs from the root exactly once (no cycle, no
second parent), converts angles to radians and lengths to ``scale`` × file units, and refuses a
skeleton whose forward kinematics would overflow: the *reach* of a bone (the root position plus
the lengths from the root to the end of the bone) must stay below :data:`REACH_LIMIT`, so that
positions and their squared distances are finite floats.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

from ..errors import IKFileError, IKTeachError
from ..model.skeleton import ROT_DOFS, Bone, Skeleton
from .asf_records import AsfBoneRecord, AsfFile, Vec3

ROOT = "root"
REACH_LIMIT = 1e150


class Names:
    """Bone-name lookup: exact, else case-insensitive when only one bone folds to that name."""

    def __init__(self, names: list[str]) -> None:
        self.exact = set(names)
        folded: dict[str, str | None] = {}
        for n in names:
            folded[n.casefold()] = None if n.casefold() in folded else n
        self.folded = folded

    def resolve(self, name: str) -> str | None:
        if name in self.exact:
            return name
        if name.casefold() == ROOT:
            return ROOT
        return self.folded.get(name.casefold())


def _by_name(path: Path, bones: tuple[AsfBoneRecord, ...]) -> dict[str, AsfBoneRecord]:
    by_name: dict[str, AsfBoneRecord] = {}
    for b in bones:
        if b.name.casefold() == ROOT:
            raise IKFileError(path, b.line, f"a bone may not be called {b.name!r}")
        if b.name in by_name:
            raise IKFileError(path, b.line, f"bone {b.name!r} defined twice")
        by_name[b.name] = b
    return by_name


def _parents(path: Path, asf: AsfFile, names: Names) -> tuple[dict[str, str], dict[str, int]]:
    """``child → parent`` and ``child → line`` from the ``:hierarchy`` lines."""
    parent: dict[str, str] = {}
    line_of: dict[str, int] = {}
    for h in asf.hierarchy:
        p = names.resolve(h.parent)
        if p is None:
            raise IKFileError(path, h.line, f"hierarchy names undefined bone {h.parent!r}")
        for c_written in h.children:
            c = names.resolve(c_written)
            if c == ROOT:
                raise IKFileError(path, h.line, "the root cannot be a child")
            if c is None:
                raise IKFileError(path, h.line, f"hierarchy names undefined bone {c_written!r}")
            if c in parent:
                raise IKFileError(path, h.line, f"bone {c!r} already has parent {parent[c]!r} (line {line_of[c]})")
            if c == p:
                raise IKFileError(path, h.line, f"bone {c!r} is its own parent")
            parent[c], line_of[c] = p, h.line
    return parent, line_of


def _topological(path: Path, by_name: dict[str, AsfBoneRecord], parent: dict[str, str],
                 line_of: dict[str, int]) -> list[str]:
    """The bones, parents first; an error for a bone outside the hierarchy, a cycle or a bone
    that does not lead to the root. Linear in the number of bones (no walk per bone)."""
    children: dict[str, list[str]] = {ROOT: [], **{n: [] for n in by_name}}
    for n, b in by_name.items():
        if n not in parent:
            raise IKFileError(path, b.line, f"bone {n!r} is not in the :hierarchy")
        children[parent[n]].append(n)
    order, stack = [], [ROOT]
    while stack:
        n = stack.pop()
        order.append(n)
        stack.extend(reversed(children[n]))
    if len(order) == len(by_name) + 1:
        return order[1:]
    reached = set(order)
    first = next(n for n in by_name if n not in reached)
    seen, q = {first}, parent[first]
    while q != ROOT and q in parent:
        if q in seen:
            raise IKFileError(path, line_of[first], f"the hierarchy has a cycle through {first!r}")
        seen.add(q)
        q = parent[q]
    raise IKFileError(path, by_name[q].line, f"bone {q!r} is not connected to the root")  # pragma: no cover


def _check_reach(path: Path, asf: AsfFile, order: list[str], by_name: dict[str, AsfBoneRecord],
                 parent: dict[str, str], scale: float) -> None:
    """Refuse a skeleton whose FK would overflow (see :data:`REACH_LIMIT`)."""
    reach = {ROOT: scale * max(abs(v) for v in asf.root.position)}
    if not reach[ROOT] <= REACH_LIMIT:
        raise IKFileError(path, asf.root.line, f":root position {asf.root.position} is too far out to compute "
                                               f"with (beyond {REACH_LIMIT:g})")
    for n in order:
        b = by_name[n]
        reach[n] = reach[parent[n]] + scale * b.length
        if not reach[n] <= REACH_LIMIT:
            raise IKFileError(path, b.length_line, f"bone {n!r}: length {b.length:g} takes the skeleton's reach "
                                                   f"beyond {REACH_LIMIT:g}; forward kinematics would overflow")


def _scaled(v: Vec3, k: float) -> Vec3:
    return (k * v[0], k * v[1], k * v[2])


def _bone(b: AsfBoneRecord, parent: str, by_name: dict[str, AsfBoneRecord], scale: float,
          ang: Callable[[float], float]) -> Bone:
    limits = tuple((ang(lo), ang(hi)) if d in ROT_DOFS else (scale * lo, scale * hi)
                   for d, (lo, hi) in zip(b.dof, b.limits, strict=True)) if b.limits else ()  # none: unbounded
    p = by_name.get(parent)
    offset = (0.0, 0.0, 0.0) if p is None else _scaled(p.direction, scale * p.length)
    ax = b.axis
    return Bone(name=b.name, parent=parent, direction=b.direction, length=scale * b.length,
                axis=(ang(ax[0]), ang(ax[1]), ang(ax[2])), axis_order=b.axis_order, dof=b.dof,
                limits=limits, offset=offset, id=b.id)


def _meta(asf: AsfFile) -> dict[str, Any]:
    u = asf.units
    units: dict[str, Any] = {"mass": u.mass, "length": u.length, "angle": u.angle, **dict(u.extra)}
    meta: dict[str, Any] = {
        "version": asf.version, "units": units, "documentation": list(asf.documentation),
        "hierarchy": [(h.parent, list(h.children)) for h in asf.hierarchy],
        "bone_order": [b.name for b in asf.bones], "root_order": list(asf.root.order),
        "root_axis": asf.root.axis, "length_unit": u.length, "angle_unit": u.angle,
        "extra": {b.name: {k: list(v) for k, v in b.extra} for b in asf.bones},
        "units_assumed": [f"line {ln}: {what}" for ln, what in u.assumed],
    }
    if u.length_name is not None:
        meta["length_name"] = u.length_name
    return meta


def link(path: Path, asf: AsfFile, scale: float) -> Skeleton:
    """The skeleton of ``asf`` (lengths × ``scale``, angles in radians)."""
    by_name = _by_name(path, asf.bones)
    parent, line_of = _parents(path, asf, Names(list(by_name)))
    order = _topological(path, by_name, parent, line_of)
    _check_reach(path, asf, order, by_name, parent, scale)
    ang: Callable[[float], float] = math.radians if asf.units.angle == "deg" else float
    r = asf.root
    bones = [Bone(name=ROOT, parent=None, axis=(ang(r.orientation[0]), ang(r.orientation[1]), ang(r.orientation[2])),
                  axis_order=r.axis, dof=r.order, offset=_scaled(r.position, scale))]
    bones += [_bone(by_name[n], parent[n], by_name, scale, ang) for n in by_name]
    try:
        return Skeleton(bones, name=asf.name, source=str(path), scale=float(scale), fmt="asf", meta=_meta(asf))
    except IKTeachError as exc:  # pragma: no cover - the checks above catch everything Skeleton checks
        raise IKFileError(path, None, str(exc)) from None
