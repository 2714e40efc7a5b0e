"""Reference solutions of the exercises of notebooks 6–10 (for teachers; the notebooks do not import this).

Each function is the answer its ``check_…`` expects; ``tests/test_exercises_b.py`` checks them.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]


# notebook 6 ---------------------------------------------------------------------------------------
def dls(J: Array, e: Array, lam: float) -> Array:
    """``Δθ = Jᵀ (J Jᵀ + λ² I)⁻¹ e``."""
    return J.T @ np.linalg.solve(J @ J.T + lam**2 * np.eye(J.shape[0]), e)


def manipulability(J: Array) -> float:
    """``w = sqrt(det(J Jᵀ))``."""
    return float(np.sqrt(max(np.linalg.det(J @ J.T), 0.0)))


# notebook 10 --------------------------------------------------------------------------------------
def central_difference(f, q: Array, h: float) -> Array:  # type: ignore[no-untyped-def]
    """``J[:, k] = (f(q + h u_k) − f(q − h u_k)) / 2h``."""
    q = np.asarray(q, dtype=float)
    cols = []
    for k in range(len(q)):
        u = np.zeros_like(q)
        u[k] = h
        cols.append((np.asarray(f(q + u)) - np.asarray(f(q - u))) / (2 * h))
    return np.array(cols).T


def update_degrees(theta_deg: Array, dtheta_rad: Array) -> Array:
    """``theta_deg + degrees(dtheta_rad)``."""
    theta: Array = np.asarray(theta_deg, dtype=float) + np.degrees(dtheta_rad)
    return theta


# notebook 8 ---------------------------------------------------------------------------------------
def nullspace_step(J: Array, e: Array, phi: Array) -> Array:
    """``Δθ = J⁺ e + (I − J⁺ J) φ``."""
    P = np.linalg.pinv(J)
    return P @ e + phi - P @ (J @ phi)


def blend_weights(n_frames: int, start: int, stop: int, ramp: int) -> Array:
    """Smooth-step ramps ``3u² − 2u³`` in over ``[start, start + ramp]`` and out over ``[stop − ramp, stop]``."""
    f = np.arange(n_frames, dtype=float)
    up = np.clip((f - start) / ramp, 0, 1)
    down = np.clip((stop - f) / ramp, 0, 1)
    u = np.minimum(up, down)
    w: NDArray[np.float64] = u * u * (3 - 2 * u)
    return w


# notebook 9 ---------------------------------------------------------------------------------------
def success_rate(errors: Array, tol: float) -> float:
    """Percent of solves whose final error is below ``tol`` (NaN counts as a failure)."""
    e = np.asarray(errors, dtype=float)
    return 100.0 * float(np.mean(e < tol))


def ranking(rows: list[tuple[str, float, float]]) -> list[str]:
    """Method names, highest success first, ties by time per solve."""
    return [m for m, _, _ in sorted(rows, key=lambda r: (-r[1], r[2]))]


# notebook 7 ---------------------------------------------------------------------------------------
def reachable(pivot: Array, target: Array, reach: float) -> bool:
    """``|target − pivot| ≤ reach``."""
    return bool(np.linalg.norm(np.asarray(target) - np.asarray(pivot)) <= reach)


def step_converges(step: float) -> bool:
    """The linear error factor ``|1 − step|`` is below 1."""
    return bool(abs(1.0 - step) < 1.0)
