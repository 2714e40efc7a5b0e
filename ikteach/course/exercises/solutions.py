"""Reference solutions of the exercises of notebooks 1–5 (for teachers).

Each function passes its checker: ``ikteach.exercises.check_pinv(solutions.pinv_svd)`` and so on.
The notebooks import this module only when ``IKTEACH_SOLUTIONS=1`` is set (a teacher's run).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from ...model.rotation import Rx, Ry, Rz

Array = NDArray[np.float64]


# notebook 1
def error_vector(x: Array, t: Array) -> Array:
    """``e = t − x``."""
    e: Array = np.asarray(t, float) - np.asarray(x, float)
    return e


# notebook 2
def local_rotation(rx: float, ry: float, rz: float) -> Array:
    """ASF ``dof rx ry rz``: ``M = Rz(rz) · Ry(ry) · Rx(rx)``."""
    return Rz(rz) @ Ry(ry) @ Rx(rx)


def world_rotation(W_p: Array, C: Array, M: Array) -> Array:
    """``W = W_p · C · M · C⁻¹``."""
    return W_p @ C @ M @ C.T


# notebook 3
def planar_jacobian(theta1: float, theta2: float, l1: float, l2: float) -> Array:
    """``∂(x, y)/∂(θ1, θ2)`` of the planar 2-link arm."""
    s1, c1 = np.sin(theta1), np.cos(theta1)
    s12, c12 = np.sin(theta1 + theta2), np.cos(theta1 + theta2)
    return np.array([[-l1 * s1 - l2 * s12, -l2 * s12], [l1 * c1 + l2 * c12, l2 * c12]])


def euler_axes(G: Array, gamma: float, beta: float, alpha: float) -> tuple[Array, Array, Array]:
    """Axes of ``M = Rz(γ) Ry(β) Rx(α)`` in the frame ``G``: ``(a_x, a_y, a_z)``."""
    a_z = G @ np.array([0.0, 0.0, 1.0])
    a_y = G @ Rz(gamma) @ np.array([0.0, 1.0, 0.0])
    a_x = G @ Rz(gamma) @ Ry(beta) @ np.array([1.0, 0.0, 0.0])
    return a_x, a_y, a_z


def jacobian_column(a: Array, p: Array, e: Array) -> Array:
    """``a × (e − p)``."""
    return np.cross(a, np.asarray(e) - np.asarray(p))


# notebook 4
def pinv_svd(J: Array, tol: float) -> Array:
    """``J⁺ = V Σ⁺ Uᵀ`` with ``1/σ_i`` for ``σ_i > tol`` and 0 otherwise."""
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    s_inv = np.array([1.0 / si if si > tol else 0.0 for si in s])
    J_plus: Array = Vt.T @ np.diag(s_inv) @ U.T
    return J_plus


def right_pinv(J: Array) -> Array:
    """``Jᵀ (J Jᵀ)⁻¹``."""
    J_plus: Array = J.T @ np.linalg.inv(J @ J.T)
    return J_plus


# notebook 5
def clamp_error(e: Array, d_max: float) -> Array:
    """``e · min(1, d_max / |e|)``."""
    n = float(np.linalg.norm(e))
    clamped: Array = np.asarray(e, float) * (d_max / n if n > d_max else 1.0)
    return clamped


def backtracking_step(f: Callable[[float], float], s0: float) -> float:
    """The first of ``s0, s0/2, …`` with ``f(s) < f(0)``."""
    f0, s = f(0.0), s0
    while f(s) >= f0 and s > 1e-12:
        s /= 2
    return s
