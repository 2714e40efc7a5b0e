"""Exercises of notebook 5: clamping the error (Buss 2004, §4) and a backtracking step choice."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from ._check import Check, Hint, array, call, close, verdict

__all__ = ["check_clamp_error", "check_backtracking"]


def check_clamp_error(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(e, d_max) → e'``: ``e`` shortened to length ``d_max`` when longer, else unchanged:
    ``e' = e · min(1, d_max / |e|)`` (the direction is kept)."""

    def run() -> str:
        rng = np.random.default_rng(7)
        for scale, d in [(5.0, 1.0), (0.2, 1.0), (3.0, 0.5)]:
            e = scale * rng.normal(size=3)
            want = e * min(1.0, d / float(np.linalg.norm(e)))
            got = array(call(fn, e.copy(), d), (3,), "the clamped 3-vector")
            if close(got, want):
                continue
            if close(got, np.clip(e, -d, d)):
                raise Hint("np.clip clamps each component separately and turns the vector; scale the whole "
                           "vector instead: e · d_max / |e| when |e| > d_max")
            if close(got, e * d / np.linalg.norm(e)):
                raise Hint(f"|e| = {np.linalg.norm(e):.3g} was already ≤ d_max = {d}: leave short errors unchanged "
                           "(min(1, d_max/|e|))")
            if close(got, e):
                raise Hint(f"|e| = {np.linalg.norm(e):.3g} > d_max = {d}, so e must be shortened to length d_max")
            raise Hint(f"expected e · min(1, d_max/|e|) = {np.round(want, 4)}, got {np.round(got, 4)}")
        return "long errors shortened to d_max (same direction), short ones unchanged"

    return verdict("check_clamp_error", run, quiet)


def _first_decrease(f: Callable[[float], float], s0: float) -> float:
    f0, s = f(0.0), s0
    while f(s) >= f0 and s > 1e-12:
        s /= 2
    return s


def check_backtracking(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(f, s0) → s``: the first of ``s0, s0/2, s0/4, …`` with ``f(s) < f(0)`` (the error after a
    step ``s`` is smaller than before it)."""

    def run() -> str:
        cases: list[tuple[Callable[[float], float], float]] = [
            (lambda s: abs(1 - s), 2.5), (lambda s: (s - 0.1) ** 2 + 0.5, 1.0), (lambda s: abs(1 - 0.9 * s), 0.75)]
        for f, s0 in cases:
            want = _first_decrease(f, s0)
            raw = call(fn, f, s0)
            if raw is None or np.ndim(raw) != 0:
                raise Hint("return the step s (one number)")
            s = float(raw)
            if close(s, want):
                continue
            if close(s, f(want)):
                raise Hint("you returned f(s), the error; return the step s itself")
            if close(s, s0):
                raise Hint(f"you returned s0 = {s0} without testing it: f({s0}) = {f(s0):.3g} is not below "
                           f"f(0) = {f(0.0):.3g}; halve s until it is")
            if f(s) >= f(0.0):
                raise Hint(f"your step s = {s:.4g} does not decrease the error "
                           f"(f(s) = {f(s):.3g} ≥ f(0) = {f(0.0):.3g})")
            if s < want:
                raise Hint(f"you halved too often: s = {want:.4g} already decreases the error; stop at the first "
                           "step that does")
            raise Hint(f"expected s = {want:.4g} (the first of s0, s0/2, … with f(s) < f(0)), got {s:.4g}")
        return "the first decreasing step of s0, s0/2, s0/4, … on three error curves"

    return verdict("check_backtracking", run, quiet)
