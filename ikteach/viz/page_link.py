"""The kernel's side of a view that solves in the page: which solves the page can do, and the
requests it sends.

The page runs ``static/ik.js`` — the course's solver in JavaScript, pinned to
:func:`ikteach.solve` (same reason, iterations, pose to 1e-9 rad) — on the chain model of
:func:`ikteach.page_model`. It solves a panel whose rule ik.js has; a rule only Python has (a
Python function as ``method``, your own ``jacobian=`` or ``secondary=``, a line search) is solved by
the kernel, and the panel says why (:func:`why_kernel`).

With a kernel, every page solve is sent as a request carrying its whole input, so that the
kernel's :func:`ikteach.solve` of it is the same problem and the two poses can be compared::

    {"type": "solve", "seq": n, "gen": g, "t": [x, y, z], "theta0": [θ_0 … θ_{n-1}],
     "settings": {"method", "step", "lam", "tol", "max_iter", "limits", "warm_start"},
     "max_iter": m}

:func:`parse_request` checks one (a :class:`~ikteach.errors.ParameterError` or
:class:`~ikteach.errors.TargetError` with the message the panel shows).
"""

from __future__ import annotations

import functools
import math
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..errors import ParameterError, TargetError

__all__ = ["PAGE_OPTIONS", "SolveRequest", "page_methods", "parse_request", "why_kernel"]

#: keyword arguments of :func:`ikteach.solve` that ik.js takes as well (numbers, not functions)
PAGE_OPTIONS = frozenset({"clamp_error", "clamp_angle", "stall_tol", "patience", "window", "progress_tol",
                          "line_search", "armijo", "shrink", "min_step", "pinv_tol", "gamma_max", "wbar"})


@functools.cache
def page_methods() -> tuple[str, ...]:
    """The methods ik.js can run: the names of its ``RULES`` table and of its ``JACOBIAN_FREE``
    list (``ccd``, ``fabrik``; read from the file the package ships, the one the page runs)."""
    from .skeleton_view import view_asset

    try:
        text = view_asset("ik.js")
    except (FileNotFoundError, OSError):
        return ()
    m = re.search(r"export const RULES = \{(.*?)\n\};", text, re.S)
    rules = re.findall(r"^\s+(\w+): \{\s*fn:", m.group(1), re.M) if m else []
    free = re.search(r"const JACOBIAN_FREE = \[(.*?)\];", text)
    own = re.findall(r'"(\w+)"', free.group(1)) if free else []
    return (*rules, *own)


def why_kernel(method: str | Callable[..., Any], solve_kw: Mapping[str, object]) -> str:
    """Empty when the page can solve with ``method`` and ``solve_kw``; else why the kernel must."""
    if callable(method):
        name = getattr(method, "__name__", type(method).__name__)
        return f"the method {name} is a Python function, so the kernel solves each move"
    if method not in page_methods():
        return f"the page has no rule {method!r} (ik.js), so the kernel solves each move"
    for key, value in solve_kw.items():
        if key not in PAGE_OPTIONS or callable(value):
            return f"{key}= is an option only Python has, so the kernel solves each move"
    return ""


@dataclass(frozen=True)
class SolveRequest:
    """One page solve to repeat in the kernel: target ``t`` (length units), start pose ``theta0``
    (radians, every DOF), ``settings`` (the panel's controls as the page read them), ``max_iter``."""

    seq: int
    gen: int
    t: NDArray[np.float64]
    theta0: NDArray[np.float64]
    settings: dict[str, Any]
    max_iter: int


def _number(v: object, what: str) -> float:
    if isinstance(v, bool) or not isinstance(v, int | float):
        raise ParameterError(f"the page's request has a bad {what}: {v!r}")
    return float(v)


def parse_request(content: Mapping[str, Any], n_dof: int) -> SolveRequest:
    """A ``{"type": "solve", …}`` message as a :class:`SolveRequest` (checked)."""
    try:
        seq, gen = int(content.get("seq", 0)), int(content.get("gen", -1))
    except (TypeError, ValueError):
        raise ParameterError(f"the page's request has a bad number: {content.get('seq')!r}") from None
    t, th = content.get("t"), content.get("theta0")
    if not isinstance(t, list | tuple) or len(t) != 3:
        raise TargetError(f"the target must be three numbers, got {t!r}; keeping the last good pose")
    target = np.array([_number(v, "target") for v in t])
    if not np.all(np.isfinite(target)):
        raise TargetError("the target must be finite numbers; keeping the last good pose")
    if not isinstance(th, list | tuple) or len(th) != n_dof:
        raise ParameterError(f"the page's start pose has {len(th) if isinstance(th, list | tuple) else 0} "
                             f"angles, the skeleton {n_dof}")
    theta0 = np.array([_number(v, "start pose") for v in th])
    if not np.all(np.isfinite(theta0)):
        raise ParameterError("the page's start pose is not finite")
    s = content.get("settings")
    if not isinstance(s, Mapping):
        raise ParameterError("the page's request has no settings")
    m = content.get("max_iter", s.get("max_iter"))
    max_iter = int(_number(m, "max_iter"))
    if not math.isfinite(max_iter) or max_iter < 1:
        raise ParameterError(f"the page's request has a bad max_iter: {m!r}")
    return SolveRequest(seq, gen, target, theta0, dict(s), max_iter)
