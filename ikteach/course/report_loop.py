"""The homework framework's IK loop, run on the report's code (:mod:`ikteach.course.report`).

``inverseKinematics`` of ``HW3/hw3/src/kinematics.cpp`` (repository
``eric070021/2021-Spring-Computer-Animation-and-Special-Effects``, commit ``ac678eb``): for at
most ``maxIterations = 10000`` iterations, forward kinematics; stop when
``(target - end->endPosition).norm() < epsilon`` (``1E-3f``); else build ``J``, take
``dTheta = leastSquareSolver(jacobian, V)`` and add ``step * dTheta`` to ``eulerAngle``. There is
no other stopping rule (no patience, no best-pose bookkeeping): the run ends converged or at the
cap, where it stands.

:func:`report_runs` runs several step sizes of one reading side by side (NumPy on a stack of
poses: one loop over iterations for all of them); :func:`report_loop` runs one.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..kinematics.chain import Chain
from ..kinematics.fk import forward_kinematics
from ..model.rotation import axis_rotation
from ..model.skeleton import Skeleton
from .report import AS_WRITTEN, ReportCode, ReportCodeError, report_columns, report_svd_inverse

__all__ = ["ReportRun", "report_loop", "report_runs"]

Array = NDArray[Any]


@dataclass(frozen=True)
class ReportRun:
    """One run of the loop: ``errors[k] = |t − x(θ_k)|`` (length units), one per FK."""

    code: ReportCode
    step: float
    errors: Array
    theta: Array
    converged: bool

    @property
    def iterations(self) -> int:
        """Updates made: ``len(errors) − 1``."""
        return len(self.errors) - 1

    @property
    def error(self) -> float:
        """The last ``|t − x|``: where the run stands when it ends."""
        return float(self.errors[-1])


def _zyx_columns(ang: Array) -> Array:
    """``Rz(γ) Ry(β) Rx(α)`` for ``ang`` ``(…, 3) = (α, β, γ)``: ``(…, 3, 3)``
    (``posture.rotations``: the framework builds every bone's rotation in this order)."""
    cx, cy, cz = np.cos(ang[..., 0]), np.cos(ang[..., 1]), np.cos(ang[..., 2])
    sx, sy, sz = np.sin(ang[..., 0]), np.sin(ang[..., 1]), np.sin(ang[..., 2])
    R = np.empty(ang.shape[:-1] + (3, 3))
    R[..., 0, 0], R[..., 1, 0], R[..., 2, 0] = cz * cy, sz * cy, -sy
    R[..., 0, 1], R[..., 1, 1], R[..., 2, 1] = cz * sy * sx - sz * cx, sz * sy * sx + cz * cx, cy * sx
    R[..., 0, 2], R[..., 1, 2], R[..., 2, 2] = cz * sy * cx + sz * sx, sz * sy * cx - cz * sx, cy * cx
    return R


class _Batch:
    """The chain's bones for a stack of poses: world frames, the report's ``J`` and end point."""

    def __init__(self, sk: Skeleton, chain: Chain, theta0: Array, code: ReportCode) -> None:
        self.sk, self.chain, self.code = sk, chain, code
        names, _ = report_columns(sk, chain)
        self.bones = [sk.index(b) for b in names]              # end first, as the report
        self.idx = np.full((len(names), 3), -1)
        self.has = np.zeros((len(names), 3))
        for j, i in enumerate(self.bones):
            for ax, k in zip(sk.rot_axes[i], sk.rot_idx[i], strict=True):
                self.idx[j, int(ax)], self.has[j, int(ax)] = int(k), 1.0
        up = sk.ancestors(chain.end)
        zyx = all(list(sk.rot_axes[i]) == sorted(sk.rot_axes[i], reverse=True) for i in self.bones)
        self.path = [self.bones.index(sk.index(b)) for b in reversed(up[: up.index(chain.start) + 1])] \
            if chain.start in up and zyx else None
        self.C = np.stack([sk.C[i] for i in self.bones])
        self.Cinv = np.stack([sk.Cinv[i] for i in self.bones])
        fk0 = forward_kinematics(sk, theta0)
        if self.path is not None:
            top = self.bones[self.path[0]]
            p = sk.parent[top]
            self.W_top = fk0.rotation[p] if p >= 0 else np.eye(3)
            self.s_top = fk0.start[top]

    def frames(self, theta: Array, M: Array) -> tuple[Array, Array, Array]:
        """``W_p`` ``(B, bones, 3, 3)``, start and end ``(B, bones, 3)`` of the report's bones;
        ``M``: their joint rotations (``Rz Ry Rx``, used when the bones form a path)."""
        sk = self.sk
        if self.path is None:
            fk = forward_kinematics(sk, theta)
            par = [sk.parent[i] for i in self.bones]
            Wp = np.stack([fk.rotation[:, p] if p >= 0 else np.broadcast_to(np.eye(3), fk.rotation[:, 0].shape)
                           for p in par], axis=1)
            return Wp, fk.start[:, self.bones], fk.end[:, self.bones]
        B, nb = theta.shape[0], len(self.bones)
        L = self.C @ M @ self.Cinv                                   # C_i M_i C_i⁻¹, every bone
        Wp, S, E = np.empty((B, nb, 3, 3)), np.empty((B, nb, 3)), np.empty((B, nb, 3))
        W_p = np.broadcast_to(self.W_top, (B, 3, 3))
        s = np.broadcast_to(self.s_top, (B, 3))
        for n, j in enumerate(self.path):
            i = self.bones[j]
            if n:
                s = s + W_p @ sk.offset[i]                      # start_i = start_p + W_p t_i
            W = W_p @ L[:, j]                                  # W_i = W_p C_i M_i C_i⁻¹
            Wp[:, j], S[:, j], E[:, j] = W_p, s, s + W @ sk.vector[i]   # end_i = start_i + W_i v_i
            W_p = W
        return Wp, S, E

    def __call__(self, theta: Array) -> tuple[Array, Array]:
        """``(x (B,3), J (B,3,3·bones))`` in float64: the end point and the report's Jacobian."""
        code = self.code
        ang = np.where(self.idx >= 0, theta[:, np.maximum(self.idx, 0)], 0.0)   # (B, bones, 3)
        M = _zyx_columns(ang)                                                  # posture.rotations
        Wp, S, E = self.frames(theta, M)
        e = E[:, 0]                                                            # end->endPosition
        G = Wp @ self.C                                                        # W_p C
        if code.axes == "local":
            A = M
        elif code.axes == "world":
            A = G @ M
        else:
            A = _euler_axes(G, ang)
        r = e[:, None] - S if code.lever == "end" else E - S
        A = A * (self.has / np.linalg.norm(A, axis=-2))[:, :, None, :]  # .normalized(), dof mask
        a0, a1, a2 = A[:, :, 0], A[:, :, 1], A[:, :, 2]              # (B, bones, k)
        r0, r1, r2 = r[:, :, 0, None], r[:, :, 1, None], r[:, :, 2, None]
        J = np.stack([a1 * r2 - a2 * r1, a2 * r0 - a0 * r2, a0 * r1 - a1 * r0], axis=1)  # a × r
        B, nb = theta.shape[0], len(self.bones)
        return e, J.reshape(B, 3, 3 * nb)                            # column 3j + k


def _euler_axes(G: Array, ang: Array) -> Array:
    """The correct axes ``[G Rz Ry e_x, G Rz e_y, G e_z]`` as columns, ``(…, 3, 3)``."""
    Rz, Ry = axis_rotation(2, ang[..., 2]), axis_rotation(1, ang[..., 1])
    GRz = G @ Rz
    return np.stack([(GRz @ Ry)[..., 0], GRz[..., 1], G[..., 2]], axis=-1)


def _check_runs(runs: Sequence[tuple[float, ReportCode]]) -> None:
    if not runs:
        raise ReportCodeError("report_runs needs at least one (step, code)")
    for step, code in runs:
        if not step > 0:
            raise ReportCodeError(f"step={step!r}: expected a positive step")
        if (code.axes, code.lever) != (runs[0][1].axes, runs[0][1].lever):
            raise ReportCodeError("the runs of one report_runs call share axes and lever (one Jacobian)")


class _Runs:
    """The state of side-by-side runs: ``posture.eulerAngle`` of each (in its dtype and unit)."""

    def __init__(self, chain: Chain, th0: Array, runs: Sequence[tuple[float, ReportCode]], max_iter: int) -> None:
        self.dof = chain.dof
        self.step = np.array([s for s, _ in runs], dtype=float)
        self.codes = [c for _, c in runs]
        groups: dict[tuple[Any, ...], list[int]] = {}
        for b, c in enumerate(self.codes):
            groups.setdefault((c.dtype, c.transpose, c.signs, c.tol), []).append(b)
        self.groups = [np.asarray(rows) for rows in groups.values()]
        self.deg = np.array([c.degrees for c in self.codes])
        self.theta = np.tile(th0, (len(runs), 1)) if th0.ndim == 1 else th0.copy()
        state = self.theta[:, chain.dof].copy()
        state[self.deg] = np.degrees(state[self.deg])
        self.state = np.stack([state[b].astype(c.dtype) for b, c in enumerate(self.codes)]).astype(float)
        self.errors = np.full((max_iter + 1, len(runs)), np.nan)
        self.last = np.full(len(runs), max_iter)

    def pose(self, live: Array) -> Array:
        """The live runs' poses in radians (FK's input)."""
        st = self.state[live]
        self.theta[np.ix_(live, self.dof)] = np.where(self.deg[live, None], np.radians(st), st)
        return np.asarray(self.theta[live])

    def update(self, it: int, live: Array, x: Array, J: Array, tgt: Array, col: Array, eps: float,
               final: bool) -> list[int]:
        """Measure every live run, stop those within ``eps``, update the others; the runs that go on."""
        pos = {int(b): n for n, b in enumerate(live)}
        going: list[int] = []
        for rows in self.groups:
            rl = np.array([b for b in rows if int(b) in pos], dtype=np.intp)
            if not len(rl):
                continue
            code = self.codes[int(rl[0])]
            at = [pos[int(b)] for b in rl]
            V = (tgt - x[at]).astype(code.dtype)         # target - end->endPosition
            err = np.linalg.norm(V, axis=-1)
            self.errors[it, rl] = err
            go = (err >= eps) & (not final)              # if (... .norm() < epsilon) break;
            self.last[rl[~go]] = it
            if go.any():
                dt = code.dtype
                dtheta = (report_svd_inverse(J[at][go].astype(dt), code) @ V[go][..., None])[..., 0]
                g = rl[go]                               # eulerAngle += step * dTheta
                self.state[g] = (self.state[g].astype(dt) + self.step[g, None].astype(dt) * dtheta[:, col]
                                 ).astype(dt)
                going += g.tolist()
        return sorted(going)

    def results(self, eps: float) -> list[ReportRun]:
        return [ReportRun(c, float(self.step[b]), self.errors[: self.last[b] + 1, b].copy(), self.theta[b].copy(),
                          bool(self.errors[self.last[b], b] < eps)) for b, c in enumerate(self.codes)]


def report_runs(sk: Skeleton, theta0: Array, target: Array, chain: Chain,
                runs: Sequence[tuple[float, ReportCode]], *, eps: float = 1e-3, max_iter: int = 10000
                ) -> list[ReportRun]:
    """The framework's loop for each ``(step, code)`` in ``runs``, side by side (see the module
    docstring); the codes share ``axes`` and ``lever`` and may differ in the rest.

    ``theta0``: one start pose for all, or one per run (rows that differ in the chain's DOF only:
    the frames above the chain come from the first). Each run holds the chain's angles in its
    ``code.dtype`` (in degrees when ``code.degrees``, converted to radians for FK only); the other
    angles keep ``theta0``'s values. Each stops on its own (``|t − x| < eps``, in its precision)
    or after ``max_iter`` updates."""
    _check_runs(runs)
    th0 = np.asarray(theta0, dtype=float)
    if th0.ndim == 2 and th0.shape[0] != len(runs):
        raise ReportCodeError(f"theta0 has {th0.shape[0]} rows for {len(runs)} runs")
    batch = _Batch(sk, chain, th0 if th0.ndim == 1 else th0[0], runs[0][1])
    _, col = report_columns(sk, chain)
    state = _Runs(chain, th0, runs, max_iter)
    tgt = np.asarray(target, dtype=float)
    live = np.arange(len(runs))
    for it in range(max_iter + 1):
        x, J = batch(state.pose(live))                   # forwardKinematics; jacobian.col(...)
        live = np.array(state.update(it, live, x, J, tgt, col, eps, it == max_iter), dtype=np.intp)
        if not len(live):
            break
    return state.results(eps)


def report_loop(sk: Skeleton, theta0: Array, target: Array, chain: Chain, step: float,
                code: ReportCode = AS_WRITTEN, *, eps: float = 1e-3, max_iter: int = 10000) -> ReportRun:
    """One run of the framework's loop (:func:`report_runs` with one run)."""
    return report_runs(sk, theta0, target, chain, [(step, code)], eps=eps, max_iter=max_iter)[0]
