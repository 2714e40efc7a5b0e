"""What the browser tests expect of the pages: selectors, the interactive notebook, its readout.

Everything a page has to agree on with these tests lives here, in one place. The interactive
notebook (``notebooks/07_interactive_reaching.ipynb``) shows an ``ikteach.ReachPanel`` built as
:func:`make_panel` builds it (on ``ikteach.course_setup()``: the bundled humanoid when no
``IKTEACH_*`` variable is set). Of the panel (``ikteach/widgets.py``) the tests use:

- the target sliders, ipywidgets ``FloatSlider`` described ``target x`` / ``target y`` / ``target z``;
- the ``method`` dropdown;
- the readout, a widget with the CSS class ``ikteach-readout`` holding spans ``ikteach-iterations``,
  ``ikteach-error``, ``ikteach-reason`` and ``ikteach-method`` (plain ASCII numbers; U+2212 is
  accepted too);
- the skeleton view, the widget with the CSS class ``ikteach-skeleton`` (an image or an ipympl
  canvas): its pixels must change when the target moves.

The expected values come from an identical panel driven in-process through the same callbacks
(``slider.value = …``, ``method_w.value = …``), checked in turn against a direct ``ikteach.solve``
from the pose the panel solved from.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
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


def make_panel() -> Any:
    """The panel notebook 07 shows, built in-process (keep in step with the notebook's call)."""
    import ikteach

    with bundled_environment():
        setup = ikteach.course_setup()
    return ikteach.ReachPanel(setup.sk, setup.pose, start=setup.start, end=setup.end, live=False)


def direct_solve(panel: Any, pose: Any) -> Any:
    """``ikteach.solve`` from ``pose`` with the panel's current target and settings."""
    import ikteach

    g = panel._good  # the control values the panel last accepted (what it solved with)
    return ikteach.solve(panel.sk, pose, g["target"], chain=panel.chain, method=g["method"], step=g["step"],
                         tol=g["tol"], max_iter=g["max_iter"], lam=g["lam"], **panel.solve_kw)


def slider_text(slider: Any) -> str:
    """How ipywidgets shows ``slider.value`` (its ``readout_format``, a d3-format like ``.3f``)."""
    fmt = slider.readout_format
    return format(slider.value, fmt if fmt.startswith(".") else "." + fmt.lstrip("."))


def method_names() -> tuple[str, ...]:
    import ikteach

    return tuple(getattr(ikteach, "METHODS", (*ikteach.SOLVERS, "ccd")))
