"""Acclaim AMC motion files: a streaming reader and a writer.

An AMC file has a header (``#`` comments, ``:FULLY-SPECIFIED``, ``:DEGREES`` or ``:RADIANS``,
mocapPlayer's ``:FORCE-ALL-JOINTS-BE-3DOF``, see below; keywords in any case), then frames: a frame number
on its own line followed by ``bone v1 v2 …`` lines, in any bone order, the values in the order of
that bone's ASF ``dof`` line (the root's in ``:root order``; see :mod:`ikteach.io.amc_layout`).
Angles become radians; the root translation is multiplied by the skeleton's ``scale``. A value is
a number of the formats' grammar (:data:`ikteach.io.text.NUMBER`: no ``1_0``, no ``inf``).

``:FORCE-ALL-JOINTS-BE-3DOF`` (CMU's mocapPlayer) is read as mocapPlayer reads it: every bone
with DOF has three rotations, the ones its ASF lacks appended after its own DOF in ``x y z``
order, all applied, composed ``Rz · Ry · Rx`` (:mod:`ikteach.io.amc_layout`). The motion is then
for a skeleton with those added DOF, ``motion.skeleton`` (:func:`~ikteach.io.amc_layout.all_rotations`
of the ASF skeleton), not for the skeleton passed in.

A bone left out of a frame: under ``:FULLY-SPECIFIED`` (every bone in every frame) it keeps the
previous frame's value and an :class:`~ikteach.errors.IKFileWarning` names the file, the frame's
line and the bones (``strict=True`` makes it an :class:`~ikteach.errors.IKFileError`); without
that keyword it stays at its rest value 0.

The reader streams, in blocks of lines: runs of frames laid out like the first frame go through
the fast path (:mod:`ikteach.io.amc_fast`, whole-list operations), any other line through the
careful path, one line at a time, its values converted a chunk at a time (a few thousand lines).
Both write straight into one float array, allocated at its final size from a byte count of the
line ends and the first frame's number of lines (grown by half if that was wrong), and handed to
the :class:`~ikteach.model.skeleton.Motion` as it is: memory is the motion plus a constant, time
linear in the file.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..errors import IKFileError, IKFileWarning, ParameterError
from ..model.skeleton import ROT_DOFS, Motion, Skeleton
from .amc_fast import FrameTemplate, match_frames
from .amc_layout import AmcHeader, AmcLayout, BoneIndex, layout
from .asf_link import REACH_LIMIT
from .text import TextLines, finite, frame_time_problem, plain, strip_comment

CHUNK_LINES = 8192  # careful path: lines converted per NumPy call
BLOCK_LINES = 16384  # lines read per block
FIRST_BLOCK_LINES = 256  # until the first frame's structure is known (then the fast path can start)
_KEYWORDS = {":FULLY-SPECIFIED", ":DEGREES", ":RADIANS", ":FORCE-ALL-JOINTS-BE-3DOF"}


def count_lines(path: Path) -> int:
    """The number of line ends in the file (a byte count, fast): with the first frame's number of
    lines it gives the number of frames, so the array is allocated once at its final size."""
    n = 0
    try:
        with path.open("rb") as fh:
            while block := fh.read(1 << 24):
                n += block.count(b"\n")
    except OSError:
        return 0  # the reader reports the problem
    return n


def _header(path: Path, ln: int, s: str, h: AmcHeader) -> AmcHeader:
    key = s.split()[0].upper()
    if key not in _KEYWORDS:
        raise IKFileError(path, ln, f"unknown AMC keyword {s.split()[0]!r}")
    if key in (":DEGREES", ":RADIANS"):
        return replace(h, degrees=key == ":DEGREES")
    if key == ":FULLY-SPECIFIED":
        return replace(h, fully_specified=True)
    return replace(h, force_3dof=True)


class AmcReader:
    """The state of one pass over an AMC file (see :func:`load_amc`).

    Lines come in blocks. In each block, whole frames that repeat the first frame's structure are
    read by the fast path (:func:`~ikteach.io.amc_fast.match_frames`); every other line goes
    through the careful path (:meth:`careful`), which checks one line at a time and collects
    the values of a chunk of lines before converting them in one NumPy call (:meth:`_flush`)."""

    def __init__(self, path: Path, sk: Skeleton, strict: bool, n_lines: int) -> None:
        self.path, self.sk, self.strict = path, sk, strict
        self.header = AmcHeader(degrees=sk.meta.get("angle_unit", "deg") == "deg" if sk.fmt == "asf" else True)
        self.lay: AmcLayout | None = None
        self.index: BoneIndex | None = None
        self.width1: list[int] = []  # 1 + values per line, per slot
        self.seen: list[int] = []  # per slot: the frame (row) it was last seen in, and the line
        self.seen_line: list[int] = []
        self.n_lines = n_lines
        self.frames = np.zeros((16, sk.n_dof))
        self.nums = np.zeros(16, dtype=np.int64)
        self.n = 0  # frames so far (the last one may still be open in the careful path)
        self.open_frame = False
        self.last_line = 0  # line of the last frame number
        self.template: FrameTemplate | None = None
        # the careful path's chunk: per bone line its slot, line number and value tokens; per frame its first line
        self.slots: list[int] = []
        self.lnos: list[int] = []
        self.tokens: list[str] = []
        self.frame_starts: list[int] = []
        self.chunk_row = 0  # the row of the chunk's first frame
        self.fills: list[tuple[int, int]] = []  # (row, slot) to keep from the frame before
        self.out = sk  # the motion's skeleton (under :FORCE-ALL-JOINTS-BE-3DOF: with the added DOF)

    # -- blocks -----------------------------------------------------------------------------------
    def read(self, src: TextLines) -> None:
        while lines := src.block(BLOCK_LINES if self.template is not None else FIRST_BLOCK_LINES):
            first = src.line - len(lines) + 1
            i = 0
            if self.template is not None:
                i = next((j for j, s in enumerate(lines) if s.strip().isdigit()), len(lines))
                self.careful(lines[:i], first)
                i += self._fast(lines[i:], first + i)
            self.careful(lines[i:], first + i)
        self._end_frame()
        self._flush()

    def _fast(self, lines: list[str], first: int) -> int:
        """Read whole template frames at the start of ``lines``; the number of lines read."""
        t = self.template
        assert t is not None and self.lay is not None
        got = match_frames(t, lines, int(self.nums[self.n - 1]) if self.n else -(2**62))
        if got is None:
            return 0
        numbers, vals = got
        self._end_frame()
        self._flush()
        rows = np.arange(self.n, self.n + len(numbers))
        line_of = (first + t.lines * (rows - self.n)[:, None] + 1 + np.repeat(np.arange(len(t.widths)), t.widths))
        if not self._convert(vals.reshape(-1), np.tile(t.cols, len(numbers)), line_of.reshape(-1)):
            return 0
        self._grow(self.n + len(numbers))
        self.frames[self.n : self.n + len(numbers), t.cols] = vals
        self.nums[self.n : self.n + len(numbers)] = numbers
        self.n += len(numbers)
        self.chunk_row = self.n
        self.last_line = first + t.lines * (len(numbers) - 1)
        return t.lines * len(numbers)

    # -- the careful path, line by line -----------------------------------------------------------
    def careful(self, lines: list[str], first: int) -> None:
        seen, seen_line, width1 = self.seen, self.seen_line, self.width1
        row = self.n - 1
        for ln, raw in enumerate(lines, start=first):
            s = strip_comment(raw) if "#" in raw else raw.strip()
            if not s:
                continue
            toks = s.split()
            slot = self.index.exact.get(toks[0]) if self.index is not None else None
            if slot is None:
                slot = self._other(ln, s, toks)
                seen, seen_line, width1 = self.seen, self.seen_line, self.width1
                row = self.n - 1
                if slot is None:
                    continue
            if seen[slot] == row:
                raise IKFileError(self.path, ln, f"bone {toks[0]!r} appears twice in frame {self.nums[row]} "
                                                 f"(first at line {seen_line[slot]})")
            seen[slot], seen_line[slot] = row, ln
            if len(toks) != width1[slot]:
                self._count_error(ln, toks, slot)
            if width1[slot] > 1:
                self.slots.append(slot)
                self.lnos.append(ln)
                self.tokens += toks[1:]

    def _other(self, ln: int, s: str, toks: list[str]) -> int | None:
        """A line that is not a known bone: a header keyword, a frame number, a bone spelled in
        another case (its slot), or an error."""
        if s[0] == ":":
            if self.n:
                raise IKFileError(self.path, ln, f"header keyword {s!r} after the first frame")
            self.header = _header(self.path, ln, s, self.header)
            return None
        name = toks[0]
        if len(toks) == 1 and name.isascii() and name.lstrip("-").isdigit():
            if len(name.lstrip("-")) > 18:
                raise IKFileError(self.path, ln, f"frame number {name} is too large (at most 18 digits)")
            self._new_frame(ln, int(name))
            return None
        if self.index is None:
            raise IKFileError(self.path, ln, f"{s[:40]!r} before the first frame number")
        slot = self.index.lookup(name)
        if slot is None:
            raise IKFileError(self.path, ln, f"bone {name!r} is not in the skeleton {self.sk.name!r}")
        return slot

    def _count_error(self, ln: int, toks: list[str], slot: int) -> None:
        assert self.lay is not None
        s = self.lay.slots[slot]
        dof = self.sk.bone(s.name).dof
        what = f"bone {s.name!r} has {len(dof)} DOF ({' '.join(dof) or 'no DOF'})"
        if s.width != len(dof):
            what += f", so {s.width} values under :FORCE-ALL-JOINTS-BE-3DOF,"
        raise IKFileError(self.path, ln, f"{what} but the line has {len(toks) - 1} values")

    # -- frames -----------------------------------------------------------------------------------
    def _start(self) -> None:
        """At the first frame line: the header is complete, so the layout is known."""
        self.lay = layout(self.sk, self.header)
        self.out = self.lay.skeleton
        if self.out.n_dof != self.frames.shape[1]:  # no frame has values yet
            self.frames = np.zeros((len(self.frames), self.out.n_dof))
        self.index = BoneIndex(self.lay)
        self.width1 = [int(w) + 1 for w in self.lay.widths]
        self.seen, self.seen_line = [-1] * len(self.width1), [0] * len(self.width1)

    def _new_frame(self, ln: int, number: int) -> None:
        if self.lay is None:
            self._start()
        if self.n:
            if number <= self.nums[self.n - 1]:
                raise IKFileError(self.path, ln, f"frame number {number} does not follow frame {self.nums[self.n - 1]}")
            self._end_frame()
            if self.n == 1:
                self.template = self._template()
                per_frame = self.template.lines if self.template else 1 + len(self.slots)
                self._grow(1 + max(0, self.n_lines - ln + 1) // per_frame, exact=True)
        if len(self.slots) >= CHUNK_LINES:
            self._flush()
        self._grow(self.n + 1)
        self.nums[self.n] = number
        self.n += 1
        self.open_frame = True
        self.last_line = ln
        self.frame_starts.append(len(self.slots))

    def _template(self) -> FrameTemplate | None:
        """The first frame's structure, if it has every bone (else the fast path stays off)."""
        assert self.lay is not None
        lay, slots = self.lay, self.slots[self.frame_starts[-1]:] if self.frame_starts else []
        if len(slots) != lay.expected:
            return None
        cols = np.concatenate([lay.colmap[k, : lay.widths[k]] for k in slots])
        return FrameTemplate(tuple(lay.slots[k].name for k in slots), tuple(int(lay.widths[k]) for k in slots), cols)

    def _end_frame(self) -> None:
        """After the last line of a frame: are all bones there (under :FULLY-SPECIFIED)?"""
        if not self.open_frame or self.lay is None:
            return
        self.open_frame = False
        if not self.header.fully_specified or len(self.slots) - self.frame_starts[-1] == self.lay.expected:
            return
        present = set(self.slots[self.frame_starts[-1]:])
        missing = [k for k, s in enumerate(self.lay.slots) if s.width and k not in present]
        names = ", ".join(self.lay.slots[k].name for k in missing)
        what = f"frame {self.nums[self.n - 1]} has no line for bone(s) {names} (the file says :FULLY-SPECIFIED)"
        if self.strict:
            raise IKFileError(self.path, self.last_line, what)
        kept = "kept the previous frame's values" if self.n > 1 else "left at the rest value 0 (first frame)"
        warnings.warn(IKFileWarning(self.path, self.last_line, f"{what}; {kept}"), stacklevel=5)
        self.fills += [(self.n - 1, k) for k in missing]

    # -- chunks of the careful path -----------------------------------------------------------------
    def _values(self, lay: AmcLayout, w: NDArray[np.intp]) -> NDArray[np.float64]:
        """The chunk's tokens as floats; on a bad token, the line and the token are named."""
        try:
            vals = np.array(self.tokens, dtype=float)
            if np.isfinite(vals).all() and plain("".join(self.tokens)):  # the grammar, at C speed
                return vals
        except ValueError:
            pass
        out: list[float] = []  # the slow path, token by token: raises naming the first bad one
        ends = np.cumsum(w)
        for k, (slot, ln) in enumerate(zip(self.slots, self.lnos, strict=True)):
            out += [finite(t, self.path, ln, f"bone {lay.slots[slot].name!r}")
                    for t in self.tokens[int(ends[k] - w[k]):int(ends[k])]]
        return np.array(out)

    def _flush(self) -> None:
        """Convert the chunk and scatter it into ``frames`` (vectorised; no per-value Python)."""
        lay = self.lay
        if lay is not None and self.frame_starts:
            slots = np.array(self.slots, dtype=np.intp)
            w = lay.widths[slots]
            vals = self._values(lay, w)
            starts = np.array(self.frame_starts + [len(self.slots)], dtype=np.intp)
            rows = np.repeat(np.arange(len(starts) - 1) + self.chunk_row, np.diff(starts))
            k = np.arange(vals.size) - np.repeat(np.cumsum(w) - w, w)
            col = lay.colmap[np.repeat(slots, w), k]
            lnos = np.repeat(np.array(self.lnos, dtype=np.intp), w)
            self._convert(vals, col, lnos, careful=True)
            self.frames.reshape(-1)[np.repeat(rows, w) * lay.n_dof + col] = vals
            self._apply_fills()
        self.chunk_row = self.n
        self.slots, self.lnos, self.tokens, self.frame_starts = [], [], [], []

    def _convert(self, vals: NDArray[np.float64], col: NDArray[np.intp], lnos: NDArray[np.intp],
                 careful: bool = False) -> bool:
        """Degrees → radians, translations × scale, in place. A translation too far out for FK is an
        error in the careful path (naming its line) and ``False`` in the fast path (which then leaves
        it to the other)."""
        assert self.lay is not None
        rot = self.lay.is_rot[col]
        if self.header.degrees:
            vals[rot] = np.radians(vals[rot])
        trans = ~rot
        vals[trans] *= self.sk.scale
        too_far = trans & ~(np.abs(vals) <= REACH_LIMIT)
        if too_far.any():
            if not careful:
                return False
            i = int(np.argmax(too_far))
            raise IKFileError(self.path, int(lnos[i]), f"translation {self.tokens[i]} is too far out to compute with "
                                                       f"(beyond {REACH_LIMIT:g}); forward kinematics would overflow")
        return True

    def _grow(self, rows: int, exact: bool = False) -> None:
        """Room for ``rows`` frames: exactly (the estimate from the line count) or with 50 % spare."""
        if rows > len(self.frames):
            n = rows if exact else max(rows, len(self.frames) * 3 // 2 + 16)
            self.frames = np.concatenate([self.frames, np.zeros((n - len(self.frames), self.out.n_dof))])
            self.nums = np.concatenate([self.nums, np.zeros(n - len(self.nums), dtype=np.int64)])

    def _apply_fills(self) -> None:
        """Bones missing from a frame keep the previous frame's values (in frame order)."""
        assert self.lay is not None
        for row, slot in self.fills:
            cols = list(self.lay.slots[slot].cols)
            if row > 0:
                self.frames[row, cols] = self.frames[row - 1, cols]
        self.fills = []

    def motion(self, frame_time: float) -> Motion:
        if not self.n:
            raise IKFileError(self.path, None, "no frames (expected a frame number line, then bone lines)")
        frames = self.frames[: self.n] if self.n > 0.9 * len(self.frames) else self.frames[: self.n].copy()
        self.frames = np.empty((0, 0))
        frames.setflags(write=False)
        return Motion(self.out, frames, self.nums[: self.n].copy(), frame_time=frame_time, source=str(self.path))


def load_amc(path: str | Path, sk: Skeleton, frame_time: float = 1.0 / 120.0, strict: bool = False) -> Motion:
    """Read an AMC file for skeleton ``sk`` (from :func:`ikteach.load_asf`).

    ``frame_time`` (seconds per frame, in (0, 1e6]) is not stored in AMC; CMU clips are 120 fps.
    ``strict`` turns a bone missing from a frame of a ``:FULLY-SPECIFIED`` file into an error (by
    default it is a warning, and the bone keeps the previous frame's value). Errors are
    :class:`ikteach.IKFileError` naming the file, the line and the problem.

    The motion's skeleton is ``motion.skeleton``. It is ``sk``, except for a file with
    ``:FORCE-ALL-JOINTS-BE-3DOF`` (written by CMU's mocapPlayer): there every bone with DOF has
    three rotations, as mocapPlayer reads it, so ``motion.skeleton`` is ``sk`` with the added DOF
    (``motion.skeleton.meta["added_dof"]`` names them; see :mod:`ikteach.io.amc_layout`). Use that
    skeleton with the motion (forward kinematics, IK, :func:`save_amc`, :func:`~ikteach.save_asf`)::

        sk = ikteach.load_asf("131-dance.asf")
        motion = ikteach.load_amc("131_04-dance.amc", sk)
        fk = ikteach.forward_kinematics(motion.skeleton, motion)
    """
    ok = isinstance(frame_time, (int, float)) and math.isfinite(frame_time)
    problem = frame_time_problem(float(frame_time)) if ok else "must be a number of seconds"
    if problem is not None:
        raise ParameterError(f"frame_time {problem}, got {frame_time!r}")
    path = Path(path)
    reader = AmcReader(path, sk, strict, count_lines(path))
    with TextLines(path, "AMC") as src:
        reader.read(src)
    return reader.motion(frame_time)


def _bone_values(sk: Skeleton, th: NDArray[np.float64], i: int, degrees: bool) -> list[float]:
    out = []
    for k in sk.bone_dofs[i]:
        if sk.dof_names[k][1] in ROT_DOFS:
            out.append(math.degrees(th[k]) if degrees else float(th[k]))
        else:
            out.append(float(th[k]) / sk.scale)
    return out


def save_amc(path: str | Path, sk: Skeleton, motion: Motion, angle: str | bool = "deg", *,
             degrees: bool | None = None) -> None:
    """Write ``motion`` as AMC (root translation divided by ``sk.scale``); ``angle`` ``"deg"``
    (``:DEGREES``, the default) or ``"rad"`` (``:RADIANS``), the same keyword as
    :func:`ikteach.save_asf` (``degrees=True/False`` is its old form, accepted with a
    :class:`DeprecationWarning`).

    Values are written with 17 significant digits so reading back gives the same numbers.
    """
    if isinstance(angle, bool) or degrees is not None:  # the old degrees=, by keyword or by position
        warnings.warn("save_amc: `degrees=` is now `angle='deg'|'rad'` (as in save_asf; the old name goes in the "
                      "next release)", DeprecationWarning, stacklevel=2)
        angle = "deg" if (angle if isinstance(angle, bool) else degrees) else "rad"
    if angle not in ("deg", "rad"):
        raise ParameterError(f"angle must be 'deg' or 'rad', got {angle!r}")
    degrees = angle == "deg"
    if motion.skeleton.n_dof != sk.n_dof:
        raise ParameterError("the motion does not belong to this skeleton")
    assert motion.frame_numbers is not None
    with Path(path).open("w", encoding="utf-8") as fh:
        fh.write(f"#!OML:ASF {sk.source or sk.name}\n# written by ikteach\n:FULLY-SPECIFIED\n")
        fh.write(":DEGREES\n" if degrees else ":RADIANS\n")
        for num, th in zip(motion.frame_numbers, motion.frames, strict=True):
            fh.write(f"{int(num)}\n")
            for i, n in enumerate(sk.names):
                if len(sk.bone_dofs[i]):
                    fh.write(n + " " + " ".join(repr(v) for v in _bone_values(sk, th, i, degrees)) + "\n")
