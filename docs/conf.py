"""Sphinx configuration of the ikteach course site.

Build (from the repository root, no make)::

    python -m sphinx -W -b html docs docs/_build/html

The notebooks in ``notebooks/`` (reached through the ``docs/notebooks`` symlink) are executed from a
fresh kernel on every build (``nb_execution_mode = os.environ.get("IKTEACH_DOCS_EXECUTION", "force")
nb_execution_cache_path = str(DOCS / "_build" / ".jupyter_cache")``); a cell error fails the build. MathJax,
RequireJS and the widget manager are served from ``_static/vendor`` (``docs/fetch_js.py`` fetches
them from npm when missing), never from a CDN.

Settings a teacher may change, as environment variables of the build (or by editing this file):

``IKTEACH_REPOSITORY_URL``
    the course's public git repository (GitHub for Colab); with it, notebook pages get launch
    buttons for Binder, Colab and (with ``IKTEACH_JUPYTERHUB_URL``) the class's JupyterHub.
``IKTEACH_REPOSITORY_BRANCH``
    its branch (default ``main``).
``IKTEACH_BINDERHUB_URL``, ``IKTEACH_COLAB_URL``
    default ``https://mybinder.org`` and ``https://colab.research.google.com``; empty: no button.
``IKTEACH_JUPYTERHUB_URL``
    the class's JupyterHub (nbgitpuller link), e.g. ``https://hub.example.edu``.
``IKTEACH_JUPYTERLAB_URL``
    where a student's own JupyterLab serves the course folder (default
    ``http://localhost:8888/lab/tree/``: ``ikteach course DIR`` then ``jupyter lab`` in ``DIR``);
    every notebook page links to its notebook there. Empty: no such button.
``IKTEACH_DOCS_EXECUTION``
    ``force`` (default: every notebook from a fresh kernel) or ``cache`` (jupyter-cache in
    ``docs/_build/.jupyter_cache``: only notebooks whose code changed run again; for writing the
    site, not for publishing it, since a change in the library does not invalidate the cache).

The teachers' build adds the reference solutions (``docs/teacher/``)::

    python -m sphinx -W -b html -t teacher docs docs/_build/teacher
"""

from __future__ import annotations

import argparse
import contextlib
import io
import os
import re
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent
sys.path.insert(0, str(DOCS))
sys.path.insert(0, str(ROOT))

import fetch_js  # noqa: E402

import ikteach  # noqa: E402

# Some public names load on first use (ikteach.__getattr__); touch them all so that autodoc sees them.
for _name in ikteach.__all__:
    getattr(ikteach, _name)

project = "ikteach"
author = "the ikteach authors"
copyright = "the ikteach authors"
release = version = ikteach.__version__

extensions = [
    "myst_nb",
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
]

source_suffix = {".md": "myst-nb", ".ipynb": "myst-nb", ".rst": "restructuredtext"}
root_doc = "index"
exclude_patterns = [
    "_build",
    "_generated",
    "jupyter_execute",
    "**/node_modules",
    "_static",
    "**/.ipynb_checkpoints",
    "README.md",
]

#: ``-t teacher`` (or IKTEACH_TEACHER=1): the build with the reference solutions.
TEACHER = tags.has("teacher") or os.environ.get("IKTEACH_TEACHER", "") not in ("", "0")  # type: ignore[name-defined]  # noqa: F821
if TEACHER:
    tags.add("teacher")  # type: ignore[name-defined]  # noqa: F821
else:
    exclude_patterns.append("teacher")

# --- the notebooks -----------------------------------------------------------------------------
NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9]*.ipynb"))
COURSE_TOCTREE = "```{toctree}\n:maxdepth: 1\n:caption: The course\n:glob:\n\nnotebooks/*\n```\n"

nb_execution_mode = os.environ.get("IKTEACH_DOCS_EXECUTION", "force")
nb_execution_cache_path = str(DOCS / "_build" / ".jupyter_cache")
nb_execution_raise_on_error = True
nb_execution_show_tb = True
nb_execution_timeout = int(os.environ.get("IKTEACH_DOCS_CELL_TIMEOUT", "600"))
nb_execution_allow_errors = False
nb_merge_streams = True
nb_kernel_rgx_aliases = {".*": "python3"}
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 3

# The kernels of the build see the bundled skeleton, whatever the shell that started it says.
for _var in ("IKTEACH_ASF", "IKTEACH_AMC", "IKTEACH_SCALE"):
    os.environ.pop(_var, None)
# The reach view's saved state imports the bundle the site serves (_static/vendor/ikteach/) instead of
# inlining 0.5 MB of three.js and ik.js into every page (ikteach.viz.skeleton_view.view_esm).
os.environ["IKTEACH_VIEW_ESM"] = "site"
# (MPLBACKEND=Agg, right for tests, would hide every figure of the site.)
os.environ["MPLBACKEND"] = "module://matplotlib_inline.backend_inline"


def install_kernel_startup() -> Path:
    """An IPython folder of the build's own whose start-up file makes every PNG figure record its
    smallest text (``docs/kernel_startup.py``); the kernels find it through ``IPYTHONDIR``."""
    startup = DOCS / "_build" / "ipython" / "profile_default" / "startup"
    startup.mkdir(parents=True, exist_ok=True)
    target = startup / "00-ikteach-figure-text.py"
    text = (DOCS / "kernel_startup.py").read_text()
    if not target.is_file() or target.read_text() != text:
        target.write_text(text)
    os.environ["IPYTHONDIR"] = str(startup.parents[1])
    return target


install_kernel_startup()

# --- JavaScript served by the site itself ------------------------------------------------------
fetch_js.fetch()
mathjax_path = fetch_js.MATHJAX_JS
nb_ipywidgets_js = {  # in this order: RequireJS, where the manager's files are, the manager
    fetch_js.REQUIRE_JS: {},
    "widgets-config.js": {},
    fetch_js.WIDGETS_JS: {},
}

# --- API reference -------------------------------------------------------------------------------
autodoc_member_order = "bysource"
autodoc_typehints = "description"
autodoc_default_options = {"members": True, "show-inheritance": False}
napoleon_numpy_docstring = True
napoleon_google_docstring = True
napoleon_use_rtype = False

# --- HTML ----------------------------------------------------------------------------------------
html_theme = "sphinx_book_theme"
html_title = "ikteach: inverse kinematics, step by step"
html_static_path = ["_static"]
# _templates/static/webpack-macros.html: the theme's macros without its Font Awesome JavaScript (1.5 MB, half
# a text page's weight); the icons come from the Font Awesome web font its CSS already loads.
templates_path = ["_templates"]
html_css_files = ["ikteach.css"]
html_js_files = ["ikteach.js"]
REPOSITORY_URL = os.environ.get("IKTEACH_REPOSITORY_URL", "").rstrip("/")
REPOSITORY_BRANCH = os.environ.get("IKTEACH_REPOSITORY_BRANCH", "main")
JUPYTERLAB_URL = os.environ.get("IKTEACH_JUPYTERLAB_URL", "http://localhost:8888/lab/tree/")
LAUNCH_BUTTONS = {
    "notebook_interface": "jupyterlab",
    "binderhub_url": os.environ.get("IKTEACH_BINDERHUB_URL", "https://mybinder.org"),
    "colab_url": os.environ.get("IKTEACH_COLAB_URL", "https://colab.research.google.com"),
    "jupyterhub_url": os.environ.get("IKTEACH_JUPYTERHUB_URL", ""),
}
html_theme_options = {
    "show_toc_level": 2,
    "use_download_button": True,
    "use_fullscreen_button": False,
    "home_page_in_toc": True,
    # Launch links need the repository; the notebooks sit in notebooks/ at its root.
    "repository_url": REPOSITORY_URL,
    "repository_branch": REPOSITORY_BRANCH,
    "path_to_docs": "",
    "launch_buttons": LAUNCH_BUTTONS if REPOSITORY_URL else {},
}
html_favicon = "_static/favicon.svg"
# pydata-sphinx-theme logs a console error on a first visit without a default mode.
html_context = {"default_mode": "light"}


# --- the command-line reference, generated from ikteach.cli.build_parser() --------------------
def _subparsers(parser: argparse.ArgumentParser) -> list[tuple[str, argparse.ArgumentParser]]:
    out: list[tuple[str, argparse.ArgumentParser]] = []
    for action in parser._actions:  # argparse has no public accessor for the subcommands
        if isinstance(action, argparse._SubParsersAction):
            seen: set[int] = set()
            for name, sub in action.choices.items():
                if id(sub) not in seen:
                    seen.add(id(sub))
                    out.append((name, sub))
    return out


def write_cli_reference() -> Path:
    """Write ``_generated/cli.md`` from the parser's help text (a note if there is no CLI yet)."""
    out = DOCS / "_generated" / "cli.md"
    out.parent.mkdir(exist_ok=True)
    old_columns = os.environ.get("COLUMNS")
    os.environ["COLUMNS"] = "100"
    try:
        from ikteach.cli import build_parser

        parser = build_parser()
    except Exception as exc:  # the CLI is optional for the site: say so on the page
        text = (
            ":::{note}\nThe command-line reference could not be generated in this build "
            f"(`ikteach.cli.build_parser()`: {type(exc).__name__}: {exc}).\n:::\n"
        )
    else:
        parser.prog = "ikteach"
        parts = ["```text", "$ ikteach --help", parser.format_help().rstrip(), "```", ""]
        for name, sub in _subparsers(parser):
            sub.prog = f"ikteach {name}"
            buf = io.StringIO()
            with contextlib.redirect_stdout(buf):
                sub.print_help()
            parts += [f"## `ikteach {name}`", "", "```text", f"$ ikteach {name} --help",
                      buf.getvalue().rstrip(), "```", ""]
        text = "\n".join(parts)
    finally:
        if old_columns is None:
            os.environ.pop("COLUMNS", None)
        else:
            os.environ["COLUMNS"] = old_columns
    if not out.exists() or out.read_text() != text:
        out.write_text(text)
    return out


write_cli_reference()


def write_methods_table() -> Path:
    """Write ``_generated/methods.md``: the method registry as a table (``ikteach.ik.registry``)."""
    from ikteach.ik.registry import methods_table

    out = DOCS / "_generated" / "methods.md"
    out.parent.mkdir(exist_ok=True)
    text = methods_table()
    if not out.exists() or out.read_text() != text:
        out.write_text(text)
    return out


write_methods_table()

import course_pages  # noqa: E402

EXERCISES = course_pages.write_pages(DOCS / "_generated", NOTEBOOKS, teacher=TEACHER)


def _course_without_notebooks(app, docname: str, source: list[str]) -> None:
    """Before the first notebook exists, say so instead of an empty glob (a warning Sphinx 9 gives
    without a type, so ``suppress_warnings`` cannot silence it)."""
    if docname == "index" and not NOTEBOOKS:
        source[0] = source[0].replace(
            COURSE_TOCTREE, ":::{note}\nThis build has no course notebooks (`notebooks/` is empty).\n:::\n"
        )


_CDN_FONT_AWESOME = re.compile(r"<link[^>]*maxcdn\.bootstrapcdn\.com/font-awesome[^>]*>\s*")


def _no_cdn_links(app, pagename: str, templatename: str, context: dict, doctree) -> None:
    """matplotlib's ``to_jshtml()`` links Font Awesome 4 from a CDN for its buttons' icons; the
    theme's own Font Awesome already draws those icons, so the page needs no outside request."""
    body = context.get("body")
    if body and "maxcdn.bootstrapcdn.com" in body:
        context["body"] = _CDN_FONT_AWESOME.sub("", body)


TEACHER_TOCTREE = "```{toctree}\n:maxdepth: 1\n:caption: For teachers\n\nteacher/solutions\n```\n"


def _teacher_toctree(app, docname: str, source: list[str]) -> None:
    """The teachers' build lists the solutions page in the index (the students' has no such page)."""
    if docname == "index" and TEACHER:
        source[0] = source[0].replace("## Acknowledgement", TEACHER_TOCTREE + "\n## Acknowledgement")


def _jupyterlab_button(app, pagename: str, templatename: str, context: dict, doctree) -> None:
    """A launch link to the notebook in the student's own JupyterLab (``JUPYTERLAB_URL``), next to
    the theme's Binder/Colab/JupyterHub buttons (which need ``REPOSITORY_URL``)."""
    if not JUPYTERLAB_URL or not pagename.startswith("notebooks/") or "header_buttons" not in context:
        return
    button = {"type": "link", "text": "JupyterLab", "icon": "fas fa-laptop-code",
              "tooltip": "Open in your JupyterLab (ikteach course DIR, then jupyter lab in DIR)",
              "url": JUPYTERLAB_URL + pagename.removeprefix("notebooks/") + ".ipynb",
              "label": "launch-jupyterlab-button"}
    for group in context["header_buttons"]:
        if group.get("label") == "launch-buttons":
            group["buttons"].append(button)
            return
    context["header_buttons"].append({"type": "group", "tooltip": "Launch interactive content",
                                      "icon": "fas fa-rocket", "buttons": [button], "label": "launch-buttons"})


def _stamp_execution_mode(app, exception):
    """Write how this build ran the notebooks into ``<outdir>/.nb_execution_mode`` (``force``: each
    from a fresh kernel now): ``tests/test_notebooks.py`` reuses the executed copies only then."""
    if exception is None:
        (Path(app.outdir) / ".nb_execution_mode").write_text(str(app.config.nb_execution_mode))


def setup(app):
    app.connect("build-finished", _stamp_execution_mode)
    app.connect("source-read", _course_without_notebooks)
    app.connect("source-read", _teacher_toctree)
    app.connect("html-page-context", _jupyterlab_button, priority=502)
    app.connect("html-page-context", _no_cdn_links)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
