"""The built site, without a kernel: notebook 07's reach panel solves in the page, the site is light
and accessible.

* Notebook 07's page: a drag changes the pose, every move solved in the page by ik.js (no
  precomputed grid), with no network request and nothing for a kernel; the method menu changes the
  readout; orbit turns the view. (Every control, bad input and a Python rule: test_page_solver.py,
  on panels saved the same way.)
* Page weight, everything loaded, as a static host serves the site (gzip): notebook 07 at most
  3 MB, a page without widgets or animations at most 1.2 MB (MathJax and the widget manager load
  only on pages that use them; the view's bundle is one file the site serves, not inlined).
* The axe-core WCAG 2 A/AA audit: no serious or critical violation on notebook 07's page and on a
  text page.
"""

from __future__ import annotations

from typing import Any

from . import axe
from . import contract as C
from . import view as V
from .conftest import DOCS_HTML
from .weigh import serve, weigh

PAGE = "notebooks/07_interactive_reaching.html"
TEXT_PAGES = ("index.html", "notebooks/03_deriving_the_jacobian.html", "design.html", "api.html")
MB = 1e6
#: the weights the issue asks for (bytes on the wire, everything the page loads)
WIDGET_PAGE_MAX, TEXT_PAGE_MAX = 3.0 * MB, 1.2 * MB


def open_static(page: Any, docs_site: str) -> None:
    assert (DOCS_HTML / PAGE).is_file(), f"the site has no {PAGE}"
    response = page.goto(docs_site + PAGE, wait_until="networkidle")
    assert response is not None and response.ok
    V.wait_for_view(page, 60)
    page.locator(C.PANEL).first.scroll_into_view_if_needed()
    V.wait(lambda: page.locator(V.VIEW).first.get_attribute("data-controls") == "ready", 30, "the controls")
    page.wait_for_timeout(300)


def test_static_view_solves_in_the_page(docs_site: str, page: Any, shoot: Any) -> None:
    open_static(page, docs_site)
    view = page.locator(V.VIEW).first
    assert V.mode(page) == "static" and view.get_attribute("data-solver") == "page"
    html = (DOCS_HTML / PAGE).read_text()
    assert '"grid"' not in html and "three.js 0." not in html, "a precomputed grid or the inlined bundle"
    shoot(page, "static-start", full_page=False)
    requests: list[str] = []
    page.on("request", lambda r: requests.append(r.url))
    frames = V.Frames(page)

    # the red ball dragged: the pose changes during the drag, each move solved here
    shots: list[str] = []

    def during(_k: int) -> None:
        page.wait_for_timeout(80)
        shots.append(V.pixels(page))

    x_before = C.number(page.locator(C.TARGET_READOUT.format(axis="x")).first.inner_text())
    V.drag_target(page, -90, -60, steps=5, during=during)
    assert len(set(shots)) >= 4, f"the view changed in only {len(set(shots))} of 5 moves of the drag"
    assert int(view.get_attribute("data-solves") or 0) >= 4 and view.get_attribute("data-shown") == "page"
    assert "solved in this page" in page.locator(".ikteach-view-status").first.inner_text()
    x_after = C.number(page.locator(C.TARGET_READOUT.format(axis="x")).first.inner_text())
    assert x_after != x_before, "the x slider did not follow the ball"
    fields = C.read_readout(page)
    assert set(C.READOUT_KEYS) <= set(fields), f"the readout has no solve: {fields}"

    # a key press on the target x slider and the method menu: solved here too
    before = dict(fields)
    handle = page.locator(C.TARGET_HANDLE.format(axis="x")).first
    handle.focus()
    for _ in range(20):
        handle.press("ArrowRight")
    page.locator(C.METHOD_SELECT).first.select_option(label="pinv")
    V.wait(lambda: C.read_readout(page).get("method") == "pinv", 10, "the readout to follow the method menu")
    assert C.read_readout(page) != before
    assert requests == [] and frames.count() == 0, f"the page sent requests while solving: {requests[:5]}"

    px = V.pixels(page)
    V.orbit(page, 150)
    page.wait_for_timeout(300)
    assert V.pixels(page) != px, "the orbit did not change the view"
    shoot(page, "static-after", full_page=False)
    assert page.log.external_requests == [], f"requests outside the site: {page.log.external_requests}"
    assert page.log.page_errors == [], f"uncaught exceptions: {page.log.page_errors}"


def test_page_weights(browser: Any, docs_site: str) -> None:
    with serve(DOCS_HTML) as url:
        w = weigh(browser, url + PAGE)
        assert w.transferred <= WIDGET_PAGE_MAX, f"{PAGE}: {w}"
        bundles = [u for u, _t, _d in w.files if "reach_view.bundle.js" in u]
        assert len(bundles) == 1, f"the view's bundle should load once, as a file: {bundles}"
        for name in TEXT_PAGES:
            if not (DOCS_HTML / name).is_file():
                continue
            t = weigh(browser, url + name)
            assert t.transferred <= TEXT_PAGE_MAX, f"{name}: {t}"
            loaded = " ".join(u for u, _t, _d in t.files)
            assert "embed-amd.js" not in loaded and "reach_view" not in loaded, f"{name} loads the widgets: {t}"
            if "mjx" not in (DOCS_HTML / name).read_text() and "math" not in (DOCS_HTML / name).read_text():
                assert "tex-mml-chtml" not in loaded, f"{name} loads MathJax without maths"


def test_accessibility_audit(docs_site: str, page: Any) -> None:
    open_static(page, docs_site)
    page.mouse.wheel(0, 100000)  # render everything (the animations further down)
    page.wait_for_timeout(1000)
    bad = axe.failing(axe.audit(page))
    assert bad == [], f"{PAGE}: {axe.summary(bad)}"
    for name in ("index.html", "notebooks/03_deriving_the_jacobian.html"):
        page.goto(docs_site + name, wait_until="networkidle")
        bad = axe.failing(axe.audit(page))
        assert bad == [], f"{name}: {axe.summary(bad)}"
