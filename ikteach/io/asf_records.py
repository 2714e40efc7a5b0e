"""Typed records of an Acclaim ASF file, as written in the file (file units, file angle units).

The reader goes text → :class:`AsfLine` tokens grouped into :class:`AsfSection` s (the tokenizer,
``asf_tokens``) → one record per section (the section parsers, ``asf_sections``) → a
:class:`AsfFile` → a :class:`~ikteach.model.skeleton.Skeleton` (the linking step, ``asf_link``).
Every record keeps the line numbers it came from, so the linking step names the right line.
Reference: Acclaim ASF/AMC format (Lander 1998;
http://research.cs.wisc.edu/graphics/Courses/cs-838-1999/Jeff/ASF-AMC.html).
"""

from __future__ import annotations

from dataclasses import dataclass

Vec3 = tuple[float, float, float]


@dataclass(frozen=True)
class AsfLine:
    """One non-blank line: its 1-based number, tokens (comment removed) and the raw text."""

    no: int
    toks: tuple[str, ...]
    raw: str

    @property
    def key(self) -> str:
        """The first token in lower case (entries and keywords are read in any case)."""
        return self.toks[0].lower()


@dataclass(frozen=True)
class AsfSection:
    """A ``:keyword`` line and the lines up to the next one (``next_head``: the next keyword as
    written, ``None`` at the end of the file; ``last_line``: the file's last line number)."""

    key: str
    head: AsfLine
    body: tuple[AsfLine, ...]
    next_head: str | None
    last_line: int


@dataclass(frozen=True)
class AsfUnits:
    """``:units``: ``mass`` and ``length`` multipliers, ``angle`` ``"deg"`` or ``"rad"``;
    ``length_name`` is a unit word (``m``) read where the format has a number, else ``None``;
    ``assumed``: ``(line, what was assumed)`` for each such entry (the reader warns about each);
    ``extra``: other ``NAME number`` entries, kept as written."""

    mass: float = 1.0
    length: float = 1.0
    angle: str = "deg"
    length_name: str | None = None
    assumed: tuple[tuple[int, str], ...] = ()
    extra: tuple[tuple[str, float], ...] = ()


@dataclass(frozen=True)
class AsfRoot:
    """``:root``: DOF ``order`` (lower case), ``axis`` order token, ``position``, ``orientation``."""

    order: tuple[str, ...] = ("tx", "ty", "tz", "rx", "ry", "rz")
    axis: str = "XYZ"
    position: Vec3 = (0.0, 0.0, 0.0)
    orientation: Vec3 = (0.0, 0.0, 0.0)
    line: int | None = None


@dataclass(frozen=True)
class AsfBoneRecord:
    """One ``begin … end`` block of ``:bonedata``, in file units (``direction`` normalised to a
    unit vector, or zero; ``limits`` one ``(min, max)`` per DOF or empty for unbounded).

    Line numbers: ``line`` (``begin``), ``direction_line``, ``length_line``."""

    name: str
    direction: Vec3
    length: float
    line: int
    direction_line: int
    length_line: int
    id: int | None = None
    axis: Vec3 = (0.0, 0.0, 0.0)
    axis_order: str = "XYZ"
    dof: tuple[str, ...] = ()
    limits: tuple[tuple[float, float], ...] = ()
    extra: tuple[tuple[str, tuple[str, ...]], ...] = ()


@dataclass(frozen=True)
class AsfHierarchyLine:
    """One ``parent child child …`` line of ``:hierarchy``."""

    line: int
    parent: str
    children: tuple[str, ...]


@dataclass(frozen=True)
class AsfFile:
    """Everything an ASF file says, section by section, before the bones are linked."""

    name: str
    version: str | None
    units: AsfUnits
    documentation: tuple[str, ...]
    root: AsfRoot
    bones: tuple[AsfBoneRecord, ...]
    hierarchy: tuple[AsfHierarchyLine, ...]
