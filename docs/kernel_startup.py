"""IPython start-up file of the docs build's kernels (``docs/conf.py`` installs it; nothing else
runs it): every PNG that matplotlib writes records the smallest text it drew.

The site must show every text of a figure at least 10 px high at the width the page gives the
figure. How big a text ends up depends on two numbers: its size in pixels of the image (font size in
points × dpi / 72) and how much the page scales the image. The first is known only while the
figure is drawn, so the Agg renderer notes the size of every text it draws and the PNG carries the
smallest in a text chunk ``ikteach:min_text_px`` (figures shown inline and every frame of an
``HTML(anim.to_jshtml())`` animation alike). The browser tests read the chunk and multiply it by
the rendered width over the natural width.
"""


def _install_text_size_probe() -> None:
    import functools

    from matplotlib.backends import backend_agg

    renderer, canvas = backend_agg.RendererAgg, backend_agg.FigureCanvasAgg
    draw_text, print_png = renderer.draw_text, canvas.print_png
    state: dict = {"metadata": None}

    @functools.wraps(draw_text)
    def draw_text_noting_size(self, gc, x, y, s, prop, angle, ismath=False, mtext=None):  # noqa: ANN001
        md = state["metadata"]
        if md is not None and isinstance(s, str) and s.strip():
            px = prop.get_size_in_points() * self.dpi / 72.0
            old = md.get("ikteach:min_text_px")
            if old is None or px < float(old):
                md["ikteach:min_text_px"] = f"{px:.3f}"
                md["ikteach:min_text"] = s[:60]
        return draw_text(self, gc, x, y, s, prop, angle, ismath=ismath, mtext=mtext)

    # functools.wraps keeps matplotlib's module name: print_figure then drops the keyword arguments
    # meant for other formats (orientation, …) as it does for the original.
    @functools.wraps(print_png)
    def print_png_with_text_size(self, filename_or_obj, *, metadata=None, pil_kwargs=None):  # noqa: ANN001
        # The same dict reaches matplotlib.image.imsave, which reads it after the figure is drawn.
        md = dict(metadata or {})
        outer, state["metadata"] = state["metadata"], md
        try:
            return print_png(self, filename_or_obj, metadata=md, pil_kwargs=pil_kwargs)
        finally:
            state["metadata"] = outer

    renderer.draw_text = draw_text_noting_size
    canvas.print_png = print_png_with_text_size


_install_text_size_probe()
del _install_text_size_probe
