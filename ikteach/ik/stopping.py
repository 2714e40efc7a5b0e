"""When an IK iteration stops, and why: the one definition, for one solve and for a batch.

With ``|e_k|`` the error after iteration ``k`` (skeleton length units), ``gap = |t − p_0| − reach``
the distance a target lies beyond the chain's reach (``p_0`` its first pivot; ``−∞`` when the
root may translate), and a target *beyond reach* when ``gap > 10⁻⁹ · reach``:

====================  ==========================================================================
at the start          ``converged`` if ``|e_0| < tol``; else, if ``max_iter = 0``, the time-out
after step ``k``      ``numerical`` if ``|e_k|`` is not finite; ``converged`` if ``|e_k| < tol``;
                      else ``unreachable`` for a target beyond reach that is *slow* or within
                      ``tol`` of the bound (``|e_k| − gap < tol``); ``limits`` if *slow* with a
                      DOF at its joint limit; when the pose is *still* or ``patience`` iterations
                      brought no new best, the *stuck* reason; else at ``k = max_iter`` the
                      time-out
time-out              ``max_iter`` (``unreachable`` for a target beyond reach)
stuck                 ``unreachable`` (beyond reach), ``limits`` (a DOF at its limit), ``diverged``
                      (``|e_k| > |e_0|``), else ``stalled``
====================  ==========================================================================

* slow: ``|e_{k−window}| − |e_k| ≤ progress_tol · |e_k|`` (only once ``k ≥ window``);
* still: ``|Δθ| ≤ stall_tol · min(10⁶, 1 + |θ|)`` (radians);
* a new best: ``|e_k| < best · (1 − 10⁻⁹) − 10⁻¹⁵``;
* at a limit: some DOF within ``10⁻¹²`` of its lower or upper limit.

``singular`` and ``numerical`` also come from the step itself (the rule's formula does not exist,
or its ``Δθ`` is not finite). :class:`StopRule` evaluates these tests for one solve on Python
floats (:meth:`StopRule.at_start`, :meth:`StopRule.after_step`) and for many targets at once on
arrays (:meth:`StopRule.at_start_many`, :meth:`StopRule.after_step_many`); the tests pin the two
to each other.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal, Protocol, get_args

import numpy as np
from numpy.typing import NDArray

from ..errors import ParameterError

Array = NDArray[np.float64]
Bools = NDArray[np.bool_]
Reasons = NDArray[np.str_]
Bounds = tuple[Sequence[float], Sequence[float]]  # (lower, upper) joint limits of the chain DOF

Reason = Literal["converged", "max_iter", "stalled", "diverged", "unreachable", "limits", "singular",
                 "numerical"]
"""Why a solve ended: one of these eight names (:data:`REASONS` says what each means)."""

REASONS: dict[Reason, str] = {
    "converged": "the end point is within tol of the target",
    "max_iter": "stopped after max_iter iterations without reaching tol",
    "stalled": "the pose stopped changing before reaching tol (a local minimum or too small a step)",
    "diverged": "the error grew and did not come back down (the step is too large for this method?)",
    "unreachable": "the target is beyond the chain's reach; the pose found is the closest one",
    "limits": "the joint limits hold the chain away from the target",
    "singular": "the solver's formula does not exist at this Jacobian",
    "numerical": "the solver returned a non-finite Δθ; the last finite pose is returned",
}
assert set(REASONS) == set(get_args(Reason))

GO_ON = ""
"""The entry of :meth:`StopRule.after_step_many` for a target that keeps iterating."""

LIMIT_EPS = 1e-12   # radians (or length units): "at its limit"
BEST_REL, BEST_ABS = 1e-9, 1e-15  # a new best must beat the old one by this much
STILL_CAP = 1e6     # the stall test's scale 1 + |θ| is capped here


def at_limit(q: Sequence[float], lower: Sequence[float], upper: Sequence[float]) -> bool:
    """Whether some DOF of ``q`` is at (within ``10⁻¹²`` of) its lower or upper limit."""
    return any(v <= a + LIMIT_EPS or v >= b - LIMIT_EPS for v, a, b in zip(q, lower, upper, strict=True))


def held(q: Sequence[float], bounds: Bounds | None) -> bool:
    """Whether joint limits ``bounds = (lower, upper)`` are set and hold a DOF of ``q`` (:func:`at_limit`)."""
    return bounds is not None and at_limit(q, *bounds)


def at_limit_many(Q: Array, lower: Array, upper: Array) -> Bools:
    """:func:`at_limit` for each row of ``Q`` ``(N, n_dof)``."""
    return np.asarray(((Q <= lower + LIMIT_EPS) | (Q >= upper - LIMIT_EPS)).any(axis=1))


def improves(err: float, best: float) -> bool:
    """Whether ``err`` is a new best (lower than ``best`` by more than rounding)."""
    return err < best * (1.0 - BEST_REL) - BEST_ABS


def improves_many(err: Array, best: Array) -> Bools:
    """:func:`improves` per target."""
    return err < best * (1.0 - BEST_REL) - BEST_ABS


def stuck(beyond: bool, held: bool, err: float, err0: float) -> Reason:
    """Why a solve that stopped moving (or improving) ended where it did."""
    if beyond:
        return "unreachable"
    if held:
        return "limits"
    return "diverged" if err > err0 else "stalled"


def stuck_many(beyond: Bools, held: Bools, err: Array, err0: Array) -> Reasons:
    """:func:`stuck` per target."""
    return np.where(beyond, "unreachable", np.where(held, "limits", np.where(err > err0, "diverged", "stalled")))


def _count(v: object) -> bool:
    return isinstance(v, (int, np.integer)) and bool(v >= 0)


def _check(ok: bool, what: str, v: object) -> None:
    if not ok:
        raise ParameterError(f"{what}, got {v!r}")


@dataclass(frozen=True)
class Start:
    """What a solve knows before its first step, for :meth:`StopRule.after_step`: ``gap`` (length
    units; ``−∞`` when the root translates), whether the target is ``beyond`` reach, the chain's
    joint limits ``bounds = (lower, upper)`` (``None`` without limits) and the start error ``err0``."""

    gap: float
    beyond: bool
    bounds: Bounds | None
    err0: float


class ProgressLike(Protocol):
    """How far a solve has come, for :meth:`StopRule.after_step` (the solve's trace is one):
    ``iterations`` ``k`` (counting from 1), ``error_ago`` ``|e_{k−window}|`` (``inf`` while
    ``k < window``) and ``since_best`` (iterations since the last new best)."""

    @property
    def iterations(self) -> int: ...
    @property
    def error_ago(self) -> float: ...
    @property
    def since_best(self) -> int: ...


@dataclass(frozen=True)
class Progress:
    """A :class:`ProgressLike` given by value (for a test, or a loop of your own)."""

    iterations: int
    error_ago: float
    since_best: int


@dataclass(frozen=True)
class StopRule:
    """The stop settings of a solve: ``tol`` (length units), ``max_iter``, ``stall_tol`` (radians),
    ``patience`` (iterations without a new best; ``None``: never), ``window`` and
    ``progress_tol`` (the *slow* test); see the module's table for what each decides."""

    tol: float = 1e-3
    max_iter: int = 200
    stall_tol: float = 1e-12
    patience: int | None = 20
    window: int = 10
    progress_tol: float = 1e-4

    def __post_init__(self) -> None:
        _check(isinstance(self.tol, (int, float)) and math.isfinite(self.tol) and self.tol > 0,
               "tol must be a positive finite number", self.tol)
        _check(_count(self.max_iter), "max_iter must be a non-negative integer", self.max_iter)
        _check(_count(self.window), "window must be a non-negative integer", self.window)
        _check(self.patience is None or _count(self.patience), "patience must be None or a non-negative integer",
               self.patience)
        _check(isinstance(self.stall_tol, (int, float)) and self.stall_tol >= 0, "stall_tol must be a number >= 0",
               self.stall_tol)
        _check(isinstance(self.progress_tol, (int, float)) and self.progress_tol >= 0,
               "progress_tol must be a number >= 0", self.progress_tol)

    # -- one solve, Python floats ------------------------------------------------------------------
    def at_start(self, err: float, beyond: bool) -> Reason | None:
        """Before the first step: ``converged``, the time-out when ``max_iter = 0``, or ``None``."""
        if err < self.tol:
            return "converged"
        if self.max_iter <= 0:
            return "unreachable" if beyond else "max_iter"
        return None

    def after_step(self, err: float, moved: float, q: Sequence[float], progress: ProgressLike,
                   start: Start) -> Reason | None:
        """The reason to stop after step ``k = progress.iterations`` (counting from 1), or ``None``.

        ``err`` is ``|e_k|``, ``moved`` ``|Δθ|`` of this step, ``q`` the pose; ``progress`` gives
        ``|e_{k−window}|`` and the iterations since the last new best, ``start`` the gap, the
        joint limits (:func:`at_limit` is evaluated only when a test needs it) and ``|e_0|``.
        """
        if not math.isfinite(err):
            return "numerical"
        if err < self.tol:
            return "converged"
        slow = progress.error_ago - err <= self.progress_tol * err
        beyond, bounds = start.beyond, start.bounds
        if beyond and (err - start.gap < self.tol or slow):
            return "unreachable"
        if slow and held(q, bounds):
            return "limits"
        still = moved <= self.stall_tol * STILL_CAP and moved <= self.stall_tol * (1.0 + math.hypot(*q))
        if still or (self.patience is not None and progress.since_best >= self.patience):
            return stuck(beyond, held(q, bounds), err, start.err0)
        if progress.iterations >= self.max_iter:
            return "unreachable" if beyond else "max_iter"
        return None

    # -- many targets, arrays ----------------------------------------------------------------------
    def at_start_many(self, err: Array, beyond: Bools) -> Reasons:
        """:meth:`at_start` per target (:data:`GO_ON` where it steps on)."""
        out = np.full(err.shape, GO_ON, dtype="<U11")
        if self.max_iter <= 0:
            out[:] = np.where(beyond, "unreachable", "max_iter")
        out[err < self.tol] = "converged"
        return out

    def after_step_many(self, err: Array, it: int, err_ago: Array, gap: Array, beyond: Bools,
                        since_best: NDArray[np.int64], moved: Array, Q: Array, held: Bools,
                        err0: Array) -> Reasons:
        """:meth:`after_step` per target (``Q`` the poses ``(n, n_dof)``, ``held`` the at-limit
        flags, all ``False`` without limits); :data:`GO_ON` where the target iterates on."""
        with np.errstate(invalid="ignore"):  # a NaN/inf error is 'numerical' whatever the other tests say
            finite = np.isfinite(err)
            conv = finite & (err < self.tol)
            live = finite & ~conv
            slow = err_ago - err <= self.progress_tol * err
            far = live & beyond & ((err - gap < self.tol) | slow)
            live &= ~far
            lim = live & slow & held
            live &= ~lim
            still = moved <= self.stall_tol * STILL_CAP
            if still.any():  # |θ| only where the first half of the test holds
                still[still] = moved[still] <= self.stall_tol * (1.0 + np.linalg.norm(Q[still], axis=1))
            end = live & (still | (since_best >= self.patience if self.patience is not None else False))
            live &= ~end
            out = np.full(err.shape, GO_ON, dtype="<U11")
            for mask, why in ((~finite, "numerical"), (conv, "converged"), (far, "unreachable"), (lim, "limits")):
                if mask.any():
                    out[mask] = why
            if end.any():
                out[end] = stuck_many(beyond[end], held[end], err[end], err0[end])
            if it >= self.max_iter:
                out[live] = np.where(beyond[live], "unreachable", "max_iter")
        return out


@functools.lru_cache(maxsize=64)
def _cached(tol: float, max_iter: int, stall_tol: float, patience: int | None, window: int,
            progress_tol: float) -> StopRule:
    return StopRule(tol, max_iter, stall_tol, patience, window, progress_tol)


Stop = StopRule
"""The stop settings of a solve (another name of :class:`StopRule`): ``Stop(tol=1e-4, max_iter=50)``."""


def stop_rule(tol: float = 1e-3, max_iter: int = 200, stall_tol: float = 1e-12, patience: int | None = 20,
              window: int = 10, progress_tol: float = 1e-4) -> StopRule:
    """``StopRule(...)``, checked once per distinct setting (a solve is often run again and again
    with the same ones; the record is frozen, so sharing it is safe)."""
    try:
        return _cached(tol, max_iter, stall_tol, patience, window, progress_tol)
    except TypeError:  # an unhashable setting: StopRule says what is wrong with it
        return StopRule(tol, max_iter, stall_tol, patience, window, progress_tol)
