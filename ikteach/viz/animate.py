"""Animations of IK solves (iteration by iteration) and of motion clips, for notebooks, docs and slides.

Both builders return a ``matplotlib.animation.FuncAnimation`` whose frames move one
:class:`~ikteach.draw.SkeletonArtist` (lean 3D axes, camera fixed on the whole animation).

* :func:`to_html` gives ``anim.to_jshtml()``: a self-contained player (play, step, scrub) that
  works in a notebook and in the static docs without a kernel (docs/design.md, "The layers");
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
from matplotlib.figure import Figure
from numpy.typing import ArrayLike, NDArray

from ..errors import IKTeachError, ParameterError
from ..ik.result import IKResult
from ..kinematics.fk import forward_kinematics
from ..model.skeleton import Motion, Skeleton
from .draw import ChainLike, SkeletonArtist, length_unit, new_figure
from .style import DPI, MIN_FONT, PALETTE

__all__ = ["animate_solve", "animate_motion", "to_html", "save_animation", "ffmpeg_available", "frame_count"]

PROGRESS_MIN_FRAMES = 50


class SkeletonAnimation(FuncAnimation):
    """A ``FuncAnimation`` that does not draw each frame twice when rendered off screen.

    ``Animation.save`` calls ``canvas.draw_idle()`` after every frame and then ``savefig`` draws it
    again; on a bare Agg canvas (nothing on screen) ``draw_idle`` is a full render, so skip it.
    """

    def _post_draw(self, framedata: Any, blit: bool) -> None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        fig = self._fig  # type: ignore[attr-defined]  # Animation._fig: not in matplotlib's stubs
        if type(fig.canvas) is FigureCanvasAgg and not blit:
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


def _text_pt(dpi: float) -> float:
    """Points for animation text that are as many pixels high as ``MIN_FONT`` points at ``DPI``."""
    return MIN_FONT * DPI / dpi


def _size(figsize: tuple[float, float] | None, px: tuple[float, float], dpi: float) -> tuple[float, float]:
    """``figsize``, or the inches that make ``px`` pixels at ``dpi`` (the same frame at any dpi)."""
    return figsize if figsize is not None else (px[0] / dpi, px[1] / dpi)


def _error_axes(ax2: Any, errs: NDArray[np.float64], method: str, reason: str, iterations: int, unit: str,
                pt: float) -> Any:
    """The ``|e_k|`` curve with its moving marker; log ticks at 1, 2, 5 × 10^k, unlabelled minors."""
    from matplotlib.ticker import LogFormatterSciNotation, LogLocator, NullFormatter

    y = np.where(errs > 0, errs, np.finfo(float).tiny)
    ax2.semilogy(np.arange(len(errs)), y, color=PALETTE[0], lw=1.6, label=f"|e| ({method})")
    (marker,) = ax2.semilogy([0], [y[0]], "o", color=PALETTE[3], ms=7, label="this frame")
    ax2.yaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0), numticks=12))
    ax2.yaxis.set_major_formatter(LogFormatterSciNotation(labelOnlyBase=False))
    ax2.yaxis.set_minor_formatter(NullFormatter())
    ax2.set_xlabel("iteration k", fontsize=pt)
    ax2.set_ylabel(f"error |t − x| ({unit})", fontsize=pt)
    ax2.set_title(f"{reason}, {iterations} iterations", fontsize=pt)
    ax2.grid(True, alpha=0.3)
    ax2.legend(fontsize=pt, loc="best")
    ax2.tick_params(labelsize=pt)
    return marker


def animate_solve(result: IKResult, *, error_curve: bool = True, max_frames: int | None = None,
                  interval: float = 120.0, figsize: tuple[float, float] | None = None, dpi: float = 80,
                  show_error: bool = True, names: bool = False, repeat: bool = True,
                  title: str | None = None, freeze: bool = True, elev: float = 12.0, azim: float = -60.0,
                  ground: bool = True, linewidth: float = 2.0) -> FuncAnimation:
    """The iterations of an IK solve: frame ``k`` shows the pose ``θ_k`` before iteration ``k``.

    ``result`` is an ``IKResult`` from ``ikteach.solve(..., record_poses=True)``; there is one frame
    per recorded pose (``iterations + 1``), or ``max_frames`` evenly spread ones (first and last
    kept). ``error_curve`` adds ``|e_k|`` on a log axis with a moving marker (drawn once and reused
    as a picture, ``freeze=True``, which makes frames ~4x cheaper). ``interval`` in ms; ``dpi`` is
    the resolution of every saved frame. The frame is 720 × 360 px (480 × 480 without the curve)
    unless ``figsize`` (inches) says otherwise, and its text as high as 10 pt at 100 dpi at any
    ``dpi``.
    """
    hist = result.history
    if hist.poses is None:
        raise ParameterError("this result has no recorded poses: solve with record_poses=True")
    poses = np.asarray(hist.poses, dtype=float)
    errs = np.asarray(hist.error, dtype=float)
    chain = result.chain
    sk: Skeleton = chain.skeleton
    target = np.asarray(result.target, dtype=float).reshape(-1, 3)
    idx = _frame_indices(len(poses), max_frames)
    unit = length_unit(sk)
    pt = _text_pt(dpi)
    fig = new_figure(_size(figsize, (720, 360) if error_curve else (480, 480), dpi), dpi, pyplot=False)
    ax3 = fig.add_axes((0.0, 0.0, 0.5, 1.0) if error_curve else (0.0, 0.0, 1.0, 1.0), projection="3d")
    art = SkeletonArtist(sk, poses[0], ax=ax3, chain=chain, target=target, lean=True, names=names,
                         bounds=_bounds(sk, poses[idx], target), elev=elev, azim=azim, ground=ground,
                         linewidth=linewidth)
    art.title.set_fontsize(pt)
    art.show_error(show_error)
    head = title or f"{result.method}: {chain.start} → {', '.join(chain.ends)}"
    marker = None
    if error_curve:
        ax2 = fig.add_axes((0.64, 0.17, 0.34, 0.7))
        marker = _error_axes(ax2, errs, result.method, result.reason, result.iterations, unit, pt)
        if freeze:
            _freeze_axes(fig, ax2, [marker])

    def frame(j: int) -> list[Any]:
        k = int(idx[j])
        art.update(poses[k], title=f"{head}\niteration {k}/{len(poses) - 1}, |e| = {errs[k]:.4g} {unit}")
        if marker is not None:
            marker.set_data([k], [max(errs[k], np.finfo(float).tiny)])
        return []

    return _animation(fig, frame, len(idx), interval, repeat, art)


def _animation(fig: Figure, frame: Callable[[int], list[Any]], n: int, interval: float, repeat: bool,
               art: SkeletonArtist) -> FuncAnimation:
    frame(0)
    anim = SkeletonAnimation(fig, frame, frames=n, interval=interval, repeat=repeat, blit=False,
                             cache_frame_data=False)
    anim.artist = art  # type: ignore[attr-defined]
    anim.n_frames = n  # type: ignore[attr-defined]
    return anim


def _frame_targets(target: ArrayLike | None, n_frames: int) -> NDArray[np.float64] | None:
    """Targets per clip frame, ``(n_frames, k, 3)``, from one point, ``(k, 3)`` or per frame."""
    if target is None:
        return None
    t = np.asarray(target, dtype=float)
    if t.shape[-1:] == (3,) and (t.ndim == 1 or (t.ndim == 2 and t.shape[0] != n_frames)):
        t = np.broadcast_to(t.reshape(-1, 3), (n_frames, t.size // 3, 3))
    elif t.ndim == 2:
        t = t[:, None, :]
    if t.ndim != 3 or t.shape[0] != n_frames or t.shape[-1] != 3:
        raise ParameterError(f"target: (3,), (k, 3) or one row per clip frame ({n_frames}, 3); got {t.shape}")
    return t


def animate_motion(sk: Skeleton, motion: Motion, *, skip: int = 1, start: int = 0, stop: int | None = None,
                   chain: ChainLike = None, target: ArrayLike | None = None, interval: float | None = None,
                   figsize: tuple[float, float] | None = None, dpi: float = 80, names: bool = False,
                   repeat: bool = True, title: str | None = None, elev: float = 12.0, azim: float = -60.0,
                   ground: bool = True, linewidth: float = 2.0) -> FuncAnimation:
    """A motion clip, every ``skip``-th frame from ``start`` to ``stop`` (exclusive; 0-based).

    ``target``: a goal to draw, fixed (``(3,)``) or moving (one row per frame of the whole clip,
    ``(n_frames, 3)``), with the error vector from the chain's end to it. ``interval`` defaults to
    real time: ``1000 · frame_time · skip`` ms. The camera frames the whole clip (and its goals)
    and stays still; the floor grid is at the clip's lowest point. The frame is 480 × 480 px
    unless ``figsize`` says otherwise.
    """
    if not (isinstance(skip, (int, np.integer)) and skip >= 1):
        raise ParameterError(f"skip must be a positive integer, got {skip!r}")
    frames = np.arange(motion.n_frames)[start:stop:skip]
    if len(frames) == 0:
        raise ParameterError(
            f"no frames selected (clip has {motion.n_frames}, start={start}, stop={stop}, skip={skip})")
    th = np.asarray(motion.frames, dtype=float)
    goals = _frame_targets(target, motion.n_frames)
    fig = new_figure(_size(figsize, (480, 480), dpi), dpi, pyplot=False)
    ax3 = fig.add_subplot(projection="3d")
    extra = None if goals is None else goals[frames].reshape(-1, 3)
    art = SkeletonArtist(sk, th[frames[0]], ax=ax3, chain=chain, lean=True, names=names,
                         target=None if goals is None else goals[frames[0]],
                         bounds=_bounds(sk, th[frames], extra), elev=elev, azim=azim, ground=ground,
                         linewidth=linewidth)
    art.title.set_fontsize(_text_pt(dpi))
    if goals is not None:
        art.show_error(True)
        art.legend(fontsize=_text_pt(dpi), loc="lower left")
    nums = np.asarray(motion.frame_numbers)
    head = title or (Path(motion.source).name if motion.source else sk.name)

    def frame(j: int) -> list[Any]:
        i = int(frames[j])
        art.update(th[i], None if goals is None else goals[i],
                   title=f"{head}\nframe {int(nums[i])}, t = {i * motion.frame_time:.2f} s")
        return []

    iv = interval if interval is not None else 1000.0 * motion.frame_time * skip
    return _animation(fig, frame, len(frames), iv, repeat, art)


def frame_count(anim: FuncAnimation) -> int:
    """How many frames ``anim`` renders."""
    n = getattr(anim, "n_frames", None)
    if n is not None:
        return int(n)
    return int(anim._save_count or 0)  # type: ignore[attr-defined]  # pragma: no cover - not in the stubs


def _progress(anim: FuncAnimation, progress: bool | None, desc: str) -> tuple[Callable[[int, int], None] | None,
                                                                          Any]:
    n = frame_count(anim)
    if progress is None:
        progress = n > PROGRESS_MIN_FRAMES
    if not progress:
        return None, None
    from tqdm.auto import tqdm  # type: ignore[import-untyped]  # tqdm ships no type hints

    bar = tqdm(total=n, desc=desc, unit="frame", leave=False)

    def cb(i: int, total: int) -> None:
        bar.update(1)

    return cb, bar


def to_html(anim: FuncAnimation, *, progress: bool | None = None, fps: float | None = None,
            default_mode: str | None = None, alt: str = "an animation of the skeleton, frame by frame",
            frame_format: str = "png") -> str:
    """``anim.to_jshtml()``: the frames embedded in a page fragment with matplotlib's player.

    Same output as ``to_jshtml`` (cached on the animation the same way), with a progress bar for
    long renders and no silent frame dropping: the embed limit is raised to fit every frame.
    The frame gets ``alt`` as its text alternative and the frame slider an accessible name (WCAG 2
    1.1.1 and 4.1.2: matplotlib's player has neither). ``frame_format="jpeg"`` embeds JPEG frames
    (about half the bytes of PNG for a skeleton drawing). Show it in a notebook with
    ``IPython.display.HTML(to_html(anim))``.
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
        with tempfile.TemporaryDirectory() as tmp, mpl.rc_context({"animation.embed_limit": 2.0**12,
                                                                   "animation.frame_format": frame_format}):
            path = Path(tmp, "anim.html")
            writer = HTMLWriter(fps=fps,  # type: ignore[arg-type]  # stubs: int; any number works
                                embed_frames=True, default_mode=default_mode)
            anim.save(str(path), writer=writer, progress_callback=cb)
            html = path.read_text()
    finally:
        if bar is not None:
            bar.close()
    html = _accessible(html, alt)
    anim._html_representation = html  # type: ignore[attr-defined]
    return html


def _accessible(html: str, alt: str) -> str:
    """matplotlib's player with a text alternative on its frame and a name on its slider."""
    import html as h

    return (html.replace('<img id="_anim_img', f'<img alt="{h.escape(alt)}" id="_anim_img', 1)
            .replace('<input id="_anim_slider', '<input aria-label="frame" id="_anim_slider', 1))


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
        writer: Any = PillowWriter(fps=fps)  # type: ignore[arg-type]  # stubs: int; any number works
    elif suffix == ".mp4":
        if not ffmpeg_available():
            raise IKTeachError(
                f"cannot write {out.name}: MP4 needs the ffmpeg program, which was not found on PATH "
                "(or in matplotlib's rcParams['animation.ffmpeg_path']). Install ffmpeg "
                "(e.g. apt-get install ffmpeg, conda install ffmpeg), or save as .gif or .html instead.")
        writer = FFMpegWriter(fps=fps, codec="libx264",  # type: ignore[arg-type]  # stubs: int
                              extra_args=["-pix_fmt", "yuv420p"])
    else:
        raise IKTeachError(f"cannot write {out.name}: choose a .gif, .mp4 or .html file")
    cb, bar = _progress(anim, progress, f"writing {out.name}")
    try:
        anim.save(str(out), writer=writer, dpi=anim._fig.dpi, progress_callback=cb)  # type: ignore[attr-defined]
    finally:
        if bar is not None:
            bar.close()
    return out

