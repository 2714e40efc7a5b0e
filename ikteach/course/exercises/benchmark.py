"""Exercises of notebook 9 (the benchmark table): a success rate and a ranking of methods."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from ._check import Check, Hint, call, verdict

__all__ = ["check_success_rate", "check_ranking"]


def check_success_rate(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(errors, tol) → percent``: ``100 · (number of errors < tol) / len(errors)``; a NaN error
    (a failed solve) counts as a failure."""

    def run() -> str:
        cases = [(np.array([1e-5, 2e-3, 5e-4, 1e-2]), 1e-3, 50.0),
                 (np.array([1e-4] * 9 + [np.nan]), 1e-3, 90.0),
                 (np.array([3e-4, 4e-4, 1.0]), 1e-3, 200.0 / 3.0)]
        for err, tol, want in cases:
            raw = call(fn, err.copy(), tol)
            try:
                got = float(raw)
            except (TypeError, ValueError):
                raise Hint(f"return one number (a percentage), got {type(raw).__name__}") from None
            if abs(got - want) < 1e-9:
                continue
            if abs(got - want / 100) < 1e-9:
                raise Hint("that is a fraction between 0 and 1; the table shows percent (multiply by 100)")
            if abs(got - (100 - want)) < 1e-9:
                raise Hint("you counted the failures: a solve succeeded when its error is BELOW tol")
            if np.isnan(got):
                raise Hint("a NaN error made your result NaN: count it as a failure (NaN < tol is False)")
            ok_nonan = 100.0 * np.sum(err[np.isfinite(err)] < tol) / max(1, np.isfinite(err).sum())
            if abs(got - ok_nonan) < 1e-9:
                raise Hint("you left the NaN (failed) solves out of the count; they are failures, keep them in "
                           "the denominator")
            raise Hint(f"for errors {err.tolist()} and tol {tol} the success rate is {want:.4g} %, "
                       f"you returned {got:.4g}")
        return "percent of errors below tol, NaN counted as a failure"

    return verdict("check_success_rate", run, quiet)


def _rows() -> list[tuple[str, float, float]]:
    return [("transpose", 97.0, 4.3e-3), ("lm", 100.0, 3e-5), ("pinv", 99.5, 4e-4), ("ccd", 100.0, 1.4e-2),
            ("dls", 99.5, 4e-5)]


def check_ranking(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(rows) → names``: rows are ``(method, success_pct, seconds_per_solve)``; best first:
    higher success first, and among equal success the faster one first."""

    def run() -> str:
        for rows in (_rows(), _rows()[::-1]):
            raw = call(fn, list(rows))
            try:
                got = [str(x) for x in raw]
            except TypeError:
                raise Hint("return a list of method names, best first") from None
            want = [m for m, _, _ in sorted(rows, key=lambda r: (-r[1], r[2]))]
            if got == want:
                continue
            if got and not isinstance(raw[0], str) and not isinstance(raw[0], np.str_):
                raise Hint("return the method names (the first entry of each row), not the rows")
            if got == want[::-1]:
                raise Hint("your order is reversed: the best method (highest success, then fastest) comes first")
            by_time = [m for m, _, _ in sorted(rows, key=lambda r: r[2])]
            if got == by_time:
                raise Hint("you ranked by time only: a fast method that fails more often must rank lower; "
                           "sort by success first")
            by_succ_only = [m for m, _, _ in sorted(rows, key=lambda r: -r[1])]
            if got == by_succ_only:
                raise Hint("equal success rates must be ordered by time per solve (faster first)")
            raise Hint(f"expected {want}, got {got}")
        return "sorted by success (descending), ties by time per solve (ascending)"

    return verdict("check_ranking", run, quiet)
