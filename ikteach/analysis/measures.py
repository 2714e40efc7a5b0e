"""Measuring a chain: conditioning, path tracking, damping sweeps, random targets, benchmark rows.

* ``manipulability(J) = sqrt(det(J Jᵀ)) = σ_1 σ_2 ⋯ σ_m`` (Yoshikawa 1985): the volume of the
  velocity ellipsoid ``{J θ̇ : |θ̇| ≤ 1}``; zero at a singularity. Units: (length/radian)^m.
* ``condition_number(J) = σ_max / σ_min`` (dimensionless, ``inf`` at a singularity): how much
  ``J⁺`` amplifies an error in the worst direction relative to the best one.
* :func:`track` follows a moving target with a fixed number of IK iterations per frame (the
  real-time setting of Buss 2004, §6); :func:`damping_sweep` runs it for several ``λ`` and
  reports the trade-off Buss describes: small ``λ`` tracks closely but jitters near
  singularities, large ``λ`` is smooth but lags.
* :func:`random_reachable_targets` draws seeded random joint angles inside the limits and takes
  their end points, so every target is reachable by construction; :func:`benchmark` solves them
  with each method and returns one :class:`BenchmarkRow` per method (success %, mean iterations,
  time per solve), in the spirit of Haviland & Corke (2023), Table 1.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..ik.result import IKResult
from ..ik.solve import solve
from ..kinematics.chain import Chain
from ..kinematics.jacobian import jacobian
from ..kinematics.kernel import ChainKinematics
from ..model.skeleton import Pose, Skeleton

Array = NDArray[np.float64]

__all__ = [
    "BenchmarkRow", "DampingSweep", "TrackResult", "benchmark", "condition_number", "damping_sweep", "dof_axes",
    "manipulability", "random_reachable_targets", "singular_values", "track", "with_all_rotations",
]


def singular_values(J: ArrayLike) -> Array:
    """The ``min(m, n)`` singular values of ``J``, largest first."""
    return np.linalg.svd(np.asarray(J, dtype=float), compute_uv=False)


def manipulability(J: ArrayLike) -> float:
    """Yoshikawa's measure ``w = sqrt(det(J Jᵀ)) = Π σ_i`` (for a wide ``J``; for a tall one
    ``sqrt(det(Jᵀ J))``). ``0`` exactly at a singularity. For a planar arm pass only the
    ``x``, ``y`` rows (its ``z`` row is zero, so the 3-row ``w`` is always 0)."""
    return float(np.prod(singular_values(J)))


def condition_number(J: ArrayLike) -> float:
    """``σ_max / σ_min`` over the ``min(m, n)`` singular values; ``inf`` when ``σ_min = 0``."""
    s = singular_values(J)
    if s.size == 0 or s[-1] <= 0.0:
        return float("inf")
    return float(s[0] / s[-1])


@dataclass(frozen=True)
class TrackResult:
    """A target followed frame by frame.

    ``theta`` ``(frames, sk.n_dof)`` is the pose after each frame's iterations, ``error``
    ``(frames,)`` the distance ``|t_f − x_f|`` left (length units), ``dtheta`` ``(frames,)`` the
    joint motion ``|q_f − q_{f−1}|`` per frame (radians), ``cond`` and ``manip`` the condition
    number and manipulability of ``J`` at each frame's pose, ``jitter`` the RMS of the second
    difference ``|q_{f+1} − 2 q_f + q_{f−1}|`` (radians per frame², 0 for a steady motion).
    """

    theta: Array
    error: Array
    dtheta: Array
    cond: Array
    manip: Array
    results: tuple[IKResult, ...]

    @property
    def mean_error(self) -> float:
        return float(np.mean(self.error))

    @property
    def jitter(self) -> float:
        chain = self.results[0].chain
        q = self.theta[:, chain.dof]
        if len(q) < 3:
            return 0.0
        acc = q[2:] - 2 * q[1:-1] + q[:-2]
        return float(np.sqrt(np.mean(np.sum(acc * acc, axis=1))))

    @property
    def max_dtheta(self) -> float:
        return float(np.max(self.dtheta)) if self.dtheta.size else 0.0


def track(sk: Skeleton, pose: Pose | ArrayLike, chain: Chain, targets: ArrayLike, *, method: Any = "dls",
          iterations: int = 1, **solve_kw: Any) -> TrackResult:
    """Follow ``targets`` ``(frames, 3)`` (or ``(frames, n_ends, 3)``), warm-starting each frame
    from the last, with at most ``iterations`` IK iterations per frame (``solve_kw`` go to
    :func:`ikteach.solve`, e.g. ``lam=``, ``step=``, ``tol=``)."""
    th = np.array(pose.theta if isinstance(pose, Pose) else pose, dtype=float)
    T = np.asarray(targets, dtype=float)
    solve_kw.setdefault("tol", 1e-12)
    out, errs, dth, cond, manip, res = [], [], [], [], [], []
    prev = th[chain.dof].copy()
    for t in T:
        r = solve(sk, th, t, chain=chain, method=method, max_iter=iterations, record_poses=True, **solve_kw)
        # keep the last iterate (not the best one seen) so the motion is what a real-time loop shows
        assert r.history.poses is not None
        th = np.array(r.history.poses[-1])
        J = jacobian(sk, th, chain)
        out.append(th)
        errs.append(float(r.history.error[-1]))
        dth.append(float(np.linalg.norm(th[chain.dof] - prev)))
        prev = th[chain.dof].copy()
        cond.append(condition_number(J))
        manip.append(manipulability(J))
        res.append(r)
    return TrackResult(np.array(out), np.array(errs), np.array(dth), np.array(cond), np.array(manip), tuple(res))


@dataclass(frozen=True)
class DampingSweep:
    """``lams`` (length units) with the mean tracking error (length units) and the jitter
    (radians per frame²) of :func:`track` at each ``λ``."""

    lams: Array
    mean_error: Array
    jitter: Array
    max_dtheta: Array


def damping_sweep(sk: Skeleton, pose: Pose | ArrayLike, chain: Chain, targets: ArrayLike, lams: Iterable[float], *,
                  method: Any = "dls", iterations: int = 1, **solve_kw: Any) -> DampingSweep:
    """Run :func:`track` along ``targets`` once per damping ``λ`` (Buss 2004, §5: error versus
    jitter)."""
    lam_arr = np.asarray(list(lams), dtype=float)
    me, ji, md = [], [], []
    for lam in lam_arr:
        tr = track(sk, pose, chain, targets, method=method, iterations=iterations, lam=float(lam), **solve_kw)
        me.append(tr.mean_error)
        ji.append(tr.jitter)
        md.append(tr.max_dtheta)
    return DampingSweep(lam_arr, np.array(me), np.array(ji), np.array(md))


def random_reachable_targets(sk: Skeleton, pose: Pose | ArrayLike, chain: Chain, n: int, *, seed: int = 0,
                             spread: float | None = None) -> Array:
    """``n`` targets ``(n, 3)`` that the chain surely reaches: end points of seeded random angles.

    Each chain DOF is drawn uniformly in its joint limits (where finite) or, with ``spread``
    (radians), in ``pose ± spread`` clipped to the limits; unlimited DOF without ``spread`` are
    drawn in ``[−π, π]``. Targets of the first end bone only.
    """
    th = np.array(pose.theta if isinstance(pose, Pose) else pose, dtype=float)
    rng = np.random.default_rng(seed)
    lo, hi = chain.lower.copy(), chain.upper.copy()
    q0 = th[chain.dof]
    if spread is not None:
        lo = np.maximum(lo, q0 - spread)
        hi = np.minimum(hi, q0 + spread)
    lo = np.where(np.isfinite(lo), lo, -np.pi)
    hi = np.where(np.isfinite(hi), hi, np.pi)
    Q = rng.uniform(lo, hi, size=(n, chain.n_dof))
    kin = ChainKinematics(chain, th)
    x, _ = kin.evaluate(Q, jac=False)
    return np.array(x[:, 0, :])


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


def _batch_solver() -> tuple[Callable[..., Any] | None, tuple[str, ...]]:
    from ..ik import batch

    return batch.solve_batch, tuple(batch.BATCH_METHODS)


def benchmark(sk: Skeleton, pose: Pose | ArrayLike, chain: Chain, targets: ArrayLike,
              methods: Sequence[str], *, sample: dict[str, int] | None = None, use_batch: bool = True,
              params: dict[str, dict[str, Any]] | None = None, **solve_kw: Any) -> list[BenchmarkRow]:
    """Solve ``targets`` ``(N, 3)`` from ``pose`` with each method and summarise.

    ``sample``: method → how many of the targets to use (the first ones) for slow methods; the
    row's ``n`` says how many were solved. Methods that :func:`ikteach.solve_batch` vectorises
    (``lm``, ``lm_chan``, ``dls``) use it when ``use_batch``; the others loop over :func:`solve`.
    Solver parameters (``lam``, ``wbar``, …) that only some methods take go in ``params``:
    method → dict. Time per solve is wall time divided by the number of targets.
    """
    T = np.asarray(targets, dtype=float)
    batch, batch_methods = _batch_solver() if use_batch else (None, ())
    rows = []
    for m in methods:
        n = min(len(T), (sample or {}).get(m, len(T)))
        Tm = T[:n]
        t0 = time.perf_counter()
        succ: Array
        iters: Array
        kw = {**solve_kw, **(params or {}).get(m, {})}
        if batch is not None and m in batch_methods:
            br = batch(sk, pose, Tm, chain=chain, method=m, **kw)
            succ = np.asarray(br.success, dtype=bool)
            iters = np.asarray(br.iterations, dtype=float)
        else:
            rs = [solve(sk, pose, t, chain=chain, method=m, **kw) for t in Tm]
            succ = np.array([r.success for r in rs])
            iters = np.array([r.iterations for r in rs], dtype=float)
        dt = time.perf_counter() - t0
        rows.append(BenchmarkRow(m, n, 100.0 * float(succ.mean()), float(iters.mean()),
                                 float(iters[succ].mean()) if succ.any() else float("nan"), dt / max(n, 1)))
    return rows


def dof_axes(sk: Skeleton, pose: Pose | ArrayLike, chain: Chain) -> tuple[Array, Array]:
    """World rotation axes ``a_k`` and pivots ``p_k`` of the chain's DOF, each ``(n_dof, 3)``.

    For Euler angles ``M = R(o_0) R(o_1) R(o_2)`` (matrix order) acting in ``G = W_p C_i``::

        a_0 = G e_o0,   a_1 = G R_o0 e_o1,   a_2 = G R_o0 R_o1 e_o2,   p = start_i

    (DESIGN.md §2). A translation DOF gets its world direction ``W_p e_k`` and a NaN pivot. With
    these, ``J[:, k] = a_k × (e − p_k)`` is :func:`ikteach.jacobian` for one effector, written out
    so the notebooks can change one piece of it and measure the mistake.
    """
    from ..kinematics.fk import forward_kinematics
    from ..model.rotation import axis_rotation

    th = np.array(pose.theta if isinstance(pose, Pose) else pose, dtype=float)
    fk = forward_kinematics(sk, th)
    axes = np.zeros((chain.n_dof, 3))
    piv = np.full((chain.n_dof, 3), np.nan)
    col = {int(k): j for j, k in enumerate(chain.dof)}
    eye = np.eye(3)
    for k, j in col.items():
        b = int(sk.dof_bone[k])
        p = int(sk.parent[b])
        Wp = fk.rotation[p] if p >= 0 else eye
        if not sk.dof_is_rot[k]:
            axes[j] = Wp[:, sk.trans_axes[b][list(sk.trans_idx[b]).index(k)]]
            continue
        G = Wp @ sk.C[b]
        for ax, kk in zip(sk.rot_axes[b], sk.rot_idx[b], strict=True):
            if int(kk) == k:
                axes[j] = G[:, int(ax)]
                break
            G = G @ axis_rotation(int(ax), th[kk])
        piv[j] = fk.start[b]
    return axes, piv


def with_all_rotations(sk: Skeleton, bones: Iterable[str]) -> Skeleton:
    """A copy of ``sk`` in which each of ``bones`` has all three rotational DOF ``rx ry rz``
    (the ones it lacked fixed at 0, so the FK of every pose is unchanged), without limits.

    ``Pose.from_dict(sk3, pose.as_dict())`` carries a pose across. This is the "3 columns per
    bone" Jacobian layout (e.g. 3 × 27 for a 9-bone chain) of some course frameworks.
    """
    from dataclasses import replace

    names = set(bones)
    out = []
    for b in sk.bones:
        if b.name in names and any(d in ("rx", "ry", "rz") for d in b.dof):
            if b.rotation_order is not None or any(d.startswith("t") for d in b.dof):
                raise ValueError(f"bone {b.name!r}: only ASF-style rotational bones can be widened")
            out.append(replace(b, dof=("rx", "ry", "rz"), limits=()))
        else:
            out.append(b)
    return sk.with_bones(out)
