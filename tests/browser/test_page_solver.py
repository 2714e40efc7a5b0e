"""The reach panel solving in the page, with no kernel: a panel saved as a static page (the widget
state, the site's widget manager, the view's bundle served once), driven in Chromium.

Every control changes the pose or the readout, the arrow keys move the target, bad input gives a
one-line message and keeps the last good pose, a rule only Python has says so, the page solves
what ``ikteach.solve`` solves, and the panel passes the axe-core WCAG 2 A/AA audit. No request
leaves the page's own server and nothing goes to a kernel (there is none).
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest

from . import axe
from . import contract as C
from . import view as V
from .static_page import site_panel, write_page
from .weigh import serve


def course_panel(**kw: Any) -> Any:
    import ikteach

    cs = ikteach.course_setup()
    R = cs.chain.reach
    kw = {"method": "dls", "lam": 0.1 * R, "tol": 1e-4 * R, "max_iter": 200, **kw}
    p = site_panel(cs.sk, cs.pose, start=cs.start, end=cs.end, target=cs.target, **kw)
    p.solve()
    return p


@pytest.fixture(scope="module")
def pages(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[str, Any]]:
    """The course panel and two odd ones, saved as static pages, served (gzip, as a host does)."""
    root = tmp_path_factory.mktemp("page-solver")
    panel = course_panel()
    write_page(panel, root / "course", "reach panel, solved in the page")

    def my_rule(J: Any, e: Any, **_params: Any) -> Any:
        return J.T @ e

    write_page(course_panel(method=my_rule), root / "rule", "a Python rule")
    broken = course_panel()
    broken.browser_view.chain_model = {"format": "not a page model"}
    write_page(broken, root / "broken", "a model that does not parse")
    with serve(root) as url:
        yield url, panel


def open_page(page: Any, url: str) -> Any:
    page.goto(url, wait_until="networkidle")
    V.wait_for_view(page, 60)
    view = page.locator(V.VIEW).first
    V.wait(lambda: view.get_attribute("data-controls") == "ready", 30, "the panel's controls")
    page.wait_for_timeout(300)
    return view


def solves(view: Any) -> int:
    return int(view.get_attribute("data-solves") or 0)


def readout(view: Any) -> str:
    """The readout without its time (which changes on every solve)."""
    return " | ".join(p for p in (view.get_attribute("data-readout") or "").split(" | ") if not p.startswith("time"))


def changed(page: Any, view: Any, act: Any, what: str) -> None:
    """``act()`` makes the page solve again, and the pose or the readout changes."""
    n, px, text = solves(view), V.pixels(page), readout(view)
    act()
    V.wait(lambda: solves(view) > n, 10, f"a page solve after {what}")
    page.wait_for_timeout(150)
    assert V.pixels(page) != px or readout(view) != text, f"{what}: neither the pose nor the readout changed"


def test_the_page_solves_what_ikteach_solves(pages: Any, page: Any, shoot: Any) -> None:
    import ikteach

    url, panel = pages
    view = open_page(page, url + "course/")
    assert V.mode(page) == "static" and view.get_attribute("data-solver") == "page"
    frames = V.Frames(page)
    requests: list[str] = []
    page.on("request", lambda r: requests.append(r.url))
    # a drag: the pose changes during it, every move solved in the page
    shots: list[str] = []
    V.drag_target(page, -80, -50, steps=5, during=lambda _k: (page.wait_for_timeout(60), shots.append(V.pixels(page))))
    assert len(set(shots)) >= 4, f"the view changed in only {len(set(shots))} of 5 moves of the drag"
    assert view.get_attribute("data-shown") == "page" and solves(view) >= 4
    assert requests == [] and frames.count() == 0, f"the drag made requests: {requests}"
    # the same problem in Python: the same reason and iterations, the pose to 1e-9 rad
    st = view.evaluate("e => { const s = e.__ikteach.st; return { t: s.cur, theta: s.result.theta, "
                       "theta0: s.result.theta0, reason: s.result.reason, it: s.result.iterations }; }")
    g = panel.settings
    kw = {**panel.state.solve_settings(), "tol": g["tol"], "max_iter": g["max_iter"]}  # step, λ where they apply
    res = ikteach.solve(panel.sk, np.array(st["theta0"]), np.array(st["t"]), chain=panel.chain, **kw)
    assert (res.reason, res.iterations) == (st["reason"], st["it"])
    np.testing.assert_allclose(st["theta"], res.pose.theta, atol=1e-9)
    fields = C.read_readout(page)
    assert C.Readout.from_fields(fields).matches(C.Readout.from_result(res))
    assert "solved in this page" in page.locator(".ikteach-view-status").first.inner_text()
    shoot(page, "page-solver-after-drag", full_page=False)
    assert page.log.errors(lambda m: "favicon" in m) == []


def test_a_drag_solves_once_a_frame_and_announces_sparingly(pages: Any, page: Any) -> None:
    """Several pointer moves in a frame make one solve and one pose drawn in the next; the readout
    and the status line (live regions) are rewritten at most twice a second while the drag goes on
    (bounded by the drag's own length, whatever the machine's speed), and show the last solve on
    release; the x slider follows the target."""
    url, _panel = pages
    view = open_page(page, url + "course/")
    r = view.evaluate(V.DRIVE)
    assert r["solves"] >= 10, f"the drag solved only {r['solves']} times in {r['frames']} frames"
    assert r["solves"] <= r["frames"] < r["moves"], f"more than one solve a frame: {r}"
    assert r["poses"] <= r["frames"], f"more than one pose drawn a frame: {r}"
    most = r["ms"] / 500 + 2  # twice a second, the first write at once and a timer's late one
    assert r["during"]["readout"] <= most and r["during"]["status"] <= most, f"the text was rewritten too often: {r}"
    # the target sliders follow with the text, not every frame (a slider set is sent to a kernel)
    assert 1 <= r["during"]["sliders"] <= most, f"the sliders were set {r['during']['sliders']} times: {r}"
    assert f"iterations: {r['iterations']} |" in (view.get_attribute("data-readout") or ""), "the release's text"
    x = C.number(page.locator(C.TARGET_READOUT.format(axis="x")).first.inner_text())
    assert abs(x - r["cur"][0]) < 2e-3, "the x slider does not follow the drag"
    assert page.log.page_errors == []


COUNT_FRAMES = """async (e) => {
  // the view's frames drawn while the frame index (the iteration slider's jslink) moves twice
  let n = 0; const on = () => { n += 1; };
  e.addEventListener('ikteach-rendered', on);
  const m = e.__ikteach.model, f = m.get('frame');
  m.set('frame', f + 1); m.set('frame', f + 2);
  for (let k = 0; k < 3; k++) await new Promise((r) => requestAnimationFrame(r));
  e.removeEventListener('ikteach-rendered', on);
  return n;
}"""


def test_the_iteration_index_draws_only_a_clip(pages: Any, page: Any) -> None:
    """The frame index moving with no clip shown (the page or a kernel setting the iteration slider
    to the end of a new solve) draws nothing: that pose is on screen already; with the clip *play*
    made, it draws the iteration."""
    url, _panel = pages
    view = open_page(page, url + "course/")
    n = solves(view)
    page.locator(V.VIEW + " .ikteach-view-canvas").first.press("ArrowRight")
    V.wait(lambda: solves(view) > n, 10, "a page solve after a key press")
    page.wait_for_timeout(200)
    assert view.evaluate(COUNT_FRAMES) == 0, "the frame index redrew the pose shown"
    page.get_by_role("button", name="play").first.click()
    V.wait(lambda: view.evaluate("e => !!e.__ikteach.st.result") and view.evaluate(COUNT_FRAMES) > 0, 10,
           "a frame of the clip drawn")
    assert page.log.page_errors == []


def test_the_play_widget_alone_steps_through_the_iterations(pages: Any, page: Any) -> None:
    """The play widget's own ▶, with no *play* press before: the page makes the last solve's clip
    when it starts (no kernel sends one), so the view steps through the iterations."""
    url, _panel = pages
    open_page(page, url + "course/")
    page.locator(".widget-checkbox:has-text('warm start') input").first.uncheck()
    page.locator(C.METHOD_SELECT).first.select_option(label="transpose")  # (from the start pose: many)
    V.wait(lambda: int(C.read_readout(page).get("iterations", "0")) > 10, 10, "a solve of many iterations")
    V.check_play_steps(page, page.get_by_label("play the iterations").first.click, "the play widget's ▶")
    assert page.log.page_errors == []


def test_every_control_changes_the_pose_or_the_readout(pages: Any, page: Any, shoot: Any) -> None:
    url, _panel = pages
    view = open_page(page, url + "course/")
    handle = page.locator(C.TARGET_HANDLE.format(axis="x")).first

    def key(k: str) -> Any:
        return lambda: (handle.focus(), handle.press(k))

    changed(page, view, key("ArrowRight"), "a key press on the target x slider")
    changed(page, view, lambda: page.locator(C.METHOD_SELECT).first.select_option(label="pinv"), "the method")
    assert C.read_readout(page)["method"] == "pinv"

    def typed(label: str, text: str) -> Any:
        box = page.locator(f".widget-text:has(label:text-is('{label}')) input").first
        return lambda: (box.fill(text), box.press("Enter"))

    changed(page, view, typed("step", "0.3"), "step")
    page.locator(C.METHOD_SELECT).first.select_option(label="dls")
    lam = page.locator(".widget-text:has(label:text-matches('^λ')) input").first
    changed(page, view, lambda: (lam.fill("0.5"), lam.press("Enter")), "λ")
    tol = page.locator(".widget-text:has(label:text-matches('^tol')) input").first
    changed(page, view, lambda: (tol.fill("0.05"), tol.press("Enter")), "tol")
    changed(page, view, lambda: (tol.fill("0.00001"), tol.press("Enter")), "tol back")
    changed(page, view, typed("max iter", "1"), "max iter")
    assert C.read_readout(page)["iterations"] == "1" and C.read_readout(page)["reason"] == "max_iter"
    page.locator(".widget-text:has(label:text-is('max iter')) input").first.fill("200")
    page.locator(".widget-text:has(label:text-is('max iter')) input").first.press("Enter")
    page.locator(".widget-checkbox:has-text('warm start') input").first.check()
    changed(page, view, typed("step", "1"), "step with warm start")
    assert "start pose" not in (view.get_attribute("data-readout") or ""), "warm start still solved from the start"
    changed(page, view, lambda: page.locator(".widget-checkbox:has-text('joint limits') input").first.check(),
            "joint limits")
    assert view.evaluate("e => e.__ikteach.settings().limits") is True
    changed(page, view, typed("step", "0.2"), "step 0.2")
    changed(page, view, key("ArrowLeft"), "a target move")

    def button(name: str) -> Any:
        return lambda: page.locator(f"button.widget-button:has-text('{name}')").first.click()

    button("reset")()  # back to the start pose, away from the target
    V.wait(lambda: "reset to the start pose" in page.locator(C.READOUT).first.inner_text(), 10, "the reset")
    changed(page, view, button("1 iteration"), "1 iteration")
    assert C.read_readout(page)["iterations"] == "1"
    changed(page, view, button("solve"), "solve")
    assert int(C.read_readout(page)["iterations"]) > 1
    # play: the view steps through the iterations of the last solve (compare mode: from the start)
    page.locator(".widget-checkbox:has-text('warm start') input").first.uncheck()
    page.locator(C.METHOD_SELECT).first.select_option(label="transpose")
    page.wait_for_timeout(300)
    shots: list[str] = []
    page.locator("button.widget-button:has-text('play')").first.click()
    for _ in range(6):
        page.wait_for_timeout(120)
        shots.append(V.pixels(page))
    assert len(set(shots)) >= 3, "play did not step through the iterations"
    px = V.pixels(page)
    page.locator("button.widget-button:has-text('reset')").first.click()
    V.wait(lambda: "reset to the start pose" in page.locator(C.READOUT).first.inner_text(), 10, "the reset")
    V.wait(lambda: V.pixels(page) != px, 10, "the start pose")
    shoot(page, "page-solver-controls", full_page=False)
    assert page.log.errors(lambda m: "favicon" in m) == []


def test_the_arrow_keys_move_the_target_and_the_readout_is_announced(pages: Any, page: Any) -> None:
    url, _panel = pages
    view = open_page(page, url + "course/")
    canvas = page.locator(".ikteach-view-canvas").first
    assert canvas.get_attribute("tabindex") == "0" and "arrow keys" in (canvas.get_attribute("aria-label") or "")
    t0 = view.evaluate("e => e.__ikteach.st.cur.slice()")
    changed(page, view, lambda: (canvas.focus(), canvas.press("ArrowLeft")), "ArrowLeft in the view")
    t1 = view.evaluate("e => e.__ikteach.st.cur.slice()")
    assert np.linalg.norm(np.subtract(t1, t0)) > 0
    changed(page, view, lambda: canvas.press("Shift+ArrowUp"), "Shift+ArrowUp in the view")
    assert page.locator(C.READOUT).first.get_attribute("aria-live") == "polite"
    t2 = view.evaluate("e => e.__ikteach.st.cur.slice()")
    assert np.linalg.norm(np.subtract(t2, t1)) > 5 * np.linalg.norm(np.subtract(t1, t0)), "Shift: ten times further"
    x = C.number(page.locator(C.TARGET_READOUT.format(axis="x")).first.inner_text())
    assert abs(x - t2[0]) < 2e-3, "the x slider does not follow the keyboard"


def test_bad_input_gives_one_line_and_keeps_the_pose(pages: Any, page: Any) -> None:
    url, _panel = pages
    view = open_page(page, url + "course/")
    n, px = solves(view), V.pixels(page)
    view.evaluate("e => e.__ikteach.moveTo([NaN, 0, 0])")
    V.wait(lambda: "finite" in (view.get_attribute("data-message") or ""), 10, "a message on a NaN target")
    assert solves(view) == n and V.pixels(page) == px
    msg = page.locator(".ikteach-message").first.inner_text().strip()
    assert "keeping the last good pose" in msg and "\n" not in msg
    step = page.locator(".widget-text:has(label:text-is('step')) input").first
    step.fill("0")
    step.press("Enter")
    V.wait(lambda: "out of range" in (view.get_attribute("data-message") or ""), 10, "a message on step 0")
    # an unknown method (a menu entry this page has not got)
    view.evaluate("""async e => { const wm = e.__ikteach.model.widget_manager;
        const ref = String(e.__ikteach.model.get('controls').method).replace('IPY_MODEL_', '');
        const m = await wm.get_model(ref); m.set('_options_labels', [...m.get('_options_labels'), 'no_such_rule']);
        m.set('index', m.get('_options_labels').length - 1, { updated_view: true }); }""")
    V.wait(lambda: "unknown method 'no_such_rule'" in (view.get_attribute("data-message") or ""), 10,
           "a message on an unknown method")
    # the view still solves a good move
    step.fill("1")
    step.press("Enter")
    page.locator(C.METHOD_SELECT).first.select_option(label="dls")
    nudge = "e => { const t = e.__ikteach.st.cur; e.__ikteach.moveTo([t[0] + 0.02, t[1], t[2]]); }"
    changed(page, view, lambda: view.evaluate(nudge), "a good move after bad input")
    assert page.log.page_errors == []


def test_a_python_rule_or_a_broken_model_says_so(pages: Any, page: Any) -> None:
    url, _panel = pages
    view = open_page(page, url + "rule/")
    assert view.get_attribute("data-solver") == "kernel"
    status = page.locator(".ikteach-view-status").first.inner_text()
    assert "my_rule is a Python function" in status and "no kernel" in status
    view = open_page(page, url + "broken/")
    status = page.locator(".ikteach-view-status").first.inner_text()
    assert "cannot read the chain model" in status and "\n" not in status.strip()
    px = V.pixels(page)
    V.drag_target(page, -40, -30, steps=3)
    page.wait_for_timeout(300)
    assert page.log.page_errors == []
    V.orbit(page, 100)
    page.wait_for_timeout(300)
    assert V.pixels(page) != px, "the view froze"


GAP_WHILE_DRAGGING = """(e) => {
  // the kernel link's spacing of requests (ms) while the red ball is held, and after the release
  const host = e.querySelector('.ikteach-view-canvas'), p = e.__ikteach.targetScreen();
  const opts = { bubbles: true, cancelable: true, clientX: p.x, clientY: p.y, pointerId: 9,
                 pointerType: 'mouse', button: 0, buttons: 1, isPrimary: true };
  host.dispatchEvent(new PointerEvent('pointerdown', opts));
  const held = e.__ikteach.link.gap, dragging = e.dataset.dragging === '1';
  host.dispatchEvent(new PointerEvent('pointerup', opts));
  return [dragging, held, e.__ikteach.link.gap];
}"""


def test_a_drag_spaces_the_kernels_requests_only_when_the_page_solves(pages: Any, page: Any) -> None:
    """Holding the ball spaces the requests to a kernel (the page's solves: the kernel confirms
    them); the release, or a rule only the kernel has (its answers are the poses), does not."""
    url, _panel = pages
    dragging, held, released = open_page(page, url + "course/").evaluate(GAP_WHILE_DRAGGING)
    assert dragging and held > 0 and released == 0, (dragging, held, released)
    assert open_page(page, url + "rule/").evaluate(GAP_WHILE_DRAGGING) == [True, 0, 0]


def test_the_panel_passes_the_accessibility_audit(pages: Any, page: Any) -> None:
    url, _panel = pages
    open_page(page, url + "course/")
    bad = axe.failing(axe.audit(page))
    assert bad == [], axe.summary(bad)



def test_the_page_at_390px(pages: Any, browser: Any, shoot: Any) -> None:
    url, _panel = pages
    context = browser.new_context(viewport={"width": 390, "height": 844}, device_scale_factor=2,
                                  is_mobile=True, has_touch=True)
    try:
        page = context.new_page()
        view = open_page(page, url + "course/")
        changed(page, view, lambda: view.evaluate("e => { const t = e.__ikteach.st.cur; "
                                                  "e.__ikteach.moveTo([t[0] - 0.03, t[1] + 0.02, t[2]]); }"),
                "a move on a phone")
        shoot(page, "page-solver-390px", full_page=True)
        problems = V.cut_or_hidden(page, C.PANEL)
        assert problems == [], f"at 390 px: {problems}"
    finally:
        context.close()
