"""The one way the readers open a text file: encoding by byte-order mark, real line ends, streaming.

Every reader (ASF, AMC, BVH) reads its file through :class:`TextLines`:

* **encoding**: a byte-order mark picks it (UTF-8 ``EF BB BF``, UTF-16 LE ``FF FE`` / BE ``FE FF``,
  UTF-32 LE/BE); UTF-16 without a mark is recognised by its NUL bytes in every other position.
  Anything else is UTF-8, and a byte that is not valid UTF-8 is read as Latin-1 (old Windows
  exports), so no file is refused for its accents;
* **line ends**: only ``\\n``, ``\\r\\n`` and ``\\r`` end a line (``str.splitlines`` would also split
  on ``\\x0b``, ``\\x1c``, ``\\x85``, ``\\u2028`` …, and the line numbers in error messages would no
  longer match what an editor shows);
* **streaming**: lines are decoded as they are read (one buffer of the file at a time), so a reader
  keeps only what it parses, never the file's text or a list of its lines;
* **errors** are :class:`~ikteach.errors.IKFileError` naming the file and line: a missing file, a
  folder, an empty file, binary data (a NUL byte in text that is not UTF-16/32).
"""

from __future__ import annotations

import codecs
import io
import math
import re
import sys
from collections.abc import Iterator
from itertools import islice
from pathlib import Path
from types import TracebackType
from typing import BinaryIO

from ..errors import IKFileError

_BOMS = (  # UTF-32 first: its little-endian mark starts with UTF-16's
    (codecs.BOM_UTF32_LE, "utf-32-le"), (codecs.BOM_UTF32_BE, "utf-32-be"),
    (codecs.BOM_UTF8, "utf-8"), (codecs.BOM_UTF16_LE, "utf-16-le"), (codecs.BOM_UTF16_BE, "utf-16-be"),
)
_SNIFF = 4096  # bytes looked at to choose the encoding


def _latin1_fallback(exc: UnicodeError) -> tuple[str, int]:
    """Error handler: bytes that are not UTF-8 are read as Latin-1 (every byte is a Latin-1 character)."""
    if not isinstance(exc, UnicodeDecodeError):
        raise exc
    return exc.object[exc.start:exc.end].decode("latin-1"), exc.end


codecs.register_error("ikteach-latin1", _latin1_fallback)


def article(kind: str) -> str:
    """``"an ASF"``, ``"an AMC"``, ``"a BVH"``: the kind of file with its article."""
    return f"{'an' if kind[:1].upper() in 'AEFHILMNORSX' else 'a'} {kind}"


def sniff_encoding(head: bytes) -> tuple[str, int]:
    """``(codec, length of the byte-order mark)`` for a file that starts with ``head``."""
    for bom, codec in _BOMS:
        if head.startswith(bom):
            return codec, len(bom)
    pairs = len(head) // 2 * 2
    if pairs >= 4:
        even, odd = head[0:pairs:2], head[1:pairs:2]
        if odd.count(0) == len(odd) and even.count(0) == 0:
            return "utf-16-le", 0  # "H\0I\0…": UTF-16 without a mark
        if even.count(0) == len(even) and odd.count(0) == 0:
            return "utf-16-be", 0
    return "utf-8", 0


def _open_binary(p: Path, kind: str) -> BinaryIO:
    try:
        return p.open("rb")
    except FileNotFoundError:
        raise IKFileError(p, None, f"no such {kind} file") from None
    except IsADirectoryError:
        raise IKFileError(p, None, f"is a directory, not {article(kind)} file") from None
    except OSError as exc:
        raise IKFileError(p, None, f"cannot read: {exc.strerror}") from None


class TextLines:
    """The lines of a text file (without their line ends), read as they are needed.

    Iterating gives ``(line_number, line)``; :meth:`block` gives the next lines as a list (the
    fast path of the motion readers). ``line`` is the number of the last line handed out, ``size``
    the file's size in bytes (an upper bound on what the file can hold). Use it as a context
    manager, or call :meth:`close`.
    """

    def __init__(self, path: str | Path, kind: str) -> None:
        self.path = Path(path)
        self.kind = kind
        self.line = 0
        self._content = False  # a line with something other than white space was seen
        raw = _open_binary(self.path, kind)
        try:
            self.size = self.path.stat().st_size
            head = raw.read(_SNIFF)
            self.encoding, bom = sniff_encoding(head)
            raw.seek(bom)
        except OSError as exc:
            raw.close()
            raise IKFileError(self.path, None, f"cannot read: {exc.strerror}") from None
        errors = "ikteach-latin1" if self.encoding == "utf-8" else "strict"
        self._fh = io.TextIOWrapper(raw, encoding=self.encoding, errors=errors, newline=None)

    def __enter__(self) -> TextLines:
        return self

    def __exit__(self, t: type[BaseException] | None, e: BaseException | None, tb: TracebackType | None) -> None:
        self.close()

    def close(self) -> None:
        self._fh.close()

    def __iter__(self) -> Iterator[tuple[int, str]]:
        return self

    def __next__(self) -> tuple[int, str]:
        got = self.block(1)
        if not got:
            raise StopIteration
        return self.line, got[0]

    def block(self, n: int) -> list[str]:
        """The next ``n`` lines at most (fewer at the end of the file; ``[]`` after it)."""
        try:
            text = "".join(self._fh.readlines() if n < 0 else islice(self._fh, n))  # C loops, not Python ones
        except UnicodeDecodeError as exc:
            raise IKFileError(self.path, self.line + 1, f"not valid {exc.encoding.upper()} text "
                                                        f"({exc.reason})") from None
        except OSError as exc:
            raise IKFileError(self.path, self.line + 1, f"cannot read: {exc.strerror}") from None
        out = text.split("\n") if text else []
        if out and out[-1] == "":
            out.pop()  # the line end of the last line
        self._check(text)
        self.line += len(out)
        if not out and not self._content:
            raise IKFileError(self.path, None, f"the file is empty; expected {article(self.kind)} file")
        return out

    def _check(self, text: str) -> None:
        """NUL bytes are binary data; note whether the file has any content yet."""
        k = text.find("\x00")
        if k >= 0:
            raise IKFileError(self.path, self.line + text.count("\n", 0, k) + 1,
                              f"binary data (NUL byte): this is not {article(self.kind)} text file")
        if not self._content and text.strip():
            self._content = True


def iter_lines(path: str | Path, kind: str) -> Iterator[str]:
    """The lines of a text file one at a time (the file is closed when the iteration ends)."""
    with TextLines(path, kind) as t:
        for _, s in t:
            yield s


def encoding_of(head: bytes) -> str:
    """The codec for a file that starts with ``head`` (see :func:`sniff_encoding`)."""
    return sniff_encoding(head)[0]


def read_lines(path: str | Path, kind: str) -> list[str]:
    """All lines of a text file (small files: ASF skeletons, tests); same checks as :class:`TextLines`."""
    with TextLines(path, kind) as t:
        return [s for _, s in t]


def strip_comment(line: str) -> str:
    """The line without a ``#`` comment and surrounding white space."""
    k = line.find("#")
    return (line if k < 0 else line[:k]).strip()


NUMBER = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
"""The numbers of the formats (ASF, AMC, BVH): an optional sign, ASCII digits with an optional
point (``1``, ``-1.5``, ``+.5``, ``2.``), an optional exponent (``1e-3``, ``4E+2``). Not numbers:
``1_0`` and full-width ``１.５`` (which Python's ``float`` reads as 10 and 1.5), ``0x1p3``,
``1,5``, ``inf``, ``nan``."""
_INF_WORDS = {"inf", "+inf", "-inf", "infinity", "+infinity", "-infinity"}
_NAN_WORDS = {"nan", "+nan", "-nan"}


def is_number(tok: str) -> bool:
    """Whether ``tok`` is a number of the formats' grammar (:data:`NUMBER`)."""
    return NUMBER.fullmatch(tok) is not None


def plain(text: str) -> bool:
    """The bulk readers' screen: ``text`` (values joined) is ASCII and has no ``_``.

    For such text, Python's and NumPy's ``float`` accept exactly :data:`NUMBER` plus the words
    ``inf``/``nan`` (which a finiteness check then refuses), so ``plain`` + ``float`` + ``isfinite``
    is the grammar at C speed. ``str.isascii`` is O(1); ``in`` is a C scan.
    """
    return text.isascii() and "_" not in text


def number(tok: str, path: str | Path, line: int, what: str) -> float:
    """``tok`` by :data:`NUMBER`, or ``inf``/``-inf`` (ASF ``limits``); anything else is an
    :class:`IKFileError` naming the file, the line, the token and ``what``."""
    if tok.lower() in _INF_WORDS:
        return float(tok)
    return finite(tok, path, line, what)


MAX_FRAME_TIME = 1e6
"""Seconds per frame above which a ``Frame Time`` is refused (11.6 days per frame: not a motion)."""


def frame_time_problem(t: float) -> str | None:
    """What is wrong with ``t`` seconds per frame, or ``None``: it must lie in (0, :data:`MAX_FRAME_TIME`]
    and be a normal double (``t ≥ 2.2e-308``), so that the frame rate ``1 / t`` and a duration
    ``n · t`` (``n`` < 2⁶³ frames) are finite numbers."""
    if not t > 0:
        return "must be positive (seconds per frame)"
    if t > MAX_FRAME_TIME:
        return f"is more than {MAX_FRAME_TIME:g} s per frame (11.6 days): not a frame time"
    if t < sys.float_info.min:
        return (f"is subnormal (below {sys.float_info.min:.3g} s): the frame rate 1 / Frame Time "
                f"would not be a finite number")
    return None


def finite(tok: str, path: str | Path, line: int, what: str) -> float:
    """``tok`` by :data:`NUMBER`, refusing ``inf``/``nan`` and values too large for a double (``1e400``)."""
    if NUMBER.fullmatch(tok) is None:
        low = tok.lower()
        if low in _NAN_WORDS:
            raise IKFileError(path, line, f"NaN is not a valid value in {what}")
        if low in _INF_WORDS:
            raise IKFileError(path, line, f"infinite value {tok!r} in {what}")
        raise IKFileError(path, line, f"bad number {tok!r} in {what} (a number is an optional sign, ASCII "
                                      f"digits, an optional point and exponent)")
    v = float(tok)
    if math.isinf(v):
        raise IKFileError(path, line, f"infinite value {tok!r} in {what} (too large for a 64-bit float?)")
    return v
