"""Where a relative path in an ``IKTEACH_*`` variable points.

The course's first step is a shell command pasted at the repository root::

    IKTEACH_ASF=ikteach/data/homework/nycu_skeleton.asf jupyter lab notebooks/01_start_here.ipynb

JupyterLab then starts the notebook's kernel in ``notebooks/``, so a path taken relative to the
kernel's working folder points nowhere. A relative path is therefore tried, in this order, against

1. the folder the command was run in: ``PWD``, which the shell sets and every process it starts
   (Jupyter's server, its kernels, Voilà) inherits unchanged;
2. the root folder of the Jupyter server that started this kernel (``JPY_PARENT_PID`` names the
   server; its ``root_dir`` is where ``jupyter lab`` was started unless told otherwise);
3. the working folder itself (a script, or ``python`` started where the files are);
4. the repository the package runs from (a clone or an editable install), and the nearest folder
   above the working folder that holds a ``pyproject.toml``.

The first candidate that is an existing file wins; when none is, :class:`~ikteach.errors.IKFileError`
lists every absolute path tried and the working folder.
"""

from __future__ import annotations

import os
from pathlib import Path

from ..errors import IKFileError

__all__ = ["course_file", "launch_folders"]

#: The repository a clone or editable install runs from (``ikteach/course/paths.py`` → root).
_PACKAGE_ROOT = Path(__file__).resolve().parents[2]


def _server_root() -> Path | None:
    """``root_dir`` of the running Jupyter server whose process started this kernel, if any."""
    parent = os.environ.get("JPY_PARENT_PID", "")
    if not parent.isdigit():
        return None
    try:
        from jupyter_server.serverapp import list_running_servers
    except ImportError:
        return None
    try:
        for info in list_running_servers():
            if str(info.get("pid")) == parent and info.get("root_dir"):
                return Path(str(info["root_dir"]))
    except (OSError, ValueError):
        return None
    return None


def _repository_roots(cwd: Path) -> list[Path]:
    """The package's own checkout and the nearest ``pyproject.toml`` folder above ``cwd``."""
    roots = []
    if (_PACKAGE_ROOT / "pyproject.toml").is_file() and (_PACKAGE_ROOT / "ikteach").is_dir():
        roots.append(_PACKAGE_ROOT)
    for folder in (cwd, *cwd.parents):
        if (folder / "pyproject.toml").is_file():
            roots.append(folder)
            break
    return roots


def launch_folders() -> list[Path]:
    """The folders a relative ``IKTEACH_*`` path is tried against, in order, without repeats:
    the shell's ``PWD``, the Jupyter server's root folder, the working folder, the repository."""
    cwd = Path.cwd()
    found: list[Path] = []
    pwd = os.environ.get("PWD", "")
    candidates = [Path(pwd) if pwd and Path(pwd).is_absolute() else None, _server_root(), cwd,
                  *_repository_roots(cwd)]
    for folder in candidates:
        if folder is None or not folder.is_dir():
            continue
        folder = folder.resolve()
        if folder not in found:
            found.append(folder)
    return found


def course_file(value: str, var: str, kind: str) -> Path:
    """The absolute path of the file that ``var=value`` names (``kind``: e.g. ``"ASF file"``).

    ``~`` is expanded; an absolute path is taken as it is; a relative one is tried against
    :func:`launch_folders` in order. Raises :class:`~ikteach.errors.IKFileError` naming every
    absolute path tried and the working folder when no candidate is a file.
    """
    path = Path(os.path.expanduser(value))
    tried = [path] if path.is_absolute() else [folder / path for folder in launch_folders()]
    for candidate in tried:
        if candidate.is_file():
            return candidate.resolve()
    where = ", ".join(str(c) for c in tried)
    problem = (f"no such {kind} ({var}={value}); tried {where}; the working folder is {Path.cwd()}"
               + ("" if path.is_absolute() else
                  " (a relative path is taken from the folder Jupyter was started in)"))
    raise IKFileError(value, None, problem)
