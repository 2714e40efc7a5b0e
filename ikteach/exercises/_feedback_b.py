"""Feedback records for the exercise checkers of notebooks 6–10.

A checker never raises for a wrong answer: it returns a :class:`CheckResult` that is truthy when
the answer passed and whose text says what is wrong (a hint, not just "wrong"). Shown as the last
expression of a notebook cell it renders as one line.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray


@dataclass(frozen=True)
class CheckResult:
    """``passed`` and the ``message`` (the hint when it failed)."""

    name: str
    passed: bool
    message: str

    def __bool__(self) -> bool:
        return self.passed

    def __str__(self) -> str:
        return f"{'✔ passed' if self.passed else '✘ not yet'} — {self.name}: {self.message}"

    __repr__ = __str__

    def _repr_markdown_(self) -> str:
        return f"**{'✔ passed' if self.passed else '✘ not yet'}** — `{self.name}`: {self.message}"


def ok(name: str, message: str = "all cases agree with the reference") -> CheckResult:
    return CheckResult(name, True, message)


def fail(name: str, hint: str) -> CheckResult:
    return CheckResult(name, False, hint)


class Raised(Exception):
    """The student's function raised; carries the hint."""


def call(fn: Callable[..., Any], *args: Any) -> Any:
    """Call the student's function, turning an exception into a hint."""
    try:
        return fn(*args)
    except NotImplementedError:
        raise Raised("your function raises NotImplementedError: replace the placeholder with your code") from None
    except Exception as exc:  # noqa: BLE001 - any error in student code becomes a hint
        raise Raised(f"your function raised {type(exc).__name__}: {exc}") from None


def as_array(x: Any, shape: tuple[int, ...], what: str) -> NDArray[np.float64]:
    """``x`` as a float array of ``shape``, or :class:`Raised` with a hint."""
    if x is None:
        raise Raised(f"your function returned None: return {what}")
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise Raised(f"your function returned {type(x).__name__}, not numbers: return {what}") from None
    if a.shape != shape:
        if a.shape == shape[::-1] and len(shape) == 2:
            raise Raised(f"your result has shape {a.shape}, the transpose of the expected {shape}")
        raise Raised(f"your result has shape {a.shape}; expected {shape} ({what})")
    if not np.all(np.isfinite(a)):
        raise Raised("your result contains NaN or inf (a singular matrix inverted?)")
    return a


def close(a: Any, b: Any, rtol: float = 1e-6, atol: float = 1e-9) -> bool:
    return bool(np.allclose(a, b, rtol=rtol, atol=atol))


def wide_jacobian(seed: int, m: int = 3, n: int = 7) -> NDArray[np.float64]:
    return np.random.default_rng(seed).normal(size=(m, n))


def stretched_jacobian(eps: float = 1e-4) -> NDArray[np.float64]:
    """A 3 × 5 Jacobian of rank ≈ 2 (one singular value ``eps``): a nearly stretched chain."""
    rng = np.random.default_rng(11)
    U, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    V, _ = np.linalg.qr(rng.normal(size=(5, 5)))
    s = np.array([2.0, 0.7, eps])
    return (U * s) @ V[:3]
