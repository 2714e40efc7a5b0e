"""One test for a student's Jacobian, column by column: exact, or a finite difference within its own error.

The checker's verdict and its hint both read :class:`ColumnTest` (``passed`` is ``not bad.any()``,
the hint counts ``bad``), so a rejected Jacobian always has at least one column the message names.

Column ``k`` of ``J`` is held to ``|got_k − J_k| ≤ 1e-10·|J_k| + 1e-12`` (analytic: any correct
formula agrees to round-off, ~1e-15), or it is read
as a finite difference with one step ``h`` for all columns (Nocedal & Wright 2006, §8.1):

* forward ``(e(θ+h u_k) − e(θ))/h = J_k + (h/2)·e''_k + (h²/6)·e'''_k + O(h³)``, backward the
  same with ``−h``; central ``(e(θ+h u_k) − e(θ−h u_k))/2h = J_k + (h²/6)·e'''_k + O(h⁴)``;
* plus round-off ``c·ε·|x|/h`` (``ε`` the machine epsilon, ``|x|`` the size of the positions).

For a rotation about a fixed axis the end point moves on a circle, so ``e''_k = a_k × J_k`` and
``e'''_k = −J_k`` exactly (``a_k`` the DOF's world axis); a translation has ``e'' = e''' = 0``.
A numerical reading passes when every column's deviation minus the model is within round-off
(and 5 % of the model), and the whole error stays below ``CAP`` = 0.1 % of the column.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]

RTOL, ATOL = 1e-10, 1e-12
#: the largest error (relative to the column) a numerical Jacobian may have and still pass
CAP = 1e-3
#: round-off constant ``c`` of ``c·ε·|x|/h`` (the measured factor is ≈ 2 on the homework chain)
ROUND_OFF = 16.0
H_GRID = np.geomspace(1e-9, 1e-1, 401)


@dataclass(frozen=True)
class ColumnTest:
    """Per column: the error ``err``, the bound ``allowed`` it was held to; the reading ``scheme``
    (``"analytic"`` or ``"forward"``/``"backward"``/``"central"`` differences) and its step ``h``."""

    err: Array
    allowed: Array
    scheme: str = "analytic"
    h: float = float("nan")
    worst_model: float = 0.0

    @property
    def bad(self) -> NDArray[np.bool_]:
        return np.asarray(self.err > self.allowed)

    @property
    def passed(self) -> bool:
        return not bool(self.bad.any())

    @property
    def numerical(self) -> bool:
        return self.scheme != "analytic"


def _model(scheme: str, h: Array, H: Array, T: Array) -> Array:
    """Truncation error of each scheme at the steps ``h`` (axis 0): ``(len(h), 3, n)``."""
    hh = h[:, None, None]
    if scheme == "central":
        return np.asarray(hh**2 / 6 * T)
    sign = 1.0 if scheme == "forward" else -1.0
    return np.asarray(sign * hh / 2 * H + hh**2 / 6 * T)


def _reading(scheme: str, d: Array, H: Array, T: Array, base: Array, x_size: float,
             floor: Array) -> ColumnTest | None:
    """The best step ``h`` of one scheme, if the deviation ``d`` has its shape; else None."""
    M = _model(scheme, H_GRID, H, T)
    ro = ROUND_OFF * np.finfo(float).eps * x_size / H_GRID[:, None] / (2 if scheme == "central" else 1)
    resid = np.linalg.norm(d[None] - M, axis=1)
    size = np.linalg.norm(M, axis=1)
    fits = np.all(resid <= base[None] + 0.05 * size + ro, axis=1)
    if not fits.any():
        return None
    total = size + ro  # the scheme's own error at that h
    ratio = np.max(total / floor[None], axis=1)
    i = int(np.flatnonzero(fits)[np.argmin(ratio[fits])])
    err = np.linalg.norm(d, axis=0)
    allowed = np.minimum(base + 1.05 * size[i] + ro[i], CAP * floor)
    return ColumnTest(err, np.maximum(allowed, base), scheme, float(H_GRID[i]), float(ratio[i]))


def column_test(got: Array, J: Array, axes: Array, x_size: float) -> ColumnTest:
    """Compare ``got`` with the exact ``J`` (``3 × n``); ``axes`` (``n × 3``) the DOF's world axes
    (zero for a translation DOF), ``x_size`` the size of the positions (for round-off)."""
    norms = np.linalg.norm(J, axis=0)
    base = RTOL * norms + ATOL
    d = got - J
    exact = ColumnTest(np.linalg.norm(d, axis=0), base)
    if exact.passed:
        return exact
    H = np.cross(axes, J.T).T  # e''_k = a_k × J_k
    floor = np.maximum(norms, 1e-3 * norms.max())
    readings = [r for s in ("forward", "backward", "central")
                if (r := _reading(s, d, H, -J, base, x_size, floor)) is not None]
    if not readings:
        return exact
    return min(readings, key=lambda r: r.worst_model)
