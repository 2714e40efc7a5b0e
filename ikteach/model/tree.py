"""The bone tree: bones given in any order put into topological order (root first).

The order is depth-first from the root, each bone's children in the order they were given, so a
parent always comes before its children and the arrays of a skeleton can be filled in one pass.
"""

from __future__ import annotations

from collections.abc import Sequence

from ..errors import InputError
from .bone import Bone


def _by_name(bones: Sequence[Bone]) -> dict[str, Bone]:
    by_name: dict[str, Bone] = {}
    for b in bones:
        if b.name in by_name:
            raise InputError(f"bone {b.name!r} is defined twice")
        by_name[b.name] = b
    return by_name


def _children(bones: Sequence[Bone], by_name: dict[str, Bone]) -> dict[str, list[str]]:
    children: dict[str, list[str]] = {n: [] for n in by_name}
    for b in bones:
        if b.parent is None:
            continue
        if b.parent not in by_name:
            raise InputError(f"bone {b.name!r} has unknown parent {b.parent!r}")
        children[b.parent].append(b.name)
    return children


def topological_order(bones: Sequence[Bone]) -> tuple[list[Bone], dict[str, list[str]]]:
    """``(bones in topological order, children of every bone by name)``.

    Raises :class:`~ikteach.errors.InputError` for a bone defined twice, an unknown parent, no
    root or several roots, and bones that are not connected to the root (a cycle).
    """
    by_name = _by_name(bones)
    roots = [b.name for b in bones if b.parent is None]
    if len(roots) != 1:
        raise InputError(f"a skeleton needs exactly one root, got {roots}")
    children = _children(bones, by_name)
    order: list[str] = []
    stack = [roots[0]]
    while stack:
        n = stack.pop()
        order.append(n)
        stack.extend(reversed(children[n]))
    if len(order) != len(by_name):
        missing = sorted(set(by_name) - set(order))
        raise InputError(f"bones not connected to the root (a cycle?): {missing}")
    return [by_name[n] for n in order], children
