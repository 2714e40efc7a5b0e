"""Fetch the JavaScript the static site serves itself: MathJax, RequireJS, the widget manager (and
copy the reach view's bundle from the ikteach package).

The site must not depend on a CDN (the course is read offline, in classrooms behind firewalls and
in CI), so the three packages come from the npm registry once, with ``npm``, and only the files the
pages load are copied into ``docs/_static/vendor/`` (git-ignored; Sphinx copies it into the site).

Run it by hand (``python docs/fetch_js.py``) or let ``docs/conf.py`` run it when the folder is
missing. ``--force`` fetches again.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
VENDOR = HERE / "_static" / "vendor"
STAMP = VENDOR / "versions.json"

#: npm package -> exact version (pinned: the site is tested against these).
PACKAGES = {
    "mathjax": "3.2.2",
    "requirejs": "2.3.8",
    "@jupyter-widgets/html-manager": "1.0.15",
}

#: What the pages load, relative to ``_static/``; conf.py points at these.
MATHJAX_JS = "vendor/mathjax/tex-mml-chtml.js"
REQUIRE_JS = "vendor/require.js"
WIDGETS_JS = "vendor/html-manager/embed-amd.js"


def is_complete() -> bool:
    if not STAMP.is_file():
        return False
    try:
        if json.loads(STAMP.read_text()) != PACKAGES:
            return False
    except ValueError:
        return False
    return all((HERE / "_static" / p).is_file() for p in (MATHJAX_JS, REQUIRE_JS, WIDGETS_JS))


def copy_anywidget() -> None:
    """anywidget's AMD module (from the installed Python package: the same version the kernel
    speaks) next to the widget manager, for the reach panel's saved view (``vendor/anywidget/``)."""
    import importlib.resources

    src = importlib.resources.files("anywidget") / "nbextension" / "index.js"
    dst = VENDOR / "anywidget" / "index.js"
    dst.parent.mkdir(parents=True, exist_ok=True)
    data = src.read_bytes()
    if not dst.is_file() or dst.read_bytes() != data:
        dst.write_bytes(data)
    lic = importlib.resources.files("anywidget").parent / f"anywidget-{_version('anywidget')}.dist-info" / "licenses"
    for f in (lic.iterdir() if lic.is_dir() else []):
        shutil.copy2(f, dst.parent / f.name)


def copy_view() -> None:
    """The reach view's bundle (three.js and ik.js in one ES module, from the ikteach package) at
    ``vendor/ikteach/``: the saved widget state of a page only imports it from there (the kernels
    of the build run with ``IKTEACH_VIEW_ESM=site``), so the site serves it once, not in every page."""
    import importlib.resources

    static = importlib.resources.files("ikteach.viz") / "static"
    dst = VENDOR / "ikteach"
    dst.mkdir(parents=True, exist_ok=True)
    for name in ("reach_view.bundle.js", "three.LICENSE"):
        data = (static / name).read_bytes()
        if not (dst / name).is_file() or (dst / name).read_bytes() != data:
            (dst / name).write_bytes(data)


def _version(name: str) -> str:
    from importlib.metadata import version

    return version(name)


def fetch(force: bool = False) -> None:
    if is_complete() and not force:
        copy_anywidget()
        copy_view()
        return
    npm = shutil.which("npm")
    if npm is None:
        raise SystemExit(
            "docs/fetch_js.py: `npm` is not on PATH; install Node.js (Debian: apt-get install npm) "
            "or put the files listed in docs/fetch_js.py into docs/_static/vendor/ by hand"
        )
    with tempfile.TemporaryDirectory(prefix="ikteach-npm-") as tmp:
        specs = [f"{name}@{version}" for name, version in PACKAGES.items()]
        cmd = [npm, "install", "--no-save", "--no-package-lock", "--no-audit", "--no-fund",
               "--ignore-scripts", "--loglevel=error", "--prefix", tmp, *specs]
        print("docs/fetch_js.py:", " ".join(cmd[1:3]), *specs, flush=True)
        subprocess.run(cmd, check=True, stdin=subprocess.DEVNULL)
        nm = Path(tmp) / "node_modules"
        if VENDOR.exists():
            shutil.rmtree(VENDOR)
        VENDOR.mkdir(parents=True)
        # MathJax 3: the combined component plus what it loads lazily (fonts, a11y, menu, sre).
        shutil.copytree(nm / "mathjax" / "es5", VENDOR / "mathjax")
        shutil.copy2(nm / "mathjax" / "LICENSE", VENDOR / "mathjax" / "LICENSE")
        shutil.copy2(nm / "requirejs" / "require.js", VENDOR / "require.js")
        # The AMD build of the widget manager and the icon fonts it references; not the source maps.
        shutil.copytree(nm / "@jupyter-widgets" / "html-manager" / "dist", VENDOR / "html-manager",
                        ignore=shutil.ignore_patterns("*.map", "embed.js", "embed.js.LICENSE.txt"))
        STAMP.write_text(json.dumps(PACKAGES, indent=1) + "\n")
    if not is_complete():
        raise SystemExit(f"docs/fetch_js.py: {VENDOR} is incomplete after npm install")
    copy_anywidget()
    copy_view()


if __name__ == "__main__":
    fetch(force="--force" in sys.argv[1:])
    versions = ", ".join(f"{k}@{v}" for k, v in PACKAGES.items())
    print(f"docs/fetch_js.py: {VENDOR.relative_to(HERE.parent)} ready ({versions})")
