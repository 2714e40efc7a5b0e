"""The built course site in a real browser: pages, JavaScript errors, animations, widgets, maths.

Needs ``docs/_build/html`` (``python -m sphinx -W -b html docs docs/_build/html``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from . import contract as C
from .conftest import DOCS_HTML, NOTEBOOKS, REQUIRE, notebooks, unavailable

FIXED_PAGES = ["index", "getting_started", "conventions", "cli", "api"]
PAGES = FIXED_PAGES + [f"notebooks/{nb.stem}" for nb in notebooks()]


def _html(page_name: str) -> str:
    path = DOCS_HTML / f"{page_name}.html"
    return path.read_text(errors="replace") if path.is_file() else ""


def _open(page: Any, url: str) -> None:
    """Load a page, let MathJax typeset and the widget manager render, then settle."""
    response = page.goto(url, wait_until="networkidle")
    assert response is not None and response.ok, f"{url}: HTTP {response.status if response else '?'}"
    page.evaluate("""async () => {
        if (window.MathJax && MathJax.startup && MathJax.startup.promise) { await MathJax.startup.promise; }
    }""")
    page.wait_for_timeout(300)


def test_every_notebook_has_a_page(docs_site: str, page: Any) -> None:
    nbs = notebooks()
    if not nbs:
        pytest.skip("notebooks/ has no course notebook yet")
    missing = [nb.name for nb in nbs if not (DOCS_HTML / "notebooks" / f"{nb.stem}.html").is_file()]
    assert not missing, f"no page in docs/_build/html/notebooks for {missing} (stale build?)"
    _open(page, docs_site + "index.html")
    links = set(page.eval_on_selector_all("nav a[href], .toctree-wrapper a[href]",
                                          "els => els.map(e => e.getAttribute('href'))"))
    unlinked = [nb.name for nb in nbs if not any(f"notebooks/{nb.stem}.html" in h for h in links)]
    assert not unlinked, f"the index does not link to {unlinked}"
    for nb in nbs:
        _open(page, f"{docs_site}notebooks/{nb.stem}.html")
        assert page.locator("article h1").count() >= 1, f"{nb.name}: the page has no title"


@pytest.mark.parametrize("name", PAGES)
def test_page_has_no_javascript_error(docs_site: str, page: Any, name: str) -> None:
    _open(page, f"{docs_site}{name}.html")
    assert page.log.errors() == [], f"{name}.html: JavaScript errors"
    assert page.log.external_requests == [], f"{name}.html asks for files outside the site"


def _pages_with(marker: str) -> list[str]:
    return [p for p in PAGES if p.startswith("notebooks/") and marker in _html(p)]


def _anim_frame(page: Any, img_id: str) -> str:
    return str(page.eval_on_selector(f"img[id='{img_id}']", "e => e.src"))


def test_animation_controls_change_the_frame(docs_site: str, page: Any, shoot: Any) -> None:
    pages = _pages_with("_anim_img")
    if not pages:
        if REQUIRE and notebooks():
            pytest.fail("no notebook page of the site has a matplotlib animation (HTML(anim.to_jshtml()))")
        pytest.skip("no page with an animation in the built site yet")
    for name in pages:
        _open(page, f"{docs_site}{name}.html")
        img = page.locator(C.ANIM_IMG).first
        img.scroll_into_view_if_needed()
        img_id = img.get_attribute("id")
        assert img_id
        anim = img_id.removeprefix("_anim_img")
        next_btn = page.locator(f"button[onclick='anim{anim}.next_frame()']")
        play_btn = page.locator(f"button[onclick='anim{anim}.play_animation()']")
        pause_btn = page.locator(f"button[onclick='anim{anim}.pause_animation()']")
        assert next_btn.count() == 1 and play_btn.count() == 1, f"{name}: animation controls not found"
        first = _anim_frame(page, img_id)
        next_btn.click()
        page.wait_for_function("([id, src]) => document.getElementById(id).src !== src", arg=[img_id, first],
                               timeout=5_000)
        second = _anim_frame(page, img_id)
        assert second != first, f"{name}: 'next frame' did not change the picture"
        play_btn.click()
        page.wait_for_function("([id, src]) => document.getElementById(id).src !== src", arg=[img_id, second],
                               timeout=10_000)
        if pause_btn.count():
            pause_btn.click()
        assert page.log.errors() == [], f"{name}: JavaScript errors while playing"
        shoot(page, f"docs-{Path(name).name}-animation", full_page=False)


def test_saved_widgets_render(docs_site: str, page: Any, shoot: Any) -> None:
    pages = _pages_with("application/vnd.jupyter.widget-view+json")
    if not pages:
        pytest.skip("no page of the built site shows saved widgets")
    for name in pages:
        _open(page, f"{docs_site}{name}.html")
        page.wait_for_selector(C.WIDGET_ANY, timeout=15_000)
        n_views = page.locator("script[type='application/vnd.jupyter.widget-view+json']").count()
        assert page.locator(C.WIDGET_ANY).count() >= 1, f"{name}: {n_views} saved widget views, none rendered"
        assert page.log.errors() == [], f"{name}: JavaScript errors around the widgets"
        shoot(page, f"docs-{Path(name).name}")


def test_interactive_page_screenshot(docs_site: str, page: Any, shoot: Any) -> None:
    name = f"notebooks/{Path(C.INTERACTIVE_NOTEBOOK).stem}"
    if not (DOCS_HTML / f"{name}.html").is_file():
        if (NOTEBOOKS / C.INTERACTIVE_NOTEBOOK).is_file():
            unavailable(f"{name}.html is missing from the built site")
        pytest.skip(f"{C.INTERACTIVE_NOTEBOOK} does not exist yet")
    _open(page, f"{docs_site}{name}.html")
    assert page.log.errors() == []
    page.wait_for_selector(C.WIDGET_ANY, timeout=15_000)
    marks = page.eval_on_selector_all(
        ".cell_output", "els => els.filter(e => e.querySelector('.jupyter-widgets'))"
        ".map(e => getComputedStyle(e, '::before').content)")
    assert marks and all("live in JupyterLab" in m for m in marks), (
        f"saved widgets on the interactive page are not marked 'live in JupyterLab': {marks}")
    shoot(page, "docs-interactive")


def test_api_lists_solve_and_jacobian_with_rendered_maths(docs_site: str, page: Any, shoot: Any) -> None:
    _open(page, docs_site + "api.html")
    for name in ("solve", "jacobian"):
        entry = page.locator(C.API_ENTRY.format(name=name))
        assert entry.count() == 1, f"api.html does not document ikteach.{name}"
        assert entry.is_visible()
    page.wait_for_selector(C.MATHJAX_OUTPUT, timeout=15_000)
    assert page.locator(C.MATHJAX_OUTPUT).count() >= 1
    assert page.locator(C.MATHJAX_ERROR).count() == 0, "MathJax could not typeset some maths"
    unrendered = page.eval_on_selector_all("span.math, div.math", "els => els.filter(e => !e.querySelector('mjx-container')).length")
    assert unrendered == 0, f"{unrendered} maths elements were not typeset"
    for name in ("solve", "jacobian"):
        n = page.eval_on_selector(C.API_ENTRY.format(name=name),
                                  "dt => dt.nextElementSibling.querySelectorAll('mjx-container').length")
        assert n >= 1, f"the docstring of ikteach.{name} shows no rendered maths (use :math:`…`)"
    import ikteach

    ids = set(page.eval_on_selector_all("dt[id^='ikteach.']", "els => els.map(e => e.id)"))
    undocumented = [n for n in ikteach.__all__ if f"ikteach.{n}" not in ids]
    assert not undocumented, f"api.html does not document {undocumented}"
    src = page.eval_on_selector_all("script[src]", "els => els.map(e => e.src)")
    assert any("vendor/mathjax" in s for s in src), f"MathJax is not served by the site: {src}"
    assert page.log.errors() == []
    shoot(page, "docs-api", full_page=False)
