"""``ikteach app`` without kernels: the reach page as static files, served by one process.

The page solves in the browser (``viz/static/ik.js`` inside the reach view), so a classroom needs
no kernel per visitor: when the server starts it builds the course's :class:`ikteach.ReachPanel`
once, in this process, on the class's skeleton (``IKTEACH_*``, set by ``--asf/--amc/--scale``;
:func:`ikteach.course_setup`), and writes the panel's widget state — the controls, the view and
its page model (:func:`ikteach.page_model`) — as JSON. From then on it only sends files:

====================  ==========================================================================
``/``                 the page (``app_page/static/index.html``): title, help, the panel
``/state.json``       the panel's widget state, made at start-up (the same for every visitor)
``/static/NAME``      the page's scripts: ``widgets.js`` (a small widget manager: it draws the
                      panel's sliders, menus and buttons and hands the view its model), the
                      view's bundle (three.js and ik.js), its CSS
====================  ==========================================================================

A standard-library :class:`~http.server.ThreadingHTTPServer` (one thread per connection, a
listen backlog of :data:`BACKLOG`) on ``127.0.0.1`` by default; ``GET`` and ``HEAD`` only, every
file read into memory at start-up. No Voilà, no Jupyter server, no kernel: it runs from a wheel
with the ``[app]`` extra (or none) and from any folder.
"""

from __future__ import annotations

import json
import mimetypes
import threading
from dataclasses import dataclass
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from importlib import resources

from .errors import IKTeachError

__all__ = ["BACKLOG", "PageFiles", "PageServer", "app_state", "page_files"]

#: connections the kernel queues before ``accept`` (a class opening the page at once)
BACKLOG = 1024
#: files of ``ikteach/viz/static`` the page loads (the view's bundle holds three.js and ik.js)
VIEW_FILES = ("reach_view.bundle.js", "reach_view.css", "ik.js", "three.LICENSE")
#: files of ``ikteach/app_page/static``
PAGE_FILES = ("index.html", "widgets.js", "app.css")
#: the reach view's module, as the page imports it (the widget state's ``_esm`` is replaced by it)
VIEW_MODULE = "static/reach_view.bundle.js"
VIEW_CSS = "static/reach_view.css"


@dataclass(frozen=True)
class PageFiles:
    """Everything the server sends: ``path → (content type, bytes)``."""

    files: dict[str, tuple[str, bytes]]


def _panel_state(panel: object) -> dict[str, object]:
    """The widget state of ``panel.widget`` and everything it refers to (``ipywidgets.embed``)."""
    from ipywidgets.embed import embed_data

    data = embed_data(views=[panel.widget], drop_defaults=False)  # type: ignore[attr-defined]
    state: dict[str, object] = data["manager_state"]
    for entry in state["state"].values():  # type: ignore[attr-defined]
        if entry.get("model_module") == "anywidget":
            entry["state"]["_esm"] = VIEW_MODULE  # the page imports the view once, by URL
            entry["state"]["_css"] = VIEW_CSS
    return {"manager_state": state, "view": data["view_specs"][0]["model_id"]}


def app_state() -> dict[str, object]:
    """The packaged page's panel, as ``app_page/reach_page.json`` builds it, on the class's skeleton
    (:func:`ikteach.course_setup`), as JSON-ready widget state; ``title``: the skeleton's name."""
    import ikteach

    cs = ikteach.course_setup()
    R = cs.chain.reach
    panel = ikteach.ReachPanel(cs.sk, cs.pose, start=cs.start, end=cs.end, target=cs.target, method="lm",
                               lam=0.1 * R, tol=1e-4 * R, max_iter=200)
    panel.solve()
    out = _panel_state(panel)
    out["skeleton"] = {"name": cs.sk.name, "asf": str(cs.asf), "amc": str(cs.amc), "scale": cs.scale,
                       "chain": [cs.start, cs.end]}
    return out


def _read(package: str, folder: str, name: str) -> bytes:
    try:
        return resources.files(package).joinpath(folder, name).read_bytes()
    except (FileNotFoundError, OSError) as exc:
        raise IKTeachError(f"{package}/{folder}/{name} is missing from this installation of ikteach; "
                           "reinstall it") from exc


def _type(name: str) -> str:
    if name.endswith((".js", ".mjs")):
        return "text/javascript; charset=utf-8"
    kind = mimetypes.guess_type(name)[0] or "text/plain"
    return kind + ("; charset=utf-8" if kind.startswith("text/") or kind.endswith("json") else "")


def page_files(state: dict[str, object] | None = None) -> PageFiles:
    """The page, its scripts and ``state.json`` (:func:`app_state` unless given), in memory."""
    files: dict[str, tuple[str, bytes]] = {}
    for name in PAGE_FILES:
        files["/" + name] = (_type(name), _read("ikteach", "app_page/static", name))
    for name in VIEW_FILES:
        files["/static/" + name] = (_type(name), _read("ikteach.viz", "static", name))
    files["/static/widgets.js"] = files.pop("/widgets.js")
    files["/static/app.css"] = files.pop("/app.css")
    files["/"] = files.pop("/index.html")
    body = json.dumps(app_state() if state is None else state, allow_nan=False).encode("utf-8")
    files["/state.json"] = ("application/json; charset=utf-8", body)
    return PageFiles(files)


class _Handler(BaseHTTPRequestHandler):
    server: PageServer
    protocol_version = "HTTP/1.1"

    def _send(self, body: bool) -> None:
        path = self.path.split("?", 1)[0].split("#", 1)[0]
        hit = self.server.pages.files.get(path)
        if hit is None:
            self.send_error(HTTPStatus.NOT_FOUND, "not a file of this page")
            return
        kind, data = hit
        self.send_response(HTTPStatus.OK)
        self.send_header("Content-Type", kind)
        self.send_header("Content-Length", str(len(data)))
        self.send_header("Cache-Control", "no-cache")
        self.send_header("X-Content-Type-Options", "nosniff")
        self.end_headers()
        if body:
            self.wfile.write(data)

    def do_GET(self) -> None:  # noqa: N802 (the http.server name)
        self._send(True)

    def do_HEAD(self) -> None:  # noqa: N802
        self._send(False)

    def log_message(self, format: str, *args: object) -> None:  # noqa: A002
        if self.server.verbose:
            super().log_message(format, *args)


class PageServer(ThreadingHTTPServer):
    """The static page server: ``PageServer((ip, port), page_files())``, then ``serve_forever()``."""

    daemon_threads = True
    request_queue_size = BACKLOG

    def __init__(self, address: tuple[str, int], pages: PageFiles, verbose: bool = False) -> None:
        import socket

        if ":" in address[0]:
            self.address_family = socket.AF_INET6
        self.pages = pages
        self.verbose = verbose
        super().__init__(address, _Handler)

    @property
    def url(self) -> str:
        addr = self.server_address
        host, port = str(addr[0]), int(addr[1])
        return f"http://[{host}]:{port}/" if ":" in host else f"http://{host}:{port}/"

    def serve_in_thread(self) -> threading.Thread:
        """Serve from a daemon thread (for tests and benchmarks); ``shutdown()`` stops it."""
        t = threading.Thread(target=self.serve_forever, name="ikteach-app", daemon=True)
        t.start()
        return t
