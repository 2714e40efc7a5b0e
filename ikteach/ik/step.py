"""One iteration's move of the pose: a Jacobian rule's ``Δθ`` (or a method's own step), sized and clipped.

For a Jacobian rule (Buss 2004, §4)::

    e  ← e · min(1, D_max / |e|)       (clamp_error = D_max, when given)
    Δθ = rule(J(θ), e, **params)       (a rule from SOLVERS, or your own function)
    s  = step · min(1, clamp_angle / max_k |step · Δθ_k|)
    θ  ← clip(θ + s Δθ, lower, upper)  (joint limits, when limits=True)

With ``line_search`` the step ``s`` is the one a backtracking (Armijo) search accepts, starting
from the ``s`` above. A rule of the damped form ``Δθ = Jᵀ (J Jᵀ + d I)⁻¹ e`` (its
:attr:`~ikteach.ik.rules.Rule.damping` gives ``d``) is computed for one effector on Python floats
(:func:`~ikteach.ik.rules.damped_step3`): the same numbers as the rule, without NumPy's per-call
overhead. A step that cannot be taken raises :class:`Halt` with the reason.
Lengths in skeleton units, angles in radians, ``step`` and ``s`` dimensionless.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from operator import mul
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from ..errors import ParameterError, PoseError
from ..kinematics.chain import Chain
from ..model.skeleton import Skeleton
from .linesearch import Armijo
from .problem import IKProblem
from .rules import Rule, SingularJacobianError, damped_step3
from .stopping import Reason

Array = NDArray[np.float64]
Rows = list[list[float]]
JacobianFn = Callable[[Skeleton, Array, Chain], Array]


class Halt(Exception):
    """The step cannot be taken: ``reason`` (``None``: no step lowers the error, and the stop rule
    says why the solve is stuck) and a message in words."""

    def __init__(self, reason: Reason | None, message: str) -> None:
        super().__init__(message)
        self.reason = reason
        self.message = message


class Step(Protocol):
    """``step(q, e, err, J) -> (q_new, |q_new − q|, s)``: one move from the chain DOF ``q`` with
    error ``e`` (``err = |e|``) and Jacobian rows ``J`` (``None`` unless :attr:`needs_jacobian`)."""

    name: str
    needs_jacobian: bool

    def __call__(self, q: list[float], e: list[float], err: float, J: Rows | None) -> tuple[list[float], float, float]:
        ...


def _clip(q: list[float], lo: list[float], hi: list[float]) -> list[float]:
    """``clip(q, lower, upper)`` on floats (``±inf`` where a DOF has no limit)."""
    return [min(max(v, a), b) for v, a, b in zip(q, lo, hi, strict=True)]


class JacobianStep:
    """``θ ← clip(θ + s Δθ)`` with ``Δθ = rule(J, e, **params)`` (the module's equations)."""

    needs_jacobian = True

    def __init__(self, problem: IKProblem, rule: Rule, params: dict[str, object], *, step: float,
                 clamp_error: float | None, clamp_angle: float | None, secondary: Callable[[Array], Array] | None,
                 jacobian: JacobianFn | None, search: Armijo | None) -> None:
        self.problem, self.rule, self.params = problem, rule, params
        self.step, self.clamp_error, self.clamp_angle = step, clamp_error, clamp_angle
        self.secondary, self.jacobian, self.search = secondary, jacobian, search
        self.name = rule.name + (" + backtracking" if search is not None else "")
        one = problem.chain.n_effectors == 1 and jacobian is None
        self.damping = rule.damping if one else None  # the 3×3 fast path on floats
        self.needs_jacobian = jacobian is None  # the kernel's analytic J, else the user's function
        self.lo: list[float] = problem.chain.lower.tolist() if problem.limits else []  # empty: no limits
        self.hi: list[float] = problem.chain.upper.tolist() if problem.limits else []
        self.target = problem.target.reshape(-1).tolist() if search is not None else []  # for the line search
        self.plain = clamp_angle is None and search is None and not problem.limits  # s = step, no clip

    def __call__(self, q: list[float], e: list[float], err: float, J: Rows | None) -> tuple[list[float], float, float]:
        if self.jacobian is not None:
            J = self.users_jacobian(q, len(e))
        assert J is not None
        ce = self.clamp_error
        e_rule = e if ce is None or err <= ce else [v * (ce / err) for v in e]
        dq = None
        if self.damping is not None:  # Jᵀ (J Jᵀ + d I)⁻¹ e on floats; None when not positive definite
            dq = damped_step3(J, e_rule, float(self.damping(e_rule[0] * e_rule[0] + e_rule[1] * e_rule[1]
                                                            + e_rule[2] * e_rule[2], **self.params)))
        if dq is None:
            dq = self.delta(J, e_rule, q)
        if self.plain:  # θ ← θ + step · Δθ
            size = math.hypot(*dq)
            if not math.isfinite(size):
                raise Halt("numerical", "the solver returned NaN or inf")
            s = self.step
            q_new = [a + b for a, b in zip(q, dq, strict=True)] if s == 1.0 else [a + s * b for a, b in
                                                                                  zip(q, dq, strict=True)]
            return q_new, abs(s) * size, s
        return self.sized(q, e, err, J, dq)

    def users_jacobian(self, q: list[float], n_rows: int) -> Rows:
        """The user's ``jacobian(sk, theta, chain)`` at ``q``, its shape checked: a library rule needs
        one column per chain DOF; a rule of the user's own may read a J of its own layout (notebook
        10's mistake 7: three columns per bone), as long as its Δθ has one entry per chain DOF
        (checked in :meth:`delta`) and no line search multiplies J Δθ."""
        assert self.jacobian is not None
        p = self.problem
        Ju = np.asarray(self.jacobian(p.skeleton, p.kinematics.full_theta(q), p.chain), dtype=float)
        own_layout = self.rule.own and self.search is None and Ju.ndim == 2 and Ju.shape[0] == n_rows
        if Ju.shape != (n_rows, len(q)) and not own_layout:
            raise ParameterError(f"your jacobian returned J of shape {Ju.shape}; expected {(n_rows, len(q))} "
                                 "(3 rows per effector, one column per chain DOF)")
        rows: Rows = Ju.tolist()
        return rows

    def sized(self, q: list[float], e: list[float], err: float, J: Rows, dq: list[float]
              ) -> tuple[list[float], float, float]:
        """``θ ← clip(θ + s Δθ)`` with ``s`` clamped by ``clamp_angle`` and/or found by the line search."""
        _finite(dq)
        s = self.step
        if self.clamp_angle is not None and s * max(map(abs, dq)) > self.clamp_angle:
            s *= self.clamp_angle / (s * max(map(abs, dq)))
        if self.search is not None:
            s = self.backtrack(q, e, err, J, dq, s)
        q_new = [a + s * b for a, b in zip(q, dq, strict=True)]
        if self.lo:
            q_new = _clip(q_new, self.lo, self.hi)
            return q_new, math.dist(q_new, q), s
        return q_new, abs(s) * math.hypot(*dq), s

    def delta(self, J: Rows, e: list[float], q: list[float]) -> list[float]:
        """``Δθ = rule(J, e, **params)`` by the rule itself, on NumPy arrays, as floats (``phi =
        secondary(q)`` given to the rule too)."""
        kw = self.params if self.secondary is None else {**self.params, "phi": phi_of(self.secondary(np.array(q)),
                                                                                       len(q), "secondary returned φ")}
        try:
            out = np.asarray(self.rule(np.asarray(J, dtype=float), np.array(e), **kw), dtype=float)
        except (SingularJacobianError, np.linalg.LinAlgError) as exc:
            raise Halt("singular", str(exc)) from None
        if out.shape != (len(q),):
            raise ParameterError(f"the solver returned Δθ of shape {out.shape}; expected {(len(q),)}")
        return out.tolist()  # type: ignore[no-any-return]  # numpy stubs: tolist() of a float64 array is Any

    def backtrack(self, q: list[float], e: list[float], err: float, J: Rows, dq: list[float], s: float) -> float:
        """The step ``s' ≤ s`` the Armijo search accepts along ``Δθ`` (slope ``g = −eᵀ J Δθ / |e|``)."""
        assert self.search is not None
        slope = -sum(map(mul, e, [sum(map(mul, row, dq)) for row in J])) / err
        if not slope < 0:
            raise Halt(None, "Δθ is not a descent direction for |e| (slope ≥ 0)")
        ls = self.search.search(lambda s_: self.error_after(q, dq, s_), err, slope, s)
        if not ls.accepted:
            raise Halt(None, f"no step ≥ {self.search.min_step:g} decreases the error enough (Armijo condition)")
        return ls.s

    def error_after(self, q: list[float], dq: list[float], s: float) -> float:
        """``|t − x(clip(θ + s Δθ))|``."""
        q_new = [a + s * b for a, b in zip(q, dq, strict=True)]
        if self.lo:
            q_new = _clip(q_new, self.lo, self.hi)
        x, _ = self.problem.kinematics.point_rows(q_new, jac=False)
        return math.hypot(*[a - b for a, b in zip(self.target, x, strict=True)])


def phi_of(phi: object, n: int, what: str) -> Array:
    """``φ`` as ``n`` floats (radians, one per chain DOF), or a :class:`~ikteach.errors.PoseError`."""
    a = np.asarray(phi, dtype=float)
    if a.shape != (n,):
        raise PoseError(f"{what} of shape {a.shape}; the chain has {n} DOF, so expected ({n},)")
    return a


def _finite(dq: list[float]) -> list[float]:
    if not math.isfinite(math.hypot(*dq)):
        raise Halt("numerical", "the solver returned NaN or inf")
    return dq
