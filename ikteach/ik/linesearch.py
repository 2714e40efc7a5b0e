"""Step size: a backtracking (Armijo) line search.

The driver :func:`ikteach.solve` takes a fixed ``step``: ``θ ← θ + step · Δθ``. Near the solution
the error of the pseudoinverse update obeys the linear model ``e_{k+1} ≈ (1 − step) e_k``, so a
fixed step converges for ``0 < step < 2`` and is fastest at ``step = 1`` (Gauss–Newton); far from
the solution the model is only approximate and large steps overshoot. A backtracking line search
(Nocedal & Wright, *Numerical Optimization*, 2nd ed. 2006, Algorithm 3.1) tries a step ``s`` and
halves it until the error has dropped enough (the Armijo condition)::

    |e(θ + s Δθ)| ≤ |e(θ)| + c · s · g,    g = −eᵀ (J Δθ) / |e|   (the slope of |e| along Δθ at s = 0)

so every accepted iteration decreases the error, whatever step it started from. The driver runs
it with ``ikteach.solve(..., line_search=True)`` (its accepted steps in ``result.history.step``);
the numbers that describe a step-size experiment (overshoot, path length, the linear model's
iteration count) are in :mod:`ikteach.ik.step_size`.

Lengths in skeleton units, angles in radians, ``step`` / ``s`` dimensionless.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from ..errors import ParameterError


@dataclass(frozen=True)
class LineSearch:
    """One backtracking search: the accepted step ``s``, the error ``f(s)`` there, how many times
    ``f`` was evaluated, and whether the Armijo condition held (``False``: gave up at ``min_step``)."""

    s: float
    f: float
    evaluations: int
    accepted: bool


def backtracking(f: Callable[[float], float], f0: float, slope: float, s0: float = 1.0, *,
                 shrink: float = 0.5, c: float = 1e-4, min_step: float = 1e-8) -> LineSearch:
    """Backtracking (Armijo) line search on a scalar function ``f(s)`` of the step ``s``.

    Tries ``s = s0, shrink·s0, shrink²·s0, …`` and returns the first ``s`` with
    ``f(s) ≤ f0 + c · s · slope`` (``slope < 0``: the derivative of ``f`` at ``s = 0``). Gives up
    (``accepted=False``) once ``s < min_step``, returning the smallest step tried.
    """
    if not (0.0 < shrink < 1.0):
        raise ParameterError(f"shrink must be in (0, 1), got {shrink!r}")
    if not (s0 > 0 and math.isfinite(s0)):
        raise ParameterError(f"s0 must be a positive finite number, got {s0!r}")
    s = float(s0)
    n = 0
    while True:
        fs = float(f(s))
        n += 1
        if math.isfinite(fs) and fs <= f0 + c * s * slope:
            return LineSearch(s, fs, n, True)
        if s * shrink < min_step:
            return LineSearch(s, fs, n, False)
        s *= shrink


@dataclass(frozen=True)
class Armijo:
    """The settings of :func:`backtracking` in a solve: ``c`` of the Armijo condition, the factor
    ``shrink`` per try and the smallest step ``min_step`` (all dimensionless)."""

    c: float = 1e-4
    shrink: float = 0.5
    min_step: float = 1e-8

    def __post_init__(self) -> None:
        if not (0.0 < self.shrink < 1.0 and 0.0 < self.c < 1.0 and self.min_step > 0):
            raise ParameterError(f"need 0 < shrink < 1, 0 < armijo < 1, min_step > 0; got {self.shrink!r}, "
                                 f"{self.c!r}, {self.min_step!r}")

    def search(self, f: Callable[[float], float], f0: float, slope: float, s0: float) -> LineSearch:
        """:func:`backtracking` with these settings."""
        return backtracking(f, f0, slope, s0, shrink=self.shrink, c=self.c, min_step=self.min_step)
