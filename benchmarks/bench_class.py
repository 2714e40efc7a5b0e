"""Benchmark: a class of N browsers against ``ikteach app`` (the reach page without kernels).

    python benchmarks/bench_class.py [--n 30] [--browsers 1] [--drag-s 10] [--fetches 300] [--omnibox]
                                     [--asf F --amc F --scale S]

Starts ``ikteach app`` on a free loopback port, then, in one headless Chromium (Debian's
``/usr/bin/chromium``; ``--browsers K`` spreads the contexts over K of them, ``--browsers N`` gives
each visitor its own browser and GPU process, as students' laptops have), opens ``--n`` browser
contexts that all load the page at once (each context is a window of its own in headless Chromium;
the omnibox popup each window would build as a WebUI page is switched off, ``--omnibox`` keeps it:
see ``tests/browser/chromium.py``) and measures:

* **time to the panel** per visitor: from the start of its page's navigation to the panel working
  (marked ready, the view's first frame drawn and the readout's solve shown), noted by the page
  itself (``performance.now()``, a MutationObserver added before the page loads), median / p90 /
  max, and how many got it within 10 s;
* **input → pose** per visitor while every visitor drags the red ball for ``--drag-s`` seconds
  (mouse moves go round the visitors): in the page, the time from a ``pointermove`` to the next
  frame the view draws (``data-frames`` of ``.ikteach-view`` changes: each frame of a drag is one
  solve and one pose drawn), per visitor the median, then the median and p90 over visitors; poses
  drawn per second; and the time to the next readout text change (the page rewrites that text at
  most twice a second while a drag goes on, so it is the text's cadence, not the solve's);
* **the server**: its processes (itself and any child: a kernel would be one) and their RSS, peak
  during the run and 5 s after every tab closed;
* **the floor**, in the same run: the same visitors in the same browser(s) loading a page that
  draws one WebGL triangle (one context, one shader program, one frame) and then marks itself
  ready as the panel does: what the browser and the machine take before the panel's own work
  (``--no-floor`` skips it);
* **plain HTTP**: ``--fetches`` concurrent fetches of the page and its assets (threads,
  ``urllib``), how many were served with the right bytes, and the wall time.

Loopback only; N ≤ 60 and fetches ≤ 1000 (it is a benchmark, not a load generator). Timing lives
here, never in the tests (``tests/browser/test_app_static.py`` checks correctness).
"""

from __future__ import annotations

import argparse
import concurrent.futures
import math
import os
import socket
import statistics
import subprocess
import sys
import threading
import time
import urllib.request
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parent.parent
CHROMIUM = "/usr/bin/chromium"
sys.path.insert(0, str(REPO))
from tests.browser.chromium import BASE_ARGS as ARGS  # noqa: E402  (one list of flags: see there)
from tests.browser.chromium import NO_OMNIBOX_POPUP  # noqa: E402

ASSETS = ["", "state.json", "static/widgets.js", "static/app.css", "static/ik.js", "static/reach_view.bundle.js",
          "static/reach_view.css"]

# In the page: pointermove time → next view frame / next readout text change; frames drawn.
PROBE = """
() => {
  const view = document.querySelector('.ikteach-view');
  const readout = document.querySelector('.ikteach-readout');
  const s = window.__bench = { frame: [], readout: [], frames: 0, moves: 0, last: null, waitFrame: false,
                                waitReadout: false };
  document.addEventListener('pointermove', () => {
    s.moves += 1; s.last = performance.now(); s.waitFrame = true; s.waitReadout = true;
  }, true);
  new MutationObserver(() => {
    s.frames += 1;
    if (s.waitFrame) { s.frame.push(performance.now() - s.last); s.waitFrame = false; }
  }).observe(view, { attributes: true, attributeFilter: ['data-frames'] });
  new MutationObserver(() => {
    if (s.waitReadout) { s.readout.push(performance.now() - s.last); s.waitReadout = false; }
  }).observe(readout, { subtree: true, childList: true, characterData: true });
  return true;
}
"""


# In each page, from its first byte: the time (performance.now(), from the navigation's start) at
# which the panel is working — marked ready, the view's first frame drawn, the readout's solve
# shown. A MutationObserver notes it, so the benchmark does not poll 30 pages (that polling, 20
# evaluations a second per page, competed with the pages for the same 2 cores).
READY = """
(() => {
  const ready = () => !!document.querySelector('#panel[data-ready="1"]')
    && +(document.querySelector('.ikteach-view')?.dataset.frames || 0) > 0
    && !!document.querySelector('.ikteach-readout .ikteach-iterations');
  const watch = new MutationObserver(() => {
    if (window.__panelAt === undefined && ready()) { window.__panelAt = performance.now(); watch.disconnect(); }
  });
  watch.observe(document, { subtree: true, childList: true, attributes: true,
                            attributeFilter: ['data-ready', 'data-frames'] });
})();
"""


# The floor: the least a page with a 3D view can ask of a browser — one WebGL context, one shader
# program, one triangle drawn once — then it marks itself ready as the panel does. Loaded by the
# same N contexts in the same browser(s) as the panel, it tells what the machine and the browser
# take before the panel's own work (its scripts, widgets, solve and scene) counts.
FLOOR_PAGE = b"""<!doctype html><html lang="en"><head><meta charset="utf-8"><title>floor</title></head>
<body><canvas width="400" height="340"></canvas><script>
const gl = document.querySelector("canvas").getContext("webgl");
const sh = (type, src) => { const s = gl.createShader(type); gl.shaderSource(s, src); gl.compileShader(s); return s; };
const prog = gl.createProgram();
gl.attachShader(prog, sh(gl.VERTEX_SHADER, "attribute vec2 p; void main() { gl_Position = vec4(p, 0.0, 1.0); }"));
gl.attachShader(prog, sh(gl.FRAGMENT_SHADER,
                         "precision mediump float; void main() { gl_FragColor = vec4(0.9, 0.45, 0.05, 1.0); }"));
gl.linkProgram(prog);
gl.useProgram(prog);
gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-0.5, -0.5, 0.5, -0.5, 0.0, 0.5]), gl.STATIC_DRAW);
gl.enableVertexAttribArray(0);
gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
requestAnimationFrame(() => {
  gl.clearColor(1, 1, 1, 1); gl.clear(gl.COLOR_BUFFER_BIT); gl.drawArrays(gl.TRIANGLES, 0, 3);
  document.body.insertAdjacentHTML("beforeend", '<div id="panel" data-ready="1"><div class="ikteach-view" '
    + 'data-frames="1"></div><div class="ikteach-readout"><span class="ikteach-iterations">1</span></div></div>');
});
</script></body></html>"""


def floor_server() -> tuple[Any, str]:
    """A loopback server of :data:`FLOOR_PAGE` (a thread of this process): ``(server, url)``."""
    from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

    class Floor(BaseHTTPRequestHandler):
        def do_GET(self) -> None:  # noqa: N802 - http.server's name
            self.send_response(200)
            self.send_header("Content-Type", "text/html; charset=utf-8")
            self.send_header("Content-Length", str(len(FLOOR_PAGE)))
            self.end_headers()
            self.wfile.write(FLOOR_PAGE)

        def log_message(self, *args: Any) -> None:
            pass

    srv = ThreadingHTTPServer(("127.0.0.1", 0), Floor)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    return srv, f"http://127.0.0.1:{srv.server_address[1]}/"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def pct(xs: list[float], q: float) -> float:
    if not xs:
        return float("nan")
    ys = sorted(xs)
    return ys[min(len(ys) - 1, int(q * (len(ys) - 1) + 0.5))]


def server_usage(pid: int) -> tuple[int, float]:
    """(processes, RSS in MB) of the server and all its children."""
    import psutil

    try:
        root = psutil.Process(pid)
        procs = [root, *root.children(recursive=True)]
    except psutil.NoSuchProcess:
        return 0, 0.0
    rss = 0
    for p in procs:
        try:
            rss += p.memory_info().rss
        except psutil.NoSuchProcess:
            pass
    return len(procs), rss / 2**20


class Sampler(threading.Thread):
    """The server's peak process count and RSS, sampled every 0.2 s."""

    def __init__(self, pid: int) -> None:
        super().__init__(daemon=True)
        self.pid, self.peak_procs, self.peak_rss, self.stop = pid, 0, 0.0, threading.Event()

    def run(self) -> None:
        while not self.stop.is_set():
            n, rss = server_usage(self.pid)
            self.peak_procs, self.peak_rss = max(self.peak_procs, n), max(self.peak_rss, rss)
            time.sleep(0.2)


def start_app(port: int, extra: list[str]) -> subprocess.Popen[bytes]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("IKTEACH_")}
    env["PYTHONPATH"] = str(REPO) + os.pathsep + env.get("PYTHONPATH", "")
    proc = subprocess.Popen([sys.executable, "-m", "ikteach", "app", "--port", str(port), *extra], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, stdin=subprocess.DEVNULL,
                            start_new_session=True)
    deadline = time.monotonic() + 180
    while time.monotonic() < deadline:
        try:
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/state.json", timeout=2):
                return proc
        except OSError:
            if proc.poll() is not None:
                raise SystemExit(f"ikteach app exited with {proc.returncode}") from None
            time.sleep(0.2)
    proc.kill()
    raise SystemExit("ikteach app did not answer within 180 s")


def fetches(url: str, n: int) -> tuple[int, float]:
    """``n`` concurrent fetches of the page and its assets: (served with the right bytes, seconds)."""
    want = {a: urllib.request.urlopen(url + a, timeout=60).read() for a in ASSETS}

    def one(k: int) -> bool:
        a = ASSETS[k % len(ASSETS)]
        try:
            with urllib.request.urlopen(url + a, timeout=120) as r:
                return r.status == 200 and r.read() == want[a]
        except OSError:
            return False

    t0 = time.perf_counter()
    with concurrent.futures.ThreadPoolExecutor(n) as pool:
        ok = sum(pool.map(one, range(n)))
    return ok, time.perf_counter() - t0


def ball(page: Any) -> tuple[float, float]:
    p = page.locator(".ikteach-view").first.evaluate("e => e.__ikteach.targetScreen()")
    return float(p["x"]), float(p["y"])


def visitors(url: str, n: int, drag_s: float, browsers: int = 1, drag: bool = True,
             args: list[str] = ARGS) -> dict[str, Any]:
    from playwright.sync_api import sync_playwright

    out: dict[str, Any] = {}
    with sync_playwright() as pw:
        launched = [pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=args) for _ in range(browsers)]
        contexts = [launched[k % browsers].new_context(viewport={"width": 1100, "height": 900}) for k in range(n)]
        for c in contexts:
            c.add_init_script(READY)
        pages = [c.new_page() for c in contexts]
        for pg in pages:  # all of them load at once
            pg.goto(url, wait_until="commit", timeout=300_000)
        ready: list[float | None] = [None] * n
        deadline = time.monotonic() + 240
        while time.monotonic() < deadline and any(r is None for r in ready):
            time.sleep(0.5)  # each page notes its own time; asking 2x a second costs the pages nothing
            for k, pg in enumerate(pages):
                if ready[k] is None:
                    at = pg.evaluate("() => window.__panelAt ?? null")
                    ready[k] = None if at is None else float(at) / 1000.0
        got = [r for r in ready if r is not None]
        out["panel_s"] = got
        out["panel_missing"] = n - len(got)
        live = [pg for pg, r in zip(pages, ready, strict=True) if r is not None] if drag else []
        start = []
        for pg in live:
            pg.evaluate(PROBE)
            x, y = ball(pg)
            start.append((x, y))
            pg.mouse.move(x, y)
            pg.mouse.down()
        t0, step = time.monotonic(), 0
        while live and time.monotonic() - t0 < drag_s:
            step += 1
            a = 2 * math.pi * step / 40
            for pg, (x, y) in zip(live, start, strict=True):  # round and round, 30 px about the start
                pg.mouse.move(x + 30 * (1 - math.cos(a)), y + 30 * math.sin(a))
        for pg in live:
            pg.mouse.up()
        stats = [pg.evaluate("() => window.__bench") for pg in live]
        out["frame_ms"] = [statistics.median(s["frame"]) for s in stats if s["frame"]]
        out["readout_ms"] = [statistics.median(s["readout"]) for s in stats if s["readout"]]
        out["poses_per_s"] = [s["frames"] / drag_s for s in stats]  # a drag's frame: one solve, one pose drawn
        out["moves"] = sum(s["moves"] for s in stats)
        for c in contexts:
            c.close()
        for b in launched:
            b.close()
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=30, help="browser contexts (default 30, at most 60)")
    ap.add_argument("--drag-s", type=float, default=10.0, help="seconds every visitor drags (default 10)")
    ap.add_argument("--fetches", type=int, default=300, help="concurrent plain HTTP fetches (default 300)")
    ap.add_argument("--browsers", type=int, default=1,
                    help="Chromium processes the contexts are spread over (default 1; --browsers N: one each, "
                         "as a class of students has, each with its own GPU process)")
    ap.add_argument("--no-floor", action="store_true",
                    help="skip the floor: the same visitors loading a page that draws one WebGL triangle")
    ap.add_argument("--omnibox", action="store_true",
                    help="keep headless Chromium's omnibox popup, a WebUI page per context "
                         "(see tests/browser/chromium.py)")
    ap.add_argument("--asf")
    ap.add_argument("--amc")
    ap.add_argument("--scale")
    a = ap.parse_args()
    n, n_fetch = max(1, min(a.n, 60)), max(1, min(a.fetches, 1000))
    extra = [x for k in ("asf", "amc", "scale") if getattr(a, k) for x in (f"--{k}", str(getattr(a, k)))]
    port = free_port()
    url = f"http://127.0.0.1:{port}/"
    t0 = time.monotonic()
    proc = start_app(port, extra)
    print(f"ikteach app up in {time.monotonic() - t0:.1f} s at {url}; load average {os.getloadavg()[0]:.1f}")
    sampler = Sampler(proc.pid)
    sampler.start()
    try:
        ok, secs = fetches(url, n_fetch)
        print(f"{n_fetch} concurrent fetches of the page and its assets: {ok} served with the right bytes "
              f"in {secs:.2f} s")
        args = ARGS if a.omnibox else [*ARGS, NO_OMNIBOX_POPUP]
        print("Chromium's omnibox popup (a WebUI page per context): " + ("kept" if a.omnibox else "switched off"))
        r = visitors(url, n, a.drag_s, max(1, min(a.browsers, n)), args=args)
        p = r["panel_s"]
        print(f"{n} visitors at once in {max(1, min(a.browsers, n))} browser(s): panel for {len(p)} "
              f"(missing {r['panel_missing']}); time to panel median "
              f"{statistics.median(p):.2f} s, p90 {pct(p, 0.9):.2f} s, max {max(p):.2f} s; "
              f"within 10 s: {sum(t <= 10 for t in p)}")
        f, ro = r["frame_ms"], r["readout_ms"]
        print(f"dragging {a.drag_s:g} s each ({r['moves']} pointer moves): input -> next frame, per-visitor medians: "
              f"median {statistics.median(f):.1f} ms, p90 {pct(f, 0.9):.1f} ms; poses drawn per second per visitor: "
              f"median {statistics.median(r['poses_per_s']):.1f}; input -> readout text (rewritten at most twice a "
              f"second while dragging): median {statistics.median(ro) if ro else float('nan'):.1f} ms, p90 "
              f"{pct(ro, 0.9):.1f} ms")
        if not a.no_floor:
            srv, floor_url = floor_server()
            fl = visitors(floor_url, n, 0.0, max(1, min(a.browsers, n)), drag=False, args=args)["panel_s"]
            srv.shutdown()
            print(f"the floor (a page drawing one WebGL triangle: one context, one program, one frame) for the "
                  f"same {n} visitors: time to its frame median {statistics.median(fl):.2f} s, p90 "
                  f"{pct(fl, 0.9):.2f} s, max {max(fl):.2f} s; within 10 s: {sum(t <= 10 for t in fl)}; "
                  f"the panel's median / floor's: {statistics.median(p) / statistics.median(fl):.1f}x")
    finally:
        sampler.stop.set()
        sampler.join()
    print(f"server during the run: peak {sampler.peak_procs} process(es), peak RSS {sampler.peak_rss:.0f} MB")
    time.sleep(5)
    procs, rss = server_usage(proc.pid)
    print(f"server 5 s after the tabs closed: {procs} process(es), RSS {rss:.0f} MB")
    proc.terminate()
    proc.wait(30)


if __name__ == "__main__":
    main()
