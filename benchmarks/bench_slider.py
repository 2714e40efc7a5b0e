"""Benchmark: one reach-slider update, and a 100-frame solve animation to jshtml, against the naive way.

    MPLBACKEND=Agg /work/venv/bin/python benchmarks/bench_slider.py [--repeat N] [--data DIR]

Targets (issue 4):

* one slider update on the course chain (``nycu_skeleton.asf`` × 0.4, ``nycu_IK.amc``,
  ``lowerback → rfingers``; the bundled humanoid when ``../shared/data`` is absent): a small
  target move, the solve from the current pose, and the redraw with Agg at notebook size
  (6.4 × 4.8 in at 100 dpi): median ≤ 33 ms, i.e. ≥ 30 updates per second;
* a 100-frame animation of a solve to ``to_jshtml`` in ≤ 10 s.

"ours" is :class:`ikteach.ReachPanel` (its own slider callback: solve, move the persistent artists
of the lean 3D axes) followed by ``canvas.draw()`` (what ipympl's ``draw_idle`` does once per frame),
and separately the inline path that also encodes the PNG the panel shows. "naive" solves the same
way and then clears the axes and replots every bone with full 3D axes (panes, grid, ticks, labels).
The animation compares :func:`ikteach.animate_solve` + :func:`ikteach.to_html` with a
``FuncAnimation`` whose frame function clears and replots, rendered by ``anim.to_jshtml()``.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
from matplotlib.animation import FuncAnimation  # noqa: E402

import ikteach  # noqa: E402
from ikteach.viz.draw import new_figure  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
DEFAULT_DATA = (REPO / ".." / "shared" / "data").resolve()
HOMEWORK_TARGET = np.array([-0.0692501, 3.85358, -1.63441])
FIGSIZE, DPI = (6.4, 4.8), 100


def course(data: Path) -> tuple[str, ikteach.Skeleton, ikteach.Pose, np.ndarray]:
    asf, amc = data / "asf" / "nycu_skeleton.asf", data / "amc" / "nycu_IK.amc"
    if asf.is_file() and amc.is_file():
        sk = ikteach.load_asf(asf, scale=0.4)
        return "nycu_skeleton.asf x 0.4 + nycu_IK.amc", sk, ikteach.load_amc(amc, sk).pose(0), HOMEWORK_TARGET
    sk, motion = ikteach.load_default()
    pose = motion.pose(0)
    t = ikteach.forward_kinematics(sk, pose).end_of("rfingers") + [0.15, 0.25, 0.1]
    return "bundled humanoid (../shared/data not found)", sk, pose, t


def naive_draw(ax, sk: ikteach.Skeleton, pose: ikteach.Pose, target: np.ndarray, chain_bones: set[str],
               lims: tuple[np.ndarray, np.ndarray]) -> None:
    """Clear and replot: every bone its own ``plot`` call, full 3D axes with labels."""
    ax.cla()
    fk = ikteach.forward_kinematics(sk, pose)
    for i, n in enumerate(sk.names):
        s, e = fk.start[i], fk.end[i]
        ax.plot([s[0], e[0]], [s[1], e[1]], [s[2], e[2]], color="C1" if n in chain_bones else "0.3", lw=2)
    ax.scatter(*target, color="green", marker="x", s=60)
    ax.set_xlim(lims[0][0], lims[1][0])
    ax.set_ylim(lims[0][1], lims[1][1])
    ax.set_zlim(lims[0][2], lims[1][2])
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    ax.set_title(sk.name)


def moves(n: int, size: float) -> np.ndarray:
    """Small target moves (a slider nudged by ~0.2 % of the skeleton's size each time)."""
    k = np.arange(n)
    return 0.002 * size * np.stack([np.cos(k / 5), np.sin(k / 7), 0.5 * np.sin(k / 3)], axis=1)


def median_ms(ts: list[float]) -> float:
    return 1e3 * statistics.median(ts)


def bench_slider(sk, pose, target, repeat: int) -> dict[str, float]:
    # ours: the panel's own callback path (slider value -> solve from the current pose -> artists)
    panel = ikteach.ReachPanel(sk, pose, target=target, method="dls", max_iter=100, live=False,
                               figsize=FIGSIZE, dpi=DPI)
    panel._redraw = lambda: None  # type: ignore[method-assign]  # timed explicitly below
    res = panel.solve()
    assert res is not None and res.success, res
    lo, hi = ikteach.forward_kinematics(sk, pose).bounding_box()
    size = float(np.max(hi - lo))
    d = moves(repeat + 5, size)
    base = panel.target.copy()
    t_ours, t_png, t_solve, iters = [], [], [], []
    import io

    for i in range(repeat + 5):
        t0 = time.perf_counter()
        panel.x.value = float(base[0] + d[i, 0])  # the slider callback: solve + move the artists
        t1 = time.perf_counter()
        panel.fig.canvas.draw()  # what draw_idle renders on the ipympl path
        t2 = time.perf_counter()
        buf = io.BytesIO()
        panel.fig.savefig(buf, format="png")  # the inline / static-image path instead
        t3 = time.perf_counter()
        if i >= 5:
            t_solve.append(t1 - t0)
            t_ours.append(t2 - t0)
            t_png.append((t1 - t0) + (t3 - t2))
            iters.append(panel.result.iterations)
        assert panel.result is not None and panel.message_text == ""
    # naive: the same solves, then clear-and-replot with full 3D axes
    fig = new_figure(FIGSIZE, DPI, pyplot=False)
    ax = fig.add_subplot(projection="3d")
    chain = ikteach.Chain(sk, start=panel.chain.start, end=panel.chain.end)
    bones = set(chain.bones)
    half = 0.55 * size
    c = 0.5 * (lo + hi)
    lims = (c - half, c + half)
    cur = res.pose
    t_naive = []
    for i in range(max(5, repeat // 3) + 2):
        t = base + d[i]
        t0 = time.perf_counter()
        r = ikteach.solve(sk, cur, t, chain=chain, method="dls", max_iter=100, tol=1e-3, lam=0.1)
        cur = r.pose
        naive_draw(ax, sk, cur, t, bones, lims)
        fig.canvas.draw()
        if i >= 2:
            t_naive.append(time.perf_counter() - t0)
    return {"ours": median_ms(t_ours), "ours_png": median_ms(t_png), "solve": median_ms(t_solve),
            "naive": median_ms(t_naive), "iterations": float(statistics.median(iters))}


def hundred_frame_solve(sk, pose, target):
    chain = ikteach.Chain(sk, start="lowerback", end="rfingers") if "rfingers" in sk.names else None
    res = ikteach.solve(sk, pose, target, chain=chain, method="pinv", step=0.03, tol=1e-9, max_iter=99,
                        record_poses=True, patience=1000)
    assert res.history.poses is not None and len(res.history.poses) == 100, res
    return res


def bench_animation(res) -> dict[str, float]:
    t0 = time.perf_counter()
    html = ikteach.to_html(ikteach.animate_solve(res), progress=False)
    t_ours = time.perf_counter() - t0
    assert html.count('frames[') >= 100
    sk = res.chain.skeleton
    poses = res.history.poses
    lo, hi = ikteach.forward_kinematics(sk, poses).bounding_box()
    half = 0.55 * float(np.max(hi - lo))
    c = 0.5 * (lo + hi)
    fig = new_figure((5.0, 5.0), 80, pyplot=False)
    ax = fig.add_subplot(projection="3d")
    bones = set(res.chain.bones)

    def frame(k: int) -> list:
        naive_draw(ax, sk, ikteach.Pose(sk, poses[k]), res.target[0], bones, (c - half, c + half))
        return []

    t0 = time.perf_counter()
    anim = FuncAnimation(fig, frame, frames=len(poses), interval=100)
    html2 = anim.to_jshtml()
    t_naive = time.perf_counter() - t0
    assert html2.count('frames[') >= 100
    return {"ours": t_ours, "naive": t_naive}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=60, help="slider updates to time (default 60)")
    ap.add_argument("--data", type=Path, default=DEFAULT_DATA)
    ap.add_argument("--no-animation", action="store_true", help="skip the (slower) animation benchmark")
    args = ap.parse_args(argv)
    label, sk, pose, target = course(args.data)
    s = bench_slider(sk, pose, target, args.repeat)
    print(f"ikteach {ikteach.__version__}, matplotlib {matplotlib.__version__}, backend Agg, "
          f"Python {sys.version.split()[0]}")
    print(f"course chain: {label}, lowerback -> rfingers (19 DOF), dls, warm start; "
          f"figure {FIGSIZE[0]}x{FIGSIZE[1]} in at {DPI} dpi; median {s['iterations']:g} iterations per update")
    rows: list[tuple[str, float, str, bool | None]] = [
        ("slider update, ours (solve + artists + Agg draw)", s["ours"], "<= 33 ms", s["ours"] <= 33.0),
        ("  of which the solve", s["solve"], "", None),
        ("slider update, ours, inline path (+ PNG encode)", s["ours_png"], "", None),
        ("slider update, naive (clear + replot, full axes)", s["naive"], "", None),
    ]
    if not args.no_animation:
        res = hundred_frame_solve(sk, pose, target)
        a = bench_animation(res)
        rows += [
            ("100-frame solve animation to jshtml, ours", 1e3 * a["ours"], "<= 10 s", a["ours"] <= 10.0),
            ("100-frame solve animation to jshtml, naive", 1e3 * a["naive"], "", None),
        ]
    print(f"{'what':<52} {'median':>11}  {'target':<9} ok")
    for name, ms, tgt, ok in rows:
        val = f"{ms / 1e3:8.2f} s " if ms >= 1000 else f"{ms:8.2f} ms"
        print(f"{name:<52} {val:>11}  {tgt:<9} {'' if ok is None else ('yes' if ok else 'NO')}")
    print(f"ratio naive / ours, slider update: {s['naive'] / s['ours']:.1f}x "
          f"({1e3 / s['ours']:.0f} vs {1e3 / s['naive']:.0f} updates per second; inline path "
          f"{1e3 / s['ours_png']:.0f} per second)")
    if not args.no_animation:
        print(f"ratio naive / ours, 100-frame animation: {a['naive'] / a['ours']:.1f}x")
    return 0 if all(ok is not False for *_, ok in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
