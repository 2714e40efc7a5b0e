"""Acclaim ASF skeleton files: reader and writer.

Reads what CMU / VICON and other exporters write: ``#`` comments anywhere, ``:version``, ``:name``,
``:units`` (``mass``, ``length``, ``angle deg|rad``), ``:documentation``, ``:root`` (``order``,
``axis``, ``position``, ``orientation`` in any order), ``:bonedata`` blocks (``id``, ``name``,
``direction``, ``length``, ``axis ax ay az ORDER``, ``dof`` in any order and case, ``limits`` on one
or several lines, ``inf``), ``:hierarchy``; keywords, entries and DOF names in any case; a unit
word where the format has a number (``mass kg``, written by PyAsfAmc) is read as 1.0 with a
warning. Lengths and the root position are kept in file units times ``scale``; angles become
radians.

The reader is three steps, each in its own module: the tokenizer (``asf_tokens``: lines →
sections), one parser per section (``asf_sections``: section → typed record of
``asf_records``), and the linking step (``asf_link``: records → :class:`Skeleton`).
Reference: Acclaim ASF/AMC format (Lander 1998;
http://research.cs.wisc.edu/graphics/Courses/cs-838-1999/Jeff/ASF-AMC.html).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from pathlib import Path

from ..errors import IKFileError, IKFileWarning, IKTeachError, ParameterError
from ..model.skeleton import ROT_DOFS, Bone, Skeleton
from .asf_link import link
from .asf_records import AsfBoneRecord, AsfFile, AsfHierarchyLine, AsfUnits
from .asf_sections import (
    parse_bonedata,
    parse_documentation,
    parse_hierarchy,
    parse_root,
    parse_units,
    parse_value,
)
from .asf_tokens import sections
from .text import read_lines


def parse_asf(path: Path, lines: list[str]) -> AsfFile:
    """The records of an ASF file's text: the tokenizer, then one parser per section, in file
    order (so the first problem in the file is the one reported)."""
    version: str | None = None
    name, units, root = path.stem, AsfUnits(), None
    bones: tuple[AsfBoneRecord, ...] = ()
    hierarchy: tuple[AsfHierarchyLine, ...] | None = None
    docs: list[str] = []
    for sec in sections(path, lines):
        if sec.key == ":version":
            version = parse_value(path, sec)
        elif sec.key == ":name":
            name = parse_value(path, sec) or path.stem
        elif sec.key == ":units":
            units = parse_units(path, sec)
        elif sec.key == ":documentation":
            docs += parse_documentation(sec)
        elif sec.key == ":root":
            root = parse_root(path, sec)
        elif sec.key == ":bonedata":
            bones = parse_bonedata(path, sec)
        else:
            hierarchy = parse_hierarchy(path, sec)
    if root is None:
        raise IKFileError(path, None, "no :root section")
    if hierarchy is None:
        raise IKFileError(path, None, "no :hierarchy (or it is empty)")
    return AsfFile(name, version, units, tuple(docs), root, bones, hierarchy)


def load_asf(path: str | Path, scale: float = 1.0) -> Skeleton:
    """Read an ASF file into a :class:`Skeleton`.

    ``scale`` multiplies every length and the root position (the course framework used 0.4; the
    CMU FAQ gives ``(1/0.45) · 2.54/100 = 0.056444`` metres per ASF unit). Errors are
    :class:`ikteach.IKFileError` naming the file, the line and the problem; what had to be assumed
    (a unit word such as ``mass kg`` where the format has a number) is an
    :class:`ikteach.IKFileWarning` naming the file and the line.
    """
    path = Path(path)
    if not (isinstance(scale, (int, float)) and math.isfinite(scale) and scale > 0):
        raise ParameterError(f"scale must be a positive finite number, got {scale!r}")
    asf = parse_asf(path, read_lines(path, "ASF"))
    for line, what in asf.units.assumed:
        warnings.warn(IKFileWarning(path, line, what), stacklevel=2)
    return link(path, asf, float(scale))


def _g(v: float) -> str:
    return repr(float(v)) if math.isfinite(v) else ("inf" if v > 0 else "-inf")


def _header_lines(sk: Skeleton, angle: str) -> list[str]:
    meta = sk.meta
    raw_units = meta.get("units")
    units = dict(raw_units) if isinstance(raw_units, dict) else {}
    length = meta.get("length_name") or _g(units.get("length", 1.0))
    L = [f"# written by ikteach from {sk.source or sk.name}"]
    if meta.get("version"):
        L.append(f":version {meta['version']}")
    L += [f":name {sk.name}", ":units", f"  mass {_g(units.get('mass', 1.0))}", f"  length {length}",
          f"  angle {angle}"]
    L += [f"  {k} {_g(v)}" for k, v in units.items() if k not in ("mass", "length", "angle")]
    doc = meta.get("documentation")
    if isinstance(doc, list) and doc:
        L.append(":documentation")
        L.extend(str(line) for line in doc)
    return L


def _root_lines(sk: Skeleton, conv: Callable[[float], float]) -> list[str]:
    r = sk.bones[0]
    return [":root", "  order " + " ".join(d.upper() for d in r.dof), f"  axis {r.axis_order}",
            "  position " + " ".join(_g(v / sk.scale) for v in r.offset),
            "  orientation " + " ".join(_g(conv(v)) for v in r.axis)]


def _limit_lines(b: Bone, conv: Callable[[float], float], s: float) -> list[str]:
    if not b.limits:
        return []
    parts = [f"({_g(conv(lo) if d in ROT_DOFS else lo / s)} {_g(conv(hi) if d in ROT_DOFS else hi / s)})"
             for d, (lo, hi) in zip(b.dof, b.limits, strict=True)]
    return ["    limits " + parts[0]] + ["           " + p for p in parts[1:]]


def _bone_lines(b: Bone, k: int, conv: Callable[[float], float], s: float) -> list[str]:
    if b.rotation_order is not None and b.rotation_order != b.matrix_order():
        raise IKTeachError(f"bone {b.name!r} has a BVH rotation order that ASF cannot express")
    L = ["  begin", f"    id {b.id if b.id is not None else k}", f"    name {b.name}",
         "    direction " + " ".join(_g(v) for v in b.direction), f"    length {_g(b.length / s)}",
         "    axis " + " ".join(_g(conv(v)) for v in b.axis) + f" {b.axis_order}"]
    if b.dof:
        L.append("    dof " + " ".join(b.dof))
        L += _limit_lines(b, conv, s)
    return L + ["  end"]


def save_asf(path: str | Path, sk: Skeleton, angle: str = "deg") -> None:
    """Write ``sk`` as ASF (lengths divided by ``sk.scale`` back to file units; ``angle`` deg|rad).

    Reading the file back with the same ``scale`` gives the same skeleton to ~1e-12.
    """
    if angle not in ("deg", "rad"):
        raise ParameterError("angle must be 'deg' or 'rad'")
    conv: Callable[[float], float] = math.degrees if angle == "deg" else float
    L = _header_lines(sk, angle) + _root_lines(sk, conv) + [":bonedata"]
    for k, b in enumerate(sk.bones[1:], start=1):
        L += _bone_lines(b, k, conv, sk.scale)
    L += [":hierarchy", "  begin"]
    L += [f"    {n} {' '.join(sk.children(n))}" for n in sk.names if sk.children(n)]
    L.append("  end")
    Path(path).write_text("\n".join(L) + "\n", encoding="utf-8")
