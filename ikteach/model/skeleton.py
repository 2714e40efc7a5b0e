"""The skeleton model: bones in topological order, kept as arrays so FK and Jacobians are array code.

Conventions (DESIGN.md §2). Every bone ``i`` has

* ``offset`` ``t_i``: where its pivot sits relative to its parent's pivot, in the parent's frame
  (ASF: the parent's bone vector ``length_p · d_p``; BVH: the joint's ``OFFSET``; root: ``position``);
* ``vector`` ``v_i = length_i · d_i``: the bone itself, in the global rest frame;
* ``C_i``: the ASF ``axis`` rotation (identity for BVH);
* its DOF, in file order (``rx ry rz`` …, ``tx ty tz`` for translations), and ``rotation_order``:
  the rotational DOF in *matrix* order, so ``M_i = R(rotation_order[0]) · R(rotation_order[1]) · …``
  (ASF ``dof rx ry rz`` gives ``("rz", "ry", "rx")``, BVH ``Zrotation Xrotation Yrotation`` gives
  ``("rz", "rx", "ry")``).

A pose is one flat vector ``theta`` (radians for rotations, skeleton length units for
translations) whose entry ``k`` is DOF ``sk.dof_names[k] = (bone, dof)``; bones in topological order,
each bone's DOF in file order.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import BoneNameError, FrameIndexError, IKTeachError, PoseError
from .rotation import order_matrix

ROT_DOFS = ("rx", "ry", "rz")
TRANS_DOFS = ("tx", "ty", "tz")
DOF_AXIS = {"rx": 0, "ry": 1, "rz": 2, "tx": 0, "ty": 1, "tz": 2}


@dataclass(frozen=True)
class Bone:
    """One bone (ASF) or joint (BVH). Angles in radians, lengths in skeleton units."""

    name: str
    parent: str | None
    direction: tuple[float, float, float] = (0.0, 0.0, 0.0)
    length: float = 0.0
    axis: tuple[float, float, float] = (0.0, 0.0, 0.0)
    axis_order: str = "XYZ"
    dof: tuple[str, ...] = ()
    limits: tuple[tuple[float, float], ...] = ()
    offset: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rotation_order: tuple[str, ...] | None = None
    id: int | None = None

    @property
    def vector(self) -> NDArray[np.float64]:
        """``length · direction``: the bone in the global rest frame."""
        return self.length * np.asarray(self.direction, dtype=float)

    @property
    def C(self) -> NDArray[np.float64]:
        """The ``axis`` rotation ``C`` (``XYZ`` → ``Rz(az) Ry(ay) Rx(ax)``)."""
        return order_matrix(self.axis_order, self.axis)

    def matrix_order(self) -> tuple[str, ...]:
        """Rotational DOF in matrix order (default: ASF, the reverse of file order)."""
        if self.rotation_order is not None:
            return self.rotation_order
        return tuple(d for d in reversed(self.dof) if d in ROT_DOFS)


@dataclass
class Skeleton:
    """A tree of bones with precomputed arrays (topological order, root first).

    Build one with :func:`ikteach.load_asf`, :func:`ikteach.load_bvh`, :func:`ikteach.planar_arm`,
    :func:`ikteach.serial_chain`, or directly from :class:`Bone` records (any order; parents are
    resolved by name).
    """

    bones_in: Sequence[Bone]
    name: str = "skeleton"
    source: str | None = None
    scale: float = 1.0
    fmt: str = "code"
    meta: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        by_name: dict[str, Bone] = {}
        for b in self.bones_in:
            if b.name in by_name:
                raise IKTeachError(f"bone {b.name!r} is defined twice")
            by_name[b.name] = b
        roots = [b for b in self.bones_in if b.parent is None]
        if len(roots) != 1:
            raise IKTeachError(f"a skeleton needs exactly one root, got {[b.name for b in roots]}")
        children: dict[str, list[str]] = {n: [] for n in by_name}
        for b in self.bones_in:
            if b.parent is not None:
                if b.parent not in by_name:
                    raise IKTeachError(f"bone {b.name!r} has unknown parent {b.parent!r}")
                children[b.parent].append(b.name)
        order: list[str] = []
        stack = [roots[0].name]
        while stack:
            n = stack.pop()
            order.append(n)
            stack.extend(reversed(children[n]))
        if len(order) != len(by_name):
            missing = sorted(set(by_name) - set(order))
            raise IKTeachError(f"bones not connected to the root (a cycle?): {missing}")
        self.bones: list[Bone] = [by_name[n] for n in order]
        self.names: list[str] = order
        self._index = {n: i for i, n in enumerate(order)}
        self._children = children
        B = len(order)
        self.parent = np.array([self._index[b.parent] if b.parent else -1 for b in self.bones], dtype=int)
        self.offset = np.array([b.offset for b in self.bones], dtype=float).reshape(B, 3)
        self.vector = np.array([b.vector for b in self.bones], dtype=float).reshape(B, 3)
        self.C = np.array([b.C for b in self.bones]).reshape(B, 3, 3)
        self.Cinv = np.transpose(self.C, (0, 2, 1)).copy()
        dof_names: list[tuple[str, str]] = []
        lo: list[float] = []
        hi: list[float] = []
        self.rot_idx: list[NDArray[np.intp]] = []
        self.rot_axes: list[NDArray[np.intp]] = []
        self.trans_idx: list[NDArray[np.intp]] = []
        self.trans_axes: list[NDArray[np.intp]] = []
        self.bone_dofs: list[NDArray[np.intp]] = []
        for b in self.bones:
            start = len(dof_names)
            pos: dict[str, int] = {}
            for k, d in enumerate(b.dof):
                if d not in DOF_AXIS:
                    raise IKTeachError(f"bone {b.name!r}: unknown DOF {d!r}")
                if d in pos:
                    raise IKTeachError(f"bone {b.name!r}: DOF {d!r} listed twice")
                pos[d] = start + k
                dof_names.append((b.name, d))
                if b.limits:
                    lo.append(b.limits[k][0])
                    hi.append(b.limits[k][1])
                else:
                    lo.append(-np.inf)
                    hi.append(np.inf)
            mo = b.matrix_order()
            self.rot_idx.append(np.array([pos[d] for d in mo], dtype=np.intp))
            self.rot_axes.append(np.array([DOF_AXIS[d] for d in mo], dtype=np.intp))
            tr = [d for d in b.dof if d in TRANS_DOFS]
            self.trans_idx.append(np.array([pos[d] for d in tr], dtype=np.intp))
            self.trans_axes.append(np.array([DOF_AXIS[d] for d in tr], dtype=np.intp))
            self.bone_dofs.append(np.arange(start, len(dof_names), dtype=np.intp))
        self.dof_names = dof_names
        self.dof_bone = np.array([self._index[b] for b, _ in dof_names], dtype=np.intp)
        self.dof_is_rot = np.array([d in ROT_DOFS for _, d in dof_names], dtype=bool)
        self.lower = np.array(lo, dtype=float)
        self.upper = np.array(hi, dtype=float)

    # -- lookup -----------------------------------------------------------------------------------
    @property
    def n_bones(self) -> int:
        return len(self.bones)

    @property
    def n_dof(self) -> int:
        return len(self.dof_names)

    @property
    def root(self) -> str:
        return self.names[0]

    def index(self, name: str) -> int:
        """Topological index of bone ``name``; a :class:`BoneNameError` lists the valid names."""
        try:
            return self._index[name]
        except (KeyError, TypeError):
            raise BoneNameError(str(name), self.names) from None

    def bone(self, name: str) -> Bone:
        return self.bones[self.index(name)]

    def children(self, name: str) -> list[str]:
        self.index(name)
        return list(self._children[name])

    def dof_index(self, bone: str, dof: str) -> int:
        """Position of DOF ``dof`` of ``bone`` in ``theta``."""
        try:
            return self.dof_names.index((bone, dof))
        except ValueError:
            self.index(bone)
            raise IKTeachError(f"bone {bone!r} has no DOF {dof!r} (it has {self.bone(bone).dof})") from None

    def ancestors(self, name: str) -> list[str]:
        """``name`` and its ancestors up to the root, nearest first."""
        i = self.index(name)
        out = []
        while i >= 0:
            out.append(self.names[i])
            i = int(self.parent[i])
        return out

    def depth(self, name: str) -> int:
        return len(self.ancestors(name)) - 1

    def rest_pose(self) -> Pose:
        """All DOF zero."""
        return Pose(self, np.zeros(self.n_dof))

    def tree_lines(self) -> list[str]:
        """The hierarchy as indented text lines (for ``ikteach info``)."""
        lines = []
        for n in self.names:
            b = self.bone(n)
            dof = " ".join(b.dof) if b.dof else "no dof"
            lines.append(f"{'  ' * self.depth(n)}{n} ({dof})")
        return lines

    def with_bones(self, bones: Iterable[Bone]) -> Skeleton:
        """A new skeleton of the given bones, keeping this one's name, scale and metadata."""
        return Skeleton(list(bones), name=self.name, source=self.source, scale=self.scale,
                        fmt=self.fmt, meta=dict(self.meta))

    def __repr__(self) -> str:
        return f"Skeleton({self.name!r}, {self.n_bones} bones, {self.n_dof} DOF, from {self.fmt})"


def _check_theta(sk: Skeleton, theta: ArrayLike) -> NDArray[np.float64]:
    th = np.array(theta, dtype=float)
    if th.shape[-1:] != (sk.n_dof,):
        raise PoseError(f"theta has shape {th.shape}; this skeleton has {sk.n_dof} DOF")
    return th


def theta_of(sk: Skeleton, pose: Pose | Motion | ArrayLike | None, *, frames: bool = False,
             what: str = "pose") -> NDArray[np.float64]:
    """The one conversion of a pose argument to ``theta`` (radians / length units, laid out as
    ``sk.dof_names``): a :class:`Pose`, an array of ``sk.n_dof`` values, or ``None`` (the rest
    pose, all zeros). With ``frames=True`` a :class:`Motion` or a ``(frames, n_dof)`` array is
    accepted too. Raises :class:`~ikteach.errors.PoseError` (naming ``what``) for a wrong shape
    or a NaN/inf value. The result may share memory with the argument: do not write to it."""
    if pose is None:
        return np.zeros(sk.n_dof)
    if isinstance(pose, Pose):
        th = pose.theta
    elif isinstance(pose, Motion):
        if not frames:
            raise PoseError(f"the {what} is a whole Motion; pass one frame, e.g. motion.pose(0)")
        th = pose.frames
    else:
        th = np.asarray(pose, dtype=float)
    ok = th.shape == (sk.n_dof,) or (frames and th.ndim == 2 and th.shape[1] == sk.n_dof)
    if not ok:
        want = f"({sk.n_dof},)" + (f" or (frames, {sk.n_dof})" if frames else "")
        raise PoseError(f"the {what} has shape {th.shape}; this skeleton has {sk.n_dof} DOF, so expected {want}")
    if not np.isfinite(th).all():
        raise PoseError(f"the {what} contains NaN or inf")
    return th


@dataclass(frozen=True)
class Pose:
    """A pose of a skeleton: ``theta`` (radians / length units), laid out as ``sk.dof_names``."""

    skeleton: Skeleton
    theta: NDArray[np.float64]

    def __post_init__(self) -> None:
        th = _check_theta(self.skeleton, self.theta)
        if th.ndim != 1:
            raise ValueError(f"a Pose holds one pose; theta has shape {th.shape}")
        th.setflags(write=False)
        object.__setattr__(self, "theta", th)

    def __getitem__(self, key: tuple[str, str]) -> float:
        """``pose["lfemur", "rx"]`` in radians (or length units for ``t*``)."""
        return float(self.theta[self.skeleton.dof_index(*key)])

    def replace(self, theta: ArrayLike) -> Pose:
        return Pose(self.skeleton, np.asarray(theta, dtype=float))

    def as_dict(self) -> dict[str, dict[str, float]]:
        """``{bone: {"rx": degrees, …}, "root": {"tx": units, …}}`` for every bone with DOF."""
        out: dict[str, dict[str, float]] = {}
        for (b, d), v in zip(self.skeleton.dof_names, self.theta, strict=True):
            out.setdefault(b, {})[d] = float(np.degrees(v)) if d in ROT_DOFS else float(v)
        return out

    @classmethod
    def from_dict(cls, sk: Skeleton, d: Mapping[str, Mapping[str, float]]) -> Pose:
        """Inverse of :meth:`as_dict` (degrees); bones and DOF left out stay at zero."""
        theta = np.zeros(sk.n_dof)
        for bone, vals in d.items():
            for dof, v in vals.items():
                k = sk.dof_index(bone, dof)
                theta[k] = np.radians(v) if dof in ROT_DOFS else float(v)
        return cls(sk, theta)

    def __repr__(self) -> str:
        return f"Pose({self.skeleton.name!r}, {self.skeleton.n_dof} DOF)"


@dataclass(frozen=True)
class Motion:
    """Frames of DOF values: ``frames`` is ``(n_frames, sk.n_dof)``, radians / length units."""

    skeleton: Skeleton
    frames: NDArray[np.float64]
    frame_numbers: NDArray[np.int64] | None = None
    frame_time: float = 1.0 / 120.0
    source: str | None = None

    def __post_init__(self) -> None:
        fr = self.frames
        # A read-only float64 array (what the file readers hand over) is kept as it is: a clip of a
        # million frames is not copied a second time. Anything else is copied (the caller keeps theirs).
        keep = isinstance(fr, np.ndarray) and fr.dtype == np.float64 and not fr.flags.writeable
        f = fr if keep and fr.shape[-1:] == (self.skeleton.n_dof,) else _check_theta(self.skeleton, fr)
        if f.ndim != 2:
            raise ValueError(f"Motion frames must be (n_frames, n_dof), got {f.shape}")
        f.setflags(write=False)
        object.__setattr__(self, "frames", f)
        if self.frame_numbers is None:
            object.__setattr__(self, "frame_numbers", np.arange(1, len(f) + 1))

    @property
    def n_frames(self) -> int:
        return int(self.frames.shape[0])

    def __len__(self) -> int:
        return self.n_frames

    def pose(self, i: int) -> Pose:
        """Frame ``i`` (0-based index into the clip, not the file's frame number)."""
        if not -self.n_frames <= i < self.n_frames:
            raise FrameIndexError(f"frame {i} is out of range: this clip has {self.n_frames} frames "
                                  f"(0..{self.n_frames - 1})")
        return Pose(self.skeleton, self.frames[i])

    def __repr__(self) -> str:
        return f"Motion({self.n_frames} frames of {self.skeleton.name!r}, {1 / self.frame_time:g} fps)"
