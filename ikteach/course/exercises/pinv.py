"""Exercises of notebook 4: the SVD pseudoinverse with a tolerance, and the right pseudoinverse.

``J⁺ = V Σ⁺ Uᵀ`` (thin SVD ``J = U Σ Vᵀ``; ``Σ⁺`` inverts ``σ_i > tol`` and zeroes the rest) and,
for a wide ``J`` of full row rank, ``J⁺ = Jᵀ (J Jᵀ)⁻¹``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from ...ik.rules import pinv_matrix
from ._check import Check, Hint, array, call, close, verdict

__all__ = ["check_pinv", "check_right_pinv"]


def _with_singular(sv: list[float], m: int, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    U, _ = np.linalg.qr(rng.normal(size=(m, m)))
    V, _ = np.linalg.qr(rng.normal(size=(n, n)))
    return (U * np.asarray(sv)) @ V[:m]


def check_pinv(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(J, tol) → J⁺`` (``n × m``): ``V Σ⁺ Uᵀ`` with singular values ``≤ tol`` zeroed."""

    def run() -> str:
        cases = [(_with_singular([3.0, 1.5, 0.4], 3, 7, 1), 1e-6), (_with_singular([2.0, 1e-8, 0.7], 3, 5, 2), 1e-6),
                 (_with_singular([2.0, 0.05, 1.0], 3, 6, 3), 0.1)]
        for J, tol in cases:
            m, n = J.shape
            U, s, Vt = np.linalg.svd(J, full_matrices=False)
            want = pinv_matrix(J, tol)
            got = array(call(fn, J.copy(), tol), (n, m), f"the {n} × {m} pseudoinverse J⁺")
            if close(got, want):
                continue
            sinv = np.where(s > tol, 1 / np.where(s > tol, s, 1), 0.0)
            if close(got, Vt.T @ np.diag(sinv) @ U):
                raise Hint("you forgot the transpose: V Σ⁺ U; the pseudoinverse is V Σ⁺ Uᵀ (U.T)")
            if close(got, Vt.T @ np.diag(1 / s) @ U.T, rtol=1e-6):
                raise Hint(f"you inverted every singular value, even σ = {s.min():.2g} ≤ tol = {tol:g}; "
                           "set 1/σ to 0 for σ ≤ tol")
            if close(got, Vt.T @ np.diag(s) @ U.T):
                raise Hint("Σ⁺ holds 1/σ_i, not σ_i")
            if close(got, Vt.T @ np.diag(np.where(s > tol, s, 0.0)) @ U.T):
                raise Hint("you applied the tolerance but kept σ_i; Σ⁺ holds 1/σ_i")
            raise Hint(f"your J⁺ differs from V Σ⁺ Uᵀ by {np.abs(got - want).max():.3g} "
                       f"for a {m}×{n} J with singular values {np.round(s, 3).tolist()} and tol {tol:g}")
        return "V Σ⁺ Uᵀ on three wide Jacobians, one with a singular value below tol"

    return verdict("check_pinv", run, quiet)


def check_right_pinv(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(J) → Jᵀ (J Jᵀ)⁻¹`` (``n × m``) for a wide ``J`` of full row rank."""

    def run() -> str:
        for seed, (m, n) in enumerate([(3, 7), (3, 19), (2, 4)]):
            J = _with_singular(list(np.linspace(2.0, 0.5, m)), m, n, 10 + seed)
            want = J.T @ np.linalg.inv(J @ J.T)
            try:
                raw = fn(J.copy())
            except np.linalg.LinAlgError:
                raise Hint("numpy says the matrix you inverted is singular: for a wide J, JᵀJ is n × n of rank m < n; "
                           "invert the small m × m matrix J Jᵀ instead: Jᵀ (J Jᵀ)⁻¹") from None
            except Exception:
                raw = call(fn, J.copy())
            if raw is not None and np.shape(raw) == (n, n):
                raise Hint("you returned an n × n matrix (JᵀJ?); the right pseudoinverse Jᵀ (J Jᵀ)⁻¹ is n × m")
            try:
                got = array(raw, (n, m), f"the {n} × {m} matrix Jᵀ (J Jᵀ)⁻¹")
            except Hint as h:
                if "NaN" in str(h):
                    raise Hint("your result has NaN or inf: (JᵀJ)⁻¹Jᵀ is for tall J; for a wide J, JᵀJ is singular. "
                               "Use Jᵀ (J Jᵀ)⁻¹") from None
                raise
            if close(got, want, rtol=1e-6, atol=1e-8):
                continue
            if np.linalg.norm(J @ got - np.eye(m)) > 1e-3:
                raise Hint(f"J · (your J⁺) should be the {m}×{m} identity but is off by "
                           f"{np.linalg.norm(J @ got - np.eye(m)):.3g}: (JᵀJ)⁻¹Jᵀ is for tall J (JᵀJ is singular "
                           "when J is wide); use Jᵀ (J Jᵀ)⁻¹")
            raise Hint(f"your matrix differs from Jᵀ (J Jᵀ)⁻¹ by {np.abs(got - want).max():.3g}")
        return "Jᵀ (J Jᵀ)⁻¹ on three wide Jacobians (J · J⁺ = I)"

    return verdict("check_right_pinv", run, quiet)
