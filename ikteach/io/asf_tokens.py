"""The ASF tokenizer: lines → :class:`AsfLine` tokens → :class:`AsfSection` s.

``#`` starts a comment anywhere; blank lines are skipped; a line whose first token starts with
``:`` opens a section (keywords in any case). Errors are :class:`~ikteach.errors.IKFileError`
naming the file and the line.
"""

from __future__ import annotations

from pathlib import Path

from ..errors import IKFileError
from .asf_records import AsfLine, AsfSection
from .text import strip_comment

SECTIONS = (":version", ":name", ":units", ":documentation", ":root", ":bonedata", ":hierarchy")
_REPEATABLE = {":documentation"}


def tokenize(path: Path, lines: list[str]) -> list[AsfLine]:
    """The non-blank lines with their tokens (comments removed)."""
    out = []
    for no, raw in enumerate(lines, start=1):
        s = strip_comment(raw)
        if s:
            out.append(AsfLine(no, tuple(s.split()), raw))
    return out


def _check_head(path: Path, line: AsfLine, seen: set[str]) -> str:
    key = line.key
    if key not in SECTIONS:
        raise IKFileError(path, line.no, f"unknown section {line.toks[0]!r} (known: {', '.join(sorted(SECTIONS))})")
    if key in seen and key not in _REPEATABLE:
        raise IKFileError(path, line.no, f"section {line.toks[0]} appears twice")
    seen.add(key)
    return key


def sections(path: Path, lines: list[str]) -> list[AsfSection]:
    """Group the tokenized lines into sections, in file order."""
    toks = tokenize(path, lines)
    heads = [i for i, ln in enumerate(toks) if ln.toks[0].startswith(":")]
    if not toks:
        raise IKFileError(path, None, "the file has no content; expected an ASF file")
    if not heads or heads[0] != 0:
        first = toks[0]
        raise IKFileError(path, first.no,
                          f"text {' '.join(first.toks)[:40]!r} before the first section; is this an ASF file?")
    seen: set[str] = set()
    out = []
    for k, i in enumerate(heads):
        j = heads[k + 1] if k + 1 < len(heads) else len(toks)
        key = _check_head(path, toks[i], seen)
        nxt = toks[j].toks[0] if j < len(toks) else None
        out.append(AsfSection(key, toks[i], tuple(toks[i + 1:j]), nxt, len(lines)))
    return out
