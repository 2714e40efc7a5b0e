"""Exercises of notebooks 1 and 2: the error vector, an ASF bone's rotation, the FK recursion.

Conventions (the site's conventions page): ``e = t − x``; for ``dof rx ry rz`` the AMC angles give
``M = Rz(γ) · Ry(β) · Rx(α)``; the world rotation is ``W_i = W_p · C_i · M_i · C_i⁻¹``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from ...model.rotation import Rx, Ry, Rz
from ._check import Check, Hint, array, call, close, verdict
from .catalogue import named

__all__ = ["check_error_vector", "check_local_rotation", "check_world_rotation"]


def _rot(rng: np.random.Generator) -> np.ndarray:
    a, b, c = rng.uniform(-1.2, 1.2, 3)
    return Rz(c) @ Ry(b) @ Rx(a)


def check_error_vector(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(x, t) → e``: the error vector ``e = t − x`` from the end point ``x`` to the target ``t``."""

    def run() -> str:
        rng = np.random.default_rng(1)
        for _ in range(3):
            x, t = rng.normal(size=3), rng.normal(size=3)
            raw = call(fn, x.copy(), t.copy())
            if np.ndim(raw) == 0 and raw is not None:
                raise Hint("you returned a single number (a distance?); return the vector e = t − x; "
                           "its length |e| is np.linalg.norm(e)")
            got = array(raw, (3,), "the 3-vector e = t − x")
            if close(got, x - t):
                raise Hint(named("error_sign", "the sign is flipped: you returned x − t; the error points "
                                 "from the end point to the target, e = t − x"))
            if close(got, (t - x) / np.linalg.norm(t - x)):
                raise Hint("you normalised e to length 1; keep its length (it says how far the target is)")
            if not close(got, t - x):
                raise Hint(f"for x = {np.round(x, 3)} and t = {np.round(t, 3)} expected t − x = "
                           f"{np.round(t - x, 3)}, got {np.round(got, 3)}")
        return "e = t − x on three random points"

    return verdict("check_error_vector", run, quiet)


def check_local_rotation(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(rx, ry, rz) → M`` (3 × 3) for an ASF bone with ``dof rx ry rz``, angles in radians:
    ``M = Rz(rz) · Ry(ry) · Rx(rx)``."""

    def run() -> str:
        rng = np.random.default_rng(2)
        for _ in range(3):
            a, b, c = rng.uniform(-1.3, 1.3, 3)
            want = Rz(c) @ Ry(b) @ Rx(a)
            got = array(call(fn, a, b, c), (3, 3), "the 3 × 3 rotation matrix M")
            if close(got, want):
                continue
            if close(got, Rx(a) @ Ry(b) @ Rz(c)):
                raise Hint("you multiplied in file order Rx·Ry·Rz; the ASF applies rx first, so it stands on "
                           "the right: M = Rz(rz)·Ry(ry)·Rx(rx)")
            if close(got, want.T):
                raise Hint("you returned the inverse (transpose) of M; M = Rz(rz)·Ry(ry)·Rx(rx)")
            d = np.radians
            if close(got, Rz(d(c)) @ Ry(d(b)) @ Rx(d(a))):
                raise Hint("the angles are already radians: do not convert them with np.radians again")
            if close(got, Rz(np.degrees(c)) @ Ry(np.degrees(b)) @ Rx(np.degrees(a))):
                raise Hint("you treated the radian angles as degrees (np.degrees?); use them as they are")
            if abs(abs(np.linalg.det(got)) - 1) > 1e-6:
                raise Hint(f"your matrix is not a rotation (det = {np.linalg.det(got):.3g}); "
                           "multiply the three matrices with @, not *")
            raise Hint(f"for (rx, ry, rz) = ({a:.3f}, {b:.3f}, {c:.3f}) your M differs from Rz·Ry·Rx by "
                       f"{np.abs(got - want).max():.3g}; check each elementary rotation's signs")
        return "M = Rz(rz)·Ry(ry)·Rx(rx) for three random angle triples"

    return verdict("check_local_rotation", run, quiet)


def check_world_rotation(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(W_p, C, M) → W``: the bone's world rotation ``W = W_p · C · M · C⁻¹``."""

    def run() -> str:
        rng = np.random.default_rng(3)
        for _ in range(3):
            Wp, C, M = _rot(rng), _rot(rng), _rot(rng)
            want = Wp @ C @ M @ C.T
            got = array(call(fn, Wp.copy(), C.copy(), M.copy()), (3, 3), "the 3 × 3 world rotation W")
            if close(got, want):
                continue
            if close(got, Wp @ C @ M):
                raise Hint("you forgot C⁻¹ on the right: W = W_p·C·M·C⁻¹ (C⁻¹ = C.T brings the vector into the "
                           "bone's axis frame, M rotates it there, C brings it back)")
            if close(got, Wp @ C.T @ M @ C):
                raise Hint("C and C⁻¹ are swapped: W = W_p·C·M·C⁻¹, not W_p·C⁻¹·M·C")
            if close(got, C @ M @ C.T @ Wp):
                raise Hint("the parent's rotation is on the wrong side: W = W_p·(C·M·C⁻¹), the parent first")
            if close(got, Wp @ M):
                raise Hint("you left out the axis rotation C: W = W_p·C·M·C⁻¹")
            raise Hint(f"your W differs from W_p·C·M·C⁻¹ by {np.abs(got - want).max():.3g}")
        return "W = W_p·C·M·C⁻¹ for three random rotations"

    return verdict("check_world_rotation", run, quiet)
