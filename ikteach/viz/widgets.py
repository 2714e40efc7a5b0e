"""``ReachPanel``: drag a target, watch the skeleton reach for it (ipywidgets + matplotlib).

Every change (a target slider, the start/end bone, the method, ``step``, ``λ``, ``tol``,
``max_iter``) solves IK **from the current pose** (warm start) with :func:`ikteach.solve`, moves the
drawn skeleton (:class:`~ikteach.draw.SkeletonArtist`, lean 3D axes), redraws the error curve
``|e_k|`` of that solve and writes a readout (iterations, final error, the result's reason).

Two display paths:

* **ipympl** (``%matplotlib widget``): the figures are live canvases, sliders send every movement
  (``continuous_update=True``) and ``draw_idle`` coalesces the redraws into frames;
* **anything else** (the inline backend, Voilà, a script): the figures are rendered to PNG
  images in ``ipywidgets.Image`` and sliders update on release (``continuous_update=False``).

Headless use is the same object: setting a control's ``value`` in Python runs the same callback,
``panel.set_target(x, y, z)`` solves to a point, ``panel.result`` is the last ``IKResult``.
A bad value (NaN, out of range) shows a message and keeps the last good pose on screen.
"""

from __future__ import annotations

import html
import io
import math
import time
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import ipywidgets as W
import matplotlib
import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import IKTeachError
from ..kinematics.chain import Chain, default_chain_bones
from ..kinematics.fk import forward_kinematics
from ..model.skeleton import Pose, Skeleton
from .draw import SkeletonArtist, length_unit, new_figure

__all__ = ["ReachPanel", "default_chain_bones", "error_curve_svg", "fmt_number"]

READOUT_CLASS = "ikteach-readout"
MESSAGE_CLASS = "ikteach-message"


def fmt_number(v: float) -> str:
    """Plain ASCII number for readouts: ``0.000812``, ``1.5e-07``, ``12`` (no U+2212, no HTML)."""
    if not math.isfinite(v):
        return str(v)
    if v == int(v) and abs(v) < 1e15:
        return str(int(v))
    return f"{v:.4g}"


def error_curve_svg(errors: ArrayLike, tol: float | None = None, unit: str = "m", *, marker: int | None = None,
                    width: int = 330, height: int = 200, title: str = "error of the last solve") -> str:
    """``|e_k|`` against iteration ``k`` on a log axis, as a small self-contained SVG (plain ASCII labels).

    ``marker``: the iteration to mark (default the last). Decade ticks are labelled ``1e-3``.
    """
    e = np.maximum(np.asarray(errors, dtype=float).reshape(-1), 1e-16)
    e = e[np.isfinite(e)] if len(e) else e
    L, R, T, B = 52, 10, 22, 34
    pw, ph = width - L - R, height - T - B
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'viewBox="0 0 {width} {height}" font-family="sans-serif" font-size="10">',
           f'<text x="{L + pw / 2:.1f}" y="14" text-anchor="middle" font-size="11">{html.escape(title)}</text>',
           f'<rect x="{L}" y="{T}" width="{pw}" height="{ph}" fill="white" stroke="#444" stroke-width="0.8"/>']
    ylab = html.escape(f"error |t - x| ({unit})")
    out.append(f'<text transform="translate(12,{T + ph / 2:.1f}) rotate(-90)" text-anchor="middle">{ylab}</text>')
    out.append(f'<text x="{L + pw / 2:.1f}" y="{height - 4}" text-anchor="middle">iteration k</text>')
    if len(e) == 0:
        out.append(f'<text x="{L + pw / 2:.1f}" y="{T + ph / 2:.1f}" text-anchor="middle" fill="#777">'
                   "no solve yet</text></svg>")
        return "".join(out)
    vals = np.append(e, tol) if tol else e
    d0 = int(np.floor(np.log10(vals.min()))) - (1 if tol else 0)
    d1 = max(int(np.ceil(np.log10(vals.max()))), d0 + 1)
    n = max(len(e) - 1, 1)

    def px(k: float) -> float:
        return L + pw * k / n

    def py(v: float) -> float:
        return T + ph * (d1 - np.log10(v)) / (d1 - d0)

    stride = max(1, int(np.ceil((d1 - d0) / 5)))
    for d in range(d0, d1 + 1, stride):
        y = py(10.0**d)
        out.append(f'<line x1="{L}" x2="{L + pw}" y1="{y:.1f}" y2="{y:.1f}" stroke="#e3e3e3"/>')
        out.append(f'<text x="{L - 4}" y="{y + 3:.1f}" text-anchor="end">1e{d}</text>')
    xt = np.unique(np.round(np.linspace(0, n, min(n, 5) + 1)).astype(int))
    for k in xt:
        out.append(f'<text x="{px(k):.1f}" y="{T + ph + 13}" text-anchor="middle">{k}</text>')
    if tol:
        y = py(tol)
        out.append(f'<line x1="{L}" x2="{L + pw}" y1="{y:.1f}" y2="{y:.1f}" stroke="#666" stroke-dasharray="3,3"/>')
        out.append(f'<text x="{L + pw - 3}" y="{y - 3:.1f}" text-anchor="end" fill="#666">tol</text>')
    if len(e) > 1:
        pts = " ".join(f"{px(k):.1f},{py(v):.1f}" for k, v in enumerate(e))
    else:
        pts = f"{px(0):.1f},{py(e[0]):.1f} {px(n):.1f},{py(e[0]):.1f}"
    out.append(f'<polyline points="{pts}" fill="none" stroke="#1f77b4" stroke-width="1.6"/>')
    km = len(e) - 1 if marker is None else int(min(max(marker, 0), len(e) - 1))
    out.append(f'<circle cx="{px(km):.1f}" cy="{py(e[km]):.1f}" r="3.5" fill="#d62728"/>')
    out.append(f'<text x="{L + 4}" y="{T + 12}" fill="#1f77b4">|e_k|</text>')
    out.append("</svg>")
    return "".join(out)


def _is_ipympl() -> bool:
    b = matplotlib.get_backend().lower()
    return "ipympl" in b or b in ("widget", "module://ipympl.backend_nbagg")


class ReachPanel:
    """The live reach widget (DESIGN.md §5): ``ReachPanel(sk, pose, start="lowerback", end="rfingers")``.

    Parameters
    ----------
    sk, pose
        Skeleton and start pose (default the rest pose). ``reset`` returns to this pose.
    start, end
        Chain bones; when the skeleton has no such bones, :func:`default_chain_bones` picks them.
    method
        A name in :data:`ikteach.METHODS` (every rule in :data:`ikteach.SOLVERS`, and ``ccd``).
    target
        Initial target (skeleton units); default a reachable point near the end bone.
    step, lam, tol, max_iter
        Initial solver settings (``θ ← θ + step·Δθ``; damping λ in length units; stop at
        ``|e| < tol`` length units; at most ``max_iter`` iterations per change).
    live
        ``True``: ipympl canvases and continuous slider updates; ``False``: PNG images, update on
        release; ``None``: ``True`` exactly when the ipympl backend is active.
    figsize, dpi
        Size of the skeleton view (the error curve is smaller).
    solve_kw
        More keyword arguments for :func:`ikteach.solve` (``limits=True``, ``clamp_angle=…``).
    """

    def __init__(self, sk: Skeleton, pose: Pose | ArrayLike | None = None, start: str | None = "lowerback",
                 end: str | None = "rfingers", method: str = "dls", *, target: ArrayLike | None = None,
                 step: float = 1.0, lam: float = 0.1, tol: float = 1e-3, max_iter: int = 100,
                 live: bool | None = None, figsize: tuple[float, float] = (5.0, 4.6), dpi: float = 80,
                 names: bool = False, **solve_kw: Any) -> None:
        from ..ik.rules import METHODS

        self.sk = sk
        th = np.zeros(sk.n_dof) if pose is None else (pose.theta if isinstance(pose, Pose) else
                                                      np.asarray(pose, dtype=float))
        self.pose0 = Pose(sk, np.array(th, dtype=float))
        self.pose = self.pose0
        self.result: Any = None
        self.live = _is_ipympl() if live is None else bool(live)
        self.solve_kw = solve_kw
        self.unit = length_unit(sk)
        s, e = default_chain_bones(sk, start, end)
        self.chain = Chain(sk, start=s, end=e)
        fk0 = forward_kinematics(sk, self.pose0)
        lo, hi = fk0.bounding_box()
        self.size = float(np.max(hi - lo)) or 1.0
        if target is None:
            from ..course.setup import reachable_target

            t0 = reachable_target(sk, self.pose0, s, e, spread=0.25)
        else:
            t0 = np.asarray(target, dtype=float).reshape(3)
        self._quiet = 0
        self._messages: dict[str, str] = {}
        self.n_solves = 0
        self.last_solve_ms = float("nan")

        # -- target sliders: the skeleton's box, grown to hold the chain's reach and the target
        pivot = fk0.start_of(self.chain.first_pivot)
        blo = np.minimum.reduce([lo, pivot - self.chain.reach, t0])
        bhi = np.maximum.reduce([hi, pivot + self.chain.reach, t0])
        pad = 0.1 * self.size
        blo, bhi = blo - pad, bhi + pad
        sstep = float(10 ** np.floor(np.log10(self.size / 400)))
        digits = max(0, int(-np.floor(np.log10(sstep))))
        self.bounds = (blo, bhi)
        cu = self.live
        style = {"description_width": "70px"}
        wide = W.Layout(width="360px")
        self.x, self.y, self.z = (
            W.FloatSlider(value=float(t0[k]), min=float(t0[k] - np.ceil((t0[k] - blo[k]) / sstep) * sstep),
                          max=float(t0[k] + np.ceil((bhi[k] - t0[k]) / sstep) * sstep), step=sstep,
                          description=f"target {'xyz'[k]}", continuous_update=cu, readout_format=f".{digits}f",
                          style=style, layout=wide)
            for k in range(3))
        # -- chain and solver
        self.start_w = W.Dropdown(options=list(sk.names), value=s, description="start bone", style=style,
                                  layout=W.Layout(width="250px"))
        self.end_w = W.Dropdown(options=list(sk.names), value=e, description="end bone", style=style,
                                layout=W.Layout(width="250px"))
        self.method_w = W.Dropdown(options=list(METHODS), value=method, description="method", style=style,
                                   layout=W.Layout(width="250px"))
        small = W.Layout(width="200px")
        # 12 significant digits: 0.1 * R shows as 0.123, not 0.12300000000000001 (a change below 1e-12)
        step, lam, tol = (float(f"{float(v):.12g}") for v in (step, lam, tol))
        self.step_w = W.FloatText(value=step, description="step", style=style, layout=small,
                                  tooltip="θ ← θ + step·Δθ (dimensionless)")
        self.lam_w = W.FloatText(value=lam, description=f"λ ({self.unit})", style=style, layout=small,
                                 tooltip="damping λ of dls / dls_svd / lm_chan")
        self.tol_w = W.FloatText(value=float(tol), description=f"tol ({self.unit})", style=style, layout=small,
                                 tooltip="stop when |e| < tol")
        self.max_iter_w = W.IntText(value=int(max_iter), description="max iter", style=style, layout=small)
        # -- buttons and playback
        self.solve_button = W.Button(description="solve", icon="crosshairs", tooltip="solve from the current pose",
                                     layout=W.Layout(width="95px"))
        self.iterate_button = W.Button(description="1 iteration", tooltip="one iteration from the current pose",
                                       layout=W.Layout(width="95px"))
        self.reset_button = W.Button(description="reset", icon="undo", tooltip="back to the start pose",
                                     layout=W.Layout(width="95px"))
        self.play_button = W.Button(description="play", icon="play", tooltip="replay the last solve",
                                    layout=W.Layout(width="95px"))
        self.player = W.Play(value=0, min=0, max=0, interval=80, description="play")
        self.frame_w = W.IntSlider(value=0, min=0, max=0, description="iteration", style=style,
                                   continuous_update=True, layout=W.Layout(width="300px"))
        W.jslink((self.player, "value"), (self.frame_w, "value"))
        self.player.observe(self._on_player, names="value")
        self.readout = W.HTML(value="", layout=W.Layout(min_height="2.6em"))
        self.readout.add_class(READOUT_CLASS)
        self.message = W.HTML(value="")
        self.message.add_class(MESSAGE_CLASS)

        self._good: dict[str, Any] = {"step": float(step), "lam": float(lam), "tol": float(tol),
                                      "max_iter": int(max_iter), "method": method,
                                      "target": np.array(t0, dtype=float)}
        self.controls: dict[str, Any] = {
            "x": self.x, "y": self.y, "z": self.z, "start": self.start_w, "end": self.end_w,
            "method": self.method_w, "step": self.step_w, "lam": self.lam_w, "tol": self.tol_w,
            "max_iter": self.max_iter_w,
        }
        # -- figures
        self._make_figures(figsize, dpi, names)
        # -- wiring
        for w in (self.x, self.y, self.z):
            w.observe(self._on_target, names="value")
        self.start_w.observe(self._on_chain, names="value")
        self.end_w.observe(self._on_chain, names="value")
        for key in ("method", "step", "lam", "tol", "max_iter"):
            self.controls[key].observe(lambda ch, key=key: self._on_param(key, ch["new"]), names="value")
        self.frame_w.observe(self._on_frame, names="value")
        self.solve_button.on_click(lambda _: self.solve())
        self.iterate_button.on_click(lambda _: self.iterate())
        self.reset_button.on_click(lambda _: self.reset())
        self.play_button.on_click(lambda _: self.play())
        self._write_readout(None)
        self._show_errors(np.zeros(0))
        self._redraw()
        self.widget = self._layout()

    # -- figures --------------------------------------------------------------------------------
    def _make_figures(self, figsize: tuple[float, float], dpi: float, names: bool) -> None:
        if self.live:
            import matplotlib.pyplot as plt

            with plt.ioff():
                fig = plt.figure(figsize=figsize, dpi=dpi)
            c = fig.canvas
            for attr, v in (("header_visible", False), ("footer_visible", False), ("toolbar_visible", False),
                            ("resizable", False)):
                if hasattr(c, attr):
                    setattr(c, attr, v)
        else:
            fig = new_figure(figsize, dpi, pyplot=False)
        ax = fig.add_subplot(projection="3d")
        self.artist = SkeletonArtist(self.sk, self.pose, ax=ax, chain=self.chain, target=self._good["target"],
                                     lean=True, names=names, bounds=self._view_box(self._good["target"]))
        self.artist.show_error(True)
        self.fig = fig
        if self.live:
            self.view: Any = fig.canvas
        else:
            self.view = W.Image(format="png", layout=W.Layout(width=f"{int(figsize[0] * dpi)}px"))
        self.view.add_class("ikteach-skeleton")
        # the error curve is a small SVG drawn here (a matplotlib 2D axes with log ticks costs
        # 15-40 ms a redraw, more than the whole skeleton; this costs well under 1 ms)
        self.error_curve = W.HTML(value="")
        self.error_curve.add_class("ikteach-error-curve")
        self.errors: NDArray[np.float64] = np.zeros(0)

    def _layout(self) -> W.Widget:
        right = W.VBox([self.error_curve, self.readout, self.message], layout=W.Layout(width="340px"))
        controls = W.HBox([
            W.VBox([self.x, self.y, self.z]),
            W.VBox([self.start_w, self.end_w, self.method_w]),
            W.VBox([self.step_w, self.lam_w, self.tol_w, self.max_iter_w]),
        ])
        buttons = W.HBox([self.solve_button, self.iterate_button, self.reset_button, self.play_button,
                          self.player, self.frame_w])
        box = W.VBox([W.HBox([self.view, right]), controls, buttons])
        box.add_class("ikteach-reach-panel")
        return box

    def _ipython_display_(self) -> None:
        from IPython.display import display

        display(self.widget)

    # -- drawing --------------------------------------------------------------------------------
    def _show_errors(self, errs: NDArray[np.float64], k: int | None = None) -> None:
        self.errors = np.asarray(errs, dtype=float)
        self.error_curve.value = error_curve_svg(self.errors, self._good["tol"], self.unit, marker=k)

    def _view_box(self, t: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        lo, hi = forward_kinematics(self.sk, self.pose).bounding_box()
        pad = 0.05 * self.size
        return np.minimum(lo, t) - pad, np.maximum(hi, t) + pad

    def _keep_in_view(self, t: NDArray[np.float64]) -> None:
        """Re-aim the camera only when the target leaves the view (a still camera otherwise)."""
        b = self.artist._bounds
        if b is None or np.any(t < b[0]) or np.any(t > b[1]):
            lo, hi = self._view_box(t)
            if b is not None:
                lo, hi = np.minimum(lo, b[0]), np.maximum(hi, b[1])
            self.artist.frame((lo, hi))

    def _redraw(self) -> None:
        """Show the current state: ``draw_idle`` on a live canvas (coalesced), else a PNG image."""
        if self.live:
            self.fig.canvas.draw_idle()
            return
        buf = io.BytesIO()
        self.fig.savefig(buf, format="png")
        self.view.value = buf.getvalue()

    def render(self) -> NDArray[np.uint8]:
        """Draw the skeleton view with Agg now and return its pixels ``(h, w, 4)`` (for tests)."""
        return self.artist.render()

    # -- messages -------------------------------------------------------------------------------
    def _set_message(self, key: str, text: str | None) -> None:
        if text is None:
            self._messages.pop(key, None)
        else:
            self._messages[key] = text
        if self._messages:
            items = "".join(f"<div>{html.escape(m)}</div>" for m in self._messages.values())
            self.message.value = f'<div style="color:#b00020">{items}</div>'
        else:
            self.message.value = ""

    @property
    def message_text(self) -> str:
        """The messages now shown (plain text; empty when all values are good)."""
        return " | ".join(self._messages.values())

    def _write_readout(self, res: Any, note: str = "") -> None:
        if res is None:
            text = note or "move a target slider or press solve"
            self.readout_text = text
            self.readout.value = f'<span class="ikteach-readout-text">{html.escape(text)}</span>'
            return
        parts = [("iterations", str(res.iterations)), ("error", fmt_number(res.error)),
                 ("reason", res.reason), ("method", res.method), ("time", f"{self.last_solve_ms:.1f} ms")]
        self.readout_text = " | ".join(f"{k}: {v}" for k, v in parts) + (f" | {note}" if note else "")
        spans = " | ".join(f'{k}: <span class="ikteach-{k}">{html.escape(v)}</span>' for k, v in parts)
        self.readout.value = (f'<span class="ikteach-readout-text">{spans}'
                              f'{" | " + html.escape(note) if note else ""}</span>')

    @contextmanager
    def _hold(self) -> Iterator[None]:
        self._quiet += 1
        try:
            yield
        finally:
            self._quiet -= 1

    # -- validation -----------------------------------------------------------------------------
    def _check(self, key: str, v: Any) -> Any:
        """The value, or a ``ValueError`` with the message to show."""
        names = {"step": "step", "lam": "damping λ", "tol": "tol", "max_iter": "max iter"}
        if key == "method":
            from ..ik.rules import METHODS

            if v not in METHODS:
                raise ValueError(f"unknown method {v!r}")
            return v
        try:
            f = float(v)
        except (TypeError, ValueError):
            raise ValueError(f"{names[key]} must be a number, got {v!r}") from None
        if not math.isfinite(f):
            raise ValueError(f"{names[key]} must be a finite number, got {v!r}; keeping {self._good[key]}")
        lim = {"step": (0.0, 10.0, False), "lam": (0.0, 10.0 * self.size, True),
               "tol": (0.0, 0.5 * self.size, False), "max_iter": (1, 100000, True)}[key]
        lo, hi, closed = lim
        ok = (lo <= f if closed else lo < f) and f <= hi
        if not ok:
            lo_s = f"[{fmt_number(lo)}" if closed else f"({fmt_number(lo)}"
            raise ValueError(f"{names[key]} = {fmt_number(f)} is out of range {lo_s}, {fmt_number(hi)}]; "
                             f"keeping {fmt_number(self._good[key])}")
        return int(f) if key == "max_iter" else f

    def _check_target(self, t: ArrayLike) -> NDArray[np.float64]:
        a = np.asarray(t, dtype=float).reshape(3)
        if not np.all(np.isfinite(a)):
            raise ValueError(f"the target must be finite numbers, got ({', '.join(fmt_number(v) for v in a)}); "
                             "keeping the last good pose")
        lo = np.array([self.x.min, self.y.min, self.z.min])
        hi = np.array([self.x.max, self.y.max, self.z.max])
        bad = (a < lo - 1e-12) | (a > hi + 1e-12)
        if bad.any():
            k = int(np.flatnonzero(bad)[0])
            raise ValueError(f"target {'xyz'[k]} = {fmt_number(a[k])} is outside the slider range "
                             f"[{fmt_number(lo[k])}, {fmt_number(hi[k])}] ({self.unit}); keeping the last good pose")
        return a

    # -- callbacks ------------------------------------------------------------------------------
    def _on_target(self, change: Any) -> None:
        if self._quiet:
            return
        try:
            t = self._check_target([self.x.value, self.y.value, self.z.value])
        except ValueError as exc:
            self._set_message("target", str(exc))
            return
        self._set_message("target", None)
        if np.allclose(t, self._good["target"], rtol=0, atol=1e-9 * self.size) and self.result is not None:
            return  # a browser snapping the value onto the slider grid
        self._good["target"] = t
        self._solve()

    def _on_param(self, key: str, value: Any) -> None:
        if self._quiet:
            return
        try:
            v = self._check(key, value)
        except ValueError as exc:
            self._set_message(key, str(exc))
            return
        self._set_message(key, None)
        self._good[key] = v
        self._solve()

    def _on_chain(self, change: Any) -> None:
        if self._quiet:
            return
        try:
            ch = Chain(self.sk, start=self.start_w.value, end=self.end_w.value)
        except (IKTeachError, ValueError) as exc:
            self._set_message("chain", f"cannot use {self.start_w.value} → {self.end_w.value}: {exc}; "
                                       f"keeping {self.chain.start} → {self.chain.end}")
            return
        self._set_message("chain", None)
        self.chain = ch
        self.artist.set_chain(ch)
        self._solve()

    def _on_frame(self, change: Any) -> None:
        """Show iteration ``k`` of the last solve (the play button / scrubber; not a new solve)."""
        if self._quiet or self.result is None or self.result.history.poses is None:
            return
        poses = self.result.history.poses
        k = int(min(max(change["new"], 0), len(poses) - 1))
        self.artist.update(poses[k])
        self._show_errors(self.result.history.error, k)
        self._redraw()

    def _on_player(self, change: Any) -> None:
        # jslink drives the slider in the browser; in plain Python keep them together too
        if self.frame_w.value != change["new"]:
            self.frame_w.value = change["new"]

    # -- actions (also the public API) ----------------------------------------------------------
    def _solve(self, max_iter: int | None = None) -> Any:
        from ..ik.solve import solve

        g = self._good
        t0 = time.perf_counter()
        try:
            res = solve(self.sk, self.pose, g["target"], chain=self.chain, method=g["method"], step=g["step"],
                        tol=g["tol"], max_iter=g["max_iter"] if max_iter is None else max_iter, lam=g["lam"],
                        record_poses=True, **self.solve_kw)
        except (IKTeachError, ValueError, np.linalg.LinAlgError) as exc:
            self._set_message("solve", f"the solve failed: {exc}; keeping the last good pose")
            return None
        self.last_solve_ms = 1e3 * (time.perf_counter() - t0)
        if not np.all(np.isfinite(res.pose.theta)):
            self._set_message("solve", "the solve produced a non-finite pose; keeping the last good pose")
            return None
        self._set_message("solve", None)
        self.result = res
        self.pose = res.pose
        self.n_solves += 1
        self._keep_in_view(g["target"])
        self.artist.update(res.pose, g["target"])
        self._show_errors(res.history.error)
        n = len(res.history.error) - 1
        with self._hold():
            self.player.playing = False
            self.player.max = n
            self.frame_w.max = n
            self.player.value = n
            self.frame_w.value = n
        self._write_readout(res)
        self._redraw()
        return res

    def set_target(self, x: float, y: float, z: float) -> Any:
        """Move the target sliders to ``(x, y, z)`` and solve once (the sliders' own callback path).

        Returns the new ``IKResult``, or ``None`` when the point is not finite or outside the slider
        ranges (then the panel shows a message and keeps the last good pose).
        """
        try:
            t = self._check_target([x, y, z])
        except ValueError as exc:
            self._set_message("target", str(exc))
            return None
        self._set_message("target", None)
        with self._hold(), self.x.hold_trait_notifications(), self.y.hold_trait_notifications(), \
                self.z.hold_trait_notifications():
            self.x.value, self.y.value, self.z.value = (float(v) for v in t)
        self._good["target"] = t
        return self._solve()

    @property
    def settings(self) -> dict[str, Any]:
        """The settings the next solve uses (the last good value of each control): ``step``, ``lam``,
        ``tol``, ``max_iter``, ``method`` and ``target``."""
        out = dict(self._good)
        out["target"] = np.array(self._good["target"])
        return out

    @property
    def target(self) -> NDArray[np.float64]:
        """The target now used (skeleton units)."""
        return np.array(self._good["target"])

    def solve(self) -> Any:
        """Solve from the current pose with the current settings (the *solve* button)."""
        return self._solve()

    def iterate(self) -> Any:
        """One iteration from the current pose (the *1 iteration* button)."""
        return self._solve(max_iter=1)

    def reset(self) -> None:
        """Back to the start pose; forget the last solve (the *reset* button)."""
        self.pose = self.pose0
        self.result = None
        self.artist.update(self.pose0, self._good["target"])
        with self._hold():
            self.player.playing = False
            self.player.max = self.frame_w.max = 0
            self.player.value = self.frame_w.value = 0
        self._show_errors(np.zeros(0))
        self._write_readout(None, "reset to the start pose")
        self._redraw()

    def play(self) -> bool:
        """Replay the last solve iteration by iteration (the *play* button); ``False`` if none yet."""
        if self.result is None:
            self._write_readout(None, "nothing to play yet: solve first")
            return False
        with self._hold():
            self.player.value = 0
            self.frame_w.value = 0
        self._on_frame({"new": 0})
        self.player.playing = True
        return True

    def __repr__(self) -> str:
        return (f"ReachPanel({self.sk.name!r}, {self.chain.start} → {self.chain.end}, method {self._good['method']!r}, "
                f"{'ipympl' if self.live else 'static images'})")
