"""The skeleton model: bones in topological order, kept as arrays so FK and Jacobians are array
code; a pose as one flat vector ``theta``, a motion as frames of it.

Every bone ``i`` has an ``offset`` ``t_i`` (its pivot relative to the parent's pivot, in the
parent's frame), a ``vector`` ``v_i = length_i · d_i`` (the bone in the global rest frame), an
axis rotation ``C_i`` and its DOF (see :mod:`ikteach.model.bone` for the conventions of each
format). The skeleton keeps them as arrays over bones: ``parent`` ``(B,)`` (``-1`` for the root),
``offset`` and ``vector`` ``(B, 3)``, ``C`` and ``Cinv`` ``(B, 3, 3)``.

A pose is one flat vector ``theta`` (radians for rotations, skeleton length units for
translations) whose entry ``k`` is DOF ``sk.dof_names[k] = (bone, dof)``; bones in topological
order, each bone's DOF in file order (:mod:`ikteach.model.dofs`).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import BoneNameError, FrameIndexError, InputError, PoseError
from .bone import DOF_AXIS, ROT_DOFS, TRANS_DOFS, Bone
from .dofs import DofLayout
from .tree import topological_order

__all__ = ["DOF_AXIS", "ROT_DOFS", "TRANS_DOFS", "Bone", "Motion", "Pose", "Skeleton", "theta_of"]


@dataclass
class Skeleton:
    """A tree of bones with precomputed arrays (topological order, root first).

    Build one with :func:`ikteach.load_asf`, :func:`ikteach.load_bvh`, :func:`ikteach.planar_arm`,
    :func:`ikteach.serial_chain`, or directly from :class:`Bone` records (any order; parents are
    resolved by name). Raises :class:`~ikteach.errors.InputError` for a tree that is not one.
    """

    bones_in: Sequence[Bone]
    name: str = "skeleton"
    source: str | None = None
    scale: float = 1.0
    fmt: str = "code"
    meta: Mapping[str, object] = field(default_factory=dict)

    def __post_init__(self) -> None:
        bones, children = topological_order(self.bones_in)
        self.bones: list[Bone] = bones
        self.names: list[str] = [b.name for b in bones]
        self._index = {n: i for i, n in enumerate(self.names)}
        self._children = children
        B = len(bones)
        parents = [self._index[b.parent] if b.parent else -1 for b in bones]
        self.parent: NDArray[np.intp] = np.array(parents, dtype=np.intp)
        self.offset: NDArray[np.float64] = np.array([b.offset for b in bones], dtype=float).reshape(B, 3)
        self.vector: NDArray[np.float64] = np.array([b.vector for b in bones], dtype=float).reshape(B, 3)
        self.C: NDArray[np.float64] = np.array([b.C for b in bones], dtype=float).reshape(B, 3, 3)
        self.Cinv: NDArray[np.float64] = np.transpose(self.C, (0, 2, 1)).copy()
        dofs = DofLayout.of(bones)
        self.dof_names: list[tuple[str, str]] = dofs.names
        self.bone_dofs: list[NDArray[np.intp]] = dofs.bone_dofs
        self.rot_idx: list[NDArray[np.intp]] = dofs.rot_idx
        self.rot_axes: list[NDArray[np.intp]] = dofs.rot_axes
        self.trans_idx: list[NDArray[np.intp]] = dofs.trans_idx
        self.trans_axes: list[NDArray[np.intp]] = dofs.trans_axes
        self.dof_bone: NDArray[np.intp] = np.array([self._index[b] for b, _ in dofs.names], dtype=np.intp)
        self.dof_is_rot: NDArray[np.bool_] = dofs.is_rot
        self.lower: NDArray[np.float64] = dofs.lower
        self.upper: NDArray[np.float64] = dofs.upper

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
            raise InputError(f"bone {bone!r} has no DOF {dof!r} (it has {self.bone(bone).dof})") from None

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
            raise PoseError(f"a Pose holds one pose; theta has shape {th.shape}")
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
            raise PoseError(f"Motion frames must be (n_frames, n_dof), got {f.shape}")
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
