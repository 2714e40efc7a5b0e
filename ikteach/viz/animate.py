"""Animations of IK solves (iteration by iteration) and of motion clips, for notebooks, docs and slides.

Both builders return a ``matplotlib.animation.FuncAnimation`` whose frames move one
:class:`~ikteach.draw.SkeletonArtist` (lean 3D axes, camera fixed on the whole animation).

* :func:`to_html` gives ``anim.to_jshtml()``: a self-contained player (play, step, scrub) that
  works in a notebook and in the static docs without a kernel (TOOLCHAIN.md);
* :func:`save` writes ``.gif`` (Pillow), ``.mp4`` (ffmpeg, when installed) or ``.html``.

Long renders show a tqdm progress bar (``progress=None``: when there are more than 50 frames).
"""

from __future__ import annotations

import shutil
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import matplotlib as mpl
import numpy as np
from matplotlib.animation import FFMpegWriter, FuncAnimation, HTMLWriter, PillowWriter
from numpy.typing import NDArray

from ..errors import IKTeachError
from ..kinematics.fk import forward_kinematics
from ..model.skeleton import Motion, Skeleton
from .draw import SkeletonArtist, length_unit, new_figure

__all__ = ["animate_solve", "animate_motion", "to_html", "save_animation", "ffmpeg_available", "frame_count"]

PROGRESS_MIN_FRAMES = 50


class SkeletonAnimation(FuncAnimation):
    """A ``FuncAnimation`` that does not draw each frame twice when rendered off screen.

    ``Animation.save`` calls ``canvas.draw_idle()`` after every frame and then ``savefig`` draws it
    again; on a bare Agg canvas (nothing on screen) ``draw_idle`` is a full render, so skip it.
    """

    def _post_draw(self, framedata: Any, blit: bool) -> None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        if type(self._fig.canvas) is FigureCanvasAgg and not blit:
            return
        super()._post_draw(framedata, blit)  # type: ignore[misc]


def _freeze_axes(fig: Any, ax: Any, keep: list[Any]) -> None:
    """Render ``ax`` once, paste its pixels as a figure image, and draw only ``keep`` from now on.

    A 2D axes with log ticks costs ~40 ms a frame to redraw; its curve never changes during an
    animation, only a marker does. The axes keeps its limits and transforms, so the marker lands on
    the pasted curve. Frames must be saved at ``fig.dpi`` (the animation builders make sure of it).
    """
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    bb = ax.get_tightbbox(r).expanded(1.02, 1.04)
    W, H = fig.canvas.get_width_height()
    x0, x1 = max(int(bb.x0), 0), min(int(np.ceil(bb.x1)), W)
    y0, y1 = max(int(bb.y0), 0), min(int(np.ceil(bb.y1)), H)
    for a in keep:
        a.set_visible(False)
    fig.canvas.draw()
    img = np.asarray(fig.canvas.buffer_rgba())[H - y1:H - y0, x0:x1].copy()  # without the marker
    fig.figimage(img, xo=x0, yo=y0, origin="upper", zorder=-1)
    for child in ax.get_children():
        if child not in keep:
            child.set_visible(False)
    ax.set_axis_off()
    ax.patch.set_visible(False)
    for a in keep:
        a.set_visible(True)


def _frame_indices(n: int, max_frames: int | None) -> NDArray[np.intp]:
    if max_frames is None or n <= max_frames:
        return np.arange(n, dtype=np.intp)
    if max_frames < 2:
        raise ValueError("max_frames must be at least 2")
    return np.unique(np.round(np.linspace(0, n - 1, max_frames)).astype(np.intp))


def _bounds(sk: Skeleton, thetas: NDArray[np.float64], extra: NDArray[np.float64] | None = None
            ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    lo, hi = forward_kinematics(sk, thetas).bounding_box()
    if extra is not None and len(extra):
        lo, hi = np.minimum(lo, extra.min(0)), np.maximum(hi, extra.max(0))
    return lo, hi


def animate_solve(result: Any, *, error_curve: bool = True, max_frames: int | None = None,
                  interval: float = 120.0, figsize: tuple[float, float] | None = None, dpi: float = 80,
                  show_error: bool = True, names: bool = False, repeat: bool = True,
                  title: str | None = None, freeze: bool = True, **artist_kw: Any) -> FuncAnimation:
    """The iterations of an IK solve: frame ``k`` shows the pose ``θ_k`` before iteration ``k``.

    ``result`` is an ``IKResult`` from ``ikteach.solve(..., record_poses=True)``; there is one frame
    per recorded pose (``iterations + 1``), or ``max_frames`` evenly spread ones (first and last
    kept). ``error_curve`` adds ``|e_k|`` on a log axis with a moving marker (drawn once and reused
    as a picture, ``freeze=True``, which makes frames ~4x cheaper). ``interval`` in ms; ``dpi`` is
    the resolution of every saved frame.
    """
    hist = result.history
    if hist.poses is None:
        raise ValueError("this result has no recorded poses: solve with record_poses=True")
    poses = np.asarray(hist.poses, dtype=float)
    errs = np.asarray(hist.error, dtype=float)
    chain = result.chain
    sk: Skeleton = chain.skeleton
    target = np.asarray(result.target, dtype=float).reshape(-1, 3)
    idx = _frame_indices(len(poses), max_frames)
    unit = length_unit(sk)
    fig = new_figure(figsize or ((8.0, 4.0) if error_curve else (5.0, 5.0)), dpi, pyplot=False)
    if error_curve:
        ax3 = fig.add_axes((0.0, 0.0, 0.5, 1.0), projection="3d")
        ax2 = fig.add_axes((0.6, 0.14, 0.37, 0.72))
    else:
        ax3 = fig.add_subplot(projection="3d")
        ax2 = None
    art = SkeletonArtist(sk, poses[0], ax=ax3, chain=chain, target=target, lean=True, names=names,
                         bounds=_bounds(sk, poses[idx], target), **artist_kw)
    art.show_error(show_error)
    head = title or f"{result.method}: {chain.start} → {', '.join(chain.ends)}"
    marker = None
    if ax2 is not None:
        y = np.where(errs > 0, errs, np.finfo(float).tiny)
        ax2.semilogy(np.arange(len(errs)), y, color="C0", lw=1.4, label=f"|e| ({result.method})")
        (marker,) = ax2.semilogy([0], [y[0]], "o", color="C3", ms=6, label="this frame")
        ax2.set_xlabel("iteration k")
        ax2.set_ylabel(f"error |t − x| ({unit})")
        ax2.set_title(f"{result.reason}, {result.iterations} iterations", fontsize=9)
        ax2.grid(True, alpha=0.3)
        ax2.legend(fontsize=7, loc="upper right")
        ax2.tick_params(labelsize=7)

    def frame(j: int) -> list[Any]:
        k = int(idx[j])
        art.update(poses[k], title=f"{head}\niteration {k}/{len(poses) - 1}, |e| = {errs[k]:.4g} {unit}")
        if marker is not None:
            marker.set_data([k], [max(errs[k], np.finfo(float).tiny)])
        return []

    if ax2 is not None and marker is not None and freeze:
        _freeze_axes(fig, ax2, [marker])
    frame(0)
    anim = SkeletonAnimation(fig, frame, frames=len(idx), interval=interval, repeat=repeat, blit=False,
                         cache_frame_data=False)
    anim.artist = art  # type: ignore[attr-defined]
    anim.n_frames = len(idx)  # type: ignore[attr-defined]
    return anim


def animate_motion(sk: Skeleton, motion: Motion, *, skip: int = 1, start: int = 0, stop: int | None = None,
                   chain: Any = None, interval: float | None = None, figsize: tuple[float, float] = (5.0, 5.0),
                   dpi: float = 80, names: bool = False, repeat: bool = True, title: str | None = None,
                   **artist_kw: Any) -> FuncAnimation:
    """A motion clip, every ``skip``-th frame from ``start`` to ``stop`` (exclusive; 0-based).

    ``interval`` defaults to real time: ``1000 · frame_time · skip`` ms. The camera frames the
    whole clip and stays still; the floor grid is at the clip's lowest point.
    """
    if not (isinstance(skip, (int, np.integer)) and skip >= 1):
        raise ValueError(f"skip must be a positive integer, got {skip!r}")
    frames = np.arange(motion.n_frames)[start:stop:skip]
    if len(frames) == 0:
        raise ValueError(f"no frames selected (clip has {motion.n_frames}, start={start}, stop={stop}, skip={skip})")
    th = np.asarray(motion.frames, dtype=float)
    fig = new_figure(figsize, dpi, pyplot=False)
    ax3 = fig.add_subplot(projection="3d")
    art = SkeletonArtist(sk, th[frames[0]], ax=ax3, chain=chain, lean=True, names=names,
                         bounds=_bounds(sk, th[frames]), **artist_kw)
    nums = np.asarray(motion.frame_numbers)
    head = title or (Path(motion.source).name if motion.source else sk.name)

    def frame(j: int) -> list[Any]:
        i = int(frames[j])
        art.update(th[i], title=f"{head}\nframe {int(nums[i])}, t = {i * motion.frame_time:.2f} s")
        return []

    frame(0)
    iv = interval if interval is not None else 1000.0 * motion.frame_time * skip
    anim = SkeletonAnimation(fig, frame, frames=len(frames), interval=iv, repeat=repeat, blit=False,
                         cache_frame_data=False)
    anim.artist = art  # type: ignore[attr-defined]
    anim.n_frames = len(frames)  # type: ignore[attr-defined]
    return anim


def frame_count(anim: FuncAnimation) -> int:
    """How many frames ``anim`` renders."""
    n = getattr(anim, "n_frames", None)
    if n is not None:
        return int(n)
    return int(anim._save_count or 0)  # pragma: no cover


def _progress(anim: FuncAnimation, progress: bool | None, desc: str) -> tuple[Callable[[int, int], None] | None,
                                                                          Any]:
    n = frame_count(anim)
    if progress is None:
        progress = n > PROGRESS_MIN_FRAMES
    if not progress:
        return None, None
    from tqdm.auto import tqdm

    bar = tqdm(total=n, desc=desc, unit="frame", leave=False)

    def cb(i: int, total: int) -> None:
        bar.update(1)

    return cb, bar


def to_html(anim: FuncAnimation, *, progress: bool | None = None, fps: float | None = None,
            default_mode: str | None = None) -> str:
    """``anim.to_jshtml()``: the frames embedded as PNG in a page fragment with matplotlib's player.

    Same output as ``to_jshtml`` (cached on the animation the same way), with a progress bar for
    long renders and no silent frame dropping: the embed limit is raised to fit every frame.
    Show it in a notebook with ``IPython.display.HTML(to_html(anim))``.
    """
    cached = getattr(anim, "_html_representation", None)
    if cached is not None:
        return str(cached)
    if fps is None:
        fps = 1000.0 / anim._interval  # type: ignore[attr-defined]
    if default_mode is None:
        default_mode = "loop" if getattr(anim, "_repeat", False) else "once"
    cb, bar = _progress(anim, progress, "rendering HTML")
    try:
        with tempfile.TemporaryDirectory() as tmp, mpl.rc_context({"animation.embed_limit": 2.0**12}):
            path = Path(tmp, "anim.html")
            writer = HTMLWriter(fps=fps, embed_frames=True, default_mode=default_mode)
            anim.save(str(path), writer=writer, progress_callback=cb)
            html = path.read_text()
    finally:
        if bar is not None:
            bar.close()
    anim._html_representation = html  # type: ignore[attr-defined]
    return html


def ffmpeg_available() -> bool:
    """Whether matplotlib can find ffmpeg (``rcParams["animation.ffmpeg_path"]`` or ``PATH``)."""
    try:
        return bool(FFMpegWriter.isAvailable())
    except Exception:  # pragma: no cover - broken ffmpeg path
        return shutil.which("ffmpeg") is not None


def save_animation(anim: FuncAnimation, path: str | Path, *, fps: float | None = None,
                   progress: bool | None = None) -> Path:
    """Write ``anim`` to ``path`` by its suffix: ``.gif`` (Pillow), ``.mp4`` (ffmpeg), ``.html``.

    ``.html`` is a page holding :func:`to_html`'s player. ``.mp4`` needs the ``ffmpeg`` program;
    without it an :class:`~ikteach.IKTeachError` says so (and that ``.gif``/``.html`` need nothing).
    """
    out = Path(path)
    suffix = out.suffix.lower()
    if fps is None:
        fps = 1000.0 / anim._interval  # type: ignore[attr-defined]
    if suffix == ".html":
        body = to_html(anim, progress=progress, fps=fps)
        out.write_text("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>"
                       f"{out.stem}</title></head>\n<body>\n{body}\n</body></html>\n", encoding="utf-8")
        return out
    if suffix == ".gif":
        writer: Any = PillowWriter(fps=fps)
    elif suffix == ".mp4":
        if not ffmpeg_available():
            raise IKTeachError(
                f"cannot write {out.name}: MP4 needs the ffmpeg program, which was not found on PATH "
                "(or in matplotlib's rcParams['animation.ffmpeg_path']). Install ffmpeg "
                "(e.g. apt-get install ffmpeg, conda install ffmpeg), or save as .gif or .html instead.")
        writer = FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])
    else:
        raise IKTeachError(f"cannot write {out.name}: choose a .gif, .mp4 or .html file")
    cb, bar = _progress(anim, progress, f"writing {out.name}")
    try:
        anim.save(str(out), writer=writer, dpi=anim._fig.dpi, progress_callback=cb)  # type: ignore[attr-defined]
    finally:
        if bar is not None:
            bar.close()
    return out

