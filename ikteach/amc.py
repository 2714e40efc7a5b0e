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

from .errors import IKFileError
from .skeleton import ROT_DOFS, Motion, Skeleton
from .textfile import finite, read_lines, strip_comment


def load_amc(path: str | Path, sk: Skeleton, frame_time: float = 1.0 / 120.0) -> Motion:
    """Read an AMC file for skeleton ``sk`` (from :func:`ikteach.load_asf`).

    ``frame_time`` (seconds per frame) is not stored in AMC; CMU clips are 120 fps.
    """
    path = Path(path)
    lines = read_lines(path, "AMC")
    deg = sk.meta.get("angle_unit", "deg") == "deg" if sk.fmt == "asf" else True
    dof_slices = {n: sk.bone_dofs[i] for i, n in enumerate(sk.names)}
    is_rot = sk.dof_is_rot
    frames: list[np.ndarray] = []
    numbers: list[int] = []
    cur: np.ndarray | None = None
    seen: dict[str, int] = {}
    header = True
    for ln, raw in enumerate(lines, start=1):
        s = strip_comment(raw)
        if not s:
            continue
        if s.startswith(":"):
            if not header:
                raise IKFileError(path, ln, f"header keyword {s!r} after the first frame")
            key = s.split()[0].upper()
            if key == ":DEGREES":
                deg = True
            elif key == ":RADIANS":
                deg = False
            elif key == ":FULLY-SPECIFIED":
                pass
            else:
                raise IKFileError(path, ln, f"unknown AMC keyword {s.split()[0]!r}")
            continue
        toks = s.split()
        if len(toks) == 1 and toks[0].isascii() and toks[0].lstrip("-").isdigit():
            n = int(toks[0])
            if numbers and n <= numbers[-1]:
                raise IKFileError(path, ln, f"frame number {n} does not follow frame {numbers[-1]}")
            header = False
            cur = np.zeros(sk.n_dof)
            frames.append(cur)
            numbers.append(n)
            seen = {}
            continue
        if cur is None:
            raise IKFileError(path, ln, f"{s[:40]!r} before the first frame number")
        name = toks[0]
        if name not in dof_slices:
            raise IKFileError(path, ln, f"bone {name!r} is not in the skeleton {sk.name!r}")
        if name in seen:
            raise IKFileError(path, ln, f"bone {name!r} appears twice in frame {numbers[-1]} "
                                        f"(first at line {seen[name]})")
        seen[name] = ln
        idx = dof_slices[name]
        vals = toks[1:]
        if len(vals) != len(idx):
            dof = " ".join(sk.bone(name).dof) or "no DOF"
            raise IKFileError(path, ln, f"bone {name!r} has {len(idx)} DOF ({dof}) but the line has {len(vals)} values")
        for k, t in zip(idx, vals, strict=True):
            v = finite(t, path, ln, f"bone {name!r}")
            cur[k] = math.radians(v) if (deg and is_rot[k]) else (v if is_rot[k] else v * sk.scale)
    if not frames:
        raise IKFileError(path, None, "no frames (expected a frame number line, then bone lines)")
    return Motion(sk, np.array(frames), np.array(numbers), frame_time=frame_time, source=str(path))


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
