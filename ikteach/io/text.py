"""Reading text files for the parsers: universal newlines, comments, numbers with line numbers.

Text is UTF-8 (a byte-order mark is skipped); a UTF-16 file with its byte-order mark is decoded
as UTF-16; a byte that is not valid UTF-8 is read as Latin-1 (one character per byte), so a
Latin-1 file reads as Latin-1 and line numbers never shift.
"""

from __future__ import annotations

import codecs
import io
import math
from collections.abc import Iterator
from pathlib import Path

from ..errors import IKFileError


def _latin1_fallback(exc: UnicodeError) -> tuple[str, int]:
    """Codec error handler: bytes that are not valid UTF-8 are read as Latin-1 characters."""
    if not isinstance(exc, UnicodeDecodeError):  # pragma: no cover - only registered for decoding
        raise exc
    return exc.object[exc.start:exc.end].decode("latin-1"), exc.end


codecs.register_error("ikteach-latin1", _latin1_fallback)


def encoding_of(head: bytes) -> str:
    """The codec for a file that starts with ``head``: ``utf-8-sig`` / ``utf-16`` after a
    byte-order mark, else ``utf-8``."""
    if head.startswith(codecs.BOM_UTF8):
        return "utf-8-sig"
    if head.startswith((codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)):
        return "utf-16"
    return "utf-8"


def _open(p: Path, kind: str) -> io.BufferedReader:
    try:
        if p.is_dir():
            raise IsADirectoryError
        return p.open("rb")
    except FileNotFoundError:
        raise IKFileError(p, None, f"no such {kind} file") from None
    except IsADirectoryError:
        raise IKFileError(p, None, f"is a directory, not an {kind} file") from None
    except OSError as exc:
        raise IKFileError(p, None, f"cannot read: {exc.strerror}") from None


def iter_lines(path: str | Path, kind: str) -> Iterator[str]:
    """The lines of a text file one at a time, with the rules of :func:`read_lines` (line ends,
    encodings, errors for binary or empty files), without holding the file in memory."""
    p = Path(path)
    with _open(p, kind) as fh:
        enc = encoding_of(fh.peek(4)[:4])
        text = io.TextIOWrapper(fh, encoding=enc, errors="ikteach-latin1", newline=None)
        blank = True
        for ln, line in enumerate(text, start=1):
            if "\x00" in line:
                raise IKFileError(p, ln, f"binary data (NUL byte): this is not an {kind} text file")
            if blank and not line.isspace():
                blank = False
            yield line[:-1] if line.endswith("\n") else line
        if blank:
            raise IKFileError(p, None, f"the file is empty; expected an {kind} file")


def read_lines(path: str | Path, kind: str) -> list[str]:
    """The lines of a text file (``\\n``, ``\\r\\n`` or ``\\r``); a clear error for binary or empty files."""
    p = Path(path)
    with _open(p, kind) as fh:
        data = fh.read()
    enc = encoding_of(data[:4])
    if enc != "utf-16" and b"\x00" in data:
        line = data[: data.index(b"\x00")].count(b"\n") + 1
        raise IKFileError(p, line, f"binary data (NUL byte): this is not an {kind} text file")
    text = data.decode(enc, errors="ikteach-latin1")
    if not text.strip():
        raise IKFileError(p, None, f"the file is empty; expected an {kind} file")
    # Only \n, \r\n and \r end a line (str.splitlines would also split on \x0b, \x1c, \x85, \u2028 …,
    # and the line numbers in error messages would no longer match what an editor shows).
    lines = text.replace("\r\n", "\n").replace("\r", "\n").split("\n")
    if lines[-1] == "":
        lines.pop()
    return lines


def strip_comment(line: str) -> str:
    """The line without a ``#`` comment and surrounding white space."""
    k = line.find("#")
    return (line if k < 0 else line[:k]).strip()


def number(tok: str, path: str | Path, line: int, what: str) -> float:
    """``float(tok)`` (also ``inf``/``-inf``), or an :class:`IKFileError` naming ``what``."""
    try:
        v = float(tok)
    except ValueError:
        raise IKFileError(path, line, f"bad number {tok!r} in {what}") from None
    if math.isnan(v):
        raise IKFileError(path, line, f"NaN is not a valid value in {what}")
    return v


def finite(tok: str, path: str | Path, line: int, what: str) -> float:
    v = number(tok, path, line, what)
    if math.isinf(v):
        raise IKFileError(path, line, f"infinite value {tok!r} in {what}")
    return v
