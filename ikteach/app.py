"""The classroom app: the reach panel as a page, for a class on one laptop.

``ikteach app`` (or :func:`serve`) has two modes:

* **the reach page, without kernels** (the default, no notebook given): one process serves the
  packaged page as static files (:mod:`ikteach.app_static`); the page solves in the browser
  (``ik.js``), so a class of any size costs the server nothing but sending files. The class's
  skeleton (``IKTEACH_*``, or ``--asf/--amc/--scale``) goes into the page when the server starts.
  It runs from a wheel (the ``[app]`` extra is not even needed) and from an empty folder.
* **any notebook, with Voilà** (``ikteach app NOTEBOOK.ipynb``; ``pip install "ikteach[app]"``):
  each visitor gets a kernel that runs the notebook. For a classroom the server is set up so that
  (see :func:`voila_command`)

  - the first view is quick: one kernel is started and runs the page before anyone asks
    (Voilà's *preheated kernels*), and the next one is prepared as soon as it is taken;
  - kernels do not pile up: a tab that closes shuts its kernel down at once (Voilà's page sends
    ``POST /voila/api/shutdown/<kernel id>`` from its ``beforeunload`` handler), and a kernel
    without a connection is shut down after ``cull_idle_s`` seconds (default 40, checked every
    10 s: a closed tab's kernel is gone within 60 s even when that request was lost);
  - the XSRF check stays on for every request but one: that shutdown request. It is sent with
    ``navigator.sendBeacon`` while the page unloads, with the ``_xsrf`` cookie's value when there
    is one — and Voilà's page has none, so the check would refuse it and leave the kernel
    running. Accepting it unchecked lets another site's page shut down a kernel whose random id
    it knows, nothing more (:mod:`ikteach.voila_launch` exempts that one handler);
  - the page asks no outside host for anything (the ``ikteach`` Voilà template drops the lab
    template's CDN font links; everything else Voilà and the widgets load is served by Voilà).

  The ``IKTEACH_*`` variables reach the kernels through the environment the server starts with.
"""

from __future__ import annotations

import importlib.util
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import urllib.error
import urllib.request
from collections.abc import Sequence
from pathlib import Path
from types import FrameType

from .errors import IKTeachError

__all__ = ["DEFAULT_NOTEBOOK", "PAGE_DIR", "PAGE_NAME", "AppError", "default_notebook", "serve", "serve_page",
           "voila_command"]

#: The folder of the packaged page and its Voilà template (package data).
PAGE_DIR = Path(__file__).resolve().parent / "app_page"
#: The page the app serves when none is given: a notebook stored in :data:`PAGE_DIR` under this
#: name (not ``.ipynb``: the wheel's notebooks are the course's); served as ``reach.ipynb``.
DEFAULT_NOTEBOOK = "reach_page.json"
PAGE_NAME = "reach.ipynb"
#: Seconds a kernel without a connection may sit idle before the server shuts it down.
CULL_IDLE_S = 40
CULL_INTERVAL_S = 10

_STOP_GRACE_S = 10.0


class AppError(IKTeachError):
    """The app cannot start: no notebook, no Voilà, or the server did not come up."""


def default_notebook() -> Path:
    """The packaged classroom page, ``ikteach/app_page/reach_page.json`` (a notebook); :class:`AppError`
    if the installation lost it."""
    path = PAGE_DIR / DEFAULT_NOTEBOOK
    if not path.is_file():
        raise AppError(f"the classroom page {path} is missing from this installation of ikteach; reinstall it")
    return path


def _free_port(ip: str) -> int:
    with socket.socket(socket.AF_INET6 if ":" in ip else socket.AF_INET) as s:
        s.bind((ip, 0))
        return int(s.getsockname()[1])


def _url(ip: str, port: int) -> str:
    host = f"[{ip}]" if ":" in ip else ip
    return f"http://{host}:{port}/"


def voila_command(notebook: Path, port: int, ip: str, open_browser: bool = False,
                  extra_args: Sequence[str] = (), *, cull_idle_s: int = CULL_IDLE_S) -> list[str]:
    """The Voilà command line :func:`serve` runs (fixed port: no silent retry on another one).

    Voilà runs through :mod:`ikteach.voila_launch` (the XSRF check on, but for the tab-close
    shutdown request); ``--preheat_kernel`` with a pool of one kernel: the page is rendered before
    the first visitor; the ``MappingKernelManager`` cull settings shut kernels without a connection
    down after ``cull_idle_s``; ``--template=ikteach`` the page without outside requests (found
    through ``JUPYTER_PATH``, see :func:`server_env`).
    """
    cmd = [
        sys.executable, "-m", "ikteach.voila_launch", str(notebook),
        f"--port={port}", f"--Voila.ip={ip}", "--Voila.port_retries=0",
        "--show_tracebacks=True", "--template=ikteach",
        "--preheat_kernel=True", "--pool_size=1",
        f"--MappingKernelManager.cull_idle_timeout={int(cull_idle_s)}",
        f"--MappingKernelManager.cull_interval={max(1, min(CULL_INTERVAL_S, int(cull_idle_s) // 2))}",
        "--MappingKernelManager.cull_connected=False",
    ]
    if not open_browser:
        cmd.append("--no-browser")
    return cmd + list(extra_args)


def server_env() -> dict[str, str]:
    """The server's environment: this one, with the packaged Voilà template on ``JUPYTER_PATH``."""
    env = dict(os.environ)
    env["JUPYTER_PATH"] = os.pathsep.join(p for p in (str(PAGE_DIR), env.get("JUPYTER_PATH", "")) if p)
    return env


def _answers(url: str) -> bool:
    try:
        with urllib.request.urlopen(url + "voila/static/extension.js", timeout=2) as r:  # noqa: S310 (local URL)
            return bool(200 <= r.status < 500)
    except urllib.error.HTTPError as exc:
        return exc.code < 500
    except (OSError, ValueError):
        return False


def _stop(proc: subprocess.Popen[bytes]) -> None:
    if proc.poll() is not None:
        return
    proc.terminate()
    try:
        proc.wait(_STOP_GRACE_S)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


def _on_sigterm() -> signal.Handlers | None:
    """SIGTERM stops the server like Ctrl-C (in the main thread); returns the handler to restore."""
    if threading.current_thread() is not threading.main_thread():
        return None

    def _on_term(signum: int, frame: FrameType | None) -> None:
        raise KeyboardInterrupt
    return signal.signal(signal.SIGTERM, _on_term)  # type: ignore[return-value]


def serve_page(port: int = 8866, ip: str = "127.0.0.1", open_browser: bool = False) -> int:
    """Serve the reach page without kernels (:mod:`ikteach.app_static`) until Ctrl-C; returns 0.

    The class's skeleton is read from the ``IKTEACH_*`` variables now, once."""
    from .app_static import PageServer, page_files

    pages = page_files()
    try:
        server = PageServer((ip, port), pages)
    except OSError as exc:
        raise AppError(f"cannot listen on {ip}:{port}: {exc.strerror or exc}") from None
    restore = _on_sigterm()
    try:
        print(f"ikteach app: the reach page is served at {server.url}  (no kernels; Ctrl-C stops it)", flush=True)
        if open_browser:
            import webbrowser

            webbrowser.open(server.url)
        server.serve_forever()
        return 0
    except KeyboardInterrupt:
        print("\nikteach app: stopping", flush=True)
        return 0
    finally:
        server.server_close()
        if restore is not None:
            signal.signal(signal.SIGTERM, restore)


def serve(notebook: str | os.PathLike[str] | None = None, port: int = 8866, ip: str = "127.0.0.1",
          open_browser: bool = False, *, extra_args: Sequence[str] = (), ready_timeout: float = 120.0,
          cull_idle_s: int = CULL_IDLE_S, voila: bool = False) -> int:
    """Serve the reach page without kernels (no ``notebook``: :func:`serve_page`), or ``notebook``
    with Voilà (``voila=True`` and no notebook: the packaged page, :func:`default_notebook`), until
    Ctrl-C.

    Parameters
    ----------
    notebook
        Path of the notebook to serve with Voilà; ``None`` for the reach page without kernels.
    port
        TCP port (``0``: a free one). Voilà is told not to fall back to another port.
    ip
        Address to listen on; ``127.0.0.1`` (this machine only) by default. Use ``0.0.0.0`` to let
        a classroom's devices connect.
    open_browser
        Open the page in the default browser once the server is up.
    extra_args
        More command-line options for Voilà (e.g. ``["--theme=dark"]``).
    ready_timeout
        Seconds to wait for the server to answer before giving up.
    cull_idle_s
        Seconds without a connection after which a kernel is shut down (a tab closed without its
        shutdown request reaching the server, a visitor gone).
    voila
        Serve the packaged page with Voilà (kernels) even without a ``notebook``.

    Returns
    -------
    int
        ``0`` after Ctrl-C (or SIGTERM) stopped the server, else Voilà's own exit status.
    """
    if notebook is None and not voila:
        return serve_page(port, ip, open_browser)
    if importlib.util.find_spec("voila") is None:
        raise AppError('Voilà is not installed: pip install "ikteach[app]"')
    if notebook is None:
        with tempfile.TemporaryDirectory(prefix="ikteach-app-") as tmp:
            page = Path(tmp) / PAGE_NAME
            shutil.copyfile(default_notebook(), page)
            return serve(page, port, ip, open_browser, extra_args=extra_args, ready_timeout=ready_timeout,
                         cull_idle_s=cull_idle_s, voila=True)
    path = Path(notebook)
    if not path.is_file():
        raise AppError(f"{path}: no such notebook")
    path = path.resolve()
    if port == 0:
        port = _free_port(ip)
    url = _url(ip, port)

    # A session of its own, so that the terminal's Ctrl-C reaches only us and we stop Voilà once.
    proc = subprocess.Popen(voila_command(path, port, ip, open_browser, extra_args, cull_idle_s=cull_idle_s),
                            cwd=path.parent, env=server_env(), stdin=subprocess.DEVNULL, start_new_session=True)

    restore = _on_sigterm()
    try:
        deadline = time.monotonic() + ready_timeout
        while not _answers(url):
            if proc.poll() is not None:
                raise AppError(f"Voilà exited with status {proc.returncode} before serving {url}")
            if time.monotonic() > deadline:
                raise AppError(f"Voilà did not answer at {url} within {ready_timeout:g} s")
            time.sleep(0.2)
        print(f"ikteach app: {path.name} is served at {url}  (Ctrl-C stops it)", flush=True)
        return proc.wait()
    except KeyboardInterrupt:
        print("\nikteach app: stopping", flush=True)
        return 0
    finally:
        _stop(proc)
        if restore is not None:
            signal.signal(signal.SIGTERM, restore)
