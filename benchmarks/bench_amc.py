"""Load time and peak memory of a large AMC file (generated), one process per run.

    python benchmarks/bench_amc.py [--frames 300000] [--repeat 3] [--tree PATH ...]

The clip is CMU trial 09_06 (run) on subject 09's skeleton, repeated and renumbered until it has
``--frames`` frames (the file is written once to a temporary folder and reused). Each run is a fresh
``python`` process (so peak memory is that process's maximum resident set size): it loads the
skeleton, then ``load_amc`` on the big file, and reports wall time of ``load_amc`` and the process's
peak RSS (wall and CPU time: the CPU time is the steadier figure on a shared machine).
``--tree`` runs the same measurement with another checkout of ikteach first on
``PYTHONPATH`` (e.g. an older commit, to compare before/after on the same machine in one run).

The data used here was obtained from mocap.cs.cmu.edu. The database was created with funding from
NSF EIA-0196217.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
ASF = REPO / "tests" / "data" / "asf" / "09-run.asf"
AMC = REPO / "tests" / "data" / "amc" / "09_06-run.amc"

CHILD = r"""
import json, resource, sys, time
import ikteach
sk = ikteach.load_asf(sys.argv[1])
t0, c0 = time.perf_counter(), time.process_time()
motion = ikteach.load_amc(sys.argv[2], sk)
dt, dc = time.perf_counter() - t0, time.process_time() - c0
rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
print(json.dumps({"seconds": dt, "cpu_seconds": dc, "peak_rss": rss, "result_bytes": motion.frames.nbytes,
                  "frames": motion.n_frames, "file": ikteach.__file__}))
"""


def make_big_amc(src: Path, out: Path, n_frames: int) -> Path:
    """Write ``n_frames`` frames made of ``src``'s frames, repeated and renumbered 1..n_frames."""
    lines = src.read_text().splitlines()
    first = next(i for i, ln in enumerate(lines) if ln.strip().isdigit())
    header, body = lines[:first], lines[first:]
    frames: list[list[str]] = []
    for ln in body:
        if ln.strip().isdigit():
            frames.append([])
        else:
            frames[-1].append(ln)
    blocks = ["\n".join(f) for f in frames]
    with out.open("w") as fh:
        fh.write("\n".join(header) + "\n")
        for k in range(n_frames):
            fh.write(f"{k + 1}\n{blocks[k % len(blocks)]}\n")
    return out


def run_once(tree: Path, amc: Path) -> dict[str, float]:
    env = dict(os.environ, PYTHONPATH=str(tree))
    # run outside the repository: `python -c` puts the current folder first on sys.path
    out = subprocess.run([sys.executable, "-c", CHILD, str(ASF), str(amc)], env=env, check=True,
                         capture_output=True, text=True, cwd=tempfile.gettempdir()).stdout
    got = dict(json.loads(out))
    assert Path(got["file"]).resolve().is_relative_to(tree.resolve()), f"imported {got['file']}, not {tree}"
    return got


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--frames", type=int, default=300_000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--tree", action="append", default=[], help="another ikteach checkout to compare")
    args = ap.parse_args()
    tmp = Path(tempfile.gettempdir()) / f"ikteach_bench_{args.frames}.amc"
    if not tmp.exists():
        make_big_amc(AMC, tmp, args.frames)
    print(f"{tmp}: {tmp.stat().st_size / 2**20:.1f} MiB, {args.frames} frames")
    trees = [REPO] + [Path(t).resolve() for t in args.tree]
    results = {}
    for tree in trees:
        runs = [run_once(tree, tmp) for _ in range(args.repeat)]
        t = statistics.median(r["seconds"] for r in runs)
        c = statistics.median(r["cpu_seconds"] for r in runs)
        m = statistics.median(r["peak_rss"] for r in runs)
        results[tree] = (t, c, m)
        print(f"{str(tree):40s} load_amc median wall {t:7.2f} s  cpu {c:7.2f} s   peak RSS {m / 2**30:5.2f} GiB   "
              f"result {runs[0]['result_bytes'] / 2**20:.0f} MiB   ({len(runs)} runs)")
    if len(trees) > 1:
        t0, c0, m0 = results[REPO]
        for tree in trees[1:]:
            t, c, m = results[tree]
            print(f"{str(tree)} / this tree: wall time x{t / t0:.1f}, cpu time x{c / c0:.1f}, "
                  f"peak memory x{m / m0:.1f}")


if __name__ == "__main__":
    main()
