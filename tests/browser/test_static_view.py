"""Notebook 07's page of the built site, without a kernel: the reach panel's 3D view still works.

Orbit always; the target slider and the red ball move the skeleton through the solves precomputed
when the docs build ran the notebook (the nearest grid point), and the view says so. No request
leaves the site. (The site's other checks are in test_docs.py.)
"""

from __future__ import annotations

import re
from typing import Any

from . import contract as C
from . import view as V
from .conftest import DOCS_HTML

PAGE = "notebooks/07_interactive_reaching.html"


def open_static(page: Any, docs_site: str) -> None:
    assert (DOCS_HTML / PAGE).is_file(), f"the site has no {PAGE}"
    response = page.goto(docs_site + PAGE, wait_until="networkidle")
    assert response is not None and response.ok
    V.wait_for_view(page, 60)
    page.locator(C.PANEL).first.scroll_into_view_if_needed()
    page.wait_for_timeout(300)


def test_static_view_moves_through_precomputed_solves(docs_site: str, page: Any, shoot: Any) -> None:
    open_static(page, docs_site)
    assert V.mode(page) == "static"
    status = page.locator(".ikteach-view-status").first.inner_text()
    m = re.search(r"nearest of (\d+) solves on a (\d+)×\2×\2 grid .*\(method (\w+)\)", status)
    assert m, f"the view does not say it shows precomputed solves: {status!r}"
    assert int(m.group(1)) > 50 and m.group(3) == "lm"
    shoot(page, "static-start", full_page=False)

    # a key press on the target x slider: the skeleton snaps to another precomputed solve
    px0, idx0 = V.pixels(page), page.locator(V.VIEW).first.get_attribute("data-grid-index")
    handle = page.locator(C.TARGET_HANDLE.format(axis="x")).first
    handle.focus()
    handle.press("ArrowRight")
    V.wait(lambda: V.pixels(page) != px0, 10, "the view to change after a key press")  # the ball moved
    for _ in range(150):  # 0.15 m: past the next grid point (the grid's step is 2R/8)
        handle.press("ArrowRight")
    idx1 = page.locator(V.VIEW).first.get_attribute("data-grid-index")
    assert idx1 != idx0, "the view did not snap to another grid point"

    # the red ball: dragged, the view changes during the drag and the x slider follows
    x_before = C.number(page.locator(C.TARGET_READOUT.format(axis="x")).first.inner_text())
    shots: list[str] = []

    def during(_k: int) -> None:
        page.wait_for_timeout(80)
        shots.append(V.pixels(page))

    V.drag_target(page, -90, -60, steps=5, during=during)
    assert len(set(shots)) >= 4, f"the view changed in only {len(set(shots))} of 5 moves of the drag"
    x_after = C.number(page.locator(C.TARGET_READOUT.format(axis="x")).first.inner_text())
    assert x_after != x_before, "the x slider did not follow the ball"
    assert page.locator(V.VIEW).first.get_attribute("data-grid-index") != idx1

    # orbit
    px = V.pixels(page)
    V.orbit(page, 150)
    page.wait_for_timeout(300)
    assert V.pixels(page) != px, "the orbit did not change the view"
    shoot(page, "static-after", full_page=False)
    assert page.log.external_requests == [], f"requests outside the site: {page.log.external_requests}"
    assert page.log.page_errors == [], f"uncaught exceptions: {page.log.page_errors}"
