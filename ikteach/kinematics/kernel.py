"""The fast float kernel behind the solvers: FK of a chain's effectors and its Jacobian as
functions of the chain DOF ``q`` only (private; :mod:`ikteach.kinematics.jacobian` is the
readable reference, and the tests pin this kernel to it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..model.rotation import axis_rotation
from ..model.skeleton import Skeleton
from .chain import Chain


@dataclass(frozen=True)
class _Step:
    bone: int          # topological index
    parent: int        # index into the step list, -1 for the root
    offset: NDArray[np.float64]
    vector: NDArray[np.float64]
    C: NDArray[np.float64]
    Cinv: NDArray[np.float64]
    L_fixed: NDArray[np.float64] | None   # local rotation when no rotational DOF of this bone moves
    rot: tuple[tuple[int, int, int], ...]  # (axis, q column or -1, theta index) in matrix order
    trans: tuple[tuple[int, int, int], ...]  # (axis, q column or -1, theta index)
    drives: NDArray[np.bool_]              # (n_effectors,) is this bone an ancestor-or-self of effector l


class ChainKinematics:
    """FK of the effectors and the analytic Jacobian as functions of the chain DOF ``q`` only.

    Built once for a chain and a base pose (the DOF outside the chain stay as in ``theta``); then

    * :meth:`evaluate` gives effector points ``x`` ``(…, n_eff, 3)`` and ``J`` ``(…, 3·n_eff, n_dof)``
      for any batch of ``q`` ``(…, n_dof)`` (array code, one pass over the bones);
    * :meth:`point_rows` / :meth:`point_jacobian` do the same for one ``q`` in plain float
      arithmetic, the fast path of :func:`ikteach.solve` (for chains of a few bones, NumPy's
      per-call overhead of about a microsecond costs more than the 3×3 arithmetic itself).

    Only the bones between the root and the effectors are visited, and bones above the first
    chain DOF (whose pose cannot change) are computed once, here.
    """

    def __init__(self, chain: Chain, theta: ArrayLike) -> None:
        theta = np.array(theta, dtype=float)
        self.chain = chain
        self.theta = theta
        prog = _program(chain)
        self.steps: list[_Step] = prog.steps
        self.eff_steps = prog.eff_steps
        self.n_dof = chain.n_dof
        self.n_eff = len(prog.eff_steps)
        self._prog = prog
        # the constant part: local rotations of bones whose rotation does not move, and the world
        # frames of the bones above every chain DOF (W, P fixed for the whole solve)
        sk = chain.skeleton
        self.step_of = prog.step_of
        self._th = theta.tolist()
        L0 = {}
        fixed = dict(prog.static_rot)  # bones without rotational DOF: L = C C⁻¹ = I
        for s in prog.fixed_rot:
            if s in fixed:
                L0[s] = np.eye(3)
                continue
            L0[s] = _local_rotation(sk, self.steps[s].bone, theta)
            fixed[s] = _to9(L0[s])
        self._L0 = L0
        self._fixed = fixed
        n = len(self.steps)
        W: list = [None] * n + [_I9]   # index -1 (the root's parent): identity, origin
        P: list = [None] * n + [_ZERO]
        _run([prog.ops[s] for s in prog.constant], self._fixed, W, P, None, self._th, None, None)
        self._W0, self._P0 = W, P
        self._moving_ops = [prog.ops[s] for s in prog.moving]
        self._pivots: dict[str, NDArray[np.float64]] = {}

    @classmethod
    def for_pose(cls, chain: Chain, theta: NDArray[np.float64]) -> ChainKinematics:
        """``ChainKinematics(chain, theta)``, reused from the last call on this chain while the DOF
        *outside* the chain keep their values (the only part of ``theta`` the constant frames
        depend on; the chain's own DOF are always passed as ``q``). Saves a few microseconds per
        :func:`ikteach.solve` when the same chain is solved again and again."""
        key = theta[_program(chain).outside].tobytes()
        cached = getattr(chain, "_kin_cache", None)
        if cached is not None and cached[0] == key:
            return cached[1]
        kin = cls(chain, theta)
        chain._kin_cache = (key, kin)  # type: ignore[attr-defined]
        return kin

    def full_theta(self, q: ArrayLike) -> NDArray[np.float64]:
        """``theta`` with the chain DOF replaced by ``q`` (``(…, sk.n_dof)``)."""
        q = np.asarray(q, dtype=float)
        if q.ndim == 1:
            th = self.theta.copy()
        else:
            th = np.broadcast_to(self.theta, q.shape[:-1] + self.theta.shape).copy()
        th[..., self.chain.dof] = q
        return th

    # -- one pose, plain floats ---------------------------------------------------------------
    def frames(self, q: ArrayLike, jac: bool = True) -> tuple[list, list, list, dict]:
        """Floats for one ``q``: effector points ``xs``, rotation ``axes`` ``[(column, step, a, p)]``
        (``p``: the pivot of the DOF's bone), translation axes ``[(column, step, a)]`` and the
        pivots ``P`` (``{step: start}``).

        ``W = W_p C R(o_0) R(o_1) R(o_2) C⁻¹``: multiplying by an elementary rotation about axis
        ``k`` mixes only the two other columns, and each axis ``a`` is read off as a column on the
        way (DESIGN.md §2).
        """
        qs = q.tolist() if isinstance(q, np.ndarray) else list(q)  # type: ignore[call-overload]
        W = list(self._W0)
        P = list(self._P0)
        axes: list | None = [] if jac else None
        taxes: list | None = [] if jac else None
        _run(self._moving_ops, self._fixed, W, P, qs, self._th, axes, taxes)
        xs = []
        for s, v0, v1, v2 in self._prog.eff_v:
            a0, a1, a2, b0, b1, b2, c0, c1, c2 = W[s]
            p0, p1, p2 = P[s]
            xs.append((p0 + a0 * v0 + b0 * v1 + c0 * v2, p1 + a1 * v0 + b1 * v1 + c1 * v2,
                       p2 + a2 * v0 + b2 * v1 + c2 * v2))
        return xs, axes or [], taxes or [], P

    def point_rows(self, q: ArrayLike, jac: bool = True) -> tuple[list[float], list[list[float]] | None]:
        """The fast path of :func:`ikteach.solve`: for one ``q``, on Python floats,

        * ``x``: the effector points, flattened to ``3·n_eff`` floats ``(x_0, y_0, z_0, x_1, …)``;
        * ``J``: the ``3·n_eff`` rows of the Jacobian (lists of ``n_dof`` floats), or ``None``,

        with column ``k`` of effector ``l`` equal to ``a_k × (x_l − p_i)`` for a rotation DOF of a
        bone ``i`` that drives ``l`` (zero otherwise) and ``W_p e_k`` for a translation DOF.
        One pass over the bones (:meth:`frames`) gives every axis ``a_k`` and pivot ``p_i``; one
        pass over the DOF writes the columns.
        """
        xs, axes, taxes, _ = self.frames(q, jac)
        if len(xs) == 1 and not taxes:  # the common case, one effector and rotations only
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
        for l, (x0, x1, x2) in enumerate(xs):
            J0, J1, J2 = rows[3 * l], rows[3 * l + 1], rows[3 * l + 2]
            for col, s, (u0, u1, u2), (p0, p1, p2) in axes:
                if l in drives[s]:
                    r0, r1, r2 = x0 - p0, x1 - p1, x2 - p2
                    J0[col] = u1 * r2 - u2 * r1
                    J1[col] = u2 * r0 - u0 * r2
                    J2[col] = u0 * r1 - u1 * r0
            for col, s, (u0, u1, u2) in taxes:
                if l in drives[s]:
                    J0[col], J1[col], J2[col] = u0, u1, u2
        return x, rows

    def point_jacobian(self, q: ArrayLike, jac: bool = True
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
        s = self.step_of[self.chain.skeleton.index(bone)]
        if self._P0[s] is not None:
            return np.array(self._P0[s])
        _, parent, off, trans, *_ = self._prog.ops[s]
        if self._P0[parent] is not None and not any(c >= 0 for _, c, _ in trans):
            # start = start_p + W_p (t + τ), all constant: no need to run the chain
            Wp = np.array(self._W0[parent]).reshape(3, 3).T
            t = np.array(off)
            for ax, _, k in trans:
                t[ax] += self.theta[k]
            return np.array(self._P0[parent]) + Wp @ t
        return np.array(self.frames(self.theta[self.chain.dof], jac=False)[3][s])

    def evaluate_many(self, Q: ArrayLike, jac: bool = True) -> tuple[NDArray[np.float64], NDArray[np.float64] | None]:
        """:meth:`evaluate` for a 2-D batch ``Q`` ``(N, n_dof)``: the float lines of
        :meth:`frames` run on length-``N`` arrays (one NumPy call per scalar operation, whatever
        ``N``), faster than the 3×3-matrix form for large ``N``."""
        Q = np.asarray(Q, dtype=float)
        N = Q.shape[0]
        qs = list(np.ascontiguousarray(Q.T))
        W = list(self._W0)
        P = list(self._P0)
        axes: list | None = [] if jac else None
        taxes: list | None = [] if jac else None
        _run(self._moving_ops, self._fixed, W, P, qs, self._th, axes, taxes, np.cos, np.sin)
        x = np.empty((N, self.n_eff, 3))
        for l, (s, v0, v1, v2) in enumerate(self._prog.eff_v):
            a0, a1, a2, b0, b1, b2, c0, c1, c2 = W[s]
            p0, p1, p2 = P[s]
            x[:, l, 0] = p0 + a0 * v0 + b0 * v1 + c0 * v2
            x[:, l, 1] = p1 + a1 * v0 + b1 * v1 + c1 * v2
            x[:, l, 2] = p2 + a2 * v0 + b2 * v1 + c2 * v2
        if not jac:
            return x, None
        J = np.zeros((N, 3 * self.n_eff, self.n_dof))
        drives = self._prog.drives_of
        for l in range(self.n_eff):
            x0, x1, x2 = x[:, l, 0], x[:, l, 1], x[:, l, 2]
            for col, s, (u0, u1, u2), (p0, p1, p2) in axes:  # type: ignore[union-attr]
                if l in drives[s]:
                    r0, r1, r2 = x0 - p0, x1 - p1, x2 - p2
                    J[:, 3 * l, col] = u1 * r2 - u2 * r1
                    J[:, 3 * l + 1, col] = u2 * r0 - u0 * r2
                    J[:, 3 * l + 2, col] = u0 * r1 - u1 * r0
            for col, s, (u0, u1, u2) in taxes:  # type: ignore[union-attr]
                if l in drives[s]:
                    J[:, 3 * l, col], J[:, 3 * l + 1, col], J[:, 3 * l + 2, col] = u0, u1, u2
        return x, J

    # -- any batch of poses, array code ----------------------------------------------------------
    def evaluate(self, q: ArrayLike, jac: bool = True) -> tuple[NDArray[np.float64], NDArray[np.float64] | None]:
        """Effector points ``x`` ``(…, n_eff, 3)`` and, if ``jac``, ``J`` ``(…, 3·n_eff, n_dof)``.

        The 3×3-matrix form of the equations (``G ← G · R_k``); a 2-D batch goes to
        :meth:`evaluate_many` (same numbers, fewer NumPy calls)."""
        q = np.asarray(q, dtype=float)
        if q.ndim == 2 and q.shape[0] > 1:
            return self.evaluate_many(q, jac)
        lead = q.shape[:-1]
        eye = np.eye(3)
        Ws: list[NDArray[np.float64]] = []
        Ps: list[NDArray[np.float64]] = []
        axes: list[tuple[int, int, NDArray[np.float64]]] = []   # (step, column, axis (…,3))
        taxes: list[tuple[int, int, NDArray[np.float64]]] = []
        for s, st in enumerate(self.steps):
            Wp = Ws[st.parent] if st.parent >= 0 else np.broadcast_to(eye, lead + (3, 3))
            Pp = Ps[st.parent] if st.parent >= 0 else np.zeros(lead + (3,))
            t = np.broadcast_to(st.offset, lead + (3,)).copy()
            for ax, c, k in st.trans:
                t[..., ax] += q[..., c] if c >= 0 else self.theta[k]
                if c >= 0 and jac:
                    taxes.append((s, c, Wp[..., :, ax]))
            P = Pp + np.einsum("...ij,...j->...i", Wp, t)
            if s in self._L0:
                W = Wp @ self._L0[s]
            else:
                G = Wp @ st.C
                for ax, c, k in st.rot:
                    ang = q[..., c] if c >= 0 else np.broadcast_to(self.theta[k], lead)
                    if c >= 0 and jac:
                        axes.append((s, c, G[..., :, ax]))
                    G = G @ axis_rotation(ax, ang)
                W = G @ st.Cinv
            Ws.append(W)
            Ps.append(P)
        x = np.stack([Ps[s] + Ws[s] @ self.steps[s].vector for s in self.eff_steps], axis=-2)
        if not jac:
            return x, None
        J = np.zeros(lead + (3 * self.n_eff, self.n_dof))
        for s, c, a in axes:
            st = self.steps[s]
            for l in range(self.n_eff):
                if st.drives[l]:
                    J[..., 3 * l:3 * l + 3, c] = _cross(a, x[..., l, :] - Ps[s])
        for s, c, a in taxes:
            st = self.steps[s]
            for l in range(self.n_eff):
                if st.drives[l]:
                    J[..., 3 * l:3 * l + 3, c] = a
        return x, J


def _cross(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    """``a × b`` over the last axis (cheaper than ``np.cross`` for small arrays)."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def _local_rotation(sk: Skeleton, b: int, theta: NDArray[np.float64]) -> NDArray[np.float64]:
    """``L_b = C_b M_b C_b⁻¹`` for one bone at ``theta``."""
    M = np.eye(3)
    for ax, k in zip(sk.rot_axes[b], sk.rot_idx[b], strict=True):
        M = M @ axis_rotation(int(ax), theta[k])
    return sk.C[b] @ M @ sk.Cinv[b]


def _to9(R: NDArray[np.float64]) -> tuple[float, ...]:
    """A 3×3 matrix as 9 floats, column after column: ``(R00, R10, R20, R01, …)``."""
    return tuple(float(v) for v in np.asarray(R).T.reshape(9))


_I9 = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)
_ZERO = (0.0, 0.0, 0.0)


def _mm9(A: tuple, B: tuple) -> tuple:
    """``A @ B`` for matrices stored as 9 floats column after column (column ``j`` of the
    product is ``A`` times column ``j`` of ``B``)."""
    a0, a1, a2, b0, b1, b2, c0, c1, c2 = A
    x0, y0, z0, x1, y1, z1, x2, y2, z2 = B
    return (a0 * x0 + b0 * y0 + c0 * z0, a1 * x0 + b1 * y0 + c1 * z0, a2 * x0 + b2 * y0 + c2 * z0,
            a0 * x1 + b0 * y1 + c0 * z1, a1 * x1 + b1 * y1 + c1 * z1, a2 * x1 + b2 * y1 + c2 * z1,
            a0 * x2 + b0 * y2 + c0 * z2, a1 * x2 + b1 * y2 + c1 * z2, a2 * x2 + b2 * y2 + c2 * z2)


def _run(ops: list, fixed: dict, W: list, P: list, q: list | None, th: list,
         axes: list | None, taxes: list | None, cos: Any = math.cos, sin: Any = math.sin) -> None:
    """The bones of :meth:`ChainKinematics.frames`, on floats: fill ``W[s]``, ``P[s]``, collect axes.

    ``start = start_p + W_p (t + τ)``; ``W = W_p C R(o_0) … C⁻¹``, where ``G R_x`` changes only
    the columns ``g_y ← c g_y + s g_z``, ``g_z ← c g_z − s g_y`` (and cyclically for ``R_y``,
    ``R_z``); the axis of a DOF is the column ``g_k`` just before its own rotation, recorded in
    ``axes`` as ``(column, step, a, p)`` with the bone's pivot ``p`` (``taxes``: ``(column, step, a)``).
    ``W`` is stored as 9 floats column after column: ``(a0, a1, a2)`` is column x, ``b`` y, ``c`` z;
    index ``-1`` of ``W``/``P`` holds the identity and the origin (the root's parent).
    With ``q`` a list of arrays (one per DOF) and ``cos, sin = np.cos, np.sin`` the same lines
    run over a whole batch of poses at once (:meth:`ChainKinematics.evaluate_many`).
    """
    for s, parent, off, trans, C, Cinv, rot in ops:
        Wp = W[parent]
        a0, a1, a2, b0, b1, b2, c0, c1, c2 = Wp
        p0, p1, p2 = P[parent]
        t0, t1, t2 = off
        if trans:
            t = [t0, t1, t2]
            for ax, c, k in trans:
                if c >= 0 and q is not None:
                    t[ax] += q[c]
                    if taxes is not None:
                        taxes.append((c, s, Wp[3 * ax:3 * ax + 3]))
                else:
                    t[ax] += th[k]
            t0, t1, t2 = t
        P[s] = pivot = (p0 + a0 * t0 + b0 * t1 + c0 * t2, p1 + a1 * t0 + b1 * t1 + c1 * t2,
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
                    axes.append((c, s, (a0, a1, a2) if ax == 0 else (b0, b1, b2) if ax == 1 else (c0, c1, c2),
                                 pivot))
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
        G = (a0, a1, a2, b0, b1, b2, c0, c1, c2)
        W[s] = G if Cinv is None else _mm9(G, Cinv)


@dataclass(frozen=True)
class _Program:
    steps: list[_Step]
    eff_steps: list[int]
    fixed_rot: list[int]      # steps whose rotation no chain DOF moves
    static_rot: dict[int, tuple]  # steps without any rotational DOF (L = I)
    constant: list[int]       # steps whose W and P no chain DOF moves (above the chain)
    moving: list[int]         # the others, in order
    ops: list[tuple]          # per step, the float form used by _run
    drives_of: list[set[int]]  # per step, the effectors it moves
    eff_v: list[tuple]        # per effector (step, v0, v1, v2)
    step_of: dict[int, int]   # bone index -> step
    outside: NDArray[np.intp]  # indices of theta that are not chain DOF


def _program(chain: Chain) -> _Program:
    """The pose-independent structure of a chain's kinematics (cached on the chain)."""
    cached = getattr(chain, "_kin_program", None)
    if cached is not None:
        return cached
    sk = chain.skeleton
    col = {int(k): j for j, k in enumerate(chain.dof)}
    eff = [sk.index(b) for b in chain.effectors]
    need: set[int] = set()
    for i in eff:
        while i >= 0:
            need.add(i)
            i = int(sk.parent[i])
    order = sorted(need)  # topological order = index order
    pos = {b: n for n, b in enumerate(order)}
    anc_sets = [set(sk.ancestors(sk.names[e])) for e in eff]
    steps: list[_Step] = []
    fixed_rot: list[int] = []
    constant: list[int] = []
    moving: list[int] = []
    ops: list[tuple] = []
    for s, b in enumerate(order):
        rot = tuple((int(ax), col.get(int(k), -1), int(k)) for ax, k in zip(sk.rot_axes[b], sk.rot_idx[b], strict=True))
        trans = tuple((int(ax), col.get(int(k), -1), int(k))
                      for ax, k in zip(sk.trans_axes[b], sk.trans_idx[b], strict=True))
        drives = np.array([sk.names[b] in a for a in anc_sets])
        parent = pos.get(int(sk.parent[b]), -1)
        st = _Step(b, parent, sk.offset[b], sk.vector[b], sk.C[b], sk.Cinv[b], None, rot, trans, drives)
        steps.append(st)
        rot_moves = any(c >= 0 for _, c, _ in rot)
        own_moves = rot_moves or any(c >= 0 for _, c, _ in trans)
        if not rot_moves:
            fixed_rot.append(s)
        if own_moves or (parent >= 0 and parent in moving):
            moving.append(s)
        else:
            constant.append(s)
        C = None if np.array_equal(sk.C[b], np.eye(3)) else _to9(sk.C[b])
        Cinv = None if C is None else _to9(sk.Cinv[b])
        ops.append((s, parent, tuple(float(v) for v in sk.offset[b]), trans, C, Cinv, rot))
    static = {s: _I9 for s in fixed_rot if not steps[s].rot}
    eff_steps = [pos[i] for i in eff]
    eff_v = [(s, *(float(v) for v in sk.vector[steps[s].bone])) for s in eff_steps]
    prog = _Program(steps, eff_steps, fixed_rot, static, constant, moving, ops,
                    [{l for l, v in enumerate(st.drives) if v} for st in steps], eff_v, pos,
                    np.setdiff1d(np.arange(sk.n_dof), chain.dof).astype(np.intp))
    chain._kin_program = prog  # type: ignore[attr-defined]
    return prog
