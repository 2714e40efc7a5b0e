"""A reach panel saved as a static HTML page, the way the docs site saves notebook 07's: the widget
state in the page, rendered by the widget manager the site serves (``docs/_static/vendor``, fetched
by ``docs/fetch_js.py``), the view's bundle imported from ``vendor/ikteach/`` — no kernel.

:func:`write_page` builds such a page from a panel made in this process (quick: no docs build), so
the tests can drive the page's own solver on panels a notebook does not show (bad input, a Python
rule). ``IKTEACH_VIEW_ESM=site`` must be set before the panel is made (:func:`site_panel`).
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[2]
STATIC = REPO / "docs" / "_static"

PAGE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{title}</title>
<meta name="viewport" content="width=device-width, initial-scale=1">
<script src="_static/vendor/require.js"></script>
<script src="_static/widgets-config.js"></script>
<script src="_static/vendor/html-manager/embed-amd.js"></script>
</head><body><main><h1>{title}</h1>
<script type="application/vnd.jupyter.widget-state+json">{state}</script>
<script type="application/vnd.jupyter.widget-view+json">{view}</script>
</main></body></html>
"""


def site_panel(*args: Any, **kw: Any) -> Any:
    """``ikteach.ReachPanel(*args, **kw)`` whose view imports the bundle a site serves."""
    old = os.environ.get("IKTEACH_VIEW_ESM")
    os.environ["IKTEACH_VIEW_ESM"] = "site"
    try:
        import ikteach.viz.skeleton_view as sv

        sv.SkeletonView._esm.default_value = sv.view_esm()  # (the class was made before the variable)
        import ikteach

        return ikteach.ReachPanel(*args, **kw)
    finally:
        if old is None:
            os.environ.pop("IKTEACH_VIEW_ESM", None)
        else:
            os.environ["IKTEACH_VIEW_ESM"] = old
        import ikteach.viz.skeleton_view as sv

        sv.SkeletonView._esm.default_value = sv.view_esm()


def write_page(panel: Any, folder: Path, title: str = "reach panel") -> Path:
    """``folder/index.html``: ``panel`` saved as a static page, with the site's ``_static`` files."""
    import sys

    from ipywidgets.embed import embed_data

    sys.path.insert(0, str(REPO / "docs"))
    import fetch_js

    fetch_js.fetch()
    data = embed_data(views=[panel.widget], drop_defaults=False)
    folder.mkdir(parents=True, exist_ok=True)
    dst = folder / "_static"
    if not dst.exists():
        dst.mkdir()
        for name in ("widgets-config.js",):
            shutil.copy2(STATIC / name, dst / name)
        (dst / "vendor").symlink_to(STATIC / "vendor", target_is_directory=True)
    html = PAGE.format(title=title, state=json.dumps(data["manager_state"]).replace("</", "<\\/"),
                       view=json.dumps(data["view_specs"][0]))
    path = folder / "index.html"
    path.write_text(html)
    return path
