"""A benchmark table: each method's success rate, iterations and time per solve on the same targets.

One :class:`BenchmarkRow` per method (success %, mean iterations, wall time per solve), in the
spirit of Haviland & Corke (2023), Table 1. The damped methods that :func:`ikteach.solve_batch`
vectorises run through it (same stop rules as :func:`ikteach.solve`); the others loop over
:func:`ikteach.solve`.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..ik.batch import BATCH_METHODS, BatchResult, solve_batch
from ..ik.result import IKResult
from ..ik.solve import solve
from ..kinematics.chain import Chain
from ..model.skeleton import Pose, Skeleton

Array = NDArray[np.float64]


@dataclass(frozen=True)
class BenchmarkRow:
    """One method's line of the table: ``n`` targets, success rate (percent), mean iterations over
    all solves, mean iterations of the successful ones, and wall time per solve (seconds)."""

    method: str
    n: int
    success_pct: float
    mean_iterations: float
    mean_iterations_success: float
    seconds_per_solve: float

    def as_tuple(self) -> tuple[str, int, float, float, float]:
        return (self.method, self.n, self.success_pct, self.mean_iterations, self.seconds_per_solve * 1e3)


def _run(sk: Skeleton, pose: Pose | ArrayLike, chain: Chain, T: Array, method: str, batch: bool,
         kw: dict[str, object]) -> tuple[NDArray[np.bool_], Array]:
    """Success flags and iteration counts of ``method`` on the targets ``T``."""
    if batch:
        many: Callable[..., BatchResult] = solve_batch  # kw go to solve_batch unchanged (it checks them)
        br = many(sk, pose, T, chain=chain, method=method, **kw)
        return np.asarray(br.success, dtype=bool), np.asarray(br.iterations, dtype=float)
    one: Callable[..., IKResult] = solve
    rs = [one(sk, pose, t, chain=chain, method=method, **kw) for t in T]
    return np.array([r.success for r in rs], dtype=bool), np.array([r.iterations for r in rs], dtype=float)


def benchmark(sk: Skeleton, pose: Pose | ArrayLike, chain: Chain, targets: ArrayLike,
              methods: Sequence[str], *, sample: dict[str, int] | None = None, use_batch: bool = True,
              params: dict[str, dict[str, object]] | None = None, **solve_kw: object) -> list[BenchmarkRow]:
    """Solve ``targets`` ``(N, 3)`` from ``pose`` with each method and summarise.

    ``sample``: method → how many of the targets to use (the first ones) for slow methods; the
    row's ``n`` says how many were solved. Methods that :func:`ikteach.solve_batch` vectorises
    (``lm``, ``lm_chan``, ``dls``) use it when ``use_batch``; the others loop over :func:`solve`.
    Solver parameters (``lam``, ``wbar``, …) that only some methods take go in ``params``:
    method → dict. Time per solve is wall time divided by the number of targets.
    """
    T = np.asarray(targets, dtype=float)
    rows = []
    for m in methods:
        n = min(len(T), (sample or {}).get(m, len(T)))
        t0 = time.perf_counter()
        succ, iters = _run(sk, pose, chain, T[:n], m, use_batch and m in BATCH_METHODS,
                           {**solve_kw, **(params or {}).get(m, {})})
        dt = time.perf_counter() - t0
        rows.append(BenchmarkRow(m, n, 100.0 * float(succ.mean()), float(iters.mean()),
                                 float(iters[succ].mean()) if succ.any() else float("nan"), dt / max(n, 1)))
    return rows
