"""Page weight: the bytes a browser loads for a page of the built site, everything it loads included.

The site is served here the way a static host serves it (GitHub Pages, Netlify, nginx with
``gzip on``): text files (HTML, JS, CSS, SVG, JSON) gzip-compressed when the browser accepts it.
:func:`weigh` loads a page in Chromium, waits until the network is idle and the widgets have
rendered, and counts every response: ``transferred`` (the bytes on the wire, compressed) and
``decoded`` (after decompression), and the number of requests.
"""

from __future__ import annotations

import gzip
import http.server
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from functools import lru_cache, partial
from pathlib import Path
from typing import Any

COMPRESSED = (".html", ".js", ".css", ".svg", ".json", ".txt", ".map", ".xml", ".eot", ".ttf")


@lru_cache(maxsize=512)
def _gzipped(path: str, mtime: float) -> bytes:
    return gzip.compress(Path(path).read_bytes(), compresslevel=6, mtime=0)


class GzipHandler(http.server.SimpleHTTPRequestHandler):
    """``http.server`` with ``Content-Encoding: gzip`` for text files, as a static host sends them."""

    def log_message(self, format: str, *args: Any) -> None:  # noqa: A002  # quiet
        pass

    def send_head(self) -> Any:
        path = Path(self.translate_path(self.path))
        if path.is_dir():
            path = path / "index.html"
        if (path.suffix in COMPRESSED and path.is_file()
                and "gzip" in self.headers.get("Accept-Encoding", "")):
            import io

            body = _gzipped(str(path), path.stat().st_mtime)
            self.send_response(200)
            self.send_header("Content-Type", self.guess_type(str(path)))
            self.send_header("Content-Encoding", "gzip")
            self.send_header("Content-Length", str(len(body)))
            self.end_headers()
            return io.BytesIO(body)
        return super().send_head()


@contextmanager
def serve(site: Path) -> Iterator[str]:
    """Serve ``site`` on a free local port (gzip, in a thread); yields its base URL."""
    srv = http.server.ThreadingHTTPServer(("127.0.0.1", 0), partial(GzipHandler, directory=str(site)))
    th = threading.Thread(target=srv.serve_forever, daemon=True)
    th.start()
    try:
        yield f"http://127.0.0.1:{srv.server_address[1]}/"
    finally:
        srv.shutdown()
        srv.server_close()


@dataclass(frozen=True)
class Weight:
    transferred: int
    decoded: int
    requests: int
    largest: tuple[tuple[str, int], ...]
    files: tuple[tuple[str, int, int], ...] = ()

    def __str__(self) -> str:
        big = ", ".join(f"{u.rsplit('/', 1)[-1]} {n / 1024:.0f} KB" for u, n in self.largest[:4])
        return (f"{self.transferred / 1e6:.2f} MB transferred ({self.decoded / 1e6:.2f} MB decoded) in "
                f"{self.requests} requests; largest: {big}")


def weigh(browser: Any, url: str, settle_ms: int = 1500, wait_for: str | None = ".ikteach-view canvas") -> Weight:
    """Load ``url`` in a fresh context (empty cache) and count what it loads; a page with saved
    widgets is counted once ``wait_for`` (the reach view's canvas) is drawn."""
    ctx = browser.new_context(viewport={"width": 1280, "height": 900})
    page = ctx.new_page()
    got: list[tuple[str, int, int]] = []

    def on_done(req: Any) -> None:
        resp = req.response()
        if resp is None:
            return
        try:
            sizes = req.sizes()
            body = len(resp.body())
        except Exception:  # a response without a body (redirect, 304)
            return
        got.append((req.url, int(sizes.get("responseBodySize", 0)) + int(sizes.get("responseHeadersSize", 0)), body))

    page.on("requestfinished", on_done)
    page.goto(url, wait_until="networkidle")
    page.mouse.wheel(0, 100000)  # lazy images, widgets out of view
    if wait_for and page.locator("script[type='application/vnd.jupyter.widget-state+json']").count():
        page.locator(wait_for).first.wait_for(state="attached", timeout=60_000)
    page.wait_for_timeout(settle_ms)
    page.wait_for_load_state("networkidle")
    ctx.close()
    largest = tuple(sorted(((u, d) for u, _t, d in got), key=lambda x: -x[1])[:8])
    return Weight(sum(t for _u, t, _d in got), sum(d for _u, _t, d in got), len(got), largest,
                  tuple(sorted(got, key=lambda x: -x[1])))
