"""The slider and method checks on a rendered ReachPanel, shared by the JupyterLab and Voilà tests."""

from __future__ import annotations

import time
from typing import Any

from . import contract as C
from .view import wait


def _wait(cond: Any, timeout: float, what: str) -> Any:
    return wait(cond, timeout, what, interval=0.2)


def figure_pixels(page: Any) -> bytes:
    """A screenshot of the skeleton view (works for an image and an ipympl canvas alike)."""
    fig = page.locator(C.FIGURE).first
    fig.scroll_into_view_if_needed()
    return bytes(fig.screenshot(animations="disabled"))


def wait_for_panel(page: Any, timeout: float) -> None:
    page.locator(C.TARGET_HANDLE.format(axis="x")).first.wait_for(state="visible", timeout=timeout * 1000)
    page.locator(C.FIGURE).first.wait_for(state="visible", timeout=timeout * 1000)
    page.locator(C.READOUT).first.wait_for(state="attached", timeout=timeout * 1000)


def on_grid(slider: Any, value: float | None = None) -> float:
    """Where a browser's slider puts ``value`` (default the slider's): the nearest step of its grid."""
    v = slider.value if value is None else value
    k = round((v - slider.min) / slider.step)
    return float(min(max(slider.min + k * slider.step, slider.min), slider.max))


def show_panel(page: Any) -> None:
    """Scroll the panel into view (JupyterLab does not render cells that are out of view)."""
    page.locator(C.PANEL).first.scroll_into_view_if_needed()
    page.wait_for_timeout(500)


def check_same_state(page: Any, panel: Any) -> None:
    """Before any input, the page and the in-process panel show the same sliders and readout."""
    time.sleep(0.5)
    show_panel(page)
    for axis in "xyz":
        slider = getattr(panel, axis)
        shown = page.locator(C.TARGET_READOUT.format(axis=axis)).first.inner_text()
        assert C.number(shown) == C.number(C.slider_text(slider, on_grid(slider))), (
            f"the page's target {axis} shows {shown}, the in-process panel {C.slider_text(slider, on_grid(slider))}")
    shown_readout = C.read_readout(page)
    if panel.result is None:
        assert not shown_readout, f"the page shows a solve {shown_readout}, the in-process panel none"
    else:
        assert C.Readout.from_fields(shown_readout).matches(C.Readout.from_result(panel.result)), (
            f"before any input the page shows {shown_readout}, the in-process panel {panel.result!r}")


def _changed(page: Any, before: dict[str, str]) -> dict[str, str] | None:
    now = C.read_readout(page)
    return now if now and now != before and all(k in now for k in C.READOUT_KEYS) else None


def check_target_slider(page: Any, panel: Any, axis: str = "x", timeout: float = 60.0) -> C.Readout:
    """Press ArrowRight on the ``target {axis}`` slider; the readout and the figure must change to what
    the same panel computes in-process, and that must be what ``ikteach.solve`` computes."""
    slider = getattr(panel, axis)
    show_panel(page)
    before = C.read_readout(page)
    fig_before = figure_pixels(page)

    handle = page.locator(C.TARGET_HANDLE.format(axis=axis)).first
    handle.focus()
    handle.press("ArrowRight")

    # in-process, through the same callback: one step to the right of where the browser's slider sits
    pose_before = panel.pose
    slider.value = min(on_grid(slider) + slider.step, slider.max)
    expected = C.Readout.from_result(panel.result)
    direct = C.Readout.from_result(C.direct_solve(panel, pose_before))
    assert expected.matches(direct), f"the panel's solve {expected} differs from ikteach.solve {direct}"

    _wait(lambda: C.number(page.locator(C.TARGET_READOUT.format(axis=axis)).first.inner_text())
          == C.number(C.slider_text(slider)), 10, f"the target {axis} slider to show {C.slider_text(slider)}")
    after = C.Readout.from_fields(_wait(lambda: _changed(page, before), timeout, "the readout to change"))
    _wait(lambda: figure_pixels(page) != fig_before, timeout, "the skeleton view to change")
    assert after.matches(expected), f"the page shows {after}, the library computes {expected}"
    return after


def check_method_switch(page: Any, panel: Any, timeout: float = 60.0) -> C.Readout:
    """Pick another method in the dropdown; the readout must follow the in-process panel."""
    select = page.locator(C.METHOD_SELECT).first
    options = [o.strip() for o in select.locator("option").all_inner_texts()]
    current = str(panel.method_w.value)
    choice = next((m for m in ("pinv", "transpose", "dls", "lstsq") if m in options and m != current), None)
    assert choice is not None, f"no other method to pick among {options}"
    before = C.read_readout(page)
    select.select_option(label=choice)

    # compare mode (the browser view's default) solves from the start pose, warm start from the pose shown
    pose_before = panel.pose if panel.settings.get("warm_start", True) else panel.pose0
    panel.method_w.value = choice
    expected = C.Readout.from_result(panel.result)
    direct = C.Readout.from_result(C.direct_solve(panel, pose_before))
    assert expected.matches(direct), f"the panel's solve {expected} differs from ikteach.solve {direct}"

    after = C.Readout.from_fields(_wait(lambda: _changed(page, before), timeout, "the readout to change"))
    assert after.method == choice, f"the readout says method {after.method!r} after picking {choice!r}"
    assert after.matches(expected), f"the page shows {after}, the library computes {expected}"
    return after
