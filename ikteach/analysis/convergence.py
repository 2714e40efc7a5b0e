"""The order of convergence of an iteration, measured from its errors ``e_0, e_1, …``.

An iteration converges with order ``p`` and rate ``C`` when ``e_{k+1} ≈ C e_k^p`` near the
solution (Nocedal & Wright 2006, §2.2 and §10.3):

* **linear** (``p = 1``): the ratio ``e_{k+1} / e_k`` settles at a constant ``C < 1``;
* **quadratic** (``p = 2``): ``e_{k+1} / e_k → 0`` while ``e_{k+1} / e_k²`` stays bounded;
* **superlinear**: in between (``e_{k+1} / e_k → 0`` more slowly).

Three consecutive errors give a local estimate of the order,

    p_k = log(e_{k+1} / e_k) / log(e_k / e_{k-1}),

exact when ``e_{k+1} = C e_k^p`` holds with the same ``C`` at both steps. :func:`convergence_order`
computes the ratios and these estimates, drops the errors at the round-off floor (below which the
iteration only shuffles rounding errors), and names the order of the last iterations.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import ParameterError
from ..ik.result import IKResult

Array = NDArray[np.float64]

__all__ = ["ConvergenceOrder", "convergence_order"]

#: an order estimate at least this large counts as quadratic, one below LINEAR_BELOW as linear.
#: A handful of iterations above the round-off floor measure a quadratic method's order as
#: 1.6–2.2 (its constant C changes from step to step), a linear method's as 1.00 ± 0.1.
QUADRATIC_FROM = 1.5
LINEAR_BELOW = 1.2


@dataclass(frozen=True)
class ConvergenceOrder:
    """Error ratios and the order of convergence of one iteration.

    ``errors``: the errors ``e_k`` used (those above ``floor``, length units); ``ratio[k] =
    e_{k+1}/e_k`` (dimensionless); ``ratio2[k] = e_{k+1}/e_k²`` (1/length); ``local_order[k] = p_{k+1}``
    (the estimate from ``e_k, e_{k+1}, e_{k+2}``); ``order``: the median of the last three local
    estimates (``nan`` with fewer than four errors); ``rate``: the last ratio; ``kind``: one of
    ``"quadratic"``, ``"superlinear"``, ``"linear"``, ``"not converging"``, ``"too few iterations"``.
    """

    errors: Array
    ratio: Array
    ratio2: Array
    local_order: Array
    order: float
    rate: float
    kind: str
    floor: float

    def __str__(self) -> str:
        if self.kind == "too few iterations":
            return f"too few iterations above the floor ({len(self.errors)} errors)"
        return f"{self.kind} (order p ≈ {self.order:.2f}, last ratio {self.rate:.2g})"


def _errors_of(errors: IKResult | ArrayLike) -> Array:
    e = errors.history.error if isinstance(errors, IKResult) else errors
    a = np.asarray(e, dtype=float).reshape(-1)
    if not np.all(np.isfinite(a)) or np.any(a < 0):
        raise ParameterError("errors must be finite and ≥ 0 (the distances |e_k| of a solve)")
    return a


def _kind(order: float, rate: float, n: int) -> str:
    if n < 4 or not np.isfinite(order):
        return "too few iterations"
    if rate >= 1.0:
        return "not converging"
    if order >= QUADRATIC_FROM:
        return "quadratic"
    if order >= LINEAR_BELOW:
        return "superlinear"
    return "linear"


def convergence_order(errors: IKResult | ArrayLike, floor: float | None = None) -> ConvergenceOrder:
    """Ratios ``e_{k+1}/e_k``, ``e_{k+1}/e_k²`` and the order ``p`` of an iteration's errors.

    ``errors``: an :class:`~ikteach.IKResult` (its ``history.error``) or the errors ``e_0, e_1, …``
    (length units). ``floor``: errors at or below it are round-off and are dropped, with everything
    after the first of them (default ``1e-12 · max e_k``; pass ``1e-12 · R`` for a chain of reach
    ``R``, since round-off scales with the size of the coordinates, not of the error). Solve with a
    tight ``tol`` (and ``patience=None``) so that enough iterations are left to measure.
    """
    e = _errors_of(errors)
    fl = float(1e-12 * e.max()) if floor is None and e.size else float(floor or 0.0)
    below = np.flatnonzero(e <= fl)
    e = e[: below[0]] if below.size else e
    ratio = e[1:] / e[:-1]
    ratio2 = e[1:] / e[:-1] ** 2
    with np.errstate(divide="ignore", invalid="ignore"):
        logs = np.log(ratio)
        local = logs[1:] / logs[:-1]
    order = float(np.median(local[-3:])) if local.size >= 2 else float("nan")
    rate = float(ratio[-1]) if ratio.size else float("nan")
    return ConvergenceOrder(e, ratio, ratio2, local, order, rate, _kind(order, rate, e.size), fl)
