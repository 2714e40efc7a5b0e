"""Exercise 11b: the SVD pseudoinverse with an absolute tolerance, ``J⁺ = V Σ⁺ Uᵀ`` (σ_i > tol).

The cases come full-rank first (the homework's J and two made-up ones), then a J of rank 2 with
``σ = 1e-8 ≤ tol``: a formula right for any full-rank J — ``Jᵀ(JJᵀ)⁻¹``, or ``V Σ⁻¹ Uᵀ`` without
the cut — passes the first three and breaks only there, and the message says so (mistakes 11 and
18 of :mod:`.catalogue`). The other wrong pseudoinverses of the list (1, 5, 12, 13, 21) are matched by
their matrices, else by their symptoms (``J·J⁺`` a rotation; huge entries).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NoReturn

import numpy as np

from ...ik.rules import pinv_matrix
from ...kinematics.jacobian import jacobian
from ._check import Array, Check, Hint, array, call, close, verdict
from .catalogue import named, ref
from .homework import problem, single

__all__ = ["check_homework_pinv", "svd_pinv"]


def svd_pinv(A: Array, tol: float, transpose: bool = True, relative: bool = False, power: int = 1) -> Array:
    """``V Σ⁺ Uᵀ`` of ``A`` with a chosen mistake: ``transpose=False`` (``V Σ⁺ U``, mistake 1),
    ``relative`` (cut at ``tol·σ_max``, 13), ``power=2`` (the cut compares ``σ²`` with tol, 12)."""
    U, s, Vt = np.linalg.svd(A, full_matrices=False)
    cut = tol * s.max() if relative else tol
    keep = s**power > cut
    s_inv = np.where(keep, 1.0 / np.where(keep, s, 1.0), 0.0)
    return np.asarray((Vt.T * s_inv) @ (U.T if transpose else U), dtype=float)


_NO_T = ("V Σ⁺ U without the transpose: J·J⁺ should be the identity, yours is a rotation U·U (off by {off:.3g}); "
         "J⁺ = V Σ⁺ Uᵀ (U.T)")
_NORMAL = ("(JᵀJ)⁻¹Jᵀ is the pseudoinverse of a tall J; this J is {m} × {n}, so JᵀJ is {n} × {n} of rank {m}: "
           "singular")


def _candidates(J: Array, tol: float) -> list[tuple[Array, str]]:
    """The wrong pseudoinverses of the course's list, each with the message that names it."""
    m, n = J.shape
    A = J.T @ J
    s = np.linalg.svd(J, compute_uv=False)
    off = float(np.linalg.norm(J @ svd_pinv(J, tol, transpose=False) - np.eye(m)))
    normal = _NORMAL.format(m=m, n=n)
    dropped = s[(s > tol) & (s**2 <= tol)]
    sq = named("sigma_squared", f"you kept 1/σ only where σ² > tol, i.e. σ > √tol = {np.sqrt(tol):.3g}, and "
               f"dropped σ = {dropped.min() if dropped.size else s.min():.3g} > tol = {tol:g}; σ² is in "
               "(length/rad)², tol in length/rad: compare σ_i of J itself with tol")
    return [
        (svd_pinv(J, tol, transpose=False), named("no_transpose", _NO_T.format(off=off))),
        (svd_pinv(A, tol, transpose=False) @ J.T, "two mistakes together: " + named("normal_equations", normal)
         + "; and " + named("no_transpose", "your SVD inverse of JᵀJ is V Σ⁺ U (U.T missing)")
         + ". Decompose J itself: J⁺ = V Σ⁺ Uᵀ"),
        (svd_pinv(J, tol, power=2), sq + " (or you pseudo-inverted JᵀJ, whose singular values are σ²: "
         + ref("normal_equations") + ")"),
        (svd_pinv(J, tol, relative=True), named("relative_rcond", f"your cut-off is relative (σ ≤ tol·σ_max = "
                                                f"{tol * s.max():.3g}, what np.linalg.pinv(J, rcond=tol) does); "
                                                "tol is absolute, in the units of σ (those of J, length per "
                                                "radian): keep σ_i > tol")),
    ]


def _no_tol(J: Array, tol: float, how: str) -> Hint:
    """A formula right for every full-rank J that breaks at this singular one (mistakes 11, 18)."""
    s = np.linalg.svd(J, compute_uv=False)
    return Hint(named("right_pinv_no_tol", f"your J⁺ is right for the three full-rank Jacobians — so is "
                      f"Jᵀ(JJᵀ)⁻¹, which is J⁺ while J has full row rank — but this J has σ = {s.min():.2g} ≤ "
                      f"tol = {tol:g} (rank {int(np.sum(s > tol))}): {how}. There JJᵀ has the eigenvalue "
                      f"σ² = {s.min() ** 2:.1g} and its inverse explodes, as 1/σ does without a cut — "
                      f"{ref('no_tolerance')}. Use the SVD with the cut: 1/σ_i only for σ_i > tol, "
                      "J⁺ = V Σ⁺ Uᵀ"))


def _symptom(J: Array, tol: float, got: Array, full_rank_passed: bool) -> NoReturn:
    m, n = J.shape
    JJp = J @ got
    huge = not np.all(np.isfinite(got)) or np.abs(got).max() > 1e3 * np.abs(pinv_matrix(J, tol)).max()
    if huge and full_rank_passed:
        raise _no_tol(J, tol, f"your entries reach {np.abs(got).max():.3g}")
    if huge:
        raise Hint(named("normal_equations", f"your J⁺ has entries up to {np.abs(got).max():.3g}: you inverted a "
                         f"singular matrix — {_NORMAL.format(m=m, n=n)}; use J⁺ = V Σ⁺ Uᵀ with the cut σ_i > tol"))
    if close(got, pinv_matrix(J, tol), rtol=1e-5, atol=1e-7):
        raise Hint(named("float32", "your J⁺ agrees with V Σ⁺ Uᵀ to about 6 significant digits only (largest "
                         f"difference {np.abs(got - pinv_matrix(J, tol)).max():.2g}): the symptom of single "
                         "precision; compute in float64"))
    if np.allclose(JJp @ JJp.T, np.eye(m), atol=1e-6) and not np.allclose(JJp, np.eye(m), atol=1e-6):
        raise Hint(named("no_transpose", "J·J⁺ is a rotation but not the identity: the symptom of " + _NO_T.format(
            off=float(np.linalg.norm(JJp - np.eye(m))))))
    raise Hint(f"your J⁺ differs from V Σ⁺ Uᵀ by {np.abs(got - pinv_matrix(J, tol)).max():.3g}; J·J⁺ should be "
               f"the {m} × {m} identity and is off by {np.linalg.norm(JJp - np.eye(m)):.3g}")


def _cases() -> list[tuple[Array, float]]:
    """The homework's J, two full-rank made-up ones, then one with σ = 1e-8 ≤ tol (last)."""
    sk, theta, chain, _ = problem()
    rng = np.random.default_rng(5)
    cases = [(jacobian(sk, theta, chain), 1e-6)]
    for sv, tol in (([3.0, 1.5, 5e-4], 1e-6), ([40.0, 3.0, 1.0], 0.5), ([2.0, 1e-8, 0.7], 1e-6)):
        U, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        V, _ = np.linalg.qr(rng.normal(size=(chain.n_dof, 3)))
        cases.append(((U * np.array(sv)) @ V.T, tol))
    return cases


def _answer(fn: Callable[..., Any], J: Array, tol: float, full_rank_passed: bool) -> Array:
    """The student's J⁺ as an ``n × 3`` array, or a hint for an error, NaN or a wrong shape."""
    try:
        with np.errstate(all="ignore"):
            raw = fn(J.copy(), tol)
    except np.linalg.LinAlgError:
        if full_rank_passed:
            raise _no_tol(J, tol, "numpy refused to invert") from None
        raise Hint(named("normal_equations", "numpy refused to invert: " + _NORMAL.format(m=3, n=J.shape[1])
                         )) from None
    except Exception:  # noqa: BLE001 - any other error becomes call()'s hint
        raw = call(fn, J.copy(), tol)
    got = np.asarray(raw, dtype=float) if raw is not None else raw
    if got is not None and got.shape == (J.shape[1], 3) and not np.all(np.isfinite(got)):
        if full_rank_passed:
            raise _no_tol(J, tol, "your J⁺ has NaN or inf")
        raise Hint(named("normal_equations", "your J⁺ has NaN or inf: " + _NORMAL.format(m=3, n=J.shape[1])))
    single(raw, "J⁺")
    return array(raw, (J.shape[1], 3), f"the {J.shape[1]} × 3 pseudoinverse")


def check_homework_pinv(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(J, tol) → J⁺`` (``n × 3``): ``V Σ⁺ Uᵀ`` with ``1/σ_i`` only for ``σ_i > tol`` (absolute),
    on the homework's Jacobian and three made-up ones that tell the list's mistakes apart."""

    def run() -> str:
        full_rank_passed = False
        for J, tol in _cases():
            got = _answer(fn, J, tol, full_rank_passed)
            if close(got, pinv_matrix(J, tol)):
                full_rank_passed = bool(np.linalg.svd(J, compute_uv=False).min() > tol)
                continue
            if full_rank_passed and close(got, svd_pinv(J, 0.0), rtol=1e-4):
                raise _no_tol(J, tol, f"your entries reach {np.abs(got).max():.3g}")
            why = next((w for cand, w in _candidates(J, tol) if close(got, cand)), None)
            if why:
                raise Hint(why)
            _symptom(J, tol, got, full_rank_passed)
        return "V Σ⁺ Uᵀ with an absolute tol on the homework's J and three test matrices (one of rank 2)"

    return verdict("check_homework_pinv", run, quiet)
