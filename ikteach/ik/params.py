"""A method's parameters: what each means, its unit, its default and its bounds, checked once.

Every parameter a method of :mod:`ikteach.ik.registry` takes is a :class:`Param`. A number is
accepted when it is finite and inside its bounds ``[low, high]`` (``(low, high]`` with
``low_open``); the message of a refused one names the parameter, the bounds and the unit. A name
that no method takes is refused with the closest known one (:func:`did_you_mean`, by
:func:`difflib.get_close_matches`).

Units: ``length`` (skeleton length units), ``length²``, ``length/radian`` (a singular value of
``J``), ``radians`` and ``none`` (a pure number). :func:`unit_scale` says how a bound in these
units grows with the size of the skeleton (the panel bounds each box by it).
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Literal

from ..errors import ParameterError

Unit = Literal["length", "length²", "length/radian", "radians", "none"]
"""The unit of a parameter's value."""

Kind = Literal["number", "array", "function"]
"""A number (checked against the bounds), an array (``φ``) or a function (``secondary``)."""

_LENGTH_POWER: dict[Unit, int] = {"length": 1, "length²": 2, "length/radian": 1, "radians": 0, "none": 0}


def unit_scale(unit: Unit, size: float) -> float:
    """``size^p`` for a value in ``unit`` (``p`` its power of length): a bound of ``10`` lengths is
    ``10 · unit_scale("length", size)`` on a skeleton ``size`` long."""
    return float(size) ** _LENGTH_POWER[unit]


@dataclass(frozen=True)
class Param:
    """One parameter of a method: ``name`` (the keyword), ``meaning`` (a sentence), ``unit``, its
    ``default`` (``None``: absent unless given), bounds ``low``/``high`` (``low_open``: ``low`` itself
    is refused) and ``kind``. ``symbol`` is how the course writes it (``λ``, ``w̄``)."""

    name: str
    meaning: str
    unit: Unit
    default: float | None
    low: float = 0.0
    high: float = math.inf
    low_open: bool = False
    kind: Kind = "number"
    symbol: str = ""

    @property
    def label(self) -> str:
        """``"λ (length)"``: the symbol (or name) and unit, as a control shows it."""
        return f"{self.symbol or self.name} ({self.unit})"

    def bounds_text(self) -> str:
        """``"[0, inf) length"``: the accepted range and the unit, for messages and tables."""
        lo = f"({self.low:g}" if self.low_open else f"[{self.low:g}"
        hi = f"{self.high:g}]" if math.isfinite(self.high) else "inf)"
        return f"{lo}, {hi}" + ("" if self.unit == "none" else f" {self.unit}")

    def check(self, v: object, method: str) -> object:
        """``v`` if it is a value of this parameter, else a :class:`ParameterError` saying why."""
        if self.kind == "function":
            if not callable(v):
                raise ParameterError(f"{self.name} of {method} must be a function, got {v!r}")
            return v
        if self.kind == "array":
            return v
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ParameterError(f"{self.name} of {method} must be a finite number ({self.unit}), got {v!r}")
        if v < self.low or (self.low_open and v == self.low) or v > self.high:
            raise ParameterError(f"{self.name} = {v!r} of {method} is out of bounds: {self.bounds_text()}")
        return v


def did_you_mean(name: str, known: Iterable[str]) -> str:
    """``"`lamda`: did you mean `lam`?"`` (or the list of known names when none is close)."""
    names = sorted(set(known))
    close = difflib.get_close_matches(name, names, n=1, cutoff=0.6)
    if close:
        return f"`{name}`: did you mean `{close[0]}`?"
    return f"`{name}` is not a parameter; known: {', '.join(names)}"
