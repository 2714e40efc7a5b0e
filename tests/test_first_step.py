"""The course's first step: the homework command the notebooks print works when pasted at the
repository root, and a wrong path says where it looked.

JupyterLab runs a notebook's kernel in the notebook's folder (``notebooks/``), so relative
``IKTEACH_*`` paths are resolved against the folder the command was run in (the shell's ``PWD``),
then the repository (``ikteach.course.paths``).
"""

from __future__ import annotations

import json
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

import ikteach
from ikteach.course.paths import course_file, launch_folders
from ikteach.errors import IKFileError

REPO = Path(__file__).resolve().parent.parent
DATA = (REPO / ".." / "shared" / "data").resolve()
FIRST = REPO / "notebooks" / "01_start_here.ipynb"
COMMAND = re.compile(r"```bash\n(IKTEACH_ASF=[^`]*?jupyter lab [^\n`]*)\n```")


def _markdown_of(nb: Path) -> str:
    cells = json.loads(nb.read_text())["cells"]
    return "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")


def printed_commands() -> list[tuple[str, str]]:
    """``(where, command)`` for every homework-style command in the README, the docs and the
    notebooks' text (a ``bash`` block that sets ``IKTEACH_ASF`` and starts ``jupyter lab``)."""
    sources = [REPO / "README.md", *sorted((REPO / "docs").glob("*.md"))]
    texts = [(p.relative_to(REPO).as_posix(), p.read_text()) for p in sources]
    texts += [(p.relative_to(REPO).as_posix(), _markdown_of(p))
              for p in sorted((REPO / "notebooks").glob("*.ipynb"))]
    return [(where, m.group(1).replace("\\\n", " ")) for where, text in texts for m in COMMAND.finditer(text)]


def _clean_env(**extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("IKTEACH_")}
    env.update(MPLBACKEND="Agg", PYTHONPATH=str(REPO), **extra)
    return env


def test_the_notebooks_print_the_homework_command() -> None:
    found = dict(printed_commands())
    assert "notebooks/01_start_here.ipynb" in found, "notebook 1 no longer prints the homework command"
    assert "README.md" in found and "docs/getting_started.md" in found


@pytest.mark.parametrize("where,command", printed_commands())
def test_every_printed_command_names_files_that_exist_from_the_repository_root(where: str, command: str) -> None:
    words = shlex.split(command)
    env = dict(w.split("=", 1) for w in words if "=" in w and w.split("=", 1)[0].startswith("IKTEACH_"))
    notebook = words[words.index("lab") + 1]
    assert (REPO / notebook).is_file(), f"{where}: {notebook} does not exist under the repository root"
    for var in ("IKTEACH_ASF", "IKTEACH_AMC"):
        value = os.path.expanduser(env.get(var, ""))
        if value and value.startswith("../shared") and not DATA.is_dir():
            pytest.skip(f"course data not found at {DATA}")
        if value and not value.startswith(("~", "$HOME", "/")):
            assert (REPO / value).is_file(), f"{where}: {var}={value} is not a file from the repository root"


def test_pasted_homework_command_runs_notebook_1_from_the_repository_root(tmp_path: Path) -> None:
    """The command notebook 1 prints, run by bash at the repository root with ``jupyter lab``
    swapped for ``jupyter nbconvert --execute`` (which, like JupyterLab, starts the kernel in
    ``notebooks/``): every cell runs, on the homework files."""
    command = dict(printed_commands())["notebooks/01_start_here.ipynb"]
    assert command.split()[-1] == "notebooks/01_start_here.ipynb"
    run = command.replace("jupyter lab ", f"{shlex.quote(sys.executable)} -m jupyter nbconvert --to notebook "
                          f"--execute --ExecutePreprocessor.timeout=300 --output-dir {shlex.quote(str(tmp_path))} ")
    before = sorted(p.name for p in (REPO / "notebooks").iterdir())
    proc = subprocess.run(["bash", "-c", f"cd {shlex.quote(str(REPO))} && {run}"], env=_clean_env(),
                          capture_output=True, text=True, timeout=600, check=False)
    assert proc.returncode == 0, f"the pasted command failed:\n{proc.stderr[-3000:]}"
    assert sorted(p.name for p in (REPO / "notebooks").iterdir()) == before, "running it wrote into notebooks/"
    out = json.loads((tmp_path / FIRST.name).read_text())
    texts = ["".join(o.get("text", "")) + "".join(o.get("data", {}).get("text/plain", ""))
             for c in out["cells"] if c["cell_type"] == "code" for o in c.get("outputs", [])]
    assert not [o for c in out["cells"] for o in c.get("outputs", []) if o.get("output_type") == "error"]
    setup = next((t for t in texts if t.startswith("CourseSetup(")), "")
    assert "nycu_skeleton.asf + nycu_IK.amc" in setup and "scale 0.4" in setup, (
        f"notebook 1 did not load the homework files: {setup or texts[:2]}")


def _layout(tmp_path: Path) -> tuple[Path, Path]:
    """``tmp/class/data/arm.asf`` and a notebook folder ``tmp/class/notebooks``."""
    root = tmp_path / "class"
    (root / "notebooks").mkdir(parents=True)
    (root / "data").mkdir()
    asf = root / "data" / "arm.asf"
    asf.write_text(Path(ikteach.default_paths()[0]).read_text())
    return root, asf


def test_a_relative_path_is_taken_from_the_launch_folder_not_the_kernels(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    root, asf = _layout(tmp_path)
    monkeypatch.chdir(root / "notebooks")  # where JupyterLab starts the kernel
    monkeypatch.setenv("PWD", str(root))   # where the shell ran `jupyter lab notebooks/…`
    assert course_file("data/arm.asf", "IKTEACH_ASF", "skeleton file") == asf.resolve()
    assert launch_folders()[:2] == [root.resolve(), (root / "notebooks").resolve()]
    monkeypatch.setenv("IKTEACH_ASF", "data/arm.asf")
    c = ikteach.course_setup()
    assert c.asf == str(asf.resolve()) and c.sk.n_bones == ikteach.load_default()[0].n_bones


def test_the_working_folder_still_counts(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    root, asf = _layout(tmp_path)
    monkeypatch.chdir(root)
    monkeypatch.setenv("PWD", str(tmp_path))
    assert course_file("data/arm.asf", "IKTEACH_ASF", "skeleton file") == asf.resolve()


def test_a_missing_file_names_every_absolute_path_tried_and_the_working_folder(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    root, _ = _layout(tmp_path)
    monkeypatch.chdir(root / "notebooks")
    monkeypatch.setenv("PWD", str(root))
    monkeypatch.setenv("IKTEACH_ASF", "data/missing.asf")
    with pytest.raises(IKFileError) as info:
        ikteach.course_setup()
    msg = str(info.value)
    assert "IKTEACH_ASF=data/missing.asf" in msg
    first, second = root.resolve() / "data" / "missing.asf", root.resolve() / "notebooks" / "data" / "missing.asf"
    assert f"tried {first}, {second}" in msg
    assert f"the working folder is {root / 'notebooks'}" in msg
    assert "started in" in msg


def test_an_absolute_missing_path_is_named_as_it_is(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("IKTEACH_ASF", str(tmp_path / "nope.asf"))
    monkeypatch.setenv("IKTEACH_AMC", "")
    with pytest.raises(IKFileError, match=re.escape(f"tried {tmp_path / 'nope.asf'}; the working folder is")):
        ikteach.course_setup()


def test_a_missing_amc_is_reported_too(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    root, asf = _layout(tmp_path)
    monkeypatch.chdir(root / "notebooks")
    monkeypatch.setenv("PWD", str(root))
    monkeypatch.setenv("IKTEACH_ASF", "data/arm.asf")
    monkeypatch.setenv("IKTEACH_AMC", "data/walk.amc")
    with pytest.raises(IKFileError, match=r"no such AMC motion file \(IKTEACH_AMC=data/walk.amc\)"):
        ikteach.course_setup()


@pytest.mark.parametrize("var,value,message", [
    ("IKTEACH_SCALE", "big", "IKTEACH_SCALE must be a number, got 'big'"),
    ("IKTEACH_TARGET", "1 2", "IKTEACH_TARGET must be three numbers 'x y z', got '1 2'"),
    ("IKTEACH_TARGET", "1 two 3", "IKTEACH_TARGET must be three numbers 'x y z', got '1 two 3'"),
])
def test_bad_numbers_in_the_variables_are_parameter_errors(monkeypatch: pytest.MonkeyPatch, var: str, value: str,
                                                          message: str) -> None:
    for k in ("IKTEACH_ASF", "IKTEACH_AMC", "IKTEACH_SCALE", "IKTEACH_TARGET"):
        monkeypatch.delenv(k, raising=False)
    monkeypatch.setenv(var, value)
    with pytest.raises(ikteach.ParameterError, match=re.escape(message)):
        ikteach.course_setup()


def test_the_app_started_at_the_root_with_the_printed_variables_loads_the_homework(tmp_path: Path) -> None:
    """``IKTEACH_ASF=ikteach/data/homework/… ikteach app NB`` at the repository root: Voilà runs the kernel in
    the notebook's folder, the relative paths still name the homework files."""
    pytest.importorskip("voila")
    import signal
    import socket
    import time
    import urllib.request

    words = shlex.split(dict(printed_commands())["notebooks/01_start_here.ipynb"])
    env = _clean_env(**dict(w.split("=", 1) for w in words if w.startswith("IKTEACH_")))
    nb = tmp_path / "elsewhere" / "show_setup.ipynb"
    nb.parent.mkdir()
    nb.write_text(json.dumps({"cells": [{"cell_type": "code", "metadata": {}, "execution_count": None, "outputs": [],
                                         "source": "import ikteach\nprint(ikteach.course_setup())"}],
                              "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3",
                                                          "language": "python"}},
                              "nbformat": 4, "nbformat_minor": 5}))
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    log = (tmp_path / "app.log").open("wb")
    shell = f"cd {shlex.quote(str(REPO))} && exec {shlex.quote(sys.executable)} -m ikteach app {shlex.quote(str(nb))}"
    proc = subprocess.Popen(["bash", "-c", f"{shell} --port {port}"], env=env, stdout=log, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL, start_new_session=True)  # bash sets PWD, as when pasted
    try:
        deadline = time.monotonic() + 120
        while "is served at" not in (tmp_path / "app.log").read_text(errors="replace"):
            assert proc.poll() is None and time.monotonic() < deadline, (tmp_path / "app.log").read_text()[-2000:]
            time.sleep(0.5)
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/", timeout=120) as r:
            page = r.read().decode(errors="replace")
    finally:
        os.killpg(proc.pid, signal.SIGINT)
        try:
            proc.wait(20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        log.close()
    assert "IKFileError" not in page
    assert "CourseSetup(nycu_skeleton.asf + nycu_IK.amc, scale 0.4" in page
