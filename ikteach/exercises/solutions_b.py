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
