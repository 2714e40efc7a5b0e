"""Acclaim AMC motion files: a streaming reader and a writer.

An AMC file has a header (``#`` comments, ``:FULLY-SPECIFIED``, ``:DEGREES`` or ``:RADIANS``,
mocapPlayer's ``:FORCE-ALL-JOINTS-BE-3DOF``; keywords in any case), then frames: a frame number
on its own line followed by ``bone v1 v2 …`` lines, in any bone order, the values in the order of
that bone's ASF ``dof`` line (the root's in ``:root order``; see :mod:`ikteach.io.amc_layout`).
Angles become radians; the root translation is multiplied by the skeleton's ``scale``.

A bone left out of a frame: under ``:FULLY-SPECIFIED`` (every bone in every frame) it keeps the
previous frame's value and an :class:`~ikteach.errors.IKFileWarning` names the file, the frame's
line and the bones (``strict=True`` makes it an :class:`~ikteach.errors.IKFileError`); without
that keyword it stays at its rest value 0.

The reader streams: lines are read one at a time and converted a chunk at a time (a few
thousand lines) straight into a float array sized by a first, byte-level count of the frame
lines, so memory stays near twice the motion itself (the array, and the copy the
:class:`~ikteach.model.skeleton.Motion` keeps) and time is linear in the file.
"""

from __future__ import annotations

import math
import re
import warnings
from collections.abc import Iterable
from dataclasses import replace
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..errors import IKFileError, IKFileWarning, ParameterError
from ..model.skeleton import ROT_DOFS, Motion, Skeleton
from .amc_layout import AmcHeader, AmcLayout, BoneIndex, layout
from .asf_link import REACH_LIMIT
from .text import finite, iter_lines, strip_comment

CHUNK_LINES = 8192
DROPPED_QUIET = 1e-3  # dropped :FORCE-ALL-JOINTS-BE-3DOF values up to this size (file units) are round-off
_FRAME_LINE = re.compile(rb"(?m)^[ \t]*-?[0-9]+[ \t]*\r?$")
_KEYWORDS = {":FULLY-SPECIFIED", ":DEGREES", ":RADIANS", ":FORCE-ALL-JOINTS-BE-3DOF"}


def count_frame_lines(path: Path) -> int:
    """How many lines of the file are a bare integer (the frame lines), counted on the bytes in
    blocks: the reader's first guess of the number of frames (it grows the array if wrong)."""
    n, tail = 0, b""
    try:
        with path.open("rb") as fh:
            while block := fh.read(1 << 24):
                block = tail + block
                cut = block.rfind(b"\n") + 1
                n += len(_FRAME_LINE.findall(block, 0, cut))
                tail = block[cut:]
    except OSError:
        return 0  # the reader reports the problem
    return n + len(_FRAME_LINE.findall(tail))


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
    """The state of one pass over an AMC file (see :func:`load_amc`)."""

    def __init__(self, path: Path, sk: Skeleton, strict: bool, capacity: int) -> None:
        self.path, self.sk, self.strict = path, sk, strict
        self.header = AmcHeader(degrees=sk.meta.get("angle_unit", "deg") == "deg" if sk.fmt == "asf" else True)
        self.lay: AmcLayout | None = None
        self.frames = np.zeros((max(capacity, 1), sk.n_dof + 1))
        self.numbers: list[int] = []
        self.number_lines: list[int] = []
        # the current chunk: per bone line its slot, line number and value tokens; per frame its first line
        self.slots: list[int] = []
        self.lnos: list[int] = []
        self.tokens: list[str] = []
        self.frame_starts: list[int] = []
        self.chunk_first_frame = 0
        self.fills: list[tuple[int, int, int]] = []  # (frame, slot, line) kept from the frame before
        self.dropped = (0.0, 0)  # (largest |value| dropped by :FORCE-ALL-JOINTS-BE-3DOF, its line)

    # -- the per-line loop --------------------------------------------------------------------
    def read(self, lines: Iterable[str]) -> None:
        index: BoneIndex | None = None
        seen: list[int] = []
        seen_line: list[int] = []
        width1: list[int] = []
        frame = -1
        for ln, raw in enumerate(lines, start=1):
            s = strip_comment(raw) if "#" in raw else raw.strip()
            if not s:
                continue
            toks = s.split()
            slot = index.exact.get(toks[0]) if index is not None else None
            if slot is None:
                slot = self._other(ln, s, toks, index)
                if index is None and self.lay is not None:
                    index, width1 = BoneIndex(self.lay), [int(w) + 1 for w in self.lay.widths]
                    seen, seen_line = [-1] * len(width1), [0] * len(width1)
                if slot is None:
                    frame = len(self.numbers) - 1
                    continue
            if seen[slot] == frame:
                raise IKFileError(self.path, ln, f"bone {toks[0]!r} appears twice in frame {self.numbers[-1]} "
                                                 f"(first at line {seen_line[slot]})")
            seen[slot], seen_line[slot] = frame, ln
            if len(toks) != width1[slot]:
                self._count_error(ln, toks, slot)
            if width1[slot] > 1:
                self.slots.append(slot)
                self.lnos.append(ln)
                self.tokens += toks[1:]
        self._end_frame()
        self._flush()

    def _other(self, ln: int, s: str, toks: list[str], index: BoneIndex | None) -> int | None:
        """A line that is not a known bone: a header keyword, a frame number, a bone spelled in
        another case (its slot), or an error."""
        if s[0] == ":":
            if self.numbers:
                raise IKFileError(self.path, ln, f"header keyword {s!r} after the first frame")
            self.header = _header(self.path, ln, s, self.header)
            return None
        name = toks[0]
        if len(toks) == 1 and name.isascii() and name.lstrip("-").isdigit():
            self._new_frame(ln, int(name))
            return None
        if index is None:
            raise IKFileError(self.path, ln, f"{s[:40]!r} before the first frame number")
        slot = index.lookup(name)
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

    # -- frames ---------------------------------------------------------------------------------
    def _new_frame(self, ln: int, n: int) -> None:
        if self.lay is None:
            self.lay = layout(self.sk, self.header)
        if self.numbers:
            if n <= self.numbers[-1]:
                raise IKFileError(self.path, ln, f"frame number {n} does not follow frame {self.numbers[-1]}")
            self._end_frame()
        if len(self.slots) >= CHUNK_LINES:
            self._flush()
        self.numbers.append(n)
        self.number_lines.append(ln)
        self.frame_starts.append(len(self.slots))

    def _end_frame(self) -> None:
        """After the last line of a frame: are all bones there (under :FULLY-SPECIFIED)?"""
        if not self.numbers or self.lay is None or not self.header.fully_specified:
            return
        if len(self.slots) - self.frame_starts[-1] == self.lay.expected:
            return
        f = len(self.numbers) - 1
        present = set(self.slots[self.frame_starts[-1]:])
        missing = [k for k, s in enumerate(self.lay.slots) if s.width and k not in present]
        names = ", ".join(self.lay.slots[k].name for k in missing)
        ln = self.number_lines[-1]
        what = f"frame {self.numbers[-1]} has no line for bone(s) {names} (the file says :FULLY-SPECIFIED)"
        if self.strict:
            raise IKFileError(self.path, ln, what)
        kept = "kept the previous frame's values" if f > 0 else "left at the rest value 0 (first frame)"
        warnings.warn(IKFileWarning(self.path, ln, f"{what}; {kept}"), stacklevel=4)
        self.fills += [(f, k, ln) for k in missing]

    # -- chunks ---------------------------------------------------------------------------------
    def _values(self, lay: AmcLayout, w: NDArray[np.intp]) -> NDArray[np.float64]:
        """The chunk's tokens as floats; on a bad token, the line and the token are named."""
        try:
            vals = np.array(self.tokens, dtype=float)
            if np.isfinite(vals).all():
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
        if lay is None or not self.frame_starts:
            return
        slots = np.array(self.slots, dtype=np.intp)
        w = lay.widths[slots]
        vals = self._values(lay, w)
        starts = np.array(self.frame_starts + [len(self.slots)], dtype=np.intp)
        rows = np.repeat(np.arange(len(starts) - 1) + self.chunk_first_frame, np.diff(starts))
        first = np.cumsum(w) - w
        k = np.arange(vals.size) - np.repeat(first, w)
        col = lay.colmap[np.repeat(slots, w), k]
        self._convert(lay, vals, col, np.repeat(np.arange(len(w)), w))
        self._grow(self.chunk_first_frame + len(self.frame_starts))
        self.frames.reshape(-1)[np.repeat(rows, w) * (lay.n_dof + 1) + col] = vals
        self._apply_fills()
        self.chunk_first_frame += len(starts) - 1
        self.slots, self.lnos, self.tokens, self.frame_starts = [], [], [], []

    def _convert(self, lay: AmcLayout, vals: NDArray[np.float64], col: NDArray[np.intp],
                 line_of: NDArray[np.intp]) -> None:
        """Degrees → radians, translations × scale (refusing those FK could not compute with),
        and note the largest value dropped by :FORCE-ALL-JOINTS-BE-3DOF."""
        rot = lay.is_rot[col]
        if self.header.degrees:
            vals[rot] = np.radians(vals[rot])
        trans = ~rot & (col < lay.n_dof)
        vals[trans] *= self.sk.scale
        too_far = trans & ~(np.abs(vals) <= REACH_LIMIT)
        if too_far.any():
            i = int(np.argmax(too_far))
            raise IKFileError(self.path, self.lnos[int(line_of[i])],
                              f"translation {self.tokens[i]} is too far out to compute with "
                              f"(beyond {REACH_LIMIT:g}); forward kinematics would overflow")
        dropped = col == lay.n_dof
        if dropped.any():
            i = int(np.argmax(np.where(dropped, np.abs(vals), -1.0)))
            if abs(vals[i]) > self.dropped[0]:
                self.dropped = (float(abs(vals[i])), self.lnos[int(line_of[i])])

    def _grow(self, rows: int) -> None:
        if rows > len(self.frames):
            bigger = np.zeros((max(rows, len(self.frames) * 3 // 2 + 16), self.frames.shape[1]))
            bigger[: len(self.frames)] = self.frames
            self.frames = bigger

    def _apply_fills(self) -> None:
        for f, slot, _ in self.fills:
            if f > 0 and f < self.chunk_first_frame + len(self.frame_starts):
                cols = list(self.lay.slots[slot].cols) if self.lay else []
                self.frames[f, cols] = self.frames[f - 1, cols]
        self.fills = [x for x in self.fills if x[0] >= self.chunk_first_frame + len(self.frame_starts)]

    def motion(self, frame_time: float) -> Motion:
        if not self.numbers:
            raise IKFileError(self.path, None, "no frames (expected a frame number line, then bone lines)")
        if self.dropped[0] > DROPPED_QUIET:
            unit = "degrees" if self.header.degrees else "radians"
            warnings.warn(IKFileWarning(self.path, self.dropped[1], (
                f"values for rotations the skeleton's bones do not have (:FORCE-ALL-JOINTS-BE-3DOF) were dropped; "
                f"the largest, {self.dropped[0]:.6g} {unit}, is on this line")), stacklevel=3)
        n = len(self.numbers)
        view = self.frames[:n, : self.sk.n_dof]
        self.frames = np.empty((0, 0))
        return Motion(self.sk, view, np.array(self.numbers), frame_time=frame_time, source=str(self.path))


def load_amc(path: str | Path, sk: Skeleton, frame_time: float = 1.0 / 120.0, strict: bool = False) -> Motion:
    """Read an AMC file for skeleton ``sk`` (from :func:`ikteach.load_asf`).

    ``frame_time`` (seconds per frame) is not stored in AMC; CMU clips are 120 fps. ``strict``
    turns a bone missing from a frame of a ``:FULLY-SPECIFIED`` file into an error (by default
    it is a warning, and the bone keeps the previous frame's value). Errors are
    :class:`ikteach.IKFileError` naming the file, the line and the problem.
    """
    if not (isinstance(frame_time, (int, float)) and math.isfinite(frame_time) and frame_time > 0):
        raise ParameterError(f"frame_time must be a positive number of seconds, got {frame_time!r}")
    path = Path(path)
    reader = AmcReader(path, sk, strict, count_frame_lines(path))
    reader.read(iter_lines(path, "AMC"))
    return reader.motion(frame_time)


def _bone_values(sk: Skeleton, th: NDArray[np.float64], i: int, degrees: bool) -> list[float]:
    out = []
    for k in sk.bone_dofs[i]:
        if sk.dof_names[k][1] in ROT_DOFS:
            out.append(math.degrees(th[k]) if degrees else float(th[k]))
        else:
            out.append(float(th[k]) / sk.scale)
    return out


def save_amc(path: str | Path, sk: Skeleton, motion: Motion, degrees: bool = True) -> None:
    """Write ``motion`` as AMC (degrees by default; root translation divided by ``sk.scale``).

    Values are written with 17 significant digits so reading back gives the same numbers.
    """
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
