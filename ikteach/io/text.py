"""Reading text files for the parsers: universal newlines, comments, numbers with line numbers."""

from __future__ import annotations

import math
from pathlib import Path

from ..errors import IKFileError


def read_lines(path: str | Path, kind: str) -> list[str]:
    """The lines of a text file (``\\n``, ``\\r\\n`` or ``\\r``); a clear error for binary or empty files."""
    p = Path(path)
    try:
        data = p.read_bytes()
    except FileNotFoundError:
        raise IKFileError(p, None, f"no such {kind} file") from None
    except IsADirectoryError:
        raise IKFileError(p, None, f"is a directory, not an {kind} file") from None
    except OSError as exc:
        raise IKFileError(p, None, f"cannot read: {exc.strerror}") from None
    if not data.strip():
        raise IKFileError(p, None, f"the file is empty; expected an {kind} file")
    if b"\x00" in data:
        line = data[: data.index(b"\x00")].count(b"\n") + 1
        raise IKFileError(p, line, f"binary data (NUL byte): this is not an {kind} text file")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        text = data.decode("latin-1")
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
