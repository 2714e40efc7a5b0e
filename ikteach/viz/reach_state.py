"""The reach panel's state without widgets: target, settings, the last solve, messages.

Both views of :class:`ikteach.ReachPanel` (the browser view and the matplotlib fallback) keep their
numbers here, so the two cannot drift: what to solve (chain, target, settings), from which pose
(*warm start*: the pose shown; *compare*: the start pose), what the last solve returned, and what
the readout says. Nothing in this module draws or imports ipywidgets.

The solve of one change is :func:`ikteach.solve`,
``θ_{k+1} = θ_k + step · Δθ_k`` until ``|e_k| < tol`` (length units) or ``max_iter`` iterations
(S. R. Buss, *Introduction to Inverse Kinematics…*, 2004). A page without a kernel solves the same
problem itself (``static/ik.js``; see :mod:`ikteach.viz.page_link`).
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..analysis.targets import reachable_target
from ..errors import IKTeachError, ParameterError, TargetError
from ..ik.params import unit_scale
from ..ik.registry import DEFAULT_METHOD, METHODS, REGISTRY, Method, own_rule
from ..ik.result import IKResult
from ..ik.solve import solve
from ..kinematics.chain import Chain, default_chain_bones
from ..kinematics.fk import forward_kinematics
from ..model.skeleton import Pose, Skeleton

__all__ = ["ReachSettings", "ReachState", "fmt_number", "joint_points", "rule_name"]

Array = NDArray[np.float64]
ParamKey = Literal["method", "step", "lam", "tol", "max_iter"]
PARAM_KEYS: tuple[ParamKey, ...] = ("method", "step", "lam", "tol", "max_iter")
PARAM_NAMES = {"method": "method", "step": "step", "lam": "damping λ", "tol": "tol", "max_iter": "max iter"}


def fmt_number(v: float) -> str:
    """Plain ASCII number for readouts: ``0.000812``, ``1.5e-07``, ``12`` (no U+2212, no HTML)."""
    if not math.isfinite(v):
        return str(v)
    if v == int(v) and abs(v) < 1e15:
        return str(int(v))
    return f"{v:.4g}"


def rule_name(method: str | Callable[..., Array]) -> str:
    """A method's name in the panel: the name itself, or a Python rule's ``__name__``."""
    return method if isinstance(method, str) else str(getattr(method, "__name__", "rule"))


def joint_points(sk: Skeleton, theta: ArrayLike) -> Array:
    """The points a skeleton view draws, ``(frames, 1 + bones, 3)`` (or ``(1 + bones, 3)``): the
    root's start, then every bone's end point. Bone ``i`` is the segment from point
    ``parent(i) + 1`` (``0`` for the root) to point ``i + 1`` (see :func:`segment_starts`)."""
    fk = forward_kinematics(sk, np.asarray(theta, dtype=float))
    root = fk.start[..., :1, :]
    return np.concatenate([root, fk.end], axis=-2)


def segment_starts(sk: Skeleton) -> list[int]:
    """Index of each bone's start in :func:`joint_points` (its parent's end; the root's start)."""
    return [0 if p < 0 else int(p) + 1 for p in sk.parent]


@dataclass(frozen=True)
class ReachSettings:
    """The solver settings of the next solve: method, ``step`` (dimensionless), ``lam`` and ``tol``
    (length units), ``max_iter``; ``warm_start`` (solve from the pose shown, as a real-time loop
    would) or not (compare mode: parameter changes solve from the start pose); ``limits``."""

    method: str
    step: float
    lam: float
    tol: float
    max_iter: int
    warm_start: bool = False
    limits: bool = False


@dataclass
class ReachState:
    """What a reach panel shows and solves, without any widget.

    ``pose0`` the start pose (``reset`` returns to it), ``pose`` the pose shown, ``chain``,
    ``target`` (length units), ``settings``, ``result`` (the last :class:`ikteach.IKResult` or
    ``None``), ``messages`` (control → text of a rejected value), ``box`` the target's allowed box.
    """

    sk: Skeleton
    pose0: Pose
    chain: Chain
    target: Array
    settings: ReachSettings
    box: tuple[Array, Array]
    size: float
    solve_kw: dict[str, object] = field(default_factory=dict)
    rule: Callable[..., Array] | None = None
    pose: Pose = field(init=False)
    result: IKResult | None = field(default=None, init=False)
    messages: dict[str, str] = field(default_factory=dict, init=False)
    n_solves: int = field(default=0, init=False)
    last_solve_ms: float = field(default=float("nan"), init=False)

    def __post_init__(self) -> None:
        self.pose = self.pose0

    # -- construction ---------------------------------------------------------------------------
    @classmethod
    def build(cls, sk: Skeleton, pose: Pose | ArrayLike | None = None, start: str | None = "lowerback",
              end: str | None = "rfingers", method: str | Callable[..., Array] = DEFAULT_METHOD, *,
              target: ArrayLike | None = None,
              step: float = 1.0, lam: float = 0.1, tol: float = 1e-3, max_iter: int = 100,
              warm_start: bool = False, solve_kw: dict[str, object] | None = None) -> ReachState:
        """A state on ``sk`` at ``pose``; ``start``/``end`` fall back to :func:`default_chain_bones`;
        ``target`` defaults to a reachable point near the end bone. The target box holds the
        skeleton, the chain's reach around its first pivot and the target, padded by 10 %.
        ``method`` may be a Python function ``rule(J, e, **params)`` (:func:`ikteach.solve`): then
        its name is one more method the panel offers."""
        th = np.zeros(sk.n_dof) if pose is None else (pose.theta if isinstance(pose, Pose)
                                                      else np.asarray(pose, dtype=float))
        pose0 = Pose(sk, np.array(th, dtype=float))
        s, e = default_chain_bones(sk, start, end)
        chain = Chain(sk, start=s, end=e)
        fk0 = forward_kinematics(sk, pose0)
        lo, hi = fk0.bounding_box()
        size = float(np.max(hi - lo)) or 1.0
        t0 = (reachable_target(sk, pose0, s, e, spread=0.25) if target is None
              else np.asarray(target, dtype=float).reshape(3))
        pivot = fk0.start_of(chain.first_pivot)
        pad = 0.1 * size
        blo = np.minimum.reduce([lo, pivot - chain.reach, t0]) - pad
        bhi = np.maximum.reduce([hi, pivot + chain.reach, t0]) + pad
        kw = dict(solve_kw or {})
        limits = bool(kw.pop("limits", False))
        # 12 significant digits: 0.1 * R shows as 0.123, not 0.12300000000000001 (a change below 1e-12)
        step, lam, tol = (float(f"{float(v):.12g}") for v in (step, lam, tol))
        rule = method if callable(method) else None
        settings = ReachSettings(rule_name(method), step, lam, tol, int(max_iter), warm_start, limits)
        return cls(sk, pose0, chain, np.array(t0, dtype=float), settings, (blo, bhi), size, kw, rule)

    @property
    def methods(self) -> list[str]:
        """The methods the panel offers: :data:`ikteach.METHODS`, and the Python rule's name."""
        return [*METHODS, *([rule_name(self.rule)] if self.rule is not None else [])]

    def method_arg(self) -> str | Callable[..., Array]:
        """What :func:`ikteach.solve` gets as ``method``: the name, or the Python rule itself."""
        m = self.settings.method
        return self.rule if self.rule is not None and m == rule_name(self.rule) else m

    # -- validation -----------------------------------------------------------------------------
    def check(self, key: ParamKey, v: object) -> str | float | int:
        """``v`` as the setting ``key`` takes it, or a :class:`ParameterError` with the message to show."""
        if key == "method":
            if v not in self.methods:
                raise ParameterError(f"unknown method {v!r}")
            return str(v)
        try:
            f = float(v)  # type: ignore[arg-type]  # any object a text box may hold; TypeError caught
        except (TypeError, ValueError):
            raise ParameterError(f"{PARAM_NAMES[key]} must be a number, got {v!r}") from None
        good = getattr(self.settings, key)
        if not math.isfinite(f):
            raise ParameterError(f"{PARAM_NAMES[key]} must be a finite number, got {v!r}; keeping {good}")
        lo, hi, closed = self.bounds(key)
        if not ((lo <= f if closed else lo < f) and f <= hi):
            lo_s = f"[{fmt_number(lo)}" if closed else f"({fmt_number(lo)}"
            raise ParameterError(f"{PARAM_NAMES[key]} = {fmt_number(f)} is out of range {lo_s}, {fmt_number(hi)}]; "
                                 f"keeping {fmt_number(good)}")
        return int(f) if key == "max_iter" else f

    def bounds(self, key: ParamKey) -> tuple[float, float, bool]:
        """``(low, high, low_closed)`` of a control: ``λ`` by the registry's bounds of ``lam``, up to 10
        skeleton sizes in its unit (length); ``step`` in ``(0, 10]``, ``tol`` in ``(0, size/2]``."""
        if key == "lam":
            p = REGISTRY["dls"].param("lam")
            assert p is not None
            return p.low, min(p.high, 10.0 * unit_scale(p.unit, self.size)), not p.low_open
        return {"step": (0.0, 10.0, False), "tol": (0.0, 0.5 * self.size, False),
                "max_iter": (1.0, 100000.0, True)}[key]

    @property
    def method(self) -> Method:
        """The registry's entry of the chosen method (a Python rule's: unchecked, it takes what it gets)."""
        arg = self.method_arg()
        return own_rule(arg) if callable(arg) else REGISTRY[arg]

    def unused(self, key: str) -> str | None:
        """Why the chosen method does not use the control ``key`` (``step``, ``lam``), or ``None``."""
        m = self.method
        if key == "lam" and m.checked and m.param("lam") is None:
            own = f" (its parameters: {', '.join(m.param_names)})" if m.params else ""
            return f"{m.name} takes no λ{own}"
        if key == "step" and not m.stepping:
            return f"{m.name} takes no step: {m.summary}"
        return None

    def solve_settings(self) -> dict[str, object]:
        """The keywords of :func:`ikteach.solve` for the current settings: ``step`` and ``lam`` only
        for a method that takes them (:meth:`unused`)."""
        g = self.settings
        kw: dict[str, object] = {"method": self.method_arg(), "tol": g.tol, "max_iter": g.max_iter, "limits": g.limits}
        if self.unused("step") is None:
            kw["step"] = g.step
        if self.unused("lam") is None:
            kw["lam"] = g.lam
        return kw

    def check_target(self, t: ArrayLike) -> Array:
        """``t`` as a ``(3,)`` array inside :attr:`box`, or a :class:`TargetError` with the message."""
        a = np.asarray(t, dtype=float).reshape(3)
        if not np.all(np.isfinite(a)):
            raise TargetError(f"the target must be finite numbers, got ({', '.join(fmt_number(v) for v in a)}); "
                              "keeping the last good pose")
        lo, hi = self.box
        bad = (a < lo - 1e-12) | (a > hi + 1e-12)
        if bad.any():
            k = int(np.flatnonzero(bad)[0])
            raise TargetError(f"target {'xyz'[k]} = {fmt_number(a[k])} is outside the slider range "
                              f"[{fmt_number(lo[k])}, {fmt_number(hi[k])}]; keeping the last good pose")
        return a

    # -- changes --------------------------------------------------------------------------------
    def set_message(self, key: str, text: str | None) -> None:
        if text is None:
            self.messages.pop(key, None)
        else:
            self.messages[key] = text

    @property
    def message_text(self) -> str:
        """The messages now shown (plain text; empty when all values are good)."""
        return " | ".join(self.messages.values())

    def set_param(self, key: ParamKey, value: object) -> bool:
        """Take a new setting; ``False`` (and a message) when the value is rejected."""
        try:
            v = self.check(key, value)
        except ParameterError as exc:
            self.set_message(key, str(exc))
            return False
        self.set_message(key, None)
        self.settings = _replace(self.settings, key, v)
        return True

    def set_option(self, warm_start: bool | None = None, limits: bool | None = None) -> None:
        s = self.settings
        self.settings = ReachSettings(s.method, s.step, s.lam, s.tol, s.max_iter,
                                      s.warm_start if warm_start is None else bool(warm_start),
                                      s.limits if limits is None else bool(limits))

    def set_target(self, t: ArrayLike) -> bool:
        """Take a new target; ``False`` (and a message) when it is not finite or outside the box."""
        try:
            a = self.check_target(t)
        except TargetError as exc:
            self.set_message("target", str(exc))
            return False
        self.set_message("target", None)
        self.target = a
        return True

    def same_target(self, t: ArrayLike, within: float = 0.0) -> bool:
        """``t`` is the target already solved for: within ``within`` per axis (e.g. half a slider
        step: what a slider cannot tell apart), and at least ``1e-9`` of the skeleton's size."""
        atol = max(float(within), 1e-9 * self.size)
        return self.result is not None and bool(
            np.allclose(np.asarray(t, dtype=float), self.target, rtol=0, atol=atol))

    def set_chain(self, start: str, end: str) -> bool:
        try:
            ch = Chain(self.sk, start=start, end=end)
        except (IKTeachError, ValueError) as exc:
            self.set_message("chain", f"cannot use {start} → {end}: {exc}; "
                                      f"keeping {self.chain.start} → {self.chain.end}")
            return False
        self.set_message("chain", None)
        self.chain = ch
        return True

    # -- solving --------------------------------------------------------------------------------
    def solve(self, max_iter: int | None = None, *, from_start: bool = False) -> IKResult | None:
        """Solve for :attr:`target` from the pose shown (or from :attr:`pose0` with ``from_start``).

        Returns the result (also :attr:`result`), or ``None`` with a message when the solve fails
        or gives a non-finite pose; the pose shown is kept then."""
        start = self.pose0 if from_start else self.pose
        t0 = time.perf_counter()
        try:
            kw = self.solve_settings()
            if max_iter is not None:
                kw["max_iter"] = max_iter
            run: Callable[..., IKResult] = solve  # the keywords are checked by solve
            res = run(self.sk, start, self.target, chain=self.chain, record_poses=True, **kw, **self.solve_kw)
        except (IKTeachError, ValueError, np.linalg.LinAlgError) as exc:
            self.set_message("solve", f"the solve failed: {exc}; keeping the last good pose")
            return None
        self.last_solve_ms = 1e3 * (time.perf_counter() - t0)
        if not np.all(np.isfinite(res.pose.theta)):
            self.set_message("solve", "the solve produced a non-finite pose; keeping the last good pose")
            return None
        self.set_message("solve", None)
        self.result = res
        self.pose = res.pose
        self.n_solves += 1
        return res

    def resolve_after_param(self) -> IKResult | None:
        """The solve after a settings change: from the start pose (compare mode) unless warm start."""
        return self.solve(from_start=not self.settings.warm_start)

    def reset(self) -> None:
        """Back to the start pose; forget the last solve."""
        self.pose = self.pose0
        self.result = None

    def frame_theta(self, k: int) -> Array:
        """Pose ``k`` of the last solve's history (clamped to its range); the pose shown if none."""
        if self.result is None or self.result.history.poses is None:
            return np.array(self.pose.theta)
        poses = self.result.history.poses
        return np.array(poses[int(min(max(k, 0), len(poses) - 1))])

    def readout_parts(self) -> list[tuple[str, str]]:
        """``(name, text)`` of the readout: iterations, error, reason, method, time (none before a solve)."""
        res = self.result
        if res is None:
            return []
        return [("iterations", str(res.iterations)), ("error", fmt_number(res.error)), ("reason", str(res.reason)),
                ("method", res.method), ("time", f"{self.last_solve_ms:.1f} ms")]


def _replace(s: ReachSettings, key: ParamKey, v: str | float | int) -> ReachSettings:
    if key == "method":
        return dataclasses.replace(s, method=str(v))
    if key == "max_iter":
        return dataclasses.replace(s, max_iter=int(v))
    if key == "step":
        return dataclasses.replace(s, step=float(v))
    if key == "lam":
        return dataclasses.replace(s, lam=float(v))
    return dataclasses.replace(s, tol=float(v))
