"""What the checkers of notebooks 1–5 return, and the helpers they share.

A checker never raises for a wrong answer (so a notebook with an unfinished exercise still runs top
to bottom): it prints one line and returns a :class:`Check`, truthy when the answer passed, whose
``hint`` says what is wrong.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]


@dataclass(frozen=True)
class Check:
    """The verdict of ``check_<name>(fn)``: ``passed`` and the ``hint`` (what is right or wrong)."""

    name: str
    passed: bool
    hint: str

    def __bool__(self) -> bool:
        return self.passed

    def __str__(self) -> str:
        return f"{'✔ passed' if self.passed else '✘ not yet'} — {self.name}: {self.hint}"

    __repr__ = __str__


#: ``(file, line)`` of every ``raise Hint(...)`` that has run in this process. The tests read it to
#: show that each hint branch of each checker is reached by some wrong answer.
RAISED: set[tuple[str, int]] = set()


class Hint(Exception):
    """Raised inside a checker to stop at the first problem found; its text is the hint.

    Creating one records where it was raised (:data:`RAISED`).
    """

    def __init__(self, text: str) -> None:
        super().__init__(text)
        where = sys._getframe(1)  # the ``raise Hint(...)`` line (its first line when it spans several)
        RAISED.add((where.f_code.co_filename, where.f_lineno))


def verdict(name: str, run: Callable[[], str], quiet: bool = False) -> Check:
    """Run the checks in ``run`` (which returns the pass message or raises :class:`Hint`) and print."""
    try:
        res = Check(name, True, run())
    except Hint as h:
        res = Check(name, False, str(h))
    if not quiet:
        print(res)
    return res


def call(fn: Callable[..., Any], *args: Any) -> Any:
    """Call the student's function; an exception becomes a hint."""
    try:
        return fn(*args)
    except NotImplementedError:
        raise Hint("your function still raises NotImplementedError: replace the placeholder with your code") from None
    except Exception as exc:  # noqa: BLE001 - any error in student code becomes a hint
        raise Hint(f"your function raised {type(exc).__name__}: {exc}") from None


def array(x: Any, shape: tuple[int, ...], what: str) -> Array:
    """``x`` as floats of ``shape``, or a hint saying what came back instead."""
    if x is None:
        raise Hint(f"your function returned None: it should return {what}")
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise Hint(f"your function returned a {type(x).__name__}, not numbers: it should return {what}") from None
    if a.shape != shape:
        if len(shape) == 2 and a.shape == shape[::-1]:
            raise Hint(f"your result has shape {a.shape}: that is the transpose of the expected {shape} ({what})")
        raise Hint(f"your result has shape {a.shape}; expected {shape} ({what})")
    if not np.all(np.isfinite(a)):
        raise Hint("your result contains NaN or inf: did you invert a singular matrix?")
    return a


def close(a: Any, b: Any, rtol: float = 1e-7, atol: float = 1e-9) -> bool:
    return bool(np.shape(a) == np.shape(b) and np.allclose(a, b, rtol=rtol, atol=atol))

