"""The classroom app without kernels (``ikteach app``: the reach page as static files) in a browser.

One server for the module. Ten browser contexts open the page at once; each must get the panel
(the view drawn, the readout, every control labelled) and, after a key press on its target x
slider, show the readout that ``ikteach.solve`` gives for the moved target (the page solves it:
there is no kernel to ask). Meanwhile and afterwards the server is one process with no child (no
kernel), and no page asks another host for anything. How fast all that is, is measured by
``benchmarks/bench_class.py``, not asserted here.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from . import contract as C
from . import view as V
from .conftest import PageLog, Server, clean_env, free_port, start_server

VISITORS = 10
TARGET_X = ".widget-slider:has(label:text-is('target x')) input[type=range]"
READY = "#panel[data-ready='1']"


def children(server: Server) -> list[str]:
    import psutil

    try:
        return [" ".join(p.cmdline()) for p in psutil.Process(server.proc.pid).children(recursive=True)]
    except psutil.NoSuchProcess:
        return []


@pytest.fixture(scope="module")
def static_app(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Server]:
    pytest.importorskip("psutil")
    port = free_port()
    cmd = [sys.executable, "-m", "ikteach", "app", "--port", str(port)]
    url = f"http://127.0.0.1:{port}/"
    server = start_server(cmd, url + "state.json", tmp_path_factory.mktemp("app") / "app.log",
                          cwd=tmp_path_factory.mktemp("app-cwd"), env=clean_env(), timeout=120, url=url)
    try:
        yield server
    finally:
        server.stop()


def expected_after_key(panel: Any) -> C.Readout:
    """The readout of the packaged panel after one ArrowRight on target x (one slider step)."""
    t = panel.target
    t[0] = min(panel.x.value + panel.x.step, panel.x.max)
    return C.Readout.from_result(panel.set_target(*t))


def open_visitors(browser: Any, server: Server, n: int) -> tuple[list[Any], list[Any], list[PageLog]]:
    """``n`` browser contexts that load the page at the same time, each until its panel is drawn."""
    contexts, pages, logs = [], [], []
    for _ in range(n):
        ctx = browser.new_context(viewport={"width": 1280, "height": 900})
        pg = ctx.new_page()
        log = PageLog()
        log.attach(pg)
        contexts.append(ctx)
        pages.append(pg)
        logs.append(log)
    for pg in pages:  # all of them load at once
        pg.goto(server.url, wait_until="commit", timeout=120_000)
    for pg in pages:
        pg.wait_for_selector(READY, timeout=120_000)
        V.wait_for_view(pg, 60)
        pg.locator(C.READOUT_FIELD.format(key="iterations")).first.wait_for(state="visible", timeout=60_000)
    return contexts, pages, logs


def check_clean(logs: list[PageLog]) -> None:
    for k, log in enumerate(logs):
        assert log.external_requests == [], f"visitor {k} asked other hosts: {log.external_requests[:3]}"
        assert log.page_errors == [], f"visitor {k}: {log.page_errors[:3]}"
        assert log.failed_requests == [], f"visitor {k}: {log.failed_requests[:3]}"


def test_ten_visitors_at_once_each_get_the_panel_and_no_kernel(static_app: Server, browser: Any) -> None:
    from .test_app import panel_in_process

    contexts, pages, logs = open_visitors(browser, static_app, VISITORS)
    try:
        assert children(static_app) == [], "the app started a process (a kernel?)"
        start = C.Readout.from_result(panel_in_process().result)
        for k, pg in enumerate(pages):
            text = pg.locator("body").inner_text()
            assert "Reach for the target" in text and "Traceback" not in text
            assert C.Readout.from_fields(C.read_readout(pg)).matches(start), (k, C.read_readout(pg), start)
            unlabelled = pg.evaluate("""() => [...document.querySelectorAll('input, select')]
                .filter(e => !(e.labels && e.labels.length) && !e.getAttribute('aria-label')).length""")
            assert unlabelled == 0, f"visitor {k}: {unlabelled} controls without a label"
            for name in ("solve", "1 iteration", "reset"):
                assert pg.get_by_role("button", name=name).first.is_visible(), f"visitor {k}: no {name} button"
        check_clean(logs)
    finally:
        for ctx in contexts:
            ctx.close()
    time.sleep(0.5)
    assert children(static_app) == [] and static_app.proc.poll() is None, "the server is still one process"


def test_every_visitor_solves_in_the_page(static_app: Server, browser: Any, shoot: Any) -> None:
    """Ten visitors at once each press ArrowRight on target x: each page shows the readout that
    ``ikteach.solve`` gives for the moved target (solved by ik.js there: the server has no kernel to
    ask), and its view changes."""
    from .test_app import panel_in_process

    contexts, pages, logs = open_visitors(browser, static_app, VISITORS)
    try:
        expected = expected_after_key(panel_in_process())
        px0 = [V.pixels(pg) for pg in pages]
        for pg in pages:
            handle = pg.locator(TARGET_X).first
            handle.focus()
            handle.press("ArrowRight")
        for k, pg in enumerate(pages):
            V.wait(lambda pg=pg, k=k: V.pixels(pg) != px0[k], 10, f"visitor {k}'s view to change")
            V.wait(lambda pg=pg: (r := C.read_readout(pg)) and C.Readout.from_fields(r).matches(expected), 10,
                   f"visitor {k}'s readout to show {expected} (solved in the page)")
        shoot(pages[0], "app-static-solved", full_page=True)
        assert children(static_app) == [], "the app started a process (a kernel?)"
        check_clean(logs)
    finally:
        for ctx in contexts:
            ctx.close()


def test_the_page_says_what_went_wrong_without_a_state(static_app: Server, page: Any, tmp_path: Path) -> None:
    """A state that does not load gives a one-line message on the page, not a blank panel."""
    page.route("**/state.json", lambda route: route.fulfill(status=500, body="no"))
    page.goto(static_app.url)
    msg = page.locator("#panel [role=alert]").first
    msg.wait_for(state="visible", timeout=30_000)
    assert "could not be shown" in msg.inner_text() and "\n" not in msg.inner_text().strip()


# Counts every WebGL context the page makes (before any of its scripts runs).
COUNT_CONTEXTS = """
(() => {
  const made = window.__webglContexts = [];
  const get = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (kind, ...rest) {
    const ctx = get.call(this, kind, ...rest);
    if (ctx && /webgl/.test(String(kind)) && !made.includes(ctx)) made.push(ctx);
    return ctx;
  };
})();
"""


def test_a_page_asks_the_gpu_for_one_context_two_programs_and_one_frame(static_app: Server, browser: Any) -> None:
    """What one visitor's page costs the GPU process that every page of a browser shares (30 tabs
    of a class in one browser wait on it in turn): a software WebGL gets one context (no separate
    probe for software rendering), the scene two shader programs (every solid one instanced
    material, every line one vertex-coloured material), and the page draws one frame until it is
    touched (the ResizeObserver's first call with the same size drew a second). Counts, not times:
    ``benchmarks/bench_class.py`` measures what they cost."""
    ctx = browser.new_context(viewport={"width": 1280, "height": 900})
    try:
        ctx.add_init_script(COUNT_CONTEXTS)
        pg = ctx.new_page()
        pg.goto(static_app.url)
        pg.wait_for_selector(READY, timeout=120_000)
        V.wait_for_view(pg, 60)
        pg.wait_for_timeout(1500)  # time for any frame still to come
        got = pg.evaluate("""() => { const v = document.querySelector('.ikteach-view');
            const s = v.__ikteach.view;
            return { software: s.software, contexts: window.__webglContexts.length,
                     programs: s.renderer.info.programs.length, frames: +v.dataset.frames }; }""")
        assert got["contexts"] == (1 if got["software"] else 2), got
        assert got["programs"] == 2, got
        assert got["frames"] == 1, got
    finally:
        ctx.close()


def test_both_play_controls_step_through_the_iterations(static_app: Server, page: Any) -> None:
    """*play* (the button: the last solve from its first iteration) and the play widget's own ▶
    each step the view through the iterations of the last solve, with no kernel to send the clip
    (the ▶ alone moved the iteration slider and drew nothing; *play* drew one frame and stopped)."""
    page.goto(static_app.url, wait_until="commit", timeout=120_000)
    page.wait_for_selector(READY, timeout=120_000)
    V.wait_for_view(page, 60)
    page.locator(C.METHOD_SELECT).first.select_option(label="transpose")  # (from the start pose: many)
    V.wait(lambda: int(C.read_readout(page).get("iterations", "0")) > 10, 10, "a solve of many iterations")
    V.check_play_steps(page, page.get_by_label("play the iterations").first.click, "the play widget's ▶")
    page.get_by_label("pause").first.click()
    V.check_play_steps(page, page.get_by_role("button", name="play", exact=True).first.click, "the play button")
    assert page.get_by_label("pause").first.is_visible(), "the play widget does not say it is playing"
    assert page.log.page_errors == []
