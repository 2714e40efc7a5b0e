"""The fast float kernel behind the solvers: FK of a chain's effectors and its Jacobian as
functions of the chain DOF ``q`` only (private; :mod:`ikteach.kinematics.fk` and
:mod:`ikteach.kinematics.jacobian` are the readable reference, and ``tests/test_kernel.py`` pins
this kernel to them on every bone of every skeleton).

The equations are the reference's, for the bones between the root and the effectors::

    start_i = start_p + W_p (t_i + τ_i)
    W_i     = W_p C_i R(o_0, θ_o0) R(o_1, θ_o1) … C_i⁻¹
    x_l     = start_e + W_e v_e                        (effector l is bone e)
    J[l, k] = a_k × (x_l − start_i)   or   W_p e_k     (when bone i is an ancestor of e)

written out on Python floats: for a chain of a few bones NumPy's per-call overhead (about a
microsecond) costs more than the 3×3 arithmetic itself. A 3×3 matrix is 9 floats, column after
column (``(a0, a1, a2)`` is column x, ``b`` column y, ``c`` column z), and multiplying by an
elementary rotation about axis ``k`` only mixes the two other columns. Each rotation axis ``a_k``
is the column ``G e_k`` read off just before its own rotation multiplies ``G``.

A chain is compiled once into a *program* (one :class:`_Op` per bone, pose independent, cached on
the chain); a :class:`ChainKinematics` adds a base pose: the bones above every chain DOF and the
local rotations that no chain DOF moves are computed once, there.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..model.skeleton import Skeleton
from .chain import Chain
from .fk import local_rotation

Vec3 = tuple[float, float, float]
Mat9 = tuple[float, float, float, float, float, float, float, float, float]  # 3×3, column after column
RotAxis = tuple[int, int, Vec3, Vec3]  # (q column, step, axis a_k, pivot start_i)
TransAxis = tuple[int, int, Vec3]      # (q column, step, axis W_p e_k)
ChainQ = Sequence[float] | NDArray[np.float64]  # one pose of the chain DOF, q

_I9: Mat9 = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)
_ZERO: Vec3 = (0.0, 0.0, 0.0)


# The program is plain tuples (CPython unpacks exact tuples fastest, and _run unpacks one per bone):
_Dof = tuple[int, int, int]  # (axis 0/1/2 = x/y/z, column in q or -1 when the chain does not move it, theta index)
_Op = tuple[
    int,                # step: position in the program (bones in topological order)
    int,                # the parent's step; -1 for the root (W[-1], P[-1]: identity and origin)
    Vec3,               # offset t_i
    tuple[_Dof, ...],   # translation DOF
    Mat9 | None,        # C_i, None when it is the identity
    Mat9 | None,        # C_i⁻¹
    tuple[_Dof, ...],   # rotation DOF in matrix order
]


@dataclass(frozen=True)
class _Program:
    """The pose-independent structure of a chain's kinematics."""

    ops: list[_Op]             # every bone between the root and the effectors, parents first
    bone: list[int]            # per step, the bone's topological index
    fixed_rot: list[int]       # steps whose rotation no chain DOF moves
    constant: list[int]        # steps whose W and start no chain DOF moves (above the chain)
    moving: list[int]          # the others, in order
    drives_of: list[set[int]]  # per step, the effectors it moves (it is an ancestor of them, or one)
    eff_v: list[tuple[int, float, float, float]]  # per effector (step, v0, v1, v2)
    step_of: dict[int, int]    # bone index -> step
    outside: NDArray[np.intp]  # indices of theta that are not chain DOF


def _mm9(A: Mat9, B: Mat9) -> Mat9:
    """``A @ B`` for 9-float matrices (column ``j`` of the product is ``A`` times column ``j`` of ``B``)."""
    a0, a1, a2, b0, b1, b2, c0, c1, c2 = A
    x0, y0, z0, x1, y1, z1, x2, y2, z2 = B
    return (a0 * x0 + b0 * y0 + c0 * z0, a1 * x0 + b1 * y0 + c1 * z0, a2 * x0 + b2 * y0 + c2 * z0,
            a0 * x1 + b0 * y1 + c0 * z1, a1 * x1 + b1 * y1 + c1 * z1, a2 * x1 + b2 * y1 + c2 * z1,
            a0 * x2 + b0 * y2 + c0 * z2, a1 * x2 + b1 * y2 + c1 * z2, a2 * x2 + b2 * y2 + c2 * z2)


def _to9(R: NDArray[np.float64]) -> Mat9:
    """A 3×3 matrix as 9 floats, column after column: ``(R00, R10, R20, R01, …)``."""
    return cast(Mat9, tuple(float(v) for v in np.asarray(R).T.reshape(9)))


def _vec3(v: NDArray[np.float64]) -> Vec3:
    return float(v[0]), float(v[1]), float(v[2])


def _start(op: _Op, Wp: Mat9, Pp: Vec3, th: Sequence[float]) -> Vec3:
    """``start = start_p + W_p (t + τ)`` with every translation as in ``th`` (the base pose)."""
    _, _, offset, trans, *_ = op
    t = list(offset)
    for ax, _, k in trans:
        t[ax] += th[k]
    return (Pp[0] + Wp[0] * t[0] + Wp[3] * t[1] + Wp[6] * t[2], Pp[1] + Wp[1] * t[0] + Wp[4] * t[1] + Wp[7] * t[2],
            Pp[2] + Wp[2] * t[0] + Wp[5] * t[1] + Wp[8] * t[2])


def _run(ops: Sequence[_Op], fixed: dict[int, Mat9], W: list[Mat9], P: list[Vec3], q: Sequence[float] | None,
         th: Sequence[float], axes: list[RotAxis] | None, taxes: list[TransAxis] | None,
         cos: Callable[[float], float] = math.cos, sin: Callable[[float], float] = math.sin) -> None:
    """Fill ``W[s]`` and ``P[s]`` (world rotation and start) for the bones ``ops``, in order, and
    collect the chain DOF's axes in ``axes`` ``(column, step, a, p)`` and ``taxes``.

    ``W = W_p C R(o_0) … C⁻¹``: ``G ← G R_x(θ)`` changes only the columns ``g_y ← c g_y + s g_z``,
    ``g_z ← c g_z − s g_y`` (and cyclically for ``R_y``, ``R_z``); the axis of a DOF is the
    column ``g_k`` just before its own rotation. ``fixed[s]`` is the local rotation ``C M C⁻¹`` of
    a bone that no chain DOF turns. With ``q`` a list of arrays (one per DOF) and
    ``cos, sin = np.cos, np.sin`` the same lines run over a whole batch of poses at once
    (:meth:`ChainKinematics.evaluate_many`).
    """
    for s, parent, (t0, t1, t2), trans, C, Cinv, rot in ops:
        Wp = W[parent]
        a0, a1, a2, b0, b1, b2, c0, c1, c2 = Wp
        p0, p1, p2 = P[parent]
        if trans:  # t + τ
            t = [t0, t1, t2]
            for ax, c, k in trans:
                if c >= 0 and q is not None:
                    t[ax] += q[c]
                    if taxes is not None:
                        taxes.append((c, s, (Wp[3 * ax], Wp[3 * ax + 1], Wp[3 * ax + 2])))
                else:
                    t[ax] += th[k]
            t0, t1, t2 = t
        P[s] = pivot = (p0 + a0 * t0 + b0 * t1 + c0 * t2, p1 + a1 * t0 + b1 * t1 + c1 * t2,  # start_p + W_p (t + τ)
                        p2 + a2 * t0 + b2 * t1 + c2 * t2)
        Lf = fixed.get(s)
        if Lf is not None:
            W[s] = _mm9(Wp, Lf)
            continue
        if C is not None:
            a0, a1, a2, b0, b1, b2, c0, c1, c2 = _mm9(Wp, C)
        for ax, c, k in rot:
            if c >= 0 and q is not None:
                ang = q[c]
                if axes is not None:
                    a = (a0, a1, a2) if ax == 0 else (b0, b1, b2) if ax == 1 else (c0, c1, c2)
                    axes.append((c, s, a, pivot))
            else:
                ang = th[k]
            cs, sn = cos(ang), sin(ang)
            if ax == 0:
                b0, b1, b2, c0, c1, c2 = (b0 * cs + c0 * sn, b1 * cs + c1 * sn, b2 * cs + c2 * sn,
                                          c0 * cs - b0 * sn, c1 * cs - b1 * sn, c2 * cs - b2 * sn)
            elif ax == 1:
                c0, c1, c2, a0, a1, a2 = (c0 * cs + a0 * sn, c1 * cs + a1 * sn, c2 * cs + a2 * sn,
                                          a0 * cs - c0 * sn, a1 * cs - c1 * sn, a2 * cs - c2 * sn)
            else:
                a0, a1, a2, b0, b1, b2 = (a0 * cs + b0 * sn, a1 * cs + b1 * sn, a2 * cs + b2 * sn,
                                          b0 * cs - a0 * sn, b1 * cs - a1 * sn, b2 * cs - a2 * sn)
        G: Mat9 = (a0, a1, a2, b0, b1, b2, c0, c1, c2)
        W[s] = G if Cinv is None else _mm9(G, Cinv)


def _cross_into(J: Sequence[list[float]], col: int, u: Vec3, x: Vec3, p: Vec3) -> None:
    """``J[0..2][col] = u × (x − p)``: the column of a rotation DOF, on floats (or on arrays)."""
    u0, u1, u2 = u
    r0, r1, r2 = x[0] - p[0], x[1] - p[1], x[2] - p[2]  # lever arm x − p_i
    J[0][col] = u1 * r2 - u2 * r1
    J[1][col] = u2 * r0 - u0 * r2
    J[2][col] = u0 * r1 - u1 * r0


class ChainKinematics:
    """FK of the effectors and the analytic Jacobian as functions of the chain DOF ``q`` only.

    Built once for a chain and a base pose (the DOF outside the chain stay as in ``theta``); then

    * :meth:`point_rows` / :meth:`point_jacobian` give, for one ``q``, the effector points and the
      Jacobian on plain floats: the fast path of :func:`ikteach.solve`;
    * :meth:`evaluate` / :meth:`evaluate_many` give effector points ``x`` ``(…, n_eff, 3)`` and
      ``J`` ``(…, 3·n_eff, n_dof)`` for a batch of ``q`` ``(…, n_dof)``: the same float lines, run
      on arrays with one element per pose;
    * :meth:`frames` gives the axes ``a_k`` and pivots ``p_i`` themselves (for CCD and FABRIK;
      :attr:`parent_step` and :attr:`effector_steps` say how the steps of ``P`` hang together).

    Only the bones between the root and the effectors are visited, and bones above the first
    chain DOF (whose pose cannot change) are computed once, here.
    """

    def __init__(self, chain: Chain, theta: ArrayLike) -> None:
        theta = np.array(theta, dtype=float)
        self.chain = chain
        self.theta = theta
        self._prog = prog = _program(chain)
        self.n_dof = chain.n_dof
        self.n_eff = len(prog.eff_v)
        self.drives_of = prog.drives_of
        self.parent_step: list[int] = [op[1] for op in prog.ops]  # per step, the parent's step (-1: none)
        self.effector_steps: list[int] = [e[0] for e in prog.eff_v]  # per effector, its bone's step
        self._th: list[float] = theta.tolist()
        sk = chain.skeleton
        self._fixed = {s: _to9(local_rotation(sk, prog.bone[s], theta)) if prog.ops[s][6] else _I9  # [6]: rotations
                       for s in prog.fixed_rot}
        n = len(prog.ops)
        W: list[Mat9] = [_I9] * (n + 1)  # index -1 (the root's parent): identity and origin
        P: list[Vec3] = [_ZERO] * (n + 1)
        _run([prog.ops[s] for s in prog.constant], self._fixed, W, P, None, self._th, None, None)
        self._W0, self._P0 = W, P
        self._constant = set(prog.constant)
        self._moving_ops = [prog.ops[s] for s in prog.moving]
        self._pivots: dict[str, NDArray[np.float64]] = {}

    @classmethod
    def for_pose(cls, chain: Chain, theta: NDArray[np.float64]) -> ChainKinematics:
        """``ChainKinematics(chain, theta)``, reused from the last call on this chain while the DOF
        *outside* the chain keep their values (the only part of ``theta`` the constant frames
        depend on; the chain's own DOF are always passed as ``q``). Saves a few microseconds per
        :func:`ikteach.solve` when the same chain is solved again and again."""
        key = np.asarray(theta, dtype=float)[_program(chain).outside].tobytes()
        cached = chain.__dict__.get("_kin_cache")
        if isinstance(cached, tuple) and cached[0] == key and isinstance(cached[1], ChainKinematics):
            return cached[1]
        kin = cls(chain, theta)
        chain.__dict__["_kin_cache"] = (key, kin)
        return kin

    def full_theta(self, q: ArrayLike) -> NDArray[np.float64]:
        """``theta`` with the chain DOF replaced by ``q`` (``(…, sk.n_dof)``)."""
        qa = np.asarray(q, dtype=float)
        if qa.ndim == 1:  # one pose: the common case, a plain copy
            th = self.theta.copy()
        else:
            th = np.broadcast_to(self.theta, qa.shape[:-1] + self.theta.shape).copy()
        th[..., self.chain.dof] = qa
        return th

    # -- one pose, plain floats ---------------------------------------------------------------
    def frames(self, q: ChainQ, jac: bool = True
               ) -> tuple[list[Vec3], list[RotAxis], list[TransAxis], list[Vec3]]:
        """Floats for one ``q``: effector points ``xs``, rotation axes ``[(column, step, a, p)]``
        (``p``: the pivot of the DOF's bone), translation axes ``[(column, step, a)]`` and the
        pivots ``P`` (``P[step]`` is that bone's start)."""
        qs: list[float] = q.tolist() if isinstance(q, np.ndarray) else list(q)
        W = list(self._W0)
        P = list(self._P0)
        axes: list[RotAxis] | None = [] if jac else None
        taxes: list[TransAxis] | None = [] if jac else None
        _run(self._moving_ops, self._fixed, W, P, qs, self._th, axes, taxes)
        xs = []
        for s, v0, v1, v2 in self._prog.eff_v:
            a0, a1, a2, b0, b1, b2, c0, c1, c2 = W[s]
            p0, p1, p2 = P[s]
            xs.append((p0 + a0 * v0 + b0 * v1 + c0 * v2, p1 + a1 * v0 + b1 * v1 + c1 * v2,
                       p2 + a2 * v0 + b2 * v1 + c2 * v2))
        return xs, axes or [], taxes or [], P

    def point_rows(self, q: ChainQ, jac: bool = True) -> tuple[list[float], list[list[float]] | None]:
        """The fast path of :func:`ikteach.solve`: for one ``q``, on Python floats,

        * ``x``: the effector points, flattened to ``3·n_eff`` floats ``(x_0, y_0, z_0, x_1, …)``;
        * ``J``: the ``3·n_eff`` rows of the Jacobian (lists of ``n_dof`` floats), or ``None``,

        with column ``k`` of effector ``l`` equal to ``a_k × (x_l − p_i)`` for a rotation DOF of a
        bone ``i`` that drives ``l`` (zero otherwise) and ``W_p e_k`` for a translation DOF.
        """
        xs, axes, taxes, _ = self.frames(q, jac)
        if len(xs) == 1 and not taxes:  # the common case, one effector and rotations only: inlined
            (x0, x1, x2), = xs
            if not jac:
                return [x0, x1, x2], None
            J0, J1, J2 = [0.0] * self.n_dof, [0.0] * self.n_dof, [0.0] * self.n_dof
            for col, _, (u0, u1, u2), (p0, p1, p2) in axes:
                r0, r1, r2 = x0 - p0, x1 - p1, x2 - p2     # lever arm x − p_i
                J0[col] = u1 * r2 - u2 * r1                # a × r
                J1[col] = u2 * r0 - u0 * r2
                J2[col] = u0 * r1 - u1 * r0
            return [x0, x1, x2], [J0, J1, J2]
        x = [v for point in xs for v in point]
        if not jac:
            return x, None
        rows = [[0.0] * self.n_dof for _ in range(3 * self.n_eff)]
        drives = self._prog.drives_of
        for l, x_l in enumerate(xs):
            J_l = rows[3 * l:3 * l + 3]
            for col, s, u, p in axes:
                if l in drives[s]:
                    _cross_into(J_l, col, u, x_l, p)
            for col, s, u in taxes:
                if l in drives[s]:
                    J_l[0][col], J_l[1][col], J_l[2][col] = u
        return x, rows

    def point_jacobian(self, q: ChainQ, jac: bool = True
                       ) -> tuple[NDArray[np.float64], NDArray[np.float64] | None]:
        """``x`` ``(n_eff, 3)`` and ``J`` ``(3·n_eff, n_dof)`` (or ``None``) for one ``q`` ``(n_dof,)``.

        The same numbers as :meth:`evaluate`, computed on floats by :meth:`point_rows`.
        """
        x, rows = self.point_rows(q, jac)
        return np.array(x).reshape(self.n_eff, 3), None if rows is None else np.array(rows)

    def pivot(self, bone: str) -> NDArray[np.float64]:
        """World position of ``bone``'s pivot (its start) at the base pose (chain DOF as in ``theta``)."""
        p = self._pivots.get(bone)
        if p is None:
            p = self._pivots[bone] = self._pivot(bone)
        return p.copy()

    def _pivot(self, bone: str) -> NDArray[np.float64]:
        s = self._prog.step_of[self.chain.skeleton.index(bone)]
        op = self._prog.ops[s]
        parent = op[1]
        if s in self._constant:
            return np.array(self._P0[s])
        if parent in self._constant or parent < 0:
            # start = start_p + W_p (t + τ) with the chain DOF of the base pose: no need to run the chain
            return np.array(_start(op, self._W0[parent], self._P0[parent], self._th))
        return np.array(self.frames(self.theta[self.chain.dof], jac=False)[3][s])

    # -- batches of poses ------------------------------------------------------------------------
    def evaluate_many(self, Q: ArrayLike, jac: bool = True) -> tuple[NDArray[np.float64], NDArray[np.float64] | None]:
        """:meth:`evaluate` for a 2-D batch ``Q`` ``(N, n_dof)``: the float lines of
        :meth:`frames` run on length-``N`` arrays (one NumPy call per scalar operation, whatever
        ``N``)."""
        Qa = np.asarray(Q, dtype=float)
        N = Qa.shape[0]
        # each "float" below is a length-N array: the arithmetic of _run is elementwise
        qs = cast(list[float], list(np.ascontiguousarray(Qa.T)))
        W = list(self._W0)
        P = list(self._P0)
        axes: list[RotAxis] | None = [] if jac else None
        taxes: list[TransAxis] | None = [] if jac else None
        _run(self._moving_ops, self._fixed, W, P, qs, self._th, axes, taxes, np.cos, np.sin)
        x = np.empty((N, self.n_eff, 3))
        for l, (s, v0, v1, v2) in enumerate(self._prog.eff_v):
            a0, a1, a2, b0, b1, b2, c0, c1, c2 = W[s]
            p0, p1, p2 = P[s]
            x[:, l, 0] = p0 + a0 * v0 + b0 * v1 + c0 * v2
            x[:, l, 1] = p1 + a1 * v0 + b1 * v1 + c1 * v2
            x[:, l, 2] = p2 + a2 * v0 + b2 * v1 + c2 * v2
        if axes is None or taxes is None:
            return x, None
        J = np.zeros((3 * self.n_eff, self.n_dof, N))
        drives = self._prog.drives_of
        for l in range(self.n_eff):
            J_l = cast(list[list[float]], J[3 * l:3 * l + 3])  # rows of length-N arrays
            x_l = cast(Vec3, (x[:, l, 0], x[:, l, 1], x[:, l, 2]))
            for col, s, u, p in axes:
                if l in drives[s]:
                    _cross_into(J_l, col, u, x_l, p)
            for col, s, u in taxes:
                if l in drives[s]:
                    J_l[0][col], J_l[1][col], J_l[2][col] = u
        return x, np.ascontiguousarray(np.moveaxis(J, -1, 0))

    def evaluate(self, q: ArrayLike, jac: bool = True) -> tuple[NDArray[np.float64], NDArray[np.float64] | None]:
        """Effector points ``x`` ``(…, n_eff, 3)`` and, if ``jac``, ``J`` ``(…, 3·n_eff, n_dof)``
        for any batch of ``q`` ``(…, n_dof)`` (:meth:`evaluate_many` on the flattened batch)."""
        qa = np.asarray(q, dtype=float)
        lead = qa.shape[:-1]
        x, J = self.evaluate_many(qa.reshape(-1, self.n_dof), jac)
        x = x.reshape(lead + x.shape[1:])
        return x, None if J is None else J.reshape(lead + J.shape[1:])


# -- compiling a chain into a program ------------------------------------------------------------

def _bones_to_visit(sk: Skeleton, effectors: Sequence[int]) -> list[int]:
    """The effectors and all their ancestors, in topological (= index) order."""
    need: set[int] = set()
    for i in effectors:
        while i >= 0 and i not in need:
            need.add(i)
            i = int(sk.parent[i])
    return sorted(need)


def _dofs(axes: NDArray[np.intp], idx: NDArray[np.intp], col: dict[int, int]) -> tuple[_Dof, ...]:
    return tuple((int(ax), col.get(int(k), -1), int(k)) for ax, k in zip(axes, idx, strict=True))


def _op(sk: Skeleton, b: int, step: int, parent: int, col: dict[int, int]) -> _Op:
    identity = np.array_equal(sk.C[b], np.eye(3))
    return (step, parent, _vec3(sk.offset[b]), _dofs(sk.trans_axes[b], sk.trans_idx[b], col),
            None if identity else _to9(sk.C[b]), None if identity else _to9(sk.Cinv[b]),
            _dofs(sk.rot_axes[b], sk.rot_idx[b], col))


def _moving(ops: Sequence[_Op]) -> list[int]:
    """The steps whose pose a chain DOF changes: one of the bone's own DOF, or its parent's pose."""
    moving: set[int] = set()
    for s, parent, _, trans, _, _, rot in ops:
        if any(c >= 0 for _, c, _ in rot + trans) or parent in moving:
            moving.add(s)
    return sorted(moving)


def _compile(chain: Chain) -> _Program:
    sk = chain.skeleton
    col = {int(k): j for j, k in enumerate(chain.dof)}
    eff = [sk.index(b) for b in chain.effectors]
    order = _bones_to_visit(sk, eff)
    step_of = {b: s for s, b in enumerate(order)}
    ops = [_op(sk, b, s, step_of.get(int(sk.parent[b]), -1), col) for s, b in enumerate(order)]
    fixed_rot = [s for s, _, _, _, _, _, rot in ops if all(c < 0 for _, c, _ in rot)]
    moving = _moving(ops)
    constant = sorted(set(range(len(ops))) - set(moving))
    ancestors = [set(sk.ancestors(sk.names[e])) for e in eff]
    drives_of = [{l for l, anc in enumerate(ancestors) if sk.names[b] in anc} for b in order]
    eff_v = [(step_of[e], *_vec3(sk.vector[e])) for e in eff]
    outside = np.setdiff1d(np.arange(sk.n_dof), chain.dof).astype(np.intp)
    return _Program(ops, order, fixed_rot, constant, moving, drives_of, eff_v, step_of, outside)


def _program(chain: Chain) -> _Program:
    """The pose-independent structure of a chain's kinematics (compiled once, kept on the chain)."""
    cached = chain.__dict__.get("_kin_program")
    if isinstance(cached, _Program):
        return cached
    prog = chain.__dict__["_kin_program"] = _compile(chain)
    return prog
