"""Benchmark: vectorised FK of a whole clip vs a plain Python loop, and loading an AMC file.

    /work/venv/bin/python benchmarks/bench_fk.py [--repeat N] [--data DIR]

Targets (issue 2): FK of all 517 frames of ``07_05-walk`` in one call at least 20x faster than the
per-frame, per-bone Python loop below and under 10 ms median; loading the AMC under 100 ms median.
The loop baseline is the FK recursion (``W_i = W_p C_i M_i C_i⁻¹``, ``start_i = start_p + W_p (t_i + τ_i)``,
``end_i = start_i + W_i v_i``) written out with Python floats and lists (no numpy), one frame and one
bone at a time; both results are asserted equal before anything is timed.
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

import ikteach

REPO = Path(__file__).resolve().parent.parent
DEFAULT_DATA = (REPO / ".." / "shared" / "data").resolve()


# -- baseline: plain Python, per frame, per bone ---------------------------------------------------

def _rot(axis: int, a: float) -> list[list[float]]:
    c, s = math.cos(a), math.sin(a)
    if axis == 0:
        return [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
    if axis == 1:
        return [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
    return [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]


def _mm(A: list[list[float]], B: list[list[float]]) -> list[list[float]]:
    return [[A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j] for j in range(3)] for i in range(3)]


def _mv(A: list[list[float]], v: list[float]) -> list[float]:
    return [A[i][0] * v[0] + A[i][1] * v[1] + A[i][2] * v[2] for i in range(3)]


def loop_fk(sk: ikteach.Skeleton, frames: np.ndarray) -> np.ndarray:
    """End points ``(frames, bones, 3)`` with one Python loop over frames and one over bones."""
    C = sk.C.tolist()
    Cinv = sk.Cinv.tolist()
    offset = sk.offset.tolist()
    vector = sk.vector.tolist()
    parent = sk.parent.tolist()
    rot = [list(zip(sk.rot_axes[i].tolist(), sk.rot_idx[i].tolist(), strict=True)) for i in range(sk.n_bones)]
    trans = [list(zip(sk.trans_axes[i].tolist(), sk.trans_idx[i].tolist(), strict=True)) for i in range(sk.n_bones)]
    out = []
    for theta in frames.tolist():
        W: list[list[list[float]]] = []
        start: list[list[float]] = []
        ends = []
        for i in range(sk.n_bones):
            M = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
            for ax, k in rot[i]:
                M = _mm(M, _rot(ax, theta[k]))
            L = _mm(_mm(C[i], M), Cinv[i])
            t = list(offset[i])
            for ax, k in trans[i]:
                t[ax] += theta[k]
            p = parent[i]
            if p < 0:
                Wi, si = L, t
            else:
                Wi = _mm(W[p], L)
                d = _mv(W[p], t)
                si = [start[p][0] + d[0], start[p][1] + d[1], start[p][2] + d[2]]
            W.append(Wi)
            start.append(si)
            v = _mv(Wi, vector[i])
            ends.append([si[0] + v[0], si[1] + v[1], si[2] + v[2]])
        out.append(ends)
    return np.array(out)


# -- timing ------------------------------------------------------------------------------------

def median_time(fn: Callable[[], object], repeat: int, warmup: int = 2) -> tuple[float, float]:
    """``(median, min)`` wall time in seconds over ``repeat`` calls after ``warmup`` calls."""
    for _ in range(warmup):
        fn()
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts), min(ts)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=30)
    ap.add_argument("--data", type=Path, default=DEFAULT_DATA)
    args = ap.parse_args(argv)
    asf, amc = args.data / "asf/07-walk.asf", args.data / "amc/07_05-walk.amc"
    if not amc.is_file():
        print(f"benchmark data not found: {amc}", file=sys.stderr)
        return 1
    sk = ikteach.load_asf(asf)
    motion = ikteach.load_amc(amc, sk)
    assert motion.n_frames == 517

    fast = ikteach.forward_kinematics(sk, motion).end
    slow = loop_fk(sk, motion.frames)
    err = float(np.abs(fast - slow).max())
    assert err < 1e-9, f"vectorised FK and the loop disagree by {err}"

    t_vec, t_vec_min = median_time(lambda: ikteach.forward_kinematics(sk, motion), args.repeat)
    t_loop, t_loop_min = median_time(lambda: loop_fk(sk, motion.frames), max(3, args.repeat // 5), warmup=1)
    t_amc, t_amc_min = median_time(lambda: ikteach.load_amc(amc, sk), max(5, args.repeat // 2))
    ratio = t_loop / t_vec

    rows = [
        ("FK, 517 frames, one vectorised call", t_vec, t_vec_min, "< 10 ms", t_vec < 0.010),
        ("FK, 517 frames, Python loop (baseline)", t_loop, t_loop_min, "", None),
        ("speed-up (loop / vectorised)", None, None, ">= 20x", ratio >= 20),
        ("load_amc 07_05-walk.amc (388 KB)", t_amc, t_amc_min, "< 100 ms", t_amc < 0.100),
    ]
    print(f"ikteach {ikteach.__version__}, numpy {np.__version__}, Python {sys.version.split()[0]}; "
          f"{sk.n_bones} bones, {sk.n_dof} DOF, {motion.n_frames} frames; max |vectorised - loop| = {err:.1e}")
    print(f"{'what':<42} {'median':>10} {'min':>10}  {'target':<9} ok")
    for name, med, mn, target, ok in rows:
        if med is None:
            print(f"{name:<42} {ratio:>9.1f}x {'':>10}  {target:<9} {'yes' if ok else 'NO'}")
        else:
            flag = "" if ok is None else ("yes" if ok else "NO")
            print(f"{name:<42} {med * 1e3:>8.2f}ms {mn * 1e3:>8.2f}ms  {target:<9} {flag}")
    return 0 if all(ok is not False for *_, ok in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
