"""Sphinx configuration of the ikteach course site.

Build (from the repository root, no make)::

    python -m sphinx -W -b html docs docs/_build/html

The notebooks in ``notebooks/`` (reached through the ``docs/notebooks`` symlink) are executed from a
fresh kernel on every build (``nb_execution_mode = "force"``); a cell error fails the build. MathJax,
RequireJS and the widget manager are served from ``_static/vendor`` (``docs/fetch_js.py`` fetches
them from npm when missing), never from a CDN.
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

# --- the notebooks -----------------------------------------------------------------------------
NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9]*.ipynb"))
COURSE_TOCTREE = "```{toctree}\n:maxdepth: 1\n:caption: The course\n:glob:\n\nnotebooks/*\n```\n"

nb_execution_mode = "force"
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
# (MPLBACKEND=Agg, right for tests, would hide every figure of the site.)
os.environ["MPLBACKEND"] = "module://matplotlib_inline.backend_inline"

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
html_css_files = ["ikteach.css"]
html_js_files = ["ikteach.js"]
html_theme_options = {
    "show_toc_level": 2,
    "use_download_button": True,
    "use_fullscreen_button": False,
    "home_page_in_toc": True,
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


def setup(app):
    app.connect("source-read", _course_without_notebooks)
    app.connect("html-page-context", _no_cdn_links)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
