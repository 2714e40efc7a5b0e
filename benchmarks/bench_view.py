"""Benchmark: input → the new skeleton pose on screen, in Chromium — the page's solver, the kernel,
and an instantly redrawn page (the floor), in one run.

    python benchmarks/bench_view.py [--presses 30] [--seconds 3] [--lab] [--json FILE] [--data DIR]

Three pages, each measured the same way:

* **floor**: a page whose canvas is redrawn inside the input's own event handler (nothing to
  compute): what this browser on this machine needs from an input to changed pixels at best;
* **page**: the course's reach panel saved as a static page (the docs site's way: widget state,
  the site's widget manager, the view's bundle) — ik.js solves each move in the page, no kernel;
* **kernel**: the same panel in Voilà with the page's solver switched off (``page_solve`` set: the
  fallback of a rule only Python has), so the kernel solves each move and sends the pose;
* **page + kernel** (Voilà, the default panel): the page solves, the kernel repeats each solve;
  reported: the page's input → pose, and the time until the kernel's answer arrived;
* **lab** (``--lab``: the same notebook in JupyterLab, its one cell run in the page, page + kernel
  as above): what the issue's JupyterLab target names; the lab's own DOM, websocket and status
  bar share the page's frames.

Measured, with the target ball and its line hidden (so that the pixels are the skeleton's pose,
not the ball):

* **input → skeleton pixels**: a key press (ArrowRight/ArrowLeft on the view: the keyboard moves
  the target) from the ``keydown`` event's time to the first frame the view renders with the new
  pose (its ``ikteach-rendered`` event; the pixels are then checked to differ from before); the
  floor, a 2D canvas, is polled by its pixels every frame instead (reading a WebGL canvas back
  costs ~35 ms a frame on this machine, which would be measured instead of the view);
  median and p90 over ``--presses``;
* **poses per second while dragging**: a pointer move per animation frame for ``--seconds``, the
  frames rendered with a new pose per second (the floor: pixel changes), and the kernel's answers
  per second.

The course chain is used when ``../shared/data`` has the course files, the bundled humanoid
otherwise. Timing lives here, not in the tests (the project's rule).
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
sys.path.insert(0, str(REPO))
DEFAULT_DATA = (REPO / ".." / "shared" / "data").resolve()
from tests.browser.chromium import CHROMIUM_ARGS as ARGS  # noqa: E402  (one list of flags: see there)

CELL = """import ikteach
cs = ikteach.course_setup()
R = cs.chain.reach
panel = ikteach.ReachPanel(cs.sk, cs.pose, start=cs.start, end=cs.end, target=cs.target, method="lm",
                           lam=0.1 * R, tol=1e-4 * R, max_iter=200)
panel.solve()
{extra}panel"""
KERNEL_ONLY = 'panel.browser_view.page_solve = "bench_view: the kernel solves each move"\n'

FLOOR = """<!DOCTYPE html><html><head><meta charset="utf-8"><title>floor</title></head><body>
<div class="ikteach-view"><div class="ikteach-view-canvas" tabindex="0">
<canvas width="480" height="408" style="border:1px solid #ddd"></canvas></div></div>
<script>
  const host = document.querySelector('.ikteach-view-canvas'), c = host.querySelector('canvas');
  const g = c.getContext('2d'); let k = 0;
  const redraw = (x, y) => { k += 1; g.fillStyle = '#fff'; g.fillRect(0, 0, 480, 408);
    g.fillStyle = `hsl(${(37 * k) % 360}, 60%, 45%)`; g.fillRect(x % 400, y % 330, 80, 80); };
  redraw(0, 0);
  host.addEventListener('keydown', (ev) => { ev.preventDefault(); redraw(11 * k, 7 * k); });
  host.addEventListener('pointermove', (ev) => redraw(ev.clientX, ev.clientY));
  host.closest('.ikteach-view').__ikteach = { targetScreen: () => { const r = c.getBoundingClientRect();
    return { x: r.left + 240, y: r.top + 204 }; } };
</script></body></html>"""

# In-page probes: `snap()` hashes the view's canvas (the ball hidden: the skeleton only).
PROBE = """
window.__ik = {
  el() { return document.querySelector('.ikteach-view canvas'); },
  hideBall() {
    const v = document.querySelector('.ikteach-view'), s = v && v.__ikteach && v.__ikteach.view;
    if (s && s.target) { s.target.visible = false; s.gap.visible = false; s.draw('probe'); }
  },
  snap() {
    const el = this.el(); if (!el) return '';
    const c = this.c || (this.c = document.createElement('canvas')); c.width = 120; c.height = 102;
    const g = c.getContext('2d', { willReadFrequently: true });
    try { g.drawImage(el, 0, 0, 120, 102); } catch (e) { return ''; }
    const d = g.getImageData(0, 0, 120, 102).data; let h = 0;
    for (let i = 0; i < d.length; i += 4) h = (h * 31 + d[i] + 7 * d[i + 1] + 13 * d[i + 2]) >>> 0;
    return h;
  },
  // the view's own frames with a new pose (the 'ikteach-rendered' event, why "pose"); the floor page
  // has none: it is polled by pixels (a 2D canvas reads back in well under a millisecond, a WebGL
  // canvas in tens of ms here: polling the view's pixels every frame would measure the read-back)
  hasEvents() { const v = document.querySelector('.ikteach-view'); return !!(v && v.__ikteach && v.__ikteach.view); },
  // a drag driven from the page, one pointermove per animation frame: new skeleton poses per second
  drive(ms) {
    return new Promise((resolve) => {
      const v = document.querySelector('.ikteach-view'), host = v.querySelector('.ikteach-view-canvas');
      const p = v.__ikteach.targetScreen(), x = p.x, y = p.y;
      const a0 = +(v.dataset.ack || 0), events = this.hasEvents(), first = this.snap();
      let last = first, changes = 0;
      const onFrame = (ev) => { if (ev.detail.why === 'pose') changes++; };
      if (events) v.addEventListener('ikteach-rendered', onFrame);
      const opts = (px, py) => ({ bubbles: true, cancelable: true, clientX: px, clientY: py, pointerId: 1,
                                  pointerType: 'mouse', button: 0, buttons: 1, isPrimary: true });
      host.dispatchEvent(new PointerEvent('pointerdown', opts(x, y)));
      const t0 = performance.now();
      const tick = (now) => {
        if (!events) { const s = this.snap(); if (s !== last) { changes++; last = s; } }
        const f = ((now - t0) % 2000) / 2000, w = Math.sin(2 * Math.PI * f);
        if (now - t0 < ms) {
          host.dispatchEvent(new PointerEvent('pointermove', opts(x - 70 * w, y - 45 * w)));
          requestAnimationFrame(tick);
        } else {
          host.dispatchEvent(new PointerEvent('pointerup', opts(x, y)));
          v.removeEventListener('ikteach-rendered', onFrame);
          const el = (now - t0) / 1000;
          resolve({ poses_per_s: changes / el, answers_per_s: (+(v.dataset.ack || 0) - a0) / el,
                    pixels_changed: this.snap() !== first });
        }
      };
      requestAnimationFrame(tick);
    });
  },
  // ms from the key press (the event's time) to the first frame with the new pose (the view's
  // frame event; its pixels checked different once, after) or whose pixels changed (the floor)
  latency(timeout) {
    return new Promise((resolve) => {
      const v = document.querySelector('.ikteach-view'), events = this.hasEvents();
      const before = this.snap(); let t0 = null, done = false;
      const finish = (ms) => { if (done) return; done = true; v.removeEventListener('ikteach-rendered', onFrame);
                               resolve(ms === null || this.snap() === before ? null : ms); };
      const onFrame = (ev) => { if (t0 !== null && ev.detail.why === 'pose') finish(ev.detail.t - t0); };
      const onKey = (ev) => { t0 = ev.timeStamp; document.removeEventListener('keydown', onKey, true); };
      document.addEventListener('keydown', onKey, true);
      if (events) v.addEventListener('ikteach-rendered', onFrame);
      const start = performance.now();
      const tick = (now) => {
        if (done) return;
        if (!events && t0 !== null && this.snap() !== before) return finish(now - t0);
        if (performance.now() - start > timeout) return finish(null);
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


def write_notebooks(folder: Path) -> None:
    import nbformat

    for name, extra in (("kernel", KERNEL_ONLY), ("both", "")):
        nb = nbformat.v4.new_notebook()
        nb.cells = [nbformat.v4.new_code_cell(CELL.format(extra=extra))]
        nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
        nbformat.write(nb, folder / f"{name}.ipynb")


def write_static(folder: Path) -> None:
    """The floor page and the course panel saved as a static page (the site's way)."""
    from tests.browser.static_page import site_panel, write_page

    (folder / "floor").mkdir(parents=True)
    (folder / "floor" / "index.html").write_text(FLOOR)
    import ikteach

    cs = ikteach.course_setup()
    R = cs.chain.reach
    panel = site_panel(cs.sk, cs.pose, start=cs.start, end=cs.end, target=cs.target, method="lm",
                       lam=0.1 * R, tol=1e-4 * R, max_iter=200)
    panel.solve()
    write_page(panel, folder / "page", "bench_view: the page solves")


def start_lab(folder: Path, port: int, env: dict[str, str]) -> tuple[subprocess.Popen[bytes], str]:
    """JupyterLab on ``folder`` (its settings, workspaces and runtime files in ``folder/.lab``:
    no news, no update check), and the token of its URLs."""
    import secrets

    base = folder / ".lab"
    note = base / "settings" / "@jupyterlab" / "apputils-extension" / "notification.jupyterlab-settings"
    note.parent.mkdir(parents=True)
    note.write_text(json.dumps({"fetchNews": "false", "checkForUpdates": False}))
    for d in ("workspaces", "config", "runtime", "ipython"):
        (base / d).mkdir()
    env = {**env, "JUPYTERLAB_SETTINGS_DIR": str(base / "settings"),
           "JUPYTERLAB_WORKSPACES_DIR": str(base / "workspaces"), "JUPYTER_CONFIG_DIR": str(base / "config"),
           "JUPYTER_RUNTIME_DIR": str(base / "runtime"), "IPYTHONDIR": str(base / "ipython")}
    token = secrets.token_hex(16)
    cmd = [sys.executable, "-m", "jupyterlab", "--no-browser", f"--port={port}", "--ip=127.0.0.1",
           f"--ServerApp.token={token}", f"--ServerApp.root_dir={folder}", "--allow-root", "--ServerApp.port_retries=0"]
    proc = subprocess.Popen(cmd, env=env, cwd=folder, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    for _ in range(240):
        try:
            urllib.request.urlopen(f"http://127.0.0.1:{port}/api/status?token={token}", timeout=2)
            return proc, token
        except OSError:
            time.sleep(0.5)
    raise SystemExit("jupyterlab did not start")


def run_in_lab(page: Any) -> None:
    """A notebook open in JupyterLab: wait for its kernel, run its cells (Run → Run All Cells)."""
    import re

    page.locator(".jp-NotebookPanel").first.wait_for(state="visible", timeout=180_000)
    idle, accept = page.get_by_text("Python 3 (ipykernel) | Idle"), page.locator(".jp-Dialog .jp-mod-accept")
    deadline = time.monotonic() + 180
    while not idle.first.is_visible():
        if accept.count() and accept.first.is_visible():  # "Select Kernel"
            accept.first.click()
        if time.monotonic() > deadline:
            raise SystemExit("the lab's kernel did not become idle")
        time.sleep(0.25)
    page.locator(".lm-MenuBar-itemLabel").filter(has_text=re.compile(r"^Run$")).first.click()
    page.locator(".lm-Menu-itemLabel").filter(has_text=re.compile(r"^Run All Cells$")).first.click()


def open_page(browser: Any, url: str) -> tuple[Any, Any]:
    ctx = browser.new_context(viewport={"width": 1280, "height": 1000})
    page = ctx.new_page()
    page.goto(url, wait_until="commit", timeout=180_000)
    if "/lab/tree/" in url:
        run_in_lab(page)
    page.locator(".ikteach-view canvas").first.wait_for(state="visible", timeout=180_000)
    page.wait_for_timeout(2500)
    page.evaluate(PROBE)
    page.evaluate("() => window.__ik.hideBall()")
    page.locator(".ikteach-view").first.scroll_into_view_if_needed()
    page.wait_for_timeout(500)
    return ctx, page


def key_latency(page: Any, presses: int) -> list[float]:
    host = page.locator(".ikteach-view-canvas").first
    host.focus()
    out = []
    for k in range(presses):
        page.evaluate("() => { window.__ik_ready = false; window.__p = window.__ik.latency(5000); }")
        page.wait_for_function("() => window.__ik_ready === true")
        host.press("ArrowRight" if (k // 5) % 2 == 0 else "ArrowLeft")
        ms = page.evaluate("() => window.__p")
        if ms is not None:
            out.append(float(ms))
        page.wait_for_timeout(200)
    return out


def measure(browser: Any, url: str, presses: int, seconds: float) -> dict[str, Any]:
    ctx, page = open_page(browser, url)
    try:
        lat = key_latency(page, presses)
        page.wait_for_timeout(1000)
        drag = dict(page.evaluate("(ms) => window.__ik.drive(ms)", seconds * 1000))
        page.wait_for_timeout(1500)
        kernel_ms = page.locator(".ikteach-view").first.get_attribute("data-kernel-ms")
    finally:
        ctx.close()
    return {"n": len(lat), "median_ms": statistics.median(lat) if lat else None,
            "p90_ms": percentile(lat, 0.9) if lat else None, **drag,
            "last_kernel_answer_ms": float(kernel_ms) if kernel_ms else None}


def confirm_latency(browser: Any, url: str, moves: int = 20) -> list[float]:
    """Page + kernel: ms from a page solve's request to the kernel's answer, one move at a time."""
    ctx, page = open_page(browser, url)
    out = []
    try:
        host = page.locator(".ikteach-view-canvas").first
        host.focus()
        view = page.locator(".ikteach-view").first
        for k in range(moves):
            ack = int(view.get_attribute("data-ack") or 0)
            host.press("ArrowUp" if (k // 5) % 2 == 0 else "ArrowDown")
            deadline = time.monotonic() + 10
            while int(view.get_attribute("data-ack") or 0) <= ack and time.monotonic() < deadline:
                time.sleep(0.01)
            ms = view.get_attribute("data-kernel-ms")
            if ms:
                out.append(float(ms))
            page.wait_for_timeout(150)
        disagree = view.get_attribute("data-disagree")
        if disagree:
            print("  the kernel disagreed with the page:", page.locator(".ikteach-view-status").first.inner_text())
    finally:
        ctx.close()
    return out


def summary(ms: list[float]) -> dict[str, Any]:
    return {"n": len(ms), "median": statistics.median(ms) if ms else None, "p90": percentile(ms, 0.9) if ms else None}


def report(name: str, r: dict[str, Any], floor: dict[str, Any] | None) -> None:
    med, p90 = r["median_ms"] or float("nan"), r["p90_ms"] or float("nan")
    extra = f", {r['answers_per_s']:5.1f} kernel answers/s" if name != "floor" else ""
    above = f"  (p90 {p90 - floor['p90_ms']:+6.1f} ms vs the floor)" if floor and floor["p90_ms"] else ""
    print(f"  {name:14s} input -> skeleton pixels median {med:6.1f} ms  p90 {p90:6.1f} ms (n={r['n']}){above}"
          f"   dragging: {r['poses_per_s']:5.1f} poses/s{extra}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--presses", type=int, default=30)
    ap.add_argument("--seconds", type=float, default=3.0)
    ap.add_argument("--data", type=Path, default=DEFAULT_DATA)
    ap.add_argument("--json", type=Path, default=None, help="also write the figures here")
    ap.add_argument("--lab", action="store_true", help="also page + kernel in JupyterLab")
    a = ap.parse_args()
    from playwright.sync_api import sync_playwright

    from tests.browser.weigh import serve

    env = {k: v for k, v in os.environ.items() if not k.startswith("IKTEACH_") and k != "MPLBACKEND"}
    asf, amc = a.data / "asf" / "nycu_skeleton.asf", a.data / "amc" / "nycu_IK.amc"
    label = "bundled humanoid (lowerback -> rfingers)"
    if asf.is_file() and amc.is_file():
        env.update(IKTEACH_ASF=str(asf), IKTEACH_AMC=str(amc), IKTEACH_SCALE="0.4")
        os.environ.update(IKTEACH_ASF=str(asf), IKTEACH_AMC=str(amc), IKTEACH_SCALE="0.4")
        label = "course chain: nycu_skeleton.asf x 0.4 + nycu_IK.amc (lowerback -> rfingers)"
    results: dict[str, Any] = {"chain": label}
    with tempfile.TemporaryDirectory(prefix="ikteach-bench-view-") as tmp, sync_playwright() as pw:
        root = Path(tmp)
        write_static(root / "site")
        write_notebooks(root)
        browser = pw.chromium.launch(executable_path=os.environ.get("IKTEACH_CHROMIUM", "/usr/bin/chromium"),
                                     headless=True, args=ARGS)
        port = 19000 + 2 * (os.getpid() % 500)
        voila: subprocess.Popen[bytes] | None = start_voila(root, port, env)
        lab: subprocess.Popen[bytes] | None = None
        try:
            with serve(root / "site") as url:
                results["floor"] = measure(browser, url + "floor/", a.presses, a.seconds)
                results["page"] = measure(browser, url + "page/", a.presses, a.seconds)
            results["kernel"] = measure(browser, f"http://127.0.0.1:{port}/voila/render/kernel.ipynb",
                                        a.presses, a.seconds)
            results["page+kernel"] = measure(browser, f"http://127.0.0.1:{port}/voila/render/both.ipynb",
                                             a.presses, a.seconds)
            conf = confirm_latency(browser, f"http://127.0.0.1:{port}/voila/render/both.ipynb")
            results["kernel_answer_ms"] = summary(conf)
            stop(voila)
            voila = None
            if a.lab:
                lab, token = start_lab(root, port + 1, env)
                u = f"http://127.0.0.1:{port + 1}/lab/tree/both.ipynb?token={token}&reset"
                results["lab"] = measure(browser, u, a.presses, a.seconds)
                results["lab_answer_ms"] = summary(confirm_latency(browser, u))
        finally:
            for proc in (voila, lab):
                if proc is not None:
                    stop(proc)
            browser.close()
    print(f"\n== {label}; load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    for name in ("floor", "page", "kernel", "page+kernel", "lab"):
        if name in results:
            report(name, results[name], None if name == "floor" else results["floor"])
    for name, key in (("page+kernel", "kernel_answer_ms"), ("lab", "lab_answer_ms")):
        c = results.get(key)
        if c and c["n"]:
            print(f"  {name}: the kernel's answer to a page solve arrived after median {c['median']:.1f} ms, "
                  f"p90 {c['p90']:.1f} ms (n={c['n']}, one move at a time)")
    if a.json:
        a.json.write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
