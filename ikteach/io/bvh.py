"""Biovision BVH files: reader and writer, mapped onto the same skeleton model as ASF.

``OFFSET`` is the joint's translation in its parent's frame; ``CHANNELS`` lists translations and
rotations in the order they apply: ``Zrotation Xrotation Yrotation`` means ``R = Rz · Rx · Ry``. A
joint's local transform is ``Trans(offset) · Trans(channels) · R`` and ``End Site`` adds a final
offset. Each joint becomes one bone whose pivot is the joint; its bone vector points at its first
child (or its End Site). ``Frame Time`` is seconds per frame. Angles in the file are degrees.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from ..errors import IKFileError
from ..model.skeleton import ROT_DOFS, Bone, Motion, Skeleton
from .text import finite, read_lines

_CHANNEL = {"xposition": "tx", "yposition": "ty", "zposition": "tz",
            "xrotation": "rx", "yrotation": "ry", "zrotation": "rz"}
_CHANNEL_OUT = {v: k.capitalize() for k, v in _CHANNEL.items()}
_MAX_DEPTH = 400  # joint nesting (the reader recurses; real skeletons are < 30 deep)


class _Tokens:
    def __init__(self, path: Path, lines: list[str]) -> None:
        self.path = path
        self.toks: list[tuple[str, int]] = []
        self.motion_line = None
        for ln, raw in enumerate(lines, start=1):
            parts = raw.split()
            if parts and parts[0].upper() == "MOTION":
                self.motion_line = ln
                break
            self.toks.extend((t, ln) for t in parts)
        self.i = 0
        self.last_line = len(lines)

    def next(self, what: str) -> tuple[str, int]:
        if self.i >= len(self.toks):
            raise IKFileError(self.path, self.last_line, f"file ends where {what} was expected (truncated?)")
        t = self.toks[self.i]
        self.i += 1
        return t

    def expect(self, word: str) -> int:
        t, ln = self.next(f"{word!r}")
        if t.upper() != word.upper():
            raise IKFileError(self.path, ln, f"expected {word!r}, got {t!r}")
        return ln

    def rest_of_line(self, ln: int) -> list[tuple[str, int]]:
        """The remaining tokens of line ``ln`` (consumed)."""
        out = []
        while self.i < len(self.toks) and self.toks[self.i][1] == ln:
            out.append(self.toks[self.i])
            self.i += 1
        return out

    def peek(self) -> str | None:
        return self.toks[self.i][0] if self.i < len(self.toks) else None


def load_bvh(path: str | Path, scale: float = 1.0) -> tuple[Skeleton, Motion]:
    """Read a BVH file: ``(skeleton, motion)``. ``scale`` multiplies offsets and translations."""
    path = Path(path)
    if not (isinstance(scale, (int, float)) and math.isfinite(scale) and scale > 0):
        raise ValueError(f"scale must be a positive finite number, got {scale!r}")
    lines = read_lines(path, "BVH")
    tk = _Tokens(path, lines)
    tk.expect("HIERARCHY")
    joints: list[dict] = []
    names: dict[str, int] = {}

    def offset3(what: str) -> tuple[float, float, float]:
        tk.expect("OFFSET")
        vals = []
        for _ in range(3):
            t, ln = tk.next(f"a number of the {what} OFFSET")
            vals.append(scale * finite(t, path, ln, f"OFFSET of {what}"))
        return (vals[0], vals[1], vals[2])

    def joint(parent: int | None, ln0: int, depth: int = 0) -> None:
        if depth > _MAX_DEPTH:
            raise IKFileError(path, ln0, f"joints nested more than {_MAX_DEPTH} levels deep")
        name, ln = tk.next("a joint name")
        if name == "{":
            raise IKFileError(path, ln, "a joint needs a name before '{'")
        if name in names:
            raise IKFileError(path, ln, f"joint name {name!r} used twice")
        tk.expect("{")
        j = {"name": name, "parent": parent, "line": ln, "children": [], "end_site": None}
        names[name] = len(joints)
        joints.append(j)
        me = len(joints) - 1
        j["offset"] = offset3(name)
        t, ln = tk.next("CHANNELS")
        if t.upper() != "CHANNELS":
            raise IKFileError(path, ln, f"expected 'CHANNELS' in joint {name!r}, got {t!r}")
        t, ln = tk.next("the channel count")
        if not (t.isascii() and t.isdigit()):
            raise IKFileError(path, ln, f"bad channel count {t!r} in joint {name!r}")
        listed = tk.rest_of_line(ln)
        if len(listed) != int(t):
            raise IKFileError(path, ln, f"CHANNELS {t} but {len(listed)} channel names follow on the line "
                                        f"in joint {name!r} (channel count mismatch)")
        chans = []
        for c, cl in listed:
            if c.lower() not in _CHANNEL:
                raise IKFileError(path, cl, f"unknown channel {c!r} in joint {name!r}")
            chans.append(_CHANNEL[c.lower()])
        if len(set(chans)) != len(chans):
            raise IKFileError(path, ln, f"joint {name!r} lists a channel twice")
        j["dof"] = tuple(chans)
        while True:
            t, ln = tk.next(f"'}}' closing joint {name!r}")
            u = t.upper()
            if u == "}":
                return
            if u == "JOINT":
                j["children"].append(len(joints))
                joint(me, ln, depth + 1)
            elif u == "END":
                tk.expect("Site")
                tk.expect("{")
                if j["end_site"] is not None:
                    raise IKFileError(path, ln, f"joint {name!r} has two End Sites")
                j["end_site"] = offset3(f"End Site of {name}")
                tk.expect("}")
            else:
                raise IKFileError(path, ln, f"unexpected {t!r} in joint {name!r}")

    t, ln = tk.next("ROOT")
    if t.upper() != "ROOT":
        raise IKFileError(path, ln, f"expected 'ROOT', got {t!r}")
    joint(None, ln)
    if tk.peek() is not None:
        t, ln = tk.next("")
        raise IKFileError(path, ln, f"unexpected {t!r} after the hierarchy (a second ROOT is not supported)")
    if tk.motion_line is None:
        raise IKFileError(path, len(lines), "no MOTION section (file truncated?)")

    bones = []
    for j in joints:
        if j["end_site"] is not None:
            vec = np.array(j["end_site"])
        elif j["children"]:
            vec = np.array(joints[j["children"][0]]["offset"])
        else:
            vec = np.zeros(3)
        n = float(np.linalg.norm(vec))
        d = tuple(vec / n) if n > 0 else (0.0, 0.0, 0.0)
        rot = tuple(c for c in j["dof"] if c in ROT_DOFS)
        bones.append(Bone(name=j["name"], parent=None if j["parent"] is None else joints[j["parent"]]["name"],
                          direction=d, length=n, dof=j["dof"], offset=j["offset"], rotation_order=rot))
    sk = Skeleton(bones, name=path.stem, source=str(path), scale=float(scale), fmt="bvh",
                  meta={"end_sites": {j["name"]: j["end_site"] for j in joints if j["end_site"] is not None},
                        "joint_order": [j["name"] for j in joints]})

    # MOTION
    ml = tk.motion_line
    rest = [(ln, lines[ln - 1].strip()) for ln in range(ml + 1, len(lines) + 1)]
    rest = [(ln, s) for ln, s in rest if s]
    if len(rest) < 2:
        raise IKFileError(path, ml, "MOTION needs 'Frames: N' and 'Frame Time: T' lines")
    (ln1, s1), (ln2, s2) = rest[0], rest[1]
    p1 = s1.split()
    if len(p1) != 2 or p1[0].lower() != "frames:" or not (p1[1].isascii() and p1[1].isdigit()):
        raise IKFileError(path, ln1, f"expected 'Frames: N', got {s1[:40]!r}")
    nframes = int(p1[1])
    p2 = s2.split()
    if len(p2) != 3 or [p.lower() for p in p2[:2]] != ["frame", "time:"]:
        raise IKFileError(path, ln2, f"expected 'Frame Time: T', got {s2[:40]!r}")
    ft = finite(p2[2], path, ln2, "Frame Time")
    if ft <= 0:
        raise IKFileError(path, ln2, f"Frame Time must be positive, got {p2[2]}")
    data = rest[2:]
    if len(data) < nframes:
        raise IKFileError(path, ln1, f"'Frames: {nframes}' but only {len(data)} frame lines follow "
                                     f"(frame count mismatch; file truncated?)")
    if len(data) > nframes:
        raise IKFileError(path, data[nframes][0], f"frame line {nframes + 1} is beyond 'Frames: {nframes}' "
                                                  f"(frame count mismatch)")
    # file channel order (joint order as in the file) -> topological theta index
    file_cols = []
    for j in joints:
        base = sk.bone_dofs[sk.index(j["name"])]
        file_cols.extend(base.tolist())
    nch = len(file_cols)
    frames = np.zeros((nframes, sk.n_dof))
    rot = sk.dof_is_rot[file_cols]
    for f, (ln, s) in enumerate(data):
        toks = s.split()
        if len(toks) != nch:
            raise IKFileError(path, ln, f"frame {f + 1} has {len(toks)} values; the hierarchy has {nch} channels")
        try:
            vals = np.array(toks, dtype=float)
        except ValueError:
            bad = next((t for t in toks if not _isfloat(t)), toks[0])
            raise IKFileError(path, ln, f"bad number {bad!r} in frame {f + 1}") from None
        if not np.all(np.isfinite(vals)):
            raise IKFileError(path, ln, f"non-finite value in frame {f + 1}")
        frames[f, file_cols] = np.where(rot, np.radians(vals), vals * scale)
    return sk, Motion(sk, frames, np.arange(1, nframes + 1), frame_time=ft, source=str(path))


def _isfloat(t: str) -> bool:
    try:
        float(t)
        return True
    except ValueError:
        return False


def _native(sk: Skeleton) -> bool:
    """Whether each bone's rotation is expressible by its own channels (BVH-style skeleton)."""
    for i, b in enumerate(sk.bones):
        rot = tuple(d for d in b.dof if d in ROT_DOFS)
        if not np.allclose(sk.C[i], np.eye(3)) or b.matrix_order() != rot:
            return False
    return True


def save_bvh(path: str | Path, sk: Skeleton, motion: Motion) -> None:
    """Write ``motion`` as BVH.

    A BVH-style skeleton is written with its own channels (reading back gives the same numbers).
    Any other skeleton (ASF, with its ``axis`` rotations ``C``) is converted: every bone gets
    ``Zrotation Yrotation Xrotation`` channels holding its local rotation ``C M C⁻¹``, so the world
    positions of all joints are unchanged.
    """
    if motion.skeleton.n_dof != sk.n_dof:
        raise ValueError("the motion does not belong to this skeleton")
    native = _native(sk)
    s = sk.scale
    from ..kinematics.fk import local_rotations

    chans: list[list[str]] = []
    for b in sk.bones:
        if native:
            chans.append(list(b.dof))
        else:
            tr = [d for d in b.dof if d.startswith("t")]
            chans.append(tr + ["rz", "ry", "rx"])
    L = ["HIERARCHY"]

    def write(i: int, depth: int) -> None:
        b = sk.bones[i]
        pad = "\t" * depth
        L.append(f"{pad}{'ROOT' if depth == 0 else 'JOINT'} {b.name}")
        L.append(pad + "{")
        L.append(f"{pad}\tOFFSET " + " ".join(repr(float(v) / s) for v in b.offset))
        L.append(f"{pad}\tCHANNELS {len(chans[i])} " + " ".join(_CHANNEL_OUT[c] for c in chans[i]))
        kids = [k for k in range(sk.n_bones) if sk.parent[k] == i]
        for k in kids:
            write(k, depth + 1)
        es = sk.meta.get("end_sites", {}).get(b.name) if native else None
        if es is None and not kids and b.length > 0:
            es = tuple(sk.vector[i])
        if es is not None:
            L.append(f"{pad}\tEnd Site")
            L.append(pad + "\t{")
            L.append(f"{pad}\t\tOFFSET " + " ".join(repr(float(v) / s) for v in es))
            L.append(pad + "\t}")
        L.append(pad + "}")

    write(0, 0)
    F = motion.n_frames
    L.append("MOTION")
    L.append(f"Frames: {F}")
    L.append(f"Frame Time: {motion.frame_time!r}")
    cols: list[np.ndarray] = []
    order = []
    def visit(i: int) -> None:
        order.append(i)
        for k in range(sk.n_bones):
            if sk.parent[k] == i:
                visit(k)
    visit(0)
    Lrot = None if native else local_rotations(sk, motion.frames)
    for i in order:
        b = sk.bones[i]
        if native:
            for k in sk.bone_dofs[i]:
                v = motion.frames[:, k]
                cols.append(np.degrees(v) if sk.dof_is_rot[k] else v / s)
        else:
            for k in sk.bone_dofs[i]:
                if not sk.dof_is_rot[k]:
                    cols.append(motion.frames[:, k] / s)
            assert Lrot is not None
            eul = Rotation.from_matrix(Lrot[:, i]).as_euler("ZYX", degrees=True)
            cols.extend([eul[:, 0], eul[:, 1], eul[:, 2]])
    M = np.stack(cols, axis=1) if cols else np.zeros((F, 0))
    for row in M:
        L.append(" ".join(repr(float(v)) for v in row))
    Path(path).write_text("\n".join(L) + "\n", encoding="utf-8")
