"""Biovision BVH files: reader and writer, mapped onto the same skeleton model as ASF.

**The file.** ``HIERARCHY`` nests ``ROOT``/``JOINT`` blocks; each has an ``OFFSET`` (where the joint
sits in its parent's frame in the *rest* layout) and ``CHANNELS`` (the values each ``MOTION`` line
gives it, in order). ``Zrotation Xrotation Yrotation`` means ``R = Rz · Rx · Ry`` (angles in
degrees). ``End Site`` adds a final offset. ``Frame Time`` is seconds per frame.

**Position channels replace OFFSET.** A joint with ``Xposition Yposition Zposition`` channels has
the channel values as its local translation in that frame; its ``OFFSET`` is only the rest layout::

    local_i = Trans(p_i) · R_i,   p_i = (channel value on each axis with a position channel,
                                          OFFSET on the others)

for the root and for every other joint alike. This is how the maintained readers read BVH:
Blender's importer (``io_anim_bvh``: pose location = channel − ``rest_head_local``, the rest head
being the OFFSET), bvhio (``Parser.py``: the joint position starts as ``Offset`` and each
``?position`` channel overwrites its axis) and pybvh (``spatial_coord.py``: the root position is the
channel value, its OFFSET unused; pybvh refuses position channels on other joints). Files that
put six channels on every joint (the Bandai-Namco datasets) or a non-zero root OFFSET (PyMO's
demo walk) only come out at their real size and on the floor this way.

**Mapping onto the model.** Each joint becomes one bone whose pivot is the joint (``offset`` =
OFFSET × ``scale``, identity ``C``) and whose bone vector points at its first child (or its End
Site). A position channel becomes a translation DOF ``τ`` holding the *displacement from the
rest layout*, ``τ = scale · channel − offset`` (Blender's pose location), so forward kinematics
``t + τ`` gives the channel value, the rest pose (all DOF zero) is the OFFSET layout, and IK sees
the same DOF as for ASF. Rotation channels become radians.

**Reading** is a tokenizer (:class:`_Tokens`), a hierarchy parser (:func:`_parse_hierarchy`:
typed :class:`BvhJoint` records, no recursion), a motion parser (:func:`_read_frames`: lines
streamed into a preallocated array, block by block) and a linking step (:func:`_skeleton`).
Every problem is an :class:`~ikteach.errors.IKFileError` naming file, line and problem; no value
that would overflow forward kinematics (a coordinate beyond ``1e300``) is accepted.

**Writing** (:func:`save_bvh`) writes what the reader reads: ``channel = (offset + τ) / scale``,
degrees from radians, each written value chosen (within a few ulps) so that reading it back gives
the same double, so ``load → save → load`` is exact. Reference: M. Meredith, S. Maddock, *Motion
capture file formats explained*, University of Sheffield (2001).
"""

from __future__ import annotations

import math
import re
import warnings
from collections import deque
from collections.abc import Callable, Iterator
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TextIO

import numpy as np
from numpy.typing import NDArray

from ..errors import IKFileError, InputError, ParameterError
from ..model.rotation import euler
from ..model.skeleton import ROT_DOFS, TRANS_DOFS, Bone, Motion, Skeleton
from .text import NUMBER, TextLines, finite, frame_time_problem

_CHANNEL = {"xposition": "tx", "yposition": "ty", "zposition": "tz",
            "xrotation": "rx", "yrotation": "ry", "zrotation": "rz"}
_CHANNEL_OUT = {v: k.capitalize() for k, v in _CHANNEL.items()}
_MAX_DEPTH = 400      # joint nesting (real skeletons are < 30 deep)
LIMIT = 1e300         # no coordinate of forward kinematics may get near the float64 maximum (1.8e308)
BLOCK = 4096          # frame lines parsed at once
_TOKEN = re.compile(r"[{}]|[^\s{}]+")
_FRAMES = re.compile(r"frames\s*:\s*(\S*)\s*$", re.IGNORECASE)
_FRAME_TIME = re.compile(r"frame\s+time\s*:\s*(\S*)\s*$", re.IGNORECASE)

Vec3 = tuple[float, float, float]
F64 = NDArray[np.float64]


# -- records ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Token:
    """One word of the hierarchy and the line it is on."""

    text: str
    line: int


@dataclass(frozen=True)
class BvhJoint:
    """One ``ROOT``/``JOINT`` block as the file gives it (file units, degrees).

    ``parent`` is the index of the parent joint in file order (``-1`` for the root), ``channels``
    the DOF names in file order (``Xposition`` → ``tx``, ``Zrotation`` → ``rz``).
    """

    name: str
    parent: int
    line: int
    offset: Vec3
    offset_line: int
    channels: tuple[str, ...]
    end_site: Vec3 | None = None
    end_line: int = 0


@dataclass(frozen=True)
class MotionHeader:
    """``Frames: n`` (on line ``line``) and ``Frame Time: frame_time``."""

    n_frames: int
    frame_time: float
    line: int


# -- tokenizer -------------------------------------------------------------------------------------


class _Tokens:
    """The words of the hierarchy, read line by line; stops at the line that starts with ``MOTION``."""

    def __init__(self, src: TextLines) -> None:
        self.src = src
        self.path = src.path
        self.buf: deque[Token] = deque()
        self.motion_line: int | None = None

    def _fill(self) -> bool:
        while not self.buf and self.motion_line is None:
            got = self.src.block(1)
            if not got:
                return False
            words = _TOKEN.findall(got[0])
            if words and words[0].upper() == "MOTION":
                self.motion_line = self.src.line
                if len(words) > 1:
                    raise IKFileError(self.path, self.src.line, f"unexpected {words[1]!r} after MOTION")
                return False
            self.buf.extend(Token(w, self.src.line) for w in words)
        return bool(self.buf)

    def peek(self) -> Token | None:
        return self.buf[0] if self._fill() else None

    def next(self, what: str) -> Token:
        if not self._fill():
            if self.motion_line is not None:
                raise IKFileError(self.path, self.motion_line, f"MOTION comes where {what} was expected "
                                                               f"(unbalanced braces?)")
            raise IKFileError(self.path, self.src.line or None, f"the file ends where {what} was expected "
                                                                f"(truncated?)")
        return self.buf.popleft()

    def expect(self, word: str, where: str = "") -> Token:
        t = self.next(repr(word))
        if t.text.upper() != word.upper():
            raise IKFileError(self.path, t.line, f"expected {word!r}{where}, got {t.text!r}")
        return t

    def rest_of_line(self, line: int) -> list[Token]:
        """The remaining words of ``line`` (consumed)."""
        self._fill()
        out = []
        while self.buf and self.buf[0].line == line:
            out.append(self.buf.popleft())
        return out


# -- hierarchy -------------------------------------------------------------------------------------


def _numbers(tk: _Tokens, n: int, what: str) -> tuple[list[float], int]:
    vals, line = [], 0
    for _ in range(n):
        t = tk.next(f"a number of the {what}")
        vals.append(finite(t.text, tk.path, t.line, what))
        line = t.line
    return vals, line


def _offset(tk: _Tokens, what: str) -> tuple[Vec3, int]:
    tk.expect("OFFSET", f" in {what}")
    v, line = _numbers(tk, 3, f"OFFSET of {what}")
    return (v[0], v[1], v[2]), line


def _channels(tk: _Tokens, name: str) -> tuple[str, ...]:
    tk.expect("CHANNELS")
    t = tk.next("the channel count")
    if not (t.text.isascii() and t.text.isdigit()):
        raise IKFileError(tk.path, t.line, f"bad channel count {t.text!r} in joint {name!r}")
    listed = tk.rest_of_line(t.line)
    if len(listed) != int(t.text):
        raise IKFileError(tk.path, t.line, f"CHANNELS {t.text} but {len(listed)} channel names follow on the "
                                           f"line in joint {name!r} (channel count mismatch)")
    chans = []
    for c in listed:
        if c.text.lower() not in _CHANNEL:
            raise IKFileError(tk.path, c.line, f"unknown channel {c.text!r} in joint {name!r}")
        chans.append(_CHANNEL[c.text.lower()])
    if len(set(chans)) != len(chans):
        raise IKFileError(tk.path, t.line, f"joint {name!r} lists a channel twice")
    return tuple(chans)


def _joint_name(tk: _Tokens, keyword: Token, names: set[str]) -> str:
    """The rest of the ``ROOT``/``JOINT`` line is the name (spaces allowed); then ``{``."""
    words = tk.rest_of_line(keyword.line)
    brace = bool(words) and words[-1].text == "{"
    name = " ".join(w.text for w in (words[:-1] if brace else words))
    if not name:
        raise IKFileError(tk.path, keyword.line, f"{keyword.text} needs a name")
    if name in names:
        raise IKFileError(tk.path, keyword.line, f"joint name {name!r} used twice")
    if not brace:
        tk.expect("{", f" after {keyword.text} {name}")
    names.add(name)
    return name


def _open_joint(tk: _Tokens, keyword: Token, parent: int, names: set[str]) -> BvhJoint:
    """``JOINT name {  OFFSET x y z  CHANNELS n …``: the joint up to its children (either order of
    OFFSET and CHANNELS; a joint without CHANNELS has none)."""
    name = _joint_name(tk, keyword, names)
    offset: tuple[Vec3, int] | None = None
    chans: tuple[str, ...] | None = None
    while offset is None or chans is None:
        t = tk.peek()
        word = t.text.upper() if t is not None else ""
        if word == "OFFSET" and offset is None:
            offset = _offset(tk, name)
        elif word == "CHANNELS" and chans is None:
            chans = _channels(tk, name)
        elif offset is not None and word in ("JOINT", "END", "}"):
            chans = ()
        else:
            tk.expect("OFFSET" if offset is None else "CHANNELS", f" in joint {name!r}")
    return BvhJoint(name, parent, keyword.line, offset[0], offset[1], chans)


def _end_site(tk: _Tokens, keyword: Token, joint: BvhJoint) -> BvhJoint:
    tk.expect("Site", " after End")
    tk.expect("{", " after End Site")
    if joint.end_site is not None:
        raise IKFileError(tk.path, keyword.line, f"joint {joint.name!r} has two End Sites")
    off, line = _offset(tk, f"End Site of {joint.name}")
    tk.expect("}", f" closing the End Site of {joint.name!r}")
    return replace(joint, end_site=off, end_line=line)


def _after_hierarchy(word: str) -> str:
    """The problem when ``word`` follows the root's closing brace (only ``MOTION`` may)."""
    low = word.lower()
    if low == "root":
        return "a second ROOT is not supported (one skeleton per BVH file)"
    if low.rstrip(":") in ("frames", "frame"):
        return (f"the MOTION line is missing: {word!r} follows the hierarchy, where MOTION (then "
                f"'Frames: N' and 'Frame Time: T') was expected")
    if NUMBER.fullmatch(word) is not None:
        return (f"the MOTION line and the 'Frames: N' / 'Frame Time: T' header are missing: the number "
                f"{word!r} follows the hierarchy, where MOTION was expected")
    return f"unexpected {word!r} after the hierarchy, where MOTION was expected"


def _parse_hierarchy(tk: _Tokens) -> list[BvhJoint]:
    """The joints in file order (a parent before its children). Iterative: any nesting depth up to
    :data:`_MAX_DEPTH` without recursion."""
    tk.expect("HIERARCHY")
    root = tk.expect("ROOT")
    names: set[str] = set()
    joints = [_open_joint(tk, root, -1, names)]
    stack = [0]
    while stack:
        me = stack[-1]
        t = tk.next(f"'}}' closing joint {joints[me].name!r}")
        word = t.text.upper()
        if word == "}":
            stack.pop()
        elif word == "JOINT":
            if len(stack) > _MAX_DEPTH:
                raise IKFileError(tk.path, t.line, f"joints nested more than {_MAX_DEPTH} levels deep")
            joints.append(_open_joint(tk, t, me, names))
            stack.append(len(joints) - 1)
        elif word == "END":
            joints[me] = _end_site(tk, t, joints[me])
        else:
            raise IKFileError(tk.path, t.line, f"unexpected {t.text!r} in joint {joints[me].name!r}")
    extra = tk.peek()
    if extra is not None:
        raise IKFileError(tk.path, extra.line, _after_hierarchy(extra.text))
    if tk.motion_line is None:
        raise IKFileError(tk.path, tk.src.line or None, "no MOTION section (file truncated?)")
    return joints


# -- linking: joints -> skeleton -------------------------------------------------------------------


def _bone_vector(joints: list[BvhJoint], first_child: dict[int, int], i: int) -> Vec3:
    j = joints[i]
    if j.end_site is not None:
        return j.end_site
    if i in first_child:
        return joints[first_child[i]].offset
    return (0.0, 0.0, 0.0)


def _check_extent(path: Path, joints: list[BvhJoint], scale: float) -> float:
    """The sum of all (scaled) OFFSET and End Site lengths: a bound on every FK coordinate of the rest
    pose. A file whose bound reaches :data:`LIMIT` is refused at the OFFSET that crosses it."""
    total = 0.0
    for j in joints:
        for vec, line in ((j.offset, j.offset_line), (j.end_site, j.end_line)):
            if vec is None:
                continue
            total += scale * math.hypot(*vec)  # hypot: no overflow of the squares (1e200² = inf)
            if not total < LIMIT:
                raise IKFileError(path, line, f"OFFSET {vec} of joint {j.name!r} puts the skeleton more than "
                                              f"{LIMIT:g} units across: too large for 64-bit forward kinematics")
    return total


def _skeleton(path: Path, joints: list[BvhJoint], scale: float) -> Skeleton:
    """Bones from the joints: pivot at the joint, bone vector to the first child or the End Site."""
    first_child: dict[int, int] = {}
    for k, j in enumerate(joints):
        first_child.setdefault(j.parent, k)
    bones = []
    for i, j in enumerate(joints):
        vec = tuple(scale * v for v in _bone_vector(joints, first_child, i))
        n = math.hypot(*vec)
        d = (vec[0] / n, vec[1] / n, vec[2] / n) if n > 0 else (0.0, 0.0, 0.0)
        rot = tuple(c for c in j.channels if c in ROT_DOFS)
        off = (scale * j.offset[0], scale * j.offset[1], scale * j.offset[2])
        bones.append(Bone(name=j.name, parent=None if j.parent < 0 else joints[j.parent].name, direction=d,
                          length=n, dof=j.channels, offset=off, rotation_order=rot))
    meta = {"end_sites": {j.name: j.end_site for j in joints if j.end_site is not None},
            "joint_order": [j.name for j in joints]}
    return Skeleton(bones, name=path.stem, source=str(path), scale=float(scale), fmt="bvh", meta=meta)


# -- motion ----------------------------------------------------------------------------------------


def _nonblank(src: TextLines, what: str, after: int) -> tuple[int, str]:
    for ln, s in src:
        if s.strip():
            return ln, s.strip()
    raise IKFileError(src.path, after, f"the file ends where {what} was expected")


def _motion_header(src: TextLines, motion_line: int, n_channels: int) -> MotionHeader:
    """``Frames: n`` and ``Frame Time: t`` (case and spacing free); ``n`` must fit in the file."""
    ln1, s1 = _nonblank(src, "'Frames: N'", motion_line)
    m = _FRAMES.match(s1)
    if m is None or not (m.group(1).isascii() and m.group(1).isdigit()):
        raise IKFileError(src.path, ln1, f"expected 'Frames: N', got {s1[:40]!r}")
    n = int(m.group(1))
    room = src.size // max(2 * n_channels, 1)  # a value takes at least a digit and a separator
    if n > room:
        raise IKFileError(src.path, ln1, f"'Frames: {n}' but the file ({src.size} bytes) has room for at most "
                                         f"{room} frames of {n_channels} values (frame count mismatch)")
    ln2, s2 = _nonblank(src, "'Frame Time: T'", ln1)
    m = _FRAME_TIME.match(s2)
    if m is None:
        raise IKFileError(src.path, ln2, f"expected 'Frame Time: T', got {s2[:40]!r}")
    ft = finite(m.group(1), src.path, ln2, "Frame Time")
    problem = frame_time_problem(ft)
    if problem is not None:
        raise IKFileError(src.path, ln2, f"Frame Time {problem}, got {m.group(1)}")
    return MotionHeader(n, ft, ln1)


def _parse_slow(src: TextLines, block: list[str], first: int, dest: F64, row0: int) -> list[int]:
    """Line by line, with the exact error; blank lines are skipped. Returns the rows' line numbers."""
    nch = dest.shape[1]
    rows: list[int] = []
    for k, s in enumerate(block):
        toks = s.split()
        if not toks:
            continue
        ln, f = first + k, row0 + len(rows) + 1
        if len(toks) != nch:
            raise IKFileError(src.path, ln, f"frame {f} has {len(toks)} values; the hierarchy has {nch} channels")
        bad = next((t for t in toks if NUMBER.fullmatch(t) is None), None)
        if bad is not None:
            if bad.lower().lstrip("+-") in ("inf", "infinity", "nan"):
                raise IKFileError(src.path, ln, f"non-finite value in frame {f}: {bad!r} (NaN or inf)")
            raise IKFileError(src.path, ln, f"bad number {bad!r} in frame {f} (a number is an optional sign, "
                                            f"ASCII digits, an optional point and exponent)")
        vals = [float(t) for t in toks]
        if not all(math.isfinite(v) for v in vals):
            raise IKFileError(src.path, ln, f"non-finite value in frame {f} (too large for a 64-bit float)")
        dest[len(rows)] = vals
        rows.append(ln)
    return rows


def _parse_block(src: TextLines, block: list[str], first: int, dest: F64, row0: int) -> list[int] | range:
    """Parse frame lines into ``dest`` (numpy's C parser; on any doubt the slow path finds the line)."""
    nch = dest.shape[1]
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # "input contained no data" for blank lines
            vals = np.loadtxt(block, dtype=float, ndmin=2, comments=None)
    except ValueError:
        vals = None
    if vals is not None and vals.shape == (len(block), nch) and np.isfinite(vals).all():
        dest[: len(block)] = vals
        return range(first, first + len(block))
    return _parse_slow(src, block, first, dest, row0)


@dataclass(frozen=True)
class _Convert:
    """File values → theta, in place: degrees → radians, ``τ = scale · channel − offset``; and the FK
    bound (``extent`` + Σ|τ| per frame must stay below :data:`LIMIT`)."""

    rot: NDArray[np.intp]
    trans: NDArray[np.intp]
    trans_offset: F64
    scale: float
    extent: float

    def __call__(self, src: TextLines, vals: F64, lines: list[int] | range) -> None:
        vals[:, self.rot] = np.radians(vals[:, self.rot])
        if len(self.trans) == 0:
            return
        tau = vals[:, self.trans] * self.scale - self.trans_offset
        bound = self.extent + np.abs(tau).sum(axis=1)
        bad = np.flatnonzero(~(bound < LIMIT))
        if len(bad):
            raise IKFileError(src.path, lines[int(bad[0])], f"position channels put the skeleton more than "
                                                            f"{LIMIT:g} units away: too large for 64-bit FK")
        vals[:, self.trans] = tau


def _read_frames(src: TextLines, head: MotionHeader, nch: int, convert: _Convert) -> F64:
    """The frame lines, streamed block by block into one preallocated ``(n, nch)`` array."""
    try:
        out = np.empty((head.n_frames, nch))
    except MemoryError:
        raise IKFileError(src.path, head.line, f"not enough memory for {head.n_frames} frames of {nch} values "
                                               f"({head.n_frames * nch * 8 / 2**30:.1f} GiB)") from None
    row = 0
    while row < head.n_frames and nch > 0:
        first = src.line + 1
        block = src.block(min(BLOCK, head.n_frames - row))
        if not block:
            raise IKFileError(src.path, head.line, f"'Frames: {head.n_frames}' but only {row} frame lines "
                                                   f"follow (frame count mismatch; file truncated?)")
        lines = _parse_block(src, block, first, out[row:], row)
        convert(src, out[row: row + len(lines)], lines)
        row += len(lines)
    for ln, s in src:
        if s.strip():
            what = "the hierarchy has no channels" if nch == 0 else f"frame line {head.n_frames + 1} is beyond"
            raise IKFileError(src.path, ln, f"{what} 'Frames: {head.n_frames}' (frame count mismatch)")
    return out


def _converter(sk: Skeleton, file_cols: NDArray[np.intp], extent: float) -> _Convert:
    """The conversion of the file's columns (``file_cols[j]``: the theta index of column ``j``)."""
    is_rot = sk.dof_is_rot[file_cols]
    trans = np.flatnonzero(~is_rot)
    off = np.array([sk.offset[sk.dof_bone[k], "xyz".index(sk.dof_names[k][1][1])] for k in file_cols[trans]],
                   dtype=float)
    return _Convert(np.flatnonzero(is_rot), trans, off, sk.scale, extent)


def load_bvh(path: str | Path, scale: float = 1.0) -> tuple[Skeleton, Motion]:
    """Read a BVH file: ``(skeleton, motion)``; ``scale`` multiplies offsets and position channels.

    Memory: the frames array plus a block of :data:`BLOCK` lines; time: linear in the file.
    ``Frames: 0`` gives a motion of zero frames (a skeleton without motion).
    """
    path = Path(path)
    if not (isinstance(scale, (int, float)) and math.isfinite(scale) and scale > 0):
        raise ParameterError(f"scale must be a positive finite number, got {scale!r}")
    with TextLines(path, "BVH") as src:
        tk = _Tokens(src)
        joints = _parse_hierarchy(tk)
        extent = _check_extent(path, joints, float(scale))
        sk = _skeleton(path, joints, float(scale))
        assert tk.motion_line is not None
        head = _motion_header(src, tk.motion_line, sk.n_dof)
        file_cols = np.concatenate([sk.bone_dofs[sk.index(j.name)] for j in joints]).astype(np.intp)
        raw = _read_frames(src, head, sk.n_dof, _converter(sk, file_cols, extent))
    identity = bool(np.array_equal(file_cols, np.arange(sk.n_dof)))
    frames = raw if identity else raw[:, np.argsort(file_cols)]
    frames.setflags(write=False)
    return sk, Motion(sk, frames, np.arange(1, head.n_frames + 1), frame_time=head.frame_time, source=str(path))


# -- writer ----------------------------------------------------------------------------------------


def _native(sk: Skeleton) -> bool:
    """Whether each bone's rotation is expressible by its own channels (BVH-style skeleton)."""
    for i, b in enumerate(sk.bones):
        rot = tuple(d for d in b.dof if d in ROT_DOFS)
        if not np.allclose(sk.C[i], np.eye(3)) or b.matrix_order() != rot:
            return False
    return True


def _preimage(f: Callable[[F64], F64], y: F64, x: F64, steps: int = 4) -> F64:
    """``x`` nudged by up to ``steps`` ulps where that makes ``f(x) == y`` exactly, so that the values
    the writer prints read back to the same doubles; left as it is where no nearby double does."""
    x = x.copy()
    bad = f(x) != y
    for direction in (np.inf, -np.inf):
        trial = x.copy()
        for _ in range(steps):
            if not bad.any():
                return x
            trial = np.nextafter(trial, direction)
            hit = bad & (f(trial) == y)
            x[hit] = trial[hit]
            bad &= ~hit
    return x


def _position_reader(o: float, s: float) -> Callable[[F64], F64]:
    """What the reader makes of a written position channel ``c``: ``τ = s · c − o``."""
    return lambda c: c * s - o


@dataclass(frozen=True)
class _WritePlan:
    """Per bone: the channels written, and for a converted (ASF) skeleton ZYX Euler channels."""

    native: bool
    channels: tuple[tuple[str, ...], ...]
    order: tuple[int, ...]  # bones in writing (depth-first) order


def _write_plan(sk: Skeleton) -> _WritePlan:
    native = _native(sk)
    chans = tuple(b.dof if native else tuple(d for d in b.dof if d in TRANS_DOFS) + ("rz", "ry", "rx")
                  for b in sk.bones)
    return _WritePlan(native, chans, tuple(range(sk.n_bones)))  # topological order is depth-first


def _hierarchy_lines(sk: Skeleton, plan: _WritePlan) -> Iterator[str]:
    """``HIERARCHY`` … the closing brace of the root; iterative (no recursion limit)."""
    s = sk.scale
    kids: dict[int, list[int]] = {i: [] for i in range(sk.n_bones)}
    for k in range(1, sk.n_bones):
        kids[int(sk.parent[k])].append(k)
    end_sites = sk.meta.get("end_sites")
    ends = end_sites if plan.native and isinstance(end_sites, dict) else {}
    yield "HIERARCHY"
    todo: list[tuple[int, int, bool]] = [(0, 0, True)]
    while todo:
        i, depth, opening = todo.pop()
        pad, b = "\t" * depth, sk.bones[i]
        if not opening:
            es = ends.get(b.name) if plan.native else None
            if es is None and not kids[i] and b.length > 0:
                es = tuple(sk.vector[i])
            if es is not None:
                yield from (f"{pad}\tEnd Site", f"{pad}\t{{", f"{pad}\t\tOFFSET " + _fmt3(es, s), f"{pad}\t}}")
            yield pad + "}"
            continue
        yield f"{pad}{'ROOT' if depth == 0 else 'JOINT'} {b.name}"
        yield pad + "{"
        yield f"{pad}\tOFFSET " + _fmt3(b.offset, s)
        yield f"{pad}\tCHANNELS {len(plan.channels[i])} " + " ".join(_CHANNEL_OUT[c] for c in plan.channels[i])
        todo.append((i, depth, False))
        todo.extend((k, depth + 1, True) for k in reversed(kids[i]))


def _fmt3(v: tuple[float, ...] | F64, s: float) -> str:
    return " ".join(repr(float(x) / s) for x in v)


def zyx_degrees(R: F64) -> tuple[F64, F64, F64]:
    """Angles ``(z, y, x)`` in degrees with ``R = Rz(z) · Ry(y) · Rx(x)`` (``R``: ``(…, 3, 3)``).

    ``R[2, 0] = −sin y`` and ``cos y ≥ 0``, so ``y = atan2(−R₂₀, hypot(R₀₀, R₁₀))`` (accurate near
    ±90°, unlike ``asin``), ``z = atan2(R₁₀, R₀₀)``, ``x = atan2(R₂₁, R₂₂)``; at ``y = ±90°`` only
    ``x ∓ z`` is defined, and ``z = 0``, ``x = atan2(−R₁₂, R₁₁)`` is taken.
    """
    c = np.hypot(R[..., 0, 0], R[..., 1, 0])
    y = np.arctan2(-R[..., 2, 0], c)
    lock = c < 1e-12
    z = np.where(lock, 0.0, np.arctan2(R[..., 1, 0], R[..., 0, 0]))
    x = np.where(lock, np.arctan2(-R[..., 1, 2], R[..., 1, 1]), np.arctan2(R[..., 2, 1], R[..., 2, 2]))
    return np.degrees(z), np.degrees(y), np.degrees(x)


def _channel_values(sk: Skeleton, plan: _WritePlan, theta: F64) -> F64:
    """``(frames, channels)`` in file order: degrees, and ``(offset + τ) / scale`` for positions."""
    s = sk.scale
    cols: list[F64] = []
    for i in plan.order:
        for k in sk.bone_dofs[i]:
            tau = theta[:, k]
            if sk.dof_is_rot[k]:
                if plan.native:
                    cols.append(_preimage(np.radians, tau, np.degrees(tau)))
                continue
            o = sk.offset[i, "xyz".index(sk.dof_names[k][1][1])]
            cols.append(_preimage(_position_reader(o, s), tau, (o + tau) / s))
        if not plan.native:
            L = sk.C[i] @ euler([int(a) for a in sk.rot_axes[i]], theta[:, sk.rot_idx[i]]) @ sk.Cinv[i]
            cols.extend(zyx_degrees(L))
    return np.stack(cols, axis=1) if cols else np.zeros((len(theta), 0))


def _write_frames(fh: TextIO, sk: Skeleton, plan: _WritePlan, frames: F64) -> None:
    for a in range(0, len(frames), BLOCK):
        vals = _channel_values(sk, plan, frames[a: a + BLOCK])
        fh.write("".join(" ".join(map(repr, row)) + "\n" for row in vals.tolist()))


def save_bvh(path: str | Path, sk: Skeleton, motion: Motion) -> None:
    """Write ``motion`` as BVH (frames written block by block).

    A BVH-style skeleton is written with its own channels: reading the file back gives the same
    doubles. Any other skeleton (ASF, with its ``axis`` rotations ``C``) is converted: every bone
    gets ``Zrotation Yrotation Xrotation`` channels holding its local rotation ``C M C⁻¹`` (after its
    position channels, if it has translation DOF), so the world positions of all joints are unchanged.
    """
    if motion.skeleton.n_dof != sk.n_dof:
        raise InputError(f"the motion has {motion.skeleton.n_dof} DOF per frame but the skeleton {sk.n_dof}: "
                         f"it does not belong to this skeleton")
    plan = _write_plan(sk)
    with Path(path).open("w", encoding="utf-8", newline="\n") as fh:
        fh.write("\n".join(_hierarchy_lines(sk, plan)) + "\n")
        fh.write(f"MOTION\nFrames: {motion.n_frames}\nFrame Time: {motion.frame_time!r}\n")
        _write_frames(fh, sk, plan, motion.frames)
