"""The classroom app: the interactive reaching notebook as a stand-alone page, served by Voilà.

``ikteach app`` (or :func:`serve`) starts Voilà on a notebook — by default
``notebooks/07_interactive_reaching.ipynb`` of the repository checkout this package was installed
from — on ``127.0.0.1``, prints the URL once the server answers, and runs until Ctrl-C, which stops
the server and exits with status 0. Voilà is an extra: ``pip install -e ".[app]"``.

Voilà runs the notebook from a fresh kernel for every visitor, shows the outputs and widgets and
hides the code; the sliders are live, exactly as in JupyterLab.
"""

from __future__ import annotations

import importlib.util
import os
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from collections.abc import Sequence
from pathlib import Path
from types import FrameType

from .errors import IKTeachError

__all__ = ["DEFAULT_NOTEBOOK", "AppError", "default_notebook", "serve", "voila_command"]

#: The notebook the app serves when none is given (relative to the repository's ``notebooks/``).
DEFAULT_NOTEBOOK = "07_interactive_reaching.ipynb"

_STOP_GRACE_S = 10.0


class AppError(IKTeachError):
    """The app cannot start: no notebook, no Voilà, or the server did not come up."""


def default_notebook() -> Path:
    """``notebooks/07_interactive_reaching.ipynb`` next to the package's checkout (or in the
    current folder's ``notebooks/``). Raises :class:`AppError` when neither exists."""
    candidates = [
        Path(__file__).resolve().parent.parent / "notebooks" / DEFAULT_NOTEBOOK,
        Path.cwd() / "notebooks" / DEFAULT_NOTEBOOK,
    ]
    for path in candidates:
        if path.is_file():
            return path
    raise AppError(
        f"the interactive notebook {DEFAULT_NOTEBOOK} was not found (looked in "
        + ", ".join(str(p.parent) for p in candidates)
        + "); run from a clone of the repository or give the notebook's path"
    )


def _free_port(ip: str) -> int:
    with socket.socket(socket.AF_INET6 if ":" in ip else socket.AF_INET) as s:
        s.bind((ip, 0))
        return int(s.getsockname()[1])


def _url(ip: str, port: int) -> str:
    host = f"[{ip}]" if ":" in ip else ip
    return f"http://{host}:{port}/"


def voila_command(notebook: Path, port: int, ip: str, open_browser: bool = False,
                  extra_args: Sequence[str] = ()) -> list[str]:
    """The Voilà command line :func:`serve` runs (fixed port: no silent retry on another one)."""
    cmd = [
        sys.executable, "-m", "voila", str(notebook),
        f"--port={port}", f"--Voila.ip={ip}", "--Voila.port_retries=0",
        "--show_tracebacks=True",
    ]
    if not open_browser:
        cmd.append("--no-browser")
    return cmd + list(extra_args)


def _answers(url: str) -> bool:
    try:
        with urllib.request.urlopen(url + "voila/static/extension.js", timeout=2) as r:  # noqa: S310 (local URL)
            return 200 <= r.status < 500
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


def serve(notebook: str | os.PathLike[str] | None = None, port: int = 8866, ip: str = "127.0.0.1",
          open_browser: bool = False, *, extra_args: Sequence[str] = (), ready_timeout: float = 120.0) -> int:
    """Serve ``notebook`` (default :func:`default_notebook`) with Voilà until Ctrl-C.

    Parameters
    ----------
    notebook
        Path of the notebook to serve; ``None`` for the interactive reaching notebook.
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

    Returns
    -------
    int
        ``0`` after Ctrl-C (or SIGTERM) stopped the server, else Voilà's own exit status.
    """
    if importlib.util.find_spec("voila") is None:
        raise AppError('Voilà is not installed: pip install -e ".[app]"')
    path = Path(notebook) if notebook is not None else default_notebook()
    if not path.is_file():
        raise AppError(f"{path}: no such notebook")
    path = path.resolve()
    if port == 0:
        port = _free_port(ip)
    url = _url(ip, port)

    # A session of its own, so that the terminal's Ctrl-C reaches only us and we stop Voilà once.
    proc = subprocess.Popen(voila_command(path, port, ip, open_browser, extra_args),
                            cwd=path.parent, stdin=subprocess.DEVNULL, start_new_session=True)

    restore: signal.Handlers | None = None
    if threading.current_thread() is threading.main_thread():
        def _on_term(signum: int, frame: FrameType | None) -> None:
            raise KeyboardInterrupt
        restore = signal.signal(signal.SIGTERM, _on_term)  # type: ignore[assignment]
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
