"""JupyterLab in a real browser: open the interactive notebook from a temporary copy, run all, move
a target slider with the keyboard, see the readout and the figure become what the library computes."""

from __future__ import annotations

import re
import time
from typing import Any

from . import contract as C
from . import view as V
from .conftest import Server, interactive_notebook
from .reach import check_method_switch, check_same_state, check_target_slider, wait_for_panel

OPEN_TIMEOUT_S = 120
RUN_TIMEOUT_S = 300
MATPLOTLIB_PLAYER_CSS = "https://maxcdn.bootstrapcdn.com/font-awesome/4.4.0/css/font-awesome.min.css"


def open_notebook(page: Any, lab: Server, name: str) -> None:
    token = lab.info["token"]
    page.goto(f"{lab.url}lab/tree/{name}?token={token}&reset", wait_until="domcontentloaded",
              timeout=OPEN_TIMEOUT_S * 1000)
    page.locator(C.LAB_NOTEBOOK).first.wait_for(state="visible", timeout=OPEN_TIMEOUT_S * 1000)
    idle = page.get_by_text(C.LAB_KERNEL_IDLE_TEXT)
    accept = page.locator(C.LAB_DIALOG_ACCEPT)
    deadline = time.monotonic() + OPEN_TIMEOUT_S
    while not idle.first.is_visible():
        if accept.count() and accept.first.is_visible():  # "Select Kernel"
            accept.first.click()
        if time.monotonic() > deadline:
            raise AssertionError(f"the kernel did not become idle in {OPEN_TIMEOUT_S} s:\n{lab.log_tail()}")
        time.sleep(0.25)


def run_all(page: Any) -> None:
    page.locator(C.LAB_MENU).filter(has_text=re.compile(r"^Run$")).first.click()
    page.locator(C.LAB_MENU_ITEM).filter(has_text=re.compile(r"^Run All Cells$")).first.click()


def wait_until_run(page: Any, timeout: float) -> None:
    """No code cell is queued or unrun (``[*]``, ``[ ]``), the last one has run, the kernel is idle: for 1 s."""
    idle = page.get_by_text(C.LAB_KERNEL_IDLE_TEXT)
    deadline = time.monotonic() + timeout
    calm_since = None
    while True:
        prompts = page.locator(f"{C.LAB_NOTEBOOK} .jp-CodeCell .jp-InputPrompt").all_inner_texts()
        # (cells scrolled out of view may show an empty prompt: JupyterLab renders them lazily)
        done = (bool(prompts) and bool(re.fullmatch(r"\[\d+\]:", prompts[-1].strip()))
                and all(p.strip() == "" or re.fullmatch(r"\[\d+\]:", p.strip()) for p in prompts))
        if done and idle.first.is_visible():
            calm_since = calm_since or time.monotonic()
            if time.monotonic() - calm_since >= 1.0:
                return
        else:
            calm_since = None
        if time.monotonic() > deadline:
            raise AssertionError(f"Run All did not finish in {timeout:g} s (prompts {prompts})")
        time.sleep(0.25)


def test_lab_slider_moves_the_skeleton(lab: Server, page: Any, shoot: Any) -> None:
    nb = interactive_notebook()
    panel = C.notebook_panel(nb)
    frames = V.Frames(page)  # (before the notebook opens its kernel's websocket)
    open_notebook(page, lab, nb.name)
    run_all(page)
    wait_for_panel(page, RUN_TIMEOUT_S)
    wait_until_run(page, RUN_TIMEOUT_S)
    errors = page.locator(".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.error']")
    assert errors.count() == 0, f"cells failed: {errors.first.inner_text()[:2000]}"
    check_same_state(page, panel)
    after = check_target_slider(page, panel, "x")
    page.locator(C.PANEL).first.scroll_into_view_if_needed()
    shoot(page, "lab-interactive", full_page=False)
    assert after.iterations >= 0
    assert V.mode(page) == "live"

    # after convergence, a method change still shows a new run (compare mode: from the start pose)
    panel.solve()
    switched = check_method_switch(page, panel)
    assert switched.iterations > 0, f"the method change shows {switched}"

    # drag the red ball: the view changes during the drag (before the release)
    seen: list[str] = []

    def during(_k: int) -> None:
        page.wait_for_timeout(120)
        seen.append(V.pixels(page))

    before = V.pixels(page)
    V.drag_target(page, 50, -40, steps=5, during=during)
    assert len({before, *seen}) >= 5, f"the view changed in only {len(set(seen))} of 5 moves of the drag"
    assert page.locator(V.VIEW).first.get_attribute("data-solver") == "page"
    V.check_kernel_agrees(page)  # the page solved each move; the kernel repeated them and agrees
    V.check_request_goes_first(page, frames)  # (the view's arrow key: the kernel's request first)

    # orbit: the view turns without a message to the kernel
    V.check_orbit_stays_in_browser(page, frames, settle_ms=800)
    shoot(page, "lab-after-drag-orbit", full_page=False)
    # (known, not the panel's: matplotlib's to_jshtml() player in the notebook's animation cells links
    # Font Awesome 4.4 from maxcdn; the site strips it in docs/conf.py, ikteach.to_html does not yet)
    outside = [u for u in page.log.external_requests if u != MATPLOTLIB_PLAYER_CSS]
    assert outside == [], f"JupyterLab asked outside hosts: {outside}"
    assert page.log.page_errors == [], f"uncaught exceptions in JupyterLab: {page.log.page_errors}"
