"""The homework report's IK code, translated line by line, with each open choice as a parameter.

The report is ``HW3/report_0716234.pdf`` of the public repository
``eric070021/2021-Spring-Computer-Animation-and-Special-Effects`` (commit ``ac678eb``; the course
files in ``ikteach/data/homework`` come from the same commit). Its listings (screenshots, pages 3–5)
build, for the bones ``end → … → start`` (bone ``j`` owns columns ``3j, 3j+1, 3j+2``; a DOF the
bone lacks keeps a zero column):

* ``dist = end->endPosition - boneList[j]->startPosition`` — the lever arm ``e − p_j``;
* axis ``k`` = ``posture.rotations[idx].toRotationMatrix().col(k).normalized()`` — column ``k``
  of the bone's **own** Euler rotation ``M = Rz Ry Rx`` (``posture.rotations``), not a world axis;
* ``JacobiSVD<MatrixXf> svd(jacobian, ComputeFullV | ComputeFullU)``, ``1/σ_i`` for
  ``σ_i > 1e-6`` else 0, ``matrixV() * singularValuesInv * matrixU().transpose()`` — ``V Σ⁺ Uᵀ``;
* ``posture.eulerAngle[idx][k] += step * dTheta(3j + k)`` (the framework's angles are radians:
  its ``motion.cpp`` converts the AMC's degrees on reading).

Everything is single precision (``Eigen::MatrixXf``, ``VectorXf``). :class:`ReportCode` holds the
reading: the listing's (``ReportCode()``) or a variant — the axes the report's *text* describes
(``axes="world"``: columns of the bone's world rotation ``W_p C M``), the correct Euler axes
(``"euler"``), the bone's own lever arm ``x_j − p_j`` (``lever="bone"``), ``V Σ⁺ U``
(``transpose=False``), float64, angles held in degrees, and a sign choice of the SVD.
:func:`ikteach.course.report_loop.report_loop` runs the framework's loop.

Emulation limits: forward kinematics runs in float64 (the state, ``J``, the SVD and the update
are in ``code.dtype``), and the SVD is LAPACK's (``numpy.linalg.svd``), not Eigen's Jacobi SVD:
the two may choose other signs for ``u_i, v_i`` (which :func:`report_svd_inverse` makes
explicit with ``signs``; ``V Σ⁺ Uᵀ`` does not depend on them, ``V Σ⁺ U`` does).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..errors import IKTeachError
from ..kinematics.chain import Chain
from ..kinematics.fk import forward_kinematics
from ..model.skeleton import Skeleton

__all__ = ["AS_WRITTEN", "ReportCode", "ReportCodeError", "report_columns", "report_jacobian", "report_svd_inverse",
           "sign_choices", "svd_convention"]

Array = NDArray[Any]
AXES = ("local", "world", "euler")
AXIS = {"rx": 0, "ry": 1, "rz": 2}


class ReportCodeError(IKTeachError, ValueError):
    """A reading of the report's code that does not exist (unknown ``axes``/``lever``/``signs``)."""


@dataclass(frozen=True)
class ReportCode:
    """One reading of the report's listing; the defaults are the listing as printed.

    axes : ``"local"`` (column k of ``M = Rz Ry Rx``, the listing), ``"world"`` (column k of the
        bone's world rotation ``W_p C M``, the report's text) or ``"euler"`` (the correct axes
        ``a_z = G e_z``, ``a_y = G Rz e_y``, ``a_x = G Rz Ry e_x`` with ``G = W_p C``).
    lever : ``"end"`` (``e − p_j``, the listing) or ``"bone"`` (``x_j − p_j``).
    transpose : ``V Σ⁺ Uᵀ`` (the listing) or ``V Σ⁺ U``.
    dtype : ``np.float32`` (``Eigen::MatrixXf``, the listing) or ``np.float64``.
    degrees : ``eulerAngle`` holds degrees (then ``+= step · Δθ`` adds radians to degrees).
    signs : ``None`` (the signs NumPy's SVD returns, as the listing takes Eigen's) or the sign of
        ``(u_i, v_i)`` for the three singular triplets relative to :func:`svd_convention`.
    tol : the listing's cut on the singular values (absolute, length per radian).
    """

    axes: str = "local"
    lever: str = "end"
    transpose: bool = True
    dtype: type[np.floating[Any]] = np.float32
    degrees: bool = False
    signs: tuple[int, int, int] | None = None
    tol: float = 1e-6

    def __post_init__(self) -> None:
        if self.axes not in AXES:
            raise ReportCodeError(f"axes={self.axes!r}: expected one of {AXES}")
        if self.lever not in ("end", "bone"):
            raise ReportCodeError(f"lever={self.lever!r}: expected 'end' or 'bone'")
        if self.signs is not None and (len(self.signs) != 3 or any(s not in (1, -1) for s in self.signs)):
            raise ReportCodeError(f"signs={self.signs!r}: expected three of +1/-1")

    def but(self, **changes: Any) -> ReportCode:
        """This reading with some choices changed (``ReportCode().but(transpose=False)``)."""
        return replace(self, **changes)


#: the listing as printed: local axes, ``e − p_j``, ``V Σ⁺ Uᵀ``, float32, radians, NumPy's signs
AS_WRITTEN = ReportCode()


def report_columns(sk: Skeleton, chain: Chain) -> tuple[list[str], NDArray[np.intp]]:
    """The report's bone list (``end`` first, up to ``start``) and, for each entry of
    ``chain.dof_names``, its column ``3j + k`` in the report's ``3 × 3·bones`` Jacobian."""
    bones = list(reversed(chain.bones)) if chain.bones[0] != chain.end else list(chain.bones)
    col = [3 * bones.index(b) + AXIS[d] for b, d in chain.dof_names]
    return bones, np.asarray(col, dtype=np.intp)


def _rot(axis: int, angle: float) -> Array:
    """The elementary rotation about axis 0/1/2 by ``angle`` radians (plain floats: fast)."""
    c, s = math.cos(angle), math.sin(angle)
    if axis == 0:
        return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
    if axis == 1:
        return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


@dataclass(frozen=True)
class _Bone:
    """What the report's code reads of one bone: index, parent, DOF mask, angle indices."""

    i: int
    parent: int
    has: Array                    # (3,) 1.0 where the bone has rx / ry / rz (dofrx, dofry, dofrz)
    idx: tuple[int, int, int]     # theta index of rx, ry, rz (-1 where absent)
    order: tuple[int, ...]        # the library's matrix order of the rotations (axes 0/1/2)

    def angles(self, theta: Array) -> tuple[float, float, float]:
        """``eulerAngle[i]``: ``(rx, ry, rz)`` in radians, 0 where the bone lacks the DOF."""
        a, b, c = (float(theta[k]) if k >= 0 else 0.0 for k in self.idx)
        return a, b, c

    def M(self, theta: Array) -> Array:
        """The bone's joint rotation in the library's matrix order (``Rz Ry Rx`` for CMU)."""
        ang = self.angles(theta)
        R = np.eye(3)
        for ax in self.order:
            R = R @ _rot(ax, ang[ax])
        return R


def _bones(sk: Skeleton, names: list[str]) -> dict[int, _Bone]:
    out = {}
    for name in names:
        i = sk.index(name)
        ax = [int(a) for a in sk.rot_axes[i]]
        idx = [-1, -1, -1]
        for a, k in zip(ax, sk.rot_idx[i], strict=True):
            idx[a] = int(k)
        out[i] = _Bone(i, int(sk.parent[i]), np.isin(np.arange(3), ax).astype(float),
                       (idx[0], idx[1], idx[2]), tuple(ax))
    return out


def _axes(b: _Bone, G: Array, theta: Array, axes: str) -> Array:
    """The three axes (columns x, y, z) bone ``b``'s columns of the report's Jacobian use;
    ``G = W_p C``, the frame the bone's angles act in."""
    ax, ay, az = b.angles(theta)
    Rz, Ry, Rx = _rot(2, az), _rot(1, ay), _rot(0, ax)
    if axes == "local":
        return np.asarray(Rz @ Ry @ Rx)                   # posture.rotations[idx]
    if axes == "world":
        return np.asarray(G @ Rz @ Ry @ Rx)               # bone.rotation = W_p C M
    return np.column_stack([G @ Rz @ Ry[:, 0], G @ Rz[:, 1], G[:, 2]])


class _Frames:
    """World rotation, start and end of the chain's bones as functions of ``theta``.

    When ``start`` is an ancestor of ``end`` (a path down the tree, like the homework's) only the
    path is recomputed, from the fixed frame above it; otherwise every bone (full FK)."""

    def __init__(self, sk: Skeleton, chain: Chain, theta0: Array) -> None:
        self.sk = sk
        self.bones = _bones(sk, list(chain.bones))
        up = sk.ancestors(chain.end)
        self.path = [sk.index(b) for b in reversed(up[: up.index(chain.start) + 1])] \
            if chain.start in up else None
        self.top: dict[int, tuple[Array, Array, Array]] = {}
        if self.path is not None:
            fk0 = forward_kinematics(sk, theta0)
            top = self.path[0]
            p = sk.parent[top]
            if p >= 0:
                self.top = {p: (fk0.rotation[p], fk0.start[p], fk0.end[p])}
            self.s_top = fk0.start[top]

    def __call__(self, theta: Array) -> dict[int, tuple[Array, Array, Array]]:
        """``{bone index: (W_i, start_i, end_i)}`` for the chain's bones and their parents."""
        sk = self.sk
        if self.path is None:
            fk = forward_kinematics(sk, theta)
            return {i: (fk.rotation[i], fk.start[i], fk.end[i]) for i in range(sk.n_bones)}
        out = dict(self.top)
        s = self.s_top
        for n, i in enumerate(self.path):
            p = sk.parent[i]
            W_p = out[p][0] if p >= 0 else np.eye(3)
            if n:
                s = s + W_p @ sk.offset[i]                     # start_i = start_p + W_p t_i
            W = W_p @ sk.C[i] @ self.bones[i].M(theta) @ sk.Cinv[i]
            out[i] = (W, s, s + W @ sk.vector[i])               # end_i = start_i + W_i v_i
        return out


def report_jacobian(sk: Skeleton, theta: Array, chain: Chain, code: ReportCode = AS_WRITTEN,
                    frames: dict[int, tuple[Array, Array, Array]] | None = None) -> Array:
    """The report's ``3 × 3·bones`` Jacobian in ``code.dtype``: column ``3j + k`` is
    ``a_k × r_j`` for the DOF bone ``j`` has (``a_k`` per ``code.axes``, normalised; ``r_j`` per
    ``code.lever``), zero for the others. ``frames``: the bones' ``(W, start, end)`` at
    ``theta`` when the caller has them."""
    fr = _Frames(sk, chain, theta)(theta) if frames is None else frames
    names, _ = report_columns(sk, chain)
    bones = _bones(sk, names)
    e = fr[sk.index(chain.end)][2]
    A = np.zeros((3, 3 * len(names)))
    r = np.zeros((3, 3 * len(names)))
    for j, name in enumerate(names):
        b = bones[sk.index(name)]
        G = (fr[b.parent][0] if b.parent >= 0 else np.eye(3)) @ sk.C[b.i]
        A[:, 3 * j:3 * j + 3] = _axes(b, G, theta, code.axes) * b.has  # if (bone.dofrx) ...
        lever = e - fr[b.i][1] if code.lever == "end" else fr[b.i][2] - fr[b.i][1]
        r[:, 3 * j:3 * j + 3] = lever[:, None]
    n = np.linalg.norm(A, axis=0)
    J = np.cross(A / np.where(n > 0, n, 1), r, axis=0)     # col(k).normalized().cross(dist)
    return J.astype(code.dtype)


def report_svd_inverse(J: Array, code: ReportCode = AS_WRITTEN) -> Array:
    """``V Σ⁺ Uᵀ`` (or ``V Σ⁺ U`` when ``code.transpose`` is false) of ``J`` (``m × n``,
    ``m ≤ n``), in ``J``'s precision: ``1/σ_i`` for ``σ_i > code.tol``, else 0; ``u_i, v_i``
    as NumPy returns them (``code.signs is None``) or with the signs ``code.signs`` relative to
    :func:`svd_convention` (each choice is an exact SVD of ``J``).

    The listing's full SVD (``ComputeFullU | ComputeFullV``, ``Σ⁺`` of size ``n × m``) gives the
    same matrix as this thin one: the rows of ``Σ⁺`` past ``m`` are zero, so the columns of the
    full ``V`` past ``m`` are multiplied by zero."""
    U, s, Vt = np.linalg.svd(J, full_matrices=False)    # also for a stack (…, m, n)
    if code.signs is not None:
        sg = svd_convention(U) * np.asarray(code.signs, dtype=J.dtype)[: s.shape[-1]]
        U = U * sg[..., None, :]                 # u_i → ±u_i
        Vt = Vt * sg[..., :, None]               # v_i → ±v_i (the same sign)
    s_inv = np.where(s > code.tol, 1 / np.where(s > code.tol, s, 1), 0).astype(J.dtype)
    V_s = np.swapaxes(Vt, -1, -2) * s_inv[..., None, :]        # V Σ⁺
    return np.asarray(V_s @ (np.swapaxes(U, -1, -2) if code.transpose else U))


def svd_convention(U: Array) -> Array:
    """The signs ``±1`` (``(…, m)``) that make each column ``u_i`` of ``U`` have its entry of
    largest magnitude positive — a convention that depends on ``J`` only (``U`` is fixed by
    ``J Jᵀ`` up to these signs), not on the SVD routine, its build or the zero columns of ``J``."""
    big = np.take_along_axis(U, np.argmax(np.abs(U), axis=-2)[..., None, :], axis=-2)[..., 0, :]
    return np.where(big < 0, -1.0, 1.0).astype(U.dtype)


def sign_choices() -> list[tuple[int, int, int]]:
    """The 8 sign choices ``(±1, ±1, ±1)`` of three singular triplets, ``(1, 1, 1)`` first."""
    return [(a, b, c) for a in (1, -1) for b in (1, -1) for c in (1, -1)]
