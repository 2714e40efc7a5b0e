"""Benchmark: reading large files — ikteach against bvhio and pybvh, side by side in one run.

    /work/venv/bin/python benchmarks/bench_io.py [--frames 1000000] [--amc-frames 300000]
                                                 [--repeat 3] [--dir /tmp/ikteach_bench_io]

Generates (once, under ``--dir``, never in the repository) a BVH of ``--frames`` frames on the
bundled 31-joint humanoid (96 channels, values printed ``%.6f`` as most writers do) and an AMC of
``--amc-frames`` frames for the bundled ASF. Every measurement runs in its own fresh Python process,
so its peak resident memory (``ru_maxrss`` of that child, from ``os.wait4``) is its own:

* ``load_bvh`` (ikteach), ``bvhio.readAsHierarchy`` and ``pybvh.read_bvh_file`` on the BVH;
* ``ikteach info`` on the BVH (the command line: load + bounding box of all frames);
* ``load_amc`` and ``ikteach info --amc`` on the AMC (bvhio/pybvh read no AMC).

Each child is limited to ``--mem-limit`` GiB of address space and ``--timeout`` seconds; a reader
that runs out is reported as such. Reported: median wall time and peak RSS over ``--repeat`` runs
(one run for the other readers when they take minutes), and the ratios the issue asks for:
``info`` peak under 2 GiB and ``info`` time within 1.5x of ``load_bvh``.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import ikteach

REPO = Path(__file__).resolve().parent.parent
BLOCK = 20_000


def make_bvh(path: Path, frames: int) -> None:
    """The bundled humanoid as BVH (its hierarchy from ``save_bvh``), ``frames`` random-walk frames."""
    sk, m = ikteach.load_default()
    head = path.with_suffix(".head.bvh")
    ikteach.save_bvh(head, sk, m)
    text = head.read_text()
    head.unlink()
    base = np.loadtxt(text[text.index("Frame Time"):].splitlines()[1:], ndmin=2)
    rng = np.random.default_rng(1)
    with path.open("w") as fh:
        fh.write(text[: text.index("MOTION")] + f"MOTION\nFrames: {frames}\nFrame Time: 0.008333\n")
        for a in range(0, frames, BLOCK):
            n = min(BLOCK, frames - a)
            rows = base[np.arange(a, a + n) % len(base)] + rng.normal(0.0, 0.5, (n, base.shape[1]))
            np.savetxt(fh, rows, fmt="%.6f")


def make_amc(path: Path, frames: int) -> Path:
    """An AMC of ``frames`` frames for the bundled ASF (returned): its clip, repeated, with noise."""
    asf, amc = ikteach.default_paths()
    sk = ikteach.load_asf(asf)
    m = ikteach.load_amc(amc, sk)
    bones = [(b.name, [sk.dof_index(b.name, d) for d in b.dof]) for b in sk.bones if b.dof]
    fmt = "{}\n" + "".join(f"{name} " + " ".join(["%.6f"] * len(idx)) + "\n" for name, idx in bones)
    order = [k for _, idx in bones for k in idx]
    deg = np.where(sk.dof_is_rot, 180.0 / np.pi, 1.0)[order]
    rng = np.random.default_rng(2)
    with path.open("w") as fh:
        fh.write(":FULLY-SPECIFIED\n:DEGREES\n")
        for a in range(0, frames, BLOCK):
            n = min(BLOCK, frames - a)
            rows = m.frames[np.arange(a, a + n) % m.n_frames][:, order] * deg + rng.normal(0.0, 0.2, (n, len(order)))
            fh.write("".join(fmt.format(a + i + 1) % tuple(r) for i, r in enumerate(rows.tolist())))
    return Path(asf)


@dataclass(frozen=True)
class Run:
    seconds: float
    peak_mib: float
    ok: bool
    note: str


CODE = {
    "ikteach load_bvh": "import ikteach; sk, m = ikteach.load_bvh({bvh!r}); assert m.n_frames > 0",
    "bvhio readAsHierarchy": "import bvhio; bvhio.readAsHierarchy({bvh!r})",
    "pybvh read_bvh_file": "import pybvh; pybvh.read_bvh_file({bvh!r})",
    "ikteach info (BVH)": "import sys; from ikteach.cli import main; sys.exit(main(['info', {bvh!r}]))",
    "ikteach load_amc": "import ikteach; sk = ikteach.load_asf({asf!r}); ikteach.load_amc({amc!r}, sk)",
    "ikteach info (ASF+AMC)": "import sys; from ikteach.cli import main; "
                              "sys.exit(main(['info', {asf!r}, '--amc', {amc!r}]))",
}


PEAK = ("import atexit, resource, sys\n"
        "atexit.register(lambda: sys.stderr.write("
        "f'\\nPEAK_KIB {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss}\\n'))\n")


def measure(code: str, mem_gib: float, timeout: float) -> Run:
    """Run ``code`` in a fresh interpreter: wall time (start to exit) and that process's own peak RSS
    (``ru_maxrss``, reported by the child itself at exit)."""
    limit = int(mem_gib * 2**30)

    def cap() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))

    t0 = time.perf_counter()
    p = subprocess.Popen([sys.executable, "-c", PEAK + code], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                         preexec_fn=cap, env={**os.environ, "PYTHONPATH": str(REPO)})
    note = ""
    try:
        _, raw = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        p.kill()
        _, raw = p.communicate()
        note = f"killed after {timeout:.0f} s"
    dt = time.perf_counter() - t0
    err = raw.decode(errors="replace")
    peaks = [ln.split()[1] for ln in err.splitlines() if ln.startswith("PEAK_KIB ")]
    peak = int(peaks[-1]) / 1024.0 if peaks else float("nan")
    ok = p.returncode == 0 and not note
    if not ok and not note:
        lines = [ln for ln in err.splitlines() if ln.strip() and not ln.startswith("PEAK_KIB")]
        note = "MemoryError" if "MemoryError" in err else (lines[-1][:80] if lines else f"exit {p.returncode}")
    return Run(dt, peak, ok, note)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=1_000_000)
    ap.add_argument("--amc-frames", type=int, default=300_000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--others-repeat", type=int, default=1, help="runs of bvhio / pybvh (slow)")
    ap.add_argument("--dir", type=Path, default=Path("/tmp/ikteach_bench_io"))
    ap.add_argument("--mem-limit", type=float, default=8.0, help="GiB of address space per child")
    ap.add_argument("--timeout", type=float, default=1200.0, help="seconds per ikteach child")
    ap.add_argument("--others-timeout", type=float, default=600.0, help="seconds per bvhio / pybvh child")
    ap.add_argument("--only", nargs="*", default=None, help="subset of measurements (names as printed)")
    args = ap.parse_args()
    args.dir.mkdir(parents=True, exist_ok=True)
    bvh = args.dir / f"big_{args.frames}.bvh"
    amc = args.dir / f"big_{args.amc_frames}.amc"
    if not bvh.exists():
        t = time.perf_counter()
        make_bvh(bvh, args.frames)
        print(f"generated {bvh} ({bvh.stat().st_size / 2**20:.0f} MiB) in {time.perf_counter() - t:.0f} s")
    asf = make_amc(amc, args.amc_frames) if not amc.exists() else Path(ikteach.default_paths()[0])
    print(f"BVH {bvh} ({bvh.stat().st_size / 2**20:.0f} MiB, {args.frames} frames x 31 joints, 96 channels)")
    print(f"AMC {amc} ({amc.stat().st_size / 2**20:.0f} MiB, {args.amc_frames} frames, bundled ASF)")
    names = args.only or list(CODE)
    results: dict[str, list[Run]] = {}
    for name in names:
        mine = name.startswith("ikteach")
        reps = args.repeat if mine else args.others_repeat
        code = CODE[name].format(bvh=str(bvh), amc=str(amc), asf=str(asf))
        results[name] = []
        for _ in range(reps):
            r = measure(code, args.mem_limit, args.timeout if mine else args.others_timeout)
            results[name].append(r)
            print(f"  {name:24s} {r.seconds:8.1f} s {r.peak_mib:8.0f} MiB {'ok' if r.ok else r.note}", flush=True)
            if not r.ok:
                break
    print(f"\n{'reader':26s} {'median time':>12s} {'peak RSS':>10s}  runs  note")
    med: dict[str, tuple[float, float]] = {}
    for name, runs in results.items():
        ok = [r for r in runs if r.ok]
        if ok:
            med[name] = (statistics.median(r.seconds for r in ok), statistics.median(r.peak_mib for r in ok))
            print(f"{name:26s} {med[name][0]:10.1f} s {med[name][1]:8.0f} MiB  {len(ok):4d}")
        else:
            r = runs[-1]
            print(f"{name:26s} {'> ' if 'killed' in r.note else ''}{r.seconds:8.1f} s {r.peak_mib:8.0f} MiB     0  "
                  f"{r.note}")
    if "ikteach load_bvh" in med and "ikteach info (BVH)" in med:
        (tl, ml), (ti, mi) = med["ikteach load_bvh"], med["ikteach info (BVH)"]
        print(f"\ninfo / load_bvh time: {ti / tl:.2f}x (target <= 1.5x); info peak {mi / 1024:.2f} GiB "
              f"(target < 2 GiB); load peak / frames array: {ml / (args.frames * 96 * 8 / 2**20):.2f}x")
    for other in ("bvhio readAsHierarchy", "pybvh read_bvh_file"):
        if other in med and "ikteach load_bvh" in med:
            t, m = med[other]
            print(f"{other} / ikteach load_bvh: time {t / med['ikteach load_bvh'][0]:.1f}x, "
                  f"peak {m / med['ikteach load_bvh'][1]:.1f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
