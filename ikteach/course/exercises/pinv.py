"""Exercises of notebook 4: the SVD pseudoinverse with a tolerance, and the right pseudoinverse.

``J⁺ = V Σ⁺ Uᵀ`` (thin SVD ``J = U Σ Vᵀ``; ``Σ⁺`` inverts ``σ_i > tol`` and zeroes the rest) and,
for a wide ``J`` of full row rank, ``J⁺ = Jᵀ (J Jᵀ)⁻¹``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NoReturn

import numpy as np

from ...ik.rules import pinv_matrix
from ._check import Check, Hint, array, call, close, verdict
from .catalogue import named, ref

__all__ = ["check_pinv", "check_right_pinv"]


def _with_singular(sv: list[float], m: int, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    U, _ = np.linalg.qr(rng.normal(size=(m, m)))
    V, _ = np.linalg.qr(rng.normal(size=(n, n)))
    return np.asarray((U * np.asarray(sv)) @ V[:m], dtype=float)


_UNITS = ("tol is absolute, in the units of σ — the units of J, length per radian — so compare σ_i "
          "with tol itself: σ_i > tol")


def _pinv_shape_hint(J: np.ndarray, exc: Exception) -> Hint:
    m, n = J.shape
    return Hint(f"your matrix product failed ({type(exc).__name__}: {str(exc)[:60]}…): the shapes do not fit. With "
                f"U, s, Vt = np.linalg.svd(J, full_matrices=False) for this {m} × {n} J, U is {m} × {m}, "
                f"s has {m} values and Vt is {m} × {n}: Vt is Vᵀ, so V = Vt.T ({n} × {m}). (Without "
                f"full_matrices=False, Vt is {n} × {n}.) J⁺ = V Σ⁺ Uᵀ = Vt.T @ np.diag(1/s) @ U.T")


def _pinv_reason(got: np.ndarray, J: np.ndarray, tol: float) -> NoReturn:
    """Why ``got`` is not ``V Σ⁺ Uᵀ``: a recognised mistake, else how far off it is."""
    m, n = J.shape
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    sinv = np.where(s > tol, 1 / np.where(s > tol, s, 1), 0.0)
    want = Vt.T @ np.diag(sinv) @ U.T
    rel = s > tol * s.max()
    if close(got, Vt.T @ np.diag(sinv) @ U):
        raise Hint(named("no_transpose", "you forgot the transpose: V Σ⁺ U; the pseudoinverse is V Σ⁺ Uᵀ (U.T)"))
    if not np.array_equal(rel, s > tol) and close(got, Vt.T @ np.diag(np.where(rel, 1 / s, 0.0)) @ U.T):
        raise Hint(named("relative_rcond", f"your cut-off is relative: you zeroed σ ≤ tol·σ_max = "
                         f"{tol * s.max():.3g} (what np.linalg.pinv(J, rcond=tol) does) for σ = "
                         f"{np.round(s, 3).tolist()}; the course's {_UNITS}"))
    sq = s**2 > tol
    if not np.array_equal(sq, s > tol) and close(got, Vt.T @ np.diag(np.where(sq, 1 / s, 0.0)) @ U.T):
        raise Hint(named("sigma_squared", f"you kept 1/σ only where σ² > tol (σ > √tol = {np.sqrt(tol):.3g}) "
                         f"for σ = {np.round(s, 3).tolist()}; σ² is in (length/rad)², the {_UNITS}"))
    if close(got, Vt.T @ np.diag(1 / s) @ U.T, rtol=1e-6):
        raise Hint(named("no_tolerance", f"you inverted every singular value, even σ = {s.min():.2g} ≤ "
                         f"tol = {tol:g}; set 1/σ to 0 for σ ≤ tol (Jᵀ(JJᵀ)⁻¹ breaks there too: "
                         f"{ref('right_pinv_no_tol')})"))
    if close(got, Vt.T @ np.diag(s) @ U.T):
        raise Hint("Σ⁺ holds 1/σ_i, not σ_i (with or without the tolerance)")
    if s.min() <= tol and np.abs(got).max() > 1e3 * np.abs(want).max():
        raise Hint(named("right_pinv_no_tol", f"your entries reach {np.abs(got).max():.3g} for a J with σ = "
                         f"{s.min():.2g} ≤ tol: a formula right for a full-rank J (Jᵀ(JJᵀ)⁻¹, 1/σ without a "
                         "cut) breaks where J is singular; zero 1/σ for σ ≤ tol"))
    raise Hint(f"your J⁺ differs from V Σ⁺ Uᵀ by {np.abs(got - want).max():.3g} for a {m}×{n} J with singular "
               f"values {np.round(s, 3).tolist()} and tol {tol:g} (check J·J⁺·J = J: yours is off by "
               f"{np.abs(J @ got @ J - J).max():.3g})")


def check_pinv(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(J, tol) → J⁺`` (``n × m``): ``V Σ⁺ Uᵀ`` with singular values ``σ ≤ tol`` zeroed.

    ``tol`` is absolute (units of σ, those of ``J``); a relative cut-off ``tol · σ_max`` (numpy's
    ``rcond``) is recognised and explained.
    """

    def run() -> str:
        cases = [(_with_singular([3.0, 1.5, 0.4], 3, 7, 1), 1e-6), (_with_singular([2.0, 1e-8, 0.7], 3, 5, 2), 1e-6),
                 (_with_singular([2.0, 0.05, 1.0], 3, 6, 3), 0.1), (_with_singular([40.0, 3.0, 1.0], 3, 6, 4), 0.5),
                 (_with_singular([0.5, 0.2, 0.08], 3, 5, 5), 0.1)]
        for J, tol in cases:
            m, n = J.shape
            try:
                raw = fn(J.copy(), tol)
            except ValueError as exc:
                raise _pinv_shape_hint(J, exc) from None
            except Exception:  # noqa: BLE001 - any other error in student code becomes call()'s hint
                raw = call(fn, J.copy(), tol)
            got = array(raw, (n, m), f"the {n} × {m} pseudoinverse J⁺")
            if not close(got, pinv_matrix(J, tol)):
                _pinv_reason(got, J, tol)
        return ("V Σ⁺ Uᵀ on five wide Jacobians; σ ≤ tol zeroed with tol absolute (units of J), "
                "not relative to σ_max")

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
                raise Hint(named("normal_equations", "numpy says the matrix you inverted is singular: for a wide "
                                 "J, JᵀJ is n × n of rank m < n; invert the small m × m matrix J Jᵀ instead: "
                                 "Jᵀ (J Jᵀ)⁻¹")) from None
            except Exception:
                raw = call(fn, J.copy())
            if raw is not None and np.shape(raw) == (n, n):
                raise Hint("you returned an n × n matrix (JᵀJ?); the right pseudoinverse Jᵀ (J Jᵀ)⁻¹ is n × m")
            try:
                got = array(raw, (n, m), f"the {n} × {m} matrix Jᵀ (J Jᵀ)⁻¹")
            except Hint as h:
                if "NaN" in str(h):
                    raise Hint(named("normal_equations", "your result has NaN or inf: (JᵀJ)⁻¹Jᵀ is for tall J; for "
                                     "a wide J, JᵀJ is singular. Use Jᵀ (J Jᵀ)⁻¹")) from None
                raise
            if close(got, want, rtol=1e-6, atol=1e-8):
                continue
            if np.linalg.norm(J @ got - np.eye(m)) > 1e-3:
                raise Hint(f"J · (your J⁺) should be the {m}×{m} identity but is off by "
                           f"{np.linalg.norm(J @ got - np.eye(m)):.3g}; if you wrote (JᵀJ)⁻¹Jᵀ, that is "
                           f"{ref('normal_equations')}: it is for tall J (JᵀJ is singular when J is wide); "
                           "use Jᵀ (J Jᵀ)⁻¹")
            raise Hint(f"your matrix differs from Jᵀ (J Jᵀ)⁻¹ by {np.abs(got - want).max():.3g}")
        return "Jᵀ (J Jᵀ)⁻¹ on three wide Jacobians (J · J⁺ = I)"

    return verdict("check_right_pinv", run, quiet)
