"""The flags every headless Chromium of the browser tests and the benchmarks is started with (one
list, read by ``tests/browser/conftest.py``, ``benchmarks/bench_view.py`` and
``benchmarks/bench_class.py``)."""

from __future__ import annotations

#: headless Chromium opens every browser context's page in a window of its own and builds each
#: window's omnibox popup as a WebUI page (chrome://omnibox-popup.top-chrome) in a renderer of its
#: own: measured 0.3-0.6 CPU-s a window on this machine (Chromium 156), more than the reach page's
#: own renderer (0.3 s), for a popup no test and no visitor opens here. A class's tabs in one
#: browser share one window, a class of laptops has one each. ``bench_class.py --omnibox`` keeps it.
NO_OMNIBOX_POPUP = "--disable-features=WebUIOmniboxPopup,WebUIOmniboxAimPopup,WebUIOmniboxFullPopup"

#: the flags without that one (no GPU, no network chatter of the browser's own, no sandbox: root)
BASE_ARGS = [
    "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--disable-dev-shm-usage",
]
CHROMIUM_ARGS = [*BASE_ARGS, NO_OMNIBOX_POPUP]
