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
        """(Made before the page opens its websockets: one opened before is not seen.)"""
        self.sent: list[tuple[str, Any]] = []
        page.on("websocket", lambda ws: ws.on("framesent", lambda f: self.sent.append((ws.url, f))))

    def count(self, kernel_only: bool = False) -> int:
        """Frames sent on every websocket, or (``kernel_only``) on a kernel's (``…/channels``)."""
        return sum(1 for url, _ in self.sent if not kernel_only or is_kernel(url))

    def messages(self, since: int = 0) -> list[str]:
        """The kernel messages sent from frame ``since`` on, each as ``"custom solve"``, ``"update
        value"`` (a widget's state: its keys), … (comm messages; other frames: their ``msg_type``)."""
        return [describe(kernel_message(f)) for url, f in self.sent[since:] if is_kernel(url)]


def is_kernel(url: str) -> bool:
    """A kernel's websocket (``/api/kernels/<id>/channels``), not JupyterLab's others (events, …)."""
    return "/api/kernels/" in url and "/channels" in url


def kernel_message(payload: str | bytes) -> dict[str, Any]:
    """A websocket frame to a kernel as the message it carries: the JSON protocol (a text frame) or
    Jupyter's binary ``v1.kernel.websocket.jupyter.org`` (8-byte count n, n offsets, then channel,
    header, parent header, metadata, content)."""
    import json
    import struct

    if isinstance(payload, str):
        return dict(json.loads(payload))
    n = struct.unpack_from("<Q", payload, 0)[0]
    offs = [struct.unpack_from("<Q", payload, 8 + 8 * i)[0] for i in range(n)] + [len(payload)]
    part = [payload[offs[i]:offs[i + 1]] for i in range(n)]
    return {"channel": part[0].decode(), "header": json.loads(part[1]), "content": json.loads(part[4])}


def describe(msg: dict[str, Any]) -> str:
    kind = str(msg.get("header", {}).get("msg_type", "?"))
    data = msg.get("content", {}).get("data", {}) if kind == "comm_msg" else {}
    if data.get("method") == "custom":
        return f"custom {data.get('content', {}).get('type')}"
    if data.get("method") == "update":
        return "update " + ",".join(sorted(data.get("state", {})))
    return kind


def check_request_goes_first(page: Any, frames: Frames) -> list[str]:
    """An arrow key on the view (a single move, which the page solves): the first message the page
    sends the kernel for it is the solve request, ahead of the target sliders it saves (the kernel
    handles its messages in order: behind the sliders, the confirmation would wait for each)."""
    view = page.locator(VIEW).first
    host = page.locator(VIEW + " .ikteach-view-canvas").first
    page.wait_for_timeout(1000)  # (nothing left of what came before)
    ack, n0 = int(view.get_attribute("data-ack") or 0), len(frames.sent)
    host.focus()
    host.press("ArrowUp")
    wait(lambda: int(view.get_attribute("data-ack") or 0) > ack, 10, "the kernel's answer to the move")
    page.wait_for_timeout(300)
    sent = frames.messages(n0)
    assert sent and sent[0] == "custom solve", f"the page's messages to the kernel for one move: {sent}"
    assert any(m.startswith("update") and "value" in m for m in sent[1:]), f"no slider followed: {sent}"
    return sent


def check_orbit_stays_in_browser(page: Any, frames: Frames, settle_ms: int) -> None:
    """Orbit the view (after ``settle_ms`` for pending replies): the pixels change and the page
    sends no websocket frame to the kernel."""
    page.wait_for_timeout(settle_ms)
    n0, px = frames.count(kernel_only=True), pixels(page)
    orbit(page, 150)
    page.wait_for_timeout(300)
    assert pixels(page) != px, "the orbit did not change the view"
    n = frames.count(kernel_only=True) - n0
    assert n == 0, f"the orbit sent {n} websocket frame(s) to the kernel: {frames.messages(len(frames.sent) - n)}"


def cut_or_hidden(page: Any, root: str) -> list[str]:
    """Texts in ``root`` that are cut (text wider than its box) or stick out of the window, and a
    skeleton view whose frame sticks out of the view's box or whose canvas sticks out of the frame
    (cut by it: the frame hides what overflows)."""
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
          for (const v of document.querySelectorAll(root + ' .ikteach-view')) {
            const frame = v.querySelector('.ikteach-view-canvas'), canvas = v.querySelector('canvas');
            if (!frame || !canvas) { continue; }
            const rv = v.getBoundingClientRect(), rf = frame.getBoundingClientRect();
            const rc = canvas.getBoundingClientRect(), st = getComputedStyle(frame);
            const inner = rf.right - parseFloat(st.borderRightWidth);
            if (rf.right > rv.right + 0.5) {
              out.push('the frame of the view sticks out of its box by ' + (rf.right - rv.right) + ' px');
            }
            if (rc.right > inner + 0.5) {
              out.push('the canvas of the view sticks out of its frame by ' + (rc.right - inner) + ' px');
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


def check_play_steps(page: Any, click: Any, what: str, frames: int = 5) -> None:
    """``click()`` starts a replay of the last solve: the view draws ``frames`` poses or more (its
    ``ikteach-rendered`` events) and its pixels change."""
    view = page.locator(VIEW).first
    view.evaluate("""(e) => {
      e.__played = 0;
      if (!e.__playWatch) {
        e.__playWatch = true;
        e.addEventListener('ikteach-rendered', (ev) => { if (ev.detail.why === 'pose') e.__played += 1; });
      }
    }""")
    px = pixels(page)
    click()
    wait(lambda: view.evaluate("e => e.__played") >= frames, 10, f"{what}: {frames} iterations drawn")
    assert pixels(page) != px, f"{what}: the view did not change"
