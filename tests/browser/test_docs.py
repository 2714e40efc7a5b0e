"""The built course site in a real browser: pages, JavaScript errors, animations, widgets, maths.

Needs ``docs/_build/html`` (``python -m sphinx -W -b html docs docs/_build/html``).
"""

from __future__ import annotations

import base64
import io
import json
import sys
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any
from urllib.parse import unquote, urlparse

import pytest

from . import contract as C
from .conftest import DOCS_HTML, NOTEBOOKS, REQUIRE, SCREENSHOTS, PageLog, notebooks, unavailable

#: Every page of the site: each Markdown page of docs/ and each course notebook.
FIXED_PAGES = sorted(p.stem for p in (DOCS_HTML.parents[2] / "docs").glob("*.md") if p.stem != "README")
PAGES = FIXED_PAGES + [f"notebooks/{nb.stem}" for nb in notebooks()]
WIDTHS = (1280, 390)  # a projector / laptop, and a phone
MIN_FIGURE_TEXT_PX = 10.0


def _html(page_name: str) -> str:
    path = DOCS_HTML / f"{page_name}.html"
    return path.read_text(errors="replace") if path.is_file() else ""


def _open(page: Any, url: str) -> None:
    """Load a page, let MathJax typeset and the widget manager render, then settle."""
    response = page.goto(url, wait_until="networkidle")
    assert response is not None and response.ok, f"{url}: HTTP {response.status if response else '?'}"
    # a 2 MB page (animation frames) can still be parsing when the network is idle
    page.wait_for_function("() => document.readyState === 'complete'", timeout=60_000)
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
    # the reach view solves in the page (ik.js), so no widget output may say it is only a saved
    # snapshot that is "live in JupyterLab" (it was, while the page snapped to a precomputed grid)
    assert marks and not any("live in JupyterLab" in m for m in marks), (
        f"a widget on the interactive page still says it is live only in JupyterLab: {marks}")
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
    unrendered = page.eval_on_selector_all("span.math, div.math",
                                           "els => els.filter(e => !e.querySelector('mjx-container')).length")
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


# --- the site as a course: every page at two widths ---------------------------------------------------
@pytest.fixture
def page_at(browser: Any) -> Iterator[Callable[[int], Any]]:
    """``page_at(width)``: a fresh page of that viewport width (900 px high) with a :class:`PageLog`."""
    contexts: list[Any] = []

    def make(width: int) -> Any:
        context = browser.new_context(viewport={"width": width, "height": 900}, device_scale_factor=1)
        contexts.append(context)
        pg = context.new_page()
        pg.set_default_timeout(30_000)
        pg.log = PageLog()  # type: ignore[attr-defined]
        pg.log.attach(pg)
        return pg

    yield make
    for context in contexts:
        context.close()


MENU_BUTTON = ".article-header-buttons .primary-toggle, .bd-header-article .primary-toggle:visible"
SIDEBAR = "#pst-primary-sidebar"
SIDEBAR_DIALOG = "dialog#pst-primary-sidebar-modal"


def _sidebar_state(page: Any) -> dict[str, Any]:
    return dict(page.evaluate("""() => {
        const s = document.querySelector('#pst-primary-sidebar');
        const d = document.querySelector('dialog#pst-primary-sidebar-modal');
        const r = s.getBoundingClientRect();
        const links = [...document.querySelectorAll('dialog[open] .bd-links a, #pst-primary-sidebar .bd-links a')]
            .filter(a => { const q = a.getBoundingClientRect();
                           return q.width > 0 && q.right > 0 && q.left < innerWidth
                                  && getComputedStyle(a).visibility === 'visible'; });
        return {sidebar_visible: getComputedStyle(s).visibility === 'visible' && r.right > 0 && r.width > 0,
                dialog_open: !!(d && d.open), links: links.map(a => a.getAttribute('href'))};
    }"""))


@pytest.mark.parametrize("width", WIDTHS)
def test_menu_button_opens_the_site_menu_on_every_page(docs_site: str, page_at: Callable[[int], Any],
                                                       width: int, shoot: Any) -> None:
    """The article header's ☰ opens the navigation: at 390 px as a dialog with the course's links
    (Escape closes it), at 1280 px it hides the sidebar and brings it back."""
    page = page_at(width)
    failures = []
    for name in PAGES:
        _open(page, f"{docs_site}{name}.html")
        page.log.clear()  # errors while loading are test_page_has_no_javascript_error's; here: the menu's
        button = page.locator(MENU_BUTTON).first
        if not button.is_visible():
            failures.append(f"{name}: no visible menu button")
            continue
        before = _sidebar_state(page)
        button.click()
        page.wait_for_timeout(400)
        after = _sidebar_state(page)
        if width < 992:
            ok = (not before["dialog_open"] and after["dialog_open"]
                  and len(after["links"]) >= len(PAGES) - 2)  # (api and the page itself may differ)
            if name == "index":
                shoot(page, f"docs-menu-open-{width}", full_page=False)
            page.keyboard.press("Escape")
            page.wait_for_timeout(300)
            ok = ok and not _sidebar_state(page)["dialog_open"]
        else:
            button.click()
            page.wait_for_timeout(400)
            again = _sidebar_state(page)
            ok = before["sidebar_visible"] and not after["sidebar_visible"] and again["sidebar_visible"]
        if not ok:
            failures.append(f"{name}: before {before}, after the click {after}")
        errors = page.log.errors()
        if errors:
            failures.append(f"{name}: JavaScript errors when the menu was used: {errors}")
        page.log.clear()
    assert not failures, f"at {width} px the menu button did not work:\n" + "\n".join(failures)


_MATHS_BOXES = """() => [...document.querySelectorAll("div.math mjx-container[display='true']")].map((e, i) => {
    e.dataset.ikteachMaths = String(i);
    return {i, text: e.textContent.slice(0, 40), client: e.clientWidth, scroll: e.scrollWidth};
})"""


def _shot_of(page: Any, selector: str, pad: int = 8) -> bytes:
    el = page.locator(selector)
    el.scroll_into_view_if_needed()
    box = el.bounding_box()
    assert box is not None
    clip = {"x": max(0.0, box["x"] - pad), "y": max(0.0, box["y"] - pad),
            "width": box["width"] + 2 * pad, "height": box["height"] + 2 * pad}
    return bytes(page.screenshot(clip=clip))


def _maths_clipped(page: Any) -> list[str]:
    """Display formulas of the open page that are cut off: wider than their box (scrolled), or
    whose picture changes when their box stops clipping (``overflow: visible``)."""
    found = []
    for m in page.evaluate(_MATHS_BOXES):
        if m["scroll"] > m["client"] + 1:
            found.append(f"{m['text']!r} is {m['scroll']} px wide in a {m['client']} px column")
            continue
        sel = f"mjx-container[data-ikteach-maths='{m['i']}']"
        clipped = _shot_of(page, sel)
        page.eval_on_selector(sel, "e => { e.style.overflow = 'visible'; }")
        free = _shot_of(page, sel)
        page.eval_on_selector(sel, "e => { e.style.overflow = ''; }")
        if clipped != free:
            found.append(f"{m['text']!r}: its box cuts off part of the drawing")
    return found


@pytest.mark.parametrize("width", WIDTHS)
def test_display_maths_is_never_clipped(docs_site: str, page_at: Callable[[int], Any], width: int) -> None:
    page = page_at(width)
    failures = []
    n = 0
    for name in PAGES:
        if 'class="math' not in _html(name):
            continue
        _open(page, f"{docs_site}{name}.html")
        page.wait_for_function("() => document.documentElement.dataset.ikteachMathsFitted === 'yes'",
                               timeout=15_000)
        n += page.locator("div.math mjx-container[display='true']").count()
        failures += [f"{name}: {f}" for f in _maths_clipped(page)]
    assert n > 0, "no display maths found on the site"
    assert not failures, f"at {width} px:\n" + "\n".join(failures)


def _png_bytes(src: str, page_url: str) -> bytes | None:
    """The PNG behind an ``img`` (a ``data:`` URI, or a file of the built site)."""
    if src.startswith("data:image/png;base64,"):
        return base64.b64decode(src.split(",", 1)[1])
    path = urlparse(src).path
    if not path.endswith(".png"):
        return None
    file = DOCS_HTML / unquote(path).lstrip("/")
    return file.read_bytes() if file.is_file() else None


def figure_text_sizes(page: Any, page_url: str) -> list[dict[str, Any]]:
    """Every matplotlib PNG of the open page: its natural and rendered width and its smallest text
    in rendered pixels (the PNG's ``ikteach:min_text_px`` × rendered / natural width)."""
    from PIL import Image

    imgs = page.evaluate("""() => [...document.querySelectorAll('article img')].map(e => {
        const r = e.getBoundingClientRect();
        return {src: e.src, id: e.id, natural: e.naturalWidth, rendered: r.width};
    })""")
    out = []
    for img in imgs:
        data = _png_bytes(img["src"], page_url)
        if data is None or not img["natural"]:
            continue
        text = Image.open(io.BytesIO(data)).text  # type: ignore[attr-defined]
        if "Matplotlib" not in text.get("Software", ""):
            continue
        px = text.get("ikteach:min_text_px")
        scale = img["rendered"] / img["natural"]
        out.append({"img": img["id"] or img["src"].rsplit("/", 1)[-1][:40], "natural": img["natural"],
                    "rendered": round(img["rendered"], 1), "min_text_px": None if px is None else float(px),
                    "rendered_text_px": None if px is None else round(float(px) * scale, 2),
                    "text": text.get("ikteach:min_text", "")})
    return out


FIGURE_PAGES = [p for p in PAGES if p.startswith("notebooks/")]
FIGURE_REPORT = SCREENSHOTS / "figure_text.json"


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("name", FIGURE_PAGES)
def test_figure_text_is_at_least_10px_at_the_rendered_size(docs_site: str, page_at: Callable[[int], Any],
                                                            name: str, width: int) -> None:
    """Each figure's smallest text, as the page shows it: recorded in the PNG when the site was built
    (``docs/kernel_startup.py``) and scaled by the figure's rendered / natural width."""
    page = page_at(width)
    _open(page, f"{docs_site}{name}.html")
    sizes = figure_text_sizes(page, f"{docs_site}{name}.html")
    measured = [s for s in sizes if s["rendered_text_px"] is not None]
    report = json.loads(FIGURE_REPORT.read_text()) if FIGURE_REPORT.is_file() else {}
    report[f"{name}@{width}"] = {"figures": len(sizes),
                                 "smallest_px": min((s["rendered_text_px"] for s in measured), default=None),
                                 "sizes": sizes}
    FIGURE_REPORT.parent.mkdir(parents=True, exist_ok=True)
    FIGURE_REPORT.write_text(json.dumps(report, indent=1, sort_keys=True))
    if sizes and not measured:
        pytest.fail(f"{name}: {len(sizes)} figures but none records its text size: was the site built "
                    "with docs/kernel_startup.py (docs/conf.py installs it)?")
    small = [s for s in measured if s["rendered_text_px"] < MIN_FIGURE_TEXT_PX]
    assert not small, (f"{name} at {width} px: {len(small)} of {len(measured)} figures show text smaller than "
                       f"{MIN_FIGURE_TEXT_PX:g} px: " + "; ".join(
                           f"{s['img']}: {s['text']!r} {s['min_text_px']:.1f} px drawn, shown at "
                           f"{s['rendered']:.0f}/{s['natural']} px wide = {s['rendered_text_px']:.1f} px"
                           for s in small[:6]))


def _docs_module(name: str) -> Any:
    docs = str(DOCS_HTML.parents[2] / "docs")
    if docs not in sys.path:
        sys.path.insert(0, docs)
    return __import__(name)


def test_exercises_page_lists_every_checker_with_its_notebook(docs_site: str, page: Any, shoot: Any) -> None:
    course_pages = _docs_module("course_pages")
    names = [name for name, _, _ in course_pages.checkers()]
    assert len(names) >= 20
    _open(page, docs_site + "exercises.html")
    text = page.inner_text("article")
    missing = [n for n in names if n not in text]
    assert not missing, f"exercises.html does not list {missing}"
    uses = course_pages.notebook_uses(notebooks())
    unused = [n for n in names if n not in uses]
    assert not unused, f"no notebook calls {unused}"
    hrefs = page.eval_on_selector_all("article a[href*='notebooks/']", "els => els.map(e => e.href)")
    for nb in {uses[n][0] for n in names}:
        assert any(f"notebooks/{Path(nb).stem}.html" in h for h in hrefs), f"exercises.html does not link {nb}"
    for h in set(hrefs):
        r = page.request.get(h.split("#")[0])
        assert r.ok, f"exercises.html links to {h}: HTTP {r.status}"
    for width in WIDTHS:
        page.set_viewport_size({"width": width, "height": 900})
        shoot(page, f"docs-exercises-{width}", full_page=False)


def test_students_site_has_no_solutions(docs_site: str) -> None:
    """The reference solutions appear only in the teachers' build (``-t teacher``)."""
    course_pages = _docs_module("course_pages")
    assert not (DOCS_HTML / "teacher").exists(), "the students' site has a teacher/ folder"
    import html
    import inspect

    bodies = []
    for fn in course_pages.solutions():
        last = inspect.getsource(fn).rstrip().splitlines()[-1].strip()
        if len(last) > 25:
            bodies.append(html.escape(last, quote=False))
    assert len(bodies) >= 5
    pages = [p for p in DOCS_HTML.rglob("*.html")]
    leaks = [(p.relative_to(DOCS_HTML).as_posix(), b) for p in pages for b in bodies
             if b in p.read_text(errors="replace")]
    assert not leaks, f"solution code on the students' site: {leaks[:5]}"


def test_notebook_pages_offer_the_notebook_and_a_launch_link(docs_site: str, page: Any) -> None:
    for nb in notebooks():
        _open(page, f"{docs_site}notebooks/{nb.stem}.html")
        links = page.eval_on_selector_all(".article-header-buttons a[href]", "els => els.map(e => e.href)")
        ipynb = [h for h in links if h.endswith(f"{nb.name}") and "_sources" in h]
        assert ipynb, f"{nb.name}: no download link to the notebook in {links}"
        r = page.request.get(ipynb[0])
        assert r.ok and json.loads(r.body())["cells"], f"{nb.name}: the download link {ipynb[0]} does not serve it"
        assert any(h.endswith(f"/lab/tree/{nb.name}") for h in links), f"{nb.name}: no JupyterLab link in {links}"


@pytest.mark.parametrize("width", WIDTHS)
def test_screenshots_of_the_course_pages(docs_site: str, page_at: Callable[[int], Any], width: int,
                                         shoot: Any) -> None:
    """Screenshots to look at (tests/browser/screenshots/docs-*-WIDTH.png): the index, the
    conventions, the first notebook and the exercises."""
    page = page_at(width)
    first = f"notebooks/{notebooks()[0].stem}" if notebooks() else "index"
    for name in ("index", "conventions", first, "exercises"):
        _open(page, f"{docs_site}{name}.html")
        assert page.log.errors() == [], f"{name}: JavaScript errors"
        shoot(page, f"docs-{Path(name).name}-{width}", full_page=False)
    _open(page, f"{docs_site}conventions.html")
    page.locator("div.math").nth(4).scroll_into_view_if_needed()
    shoot(page, f"docs-conventions-pinv-{width}", full_page=False)


#: the notebooks' longest code line (tests/test_notebooks.py holds the notebooks to it)
CODE_CHARS = 79

_CODE_CELLS = """() => [...document.querySelectorAll('div.cell_input pre')].map(pre => {
    const text = pre.textContent;
    const scrolls = pre.scrollWidth > pre.clientWidth + 1;
    const probe = document.createElement('span');
    probe.textContent = '0'.repeat(100);
    pre.appendChild(probe);
    const ch = probe.getBoundingClientRect().width / 100;
    probe.remove();
    const st = getComputedStyle(pre);
    const inner = pre.clientWidth - parseFloat(st.paddingLeft) - parseFloat(st.paddingRight);
    return {fits: Math.floor(inner / ch + 1e-6), scrolls, text: text.slice(0, 40),
            longest: Math.max(...text.split('\\n').map(line => line.length))};
})"""


def test_code_cells_show_79_characters_at_1280_px(docs_site: str, page_at: Callable[[int], Any]) -> None:
    """On a projector (1280 px) every code cell has room for 79 characters, the notebooks' longest
    line: no cell hides the end of a line behind a scrollbar."""
    page = page_at(1280)
    failures, n = [], 0
    for name in FIGURE_PAGES:
        _open(page, f"{docs_site}{name}.html")
        for cell in page.evaluate(_CODE_CELLS):
            n += 1
            if cell["fits"] < CODE_CHARS or (cell["scrolls"] and cell["longest"] <= CODE_CHARS):
                failures.append(f"{name}: room for {cell['fits']} characters, longest line {cell['longest']}"
                                f"{', scrolls' if cell['scrolls'] else ''}: {cell['text']!r}")
    assert n > 0, "no code cell found on the notebook pages"
    assert not failures, f"{len(failures)} of {n} code cells at 1280 px:\n" + "\n".join(failures[:20])


_SIDEWAYS = """() => {
    const right = innerWidth + 1;
    const scrollsByItself = e => ['auto', 'scroll'].includes(getComputedStyle(e).overflowX)
                                 && e.getBoundingClientRect().right <= right;
    const outside = [...document.querySelectorAll('article *')].filter(e => {
        const r = e.getBoundingClientRect();
        if (r.width === 0 || r.right <= right) return false;
        if (e.closest('mjx-assistive-mml')) return false;   // MathJax's invisible copy for screen readers
        for (let a = e.parentElement; a && a.tagName !== 'ARTICLE'; a = a.parentElement) {
            if (scrollsByItself(a)) return false;   // a code block, an output, a formula, a table
        }
        return true;
    });
    return {page: document.documentElement.scrollWidth - innerWidth,
            outside: outside.slice(0, 4).map(e => `${e.tagName.toLowerCase()}.${e.className} reaches `
                + `${Math.round(e.getBoundingClientRect().right)} px: ${(e.textContent || '').trim().slice(0, 50)}`)};
}"""


def test_no_page_scrolls_sideways_on_a_phone(docs_site: str, page_at: Callable[[int], Any], shoot: Any) -> None:
    """At 390 px no page is wider than the screen, and no text of an article reaches past its right
    edge (long signatures, type annotations and inline code wrap); only boxes that scroll by
    themselves — code, outputs, formulas, tables — may be wider inside."""
    page = page_at(390)
    failures = []
    for name in PAGES:
        _open(page, f"{docs_site}{name}.html")
        found = page.evaluate(_SIDEWAYS)
        if found["page"] > 0 or found["outside"]:
            failures.append(f"{name}: the page is {found['page']} px wider than the screen; "
                            + "; ".join(found["outside"]))
    assert not failures, "at 390 px:\n" + "\n".join(failures)
