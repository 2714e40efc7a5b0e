"""Exercises of notebook 10 (common mistakes): a central-difference Jacobian check, angles in degrees."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from ._check import Check, Hint, array, call, close, verdict
from .catalogue import named

__all__ = ["check_central_difference", "check_update_degrees"]


def _f(q: np.ndarray) -> np.ndarray:
    """A smooth test map R³ → R² with a strong second derivative (so forward differences show)."""
    return np.array([np.sin(3 * q[0]) * q[1] + q[2] ** 3, np.exp(q[0]) - 2 * q[1] * q[2]])


def _jac(q: np.ndarray) -> np.ndarray:
    return np.array([[3 * np.cos(3 * q[0]) * q[1], np.sin(3 * q[0]), 3 * q[2] ** 2],
                     [np.exp(q[0]), -2 * q[2], -2 * q[1]]])


def _fd(f: Callable[[np.ndarray], np.ndarray], q: np.ndarray, h: float, kind: str) -> np.ndarray:
    cols = []
    for k in range(len(q)):
        u = np.zeros_like(q)
        u[k] = h
        if kind == "forward":
            cols.append((f(q + u) - f(q)) / h)
        elif kind == "over_h":
            cols.append((f(q + u) - f(q - u)) / h)
        else:
            cols.append((f(q + u) - f(q - u)) / (2 * h))
    return np.array(cols).T


def check_central_difference(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(f, q, h) → J``: ``J[:, k] = (f(q + h u_k) − f(q − h u_k)) / 2h``, shape ``(m, n)``."""

    def run() -> str:
        for q, h in [(np.array([0.3, -0.7, 0.5]), 1e-5), (np.array([1.1, 0.4, -0.9]), 0.05)]:
            q_in = q.copy()
            got = array(call(fn, _f, q_in, h), (2, 3), "the 2×3 matrix J, one column per entry of q")
            if not np.array_equal(q_in, q):
                raise Hint("your function changed q in place: copy it (q + h·u_k makes a new array)")
            want = _fd(_f, q, h, "central")
            if close(got, want, rtol=1e-8, atol=1e-10):
                continue
            if close(got, _fd(_f, q, h, "forward"), rtol=1e-8, atol=1e-10):
                raise Hint("that is the forward difference (f(q+h) − f(q))/h, whose error is O(h); "
                           "use (f(q+h u_k) − f(q−h u_k)) / 2h")
            if close(got, _fd(_f, q, h, "over_h"), rtol=1e-8, atol=1e-10):
                raise Hint("each column is twice too large: divide f(q+h u_k) − f(q−h u_k) by 2h, not h")
            if close(got, -want, rtol=1e-8, atol=1e-10):
                raise Hint("the sign is flipped: subtract f(q − h u_k) from f(q + h u_k)")
            raise Hint(f"at q = {q}, h = {h} your J differs from the central difference by "
                       f"{np.abs(got - want).max():.3g} (the exact derivative is {np.round(_jac(q), 4).tolist()})")
        return "central differences of a 3 → 2 map, with a small and a large h, q left untouched"

    return verdict("check_central_difference", run, quiet)


def check_update_degrees(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(theta_deg, dtheta_rad) → theta_deg'``: ``theta_deg + degrees(dtheta_rad)``."""

    def run() -> str:
        rng = np.random.default_rng(10)
        for n in (3, 5):
            th = rng.uniform(-90, 90, n)
            d = rng.uniform(-0.5, 0.5, n)
            got = array(call(fn, th.copy(), d.copy()), (n,), "the new angles in degrees, one per joint")
            want = th + np.degrees(d)
            if close(got, want):
                continue
            if close(got, th + d):
                raise Hint(named("degrees", "you added radians to degrees: convert the step first, "
                                 "np.degrees(dtheta_rad) (1 rad ≈ 57.3°)"))
            if close(got, th + np.radians(d)):
                raise Hint(named("degrees", "np.radians goes the other way: a step in radians becomes degrees "
                                 "with np.degrees"))
            if close(got, np.radians(th) + d):
                raise Hint("the result must stay in degrees (as in the AMC file), not be converted to radians")
            if close(got, np.degrees(d)):
                raise Hint("you returned only the step: add it to the current angles theta_deg")
            raise Hint(f"expected theta_deg + degrees(dtheta_rad) = {np.round(want, 3)}, got {np.round(got, 3)}")
        return "steps in radians added to angles in degrees"

    return verdict("check_update_degrees", run, quiet)
