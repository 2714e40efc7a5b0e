"""The classroom app (``ikteach app``: Voilà) in a real browser: the target slider and a method switch."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from . import contract as C
from .conftest import Server
from .reach import check_method_switch, check_same_state, check_target_slider, wait_for_panel

RUN_TIMEOUT_S = 300


def test_app_slider_and_method_switch(app_server: Server, page: Any, shoot: Any) -> None:
    panel = C.notebook_panel(Path(app_server.info["notebook"]))
    page.goto(app_server.url, wait_until="commit", timeout=RUN_TIMEOUT_S * 1000)
    # Voila streams the page while it runs the notebook: "load" comes once every cell has run.
    page.wait_for_load_state("load", timeout=RUN_TIMEOUT_S * 1000)
    wait_for_panel(page, RUN_TIMEOUT_S)
    assert page.locator(".jp-InputArea-editor, .cm-editor, .CodeMirror").count() == 0, "the app shows code cells"
    check_same_state(page, panel)
    shoot(page, "app-start", full_page=True)
    check_target_slider(page, panel, "x")
    check_method_switch(page, panel)
    shoot(page, "app-after", full_page=True)
    assert page.log.page_errors == [], f"uncaught exceptions in the app: {page.log.page_errors}"
