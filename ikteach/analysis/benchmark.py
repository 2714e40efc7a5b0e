"""A benchmark table: each method's success rate, iterations and time per solve on the same targets.

One :class:`BenchmarkRow` per method (success %, mean iterations, wall time per solve, how far the
solutions lie from the start pose), in the spirit of Haviland & Corke (2023), Table 1. The damped
methods that :func:`ikteach.solve_batch` vectorises run through it (same stop rules as
:func:`ikteach.solve`); the others loop over :func:`ikteach.solve`.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..ik.batch import BatchResult, solve_batch
from ..ik.registry import REGISTRY
from ..ik.result import IKResult
from ..ik.solve import solve
from ..kinematics.chain import Chain
from ..kinematics.fk import forward_kinematics
from ..model.skeleton import Pose, Skeleton, theta_of

Array = NDArray[np.float64]


@dataclass(frozen=True)
class BenchmarkRow:
    """One method's line of the table: ``n`` targets, success rate (percent), mean iterations over
    all solves, mean iterations of the successful ones, and wall time per solve (seconds); and how
    far the successful solves went from the start pose (:func:`distance_from_start`): the mean
    ``|Δθ|`` over the chain's rotation DOF (radians) and the mean joint displacement (skeleton
    length units); NaN when no solve succeeded."""

    method: str
    n: int
    success_pct: float
    mean_iterations: float
    mean_iterations_success: float
    seconds_per_solve: float
    mean_dtheta: float = float("nan")
    mean_displacement: float = float("nan")

    def as_tuple(self) -> tuple[str, int, float, float, float]:
        return (self.method, self.n, self.success_pct, self.mean_iterations, self.seconds_per_solve * 1e3)


def _run(sk: Skeleton, pose: Pose | ArrayLike, chain: Chain, T: Array, method: str, batch: bool,
         kw: dict[str, object]) -> tuple[NDArray[np.bool_], Array, Array]:
    """Success flags, iteration counts and the solved chain DOF ``(n, n_dof)`` of ``method`` on the
    targets ``T``."""
    if batch:
        many: Callable[..., BatchResult] = solve_batch  # kw go to solve_batch unchanged (it checks them)
        br = many(sk, pose, T, chain=chain, method=method, **kw)
        return np.asarray(br.success, dtype=bool), np.asarray(br.iterations, dtype=float), np.asarray(br.theta)
    one: Callable[..., IKResult] = solve
    rs = [one(sk, pose, t, chain=chain, method=method, **kw) for t in T]
    Q = np.array([r.theta[chain.dof] for r in rs]).reshape(len(rs), chain.n_dof)
    return np.array([r.success for r in rs], dtype=bool), np.array([r.iterations for r in rs], dtype=float), Q


def distance_from_start(sk: Skeleton, pose: Pose | ArrayLike, chain: Chain, Q: ArrayLike) -> tuple[Array, Array]:
    """How far each solved pose lies from the start pose ``pose``, for the chain DOF ``Q``
    ``(N, n_dof)`` put into it: ``|Δθ| = |wrap(q − q_0)|`` over the chain's rotation DOF (radians;
    ``wrap`` takes each difference into ``[−π, π)``, since an Euler angle turned by a full turn gives
    the same pose, and CCD's and FABRIK's exact per-axis turns can wind a joint round), and
    the joint displacement ``(1/B) Σ_b |x_b(q) − x_b(q_0)|``, the mean over the chain's ``B`` bones of
    how far each bone's end point moved (skeleton length units). Two measures of the "naturalness"
    the IK literature compares methods by (e.g. Aristidou & Lasenby 2011, §5): a solve that keeps
    closer to where it started changes the pose less."""
    theta0 = np.asarray(theta_of(sk, pose, what="start pose"), dtype=float)
    Qa = np.asarray(Q, dtype=float).reshape(-1, chain.n_dof)
    rot = sk.dof_is_rot[chain.dof]
    d = (Qa - theta0[chain.dof])[:, rot]
    dtheta = np.linalg.norm((d + np.pi) % (2 * np.pi) - np.pi, axis=1)
    frames = np.repeat(theta0[None, :], len(Qa), axis=0)
    frames[:, chain.dof] = Qa
    fk, fk0 = forward_kinematics(sk, frames), forward_kinematics(sk, theta0)
    moved = [np.linalg.norm(fk.end_of(b) - fk0.end_of(b), axis=-1) for b in chain.bones]
    return dtheta, np.mean(moved, axis=0) if len(Qa) else np.zeros(0)


def benchmark(sk: Skeleton, pose: Pose | ArrayLike, chain: Chain, targets: ArrayLike,
              methods: Sequence[str], *, sample: dict[str, int] | None = None, use_batch: bool = True,
              params: dict[str, dict[str, object]] | None = None, **solve_kw: object) -> list[BenchmarkRow]:
    """Solve ``targets`` ``(N, 3)`` from ``pose`` with each method and summarise.

    ``sample``: method → how many of the targets to use (the first ones) for slow methods; the
    row's ``n`` says how many were solved. Methods that :func:`ikteach.solve_batch` vectorises
    (the damped ones: ``lm``, ``lm_chan``, ``dls``) use it when ``use_batch``; the others loop over :func:`solve`.
    Solver parameters (``lam``, ``wbar``, …) that only some methods take go in ``params``:
    method → dict. Time per solve is wall time divided by the number of targets (it does not
    include :func:`distance_from_start`, computed afterwards for the successful solves).
    """
    T = np.asarray(targets, dtype=float)
    rows = []
    for m in methods:
        n = min(len(T), (sample or {}).get(m, len(T)))
        t0 = time.perf_counter()
        succ, iters, Q = _run(sk, pose, chain, T[:n], m, use_batch and REGISTRY[m].damped,
                              {**solve_kw, **(params or {}).get(m, {})})
        dt = time.perf_counter() - t0
        dth, disp = distance_from_start(sk, pose, chain, Q[succ])
        nan = float("nan")
        rows.append(BenchmarkRow(m, n, 100.0 * float(succ.mean()), float(iters.mean()),
                                 float(iters[succ].mean()) if succ.any() else nan, dt / max(n, 1),
                                 float(dth.mean()) if succ.any() else nan, float(disp.mean()) if succ.any() else nan))
    return rows
