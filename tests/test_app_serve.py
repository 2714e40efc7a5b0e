"""The classroom app's process handling, without a browser: URL printed, page served, Ctrl-C stops."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

from ikteach.app import DEFAULT_NOTEBOOK, AppError, default_notebook, voila_command
from ikteach.cli import main

pytest.importorskip("voila", reason='Voila is not installed (pip install -e ".[app]")')
nbformat = pytest.importorskip("nbformat")

REPO = Path(__file__).resolve().parent.parent


def _tiny_notebook(path: Path) -> Path:
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("# Tiny app page"), nbformat.v4.new_code_cell("print(6 * 7)")]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nbformat.write(nb, path)
    return path


def test_default_notebook_is_the_interactive_one() -> None:
    expected = REPO / "notebooks" / DEFAULT_NOTEBOOK
    if expected.is_file():
        assert default_notebook() == expected
    else:
        with pytest.raises(AppError, match=DEFAULT_NOTEBOOK):
            default_notebook()


def test_voila_command_is_local_and_fixed_port(tmp_path: Path) -> None:
    cmd = voila_command(tmp_path / "x.ipynb", 8866, "127.0.0.1")
    assert "--Voila.ip=127.0.0.1" in cmd and "--port=8866" in cmd
    assert "--Voila.port_retries=0" in cmd and "--no-browser" in cmd


def test_cli_app_reports_a_missing_notebook(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    missing = tmp_path / "nope.ipynb"
    assert main(["app", str(missing)]) == 2
    err = capsys.readouterr().err
    assert "nope.ipynb" in err and "no such notebook" in err


def test_serve_prints_url_serves_the_notebook_and_stops_on_ctrl_c(tmp_path: Path) -> None:
    nb = _tiny_notebook(tmp_path / "tiny.ipynb")
    script = Path(sys.executable).parent / "ikteach"
    cmd = ([str(script), "app", str(nb), "--port", "0"] if script.exists() else
           [sys.executable, "-c", "import sys, ikteach.app as a; sys.exit(a.serve(sys.argv[1], port=0))", str(nb)])
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, stdin=subprocess.DEVNULL,
                            text=True, start_new_session=True)
    try:
        url = None
        deadline = time.monotonic() + 120
        assert proc.stdout is not None
        while url is None and time.monotonic() < deadline:
            line = proc.stdout.readline()
            if not line and proc.poll() is not None:
                break
            if "http://127.0.0.1:" in line:
                url = line[line.index("http://"):].split()[0]
        assert url, f"ikteach app printed no URL (exit {proc.poll()})"
        with urllib.request.urlopen(url, timeout=120) as r:  # Voila runs the notebook for this request
            page = r.read().decode()
        assert "Tiny app page" in page and "42" in page
        assert "print(6 * 7)" not in page, "the app shows the code"

        proc.send_signal(signal.SIGINT)  # what Ctrl-C in the terminal sends
        assert proc.wait(30) == 0
        rest = proc.stdout.read()
        assert "stopping" in rest
        with pytest.raises(OSError):
            urllib.request.urlopen(url, timeout=5)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
