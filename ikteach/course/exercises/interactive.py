"""Exercises of notebook 7 (interactive reaching): is a target reachable, does a step size converge."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from ._check import Check, Hint, call, verdict

__all__ = ["check_reachable", "check_step_converges"]


def _bool(raw: Any, what: str) -> bool:
    if isinstance(raw, (bool, np.bool_)):
        return bool(raw)
    raise Hint(f"return True or False ({what}), got {type(raw).__name__} {raw!r}")


#: (fraction of the reach, reachable?) for the targets check_reachable tries
_REACH_CASES = ((0.5, True), (0.999, True), (1.0, True), (1.01, False), (3.0, False))


def _reach_rules(pivot: np.ndarray, targets: list[np.ndarray], reach: float) -> dict[str, list[bool]]:
    """What typical wrong rules answer for the targets (to name the mistake from the answers)."""
    d = [float(np.linalg.norm(t - pivot)) for t in targets]
    return {
        "strict": [x < reach for x in d],
        "squared": [x * x <= reach for x in d],
        "origin": [float(np.linalg.norm(t)) <= reach for t in targets],
        "reversed": [x >= reach for x in d],
    }


_REACH_HINTS = {
    "strict": "a target exactly at the reach is reachable (the chain stretched out): use ≤, not <",
    "squared": "you compared the squared distance |d|² with the reach (a length with a length²): compare "
               "|target − pivot| with the reach, or |d|² with reach²",
    "origin": "measure the distance from the pivot, |target − pivot|, not from the origin",
    "reversed": "your answers are the wrong way round: a target is reachable when it is NOT farther than the reach",
}


def check_reachable(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(pivot, target, reach) → bool``: ``|target − pivot| ≤ reach``."""

    def run() -> str:
        pivot = np.array([1.0, 2.0, -0.5])
        d = np.array([0.6, 0.0, 0.8])
        reach = 2.0
        targets = [pivot + frac * reach * d for frac, _ in _REACH_CASES]
        got = [_bool(call(fn, pivot.copy(), t.copy(), reach), "is the target within reach?") for t in targets]
        want = [w for _, w in _REACH_CASES]
        if got == want:
            return "distance from the pivot compared with the reach (≤), five cases"
        for rule, answers in _reach_rules(pivot, targets, reach).items():
            if got == answers:
                raise Hint(_REACH_HINTS[rule])
        frac, w = next((c for c, g in zip(_REACH_CASES, got, strict=True) if g != c[1]))
        if w:
            raise Hint(f"a target at {frac:g} × reach from the pivot is reachable; yours says no")
        raise Hint(f"a target at {frac:g} × reach from the pivot is NOT reachable; yours says it is")

    return verdict("check_reachable", run, quiet)


def check_step_converges(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(step) → bool``: whether ``θ ← θ + step · J⁺e`` converges for a linear chain, where the
    error is multiplied by ``(1 − step)`` each iteration: ``|1 − step| < 1``, i.e. ``0 < step < 2``."""

    def run() -> str:
        for s, want in [(0.1, True), (1.0, True), (1.5, True), (1.99, True), (2.0, False), (2.5, False),
                        (-0.5, False), (0.0, False)]:
            got = _bool(call(fn, s), "does the error shrink?")
            if got == want:
                continue
            if s in (1.5, 1.99):
                raise Hint(f"step {s} overshoots, but the error factor |1 − {s}| = {abs(1 - s):.2f} < 1 still "
                           "shrinks the error: only step ≥ 2 diverges")
            if s == 2.0:
                raise Hint("at step 2 the factor is |1 − 2| = 1: the error flips sign but never shrinks")
            if s in (0.0, -0.5):
                raise Hint(f"step {s} does not move towards the target (factor |1 − {s}| ≥ 1)")
            raise Hint(f"step {s}: the error factor is |1 − {s}| = {abs(1 - s):.2f}; "
                       f"it converges iff that is below 1")
        return "|1 − step| < 1 for eight step sizes"

    return verdict("check_step_converges", run, quiet)
