"""Real-browser test harness: Debian's chromium driven by the ``playwright`` package.

Fixtures
--------
``browser``      one headless chromium for the session (``/usr/bin/chromium`` or ``$IKTEACH_CHROMIUM``)
``page``         a fresh context and page per test; ``page.log`` collects console errors, uncaught
                 exceptions and failed requests (see :class:`PageLog`)
``docs_site``    ``docs/_build/html`` served by ``python -m http.server`` on a free port
``lab``          JupyterLab on a temporary copy of ``notebooks/`` with fresh settings and a token
``app_server``   ``ikteach app`` (Voilà) on the interactive notebook, on a free port
``shoot``        ``shoot(page, name)`` saves a screenshot into ``tests/browser/screenshots/`` (or
                 ``$IKTEACH_SCREENSHOTS``) and returns its path

Missing chromium, playwright, a built site or the interactive notebook make the tests skip with the
reason, except with ``IKTEACH_REQUIRE_BROWSER=1`` (CI), where a missing tool or site fails them.
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any
from urllib.parse import urlparse

import docs_build
import pytest

from .chromium import CHROMIUM_ARGS
from .contract import IKTEACH_ENV, INTERACTIVE_NOTEBOOK

REPO = Path(__file__).resolve().parents[2]
NOTEBOOKS = REPO / "notebooks"
DOCS_HTML = REPO / "docs" / "_build" / "html"
CHROMIUM = Path(os.environ.get("IKTEACH_CHROMIUM", "/usr/bin/chromium"))
SCREENSHOTS = Path(os.environ.get("IKTEACH_SCREENSHOTS", Path(__file__).resolve().parent / "screenshots"))
REQUIRE = os.environ.get("IKTEACH_REQUIRE_BROWSER", "") not in ("", "0")

LOCAL_HOSTS = {"127.0.0.1", "localhost", "[::1]", "::1"}


def unavailable(reason: str) -> None:
    """Skip with ``reason``, or fail when the CI flag says the browser tests must run."""
    if REQUIRE:
        pytest.fail(f"{reason} (IKTEACH_REQUIRE_BROWSER=1: browser tests must run)", pytrace=False)
    pytest.skip(reason)


notebooks = docs_build.notebooks


def interactive_notebook() -> Path:
    """``notebooks/07_interactive_reaching.ipynb``; skips (even in CI) while it does not exist yet."""
    path = NOTEBOOKS / INTERACTIVE_NOTEBOOK
    if not path.is_file():
        pytest.skip(f"{path.relative_to(REPO)} does not exist yet")
    return path


def clean_env(**extra: str) -> dict[str, str]:
    """The environment for servers: no IKTEACH_* (bundled skeleton), no MPLBACKEND=Agg (figures)."""
    env = {k: v for k, v in os.environ.items() if k not in IKTEACH_ENV and k != "MPLBACKEND"}
    env.update(PYTHONUNBUFFERED="1", **extra)
    return env


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def is_local(url: str) -> bool:
    parsed = urlparse(url)
    return parsed.scheme in ("data", "blob", "about", "file") or (parsed.hostname or "") in LOCAL_HOSTS


# --- console and network log -----------------------------------------------------------------------
@dataclass
class PageLog:
    """What a page reported: console errors, uncaught exceptions (``pageerror``), failed requests."""

    console_errors: list[str] = field(default_factory=list)
    page_errors: list[str] = field(default_factory=list)
    failed_requests: list[str] = field(default_factory=list)
    external_requests: list[str] = field(default_factory=list)

    def attach(self, page: Any) -> None:
        def on_console(msg: Any) -> None:
            if msg.type != "error":
                return
            url = (msg.location or {}).get("url", "")
            text = msg.text
            # An offline CDN request (e.g. a theme's web font) fails harmlessly; local ones count.
            if "Failed to load resource" in text and url and not is_local(url):
                return
            self.console_errors.append(f"{text} [{url}]" if url else text)

        def on_request(req: Any) -> None:
            if not is_local(req.url):
                self.external_requests.append(req.url)

        def on_failed(req: Any) -> None:
            if is_local(req.url):
                self.failed_requests.append(f"{req.url}: {req.failure}")

        page.on("console", on_console)
        page.on("pageerror", lambda exc: self.page_errors.append(str(exc)))
        page.on("request", on_request)
        page.on("requestfailed", on_failed)

    def errors(self, ignore: Callable[[str], bool] = lambda _m: False) -> list[str]:
        """Every JavaScript error and failed local request, minus those ``ignore`` accepts."""
        found = ([f"pageerror: {m}" for m in self.page_errors]
                 + [f"console.error: {m}" for m in self.console_errors]
                 + [f"request failed: {m}" for m in self.failed_requests])
        return [m for m in found if not ignore(m)]

    def clear(self) -> None:
        for part in (self.console_errors, self.page_errors, self.failed_requests, self.external_requests):
            part.clear()


# --- the browser ---------------------------------------------------------------------------------------
@pytest.fixture(scope="session")
def browser() -> Iterator[Any]:
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        unavailable('the playwright package is not installed (pip install -e ".[test]")')
    if not CHROMIUM.exists():
        unavailable(f"{CHROMIUM} not found (apt-get install chromium)")
    pw = sync_playwright().start()
    try:
        b = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS)
    except Exception as exc:
        pw.stop()
        unavailable(f"chromium at {CHROMIUM} did not start: {exc}")
    yield b
    b.close()
    pw.stop()


@pytest.fixture
def page(browser: Any) -> Iterator[Any]:
    context = browser.new_context(viewport={"width": 1280, "height": 900}, device_scale_factor=1)
    pg = context.new_page()
    pg.set_default_timeout(30_000)
    log = PageLog()
    log.attach(pg)
    pg.log = log  # type: ignore[attr-defined]
    yield pg
    context.close()


@pytest.fixture(scope="session")
def shoot() -> Callable[..., Path]:
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)

    def _shoot(pg: Any, name: str, full_page: bool = True) -> Path:
        path = SCREENSHOTS / f"{name}.png"
        pg.screenshot(path=str(path), full_page=full_page)
        return path

    return _shoot


# --- servers ---------------------------------------------------------------------------------------------
@dataclass
class Server:
    proc: subprocess.Popen[bytes]
    url: str
    log_path: Path
    info: dict[str, Any] = field(default_factory=dict)

    def log_tail(self, n: int = 40) -> str:
        try:
            return "\n".join(self.log_path.read_text(errors="replace").splitlines()[-n:])
        except OSError:
            return ""

    def stop(self) -> None:
        if self.proc.poll() is None:
            try:
                os.killpg(self.proc.pid, signal.SIGTERM)  # its own session: Popen(start_new_session=True)
            except ProcessLookupError:
                pass
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait()


def start_server(cmd: list[str], ready_url: str, log_path: Path, *, cwd: Path, env: dict[str, str],
                 timeout: float = 120.0, url: str | None = None) -> Server:
    """Start ``cmd`` in a session of its own; return once ``ready_url`` answers (any status < 500)."""
    log_path.parent.mkdir(parents=True, exist_ok=True)
    out = log_path.open("wb")
    proc = subprocess.Popen(cmd, cwd=cwd, env=env, stdin=subprocess.DEVNULL, stdout=out,
                            stderr=subprocess.STDOUT, start_new_session=True)
    out.close()
    server = Server(proc, url or ready_url, log_path)
    deadline = time.monotonic() + timeout
    while True:
        if proc.poll() is not None:
            raise RuntimeError(f"{cmd[:4]} exited with {proc.returncode}:\n{server.log_tail()}")
        try:
            with urllib.request.urlopen(ready_url, timeout=2) as r:
                if r.status < 500:
                    return server
        except urllib.error.HTTPError as exc:
            if exc.code < 500:
                return server
        except OSError:
            pass
        if time.monotonic() > deadline:
            server.stop()
            raise RuntimeError(f"{cmd[:4]} did not answer at {ready_url} in {timeout:g} s:\n{server.log_tail()}")
        time.sleep(0.25)


def _build_docs_if_needed(tmp_path_factory: pytest.TempPathFactory) -> None:
    try:
        docs_build.build_if_needed(tmp_path_factory.mktemp("docs-build") / "sphinx.log")
    except docs_build.DocsUnavailable as exc:
        unavailable(str(exc))
    except docs_build.DocsBuildFailed as exc:
        pytest.fail(str(exc), pytrace=False)


@pytest.fixture(scope="session")
def docs_site(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """Base URL (ending in ``/``) of the built site, served locally. The site is built first
    (``tests/docs_build.py``) when it is missing or out of date: by one pytest-xdist worker at a
    time (a file lock), so the workers share one build."""
    _build_docs_if_needed(tmp_path_factory)
    port = free_port()
    url = f"http://127.0.0.1:{port}/"
    server = start_server([sys.executable, "-m", "http.server", str(port), "--bind", "127.0.0.1"], url,
                          tmp_path_factory.mktemp("docs-server") / "http.log", cwd=DOCS_HTML, env=clean_env(),
                          timeout=30)
    yield url
    server.stop()


@pytest.fixture(scope="session")
def lab(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Server]:
    """JupyterLab on a temporary copy of notebooks/ (autosave never touches the repository)."""
    search_path = str(Path(sys.executable).parent) + os.pathsep + os.environ.get("PATH", "")
    if shutil.which("jupyter-lab", path=search_path) is None:
        unavailable('JupyterLab is not installed (pip install -e ".[lab]")')
    base = tmp_path_factory.mktemp("lab")
    root = base / "notebooks"
    shutil.copytree(NOTEBOOKS, root, ignore=shutil.ignore_patterns(".ipynb_checkpoints"))
    settings = base / "settings"
    note = settings / "@jupyterlab" / "apputils-extension" / "notification.jupyterlab-settings"
    note.parent.mkdir(parents=True)
    note.write_text(json.dumps({"fetchNews": "false", "checkForUpdates": False}))
    for d in ("workspaces", "config", "runtime", "ipython"):
        (base / d).mkdir()
    token = secrets.token_hex(16)
    port = free_port()
    env = clean_env(JUPYTERLAB_SETTINGS_DIR=str(settings), JUPYTERLAB_WORKSPACES_DIR=str(base / "workspaces"),
                    JUPYTER_CONFIG_DIR=str(base / "config"), JUPYTER_RUNTIME_DIR=str(base / "runtime"),
                    IPYTHONDIR=str(base / "ipython"))
    cmd = [sys.executable, "-m", "jupyterlab", "--no-browser", f"--port={port}", "--ip=127.0.0.1",
           f"--ServerApp.token={token}", f"--ServerApp.root_dir={root}", "--allow-root",
           "--ServerApp.port_retries=0"]
    url = f"http://127.0.0.1:{port}/"
    server = start_server(cmd, f"{url}api/status?token={token}", base / "lab.log", cwd=root, env=env,
                          timeout=120, url=url)
    server.info.update(token=token, root=root)
    yield server
    server.stop()


@pytest.fixture(scope="session")
def app_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Server]:
    """``ikteach app`` (Voilà) on notebooks/07_interactive_reaching.ipynb, on a free port."""
    nb = interactive_notebook()
    try:
        import voila  # noqa: F401
    except ImportError:
        unavailable('Voila is not installed (pip install -e ".[app]")')
    port = free_port()
    try:
        import ikteach.cli as cli

        has_app_cmd = "app" in cli.build_parser().format_help()
    except Exception:
        has_app_cmd = False
    script = Path(sys.executable).parent / "ikteach"
    if has_app_cmd and script.exists():
        cmd = [str(script), "app", str(nb), "--port", str(port)]
    else:
        serve = "import sys, ikteach.app as a; sys.exit(a.serve(sys.argv[1], port=int(sys.argv[2])))"
        cmd = [sys.executable, "-c", serve, str(nb), str(port)]
    url = f"http://127.0.0.1:{port}/"
    server = start_server(cmd, f"{url}voila/static/extension.js", tmp_path_factory.mktemp("app") / "app.log",
                          cwd=REPO, env=clean_env(), timeout=120, url=url)
    server.info.update(cmd=cmd, notebook=nb)
    yield server
    server.stop()
