"""``python -m ikteach`` is the same command line as the ``ikteach`` console script."""

from __future__ import annotations

import json
import subprocess
import sys


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "ikteach", *args], capture_output=True, text=True, timeout=120)


def test_python_m_ikteach_version_and_help() -> None:
    import ikteach

    out = _run("--version")
    assert out.returncode == 0 and out.stdout.strip() == f"ikteach {ikteach.__version__}"
    helped = _run("--help")
    assert helped.returncode == 0
    for sub in ("info", "fk", "solve", "reach", "play", "app"):
        assert sub in helped.stdout


def test_python_m_ikteach_runs_a_subcommand() -> None:
    out = _run("info", "--json")
    assert out.returncode == 0, out.stderr
    info = json.loads(out.stdout)
    assert info["bones"] == 31 and info["dof"] == 62


def test_python_m_ikteach_user_error_exits_2_without_traceback() -> None:
    out = _run("info", "/nonexistent/file.asf")
    assert out.returncode == 2
    assert "Traceback" not in out.stderr and "/nonexistent/file.asf" in out.stderr
