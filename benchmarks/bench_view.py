"""Benchmark: what a person sees in Chromium — the browser view against today's matplotlib path, in one run.

    python benchmarks/bench_view.py [--presses 30] [--data DIR] [--site-before DIR] [--site-after DIR]

For the course chain (``nycu_skeleton.asf`` × 0.4 + ``nycu_IK.amc``, when ``../shared/data`` has
them) and the bundled humanoid, a Voilà server serves two one-cell pages: the reach panel with
``view="browser"`` (three.js; the kernel sends bone end points) and with ``view="matplotlib",
live=False`` (the kernel renders a PNG per change: the path the app used before). In the page:

* **input → pixels changed**: a key press on the *target x* slider (the time of the ``keydown``
  event) until the first animation frame whose pixels of the skeleton view differ (the WebGL canvas
  read back, or the PNG decoded): median and p90 over ``--presses`` presses;
* **updates per second while dragging**: the browser view's red ball dragged for 2 s (a mouse move
  per frame): frames drawn and poses received from the kernel per second; the matplotlib path has
  no ball: its slider dragged the same way (it updates on release: 0 while dragging);
* **orbit frame rate**: frames drawn per second while the camera is dragged round, a pointer move
  per animation frame, no pixel read-back (browser view; the matplotlib picture cannot be turned);
* **page weight** of notebook 07's site page, before and after (``--site-before``/``--site-after``:
  built sites; bytes of the page and of everything it loads).
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parent.parent
DEFAULT_DATA = (REPO / ".." / "shared" / "data").resolve()
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--disable-dev-shm-usage"]

CELL = """import ikteach
cs = ikteach.course_setup()
R = cs.chain.reach
panel = ikteach.ReachPanel(cs.sk, cs.pose, start=cs.start, end=cs.end, target=cs.target, method="lm",
                           lam=0.1 * R, tol=1e-4 * R, max_iter=200, {view})
panel.solve()
panel"""

# In-page probes. `snap()` hashes the skeleton view's pixels (canvas read back / image drawn).
PROBE = """
window.__ik = {
  el() {
    return document.querySelector('.ikteach-view canvas') || document.querySelector('img.ikteach-skeleton');
  },
  snap() {
    const el = this.el(); if (!el) return '';
    const c = this.c || (this.c = document.createElement('canvas')); c.width = 96; c.height = 80;
    const g = c.getContext('2d', { willReadFrequently: true });
    try { g.drawImage(el, 0, 0, 96, 80); } catch (e) { return ''; }
    const d = g.getImageData(0, 0, 96, 80).data; let h = 0;
    for (let i = 0; i < d.length; i += 4) h = (h * 31 + d[i] + 7 * d[i + 1] + 13 * d[i + 2]) >>> 0;
    return h;
  },
  // drive a drag from the page itself, one pointermove per animation frame (no driver round trip):
  // press at (x, y) on `target`, move along (dx, dy) for `ms`, release; count frames drawn, pixel
  // changes of the view and poses received from the kernel
  drive(target, x, y, dx, dy, ms, look = true) {
    return new Promise((resolve) => {
      const v = document.querySelector('.ikteach-view');
      const f0 = v ? +v.dataset.frames : 0, a0 = v ? +(v.dataset.ack || 0) : 0;
      let last = this.snap(), changes = 0;
      const opts = (px, py) => ({ bubbles: true, cancelable: true, clientX: px, clientY: py, pointerId: 1,
                                  pointerType: 'mouse', button: 0, buttons: 1, isPrimary: true });
      target.dispatchEvent(new PointerEvent('pointerdown', opts(x, y)));
      target.dispatchEvent(new MouseEvent('mousedown', opts(x, y)));
      const t0 = performance.now();
      const tick = (now) => {
        if (look) { const s = this.snap(); if (s !== last) { changes++; last = s; } }
        const f = ((now - t0) % 1000) / 1000, px = x + dx * f, py = y + dy * f;
        if (now - t0 < ms) {
          target.dispatchEvent(new PointerEvent('pointermove', opts(px, py)));
          document.dispatchEvent(new MouseEvent('mousemove', opts(px, py)));
          requestAnimationFrame(tick);
        } else {
          target.dispatchEvent(new PointerEvent('pointerup', opts(px, py)));
          document.dispatchEvent(new MouseEvent('mouseup', opts(px, py)));
          const el = (now - t0) / 1000;
          resolve({ frames_per_s: ((v ? +v.dataset.frames : 0) - f0) / el, pixel_changes_per_s: changes / el,
                    poses_per_s: ((v ? +(v.dataset.ack || 0) : 0) - a0) / el });
        }
      };
      requestAnimationFrame(tick);
    });
  },
  // resolve with ms from the key press (event time) to the first frame whose pixels changed
  latency(timeout) {
    return new Promise((resolve) => {
      const before = this.snap(); let t0 = null;
      const onKey = (ev) => { t0 = ev.timeStamp; document.removeEventListener('keydown', onKey, true); };
      document.addEventListener('keydown', onKey, true);
      const start = performance.now();
      const tick = (now) => {
        if (t0 !== null && this.snap() !== before) return resolve(now - t0);
        if (performance.now() - start > timeout) return resolve(null);
        requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
      window.__ik_ready = true;
    });
  },
};
"""


def percentile(xs: list[float], q: float) -> float:
    s = sorted(xs)
    return s[min(len(s) - 1, int(round(q * (len(s) - 1))))]


def start_voila(folder: Path, port: int, env: dict[str, str]) -> subprocess.Popen[bytes]:
    cmd = [sys.executable, "-m", "voila", str(folder), f"--port={port}", "--Voila.ip=127.0.0.1", "--no-browser",
           "--Voila.port_retries=0"]
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    for _ in range(240):
        try:
            urllib.request.urlopen(f"http://127.0.0.1:{port}/voila/static/voila.js", timeout=2)
            return proc
        except OSError:
            time.sleep(0.5)
    raise SystemExit("voila did not start")


def stop(proc: subprocess.Popen[bytes]) -> None:
    try:
        os.killpg(proc.pid, signal.SIGTERM)
        proc.wait(15)
    except (ProcessLookupError, subprocess.TimeoutExpired):
        os.killpg(proc.pid, signal.SIGKILL)


def write_pages(folder: Path) -> None:
    import nbformat

    for name, view in (("browser", 'view="browser"'), ("matplotlib", 'view="matplotlib", live=False')):
        nb = nbformat.v4.new_notebook()
        nb.cells = [nbformat.v4.new_code_cell(CELL.format(view=view))]
        nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
        nbformat.write(nb, folder / f"{name}.ipynb")


def open_page(browser: Any, url: str) -> tuple[Any, Any]:
    ctx = browser.new_context(viewport={"width": 1280, "height": 1000})
    page = ctx.new_page()
    page.goto(url, wait_until="commit", timeout=180_000)
    page.locator(".widget-slider .noUi-handle").first.wait_for(state="visible", timeout=180_000)
    page.locator(".ikteach-readout .ikteach-iterations").first.wait_for(state="attached", timeout=180_000)
    page.wait_for_timeout(1500)
    page.evaluate(PROBE)
    return ctx, page


def key_latency(page: Any, presses: int) -> list[float]:
    handle = page.locator(".widget-slider:has(label:text-is('target x')) .noUi-handle").first
    handle.focus()
    out = []
    for k in range(presses):
        page.evaluate("() => { window.__ik_ready = false; window.__p = window.__ik.latency(5000); }")
        page.wait_for_function("() => window.__ik_ready === true")
        handle.press("ArrowRight" if (k // 5) % 2 == 0 else "ArrowLeft")
        ms = page.evaluate("() => window.__p")
        if ms is not None:
            out.append(float(ms))
        page.wait_for_timeout(150)
    return out


def drag_rate(page: Any, browser_view: bool, seconds: float = 2.0) -> dict[str, float]:
    """Frames drawn, view changes and poses per second while dragging the ball (or the x slider)."""
    if browser_view:
        return dict(page.locator(".ikteach-view").first.evaluate(
            """(v, ms) => { const p = v.__ikteach.targetScreen(), el = v.querySelector('.ikteach-view-canvas');
                            return window.__ik.drive(el, p.x, p.y, -80, -50, ms); }""",
            seconds * 1000))
    return dict(page.locator(".widget-slider:has(label:text-is('target x')) .noUi-handle").first.evaluate(
        """(h, ms) => { const r = h.getBoundingClientRect();
                        return window.__ik.drive(h, r.x + r.width / 2, r.y + r.height / 2, 60, 0, ms); }""",
        seconds * 1000))


def orbit_fps(page: Any, seconds: float = 2.0) -> float:
    """Frames drawn per second while the camera is dragged round (a move per animation frame)."""
    r = page.locator(".ikteach-view").first.evaluate(
        """(v, ms) => { const el = v.querySelector('canvas'), c = el.getBoundingClientRect();
                        return window.__ik.drive(el, c.x + 8, c.y + c.height / 2, 200, 20, ms, false); }""",
        seconds * 1000)
    return float(r["frames_per_s"])


def page_weight(browser: Any, site: Path | None) -> dict[str, float] | None:
    if site is None or not (site / "notebooks" / "07_interactive_reaching.html").is_file():
        return None
    port = 18000 + os.getpid() % 1000
    srv = subprocess.Popen([sys.executable, "-m", "http.server", str(port), "--bind", "127.0.0.1"], cwd=site,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        time.sleep(1.5)
        ctx = browser.new_context()
        page = ctx.new_page()
        got: list[int] = []
        page.on("response", lambda r: got.append(len(r.body())) if r.ok else None)
        page.goto(f"http://127.0.0.1:{port}/notebooks/07_interactive_reaching.html", wait_until="networkidle")
        page.wait_for_timeout(1500)
        html = (site / "notebooks" / "07_interactive_reaching.html").stat().st_size
        ctx.close()
        return {"html_kb": html / 1024, "all_kb": sum(got) / 1024, "requests": len(got)}
    finally:
        stop(srv)


def run_chain(label: str, env: dict[str, str], browser: Any, presses: int) -> dict[str, Any]:
    out: dict[str, Any] = {}
    with tempfile.TemporaryDirectory(prefix="ikteach-bench-view-") as tmp:
        write_pages(Path(tmp))
        port = 19000 + os.getpid() % 500
        srv = start_voila(Path(tmp), port, env)
        try:
            for name in ("browser", "matplotlib"):
                ctx, page = open_page(browser, f"http://127.0.0.1:{port}/voila/render/{name}.ipynb")
                lat = key_latency(page, presses)
                res: dict[str, Any] = {"n": len(lat), "median_ms": statistics.median(lat) if lat else None,
                                       "p90_ms": percentile(lat, 0.9) if lat else None}
                res.update(drag_rate(page, name == "browser"))
                if name == "browser":
                    res["orbit_fps"] = orbit_fps(page)
                out[name] = res
                ctx.close()
        finally:
            stop(srv)
    print(f"\n== {label}")
    for name, r in out.items():
        med, p90 = r["median_ms"] or float("nan"), r["p90_ms"] or float("nan")
        print(f"  {name:10s} key->pixels median {med:6.1f} ms  p90 {p90:6.1f} ms"
              f"  (n={r['n']})  drag: {r['pixel_changes_per_s']:5.1f} view changes/s, {r['poses_per_s']:5.1f} poses/s"
              + (f"  orbit {r['orbit_fps']:5.1f} fps" if "orbit_fps" in r else ""))
    b, m = out["browser"], out["matplotlib"]
    if b["p90_ms"] and m["p90_ms"]:
        print(f"  ratio matplotlib/browser: median {m['median_ms'] / b['median_ms']:.1f}x, "
              f"p90 {m['p90_ms'] / b['p90_ms']:.1f}x")
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--presses", type=int, default=30)
    ap.add_argument("--data", type=Path, default=DEFAULT_DATA)
    ap.add_argument("--site-before", type=Path, default=None)
    ap.add_argument("--site-after", type=Path, default=REPO / "docs" / "_build" / "html")
    ap.add_argument("--json", type=Path, default=None, help="also write the figures here")
    a = ap.parse_args()
    from playwright.sync_api import sync_playwright

    base = {k: v for k, v in os.environ.items() if not k.startswith("IKTEACH_") and k != "MPLBACKEND"}
    chains = [("bundled humanoid (lowerback -> rfingers)", base)]
    asf, amc = a.data / "asf" / "nycu_skeleton.asf", a.data / "amc" / "nycu_IK.amc"
    if asf.is_file() and amc.is_file():
        chains.insert(0, ("course chain: nycu_skeleton.asf x 0.4 + nycu_IK.amc (lowerback -> rfingers, 19 DOF)",
                          {**base, "IKTEACH_ASF": str(asf), "IKTEACH_AMC": str(amc), "IKTEACH_SCALE": "0.4"}))
    results: dict[str, Any] = {}
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=os.environ.get("IKTEACH_CHROMIUM", "/usr/bin/chromium"),
                                     headless=True, args=ARGS)
        for label, env in chains:
            results[label] = run_chain(label, env, browser, a.presses)
        weights = {"before": page_weight(browser, a.site_before), "after": page_weight(browser, a.site_after)}
        browser.close()
    print("\n== notebook 07's site page")
    for k, w in weights.items():
        print(f"  {k:6s} " + ("(no site given)" if w is None else
                              f"HTML {w['html_kb']:7.0f} KB, with everything it loads {w['all_kb']:7.0f} KB "
                              f"in {w['requests']:.0f} requests"))
    results["page_weight"] = weights
    if a.json:
        a.json.write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
