"""One figure style for a lecture hall: large type, distinct colours, figures that fit the column.

The course site shows a figure at its natural width up to a column of about 750 px and shrinks
wider ones. A figure of at most :data:`FIGURE_WIDTH` inches at :data:`DPI` dots per inch is never
shrunk, and with no text smaller than :data:`MIN_FONT` points every text is at least
``MIN_FONT · DPI / 72 ≈ 14`` px high (font size; capital letters ≈ 10 px) when projected.

:func:`lecture_style` sets these as matplotlib's defaults (notebooks call it once at the top);
the plotting functions of :mod:`ikteach.viz.plots` and :mod:`ikteach.viz.draw` use the same sizes
explicitly, so they look the same without it. :func:`smallest_text_px` measures a figure.
"""

from __future__ import annotations

from typing import Any

from cycler import cycler
from matplotlib.figure import Figure
from matplotlib.text import Text

__all__ = [
    "COLUMN_PX", "DPI", "FIGURE_WIDTH", "MIN_FONT", "PALETTE", "drawn_texts", "lecture_style",
    "smallest_text_px",
]

#: the site's column width (px) at which figures are shown
COLUMN_PX = 750
#: dots per inch of every figure
DPI = 100
#: widest figure (inches) that fits the column unshrunk, with room for the tight bounding box
FIGURE_WIDTH = 7.2
#: the smallest font size (points) in any figure
MIN_FONT = 10.0
#: sizes (points): titles, axis labels, tick labels and legends
TITLE, LABEL, TICK, LEGEND = 12.0, 11.0, MIN_FONT, MIN_FONT
#: thirteen distinct colours (Tableau 10, then black, magenta and navy), in the order curves use
#: them: one per method of :data:`ikteach.METHODS`
PALETTE = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
           "#bcbd22", "#17becf", "#000000", "#c000c0", "#000080")

STYLE: dict[str, Any] = {
    "figure.dpi": DPI,
    "savefig.dpi": "figure",
    "font.size": LABEL,
    "axes.titlesize": TITLE,
    "axes.labelsize": LABEL,
    "xtick.labelsize": TICK,
    "ytick.labelsize": TICK,
    "legend.fontsize": LEGEND,
    "legend.title_fontsize": LEGEND,
    "figure.titlesize": TITLE + 1,
    "lines.linewidth": 2.0,
    "lines.markersize": 7.0,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.prop_cycle": cycler(color=list(PALETTE)),
    "figure.figsize": (FIGURE_WIDTH, 4.2),
    "figure.constrained_layout.use": False,
}


def lecture_style() -> dict[str, object]:
    """Make the lecture-hall style matplotlib's default (``rcParams``) and return it."""
    import matplotlib.style

    matplotlib.style.use(STYLE)
    return dict(STYLE)


def _shown_width_px(fig: Figure) -> float:
    """The width of the PNG a notebook shows (tight bounding box, 0.1 in padding), in px."""
    renderer = fig.canvas.get_renderer()  # type: ignore[attr-defined]  # Agg canvases have one
    bbox = fig.get_tightbbox(renderer)
    width_in = (bbox.width if bbox is not None else fig.get_figwidth()) + 0.2
    return float(width_in * fig.dpi)


def drawn_texts(fig: Figure) -> list[tuple[float, str]]:
    """Every text that drawing ``fig`` puts on the canvas: ``(font size in points, text)``.

    Records the texts while the figure draws (so hidden axes, empty labels and texts outside the
    drawn artists do not count)."""
    seen: list[tuple[float, str]] = []
    draw = Text.draw

    def recording(self: Text, renderer: Any) -> None:
        if self.get_visible() and self.get_text().strip():
            seen.append((float(self.get_fontsize()), self.get_text()))
        draw(self, renderer)

    Text.draw = recording  # type: ignore[method-assign,assignment]
    try:
        fig.canvas.draw()
    finally:
        Text.draw = draw  # type: ignore[method-assign]
    return seen


def smallest_text_px(fig: Figure, column_px: float = COLUMN_PX) -> tuple[float, str]:
    """The smallest font size (px) of any text drawn in ``fig`` as shown in a column of
    ``column_px`` pixels (a wider figure is shrunk to fit), and that text; ``(inf, "")`` for a
    figure without text.

    Font size in px = points · dpi / 72 · min(1, column / shown width).
    """
    if not hasattr(fig.canvas, "get_renderer"):  # a figure the inline backend has shown and closed
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        FigureCanvasAgg(fig)
    texts = drawn_texts(fig)
    scale = min(1.0, column_px / _shown_width_px(fig))
    if not texts:
        return float("inf"), ""
    pt, text = min(texts)
    return pt * fig.dpi / 72.0 * scale, text
