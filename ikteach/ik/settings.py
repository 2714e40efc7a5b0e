"""A solve's settings as three frozen records, and the flat keywords that build them.

* :class:`~ikteach.ik.stopping.StopRule` (also called ``Stop``) -- when to stop: ``tol``,
  ``max_iter``, ``stall_tol``, ``patience``, ``window``, ``progress_tol``;
* :class:`Stepping` -- how a Jacobian method's ``Δθ`` becomes a move: ``step``, ``clamp_error``,
  ``clamp_angle``, ``line_search`` (an :class:`~ikteach.ik.linesearch.Armijo` or ``None``),
  ``jacobian``;
* :class:`~ikteach.ik.registry.MethodSetting` -- the method and its own parameters.

:func:`split` sorts the flat keywords of ``solve(..., tol=1e-4, lam=0.5, step=0.5)`` into them,
so the notebooks can keep writing them flat. A keyword that belongs to none is a
:class:`~ikteach.errors.ParameterError` naming the closest known one.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, cast

import numpy as np
from numpy.typing import NDArray

from ..errors import ParameterError
from .linesearch import Armijo
from .params import did_you_mean
from .problem import IKProblem
from .registry import Method, MethodSetting, all_param_names, method
from .step import JacobianFn, JacobianStep, Step, phi_of
from .stopping import StopRule, stop_rule

STOP_KEYS = tuple(f.name for f in dataclasses.fields(StopRule))
LINE_SEARCH_KEYS = ("armijo", "shrink", "min_step")


@dataclass(frozen=True)
class Stepping:
    """How a Jacobian method's ``Δθ`` moves the pose (:mod:`ikteach.ik.step`)::

        e ← e · min(1, clamp_error / |e|),  s = step · min(1, clamp_angle / max_k |step · Δθ_k|)

    ``step`` dimensionless (> 0), ``clamp_error`` length units, ``clamp_angle`` radians (``None``:
    no clamp); ``line_search`` an :class:`~ikteach.ik.linesearch.Armijo` (``s`` from a
    backtracking search) or ``None``; ``jacobian`` your own ``J(sk, theta, chain)`` or ``None``
    (the analytic one). The default is the plain ``θ ← θ + Δθ``."""

    step: float = 1.0
    clamp_error: float | None = None
    clamp_angle: float | None = None
    line_search: Armijo | None = None
    jacobian: JacobianFn | None = None

    def __post_init__(self) -> None:
        if isinstance(self.step, bool) or not (isinstance(self.step, (int, float)) and math.isfinite(self.step)
                                               and self.step > 0):
            raise ParameterError(f"step must be a positive finite number, got {self.step!r}")
        if self.line_search is not None and not isinstance(self.line_search, Armijo):
            raise ParameterError(f"line_search must be an Armijo(...) or None, got {self.line_search!r}")

    @property
    def plain(self) -> bool:
        """Whether these are the defaults (what a method without step settings accepts)."""
        return self == PLAIN


PLAIN = Stepping()
"""The default step settings: ``θ ← θ + Δθ``."""

STEPPING_KEYS = (*(f.name for f in dataclasses.fields(Stepping)), *LINE_SEARCH_KEYS)
CHAIN_KEYS = ("start", "end")


def _line_search(flag: object, kw: Mapping[str, Any]) -> Armijo | None:
    """The :class:`Armijo` of ``line_search=True`` / ``"backtracking"`` (``armijo=``, ``shrink=``,
    ``min_step=``), ``None`` for ``False``/``None``, an :class:`Armijo` as it is."""
    if isinstance(flag, Armijo):
        return flag
    if flag not in (False, None, True, "backtracking"):
        raise ParameterError(f"line_search must be False, True or 'backtracking', got {flag!r}")
    if not flag:
        return None
    return Armijo(kw.get("armijo", 1e-4), kw.get("shrink", 0.5), kw.get("min_step", 1e-8))


def stepping_of(base: Stepping | None, kw: Mapping[str, Any]) -> Stepping:
    """``base`` (default :class:`Stepping`) with the flat keywords ``kw`` (``step=``, ``line_search=``…)."""
    s = base or PLAIN
    if not kw:
        return s
    changes = {k: v for k, v in kw.items() if k in ("step", "clamp_error", "clamp_angle", "jacobian")}
    if "line_search" in kw or any(k in kw for k in LINE_SEARCH_KEYS):
        flag = kw.get("line_search", s.line_search is not None)
        changes["line_search"] = _line_search(flag, kw)
    return dataclasses.replace(s, **changes)


def stop_of(base: StopRule | None, kw: Mapping[str, Any]) -> StopRule:
    """``base`` (default :class:`StopRule`) with the flat keywords ``kw`` (``tol=``, ``max_iter=``…)."""
    if base is None:
        return stop_rule(**kw)  # checked once per distinct setting
    return dataclasses.replace(base, **kw) if kw else base


@dataclass(frozen=True)
class Settings:
    """The three records of one solve, and the chain's ``start``/``end`` when given flat."""

    method: MethodSetting
    stop: StopRule
    stepping: Stepping
    chain_kw: Mapping[str, Any]


def split(name: str | Method | MethodSetting | Callable[..., Any], stop: StopRule | None,
          stepping: Stepping | None, kw: Mapping[str, Any], *, where: str = "solve") -> Settings:
    """Sort flat keywords into the records; unknown ones are a :class:`ParameterError` (closest
    known name), step settings given to a method they do not apply to too."""
    groups: dict[str, dict[str, Any]] = {"stop": {}, "stepping": {}, "chain": {}, "method": {}}
    for k, v in kw.items():
        g = "stop" if k in STOP_KEYS else "stepping" if k in STEPPING_KEYS else "chain" if k in CHAIN_KEYS \
            else "method"
        groups[g][k] = v
    setting = method(name) if not groups["method"] else _method_with(name, groups["method"], where)
    steps = stepping_of(stepping, groups["stepping"])
    if not setting.method.stepping and not steps.plain:
        used = [k for k in STEPPING_KEYS if k in groups["stepping"]] or ["stepping"]
        raise ParameterError(f"{', '.join(used)}: the step settings apply to the Jacobian methods, not to "
                             f"{setting.name} ({setting.method.summary})")
    return Settings(setting, stop_of(stop, groups["stop"]), steps, groups["chain"])


def _method_with(name: str | Method | MethodSetting | Callable[..., Any], params: Mapping[str, Any],
                 where: str) -> MethodSetting:
    """``method(name, **params)``, with a :class:`ParameterError` for a name no one takes."""
    setting = method(name)
    if setting.method.checked:
        known = all_param_names() | set(STOP_KEYS) | set(STEPPING_KEYS) | set(CHAIN_KEYS)
        for k in params:
            if k not in known:
                raise ParameterError(f"{where}: {did_you_mean(k, known)}")
    return method(setting, **params)


def make_step(problem: IKProblem, setting: MethodSetting, stepping: Stepping) -> Step:
    """The step of ``solve(method=...)``: the method's own stepper, or :class:`JacobianStep` with
    its rule, its parameters and the step settings (all checked by :mod:`ikteach.ik.settings`)."""
    m, kw = setting.method, setting.params
    if m.rule is None:
        assert m.stepper is not None
        return m.stepper(problem, kw)
    if kw.get("phi") is not None:
        phi_of(kw["phi"], problem.chain.n_dof, "phi")
    secondary = cast("Callable[[NDArray[np.float64]], NDArray[np.float64]] | None", kw.pop("secondary", None))
    return JacobianStep(problem, m.rule, kw, step=float(stepping.step), clamp_error=stepping.clamp_error,
                        clamp_angle=stepping.clamp_angle, secondary=secondary, jacobian=stepping.jacobian,
                        search=stepping.line_search)
