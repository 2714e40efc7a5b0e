"""The classroom app's process handling, without a browser: URL printed, page served, Ctrl-C stops."""

from __future__ import annotations

import os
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
    assert not page.name.endswith(".ipynb")  # the wheel's .ipynb files are the course's notebooks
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


def test_the_app_runs_from_an_installed_wheel(tmp_path: Path) -> None:
    """A wheel of this checkout, installed into a fresh venv (dependencies from this environment):
    it carries the page, the Voilà template, the view's JS/CSS and three.js's licence, and its
    ``ikteach app``, started away from any checkout, serves the page."""
    import sysconfig
    import zipfile

    repo = Path(__file__).resolve().parent.parent
    out = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(tmp_path / "whl"),
                          str(repo)], capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, out.stderr[-2000:]
    wheel = next((tmp_path / "whl").glob("ikteach-*.whl"))
    names = set(zipfile.ZipFile(wheel).namelist())
    for need in ("ikteach/app_page/reach_page.json", "ikteach/app_page/voila/templates/ikteach/index.html.j2",
                 "ikteach/app_page/voila/templates/ikteach/conf.json", "ikteach/viz/static/reach_view.bundle.js",
                 "ikteach/viz/static/reach_view.css", "ikteach/viz/static/three.LICENSE"):
        assert need in names, f"{need} is not in {wheel.name}"
    venv = tmp_path / "v"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True, timeout=300)
    site = Path(sysconfig.get_paths(vars={"base": str(venv), "platbase": str(venv)})["purelib"])
    (site / "deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    # (no PYTHONPATH: a checkout on it would satisfy the install and win the import)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH",) and not k.startswith("IKTEACH_")}
    subprocess.run([str(venv / "bin" / "python"), "-m", "pip", "install", "-q", "--no-deps", str(wheel)],
                   check=True, timeout=300, env=env)
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env.get('PATH', '')}"
    # Voilà's own templates are data files of the environment the dependencies come from
    env["JUPYTER_PATH"] = str(Path(sysconfig.get_paths()["data"]) / "share" / "jupyter")
    proc = subprocess.Popen([str(venv / "bin" / "python"), "-m", "ikteach", "app", "--port", "0"],
                            cwd=tmp_path, env=env,
                            stdout=subprocess.PIPE, stderr=(tmp_path / "app.log").open("w"), stdin=subprocess.DEVNULL,
                            text=True,
                            start_new_session=True)
    try:
        try:
            url = _url_from(proc)
        except AssertionError as exc:
            raise AssertionError(f"{exc}\n{(tmp_path / 'app.log').read_text()[-3000:]}") from None
        with urllib.request.urlopen(url, timeout=180) as r:
            page = r.read().decode()
        assert "Reach for the target" in page
        assert "cdn.jsdelivr.net/npm/@fortawesome" not in page, "the page links a CDN"
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGTERM)
            proc.wait(30)


def _url_from(proc: subprocess.Popen[str]) -> str:
    deadline = time.monotonic() + 180
    assert proc.stdout is not None
    while time.monotonic() < deadline:
        line = proc.stdout.readline()
        if not line and proc.poll() is not None:
            break
        if "http://127.0.0.1:" in line:
            return line[line.index("http://"):].split()[0]
    raise AssertionError(f"ikteach app printed no URL (exit {proc.poll()})")
