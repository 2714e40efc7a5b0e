"""Exercises of notebook 3: the Jacobian of a planar 2-link arm, Euler-angle axes, one column.

Conventions (the site's conventions page): ``∂e/∂θ_k = a_k × (e − p_i)``; for ``M = Rz(γ) Ry(β) Rx(α)`` acting in
``G = W_p · C``: ``a_z = G e_z``, ``a_y = G Rz(γ) e_y``, ``a_x = G Rz(γ) Ry(β) e_x``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NoReturn

import numpy as np

from ...model.rotation import Rx, Ry, Rz
from ._check import Check, Hint, array, call, close, verdict
from .catalogue import named

__all__ = ["check_planar_jacobian", "check_euler_axes", "check_jacobian_column"]


def _planar(t1: float, t2: float, l1: float, l2: float) -> np.ndarray:
    s1, c1, s12, c12 = np.sin(t1), np.cos(t1), np.sin(t1 + t2), np.cos(t1 + t2)
    return np.array([[-l1 * s1 - l2 * s12, -l2 * s12], [l1 * c1 + l2 * c12, l2 * c12]])


_PLANAR_ENTRIES = (("∂x/∂θ1", "−l1 sin θ1 − l2 sin(θ1+θ2)"), ("∂x/∂θ2", "−l2 sin(θ1+θ2)"),
                   ("∂y/∂θ1", "l1 cos θ1 + l2 cos(θ1+θ2)"), ("∂y/∂θ2", "l2 cos(θ1+θ2)"))


def _planar_reason(got: np.ndarray, want: np.ndarray, t1: float, t2: float, l1: float, l2: float) -> NoReturn:
    """Why a 2 × 2 answer is wrong: the pattern of the mistake, else each wrong entry and its formula."""
    if close(got, _planar(np.radians(t1), np.radians(t2), l1, l2)):
        raise Hint("you converted the angles with np.radians: θ1 and θ2 are already in radians")
    if close(np.abs(got), np.abs(want)):
        raise Hint("the numbers are right but some signs are not: d/dθ cos θ = −sin θ (so the x row is "
                   "negative sines), d/dθ sin θ = +cos θ (the y row is positive cosines)")
    if close(got[::-1], want) or close(got[::-1], -want):
        raise Hint("the rows are swapped: row 1 is x (the cos terms' derivatives, −sin), row 2 is y (+cos)")
    wrong = [(name, formula, w, g) for (name, formula), w, g in
             zip(_PLANAR_ENTRIES, want.ravel(), got.ravel(), strict=True) if not close(g, w)]
    listed = "; ".join(f"{name} = {formula} = {w:.4g}, yours {g:.4g}" for name, formula, w, g in wrong)
    raise Hint(f"at θ = ({t1}, {t2}) rad, l = ({l1}, {l2}) {len(wrong)} of the 4 entries are wrong: {listed} "
               "(differentiate x = l1 cos θ1 + l2 cos(θ1+θ2) and y = l1 sin θ1 + l2 sin(θ1+θ2); "
               "the chain rule gives d(θ1+θ2)/dθ1 = d(θ1+θ2)/dθ2 = 1)")


def check_planar_jacobian(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(theta1, theta2, l1, l2) → J`` (2 × 2): ``∂(x, y)/∂(θ1, θ2)`` of the end point
    ``x = l1 cos θ1 + l2 cos(θ1+θ2)``, ``y = l1 sin θ1 + l2 sin(θ1+θ2)``."""

    def run() -> str:
        for t1, t2, l1, l2 in [(0.3, 0.9, 1.0, 0.7), (-1.1, 0.4, 0.5, 1.3), (2.0, -0.6, 1.2, 0.9)]:
            want = _planar(t1, t2, l1, l2)
            got = array(call(fn, t1, t2, l1, l2), (2, 2), "the 2 × 2 matrix [[∂x/∂θ1, ∂x/∂θ2], [∂y/∂θ1, ∂y/∂θ2]]")
            if close(got, want):
                continue
            if close(got, want.T):
                raise Hint("rows and columns are swapped: row = coordinate (x, y), column = angle (θ1, θ2)")
            if close(got, -want):
                raise Hint("every sign is flipped: d/dθ cos θ = −sin θ and d/dθ sin θ = +cos θ")
            if close(got[:, 0], want[:, 0]) and not close(got[:, 1], want[:, 1]):
                if close(got[:, 1], [-l2 * np.sin(t2), l2 * np.cos(t2)]):
                    raise Hint("column 2 uses θ2 alone; the second link points at angle θ1 + θ2, so "
                               "∂x/∂θ2 = −l2 sin(θ1+θ2)")
                raise Hint("column 1 is right, column 2 (∂/∂θ2) is not: only the second link moves when θ2 changes")
            if close(got[:, 1], want[:, 1]):
                if close(got[:, 0], [-l1 * np.sin(t1), l1 * np.cos(t1)]):
                    raise Hint("column 1 forgets the second link: turning θ1 swings both links, "
                               "∂x/∂θ1 = −l1 sin θ1 − l2 sin(θ1+θ2)")
                raise Hint("column 2 is right, column 1 (∂/∂θ1) is not: θ1 moves both links")
            _planar_reason(got, want, t1, t2, l1, l2)
        return "∂(x, y)/∂(θ1, θ2) at three poses and link lengths"

    return verdict("check_planar_jacobian", run, quiet)


def _axis_candidates(G: np.ndarray, gba: tuple[float, float, float]) -> dict[str, list[tuple[np.ndarray, str]]]:
    """Typical wrong formulas for each axis, with the reason each is wrong."""
    g, b, a = gba
    E = np.eye(3)
    d = np.degrees
    late = "Rz(γ) is applied last (leftmost), so it turns the axes of the angles applied before it"
    return {
        "a_y": [(G @ Rz(g).T @ E[1], "you used Rz(γ)ᵀ (the inverse): a_y = G·Rz(γ)·e_y"),
                (G @ Rz(a) @ E[1], "you turned e_y by α: the rotation outside Ry in M = Rz(γ)·Ry(β)·Rx(α) "
                                   "is Rz(γ); a_y = G·Rz(γ)·e_y"),
                (G @ Rz(d(g)) @ E[1], "the angles are in radians: do not convert them (np.degrees?)")],
        "a_x": [(G @ Ry(b) @ Rz(g) @ E[0], "the two outer rotations are in the wrong order: "
                                             "a_x = G·Rz(γ)·Ry(β)·e_x (Rz leftmost, as in M)"),
                (G @ Rz(g) @ E[0], f"you left out Ry(β): {late}, and Ry(β) too turns the axis of rx; "
                                   "a_x = G·Rz(γ)·Ry(β)·e_x"),
                (G @ Ry(b) @ E[0], f"you left out Rz(γ): {late}; a_x = G·Rz(γ)·Ry(β)·e_x"),
                (G @ Rz(d(g)) @ Ry(d(b)) @ E[0], "the angles are in radians: do not convert them (np.degrees?)")],
    }


def _axis_reason(nm: str, got: np.ndarray, want: np.ndarray, G: np.ndarray,
                 gba: tuple[float, float, float]) -> NoReturn:
    """Why one Euler axis is wrong: a recognised mistake, else the rule and how far off it is."""
    for cand, why in _axis_candidates(G, gba).get(nm, []):
        if close(got, cand):
            raise Hint(f"your {nm} is wrong: {why}")
    angle = np.degrees(np.arccos(np.clip(np.dot(got, want) / max(np.linalg.norm(got), 1e-300)
                                         / np.linalg.norm(want), -1, 1)))
    raise Hint(f"your {nm} is {angle:.1f}° away from the axis: each angle turns about its unit vector moved by G "
               f"and by the rotations applied after it (left of it in M = Rz(γ)·Ry(β)·Rx(α)): "
               f"a_z = G·e_z, a_y = G·Rz(γ)·e_y, a_x = G·Rz(γ)·Ry(β)·e_x")


def check_euler_axes(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(G, gamma, beta, alpha) → (a_x, a_y, a_z)``: the world axes of the three Euler angles of
    ``M = Rz(γ) · Ry(β) · Rx(α)`` acting in the frame ``G = W_p · C``."""

    def run() -> str:
        rng = np.random.default_rng(4)
        for _ in range(3):
            a, b, c = rng.uniform(-1.2, 1.2, 3)
            g = rng.uniform(-1, 1, 3)
            G = Rz(g[2]) @ Ry(g[1]) @ Rx(g[0])
            R = G @ Rz(c) @ Ry(b) @ Rx(a)
            want = [G[:, 2], G @ Rz(c)[:, 1], G @ Rz(c) @ Ry(b)[:, 0]]  # a_z, a_y, a_x
            raw = call(fn, G.copy(), c, b, a)
            try:
                got_t = tuple(raw)
            except TypeError:
                raise Hint("return three vectors (a_x, a_y, a_z), e.g. as a tuple") from None
            if len(got_t) != 3:
                raise Hint(f"return three vectors (a_x, a_y, a_z); got {len(got_t)} items")
            ax, ay, az = (array(v, (3,), "a 3-vector") for v in got_t)
            names = {"a_x": (ax, want[2], 0), "a_y": (ay, want[1], 1), "a_z": (az, want[0], 2)}
            for nm, (gv, wv, k) in names.items():
                if close(gv, wv):
                    continue
                if close(gv, R[:, k]):
                    raise Hint(f"your {nm} is column {k + 1} of the rotation matrix R = G·M, not the Euler "
                               f"axis: R·e_{nm[-1]} also applies the rotations that act before "
                               f"r{nm[-1]} (right of it in M = Rz(γ)·Ry(β)·Rx(α)), and those do not move "
                               f"its axis; an axis carries only the rotations left of it: a_z = G·e_z, "
                               f"a_y = G·Rz(γ)·e_y, a_x = G·Rz(γ)·Ry(β)·e_x")
                if close(gv, G[:, k]):
                    raise Hint(f"your {nm} is G·e_{nm[-1]}: right for a_z only; the outer rotations turn the "
                               f"inner axes (a_y = G·Rz(γ)·e_y, a_x = G·Rz(γ)·Ry(β)·e_x)")
                if close(gv, -wv):
                    raise Hint(f"your {nm} points the wrong way (sign flipped)")
                _axis_reason(nm, gv, wv, G, (c, b, a))
        return "a_x, a_y, a_z for three random frames G and angle triples"

    return verdict("check_euler_axes", run, quiet)


def check_jacobian_column(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(a, p, e) → ∂e/∂θ``: the column of a rotation about the unit axis ``a`` through the pivot
    ``p`` for the end point ``e``: ``a × (e − p)`` (``ω × r``)."""

    def run() -> str:
        rng = np.random.default_rng(6)
        for _ in range(3):
            a = rng.normal(size=3)
            a /= np.linalg.norm(a)
            p, e = rng.normal(size=3), rng.normal(size=3)
            want = np.cross(a, e - p)
            got = array(call(fn, a.copy(), p.copy(), e.copy()), (3,), "the 3-vector a × (e − p)")
            if close(got, want):
                continue
            if close(got, -want):
                raise Hint(named("reversed_cross", "the sign is flipped: either (e − p) × a or a × (p − e); the "
                                 "velocity of e is ω × r with r = e − p pointing from the pivot to the end point"))
            if close(got, np.cross(a, e)):
                raise Hint("the lever arm must start at the pivot: a × (e − p), not a × e")
            if close(got, a * np.dot(a, e - p)):
                raise Hint("that is the projection onto the axis; the column is the cross product a × (e − p)")
            raise Hint(f"expected a × (e − p) = {np.round(want, 4)}, got {np.round(got, 4)}")
        return "a × (e − p) on three random axes, pivots and end points"

    return verdict("check_jacobian_column", run, quiet)
