"""Checks on the browser's skeleton view (``ikteach.viz.skeleton_view``), shared by the JupyterLab,
Voilà and static-site tests: pixels of its WebGL canvas, the target ball's place on screen, a drag,
an orbit, websocket frames the page sends, labels cut at a narrow width."""

from __future__ import annotations

import time
from typing import Any

VIEW = ".ikteach-view"
CANVAS = ".ikteach-view canvas"


def wait(cond: Any, timeout: float, what: str, interval: float = 0.05) -> Any:
    deadline = time.monotonic() + timeout
    while True:
        value = cond()
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out after {timeout:g} s waiting for {what}")
        time.sleep(interval)


def wait_for_view(page: Any, timeout: float) -> None:
    """The view is on the page and has drawn at least one frame."""
    page.locator(CANVAS).first.wait_for(state="visible", timeout=timeout * 1000)
    page.locator(VIEW).first.scroll_into_view_if_needed()
    wait(lambda: int(page.locator(VIEW).first.get_attribute("data-frames") or 0) > 0, timeout, "a first frame")


def pixels(page: Any) -> str:
    """The canvas's pixels (a PNG data URL: the renderer keeps its drawing buffer)."""
    return str(page.locator(CANVAS).first.evaluate("c => c.toDataURL()"))


def mode(page: Any) -> str:
    return str(page.locator(VIEW).first.get_attribute("data-mode"))


def target_on_screen(page: Any) -> tuple[float, float]:
    p = page.locator(VIEW).first.evaluate("e => e.__ikteach.targetScreen()")
    return float(p["x"]), float(p["y"])


def drag_target(page: Any, dx: float, dy: float, steps: int = 6, *, during: Any = None) -> list[Any]:
    """Press on the red ball, move by ``(dx, dy)`` pixels in ``steps`` moves and release; ``during(k)``
    runs after each move, before the release; its results are returned."""
    x, y = target_on_screen(page)
    page.mouse.move(x, y)
    page.mouse.down()
    out = []
    for k in range(1, steps + 1):
        page.mouse.move(x + dx * k / steps, y + dy * k / steps)
        if during is not None:
            out.append(during(k))
    page.mouse.up()
    return out


def orbit(page: Any, dx: float = 120, steps: int = 6) -> None:
    """Drag on an empty part of the canvas (its left edge, half way down): the camera turns."""
    box = page.locator(CANVAS).first.bounding_box()
    x, y = box["x"] + 12, box["y"] + box["height"] * 0.5
    page.mouse.move(x, y)
    page.mouse.down()
    for k in range(1, steps + 1):
        page.mouse.move(x + dx * k / steps, y + 10 * k / steps)
    page.mouse.up()


class Frames:
    """Counts the websocket frames the page sends (to the kernel)."""

    def __init__(self, page: Any) -> None:
        self.sent: list[Any] = []
        page.on("websocket", lambda ws: ws.on("framesent", self.sent.append))

    def count(self) -> int:
        return len(self.sent)


def check_orbit_stays_in_browser(page: Any, frames: Frames, settle_ms: int) -> None:
    """Orbit the view (after ``settle_ms`` for pending replies): the pixels change and the page
    sends no websocket frame to the kernel."""
    page.wait_for_timeout(settle_ms)
    n0, px = frames.count(), pixels(page)
    orbit(page, 150)
    page.wait_for_timeout(300)
    assert pixels(page) != px, "the orbit did not change the view"
    assert frames.count() == n0, f"the orbit sent {frames.count() - n0} websocket frame(s) to the kernel"


def cut_or_hidden(page: Any, root: str) -> list[str]:
    """Texts in ``root`` that are cut (text wider than its box) or stick out of the window."""
    return list(page.evaluate(
        """(root) => {
          const out = [], W = document.documentElement.clientWidth;
          const els = document.querySelectorAll(root + ' label, ' + root + ' button, ' + root +
            ' .widget-readout, ' + root + ' .ikteach-readout, ' + root + ' .ikteach-view-status, ' + root +
            ' .ikteach-error-curve svg, ' + root + ' canvas, ' + root + ' select, ' + root + ' input');
          for (const e of els) {
            const r = e.getBoundingClientRect();
            if (r.width === 0 && r.height === 0) { continue; }
            const name = (e.innerText || e.getAttribute('title') || e.tagName).trim().slice(0, 40);
            const box = e.tagName === 'SELECT' || e.tagName === 'INPUT';
            if (!box && e.scrollWidth > e.clientWidth + 1) out.push('cut: ' + name);
            if (r.right > W + 1 || r.left < -1) {
              out.push('outside the window: ' + name + ' ' + Math.round(r.left) + '..' + Math.round(r.right));
            }
          }
          return out;
        }""", root))


def check_kernel_agrees(page: Any, timeout: float = 30) -> None:
    """With a kernel: the page solved, the kernel answered its last request, and the two poses agree
    (the view shows a disagreement as an error: ``data-disagree``)."""
    view = page.locator(VIEW).first
    wait(lambda: view.get_attribute("data-kernel-diff") is not None, timeout, "the kernel's answer to a page solve")
    page.wait_for_timeout(1500)  # the last answers
    status = page.locator(".ikteach-view-status").first.inner_text()
    assert not view.get_attribute("data-disagree"), f"the kernel disagrees with the page: {status}"
    assert float(view.get_attribute("data-kernel-diff") or "inf") <= 1e-9, status


#: A drag driven from the page (``view.evaluate(DRIVE)``): three pointer moves per animation frame
#: (a fast mouse) for 40 frames, then the release. Returned: frames, moves, the poses drawn, the page
#: solves, the kernel's answers (``acks``), the drag's length (ms), and ``during`` the drag the
#: rewrites of the readout and of the status line and the syncs of the target sliders.
DRIVE = """async (e) => {
  // a drag from the page: three pointer moves per animation frame (a fast mouse) for 40 frames
  const host = e.querySelector('.ikteach-view-canvas'), p = e.__ikteach.targetScreen();
  const out = { frames: 0, moves: 0, poses: 0, readout: 0, status: 0 };
  const ro = document.querySelector('.ikteach-readout'), status = e.querySelector('.ikteach-view-status');
  const watch = (node, key) => { const mo = new MutationObserver(() => { out[key] += 1; });
    mo.observe(node, { childList: true, subtree: true, characterData: true }); return mo; };
  const mos = [watch(ro, 'readout'), watch(status, 'status')];
  const onFrame = (ev) => { if (ev.detail.why === 'pose') out.poses += 1; };
  e.addEventListener('ikteach-rendered', onFrame);
  const opts = (x, y) => ({ bubbles: true, cancelable: true, clientX: x, clientY: y, pointerId: 7,
                            pointerType: 'mouse', button: 0, buttons: 1, isPrimary: true });
  const n0 = +(e.dataset.solves || 0), s0 = +(e.dataset.sliderSyncs || 0), a0 = +(e.dataset.ack || 0);
  host.dispatchEvent(new PointerEvent('pointerdown', opts(p.x, p.y)));
  const t0 = performance.now();
  for (let f = 0; f < 40; f++) {
    await new Promise((r) => requestAnimationFrame(r));
    out.frames += 1;
    for (let k = 0; k < 3; k++) {
      out.moves += 1;
      host.dispatchEvent(new PointerEvent('pointermove', opts(p.x - 1.5 * out.moves, p.y - out.moves)));
    }
  }
  await new Promise((r) => requestAnimationFrame(r));
  out.frames += 1;
  out.ms = performance.now() - t0;
  const during = { readout: out.readout, status: out.status, sliders: +(e.dataset.sliderSyncs || 0) - s0 };
  host.dispatchEvent(new PointerEvent('pointerup', opts(p.x, p.y)));
  await new Promise((r) => setTimeout(r, 0));
  mos.forEach((mo) => mo.disconnect());
  e.removeEventListener('ikteach-rendered', onFrame);
  out.during = during;
  out.solves = +(e.dataset.solves || 0) - n0;
  out.acks = +(e.dataset.ack || 0) - a0;
  out.iterations = e.__ikteach.st.result.iterations;
  out.cur = e.__ikteach.st.cur.slice();
  return out;
}"""
