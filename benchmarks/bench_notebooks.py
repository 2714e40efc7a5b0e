"""Benchmark: how long each course notebook takes from a fresh kernel (what a student waits for
with *Run all*), on one or more of the test skeletons.

    MPLBACKEND=Agg python benchmarks/bench_notebooks.py [--skeleton bundled,course] [--repeat N] [-k 07]

The course budget is 30 s per notebook on a quiet machine. The tests do not assert it (CI runs
on busy machines, where a timed assert is a coin toss); this script reports the median of
``--repeat`` runs per notebook and skeleton, with the machine's load average beside it so that a
reader can tell a slow notebook from a busy machine.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "tests"))
from test_notebooks import NOTEBOOKS, SKELETONS  # noqa: E402

BUDGET_S = 30.0


def run_once(path: Path, env: dict[str, str]) -> float:
    """Wall time of one fresh-kernel run of ``path`` with the ``IKTEACH_*`` variables ``env``."""
    for k in [k for k in os.environ if k.startswith("IKTEACH_")]:
        del os.environ[k]
    os.environ.update(env)
    os.environ["MPLBACKEND"] = "Agg"
    nb = nbformat.read(path, as_version=4)
    with tempfile.TemporaryDirectory() as tmp:
        client = NotebookClient(nb, timeout=900, kernel_name="python3", resources={"metadata": {"path": tmp}})
        t0 = time.perf_counter()
        client.execute()
        return time.perf_counter() - t0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--skeleton", default="bundled", help=f"comma-separated, of {', '.join(SKELETONS)}")
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("-k", default="", help="only notebooks whose name contains this")
    args = ap.parse_args(argv)
    print(f"{'notebook':34s} {'skeleton':9s} {'median s':>9s} {'runs':>5s} {'load':>5s}  budget {BUDGET_S:g} s")
    for path in [p for p in NOTEBOOKS if args.k in p.stem]:
        for sk in args.skeleton.split(","):
            times = [run_once(path, SKELETONS[sk]) for _ in range(args.repeat)]
            med = statistics.median(times)
            flag = "" if med <= BUDGET_S else "  over"
            print(f"{path.stem:34s} {sk:9s} {med:9.1f} {len(times):5d} {os.getloadavg()[0]:5.1f}{flag}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
