"""Has ``ikteach.solve`` got slower? The old and the new tree, side by side on the same machine in one run.

    python benchmarks/bench_ik_regression.py --old /tmp/before [--new .] [--repeats 7] [--n 200]

Each measurement runs in its own Python process with ``PYTHONPATH`` set to one tree (so each
imports its own ``ikteach``); the processes alternate old/new (the order flips every repeat) so
that a busy machine slows both alike. A process solves every target once to warm up, then once
more timed (``time.perf_counter`` around each ``ikteach.solve``, and ``time.process_time``, the
CPU time of the process, which a machine shared with other jobs disturbs less) and reports the
median time per solve and the iteration counts. The tables give, per problem and method, the
median over the repeats of those medians, and the ratio new/old (below 1: faster).

Problems (those of ``bench_ik.py``): the 12-DOF arm (4 bones ``rx ry rz``, FK targets of random
poses in [-π, π], start 0.1 rad, tol 1e-4 · reach) and a 300-DOF serial chain (one DOF per bone,
FK targets of poses in [-0.5, 0.5], tol 1e-4 · reach). Only the public API is used
(``serial_chain``, ``Chain``, ``ChainKinematics``, ``solve``), which both trees have.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

PROBLEMS = ("arm12", "chain300")
METHODS = ("lm", "dls")


def _problem(name: str, n: int):
    import ikteach as ik

    if name == "arm12":
        sk = ik.serial_chain([0.18, 0.30, 0.25, 0.08], dofs=[("rx", "ry", "rz")] * 4)
        ch = ik.Chain(sk, end="link4")
        Q, q0 = np.random.default_rng(0).uniform(-np.pi, np.pi, (n, 12)), np.full(12, 0.1)
    else:
        n_dof = 300
        sk = ik.serial_chain([1.0 / n_dof] * n_dof, dofs=[(("rz", "ry", "rx")[i % 3],) for i in range(n_dof)])
        ch = ik.Chain(sk, end=f"link{n_dof}")
        Q, q0 = np.random.default_rng(4).uniform(-0.5, 0.5, (n, n_dof)), np.full(n_dof, 0.1 / np.sqrt(n_dof / 12))
    kin = ik.ChainKinematics(ch, np.zeros(sk.n_dof))
    T = kin.evaluate_many(Q, jac=False)[0][:, 0]
    return ik, sk, ch, q0, T, 1e-4 * ch.reach


def worker(problem: str, method: str, n: int) -> None:
    """Time ``solve`` on one problem with one method; print a JSON line."""
    import time

    ik, sk, ch, q0, T, tol = _problem(problem, n)
    for t in T:  # warm-up: caches, branch predictors, the chain's kernel program
        ik.solve(sk, q0, t, ch, method=method, tol=tol, max_iter=200)
    ts, cpu, its, ok = [], [], [], []
    for t in T:
        c0, t0 = time.process_time(), time.perf_counter()
        r = ik.solve(sk, q0, t, ch, method=method, tol=tol, max_iter=200)
        ts.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
        its.append(int(r.iterations))
        ok.append(bool(r.success))
    print(json.dumps({"median_s": float(np.median(ts)), "median_cpu_s": float(np.median(cpu)), "iterations": its,
                      "success": ok}))


def _run(tree: Path, problem: str, method: str, n: int) -> dict:
    env = {**os.environ, "PYTHONPATH": str(tree)}
    out = subprocess.run([sys.executable, __file__, "--worker", problem, method, "--n", str(n)], env=env,
                         capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--old", type=Path, default=Path("/tmp/before"), help="the tree before the change")
    ap.add_argument("--new", type=Path, default=Path(__file__).resolve().parent.parent, help="the tree after it")
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--n", type=int, default=200, help="targets of the 12-DOF arm (300 DOF: n // 4)")
    ap.add_argument("--worker", nargs=2, metavar=("PROBLEM", "METHOD"), help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.worker:
        worker(a.worker[0], a.worker[1], a.n)
        return
    trees = {"old": a.old.resolve(), "new": a.new.resolve()}
    med: dict[tuple[str, str, str, str], list[float]] = {}
    its: dict[tuple[str, str, str], list[int]] = {}
    for rep in range(a.repeats):
        for problem in PROBLEMS:
            n = a.n if problem == "arm12" else max(10, a.n // 4)
            for method in METHODS:
                for label in (("old", "new") if rep % 2 == 0 else ("new", "old")):
                    r = _run(trees[label], problem, method, n)
                    for clock in ("median_s", "median_cpu_s"):
                        med.setdefault((clock, label, problem, method), []).append(r[clock])
                    its[(label, problem, method)] = r["iterations"]
        print(f"  repeat {rep + 1}/{a.repeats} done", file=sys.stderr)
    print(f"old: {trees['old']}\nnew: {trees['new']}\n{a.repeats} repeats; medians over the repeats of the "
          "per-solve medians (ms)")
    for clock, title in (("median_s", "wall time (perf_counter)"), ("median_cpu_s", "CPU time (process_time)")):
        print(f"\n{title}\n{'problem':<10} {'method':<6} {'old ms':>9} {'new ms':>9} {'new/old':>8}  "
              f"{'range old':>13} {'range new':>13}  same iterations")
        for problem in PROBLEMS:
            for method in METHODS:
                o, w = (np.array(med[(clock, x, problem, method)]) * 1e3 for x in ("old", "new"))
                same = its[("old", problem, method)] == its[("new", problem, method)]
                print(f"{problem:<10} {method:<6} {np.median(o):9.4f} {np.median(w):9.4f} "
                      f"{np.median(w) / np.median(o):8.3f}  {o.min():6.3f}-{o.max():<6.3f} "
                      f"{w.min():6.3f}-{w.max():<6.3f}  {same}")


if __name__ == "__main__":
    main()
