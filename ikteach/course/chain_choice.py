"""Why the course chain starts and ends where it does, in one sentence for the first cell.

``course_setup()`` takes ``IKTEACH_START`` / ``IKTEACH_END`` when they are set, the course's
``lowerback → rfingers`` when the skeleton has both, and otherwise the deepest bone (the first of
the deepest in file order) and its branch from the root's child
(:func:`ikteach.kinematics.chain.default_chain_bones`). On a BVH skeleton the deepest bones are
usually two finger tips, and the first in the file is often the *left* hand's: the note names it,
says why it was taken and which variable picks another bone.
"""

from __future__ import annotations

from ..model.skeleton import Skeleton

COURSE_BONES = ("lowerback", "rfingers")


def _deepest(sk: Skeleton) -> list[str]:
    """The bones of the greatest depth, in file order."""
    d = max(sk.depth(n) for n in sk.names)
    return [n for n in sk.names if sk.depth(n) == d]


def _end_reason(sk: Skeleton, end: str, from_env: bool) -> str:
    if from_env:
        return f"end bone {end}: set by IKTEACH_END"
    if end == COURSE_BONES[1]:
        return f"end bone {end}: the course's default (the right hand's fingers)"
    deepest = _deepest(sk)
    if end in deepest and len(deepest) > 1:
        names = ", ".join(deepest)
        return (f"end bone {end}: no {COURSE_BONES[1]!r} in this skeleton, so the chain ends at "
                f"the deepest bone, the first in the file of the {len(deepest)} at depth "
                f"{sk.depth(end)} ({names})")
    return (f"end bone {end}: no {COURSE_BONES[1]!r} in this skeleton, so the chain ends at the "
            f"deepest bone (depth {sk.depth(end)})")


def _mirror(name: str) -> str:
    """``name`` with left and right swapped (``LeftHand`` ↔ ``RightHand``, ``lfingers`` ↔ ``rfingers``)."""
    for a, b in (("Left", "Right"), ("left", "right"), ("LEFT", "RIGHT")):
        if a in name:
            return name.replace(a, b)
        if b in name:
            return name.replace(b, a)
    swap = {"l": "r", "r": "l", "L": "R", "R": "L"}
    return swap[name[0]] + name[1:] if name[:1] in swap else name


def _other_end(sk: Skeleton, end: str) -> str:
    """A bone to suggest instead of ``end``: its mirror image, else another of the deepest, else
    another leaf."""
    if _mirror(end) != end and _mirror(end) in sk.names:
        return _mirror(end)
    others = [n for n in _deepest(sk) if n != end]
    if not others:
        leaves = [n for n in sk.names if not sk.children(n) and n != end]
        others = sorted(leaves, key=sk.depth, reverse=True)
    return others[0] if others else end


def chain_note(sk: Skeleton, start: str, end: str, start_from_env: bool = False,
               end_from_env: bool = False) -> str:
    """A few lines: which end (and start) bone the chain took, why, and how to choose another."""
    lines = [_end_reason(sk, end, end_from_env)]
    if start_from_env:
        lines.append(f"start bone {start}: set by IKTEACH_START")
    elif start != COURSE_BONES[0]:
        lines.append(f"start bone {start}: the root's child above the deepest bone")
    other = _other_end(sk, end)
    hint = f"IKTEACH_END={other}" if other != end else "IKTEACH_END=<bone>"
    lines.append(f"another end bone: set {hint} (IKTEACH_START for the start) before "
                 "starting Jupyter; the bone names are in sk.names")
    return "\n".join(lines)
