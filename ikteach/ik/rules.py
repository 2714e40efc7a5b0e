"""Δθ rules: given the Jacobian ``J`` (``m × n``) and the error ``e = t − x`` (``m``), return ``Δθ`` (``n``).

Every rule has the signature ``rule(J, e, **params) -> Δθ`` and ignores parameters it does not
use, so any user function of that shape can stand in for one (the notebooks pass deliberately
wrong variants). Each rule here is a :class:`Rule` record (made by the ``@rule`` decorator):
callable exactly like the function it holds, and saying whether it has the damped form
``Jᵀ (J Jᵀ + d I)⁻¹ e`` and its ``d`` (then :func:`ikteach.solve` may take a 3×3 fast path on
floats, and :func:`ikteach.solve_batch` runs it on arrays). Each rule is one entry of the method
registry (:mod:`ikteach.ik.registry`), whose ``SOLVERS`` maps names to rules.
Units: ``e`` and ``λ`` in skeleton length units, ``Δθ`` in radians (before the driver multiplies
it by ``step``).

References: S. R. Buss, *Introduction to Inverse Kinematics with Jacobian Transpose, Pseudoinverse
and Damped Least Squares methods* (2004); S. R. Buss and J.-S. Kim, *Selectively Damped Least
Squares for Inverse Kinematics*, J. Graphics Tools 10(3) (2005); C. W. Wampler, *Manipulator
inverse kinematic solutions based on vector formulations and damped least-squares methods*, IEEE
SMC 16(1) (1986); S. K. Chan and P. D. Lawrence, *General inverse kinematics with the error damped
pseudoinverse*, ICRA (1988); T. Sugihara, *Solvability-unconcerned inverse kinematics by the
Levenberg–Marquardt method*, IEEE T-RO 27(5) (2011).
"""

from __future__ import annotations

import math
import sys
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from operator import mul

import numpy as np
import scipy.linalg
from numpy.typing import NDArray

from ..errors import IKTeachError

Array = NDArray[np.float64]
FloatOrArray = float | Array  # one solve's eᵀe, or one per target in a batch


class SingularJacobianError(IKTeachError, np.linalg.LinAlgError):
    """The method's formula does not exist at this ``J`` (e.g. ``J Jᵀ`` is singular)."""


@dataclass(frozen=True)
class Rule:
    """A Δθ rule by name: ``rule(J, e, **params)`` calls ``fn``; ``damping`` is ``None`` or, for a
    rule of the damped form ``Δθ = Jᵀ (J Jᵀ + d I)⁻¹ e``, the function ``d(eᵀe, **params)``
    (length²), which lets the driver compute one effector's step on floats
    (:func:`damped_step3`) and :func:`ikteach.solve_batch` the same step on arrays."""

    name: str
    fn: Callable[..., Array]
    damping: Callable[..., FloatOrArray] | None = None
    own: bool = False  # a user's function (as_rule): it may read a J of its own column layout

    def __post_init__(self) -> None:
        object.__setattr__(self, "__doc__", self.fn.__doc__)  # help(SOLVERS["dls"]) shows the equation

    def __call__(self, J: Array, e: Array, **params: object) -> Array:
        return self.fn(J, e, **params)

    @property
    def damped(self) -> bool:
        """Whether the rule is ``Jᵀ (J Jᵀ + d I)⁻¹ e`` with the known ``d`` of :attr:`damping`."""
        return self.damping is not None


def as_rule(fn: Callable[..., Array] | Rule) -> Rule:
    """A user's own ``rule(J, e, **params)`` as a :class:`Rule` (no fast path: the driver knows
    nothing about its formula); a :class:`Rule` is returned as it is."""
    if isinstance(fn, Rule):
        return fn
    return Rule(getattr(fn, "__name__", "custom"), fn, own=True)


def rule(name: str, damping: Callable[..., FloatOrArray] | None = None) -> Callable[[Callable[..., Array]], Rule]:
    """Decorator: the function ``fn(J, e, **params)`` as the :class:`Rule` called ``name``."""
    def make(fn: Callable[..., Array]) -> Rule:
        return Rule(name, fn, damping)
    return make


def cholesky_solve3(a00: float, a01: float, a02: float, a11: float, a12: float, a22: float,
                    e0: float, e1: float, e2: float) -> tuple[float, float, float] | None:
    """``y = A⁻¹ e`` for a symmetric 3×3 ``A`` (its upper triangle) by Cholesky ``A = L Lᵀ``, on floats.

    ``L`` column by column (``l00 = √a00``, ``l10 = a01/l00``, …), then ``L y' = e`` forward and
    ``Lᵀ y = y'`` backward: backward stable like LAPACK's, without NumPy's per-call overhead.
    Returns ``None`` when ``A`` is not (numerically) positive definite.
    """
    if not a00 > 0.0:
        return None
    l00 = math.sqrt(a00)
    l10, l20 = a01 / l00, a02 / l00
    s11 = a11 - l10 * l10
    if not s11 > 1e-14 * a11:
        return None
    l11 = math.sqrt(s11)
    l21 = (a12 - l20 * l10) / l11
    s22 = a22 - l20 * l20 - l21 * l21
    if not s22 > 1e-14 * a22:
        return None
    l22 = math.sqrt(s22)
    y0 = e0 / l00                       # L y' = e
    y1 = (e1 - l10 * y0) / l11
    y2 = (e2 - l20 * y0 - l21 * y1) / l22
    z2 = y2 / l22                       # Lᵀ y = y'
    z1 = (y1 - l21 * z2) / l11
    return (y0 - l10 * z1 - l20 * z2) / l00, z1, z2


def solve_damped(J: Array, e: Array, d: float) -> Array:
    """``y = (J Jᵀ + d I)⁻¹ e``, the ``m × m`` solve shared by DLS and LM (``d ≥ 0``, length²).

    For one effector (``m = 3``) it is :func:`cholesky_solve3`; a matrix that is not positive
    definite (``d = 0`` and ``J`` rank-deficient) goes to ``numpy.linalg.solve``, which raises
    :class:`numpy.linalg.LinAlgError` when it is exactly singular.
    """
    A = J @ J.T
    if d:
        A.flat[:: A.shape[0] + 1] += d
    if A.shape == (3, 3):
        (a00, a01, a02), (_, a11, a12), (_, _, a22) = A.tolist()
        e0, e1, e2 = e.tolist()
        y = cholesky_solve3(a00, a01, a02, a11, a12, a22, e0, e1, e2)
        if y is not None:
            return np.array(y)
    return np.asarray(np.linalg.solve(A, e), dtype=np.float64)


def damped_step3(J: list[list[float]], e: list[float], d: float) -> list[float] | None:
    """``Δθ = Jᵀ (J Jᵀ + d I)⁻¹ e`` for one effector, on Python floats (the driver's fast path).

    ``J`` is given as its three rows (lists of ``n`` floats) and ``e`` as 3 floats; the same
    numbers as ``J.T @ solve_damped(J, e, d)``. For a 3 × 12 ``J`` the arithmetic is a few hundred
    flops, so the ~1 µs a NumPy call costs would dominate. ``None`` when ``J Jᵀ + d I`` is not
    positive definite (the caller then uses the NumPy form, which raises if it is singular).
    """
    J0, J1, J2 = J
    h = math.hypot  # |J0|² = hypot(*J0)²: one C call instead of n products
    y = cholesky_solve3(h(*J0) ** 2 + d, sum(map(mul, J0, J1)), sum(map(mul, J0, J2)),
                        h(*J1) ** 2 + d, sum(map(mul, J1, J2)), h(*J2) ** 2 + d, e[0], e[1], e[2])
    if y is None:
        return None
    y0, y1, y2 = y
    return [a * y0 + b * y1 + c * y2 for a, b, c in zip(J0, J1, J2, strict=True)]


@rule("transpose")
def transpose(J: Array, e: Array, **_: object) -> Array:
    """Jacobian transpose with Buss's step length (Buss 2004, eq. 6)::

        Δθ = α Jᵀ e,   α = ⟨e, J Jᵀ e⟩ / ⟨J Jᵀ e, J Jᵀ e⟩

    ``α`` minimises ``|e − α J Jᵀ e|``; ``Δθ = 0`` when ``J Jᵀ e = 0``.
    """
    g = J.T @ e
    JJe = J @ g
    den = JJe @ JJe
    if den <= 0.0:
        return np.zeros(J.shape[1])
    return (e @ JJe / den) * g


def _renamed(fn: str, old: str, new: str) -> None:
    warnings.warn(f"{fn}: `{old}` is now called `{new}` (the old name goes in the next release)",
                  DeprecationWarning, stacklevel=_callers_level())


def _callers_level() -> int:
    """The ``stacklevel`` of the first frame outside ``ikteach`` for a ``warnings.warn`` in the
    caller of this function: the user's line, whether a rule is called as a function, through its
    :class:`Rule` or through the library (Python shows a :class:`DeprecationWarning` only when it
    points at the user's code)."""
    level, frame = 1, sys._getframe(1)
    while frame.f_back is not None and frame.f_globals.get("__name__", "").split(".")[0] == "ikteach":
        frame, level = frame.f_back, level + 1
    return level


@rule("pinv")
def pinv(J: Array, e: Array, *, pinv_tol: float = 1e-6, tol: float | None = None, **_: object) -> Array:
    """Pseudoinverse by a hand-made thin SVD: ``Δθ = J⁺ e = V Σ⁺ Uᵀ e``.

    ``Σ⁺`` inverts the singular values ``σ_i > pinv_tol`` and zeroes the rest (``pinv_tol``
    absolute, in length units per radian; 1e-6 as in the course framework; the old name ``tol``
    still works, with a :class:`DeprecationWarning`). Buss 2004, eq. 8.
    """
    if tol is not None:
        _renamed("pinv", "tol", "pinv_tol")
        pinv_tol = tol
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    s_inv: Array = np.where(s > pinv_tol, 1.0 / np.where(s > pinv_tol, s, 1.0), 0.0)
    dtheta: Array = Vt.T @ (s_inv * (U.T @ e))
    return dtheta


def pinv_matrix(J: Array, pinv_tol: float = 1e-6, *, tol: float | None = None) -> Array:
    """``J⁺ = V Σ⁺ Uᵀ`` as a matrix (same tolerance rule as :func:`pinv`; ``tol`` is the old name
    of ``pinv_tol``)."""
    if tol is not None:
        _renamed("pinv_matrix", "tol", "pinv_tol")
        pinv_tol = tol
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    s_inv: Array = np.where(s > pinv_tol, 1.0 / np.where(s > pinv_tol, s, 1.0), 0.0)
    Jp: Array = (Vt.T * s_inv) @ U.T
    return Jp


@rule("lstsq")
def lstsq(J: Array, e: Array, **_: object) -> Array:
    """Minimum-norm least squares by ``scipy.linalg.lstsq(J, e, lapack_driver="gelsd")``.

    LAPACK's divide-and-conquer SVD: the analogue of Eigen's ``J.bdcSvd(ComputeThinU |
    ComputeThinV).solve(e)`` used in the course framework.
    """
    return np.asarray(scipy.linalg.lstsq(J, e, lapack_driver="gelsd")[0], dtype=np.float64)


@rule("numpy_pinv")
def numpy_pinv(J: Array, e: Array, **_: object) -> Array:
    """``numpy.linalg.pinv(J) @ e`` (relative cut-off ``rcond = 1e-15 · max σ``)."""
    return np.linalg.pinv(J) @ e


@rule("normal")
def normal(J: Array, e: Array, **_: object) -> Array:
    """Right pseudoinverse from the normal equations: ``Δθ = Jᵀ (J Jᵀ)⁻¹ e``.

    Exists only when ``J`` has full row rank; raises :class:`SingularJacobianError` when
    ``J Jᵀ`` is singular (e.g. a stretched arm). (``(JᵀJ)⁻¹Jᵀ`` is for tall ``J`` and is always
    singular for the wide Jacobians of IK.)
    """
    A = J @ J.T
    if not np.all(np.isfinite(A)) or np.linalg.cond(A) > 1e12:
        rank = int(np.linalg.matrix_rank(J))
        raise SingularJacobianError(
            f"J Jᵀ is singular (rank of J is {rank} < {J.shape[0]}): Jᵀ(JJᵀ)⁻¹ does not exist here; "
            "use 'pinv', 'lstsq' or 'dls'")
    return J.T @ np.linalg.solve(A, e)

def dls_damping(e2: FloatOrArray, *, lam: float = 0.1, **_: object) -> FloatOrArray:
    """The ``d`` of :func:`dls` in ``(J Jᵀ + d I)``: ``λ²`` (``e2 = eᵀe`` unused; a float, or an
    array with one ``eᵀe`` per target, as for every damping formula here)."""
    return lam * lam


@rule("dls", dls_damping)
def dls(J: Array, e: Array, *, lam: float = 0.1, **_: object) -> Array:
    """Damped least squares (Wampler 1986; Buss 2004, eq. 10–11)::

        Δθ = Jᵀ (J Jᵀ + λ² I)⁻¹ e = Σ_i σ_i / (σ_i² + λ²) · v_i u_iᵀ e

    ``λ`` in length units: larger λ means smaller, smoother steps near singularities.
    """
    return J.T @ solve_damped(J, e, lam * lam)



@rule("dls_svd")
def dls_svd(J: Array, e: Array, *, lam: float = 0.1, **_: object) -> Array:
    """The SVD form of :func:`dls`: ``Σ σ_i/(σ_i² + λ²) v_i u_iᵀ e`` (same numbers)."""
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    gain: Array = s / (s * s + lam * lam)
    dtheta: Array = Vt.T @ (gain * (U.T @ e))
    return dtheta


def _clamp_max_abs(w: Array, d: float) -> Array:
    m = np.max(np.abs(w)) if w.size else 0.0
    return w if m <= d else w * (d / m)


@rule("sdls")
def sdls(J: Array, e: Array, *, gamma_max: float = np.pi / 4, **_: object) -> Array:
    """Selectively damped least squares (Buss & Kim 2005, §3).

    For each singular triple ``(σ_i, u_i, v_i)`` of ``J = U Σ Vᵀ`` with ``σ_i > 0``::

        α_i = u_iᵀ e
        N_i = Σ_ℓ |u_i,ℓ|                       (ℓ over effectors, 3-blocks of u_i)
        M_i = σ_i⁻¹ Σ_j |v_ji| Σ_ℓ |J_ℓj|       (|J_ℓj|: norm of the 3-block of column j)
        γ_i = γ_max · min(1, N_i / M_i)
        φ_i = ClampMaxAbs(σ_i⁻¹ α_i v_i, γ_i)
        Δθ  = ClampMaxAbs(Σ_i φ_i, γ_max)

    ``ClampMaxAbs(w, d)`` scales ``w`` so that its largest component is at most ``d`` (radians).
    """
    m, n = J.shape
    k = m // 3
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    rho = np.linalg.norm(J.reshape(k, 3, n), axis=1).sum(axis=0)  # (n,) Σ_ℓ |J_ℓj|
    out = np.zeros(n)
    smax = s[0] if s.size else 0.0
    for i, si in enumerate(s):
        if si <= 1e-12 * max(smax, 1.0):
            continue
        u = U[:, i]
        v = Vt[i]
        alpha = u @ e
        N = np.linalg.norm(u.reshape(k, 3), axis=1).sum()
        M = (np.abs(v) @ rho) / si
        gamma = gamma_max * min(1.0, N / M) if M > 0 else gamma_max
        out += _clamp_max_abs((alpha / si) * v, gamma)
    return _clamp_max_abs(out, gamma_max)

def lm_chan_damping(e2: FloatOrArray, *, mu: float = 1.0, lam: float | None = None, **_: object) -> FloatOrArray:
    """The ``d`` of :func:`lm_chan`: ``μ E_k`` with ``E_k = ½ eᵀe`` (``e2 = eᵀe``; ``lam`` the old
    name of ``μ``)."""
    if lam is not None:
        _renamed("lm_chan", "lam", "mu")
        mu = lam
    return mu * (0.5 * e2)


@rule("lm_chan", lm_chan_damping)
def lm_chan(J: Array, e: Array, *, mu: float = 1.0, lam: float | None = None, **_: object) -> Array:
    """Levenberg–Marquardt with Chan & Lawrence's error damping (1988)::

        Δθ = Jᵀ (J Jᵀ + μ E_k I)⁻¹ e,   E_k = ½ eᵀ e

    ``μ`` is a pure number (``μ E_k`` is a length², like ``λ²`` of :func:`dls`); the damping
    shrinks as the error does, so the end game is Gauss–Newton fast. ``lam`` is the old name of
    ``mu`` (accepted with a :class:`DeprecationWarning`).
    """
    if lam is not None:
        _renamed("lm_chan", "lam", "mu")
        mu = lam
    return J.T @ solve_damped(J, e, float(lm_chan_damping(float(e @ e), mu=mu)))


def lm_sugihara_damping(e2: FloatOrArray, *, wbar: float = 1e-3, **_: object) -> FloatOrArray:
    """The ``d`` of :func:`lm_sugihara`: ``E_k + w̄`` with ``E_k = ½ eᵀe`` (``e2 = eᵀe``)."""
    return 0.5 * e2 + wbar


@rule("lm", lm_sugihara_damping)
def lm_sugihara(J: Array, e: Array, *, wbar: float = 1e-3, **_: object) -> Array:
    """Levenberg–Marquardt with Sugihara's damping (2011)::

        Δθ = (Jᵀ J + W_N)⁻¹ Jᵀ e,   W_N = (E_k + w̄) I,   E_k = ½ eᵀ e

    computed as ``Jᵀ (J Jᵀ + (E_k + w̄) I)⁻¹ e`` (the same vector, a 3×3 solve). ``w̄`` (length²)
    keeps the step bounded when ``E_k`` is small and ``J`` is singular; Sugihara suggests
    ``w̄ ≈ 1e-3 · l²`` for a characteristic length ``l``. Solves unreachable targets to the
    closest point without blowing up.
    """
    return J.T @ solve_damped(J, e, float(lm_sugihara_damping(float(e @ e), wbar=wbar)))



@rule("pinv_nullspace")
def pinv_nullspace(J: Array, e: Array, *, phi: Array | None = None, pinv_tol: float = 1e-6,
                   tol: float | None = None, **_: object) -> Array:
    """Pseudoinverse with a secondary goal in the null space (Buss 2004, eq. 9)::

        Δθ = J⁺ e + (I − J⁺ J) φ

    ``φ`` (radians, ``n``) is the change the secondary goal wants (e.g. ``−k (θ − θ_rest)``); the
    projection removes every part of it that would move the effectors. ``pinv_tol`` as in
    :func:`pinv` (``tol`` its old name).
    """
    if tol is not None:
        _renamed("pinv_nullspace", "tol", "pinv_tol")
        pinv_tol = tol
    Jp = pinv_matrix(J, pinv_tol)
    out = Jp @ e
    if phi is not None:
        out = out + phi - Jp @ (J @ phi)
    return out
