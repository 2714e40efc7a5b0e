"""Acclaim ASF skeleton files: reader and writer.

Reads what CMU / VICON and other exporters write: ``#`` comments anywhere, ``:version``, ``:name``,
``:units`` (``mass``, ``length``, ``angle deg|rad``), ``:documentation``, ``:root`` (``order``,
``axis``, ``position``, ``orientation`` in any order), ``:bonedata`` blocks (``id``, ``name``,
``direction``, ``length``, ``axis ax ay az ORDER``, ``dof`` in any order and case, ``limits`` on one
or several lines, ``inf``), ``:hierarchy``. Lengths and the root position are kept in file units
times ``scale``; angles become radians. Reference: Acclaim ASF/AMC format (Lander 1998;
http://research.cs.wisc.edu/graphics/Courses/cs-838-1999/Jeff/ASF-AMC.html).
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import IKFileError, IKTeachError
from ..model.skeleton import ROT_DOFS, Bone, Skeleton
from .text import finite, number, read_lines, strip_comment

_KNOWN_SECTIONS = {":version", ":name", ":units", ":documentation", ":root", ":bonedata", ":hierarchy"}
_DOF_OK = {"rx", "ry", "rz", "tx", "ty", "tz"}
_LIMIT_RE = re.compile(r"\(\s*([^\s()]+)\s+([^\s()]+)\s*\)")


def _order_token(tok: str, path: Path, ln: int) -> str:
    t = tok.upper()
    if sorted(t) != ["X", "Y", "Z"]:
        raise IKFileError(path, ln, f"bad axis order {tok!r} (expected a permutation of XYZ)")
    return t


def load_asf(path: str | Path, scale: float = 1.0) -> Skeleton:
    """Read an ASF file into a :class:`Skeleton`.

    ``scale`` multiplies every length and the root position (the course framework used 0.4; the
    CMU FAQ gives ``(1/0.45) · 2.54/100 = 0.056444`` metres per ASF unit). Errors are
    :class:`ikteach.IKFileError` naming the file, the line and the problem.
    """
    path = Path(path)
    if not (isinstance(scale, (int, float)) and math.isfinite(scale) and scale > 0):
        raise ValueError(f"scale must be a positive finite number, got {scale!r}")
    lines = read_lines(path, "ASF")
    meta: dict[str, Any] = {"units": {}, "documentation": [], "version": None}
    root: dict[str, Any] = {}
    bones: list[dict[str, Any]] = []
    hierarchy: list[tuple[int, str, list[str]]] = []
    section: str | None = None
    seen_sections: set[str] = set()
    cur: dict[str, Any] | None = None
    in_hier = False
    hier_done = False
    skname = path.stem
    pending_limits: tuple[dict[str, Any], int] | None = None

    for ln, raw in enumerate(lines, start=1):
        s = strip_comment(raw)
        if not s:
            continue
        toks = s.split()
        head = toks[0]
        if head.startswith(":"):
            key = head.lower()
            if key not in _KNOWN_SECTIONS:
                raise IKFileError(path, ln, f"unknown section {head!r} (known: {', '.join(sorted(_KNOWN_SECTIONS))})")
            if cur is not None:
                raise IKFileError(path, cur["_line"], f"bone block opened here has no 'end' before {head}")
            if key in seen_sections and key != ":documentation":
                raise IKFileError(path, ln, f"section {head} appears twice")
            seen_sections.add(key)
            section = key
            rest = toks[1:]
            if key == ":version":
                meta["version"] = " ".join(rest)
            elif key == ":name":
                skname = " ".join(rest) or skname
            elif key == ":units" and rest:
                raise IKFileError(path, ln, "':units' takes its entries on the following lines")
            pending_limits = None
            continue
        if section is None:
            raise IKFileError(path, ln, f"text {s[:40]!r} before the first section; is this an ASF file?")
        if section == ":documentation":
            meta["documentation"].append(raw.rstrip())
            continue
        if section in (":version", ":name"):
            raise IKFileError(path, ln, f"unexpected line {s[:40]!r} after {section}")
        if section == ":units":
            if len(toks) != 2:
                raise IKFileError(path, ln, f"a units line is 'NAME VALUE', got {s!r}")
            k, v = toks[0].lower(), toks[1]
            if k == "angle":
                if v.lower() not in ("deg", "rad"):
                    raise IKFileError(path, ln, f"angle unit must be 'deg' or 'rad', got {v!r}")
                meta["units"]["angle"] = v.lower()
            else:
                meta["units"][k] = finite(v, path, ln, f"units {k}")
            continue
        if section == ":root":
            k = toks[0].lower()
            if k in root:
                raise IKFileError(path, ln, f":root {k} given twice")
            if k == "order":
                order = [t.lower() for t in toks[1:]]
                bad = [t for t in order if t not in _DOF_OK]
                if bad or len(set(order)) != len(order):
                    raise IKFileError(path, ln, f"bad :root order {' '.join(toks[1:])!r}")
                root["order"] = (order, ln)
            elif k == "axis":
                if len(toks) != 2:
                    raise IKFileError(path, ln, "':root axis' takes one order token such as XYZ")
                root["axis"] = (_order_token(toks[1], path, ln), ln)
            elif k in ("position", "orientation"):
                if len(toks) != 4:
                    raise IKFileError(path, ln, f":root {k} needs 3 numbers, got {len(toks) - 1}")
                root[k] = ([finite(t, path, ln, f":root {k}") for t in toks[1:]], ln)
            else:
                raise IKFileError(path, ln, f"unknown :root entry {toks[0]!r}")
            continue
        if section == ":bonedata":
            k = toks[0].lower()
            if k == "begin":
                if cur is not None:
                    raise IKFileError(path, ln, "'begin' inside a bone block (missing 'end')")
                cur = {"_line": ln, "limits": []}
                pending_limits = None
                continue
            if cur is None:
                raise IKFileError(path, ln, f"{toks[0]!r} outside a begin/end bone block")
            if k == "end":
                for req in ("name", "direction", "length"):
                    if req not in cur:
                        raise IKFileError(path, cur["_line"], f"bone block has no {req!r}")
                bones.append(cur)
                cur = None
                pending_limits = None
                continue
            if k == "limits" or (pending_limits is not None and s.startswith("(")):
                body = s[len(toks[0]):] if k == "limits" else s
                if k == "limits":
                    if "limits" in cur.get("_seen", set()):
                        raise IKFileError(path, ln, "'limits' given twice")
                    cur.setdefault("_seen", set()).add("limits")
                    cur["_limits_line"] = ln
                found = _LIMIT_RE.findall(body)
                leftover = _LIMIT_RE.sub("", body).strip()
                if leftover or (not found and k == "limits" and body.strip()):
                    raise IKFileError(path, ln, f"bad limits {body.strip()!r}; expected (min max) pairs")
                for a, b in found:
                    lo = number(a, path, ln, "limits")
                    hi = number(b, path, ln, "limits")
                    if lo > hi:
                        raise IKFileError(path, ln, f"limits ({a} {b}): min is greater than max")
                    cur["limits"].append((lo, hi))
                pending_limits = (cur, ln)
                continue
            pending_limits = None
            if k in cur.get("_seen", set()):
                raise IKFileError(path, ln, f"{toks[0]!r} given twice in one bone block")
            cur.setdefault("_seen", set()).add(k)
            if k == "id":
                cur["id"] = int(finite(toks[1], path, ln, "bone id")) if len(toks) == 2 else None
            elif k == "name":
                if len(toks) != 2:
                    raise IKFileError(path, ln, "a bone name is one word")
                cur["name"] = toks[1]
            elif k == "direction":
                if len(toks) != 4:
                    raise IKFileError(path, ln, f"direction needs 3 numbers, got {len(toks) - 1}")
                d = np.array([finite(t, path, ln, "direction") for t in toks[1:]])
                big = float(np.abs(d).max())
                if big > 0:  # normalise without overflow (1e300 components) or underflow
                    d = d / big
                    d = d / np.linalg.norm(d)
                cur["direction"] = tuple(float(v) for v in d)
                cur["_dir_line"] = ln
            elif k == "length":
                if len(toks) != 2:
                    raise IKFileError(path, ln, "length needs one number")
                v = finite(toks[1], path, ln, "length")
                if v < 0:
                    raise IKFileError(path, ln, f"negative bone length {toks[1]}")
                cur["length"] = v
            elif k == "axis":
                if len(toks) not in (4, 5):
                    raise IKFileError(path, ln, "axis needs 3 angles and an order token, e.g. 'axis 0 0 20 XYZ'")
                cur["axis"] = [finite(t, path, ln, "axis") for t in toks[1:4]]
                cur["axis_order"] = _order_token(toks[4], path, ln) if len(toks) == 5 else "XYZ"
            elif k == "dof":
                dofs = [t.lower() for t in toks[1:]]
                for t in dofs:
                    if t == "l":
                        raise IKFileError(path, ln, "the length DOF 'l' is not supported")
                    if t not in _DOF_OK:
                        raise IKFileError(path, ln, f"unknown DOF {t!r} (expected rx ry rz tx ty tz)")
                if len(set(dofs)) != len(dofs):
                    raise IKFileError(path, ln, f"a DOF is listed twice in {' '.join(toks[1:])!r}")
                cur["dof"] = dofs
                cur["_dof_line"] = ln
            elif k in ("bodymass", "cofmass"):
                cur[k] = toks[1:]
            else:
                raise IKFileError(path, ln, f"unknown bone entry {toks[0]!r}")
            continue
        if section == ":hierarchy":
            k = toks[0].lower()
            if k == "begin" and not in_hier and not hier_done:
                in_hier = True
                continue
            if k == "end" and in_hier:
                in_hier = False
                hier_done = True
                continue
            if not in_hier:
                raise IKFileError(path, ln, f"{s[:40]!r} outside the :hierarchy begin/end block")
            if len(toks) < 2:
                raise IKFileError(path, ln, f"hierarchy line {s!r} names a parent but no children")
            hierarchy.append((ln, toks[0], toks[1:]))
            continue

    if cur is not None:
        raise IKFileError(path, cur["_line"], "bone block has no 'end' (file truncated?)")
    if in_hier:
        raise IKFileError(path, len(lines), ":hierarchy has no 'end' (file truncated?)")
    if ":root" not in seen_sections:
        raise IKFileError(path, None, "no :root section")
    if ":hierarchy" not in seen_sections or not hierarchy:
        raise IKFileError(path, None, "no :hierarchy (or it is empty)")

    units = meta["units"]
    deg = units.get("angle", "deg") == "deg"
    ang = (lambda v: math.radians(v)) if deg else (lambda v: v)

    by_name: dict[str, dict[str, Any]] = {}
    for b in bones:
        if b["name"] == "root":
            raise IKFileError(path, b["_line"], "a bone may not be called 'root'")
        if b["name"] in by_name:
            raise IKFileError(path, b["_line"], f"bone {b['name']!r} defined twice")
        by_name[b["name"]] = b
    parent: dict[str, str] = {}
    parent_line: dict[str, int] = {}
    for ln, p, kids in hierarchy:
        if p != "root" and p not in by_name:
            raise IKFileError(path, ln, f"hierarchy names undefined bone {p!r}")
        for c in kids:
            if c == "root":
                raise IKFileError(path, ln, "the root cannot be a child")
            if c not in by_name:
                raise IKFileError(path, ln, f"hierarchy names undefined bone {c!r}")
            if c in parent:
                raise IKFileError(path, ln, f"bone {c!r} already has parent {parent[c]!r} (line {parent_line[c]})")
            if c == p:
                raise IKFileError(path, ln, f"bone {c!r} is its own parent")
            parent[c] = p
            parent_line[c] = ln
    for n, b in by_name.items():
        if n not in parent:
            raise IKFileError(path, b["_line"], f"bone {n!r} is not in the :hierarchy")
        # cycle check: walk up
        seen = {n}
        q = parent[n]
        while q != "root":
            if q in seen:
                raise IKFileError(path, parent_line[n], f"the hierarchy has a cycle through {n!r}")
            seen.add(q)
            if q not in parent:
                raise IKFileError(path, by_name[q]["_line"], f"bone {q!r} is not connected to the root")
            q = parent[q]

    order, _ = root.get("order", (["tx", "ty", "tz", "rx", "ry", "rz"], None))
    raxis, _ = root.get("axis", ("XYZ", None))
    pos, _ = root.get("position", ([0.0, 0.0, 0.0], None))
    ori, _ = root.get("orientation", ([0.0, 0.0, 0.0], None))
    out = [Bone(name="root", parent=None, axis=tuple(ang(v) for v in ori), axis_order=raxis,
                dof=tuple(order), offset=tuple(scale * v for v in pos))]

    for n, b in by_name.items():
        dofs = b.get("dof", [])
        lims = b["limits"]
        if lims and len(lims) != len(dofs):
            raise IKFileError(path, b.get("_limits_line", b["_line"]),
                              f"bone {n!r} has {len(dofs)} DOF but {len(lims)} limits")
        conv = [(ang(lo), ang(hi)) if d in ROT_DOFS else (scale * lo, scale * hi)
                for d, (lo, hi) in zip(dofs, lims, strict=True)] if lims else []  # no limits: unbounded
        p = parent[n]
        poffset = (0.0, 0.0, 0.0) if p == "root" else tuple(
            scale * by_name[p]["length"] * np.asarray(by_name[p]["direction"]))
        if p != "root" and np.allclose(by_name[p]["direction"], 0) and by_name[p]["length"] > 0:
            raise IKFileError(path, by_name[p]["_dir_line"], f"bone {p!r} has a zero direction")
        out.append(Bone(name=n, parent=p, direction=b["direction"], length=scale * b["length"],
                        axis=tuple(ang(v) for v in b.get("axis", [0, 0, 0])),
                        axis_order=b.get("axis_order", "XYZ"), dof=tuple(dofs), limits=tuple(conv),
                        offset=poffset, id=b.get("id")))
    meta["hierarchy"] = [(p, list(k)) for _, p, k in hierarchy]
    meta["bone_order"] = [b["name"] for b in bones]
    meta["root_order"] = order
    meta["root_axis"] = raxis
    meta["length_unit"] = units.get("length", 1.0)
    meta["angle_unit"] = units.get("angle", "deg")
    meta["extra"] = {b["name"]: {k: b[k] for k in ("bodymass", "cofmass") if k in b} for b in bones}
    try:
        return Skeleton(out, name=skname, source=str(path), scale=float(scale), fmt="asf", meta=meta)
    except IKTeachError as exc:  # pragma: no cover - the checks above should catch everything
        raise IKFileError(path, None, str(exc)) from None


def _g(v: float) -> str:
    return repr(float(v)) if math.isfinite(v) else ("inf" if v > 0 else "-inf")


def save_asf(path: str | Path, sk: Skeleton, angle: str = "deg") -> None:
    """Write ``sk`` as ASF (lengths divided by ``sk.scale`` back to file units; ``angle`` deg|rad).

    Reading the file back with the same ``scale`` gives the same skeleton to ~1e-12.
    """
    if angle not in ("deg", "rad"):
        raise ValueError("angle must be 'deg' or 'rad'")
    conv = math.degrees if angle == "deg" else (lambda v: v)
    s = sk.scale
    meta = sk.meta
    rootb = sk.bones[0]
    L = [f"# written by ikteach from {sk.source or sk.name}"]
    if meta.get("version"):
        L.append(f":version {meta['version']}")
    L.append(f":name {sk.name}")
    units = dict(meta.get("units", {}))
    L.append(":units")
    L.append(f"  mass {_g(units.get('mass', 1.0))}")
    L.append(f"  length {_g(units.get('length', 1.0))}")
    L.append(f"  angle {angle}")
    if meta.get("documentation"):
        L.append(":documentation")
        L.extend(meta["documentation"])
    L.append(":root")
    L.append("  order " + " ".join(d.upper() for d in rootb.dof))
    L.append(f"  axis {rootb.axis_order}")
    L.append("  position " + " ".join(_g(v / s) for v in rootb.offset))
    L.append("  orientation " + " ".join(_g(conv(v)) for v in rootb.axis))
    L.append(":bonedata")
    for k, b in enumerate(sk.bones[1:], start=1):
        if b.rotation_order is not None and b.rotation_order != b.matrix_order():
            raise IKTeachError(f"bone {b.name!r} has a BVH rotation order that ASF cannot express")
        L.append("  begin")
        L.append(f"    id {b.id if b.id is not None else k}")
        L.append(f"    name {b.name}")
        L.append("    direction " + " ".join(_g(v) for v in b.direction))
        L.append(f"    length {_g(b.length / s)}")
        L.append("    axis " + " ".join(_g(conv(v)) for v in b.axis) + f" {b.axis_order}")
        if b.dof:
            L.append("    dof " + " ".join(b.dof))
            if b.limits:
                parts = []
                for d, (lo, hi) in zip(b.dof, b.limits, strict=True):
                    f = conv if d in ROT_DOFS else (lambda v: v / s)
                    parts.append(f"({_g(f(lo))} {_g(f(hi))})")
                L.append("    limits " + parts[0])
                L.extend("           " + p for p in parts[1:])
        L.append("  end")
    L.append(":hierarchy")
    L.append("  begin")
    for n in sk.names:
        kids = sk.children(n)
        if kids:
            L.append(f"    {n} {' '.join(kids)}")
    L.append("  end")
    Path(path).write_text("\n".join(L) + "\n", encoding="utf-8")
