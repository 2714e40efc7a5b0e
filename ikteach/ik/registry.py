"""The method registry: every IK method is one entry, and everything else reads it.

A :class:`Method` says its ``name``, a one-line ``summary``, the parameters it takes (each a
:class:`~ikteach.ik.params.Param`: meaning, unit, default, bounds), whether it needs the Jacobian
and how it steps: a Jacobian method holds its Δθ rule (:mod:`ikteach.ik.rules`; the driver then
takes ``θ ← clip(θ + s Δθ)``, :class:`~ikteach.ik.step.JacobianStep`), any other method a
``stepper(problem, params) -> Step`` of its own (CCD: :class:`~ikteach.ik.ccd.CCDStep`).
:func:`ikteach.solve`, :func:`ikteach.solve_batch`, the reach panel, the command line, the
notebooks and the docs' method table list and check methods only through :data:`REGISTRY`, so a
new method is one module and one :func:`register` call. ``SOLVERS`` (name → Δθ rule) and
``METHODS`` (every name) are live views of it, and :attr:`Method.colour` gives each method its
own colour for plots, however many there are.

:func:`method` turns a name and parameter values into a checked, frozen
:class:`MethodSetting`: an unknown keyword is a :class:`~ikteach.errors.ParameterError` naming the
closest known one, a parameter of another method says which methods take it, a value out of
bounds says the bounds and the unit.
"""

from __future__ import annotations

import colorsys
import dataclasses
import math
import warnings
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import cast, overload

from ..errors import ParameterError, UnknownMethodError
from . import rules as R
from .ccd import CCDStep
from .fabrik import FABRIKStep
from .params import Param, did_you_mean
from .problem import IKProblem
from .rules import Rule
from .step import Step

Stepper = Callable[[IKProblem, Mapping[str, object]], Step]
"""How a method without a Δθ rule steps: ``stepper(problem, params)`` returns its :class:`Step`."""

COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
           "#bcbd22", "#17becf", "#000000", "#c000c0")
"""The first twelve methods' colours (the lecture palette, :data:`ikteach.viz.style.PALETTE`)."""


def colour_of(i: int) -> str:
    """Colour of the ``i``-th registered method: :data:`COLOURS`, then hues a golden angle apart."""
    if i < len(COLOURS):
        return COLOURS[i]
    r, g, b = colorsys.hsv_to_rgb(((i - len(COLOURS)) * 0.618033988749895 + 0.11) % 1.0, 0.75, 0.8)
    return f"#{round(255 * r):02x}{round(255 * g):02x}{round(255 * b):02x}"


@dataclass(frozen=True)
class Method:
    """One IK method: its ``name``, ``summary`` (one line), ``params``, and how it steps -- a Δθ
    ``rule`` (a Jacobian method) or a ``stepper`` (any other). ``stepping``: whether the driver's
    step settings (``step``, ``clamp_error``, ``clamp_angle``, ``line_search``, ``jacobian``)
    apply; ``deprecated``: old keyword → its new name (accepted with a :class:`DeprecationWarning`);
    ``reference`` the paper; ``colour`` set by :func:`register` unless given; ``checked``: whether
    its keywords are checked against ``params`` (``False`` only for a user's own function, whose
    keywords pass through as they are)."""

    name: str
    summary: str
    params: tuple[Param, ...] = ()
    rule: Rule | None = None
    stepper: Stepper | None = None
    stepping: bool = True
    reference: str = ""
    deprecated: Mapping[str, str] = field(default_factory=dict)
    colour: str = ""
    checked: bool = True

    def __post_init__(self) -> None:
        if (self.rule is None) == (self.stepper is None):
            raise ParameterError(f"method {self.name!r} needs exactly one of rule= (Δθ) or stepper=")
        if not self.name or not self.name.isidentifier():
            raise ParameterError(f"a method's name must be an identifier, got {self.name!r}")

    @property
    def needs_jacobian(self) -> bool:
        """Whether each step needs ``J(θ)`` (a Jacobian method)."""
        return self.rule is not None

    @property
    def damped(self) -> bool:
        """Whether its Δθ is ``Jᵀ (J Jᵀ + d I)⁻¹ e`` with a known ``d`` (:func:`ikteach.solve_batch` runs it)."""
        return self.rule is not None and self.rule.damped

    def param(self, name: str) -> Param | None:
        """The parameter called ``name``, or ``None``."""
        return next((p for p in self.params if p.name == name), None)

    @property
    def param_names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.params)


class _Registry(Mapping[str, Method]):
    """Name → :class:`Method`, in registration order (a read-only mapping; :func:`register` adds)."""

    def __init__(self) -> None:
        self._methods: dict[str, Method] = {}

    def __getitem__(self, name: str) -> Method:
        try:
            return self._methods[name]
        except KeyError:
            raise UnknownMethodError(unknown_method(name, self._methods)) from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._methods)

    def __len__(self) -> int:
        return len(self._methods)

    def __repr__(self) -> str:
        return f"REGISTRY({', '.join(self._methods)})"


REGISTRY = _Registry()
"""Every method, by name (:func:`register` adds one, :func:`unregister` removes it)."""


def unknown_method(name: object, known: Iterable[str]) -> str:
    """The message for a method name that is not registered (with the closest one, if any)."""
    names = list(known)
    hint = did_you_mean(str(name), names) if isinstance(name, str) else ""
    close = hint.split(": ", 1)[1] + " " if "did you mean" in hint else ""
    return f"unknown method {name!r}; {close}choose one of {', '.join(names)}"


_BARE: dict[str, MethodSetting] = {}
"""``method(name)`` without parameters, by name (frozen, so shared; emptied by :func:`register`)."""


def register(m: Method, *, replace: bool = False) -> Method:
    """Add ``m`` to :data:`REGISTRY` (with its colour, when it has none) and return it as stored."""
    if m.name in REGISTRY._methods and not replace:
        raise ParameterError(f"a method called {m.name!r} is registered already (replace=True to replace it)")
    if not m.colour:
        i = list(REGISTRY._methods).index(m.name) if m.name in REGISTRY._methods else len(REGISTRY._methods)
        m = dataclasses.replace(m, colour=colour_of(i))
    REGISTRY._methods[m.name] = m
    _BARE.clear()
    return m


def unregister(name: str) -> None:
    """Remove the method ``name`` (a test's throw-away method, say)."""
    REGISTRY._methods.pop(name, None)
    _BARE.clear()


class _Solvers(Mapping[str, Rule]):
    """Name → Δθ rule of every Jacobian method in :data:`REGISTRY` (live)."""

    def __getitem__(self, name: str) -> Rule:
        m = REGISTRY._methods.get(name)
        if m is None:
            raise UnknownMethodError(unknown_method(name, self))
        if m.rule is None:
            raise UnknownMethodError(f"method {name!r} has no Δθ rule (it steps the pose itself); "
                                     f"the rules are {', '.join(self)}; ikteach.REGISTRY[{name!r}] is the method")
        return m.rule

    def __iter__(self) -> Iterator[str]:
        return (n for n, m in REGISTRY._methods.items() if m.rule is not None)

    def __len__(self) -> int:
        return sum(m.rule is not None for m in REGISTRY._methods.values())

    def __repr__(self) -> str:
        return f"SOLVERS({', '.join(self)})"


class _Names(Sequence[str]):
    """The names in :data:`REGISTRY` (live, a read-only sequence)."""

    @overload
    def __getitem__(self, i: int) -> str: ...
    @overload
    def __getitem__(self, i: slice) -> Sequence[str]: ...
    def __getitem__(self, i: int | slice | str) -> str | Sequence[str]:
        if isinstance(i, str):  # METHODS["lm"]: a name where a position goes
            raise TypeError(f"ikteach.METHODS is the sequence of method names ({', '.join(self)}), indexed by "
                            f"position; a method by name: ikteach.REGISTRY[{i!r}], its rule: ikteach.SOLVERS[{i!r}]")
        return tuple(REGISTRY._methods)[i]

    def __len__(self) -> int:
        return len(REGISTRY._methods)

    def __eq__(self, other: object) -> bool:
        return tuple(self) == (tuple(other) if isinstance(other, (tuple, list, _Names)) else other)

    def __hash__(self) -> int:
        return hash(tuple(self))

    def __repr__(self) -> str:
        return repr(tuple(self))


SOLVERS: Mapping[str, Rule] = _Solvers()
"""Name → Δθ rule (a callable :class:`~ikteach.ik.rules.Rule`) of every Jacobian method."""

METHODS: Sequence[str] = _Names()
"""Every ``method=`` that :func:`ikteach.solve` accepts, in registration order."""


def takes(name: str | Method | MethodSetting | Callable[..., object], param: str) -> bool:
    """Whether the method ``name`` takes the parameter ``param`` (a user's function: ``False``)."""
    if isinstance(name, MethodSetting):
        name = name.method
    if isinstance(name, str):
        name = REGISTRY[name]
    return isinstance(name, Method) and name.param(param) is not None


def all_param_names() -> set[str]:
    """Every parameter name (and deprecated alias) some registered method takes."""
    return {n for m in REGISTRY.values() for n in (*m.param_names, *m.deprecated)}


def takers(name: str) -> list[str]:
    """The methods that take the parameter ``name``."""
    return [m.name for m in REGISTRY.values() if name in m.param_names or name in m.deprecated]


@dataclass(frozen=True)
class MethodSetting:
    """A method and the values of its own parameters (checked; only those given, as
    ``(name, value)`` pairs), or a user's own ``rule(J, e, **params)`` (``method`` then is that
    function's :class:`~ikteach.ik.rules.Rule`, its parameters unchecked)."""

    method: Method
    values: tuple[tuple[str, object], ...] = ()

    @property
    def name(self) -> str:
        return self.method.name

    @property
    def params(self) -> dict[str, object]:
        """The values as keywords for the rule (or stepper)."""
        return dict(self.values)


def _check_one(m: Method, key: str, v: object) -> tuple[str, object]:
    """``(name, value)`` of one keyword given to method ``m`` (an old name renamed, with a warning)."""
    if key in m.deprecated:
        new = m.deprecated[key]
        warnings.warn(f"{m.name}: `{key}` is now called `{new}` (the old name goes in the next release)",
                      DeprecationWarning, stacklevel=4)
        key = new
    p = m.param(key)
    if p is None:
        who = takers(key)
        if who:
            raise ParameterError(f"`{key}` is a parameter of {', '.join(who)}, not of {m.name}"
                                 + (f" (which takes {', '.join(m.param_names)})" if m.params else
                                    " (which takes no parameter)"))
        raise ParameterError(did_you_mean(key, all_param_names() | set(m.param_names)))
    return key, p.check(v, m.name)


def method(name: str | Method | MethodSetting | Callable[..., object], **params: object) -> MethodSetting:
    """The checked :class:`MethodSetting` of ``name`` (a registered name, a :class:`Method`, a
    setting to add ``params`` to, or your own ``rule(J, e, **params)``) with ``params``.

    ``None`` means "not given" (the rule's default applies). Raises
    :class:`~ikteach.errors.ParameterError` for an unknown method, an unknown keyword (naming the
    closest known one), another method's parameter (naming the methods that take it), or a value
    out of bounds (with the bounds and the unit).
    """
    if not params and isinstance(name, str):  # the common case, once per solve: a name alone
        bare = _BARE.get(name)
        if bare is None:
            bare = _BARE[name] = MethodSetting(REGISTRY[name])
        return bare
    given = {k: v for k, v in params.items() if v is not None}
    if isinstance(name, MethodSetting):
        base, m = name.params, name.method
    elif isinstance(name, Method):
        base, m = {}, name
    elif isinstance(name, str):
        base, m = {}, REGISTRY[name]
    elif callable(name):
        base, m = {}, own_rule(name)
    else:
        raise ParameterError(f"method must be a name, a Method or a function, got {name!r}")
    if not m.checked:  # a user's function: its keywords pass as they are
        return MethodSetting(m, tuple({**base, **given}.items()))
    out = dict(base)
    for k, v in given.items():
        key, val = _check_one(m, k, v)
        out[key] = val
    return MethodSetting(m, tuple(out.items()))


def own_rule(fn: Callable[..., object]) -> Method:
    """A user's own ``rule(J, e, **params)`` as an unregistered, unchecked Jacobian :class:`Method`."""
    rule = R.as_rule(cast("Callable[..., R.Array]", fn))
    return Method(rule.name if rule.name.isidentifier() else "custom", "your own Δθ rule", rule=rule,
                  checked=False)


def methods_table() -> str:
    """The registry as a Markdown table (the docs' method table is this text): name, what it is,
    whether it needs ``J``, its parameters with unit, default and bounds, and the reference."""
    rows = ["| method | what it is | needs J | parameters: default, bounds and unit | reference |",
            "| --- | --- | --- | --- | --- |"]
    for m in REGISTRY.values():
        ps = "; ".join(f"`{p.name}` = {p.default:g} in {p.bounds_text()}"
                       if p.kind == "number" and p.default is not None else f"`{p.name}` ({p.kind}, {p.unit})"
                       for p in m.params) or "—"
        rows.append(f"| `{m.name}` | {m.summary} | {'yes' if m.needs_jacobian else 'no'} | {ps} | {m.reference} |")
    return "\n".join(rows) + f"\n\nThe default method everywhere (`solve`, `solve_batch`, `reach_in_motion`, the " \
        f"panel, the command line) is `{DEFAULT_METHOD}`.\n"


def _jacobian(rule: Rule, summary: str, *params: Param, reference: str = "",
              deprecated: Mapping[str, str] | None = None) -> Method:
    return Method(rule.name, summary, tuple(params), rule=rule, reference=reference, deprecated=deprecated or {})


def _ccd_stepper(problem: IKProblem, params: Mapping[str, object]) -> Step:
    return CCDStep(problem)


def _fabrik_stepper(problem: IKProblem, params: Mapping[str, object]) -> Step:
    return FABRIKStep(problem)


LAM = Param("lam", "damping λ: larger means smaller, smoother steps near a singularity", "length", 0.1,
            symbol="λ")
PINV_TOL = Param("pinv_tol", "singular values of J at or below it are treated as zero", "length/radian", 1e-6,
                 symbol="σ_min")
BUSS = "Buss 2004"

for _m in (
    _jacobian(R.transpose, "Jacobian transpose, Buss's step length α", reference="Buss 2004, eq. 6"),
    _jacobian(R.pinv, "pseudoinverse J⁺ e by a thin SVD", PINV_TOL, reference="Buss 2004, eq. 8"),
    _jacobian(R.lstsq, "minimum-norm least squares (LAPACK gelsd)", reference="Buss 2004, eq. 8"),
    _jacobian(R.numpy_pinv, "numpy.linalg.pinv(J) @ e", reference="Buss 2004, eq. 8"),
    _jacobian(R.normal, "right pseudoinverse from the normal equations Jᵀ(J Jᵀ)⁻¹ e",
              reference="Buss 2004, eq. 8"),
    _jacobian(R.dls, "damped least squares Jᵀ(J Jᵀ + λ² I)⁻¹ e", LAM, reference="Wampler 1986; Buss 2004, eq. 11"),
    _jacobian(R.dls_svd, "damped least squares, SVD form", LAM, reference="Buss 2004, eq. 10"),
    _jacobian(R.sdls, "selectively damped least squares", Param(
        "gamma_max", "largest change of any angle in one step", "radians", math.pi / 4, low_open=True, symbol="γ_max"),
        reference="Buss & Kim 2005"),
    _jacobian(R.lm_sugihara, "Levenberg–Marquardt, damping ½eᵀe + w̄", Param(
        "wbar", "damping floor w̄ (about 1e-3 · length²)", "length²", 1e-3, symbol="w̄"), reference="Sugihara 2011"),
    _jacobian(R.lm_chan, "Levenberg–Marquardt, damping μ · ½eᵀe", Param(
        "mu", "damping factor μ on ½eᵀe (a pure number)", "none", 1.0, symbol="μ"),
        reference="Chan & Lawrence 1988", deprecated={"lam": "mu"}),
    _jacobian(R.pinv_nullspace, "pseudoinverse plus a secondary goal in the null space", PINV_TOL,
              Param("phi", "the change a secondary goal wants (n values)", "radians", None, kind="array", symbol="φ"),
              Param("secondary", "φ(θ_chain) → the change a secondary goal wants, each iteration", "radians", None,
                    kind="function"), reference="Buss 2004, eq. 9"),
    Method("ccd", "cyclic coordinate descent: each DOF set exactly, end to start", stepper=_ccd_stepper,
           stepping=False, reference="Wang & Chen 1991; Buss 2004, §6"),
    Method("fabrik", "forward and backward reaching on the joints, each bone's DOF recovered",
           stepper=_fabrik_stepper, stepping=False, reference="Aristidou & Lasenby 2011"),
):
    register(_m)
del _m

DEFAULT_METHOD = "dls"
"""The method :func:`ikteach.solve`, :func:`ikteach.solve_batch`, :func:`ikteach.reach_in_motion`,
the panel and the command line use when none is given."""
