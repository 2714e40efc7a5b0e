"""``ikteach course [DIR]``: the notebooks reach people who install the package.

The notebooks ship in the wheel (``ikteach/course/notebooks`` is the repository's ``notebooks/``
at build time); the command copies them and the bundled skeleton into a folder and prints the
exact command that opens the first one. The last test builds a real wheel, installs it into a
throwaway virtual environment, runs the command there and executes a copied notebook.
"""

from __future__ import annotations

import json
import os
import shlex
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

import ikteach
from ikteach.cli import main
from ikteach.course.copy import copy_course, course_notebooks

REPO = Path(__file__).resolve().parent.parent
DATA = (REPO / ".." / "shared" / "data").resolve()
NOTEBOOKS = sorted((REPO / "notebooks").glob("[0-9]*.ipynb"))


def test_the_package_carries_the_repository_notebooks() -> None:
    assert [p.name for p in course_notebooks()] == [p.name for p in NOTEBOOKS]
    assert all(p.read_bytes() == (REPO / "notebooks" / p.name).read_bytes() for p in course_notebooks())


def test_course_copies_notebooks_and_data_and_prints_the_command(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.chdir(tmp_path)
    assert main(["course", "my course"]) == 0
    out = capsys.readouterr().out
    dest = tmp_path / "my course"
    assert sorted(p.name for p in dest.glob("*.ipynb")) == [p.name for p in NOTEBOOKS]
    assert sorted(p.name for p in (dest / "data").iterdir()) == sorted(
        [p.name for p in ikteach.default_paths()] + ["homework"])
    assert sorted(p.name for p in (dest / "data" / "homework").iterdir()) == ["README.md", "nycu_IK.amc",
                                                                             "nycu_skeleton.asf"]
    assert all((dest / "data" / "homework" / p.name).read_bytes() == p.read_bytes() for p in ikteach.homework_paths())
    assert "    jupyter lab 'my course/01_start_here.ipynb'\n" in out
    assert ("    IKTEACH_ASF='my course/data/homework/nycu_skeleton.asf' IKTEACH_AMC='my course/data/homework/"
            "nycu_IK.amc' IKTEACH_SCALE=0.4 jupyter lab 'my course/01_start_here.ipynb'\n") in out
    assert (f"{len(NOTEBOOKS)} notebooks and data/humanoid.asf, data/humanoid_walk.amc, data/homework/"
            f"nycu_skeleton.asf, data/homework/nycu_IK.amc, data/homework/README.md copied into {dest}") in out


def test_course_never_overwrites_a_students_notebook_without_force(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    dest = tmp_path / "c"
    dest.mkdir()
    (dest / NOTEBOOKS[0].name).write_text("my answers")
    assert main(["course", str(dest)]) == 2
    err = capsys.readouterr().err
    assert f"{dest / NOTEBOOKS[0].name} already exists (your work?)" in err and "--force" in err
    assert (dest / NOTEBOOKS[0].name).read_text() == "my answers"
    assert main(["course", str(dest), "--force"]) == 0
    assert (dest / NOTEBOOKS[0].name).read_bytes() == NOTEBOOKS[0].read_bytes()


def test_course_with_the_class_files_copies_them_and_names_them_in_the_command(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    asf, amc = ikteach.default_paths()
    monkeypatch.chdir(tmp_path)
    done = copy_course("c", asf=str(asf), amc=str(amc), scale=0.4)
    assert done.command == ("IKTEACH_ASF=c/data/humanoid.asf IKTEACH_AMC=c/data/humanoid_walk.amc "
                            "IKTEACH_SCALE=0.4 jupyter lab c/01_start_here.ipynb")
    monkeypatch.setenv("PWD", str(tmp_path))
    monkeypatch.chdir(tmp_path / "c")  # the kernel of `jupyter lab c/01_start_here.ipynb` runs here
    for k, v in done.env:
        monkeypatch.setenv(k, v)
    setup = ikteach.course_setup()
    assert setup.asf == str((tmp_path / "c" / "data" / "humanoid.asf").resolve()) and setup.scale == 0.4


def test_course_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["course", str(tmp_path / "c"), "--amc", "x.amc"]) == 2
    assert "--amc needs --asf" in capsys.readouterr().err
    assert main(["course", str(tmp_path / "c"), "--asf", str(tmp_path / "none.asf")]) == 2
    assert f"{tmp_path / 'none.asf'}: no such file (given for IKTEACH_ASF)" in capsys.readouterr().err


def _run(cmd: list[str], **kw: object) -> subprocess.CompletedProcess[str]:
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH" and not k.startswith("IKTEACH_")}
    env["MPLBACKEND"] = "Agg"
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=900, check=False, **kw)  # type: ignore[call-overload]
    assert proc.returncode == 0, f"{shlex.join(cmd)} failed:\n{proc.stdout[-2000:]}\n{proc.stderr[-3000:]}"
    return proc  # type: ignore[no-any-return]


def test_wheel_installed_in_a_fresh_venv_copies_a_course_that_runs(tmp_path: Path) -> None:
    wheels = tmp_path / "whl"
    _run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w", str(wheels),
          str(REPO)])
    (wheel,) = wheels.glob("ikteach-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    assert [n for n in names if n.endswith(".ipynb")] == [f"ikteach/course/notebooks/{p.name}" for p in NOTEBOOKS]
    venv = tmp_path / "v"
    _run([sys.executable, "-m", "venv", str(venv)])
    site = Path(sysconfig.get_paths(vars={"base": str(venv), "platbase": str(venv)})["purelib"])
    # The dependencies (numpy, matplotlib, ipykernel, nbconvert, …) come from this environment's
    # site-packages, added after the venv's own: the venv's ikteach is the wheel's.
    (site / "deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    _run([str(venv / "bin" / "python"), "-m", "pip", "install", "-q", "--no-deps", str(wheel)])
    where = _run([str(venv / "bin" / "python"), "-c", "import ikteach; print(ikteach.__file__)"],
                 cwd=tmp_path).stdout
    assert where.startswith(str(venv)), f"the venv imports ikteach from {where}"
    out = _run([str(venv / "bin" / "ikteach"), "course", "c"], cwd=tmp_path).stdout
    assert "    jupyter lab c/01_start_here.ipynb\n" in out
    homework = next(line.strip() for line in out.splitlines() if line.strip().startswith("IKTEACH_ASF="))
    course = tmp_path / "c"
    nb = json.loads((course / "01_start_here.ipynb").read_text())
    nb["cells"].append({"cell_type": "code", "metadata": {}, "execution_count": None, "outputs": [],
                        "source": "import ikteach as _ik; print('IKTEACH FROM', _ik.__file__)"})
    (course / "run_check.ipynb").write_text(json.dumps(nb))
    # The printed homework command, pasted where `ikteach course` ran, with nbconvert for jupyter lab
    # (which also starts the kernel in the notebook's folder, c/).
    run = homework.replace("jupyter lab c/01_start_here.ipynb",
                           f"{shlex.quote(str(venv / 'bin' / 'python'))} -m nbconvert --to notebook --execute "
                           "--ExecutePreprocessor.timeout=300 --output executed c/run_check.ipynb")
    _run(["bash", "-c", f"cd {shlex.quote(str(tmp_path))} && {run}"])
    done = json.loads((course / "executed.ipynb").read_text())
    outputs = [o for c in done["cells"] if c["cell_type"] == "code" for o in c["outputs"]]
    assert not [o for o in outputs if o["output_type"] == "error"]
    text = "".join("".join(o.get("text", "")) for o in outputs)
    assert "CourseSetup(nycu_skeleton.asf + nycu_IK.amc, scale 0.4" in text
    assert f"IKTEACH FROM {venv}" in text, "the notebook's kernel did not use the installed wheel"
