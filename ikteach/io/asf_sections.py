"""One small parser per ASF section: :class:`AsfSection` → its record (file units, as written).

``:version`` and ``:name`` take their value on the keyword line; ``:units`` ``NAME VALUE`` lines
(``angle deg|rad``; a unit word where the format has a number, such as ``mass kg``, is read as
1.0 and noted in :attr:`AsfUnits.assumed`); ``:documentation`` free text; ``:root`` ``order``,
``axis``, ``position``, ``orientation``; ``:bonedata`` ``begin … end`` blocks; ``:hierarchy``
``begin``, ``parent child …`` lines, ``end``. Keywords and entries are read in any case.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from ..errors import IKFileError
from .asf_records import AsfBoneRecord, AsfHierarchyLine, AsfLine, AsfRoot, AsfSection, AsfUnits, Vec3
from .text import finite, number

DOFS = ("rx", "ry", "rz", "tx", "ty", "tz")
_LIMIT_RE = re.compile(r"\(\s*([^\s()]+)\s+([^\s()]+)\s*\)")
_WORD_RE = re.compile(r"[A-Za-z]+")
_ANGLE_WORDS = {"deg": "deg", "degree": "deg", "degrees": "deg", "rad": "rad", "radian": "rad", "radians": "rad"}
_BONE_ENTRIES = {"id", "name", "direction", "length", "axis", "dof", "bodymass", "cofmass"}


def _text(line: AsfLine, start: int = 0) -> str:
    return " ".join(line.toks[start:])


def parse_value(path: Path, sec: AsfSection) -> str:
    """``:version 1.10`` / ``:name VICON``: the rest of the keyword line."""
    if sec.body:
        raise IKFileError(path, sec.body[0].no, f"unexpected line {_text(sec.body[0])[:40]!r} after {sec.head.toks[0]}")
    return _text(sec.head, 1)


def parse_documentation(sec: AsfSection) -> tuple[str, ...]:
    """The documentation lines as written (right-stripped)."""
    return tuple(line.raw.rstrip() for line in sec.body)


def _angle_unit(path: Path, line: AsfLine) -> str:
    unit = _ANGLE_WORDS.get(line.toks[1].lower())
    if unit is None:
        raise IKFileError(path, line.no, f"angle unit must be 'deg' or 'rad', got {line.toks[1]!r}")
    return unit


def _multiplier(path: Path, line: AsfLine) -> tuple[float, str | None]:
    """``(value, None)`` for a number; ``(1.0, word)`` for a unit word such as ``kg`` or ``m``."""
    tok = line.toks[1]
    if _WORD_RE.fullmatch(tok) and tok.lower() not in ("inf", "infinity", "nan"):
        return 1.0, tok
    return finite(tok, path, line.no, f"units {line.key}"), None


def parse_units(path: Path, sec: AsfSection) -> AsfUnits:
    """``:units`` entries; a unit word is read as the multiplier 1.0 (and noted as assumed)."""
    if len(sec.head.toks) > 1:
        raise IKFileError(path, sec.head.no, "':units' takes its entries on the following lines")
    values: dict[str, float] = {"mass": 1.0, "length": 1.0}
    angle, length_name = "deg", None
    assumed: list[tuple[int, str]] = []
    for line in sec.body:
        if len(line.toks) != 2:
            raise IKFileError(path, line.no, f"a units line is 'NAME VALUE', got {_text(line)!r}")
        if line.key == "angle":
            angle = _angle_unit(path, line)
            continue
        values[line.key], word = _multiplier(path, line)
        if word is not None:
            assumed.append((line.no, f"units {line.key} {word!r} is a word where ASF has a number; "
                                     f"read as {line.key} 1.0"))
            if line.key == "length":
                length_name = word
    extra = tuple((k, v) for k, v in values.items() if k not in ("mass", "length"))
    return AsfUnits(values["mass"], values["length"], angle, length_name, tuple(assumed), extra)


def _order_token(path: Path, tok: str, no: int) -> str:
    t = tok.upper()
    if sorted(t) != ["X", "Y", "Z"]:
        raise IKFileError(path, no, f"bad axis order {tok!r} (expected a permutation of XYZ)")
    return t


def _vec3(path: Path, line: AsfLine, what: str) -> Vec3:
    if len(line.toks) != 4:
        raise IKFileError(path, line.no, f"{what} needs 3 numbers, got {len(line.toks) - 1}")
    x, y, z = (finite(t, path, line.no, what) for t in line.toks[1:])
    return (x, y, z)


def _root_order(path: Path, line: AsfLine) -> tuple[str, ...]:
    order = tuple(t.lower() for t in line.toks[1:])
    if any(t not in DOFS for t in order) or len(set(order)) != len(order):
        raise IKFileError(path, line.no, f"bad :root order {_text(line, 1)!r}")
    return order


def parse_root(path: Path, sec: AsfSection) -> AsfRoot:
    """``:root``: ``order``, ``axis``, ``position``, ``orientation`` in any order, each once."""
    seen: dict[str, AsfLine] = {}
    for line in sec.body:
        if line.key in seen:
            raise IKFileError(path, line.no, f":root {line.key} given twice")
        if line.key not in ("order", "axis", "position", "orientation"):
            raise IKFileError(path, line.no, f"unknown :root entry {line.toks[0]!r}")
        seen[line.key] = line
    axis = seen.get("axis")
    if axis is not None and len(axis.toks) != 2:
        raise IKFileError(path, axis.no, "':root axis' takes one order token such as XYZ")
    pos, ori = seen.get("position"), seen.get("orientation")
    return AsfRoot(order=_root_order(path, seen["order"]) if "order" in seen else AsfRoot.order,
                   axis=_order_token(path, axis.toks[1], axis.no) if axis else "XYZ",
                   position=_vec3(path, pos, ":root position") if pos else AsfRoot.position,
                   orientation=_vec3(path, ori, ":root orientation") if ori else AsfRoot.orientation,
                   line=sec.head.no)


def parse_bonedata(path: Path, sec: AsfSection) -> tuple[AsfBoneRecord, ...]:
    """The ``begin … end`` blocks of ``:bonedata``."""
    bones: list[AsfBoneRecord] = []
    begin: AsfLine | None = None
    block: list[AsfLine] = []
    for line in sec.body:
        if line.key == "begin":
            if begin is not None:
                raise IKFileError(path, line.no, "'begin' inside a bone block (missing 'end')")
            begin, block = line, []
        elif begin is None:
            raise IKFileError(path, line.no, f"{line.toks[0]!r} outside a begin/end bone block")
        elif line.key == "end":
            bones.append(bone_record(path, begin, block))
            begin = None
        else:
            block.append(line)
    if begin is not None:
        if sec.next_head is None:
            raise IKFileError(path, begin.no, "bone block has no 'end' (file truncated?)")
        raise IKFileError(path, begin.no, f"bone block opened here has no 'end' before {sec.next_head}")
    return tuple(bones)


def _entries(path: Path, lines: list[AsfLine]) -> tuple[dict[str, AsfLine], list[AsfLine]]:
    """The block's entries by key, and its ``limits`` line with the ``(min max)`` lines after it."""
    entries: dict[str, AsfLine] = {}
    limits: list[AsfLine] = []
    in_limits = False
    for line in lines:
        if line.key == "limits" or (in_limits and line.toks[0].startswith("(")):
            if line.key == "limits" and limits:
                raise IKFileError(path, line.no, "'limits' given twice")
            limits.append(line)
            in_limits = True
            continue
        in_limits = False
        if line.key in entries:
            raise IKFileError(path, line.no, f"{line.toks[0]!r} given twice in one bone block")
        if line.key not in _BONE_ENTRIES:
            raise IKFileError(path, line.no, f"unknown bone entry {line.toks[0]!r}")
        entries[line.key] = line
    return entries, limits


def unit_direction(path: Path, line: AsfLine) -> Vec3:
    """The ``direction`` as a unit vector (or zero), without overflow for huge components or
    underflow for tiny ones: ``d / max|d_i|`` first, then ``/ ‖·‖``; a direction that is a unit
    vector to rounding is kept as written."""
    d = _vec3(path, line, "direction")
    big = max(abs(v) for v in d)
    if big == 0:
        return (0.0, 0.0, 0.0)
    u = np.array(d) / big
    n = float(np.linalg.norm(u))
    if abs(big * n - 1.0) <= 4e-16:
        return d  # already a unit vector (as ikteach writes them): kept as written, so save → load is exact
    u = u / n
    return (float(u[0]), float(u[1]), float(u[2]))


def _length(path: Path, line: AsfLine) -> float:
    if len(line.toks) != 2:
        raise IKFileError(path, line.no, "length needs one number")
    v = finite(line.toks[1], path, line.no, "length")
    if v < 0:
        raise IKFileError(path, line.no, f"negative bone length {line.toks[1]}")
    return v


def _dof(path: Path, line: AsfLine | None) -> tuple[str, ...]:
    if line is None:
        return ()
    dofs = tuple(t.lower() for t in line.toks[1:])
    for t in dofs:
        if t == "l":
            raise IKFileError(path, line.no, "the length DOF 'l' is not supported")
        if t not in DOFS:
            raise IKFileError(path, line.no, f"unknown DOF {t!r} (expected rx ry rz tx ty tz)")
    if len(set(dofs)) != len(dofs):
        raise IKFileError(path, line.no, f"a DOF is listed twice in {_text(line, 1)!r}")
    return dofs


def _axis(path: Path, line: AsfLine | None) -> tuple[Vec3, str]:
    if line is None:
        return (0.0, 0.0, 0.0), "XYZ"
    if len(line.toks) not in (4, 5):
        raise IKFileError(path, line.no, "axis needs 3 angles and an order token, e.g. 'axis 0 0 20 XYZ'")
    x, y, z = (finite(t, path, line.no, "axis") for t in line.toks[1:4])
    order = _order_token(path, line.toks[4], line.no) if len(line.toks) == 5 else "XYZ"
    return (x, y, z), order


def _limits(path: Path, lines: list[AsfLine]) -> tuple[tuple[float, float], ...]:
    out = []
    for k, line in enumerate(lines):
        body = _text(line, 1 if k == 0 else 0)
        found = _LIMIT_RE.findall(body)
        if _LIMIT_RE.sub("", body).strip() or (k == 0 and body and not found):
            raise IKFileError(path, line.no, f"bad limits {body!r}; expected (min max) pairs")
        for a, b in found:
            lo, hi = number(a, path, line.no, "limits"), number(b, path, line.no, "limits")
            if lo > hi:
                raise IKFileError(path, line.no, f"limits ({a} {b}): min is greater than max")
            out.append((lo, hi))
    return tuple(out)


def _bone_id(path: Path, line: AsfLine | None) -> int | None:
    if line is None or len(line.toks) != 2:
        return None
    return int(finite(line.toks[1], path, line.no, "bone id"))


def bone_record(path: Path, begin: AsfLine, lines: list[AsfLine]) -> AsfBoneRecord:
    """One bone block → :class:`AsfBoneRecord` (``name``, ``direction``, ``length`` required)."""
    entries, limit_lines = _entries(path, lines)
    for req in ("name", "direction", "length"):
        if req not in entries:
            raise IKFileError(path, begin.no, f"bone block has no {req!r}")
    name_line, dir_line, len_line = entries["name"], entries["direction"], entries["length"]
    if len(name_line.toks) != 2:
        raise IKFileError(path, name_line.no, "a bone name is one word")
    name = name_line.toks[1]
    direction, length = unit_direction(path, dir_line), _length(path, len_line)
    if direction == (0.0, 0.0, 0.0) and length > 0:
        raise IKFileError(path, dir_line.no, f"bone {name!r} has a zero direction but length {len_line.toks[1]}")
    dof = _dof(path, entries.get("dof"))
    limits = _limits(path, limit_lines)
    if limits and len(limits) != len(dof):
        raise IKFileError(path, limit_lines[0].no, f"bone {name!r} has {len(dof)} DOF but {len(limits)} limits")
    axis, order = _axis(path, entries.get("axis"))
    extra = tuple((k, entries[k].toks[1:]) for k in ("bodymass", "cofmass") if k in entries)
    return AsfBoneRecord(name=name, direction=direction, length=length, line=begin.no, direction_line=dir_line.no,
                         length_line=len_line.no, id=_bone_id(path, entries.get("id")), axis=axis,
                         axis_order=order, dof=dof, limits=limits, extra=extra)


def parse_hierarchy(path: Path, sec: AsfSection) -> tuple[AsfHierarchyLine, ...]:
    """``begin``, ``parent child …`` lines, ``end``."""
    out: list[AsfHierarchyLine] = []
    state = "before"
    for line in sec.body:
        if state == "before" and line.key == "begin":
            state = "in"
        elif state == "in" and line.key == "end":
            state = "done"
        elif state != "in":
            raise IKFileError(path, line.no, f"{_text(line)[:40]!r} outside the :hierarchy begin/end block")
        elif len(line.toks) < 2:
            raise IKFileError(path, line.no, f"hierarchy line {_text(line)!r} names a parent but no children")
        else:
            out.append(AsfHierarchyLine(line.no, line.toks[0], line.toks[1:]))
    if state == "in":
        raise IKFileError(path, sec.last_line, ":hierarchy has no 'end' (file truncated?)")
    if not out:
        raise IKFileError(path, sec.head.no, "no :hierarchy (or it is empty)")
    return tuple(out)
