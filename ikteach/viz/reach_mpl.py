"""The reach panel's matplotlib view: the fallback (``ReachPanel(..., view="matplotlib")``) and
the way to get figures, GIF and MP4 of the same state.

Two paths: **ipympl** (``%matplotlib widget``, ``live=True``): a live canvas, ``draw_idle``
coalesces redraws into frames; **anything else** (``live=False``): the figure is rendered to a PNG
in an ``ipywidgets.Image`` on every change. Either way the kernel draws pixels (tens of ms per
update); the browser view (:mod:`ikteach.viz.skeleton_view`) sends numbers instead.
"""

from __future__ import annotations

import io

import ipywidgets as W
import matplotlib
import numpy as np
from matplotlib.figure import Figure
from numpy.typing import ArrayLike, NDArray

from ..kinematics.chain import Chain
from ..kinematics.fk import forward_kinematics
from .draw import SkeletonArtist, new_figure
from .reach_state import ReachState

__all__ = ["MatplotlibView", "is_ipympl"]

Box = tuple[NDArray[np.float64], NDArray[np.float64]]


def is_ipympl() -> bool:
    """The ipympl backend is active (``%matplotlib widget``)."""
    b = matplotlib.get_backend().lower()
    return "ipympl" in b or b in ("widget", "module://ipympl.backend_nbagg")


def _figure(live: bool, figsize: tuple[float, float], dpi: float) -> Figure:
    if not live:
        return new_figure(figsize, dpi, pyplot=False)
    import matplotlib.pyplot as plt

    with plt.ioff():
        fig = plt.figure(figsize=figsize, dpi=dpi)
    for attr in ("header_visible", "footer_visible", "toolbar_visible", "resizable"):
        if hasattr(fig.canvas, attr):
            setattr(fig.canvas, attr, False)
    return fig


class MatplotlibView:
    """A :class:`~ikteach.SkeletonArtist` on lean 3D axes showing a :class:`ReachState`."""

    def __init__(self, state: ReachState, live: bool, figsize: tuple[float, float] = (5.0, 4.6), dpi: float = 80,
                 names: bool = False, *, offscreen: bool = False) -> None:
        self.state = state
        self.live = bool(live) and not offscreen
        self.fig = _figure(self.live, figsize, dpi)
        ax = self.fig.add_subplot(projection="3d")
        self.artist = SkeletonArtist(state.sk, state.pose, ax=ax, chain=state.chain, target=state.target,
                                     lean=True, names=names, bounds=self._view_box(state.target))
        self.artist.show_error(True)
        self.widget: W.DOMWidget | None = None
        if offscreen:
            return
        w: W.DOMWidget = (self.fig.canvas if self.live else  # ipympl's Canvas is a DOMWidget
                          W.Image(format="png", layout=W.Layout(width=f"{int(figsize[0] * dpi)}px",
                                                                max_width="100%", height="auto")))
        w.add_class("ikteach-skeleton")
        self.widget = w

    def _view_box(self, t: NDArray[np.float64]) -> Box:
        lo, hi = forward_kinematics(self.state.sk, self.state.pose).bounding_box()
        pad = 0.05 * self.state.size
        return np.minimum(lo, t) - pad, np.maximum(hi, t) + pad

    def _keep_in_view(self, t: NDArray[np.float64]) -> None:
        """Re-aim the camera only when the target leaves the view (a still camera otherwise)."""
        b = self.artist._bounds
        if b is None or np.any(t < b[0]) or np.any(t > b[1]):
            lo, hi = self._view_box(t)
            if b is not None:
                lo, hi = np.minimum(lo, b[0]), np.maximum(hi, b[1])
            self.artist.frame((lo, hi))

    def show(self, theta: ArrayLike, target: NDArray[np.float64], redraw: bool = True) -> None:
        """Draw pose ``theta`` with ``target`` (re-aiming only if the target left the view)."""
        self._keep_in_view(target)
        self.artist.update(np.asarray(theta, dtype=float), target)
        if redraw:
            self.redraw()

    def set_chain(self, chain: Chain) -> None:
        self.artist.set_chain(chain)

    def redraw(self) -> None:
        """Show the current state: ``draw_idle`` on a live canvas (coalesced), else a PNG image."""
        if self.live:
            self.fig.canvas.draw_idle()
        elif isinstance(self.widget, W.Image):
            buf = io.BytesIO()
            self.fig.savefig(buf, format="png")
            self.widget.value = buf.getvalue()

    def render(self) -> NDArray[np.uint8]:
        """Draw with Agg now and return the pixels ``(h, w, 4)``."""
        return self.artist.render()
