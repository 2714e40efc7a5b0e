"""Run Voilà with the XSRF check on for every request but the tab-close kernel shutdown.

``python -m ikteach.voila_launch NOTEBOOK [voila options]`` is ``voila NOTEBOOK …`` (what
:func:`ikteach.app.voila_command` starts) with one change: the handler of
``POST /voila/api/shutdown/<kernel id>`` does not check the XSRF token. Voilà's page sends that
request with ``navigator.sendBeacon`` from its ``beforeunload`` handler, putting the ``_xsrf``
cookie's value into the form — and the page has no such cookie, so with the check on the request
is refused and the closed tab's kernel keeps running. Everything else (the kernels, contents and
sessions APIs, every other ``POST``/``PUT``/``DELETE``) keeps the check. What the exemption allows
another site's page: shutting down a kernel whose random id it already knows.
"""

from __future__ import annotations

import sys


def _no_xsrf_check(self: object) -> None:
    """The one handler's ``check_xsrf_cookie``: accept (see the module docstring)."""


def accept_tab_close() -> None:
    """Exempt Voilà's kernel-shutdown handler (and only it) from the XSRF check."""
    from voila.shutdown_kernel_handler import VoilaShutdownKernelHandler  # type: ignore[import-untyped]

    VoilaShutdownKernelHandler.check_xsrf_cookie = _no_xsrf_check


def main(argv: list[str] | None = None) -> None:
    """``voila`` with :func:`accept_tab_close` applied."""
    accept_tab_close()
    from voila.app import main as voila_main  # type: ignore[import-untyped]

    sys.argv = ["voila", *(sys.argv[1:] if argv is None else argv)]
    voila_main()


if __name__ == "__main__":
    main()
