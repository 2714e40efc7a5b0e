"""The classroom app's process handling, without a browser: URL printed, page served, Ctrl-C stops."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

import ikteach
from ikteach.app import DEFAULT_NOTEBOOK, PAGE_DIR, default_notebook, voila_command
from ikteach.cli import main

pytest.importorskip("voila", reason='Voila is not installed (pip install -e ".[app]")')
nbformat = pytest.importorskip("nbformat")



def _tiny_notebook(path: Path) -> Path:
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("# Tiny app page"), nbformat.v4.new_code_cell("print(6 * 7)")]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nbformat.write(nb, path)
    return path


def test_default_page_ships_with_the_package() -> None:
    """The app serves its own page (package data), not a notebook of a checkout: a title, help and
    the panel; no exercise, no printed repr."""
    page = default_notebook()
    assert page.name == DEFAULT_NOTEBOOK and page.is_relative_to(Path(ikteach.__file__).parent)
    nb = nbformat.read(page, as_version=4)
    code = [c.source for c in nb.cells if c.cell_type == "code"]
    assert len(code) == 1 and code[0].rstrip().endswith("panel"), code
    assert "print(" not in code[0] and "exercises" not in code[0] and "check_" not in code[0]
    assert nb.cells[0].cell_type == "markdown" and nb.cells[0].source.startswith("# ")
    template = PAGE_DIR / "voila" / "templates" / "ikteach" / "index.html.j2"
    assert template.is_file()


def test_voila_command_preheats_culls_and_accepts_the_tab_close(tmp_path: Path) -> None:
    cmd = voila_command(tmp_path / "x.ipynb", 8866, "127.0.0.1")
    assert "--preheat_kernel=True" in cmd and "--pool_size=1" in cmd and "--template=ikteach" in cmd
    assert any(a.startswith("--MappingKernelManager.cull_idle_timeout=") for a in cmd)
    assert "--Voila.tornado_settings=disable_check_xsrf=True" in cmd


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
