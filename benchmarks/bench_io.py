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
    cpu: float  # user + system seconds of the child: what the code costs, whatever else the machine runs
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
        "f'\\nPEAK_KIB {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss} '"
        "f'{resource.getrusage(resource.RUSAGE_SELF).ru_utime + resource.getrusage(resource.RUSAGE_SELF).ru_stime}"
        "\\n'))\n")


def _vm_hwm(pid: int) -> float:
    """Peak resident memory (MiB) of a running process, from ``/proc/PID/status`` (``nan`` if unknown)."""
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return float("nan")


def measure(code: str, mem_gib: float, timeout: float) -> Run:
    """Run ``code`` in a fresh interpreter: wall time (start to exit) and that process's own peak RSS
    (``ru_maxrss``, reported by the child itself at exit)."""
    limit = int(mem_gib * 2**30)

    def cap() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))

    t0 = time.perf_counter()
    p = subprocess.Popen([sys.executable, "-c", PEAK + code], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                         preexec_fn=cap, env={**os.environ, "PYTHONPATH": str(REPO)})
    note, hwm = "", float("nan")
    try:
        _, raw = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        hwm = _vm_hwm(p.pid)  # its peak so far, read before it is stopped
        p.kill()
        _, raw = p.communicate()
        note = f"killed after {timeout:.0f} s"
    dt = time.perf_counter() - t0
    err = raw.decode(errors="replace")
    peaks = [ln.split()[1:] for ln in err.splitlines() if ln.startswith("PEAK_KIB ")]
    peak = int(peaks[-1][0]) / 1024.0 if peaks else (hwm if note else float("nan"))
    cpu = float(peaks[-1][1]) if peaks else float("nan")
    ok = p.returncode == 0 and not note
    if not ok and not note:
        lines = [ln for ln in err.splitlines() if ln.strip() and not ln.startswith("PEAK_KIB")]
        note = "MemoryError" if "MemoryError" in err else (lines[-1][:80] if lines else f"exit {p.returncode}")
    return Run(dt, cpu, peak, ok, note)


def _args() -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--frames", type=int, default=1_000_000)
    ap.add_argument("--small-frames", type=int, default=5_000, help="a second BVH every reader can finish")
    ap.add_argument("--amc-frames", type=int, default=300_000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--others-repeat", type=int, default=1, help="runs of bvhio / pybvh (slow)")
    ap.add_argument("--dir", type=Path, default=Path("/tmp/ikteach_bench_io"))
    ap.add_argument("--mem-limit", type=float, default=8.0, help="GiB of address space per child")
    ap.add_argument("--timeout", type=float, default=1200.0, help="seconds per ikteach child")
    ap.add_argument("--others-timeout", type=float, default=300.0, help="seconds per bvhio / pybvh child")
    ap.add_argument("--only", nargs="*", default=None, help="subset of measurements (names as printed)")
    return ap.parse_args()


def _files(args: argparse.Namespace) -> dict[str, str]:
    args.dir.mkdir(parents=True, exist_ok=True)
    out = {}
    for key, n in (("bvh", args.frames), ("small", args.small_frames)):
        path = args.dir / f"big_{n}.bvh"
        if not path.exists():
            make_bvh(path, n)
        out[key] = str(path)
        print(f"BVH {path} ({path.stat().st_size / 2**20:.0f} MiB, {n} frames x 31 joints, 96 channels)")
    amc = args.dir / f"big_{args.amc_frames}.amc"
    asf = make_amc(amc, args.amc_frames) if not amc.exists() else Path(ikteach.default_paths()[0])
    print(f"AMC {amc} ({amc.stat().st_size / 2**20:.0f} MiB, {args.amc_frames} frames, bundled ASF)")
    out.update(amc=str(amc), asf=str(asf))
    return out


def _jobs(files: dict[str, str]) -> list[tuple[str, str]]:
    """(label, code): every reader on the big BVH, the three BVH readers on the small one, the AMC."""
    out = []
    for name, code in CODE.items():
        out.append((name, code.format(**files)))
        if name.split()[0] in ("ikteach", "bvhio", "pybvh") and "{bvh!r}" in code and "info" not in name:
            out.append((f"{name} [small]", code.format(**{**files, "bvh": files["small"]})))
    return out


def _report(results: dict[str, list[Run]], frames: int) -> None:
    print(f"\n{'reader':34s} {'wall (median)':>13s} {'cpu (median)':>13s} {'peak RSS':>10s}  runs  note")
    med: dict[str, Run] = {}
    for name, runs in results.items():
        ok = [r for r in runs if r.ok]
        if ok:
            med[name] = Run(statistics.median(r.seconds for r in ok), statistics.median(r.cpu for r in ok),
                            statistics.median(r.peak_mib for r in ok), True, "")
            r, note = med[name], ""
        else:
            r, note = runs[-1], runs[-1].note
        more = "> " if "killed" in note else "  "
        print(f"{name:34s} {more}{r.seconds:9.1f} s {r.cpu:11.1f} s {r.peak_mib:6.0f} MiB  {len(ok):4d}  {note}")
    load, info = med.get("ikteach load_bvh"), med.get("ikteach info (BVH)")
    if load and info:
        print(f"\ninfo / load_bvh: wall {info.seconds / load.seconds:.2f}x, cpu {info.cpu / load.cpu:.2f}x "
              f"(target <= 1.5x); info peak {info.peak_mib / 1024:.2f} GiB (target < 2 GiB); "
              f"load peak / frames array {load.peak_mib / (frames * 96 * 8 / 2**20):.2f}x")
    for tag in ("", " [small]"):
        mine = med.get(f"ikteach load_bvh{tag}")
        for other in ("bvhio readAsHierarchy", "pybvh read_bvh_file"):
            o = med.get(other + tag)
            if mine and o:
                print(f"{other}{tag} / ikteach load_bvh{tag}: wall {o.seconds / mine.seconds:.1f}x, "
                      f"cpu {o.cpu / mine.cpu:.1f}x, peak {o.peak_mib / mine.peak_mib:.1f}x")


def main() -> int:
    args = _args()
    files = _files(args)
    results: dict[str, list[Run]] = {}
    for name, code in _jobs(files):
        if args.only and name not in args.only:
            continue
        mine = name.startswith("ikteach")
        results[name] = []
        for _ in range(args.repeat if mine else args.others_repeat):
            r = measure(code, args.mem_limit, args.timeout if mine else args.others_timeout)
            results[name].append(r)
            print(f"  {name:34s} {r.seconds:8.1f} s wall {r.cpu:8.1f} s cpu {r.peak_mib:8.0f} MiB "
                  f"{'ok' if r.ok else r.note}", flush=True)
            if not r.ok:
                break
    _report(results, args.frames)
    return 0


if __name__ == "__main__":
    sys.exit(main())
