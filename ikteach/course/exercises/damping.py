"""Exercises of notebook 6 (singularities and damping): damped least squares and manipulability."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from ...ik.rules import dls, pinv
from ._check import Check, Hint, array, call, close, verdict

__all__ = ["check_dls", "check_manipulability"]


def wide_jacobian(seed: int, m: int = 3, n: int = 7) -> np.ndarray:
    return np.random.default_rng(seed).normal(size=(m, n))


def stretched_jacobian(eps: float = 1e-4) -> np.ndarray:
    """A 3 × 5 Jacobian with singular values (2, 0.7, ``eps``): a nearly stretched chain."""
    rng = np.random.default_rng(11)
    U, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    V, _ = np.linalg.qr(rng.normal(size=(5, 5)))
    J: np.ndarray = (U * np.array([2.0, 0.7, eps])) @ V[:3]
    return J


def check_dls(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(J, e, lam) → Δθ`` should be ``Jᵀ (J Jᵀ + λ² I)⁻¹ e`` (Wampler 1986; Buss 2004, eq. 11)."""

    def run() -> str:
        rng = np.random.default_rng(5)
        cases = [(wide_jacobian(1), rng.normal(size=3), 0.3), (wide_jacobian(2, 6, 9), rng.normal(size=6), 0.05),
                 (stretched_jacobian(), rng.normal(size=3), 0.1)]
        for J, e, lam in cases:
            m, n = J.shape
            raw = call(fn, J.copy(), e.copy(), lam)
            if raw is not None and np.shape(raw) == (m,) and m != n:
                raise Hint(f"your result has {m} entries (one per error row): multiply by Jᵀ to get {n} joint changes")
            got = array(raw, (n,), f"Δθ, one entry per column of the {m}×{n} J")
            want = dls(J, e, lam=lam)
            if close(got, want, rtol=1e-6):
                continue
            if close(got, J.T @ np.linalg.solve(J @ J.T + lam * np.eye(m), e), rtol=1e-6):
                raise Hint("you added λ·I; damped least squares adds λ²·I (λ is a length, λ² matches J Jᵀ)")
            if close(got, -want, rtol=1e-6):
                raise Hint("the sign is flipped: with e = t − x, Δθ must move the end point towards t")
            if close(got, pinv(J, e), rtol=1e-6):
                raise Hint("your Δθ does not depend on λ: that is the plain pseudoinverse; add λ² I inside the inverse")
            if close(got, J.T @ e):
                raise Hint("that is Jᵀ e (the transpose method): multiply by (J Jᵀ + λ² I)⁻¹ before Jᵀ")
            raise Hint(f"for a {m}×{n} J and λ = {lam} your Δθ differs from Jᵀ(JJᵀ+λ²I)⁻¹e by "
                       f"{np.linalg.norm(got - want):.3g} (check the order of the products)")
        return "Jᵀ(JJᵀ+λ²I)⁻¹e on three Jacobians, one of them nearly singular"

    return verdict("check_dls", run, quiet)


def check_manipulability(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(J) → w`` should be Yoshikawa's ``sqrt(det(J Jᵀ))`` for a wide ``J``."""

    def run() -> str:
        for J in [wide_jacobian(3), stretched_jacobian(1e-3), wide_jacobian(4, 2, 2), np.zeros((3, 4))]:
            got = float(array(call(fn, J.copy()), (), "one number w"))
            want = float(np.sqrt(max(np.linalg.det(J @ J.T), 0.0)))
            if abs(got - want) <= 1e-8 * max(1.0, want):
                continue
            d = float(np.linalg.det(J @ J.T))
            s = np.linalg.svd(J, compute_uv=False)
            if abs(got - d) <= 1e-8 * max(1.0, abs(d)):
                raise Hint("you returned det(J Jᵀ); manipulability is its square root")
            if J.shape[0] < J.shape[1] and abs(got) < 1e-8 and want > 1e-6:
                raise Hint("you got 0 for a full-rank wide J: det(Jᵀ J) is always 0 when J has more columns "
                           "than rows; use det(J Jᵀ)")
            if s[-1] > 0 and abs(got - s[0] / s[-1]) <= 1e-8 * s[0] / s[-1]:
                raise Hint("that is the condition number σ_max/σ_min; manipulability is the product of the σ_i")
            if abs(got - s.sum()) <= 1e-8 * max(1.0, s.sum()):
                raise Hint("you added the singular values; manipulability multiplies them")
            raise Hint(f"for a {J.shape[0]}×{J.shape[1]} J you returned {got:.6g}, "
                       f"expected sqrt(det(J Jᵀ)) = {want:.6g}")
        return "sqrt(det(J Jᵀ)) on four Jacobians (full rank, nearly singular, square, zero)"

    return verdict("check_manipulability", run, quiet)
