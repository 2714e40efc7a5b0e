"""The reach panel's controls (ipywidgets) and their layout, which fits a 390 px phone.

Every label is shown whole: descriptions take their own width (``description_width="initial"``)
and the boxes wrap (``flex-flow: row wrap``) instead of cutting text or hiding the error curve.
"""

from __future__ import annotations

from dataclasses import dataclass

import ipywidgets as W
import numpy as np
import traitlets

from .reach_state import ReachState

__all__ = ["Controls", "layout", "make_controls", "show_unused"]

READOUT_CLASS = "ikteach-readout"
MESSAGE_CLASS = "ikteach-message"
STYLE = {"description_width": "initial"}


class TargetSlider(W.FloatSlider):  # type: ignore[misc]  # ipywidgets' classes are untyped
    """A ``FloatSlider`` whose value the kernel does not echo back to the page.

    A browser's slider writes every value the kernel sends back, snapped onto its grid; while the
    kernel is busy (a cell running ``set_target`` in a loop) those writes queue up, and their echoes
    would move the page's slider back to an old value after the kernel's newer ones arrived."""

    value = traitlets.CFloat(0.0, help="Float value").tag(sync=True, echo_update=False)


@dataclass(frozen=True)
class Controls:
    """The panel's widgets, by role."""

    x: W.FloatSlider
    y: W.FloatSlider
    z: W.FloatSlider
    start: W.Dropdown
    end: W.Dropdown
    method: W.Dropdown
    step: W.FloatText
    lam: W.FloatText
    tol: W.FloatText
    max_iter: W.IntText
    warm: W.Checkbox
    limits: W.Checkbox
    jac: W.Checkbox
    ell: W.Checkbox
    buttons: tuple[W.Button, W.Button, W.Button, W.Button]
    player: W.Play
    frame: W.IntSlider
    readout: W.HTML
    message: W.HTML
    error_curve: W.HTML
    browser: bool


def _sliders(state: ReachState, continuous: bool) -> list[W.FloatSlider]:
    """x/y/z sliders over the state's box, on a grid of ``10^⌊log10(size/400)⌋`` through the target."""
    lo, hi = state.box
    t0 = state.target
    sstep = float(10 ** np.floor(np.log10(state.size / 400)))
    digits = max(0, int(-np.floor(np.log10(sstep))))
    return [TargetSlider(value=float(t0[k]), min=float(t0[k] - np.ceil((t0[k] - lo[k]) / sstep) * sstep),
                          max=float(t0[k] + np.ceil((hi[k] - t0[k]) / sstep) * sstep), step=sstep,
                          description=f"target {'xyz'[k]}", continuous_update=continuous,
                          readout_format=f".{digits}f", style=STYLE,
                          layout=W.Layout(width="100%", max_width="380px"))
            for k in range(3)]


def _texts(state: ReachState, unit: str) -> list[W.ValueWidget]:
    s = state.settings
    lay = W.Layout(width="auto", max_width="100%")
    return [W.FloatText(value=s.step, description="step", style=STYLE, layout=lay, tooltip=TOOLTIPS["step"]),
            W.FloatText(value=s.lam, description=f"λ ({unit})", style=STYLE, layout=lay, tooltip=TOOLTIPS["lam"]),
            W.FloatText(value=s.tol, description=f"tol ({unit})", style=STYLE, layout=lay,
                        tooltip="stop when |e| < tol"),
            W.IntText(value=s.max_iter, description="max iter", style=STYLE, layout=lay)]


def make_controls(state: ReachState, unit: str, *, continuous: bool, browser: bool) -> Controls:
    """The widgets of a panel on ``state`` (``continuous``: sliders send every movement)."""
    x, y, z = _sliders(state, continuous)
    names = list(state.sk.names)
    drop = W.Layout(width="auto", max_width="100%")
    start = W.Dropdown(options=names, value=state.chain.start, description="start bone", style=STYLE, layout=drop)
    end = W.Dropdown(options=names, value=state.chain.end, description="end bone", style=STYLE, layout=drop)
    method = W.Dropdown(options=state.methods, value=state.settings.method, description="method", style=STYLE,
                        layout=drop)
    step, lam, tol, max_iter = _texts(state, unit)
    box = W.Layout(width="auto")
    warm = W.Checkbox(value=state.settings.warm_start, description="warm start (go on from the pose shown)",
                      indent=False, layout=box)
    limits = W.Checkbox(value=state.settings.limits, description="joint limits", indent=False, layout=box)
    jac = W.Checkbox(value=False, description="J columns", indent=False, layout=box)
    ell = W.Checkbox(value=False, description="J Jᵀ ellipsoid", indent=False, layout=box)
    bl = W.Layout(width="auto")
    buttons = (W.Button(description="solve", icon="crosshairs", tooltip="solve from the current pose", layout=bl),
               W.Button(description="1 iteration", tooltip="one iteration from the current pose", layout=bl),
               W.Button(description="reset", icon="undo", tooltip="back to the start pose", layout=bl),
               W.Button(description="play", icon="play", tooltip="replay the last solve", layout=bl))
    player = W.Play(value=0, min=0, max=0, interval=80, description="play")
    frame = W.IntSlider(value=0, min=0, max=0, description="iteration", style=STYLE, continuous_update=True,
                        layout=W.Layout(width="100%", max_width="300px"))
    W.jslink((player, "value"), (frame, "value"))
    readout = W.HTML(value="", layout=W.Layout(min_height="2.6em", max_width="100%"))
    readout.add_class(READOUT_CLASS)
    message = W.HTML(value="", layout=W.Layout(max_width="100%"))
    message.add_class(MESSAGE_CLASS)
    error_curve = W.HTML(value="", layout=W.Layout(max_width="100%"))
    error_curve.add_class("ikteach-error-curve")
    c = Controls(x, y, z, start, end, method, step, lam, tol, max_iter, warm, limits, jac, ell, buttons,
                 player, frame, readout, message, error_curve, browser)
    show_unused(c, state, unit)
    return c


TOOLTIPS = {"step": "θ ← θ + step·Δθ (dimensionless)", "lam": "damping λ of dls / dls_svd (length units)"}


def show_unused(c: Controls, state: ReachState, unit: str) -> None:
    """Disable the boxes the chosen method does not use (:meth:`ReachState.unused`), saying why in
    the label and the tooltip; enable the others."""
    for key, w, label in (("step", c.step, "step"), ("lam", c.lam, f"λ ({unit})")):
        why = state.unused(key)
        w.disabled = why is not None
        w.description = label if why is None else f"{label}: unused"
        w.tooltip = TOOLTIPS[key] if why is None else why


def _wrap(children: list[W.Widget]) -> W.Box:
    box = W.Box(children, layout=W.Layout(display="flex", flex_flow="row wrap", align_items="flex-start",
                                          max_width="100%"))
    box.add_class("ikteach-wrap")  # (the gap between items: reach_view.css)
    return box


def _column(children: list[W.Widget], basis: str) -> W.VBox:
    return W.VBox(children, layout=W.Layout(flex=f"1 1 {basis}", min_width="0", max_width="100%"))


def layout(c: Controls, view: W.DOMWidget) -> W.Box:
    """View and readout side by side (stacked on a phone), then the controls, then the buttons."""
    view.layout.flex = "1 1 320px"
    view.layout.min_width = "0"
    # (the browser view: its canvas and the canvas's 1-px frame)
    view.layout.max_width = "100%" if not c.browser else f"{int(getattr(view, 'width', 480)) + 2}px"
    right = _column([c.error_curve, c.readout, c.message], "280px")
    right.layout.max_width = "360px"
    toggles = [c.warm, c.limits] + ([c.jac, c.ell] if c.browser else [])
    controls = _wrap([_column([c.x, c.y, c.z], "280px"), _column([c.start, c.end, c.method], "220px"),
                      _column([c.step, c.lam, c.tol, c.max_iter], "220px")])
    buttons = _wrap([*c.buttons, c.player, c.frame])
    box = W.VBox([_wrap([view, right]), controls, _wrap(toggles), buttons],
                 layout=W.Layout(width="100%", max_width="1000px"))
    box.add_class("ikteach-reach-panel")
    return box
