"""JupyterLab in a real browser: open the interactive notebook from a temporary copy, run all, move
a target slider with the keyboard, see the readout and the figure become what the library computes."""

from __future__ import annotations

import re
import time
from typing import Any

from . import contract as C
from .conftest import Server, interactive_notebook
from .reach import check_target_slider, settle_like_the_page, wait_for_panel

OPEN_TIMEOUT_S = 120
RUN_TIMEOUT_S = 300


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


def test_lab_slider_moves_the_skeleton(lab: Server, page: Any, shoot: Any) -> None:
    nb = interactive_notebook()
    panel = C.make_panel()
    open_notebook(page, lab, nb.name)
    run_all(page)
    wait_for_panel(page, RUN_TIMEOUT_S)
    page.get_by_text(C.LAB_KERNEL_IDLE_TEXT).first.wait_for(state="visible", timeout=RUN_TIMEOUT_S * 1000)
    errors = page.locator(".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.error']")
    assert errors.count() == 0, f"cells failed: {errors.first.inner_text()[:2000]}"
    settle_like_the_page(page, panel)
    after = check_target_slider(page, panel, "x")
    page.locator(C.PANEL).first.scroll_into_view_if_needed()
    shoot(page, "lab-interactive", full_page=False)
    assert after.iterations >= 0
    assert page.log.page_errors == [], f"uncaught exceptions in JupyterLab: {page.log.page_errors}"
