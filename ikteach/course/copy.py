"""The course for people who installed the package: ``ikteach course DIR`` copies the notebooks.

The notebooks ship inside the package (``ikteach/course/notebooks``, the repository's
``notebooks/`` folder at build time). :func:`copy_course` copies them, the bundled skeleton and
motion, the course homework's files (shipped in ``ikteach/data/homework``) and optionally the
class's own files into a folder of the student's, and returns the commands that open the first
notebook there: on the bundled skeleton, and on the homework files.
"""

from __future__ import annotations

import os
import shlex
import shutil
from dataclasses import dataclass
from pathlib import Path

from ..errors import IKFileError, InputError
from ..io.bundled import default_paths
from .homework import HOMEWORK_SCALE, homework_paths

__all__ = ["CourseCopy", "copy_course", "course_notebooks"]

#: Inside an installed wheel (package data) and in a checkout (the repository's own folder).
_PACKAGED = Path(__file__).resolve().parent / "notebooks"
_CHECKOUT = Path(__file__).resolve().parents[2] / "notebooks"

FIRST_NOTEBOOK = "01_start_here.ipynb"


def course_notebooks() -> list[Path]:
    """The course notebooks (``01_….ipynb`` …) this installation carries, in order."""
    for folder in (_PACKAGED, _CHECKOUT):
        found = sorted(folder.glob("[0-9]*.ipynb"))
        if found:
            return found
    raise InputError(f"this installation of ikteach carries no course notebooks (looked in {_PACKAGED} "
                     f"and {_CHECKOUT})")


@dataclass(frozen=True)
class CourseCopy:
    """What :func:`copy_course` wrote: the folder, the notebooks, the data files, the command
    (with ``env``, the class's files when given) and the command on the homework files (``None``
    when this installation carries none)."""

    folder: Path
    notebooks: tuple[Path, ...]
    data: tuple[Path, ...]
    command: str
    env: tuple[tuple[str, str], ...]
    homework_command: str | None


def _shell_path(path: Path, shown: str) -> str:
    """``path`` as the user would type it: relative to the folder given on the command line."""
    return shlex.quote(os.path.join(shown, path.name) if shown else str(path))


def _copy_class_files(folder: Path, shown: str, asf: str | None, amc: str | None,
                      scale: float | None) -> tuple[list[Path], list[tuple[str, str]]]:
    """Copy the class's ASF/BVH and AMC into ``folder/data``; the variables that name the copies."""
    copied: list[Path] = []
    env: list[tuple[str, str]] = []
    for var, value in (("IKTEACH_ASF", asf), ("IKTEACH_AMC", amc)):
        if not value:
            continue
        src = Path(os.path.expanduser(value))
        if not src.is_file():
            raise IKFileError(src, None, f"no such file (given for {var}); the working folder is {Path.cwd()}")
        dst = folder / "data" / src.name
        shutil.copy2(src, dst)
        copied.append(dst)
        env.append((var, _shell_path(dst, os.path.join(shown, "data"))))
    if scale is not None:
        env.append(("IKTEACH_SCALE", f"{scale:g}"))
    return copied, env


def copy_course(folder: str | Path, asf: str | None = None, amc: str | None = None,
                scale: float | None = None, force: bool = False) -> CourseCopy:
    """Copy the course notebooks and the bundled skeleton into ``folder`` (created if needed).

    ``asf`` / ``amc`` (the class's files) are copied into ``folder/data`` too, and the returned
    command sets ``IKTEACH_ASF`` / ``IKTEACH_AMC`` (and ``IKTEACH_SCALE``) to the copies. A notebook
    already in ``folder`` (a student's work) is never overwritten unless ``force``: then
    :class:`~ikteach.errors.InputError` names it.
    """
    shown = str(folder)
    dest = Path(folder).expanduser()
    notebooks = course_notebooks()
    clash = [dest / nb.name for nb in notebooks if (dest / nb.name).exists()]
    if clash and not force:
        raise InputError(f"{clash[0]} already exists (your work?): choose another folder, or --force to "
                         f"replace the {len(clash)} course notebook(s) there")
    (dest / "data").mkdir(parents=True, exist_ok=True)
    copied = [Path(shutil.copy2(nb, dest / nb.name)) for nb in notebooks]
    data = [Path(shutil.copy2(p, dest / "data" / Path(p).name)) for p in default_paths()]
    homework, hw_env = _copy_homework(dest, shown)
    extra, env = _copy_class_files(dest, shown, asf, amc, scale)
    first = _shell_path(dest / FIRST_NOTEBOOK, shown)
    command = " ".join([f"{k}={v}" for k, v in env] + ["jupyter", "lab", first])
    hw_command = " ".join([f"{k}={v}" for k, v in hw_env] + ["jupyter", "lab", first]) if hw_env else None
    return CourseCopy(dest.resolve(), tuple(p.resolve() for p in copied),
                      tuple(p.resolve() for p in data + homework + extra), command, tuple(env), hw_command)


def _copy_homework(dest: Path, shown: str) -> tuple[list[Path], list[tuple[str, str]]]:
    """The homework's files (and their README: source and acknowledgement) into
    ``dest/data/homework``; the variables of the homework command (empty if none is installed)."""
    asf, amc = homework_paths()
    if not (asf.is_file() and amc.is_file()):
        return [], []
    folder = dest / "data" / "homework"
    folder.mkdir(exist_ok=True)
    sources = [asf, amc] + [p for p in [asf.parent / "README.md"] if p.is_file()]
    copied = [Path(shutil.copy2(p, folder / p.name)) for p in sources]
    where = os.path.join(shown, "data", "homework")
    env = [("IKTEACH_ASF", _shell_path(copied[0], where)), ("IKTEACH_AMC", _shell_path(copied[1], where)),
           ("IKTEACH_SCALE", f"{HOMEWORK_SCALE:g}")]
    return copied, env
