"""How well conditioned a chain's Jacobian is: singular values, manipulability, condition number.

* ``manipulability(J) = sqrt(det(J Jᵀ)) = σ_1 σ_2 ⋯ σ_m`` (Yoshikawa 1985): the volume of the
  velocity ellipsoid ``{J θ̇ : |θ̇| ≤ 1}``; zero at a singularity. Units: (length/radian)^m.
* ``condition_number(J) = σ_max / σ_min`` (dimensionless, ``inf`` at a singularity): how much
  ``J⁺`` amplifies an error in the worst direction relative to the best one.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

Array = NDArray[np.float64]


def singular_values(J: ArrayLike) -> Array:
    """The ``min(m, n)`` singular values of ``J``, largest first."""
    return np.linalg.svd(np.asarray(J, dtype=float), compute_uv=False)


def manipulability(J: ArrayLike) -> float:
    """Yoshikawa's measure ``w = sqrt(det(J Jᵀ)) = Π σ_i`` (for a wide ``J``; for a tall one
    ``sqrt(det(Jᵀ J))``). ``0`` exactly at a singularity. For a planar arm pass only the
    ``x``, ``y`` rows (its ``z`` row is zero, so the 3-row ``w`` is always 0)."""
    return float(np.prod(singular_values(J)))


def condition_number(J: ArrayLike) -> float:
    """``σ_max / σ_min`` over the ``min(m, n)`` singular values; ``inf`` when ``σ_min = 0``."""
    s = singular_values(J)
    if s.size == 0 or s[-1] <= 0.0:
        return float("inf")
    return float(s[0] / s[-1])
