"""The classroom app with kernels (``ikteach app --voila``: Voilà on the packaged page) in a real browser.

One server for the module, warmed up (its preheated kernel has run the page). Then: the first
view appears (how long it takes is ``benchmarks/bench_class.py``'s business, not a test's); only
a title, help and the panel (no code, no repr, no exercise output); a key press on a target
slider, a drag of the red ball (the view changes *during* the drag) and a method change after
convergence change what the page shows, as the same panel computes in-process; an orbit changes
the view without a websocket frame to the kernel; no request leaves the machine; 10 visits (tabs
opened and closed one after another) leave at most 2 kernels running; at 390 px wide nothing is
cut or hidden.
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
from .conftest import Server, clean_env, free_port, start_server, unavailable


def kernels(server: Server) -> int:
    """Kernel processes under the app's process tree."""
    import psutil

    try:
        procs = psutil.Process(server.proc.pid).children(recursive=True)
    except psutil.NoSuchProcess:
        return 0
    n = 0
    for p in procs:
        try:
            n += any("ipykernel" in part for part in p.cmdline())
        except (psutil.NoSuchProcess, psutil.AccessDenied):
            pass
    return n


@pytest.fixture(scope="module")
def classroom(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Server]:
    try:
        import psutil  # noqa: F401
        import voila  # noqa: F401
    except ImportError as exc:
        unavailable(f"{exc.name} is not installed (pip install -e \".[test]\")")
    port = free_port()
    script = Path(sys.executable).parent / "ikteach"
    # idle kernels (a tab closed before its kernel connected) are shut down after 20 s here
    cmd = ([str(script), "app", "--voila", "--port", str(port), "--cull-idle", "20"] if script.exists()
           else [sys.executable, "-m", "ikteach", "app", "--voila", "--port", str(port), "--cull-idle", "20"])
    url = f"http://127.0.0.1:{port}/"
    server = start_server(cmd, url + "voila/static/voila.js", tmp_path_factory.mktemp("app") / "app.log",
                          cwd=tmp_path_factory.mktemp("app-cwd"), env=clean_env(), timeout=120, url=url)
    try:
        V.wait(lambda: "is filled with" in server.log_tail(200), 120, "the preheated kernel")
        time.sleep(1.0)
        yield server
    finally:
        server.stop()


def panel_in_process() -> Any:
    """The panel the page shows, built here the same way (bundled skeleton: the server's env is clean)."""
    import ikteach

    with C.bundled_environment():
        cs = ikteach.course_setup()
        R = cs.chain.reach
        panel = ikteach.ReachPanel(cs.sk, cs.pose, start=cs.start, end=cs.end, target=cs.target, method="lm",
                                   lam=0.1 * R, tol=1e-4 * R, max_iter=200, view="browser")
        panel.solve()
        return panel


def open_app(page: Any, server: Server) -> float:
    t0 = time.monotonic()
    page.goto(server.url, wait_until="commit", timeout=120_000)
    V.wait_for_view(page, 60)
    page.locator(C.READOUT_FIELD.format(key="iterations")).first.wait_for(state="visible", timeout=60_000)
    return time.monotonic() - t0


def test_app_page_and_interaction(classroom: Server, page: Any, shoot: Any) -> None:
    frames = V.Frames(page)
    open_app(page, classroom)
    text = page.locator("body").inner_text()
    assert "Reach for the target" in text
    assert page.locator(".jp-InputArea-editor, .cm-editor, .CodeMirror").count() == 0, "the app shows code"
    for bad in ("ReachPanel(", "not yet", "Traceback", "import ikteach"):
        assert bad not in text, f"the page shows {bad!r}"
    assert V.mode(page) == "live"
    shoot(page, "app-start", full_page=True)

    panel = panel_in_process()
    before = C.Readout.from_fields(C.read_readout(page))
    assert before.matches(C.Readout.from_result(panel.result)), (before, panel.result)

    # a key press on the target x slider: the view and the readout change, as the library computes
    px0 = V.pixels(page)
    handle = page.locator(C.TARGET_HANDLE.format(axis="x")).first
    handle.focus()
    handle.press("ArrowRight")
    t = panel.target
    t[0] = min(panel.x.value + panel.x.step, panel.x.max)
    expected = C.Readout.from_result(panel.set_target(*t))
    V.wait(lambda: V.pixels(page) != px0, 10, "the view to change after a key press")
    shown = V.wait(lambda: (r := C.read_readout(page)) and C.Readout.from_fields(r).matches(expected) and r,
                   10, f"the readout to show {expected}")
    assert shown

    # a method change after convergence: a new run from the start pose (compare mode)
    page.locator(C.METHOD_SELECT).first.select_option(label="pinv")
    panel.method_w.value = "pinv"
    expected = C.Readout.from_result(panel.result)
    assert expected.iterations > 0, "compare mode solves from the start pose: iterations > 0"
    V.wait(lambda: (r := C.read_readout(page)) and C.Readout.from_fields(r).matches(expected), 10,
           f"the readout to show {expected} after the method change")

    # a drag of the red ball: the view and the readout change during the drag, before the release
    seen: list[tuple[str, dict[str, str]]] = []

    def during(k: int) -> None:
        page.wait_for_timeout(120)
        seen.append((V.pixels(page), C.read_readout(page)))

    px_before, ro_before = V.pixels(page), C.read_readout(page)
    V.drag_target(page, -60, -40, steps=5, during=during)
    changed = [k for k, (px, _) in enumerate(seen) if px != (seen[k - 1][0] if k else px_before)]
    assert len(changed) >= 4, f"the view changed in only {len(changed)} of 5 moves of the drag"
    assert any(ro != ro_before for _, ro in seen), "the readout did not change during the drag"
    xs = float(page.locator(C.TARGET_READOUT.format(axis="x")).first.inner_text().replace("\u2212", "-"))
    assert abs(xs - panel.x.value) > 0.5 * panel.x.step, "the x slider did not follow the ball"
    V.check_kernel_agrees(page)  # Voilà: the page solved each move, the kernel repeated them and agrees
    V.check_request_goes_first(page, frames)  # (the view's arrow key: the kernel's request first)

    # a fast drag (3 moves a frame for 40 frames): the page solves every frame; to the kernel go its
    # coalesced solve requests (one in flight) and the sliders, play widget and iteration slider
    # with the text (twice a second), not a message a frame
    page.wait_for_timeout(1000)
    n0 = frames.count()
    r = page.locator(V.VIEW).first.evaluate(V.DRIVE)
    sent = frames.count() - n0
    most = r["ms"] / 500 + 2
    assert r["solves"] >= 10 and r["poses"] <= r["frames"], r
    assert sent <= r["acks"] + 2 + 6 * most, f"{sent} websocket frames to the kernel in a drag: {r}"
    V.check_kernel_agrees(page)

    # orbit: the view turns, no message to the kernel
    V.check_orbit_stays_in_browser(page, frames, settle_ms=500)
    shoot(page, "app-after", full_page=True)
    assert page.log.external_requests == [], f"requests to outside hosts: {page.log.external_requests}"
    assert page.log.page_errors == [], f"uncaught exceptions in the app: {page.log.page_errors}"


def test_three_visits_each_get_the_view(classroom: Server, browser: Any) -> None:
    """Three visits to the warm server, one after another: each gets the drawn skeleton and the
    readout. How long that takes is measured by ``benchmarks/bench_class.py``, not asserted here
    (CI runs on a shared machine)."""
    times = []
    for _ in range(3):
        filled = classroom.log_tail(10_000).count("is filled with")
        context = browser.new_context(viewport={"width": 1280, "height": 900})
        page = context.new_page()
        times.append(open_app(page, classroom))
        page.close(run_before_unload=True)
        context.close()
        V.wait(lambda n=filled: classroom.log_tail(10_000).count("is filled with") > n, 120, "the pool to refill")
        time.sleep(1.0)
    print(f"first view: {', '.join(f'{t:.2f}' for t in times)} s")
    assert len(times) == 3


def test_app_at_390px(classroom: Server, browser: Any, shoot: Any) -> None:
    context = browser.new_context(viewport={"width": 390, "height": 844}, device_scale_factor=2,
                                  is_mobile=True, has_touch=True)
    try:
        page = context.new_page()
        open_app(page, classroom)
        page.wait_for_timeout(500)
        shoot(page, "app-390px", full_page=True)
        problems = V.cut_or_hidden(page, C.PANEL)
        assert problems == [], f"at 390 px: {problems}"
        curve = page.locator(".ikteach-error-curve svg").first
        assert curve.is_visible() and curve.bounding_box()["width"] > 200, "the error curve is hidden on a phone"
        for name in ("solve", "1 iteration", "reset", "play"):
            assert page.get_by_role("button", name=name).first.is_visible(), f"the {name} button lost its label"
    finally:
        context.close()


VISITS = 10  # each a kernel: more than the preheated pool (2) plus what one visit can leave behind


def test_closed_visits_leave_at_most_two_kernels(classroom: Server, browser: Any) -> None:
    """``VISITS`` tabs opened and closed in turn: the kernels of closed tabs are shut down, so at
    most the preheated pool (2) is left, however many visits there were."""
    external: list[str] = []
    for _ in range(VISITS):
        context = browser.new_context(viewport={"width": 1280, "height": 900})
        page = context.new_page()
        page.on("request", lambda req: None if req.url.startswith(("http://127.0.0.1", "data:", "blob:"))
                else external.append(req.url))
        open_app(page, classroom)
        page.close(run_before_unload=True)  # the tab closes (as a person closes it: unload handlers run)
        context.close()
    V.wait(lambda: kernels(classroom) <= 2, 90, "at most 2 kernels", interval=0.5)
    print(f"kernels after {VISITS} visits: {kernels(classroom)}")
    assert external == [], f"requests to outside hosts: {sorted(set(external))[:5]}"
