"""Build ``ikteach/viz/static/reach_view.bundle.js`` from the view's sources and three.js (npm).

    python tools/build_view_js.py          # needs node + npm (registry only); writes the bundle

The bundle is one ES module (three.js's used parts, its OrbitControls, the solver ``ik.js`` and
the view's own modules: ``SOURCES``), minified by esbuild, with three.js's MIT licence kept in
``static/three.LICENSE``. Its first line names the versions and the SHA-256 of each source it was
built from; ``tests/test_widgets.py`` fails when a source changed and the bundle was not rebuilt.
Only the maintainer runs this: the package ships the built file, and no page ever loads three.js
from a CDN.
"""

from __future__ import annotations

import hashlib
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

STATIC = Path(__file__).resolve().parents[1] / "ikteach" / "viz" / "static"
SOURCE = STATIC / "reach_view.js"
#: every file of the bundle's own code (the entry first)
SOURCES = ("reach_view.js", "view_scene.js", "page_readout.js", "page_settings.js", "page_a11y.js", "ik.js")
BUNDLE = STATIC / "reach_view.bundle.js"
THREE, ESBUILD = "0.182.0", "0.25.0"


def source_digest() -> str:
    """``name sha256 …`` of every source, as the bundle's first line names them."""
    return "; ".join(f"{n} sha256 {hashlib.sha256((STATIC / n).read_bytes()).hexdigest()}" for n in SOURCES)


def main() -> int:
    npm = shutil.which("npm")
    if npm is None:
        print("tools/build_view_js.py: npm is not on PATH", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory(prefix="ikteach-view-") as tmp:
        subprocess.run([npm, "install", "--no-save", "--no-package-lock", "--no-audit", "--no-fund",
                        "--loglevel=error", "--prefix", tmp, f"three@{THREE}", f"esbuild@{ESBUILD}"], check=True)
        entry = Path(tmp) / "reach_view.js"
        for name in SOURCES:
            shutil.copy2(STATIC / name, Path(tmp) / name)
        banner = f"// ikteach reach view; three.js {THREE} (MIT, see three.LICENSE); {source_digest()}"
        subprocess.run([str(Path(tmp) / "node_modules" / ".bin" / "esbuild"), str(entry), "--bundle", "--format=esm",
                        "--minify", "--target=es2020", f"--banner:js={banner}", f"--outfile={BUNDLE}"],
                       check=True, cwd=tmp)
        shutil.copy2(Path(tmp) / "node_modules" / "three" / "LICENSE", STATIC / "three.LICENSE")
    print(f"{BUNDLE.relative_to(STATIC.parents[2])}: {BUNDLE.stat().st_size / 1024:.0f} KB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
