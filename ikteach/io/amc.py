"""Acclaim AMC motion files: reader and writer.

An AMC file has a header (``#`` comments, ``:FULLY-SPECIFIED``, ``:DEGREES`` or ``:RADIANS``), then
frames: a frame number on its own line followed by ``bone v1 v2 …`` lines, in any bone order, the
values in the order of that bone's ASF ``dof`` line (the root's in ``:root order``). Bones left out
of a frame stay at zero. Angles become radians; the root translation is multiplied by the
skeleton's ``scale``.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..errors import IKFileError
from ..model.skeleton import ROT_DOFS, Motion, Skeleton
from .text import finite, read_lines, strip_comment


def load_amc(path: str | Path, sk: Skeleton, frame_time: float = 1.0 / 120.0) -> Motion:
    """Read an AMC file for skeleton ``sk`` (from :func:`ikteach.load_asf`).

    ``frame_time`` (seconds per frame) is not stored in AMC; CMU clips are 120 fps.
    """
    path = Path(path)
    lines = read_lines(path, "AMC")
    deg = sk.meta.get("angle_unit", "deg") == "deg" if sk.fmt == "asf" else True
    dof_cols = {n: sk.bone_dofs[i].tolist() for i, n in enumerate(sk.names)}
    # Values are gathered as flat (frame, column, value) lists and placed with one array assignment;
    # each line is converted with float() in one go, and checked for NaN/inf by the sum of its values
    # (finite sum → all finite; otherwise the slow per-token path finds and names the culprit).
    rows: list[int] = []
    cols: list[int] = []
    vals: list[float] = []
    numbers: list[int] = []
    seen: dict[str, int] = {}
    isfinite = math.isfinite
    for ln, raw in enumerate(lines, start=1):
        s = strip_comment(raw) if "#" in raw else raw.strip()
        if not s:
            continue
        if s[0] == ":":
            if numbers:
                raise IKFileError(path, ln, f"header keyword {s!r} after the first frame")
            key = s.split()[0].upper()
            if key == ":DEGREES":
                deg = True
            elif key == ":RADIANS":
                deg = False
            elif key != ":FULLY-SPECIFIED":
                raise IKFileError(path, ln, f"unknown AMC keyword {s.split()[0]!r}")
            continue
        toks = s.split()
        name = toks[0]
        if len(toks) == 1 and name.isascii() and name.lstrip("-").isdigit():
            n = int(name)
            if numbers and n <= numbers[-1]:
                raise IKFileError(path, ln, f"frame number {n} does not follow frame {numbers[-1]}")
            numbers.append(n)
            seen = {}
            continue
        if not numbers:
            raise IKFileError(path, ln, f"{s[:40]!r} before the first frame number")
        idx = dof_cols.get(name)
        if idx is None:
            raise IKFileError(path, ln, f"bone {name!r} is not in the skeleton {sk.name!r}")
        if name in seen:
            raise IKFileError(path, ln, f"bone {name!r} appears twice in frame {numbers[-1]} "
                                        f"(first at line {seen[name]})")
        seen[name] = ln
        if len(toks) - 1 != len(idx):
            dof = " ".join(sk.bone(name).dof) or "no DOF"
            raise IKFileError(path, ln, f"bone {name!r} has {len(idx)} DOF ({dof}) but the line has "
                                        f"{len(toks) - 1} values")
        try:
            v = [float(t) for t in toks[1:]]
        except ValueError:
            v = []
        if len(v) != len(idx) or not isfinite(sum(v)):
            v = [finite(t, path, ln, f"bone {name!r}") for t in toks[1:]]  # raises, naming the token
        rows.extend([len(numbers) - 1] * len(idx))
        cols.extend(idx)
        vals.extend(v)
    if not numbers:
        raise IKFileError(path, None, "no frames (expected a frame number line, then bone lines)")
    frames = np.zeros((len(numbers), sk.n_dof))
    frames[rows, cols] = vals
    rot = sk.dof_is_rot
    if deg:
        frames[:, rot] = np.radians(frames[:, rot])
    if sk.scale != 1.0:
        frames[:, ~rot] *= sk.scale
    return Motion(sk, frames, np.array(numbers), frame_time=frame_time, source=str(path))


def save_amc(path: str | Path, sk: Skeleton, motion: Motion, degrees: bool = True) -> None:
    """Write ``motion`` as AMC (degrees by default; root translation divided by ``sk.scale``).

    Values are written with 17 significant digits so reading back gives the same numbers.
    """
    if motion.skeleton.n_dof != sk.n_dof:
        raise ValueError("the motion does not belong to this skeleton")
    L = [f"#!OML:ASF {sk.source or sk.name}", "# written by ikteach", ":FULLY-SPECIFIED",
         ":DEGREES" if degrees else ":RADIANS"]
    assert motion.frame_numbers is not None
    for num, th in zip(motion.frame_numbers, motion.frames, strict=True):
        L.append(str(int(num)))
        for i, n in enumerate(sk.names):
            idx = sk.bone_dofs[i]
            if len(idx) == 0:
                continue
            vals = []
            for k in idx:
                if sk.dof_names[k][1] in ROT_DOFS:
                    vals.append(math.degrees(th[k]) if degrees else th[k])
                else:
                    vals.append(th[k] / sk.scale)
            L.append(n + " " + " ".join(repr(float(v)) for v in vals))
    Path(path).write_text("\n".join(L) + "\n", encoding="utf-8")
