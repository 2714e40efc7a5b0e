"""The fast path of the AMC reader: whole frames that repeat the first frame's line structure.

Most AMC files write every frame the same way: the frame number alone on a line, then the same
bones in the same order, each with the same number of values. :class:`FrameTemplate` records
that structure from the first frame (read by the careful line-by-line path) and
:func:`match_frames` then reads a run of ``k`` frames with a few whole-list operations instead of
Python code per line: it joins the lines with an end-of-line token between them and splits the
text into tokens once; the tokens that are not values (frame number, bone names, line ends) must
then be exactly the template's, frame after frame (so no line was split, joined, blank or
commented and every line has its number of values), the frame numbers must be integers that
increase, the values pass the grammar's screen (:func:`~ikteach.io.text.plain`) and all are
converted in one NumPy call. If any check fails it returns
``None`` and the careful path reads those lines (and names the line and the problem).
The two paths are tested to give identical arrays.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import compress

import numpy as np
from numpy.typing import NDArray

from .text import plain

END = "\x01"  # a token put at each line end, so the tokens of a run of lines say where lines end


@dataclass(frozen=True)
class FrameTemplate:
    """One frame's lines: bone ``names`` in file order, the number of values on each line, and
    ``cols``: the ``theta`` column of each value of a frame, in file order (``n_dof``: dropped)."""

    names: tuple[str, ...]
    widths: tuple[int, ...]
    cols: NDArray[np.intp]

    @property
    def lines(self) -> int:
        """Lines per frame (the frame-number line and one per bone)."""
        return 1 + len(self.names)

    @property
    def tokens(self) -> int:
        """Tokens per frame, line-end tokens included."""
        return 2 + sum(2 + w for w in self.widths)

    def value_mask(self) -> list[bool]:
        """Per token of a frame: is it a value (not the number, a name or a line end)?"""
        mask = [False, False]
        for w in self.widths:
            mask += [False] + [True] * w + [False]
        return mask

    def skeleton_tokens(self) -> list[str]:
        """The tokens of a frame that are not values, after the frame number."""
        out = [END]
        for name in self.names:
            out += [name, END]
        return out


def _numbers(nums: list[str], k: int, last: int) -> NDArray[np.int64] | None:
    if not all(map(str.isdigit, nums)) or not all(map(str.isascii, nums)) or max(map(len, nums)) > 18:
        return None
    numbers = np.fromiter(map(int, nums), dtype=np.int64, count=k)
    if numbers[0] <= last or (k > 1 and not bool((np.diff(numbers) > 0).all())):
        return None
    return numbers


def match_frames(t: FrameTemplate, lines: list[str], last: int) -> tuple[NDArray[np.int64], NDArray[np.float64]] | None:
    """Read the whole frames at the start of ``lines`` (which starts with a frame-number line):
    ``(frame numbers, values (k, values per frame) as written)``, or ``None`` if any line differs
    from the template (or a number does not follow ``last``, or a value is not a finite float)."""
    k = len(lines) // t.lines
    if k == 0:
        return None
    text = f" {END} ".join(lines[: k * t.lines]) + f" {END}"
    toks = text.split()
    if len(toks) != k * t.tokens:
        return None
    mask = t.value_mask()
    structure = list(compress(toks, [not v for v in mask] * k))
    del structure[:: len(t.names) * 2 + 2]  # the frame numbers (checked below)
    if structure != t.skeleton_tokens() * k:
        return None
    numbers = _numbers(toks[:: t.tokens], k, last)
    if numbers is None:
        return None
    values = list(compress(toks, mask * k))
    if not (plain(text) or plain("".join(values))):  # the grammar's screen (no 1_0, no full-width digits)
        return None
    try:
        vals = np.array(values, dtype=float)
    except ValueError:
        return None
    if not np.isfinite(vals).all():
        return None
    return numbers, vals.reshape(k, -1)
