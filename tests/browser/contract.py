"""What the browser tests expect of the pages: selectors, the interactive notebook, its readout.

Everything a page has to agree on with these tests lives here, in one place. The interactive
notebook (``notebooks/07_interactive_reaching.ipynb``) shows an ``ikteach.ReachPanel`` named
``panel`` (built on ``ikteach.course_setup()``: the bundled humanoid, as the servers get no
``IKTEACH_*`` variable). Of the panel (``ikteach/widgets.py``) the tests use:

- the target sliders, ipywidgets ``FloatSlider`` described ``target x`` / ``target y`` / ``target z``;
- the ``method`` dropdown;
- the readout, a widget with the CSS class ``ikteach-readout`` holding spans ``ikteach-iterations``,
  ``ikteach-error``, ``ikteach-reason`` and ``ikteach-method`` (plain ASCII numbers; U+2212 is
  accepted too);
- the skeleton view, the widget with the CSS class ``ikteach-skeleton`` (an image or an ipympl
  canvas): its pixels must change when the target moves.

The expected values come from the same panel in-process (:func:`notebook_panel` runs the
notebook's code here), driven through the same callbacks (``slider.value = …``,
``method_w.value = …``), and checked in turn against a direct ``ikteach.solve`` from the pose the
panel solved from.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

INTERACTIVE_NOTEBOOK = "07_interactive_reaching.ipynb"

# --- selectors ------------------------------------------------------------------------------------
# matplotlib's HTML(anim.to_jshtml()) markup
ANIM_IMG = "img[id^=_anim_img]"
ANIM_NEXT = "button[onclick$='.next_frame()']"
ANIM_PLAY = "button[onclick$='.play_animation()']"
ANIM_PAUSE = "button[onclick$='.pause_animation()']"
ANIM_SLIDER = "input.anim-slider"
# ipywidgets
SLIDER_HANDLE = ".widget-slider .noUi-handle"
WIDGET_ANY = ".jupyter-widgets"
# the ReachPanel
TARGET_SLIDER = ".widget-slider:has(label:text-is('target {axis}'))"
TARGET_HANDLE = TARGET_SLIDER + " .noUi-handle"
TARGET_READOUT = TARGET_SLIDER + " .widget-readout"
METHOD_SELECT = ".widget-dropdown:has(label:text-is('method')) select"
READOUT = ".ikteach-readout"
READOUT_FIELD = ".ikteach-readout .ikteach-{key}"
READOUT_KEYS = ("iterations", "error", "reason", "method")
FIGURE = ".ikteach-skeleton"
PANEL = ".ikteach-reach-panel"
# Sphinx / MathJax
API_ENTRY = "dt[id='ikteach.{name}']"
MATHJAX_OUTPUT = "mjx-container"
MATHJAX_ERROR = "mjx-merror"
# JupyterLab
LAB_KERNEL_IDLE_TEXT = "Python 3 (ipykernel) | Idle"
LAB_DIALOG_ACCEPT = ".jp-Dialog .jp-mod-accept"
LAB_MENU = ".lm-MenuBar-itemLabel"
LAB_MENU_ITEM = ".lm-Menu-itemLabel"
LAB_NOTEBOOK = ".jp-NotebookPanel"

IKTEACH_ENV = ("IKTEACH_ASF", "IKTEACH_AMC", "IKTEACH_SCALE", "IKTEACH_FRAME", "IKTEACH_START",
               "IKTEACH_END", "IKTEACH_TARGET")


# --- the readout ---------------------------------------------------------------------------------
def number(text: str) -> float:
    """A number as a page writes it (U+2212 minus allowed)."""
    return float(text.strip().replace("\u2212", "-"))


@dataclass(frozen=True)
class Readout:
    iterations: int
    error: float
    reason: str
    method: str

    @classmethod
    def from_fields(cls, fields: dict[str, str]) -> Readout:
        missing = [k for k in READOUT_KEYS if k not in fields]
        assert not missing, f"the readout has no {missing} field(s): {fields}"
        return cls(int(number(fields["iterations"])), number(fields["error"]), fields["reason"].strip(),
                   fields["method"].strip())

    @classmethod
    def from_result(cls, res: Any) -> Readout:
        return cls(int(res.iterations), float(res.error), str(res.reason), str(res.method))

    def matches(self, other: Readout, rel: float = 2e-3) -> bool:
        """Same values as shown (the page prints 4 significant digits)."""
        return (self.iterations == other.iterations and self.reason == other.reason
                and self.method == other.method
                and abs(self.error - other.error) <= rel * max(abs(self.error), abs(other.error)) + 1e-15)


def read_readout(page: Any) -> dict[str, str]:
    """The readout's fields as the page shows them (an empty dict before the first solve)."""
    out: dict[str, str] = {}
    for key in READOUT_KEYS:
        loc = page.locator(READOUT_FIELD.format(key=key))
        if loc.count():
            out[key] = loc.first.inner_text()
    return out


# --- the same panel, in-process ------------------------------------------------------------------
@contextmanager
def bundled_environment() -> Iterator[None]:
    """No ``IKTEACH_*`` variable while the block runs (the servers get the same clean environment)."""
    saved = {k: os.environ.pop(k) for k in IKTEACH_ENV if k in os.environ}
    try:
        yield
    finally:
        os.environ.update(saved)


PANEL_VARIABLE = "panel"


def notebook_panel(path: Path) -> Any:
    """The notebook's ``panel`` in the state "Run All" leaves it in: every code cell of the notebook
    executed here, in-process, in order (IPython magics and shell lines skipped, figures off-screen).

    The notebook's later cells may drive the panel (``set_target``, method changes), so the panel a
    browser shows after Run All is this one, not a freshly built one.
    """
    import contextlib
    import io
    import warnings

    import matplotlib
    import nbformat

    matplotlib.use("Agg", force=True)
    nb = nbformat.read(path, as_version=4)
    ns: dict[str, Any] = {"__name__": "__main__"}
    cwd = os.getcwd()
    try:
        os.chdir(path.parent)
        with bundled_environment(), contextlib.redirect_stdout(io.StringIO()), warnings.catch_warnings():
            warnings.simplefilter("ignore")
            for k, cell in enumerate(nb.cells):
                if cell.cell_type != "code":
                    continue
                src = "\n".join(line for line in cell.source.splitlines() if not line.lstrip().startswith(("%", "!")))
                exec(compile(src, f"{path.name}[cell {k}]", "exec"), ns)  # noqa: S102 (the project's notebook)
    finally:
        os.chdir(cwd)
        import matplotlib.pyplot as plt

        plt.close("all")
    assert PANEL_VARIABLE in ns, f"{path.name} defines no `{PANEL_VARIABLE}` (the ReachPanel the tests drive)"
    return ns[PANEL_VARIABLE]


def direct_solve(panel: Any, pose: Any) -> Any:
    """``ikteach.solve`` from ``pose`` with the panel's current target and settings."""
    import ikteach

    g = panel.settings  # the control values the panel last accepted (what it solved with)
    kw = panel.state.solve_settings()  # step and λ only for a method that takes them
    return ikteach.solve(panel.sk, pose, g["target"], chain=panel.chain, **kw, **panel.state.solve_kw)


def slider_text(slider: Any, value: float | None = None) -> str:
    """How ipywidgets shows ``value`` (default ``slider.value``): its ``readout_format``, a d3-format
    such as ``.3f`` that Python's ``format`` reads the same way."""
    return format(slider.value if value is None else value, slider.readout_format)


def method_names() -> tuple[str, ...]:
    import ikteach

    return tuple(ikteach.METHODS)
