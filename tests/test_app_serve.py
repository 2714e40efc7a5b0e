"""The classroom app's process handling, without a browser: URL printed, page served, Ctrl-C stops."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
import urllib.error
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


def test_voila_command_preheats_culls_and_keeps_the_xsrf_check(tmp_path: Path) -> None:
    cmd = voila_command(tmp_path / "x.ipynb", 8866, "127.0.0.1")
    assert "--preheat_kernel=True" in cmd and "--pool_size=1" in cmd and "--template=ikteach" in cmd
    assert cmd[1:3] == ["-m", "ikteach.voila_launch"]
    assert not any("xsrf" in a for a in cmd), "the XSRF check is switched off for everything"
    prefix = "--MappingKernelManager."
    opt = {a.split("=")[0][len(prefix):]: a.split("=", 1)[1] for a in cmd if a.startswith(prefix)}
    # a closed tab's kernel (no connection) is gone within 60 s even if its shutdown request is lost
    assert int(opt["cull_idle_timeout"]) + int(opt["cull_interval"]) <= 60 and opt["cull_connected"] == "False"


def test_only_the_tab_close_request_skips_the_xsrf_check() -> None:
    from jupyter_server.base.handlers import APIHandler, JupyterHandler
    from voila.shutdown_kernel_handler import VoilaShutdownKernelHandler

    from ikteach.voila_launch import _no_xsrf_check, accept_tab_close

    before = {cls: cls.check_xsrf_cookie for cls in (APIHandler, JupyterHandler)}
    accept_tab_close()
    assert VoilaShutdownKernelHandler.check_xsrf_cookie is _no_xsrf_check
    assert {cls: cls.check_xsrf_cookie for cls in (APIHandler, JupyterHandler)} == before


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
        # the XSRF check is on (a POST without a token is refused) but for the tab-close shutdown
        refused = urllib.request.Request(url + "api/kernels", data=b"{}", method="POST")
        with pytest.raises(urllib.error.HTTPError) as exc:
            urllib.request.urlopen(refused, timeout=30)
        assert exc.value.code == 403
        close = urllib.request.Request(url + "voila/api/shutdown/00000000-0000-0000-0000-000000000000",
                                       data=b"", method="POST")
        try:
            code = urllib.request.urlopen(close, timeout=30).status
        except urllib.error.HTTPError as err:
            code = err.code
        assert code != 403, "the tab-close request is refused by the XSRF check"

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
                 "ikteach/viz/static/reach_view.css", "ikteach/viz/static/three.LICENSE",
                 "ikteach/viz/static/ik.js", "ikteach/app_page/static/index.html",
                 "ikteach/app_page/static/widgets.js", "ikteach/app_page/static/app.css"):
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
        with urllib.request.urlopen(url + "state.json", timeout=60) as r:
            state = json.loads(r.read())
        assert state["skeleton"]["name"] == "ikteach-humanoid"
        for name in ("widgets.js", "ik.js", "reach_view.bundle.js"):
            with urllib.request.urlopen(url + "static/" + name, timeout=60) as r:
                assert r.status == 200 and len(r.read()) > 1000
        assert _children(proc.pid) == [], "the page is served without kernels (no child process)"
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


def _children(pid: int) -> list[str]:
    """The command lines of ``pid``'s child processes (via /proc; none on other systems)."""
    out = []
    for status in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = status.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            out.append((status.parent / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace"))
    return out


def test_the_reach_page_is_served_without_kernels_on_the_class_skeleton(tmp_path: Path) -> None:
    """``ikteach app --asf … --amc … --scale 0.4`` (no notebook), started in an empty folder: one
    process sends the page, its scripts and the panel's state built on the course files; 300
    concurrent fetches are all answered with the same bytes; nothing but GET/HEAD; Ctrl-C stops it."""
    import concurrent.futures

    repo = Path(__file__).resolve().parent.parent
    hw = repo / "ikteach" / "data" / "homework"
    env = {k: v for k, v in os.environ.items() if not k.startswith("IKTEACH_")}
    proc = subprocess.Popen([sys.executable, "-m", "ikteach", "app", "--port", "0", "--asf",
                             str(hw / "nycu_skeleton.asf"), "--amc", str(hw / "nycu_IK.amc"), "--scale", "0.4"],
                            cwd=tmp_path, env=env, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                            stdin=subprocess.DEVNULL, text=True, start_new_session=True)
    try:
        url = _url_from(proc)
        with urllib.request.urlopen(url + "state.json", timeout=60) as r:
            state = json.loads(r.read())
        assert state["skeleton"]["scale"] == 0.4 and state["skeleton"]["asf"].endswith("nycu_skeleton.asf")
        view = [v["state"] for v in state["manager_state"]["state"].values() if v["model_module"] == "anywidget"]
        assert len(view) == 1 and view[0]["_esm"] == "static/reach_view.bundle.js"
        with urllib.request.urlopen(url, timeout=60) as r:
            page = r.read().decode()
        assert "Reach for the target" in page and "static/widgets.js" in page
        for bad in ("../../etc/passwd", "static/../app_static.py", "voila/static/voila.js"):
            with pytest.raises(urllib.error.HTTPError) as exc:
                urllib.request.urlopen(url + bad, timeout=30)
            assert exc.value.code == 404, bad
        with pytest.raises(urllib.error.HTTPError) as exc:
            urllib.request.urlopen(urllib.request.Request(url, data=b"x", method="POST"), timeout=30)
        assert exc.value.code == 501

        names = ["", "state.json", "static/widgets.js", "static/ik.js", "static/reach_view.bundle.js"]
        want = {n: urllib.request.urlopen(url + n, timeout=60).read() for n in names}

        def fetch(k: int) -> bool:
            n = names[k % len(names)]
            with urllib.request.urlopen(url + n, timeout=120) as r:
                return r.status == 200 and r.read() == want[n]

        with concurrent.futures.ThreadPoolExecutor(300) as pool:
            ok = list(pool.map(fetch, range(300)))
        assert all(ok), f"{ok.count(False)} of 300 concurrent fetches failed"
        assert _children(proc.pid) == [], "the reach page runs no kernel (no child process)"

        proc.send_signal(signal.SIGINT)
        assert proc.wait(30) == 0
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
