"""Exercise 11c: the homework's IK loop, ``θ ← θ + step · J⁺ e`` with ``e = t − x(θ)``, compared
with ``ikteach.solve(method="pinv")`` iteration by iteration.

A wrong loop is matched by its first errors against the wrong loops of the course's list
(:mod:`.catalogue`: 4, 6, 8, 9, 10, 17, 19, 20), run here with the library's pieces, else by its
symptom (the error grows, never changes, or one angle only moves).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NoReturn

import numpy as np

from ...ik.rules import pinv_matrix
from ...ik.solve import solve
from ...kinematics.fk import forward_kinematics
from ...kinematics.jacobian import jacobian
from ._check import Array, Check, Hint, array, call, close, verdict
from .catalogue import named
from .homework import problem

__all__ = ["check_ik_loop", "wrong_loop"]

#: how many errors of a wrong loop are compared with the student's
PREFIX = 6


def _reference(step: float, max_iter: int) -> tuple[Array, Array]:
    sk, theta, chain, target = problem()
    r = solve(sk, theta, target, chain=chain, method="pinv", step=step, tol=1e-3, max_iter=max_iter,
              patience=None, stall_tol=0.0)
    return r.history.error, r.pose.theta


def wrong_loop(kind: str, step: float, n: int = PREFIX) -> Array:
    """The first ``n + 1`` errors ``|t − x|`` of a loop with one mistake, on the homework problem:
    ``"radians"``/``"degrees"`` (the step converted, 4), ``"stale"`` (J once, 6), ``"target"``
    (e = t, 8), ``"sign"`` (e = x − t, 9), ``"first"``/``"last"`` (one joint, 10), ``"linear"``
    (e ← e − J Δθ, 17), ``"entries"`` (θ[:n] instead of θ[chain.dof], 20)."""
    sk, theta0, chain, t = problem()
    theta = theta0.copy()
    J0 = jacobian(sk, theta, chain)
    e = t - forward_kinematics(sk, theta).end_of(chain.end)
    out = [float(np.linalg.norm(e))]
    for _ in range(n):
        J = J0 if kind == "stale" else jacobian(sk, theta, chain)
        used = {"target": t, "sign": -e}.get(kind, e)
        d = step * (pinv_matrix(J, 1e-6) @ used)
        d = {"radians": np.radians(d), "degrees": np.degrees(d)}.get(kind, d)
        if kind in ("first", "last"):
            k = 0 if kind == "first" else -1
            theta[chain.dof[k]] += d[k]
        elif kind == "entries":
            theta[: chain.n_dof] += d
        else:
            theta[chain.dof] += d
        x = forward_kinematics(sk, theta).end_of(chain.end)
        e = e - J @ d if kind == "linear" else t - x
        out.append(float(np.linalg.norm(t - x)) if kind != "linear" else float(np.linalg.norm(e)))
    return np.array(out)


_KINDS = {
    "radians": ("degrees", "your error falls by 1 − step·π/180 per iteration: the step in radians was "
                           "converted with np.radians as if θ were in degrees; θ is in radians, add the step "
                           "as it is"),
    "degrees": ("degrees", "your steps are 180/π ≈ 57 times too long: you converted the step with np.degrees, "
                           "but θ (the pose vector) is in radians"),
    "stale": ("stale_jacobian", "your first update is right and the next ones differ: compute J(θ) again "
                                "inside the loop, after every update"),
    "target": ("target_for_error", "you used the target t as the error; e = t − x(θ) runs from the end point "
                                   "to the target"),
    "sign": ("error_sign", "your error grows: e = t − x points from the end point to the target, and the "
                           "update is θ ← θ + step · J⁺ e"),
    "first": ("one_joint", "only the chain's first angle moves: update every entry, "
                           "theta[chain.dof] += step * dtheta"),
    "last": ("one_joint", "only the chain's last angle moves: update every entry, "
                          "theta[chain.dof] += step * dtheta"),
    "linear": ("fk_not_recomputed", "your errors fall by exactly (1 − step) each time: the linear model "
                                    "e ← e − J Δθ, not the end point; compute x = FK(θ) after each update"),
    "entries": ("wrong_entries", "you updated theta[:n], the first entries of the pose vector (the root's); "
                                 "the chain's angles are theta[chain.dof]"),
}


def _named_loop(errors: Array, step: float) -> str | None:
    """The message of the wrong loop whose first errors are the student's, if any."""
    n = min(len(errors) - 1, PREFIX)
    if n < 1:
        return None
    for kind, (key, text) in _KINDS.items():
        if close(errors[: n + 1], wrong_loop(kind, step, n), rtol=1e-6):
            return named(key, text)
    return None


def _symptom(errors: Array, theta: Any, step: float, max_iter: int) -> None:
    """The mistakes told by a symptom rather than by a matching run."""
    _, theta0, chain, _ = problem()
    if len(errors) > 1 and errors[1] > errors[0] and errors[-1] > errors[0]:
        raise Hint(named("error_sign", _KINDS["sign"][1]))
    if len(errors) > 2 and np.ptp(errors) < 1e-12:
        raise Hint(named("fk_not_recomputed", "your error never changes: after each update compute x = FK(θ) "
                         "again (and update the chain's entries θ[chain.dof] of the array you pass to FK)"))
    if np.shape(theta) == np.shape(theta0):
        moved = np.flatnonzero(np.abs(np.asarray(theta, dtype=float) - theta0) > 1e-12)
        if len(moved) == 1:
            dof = dict(zip(chain.dof.tolist(), chain.dof_names, strict=True)).get(int(moved[0]))
            which = ".".join(dof) if dof else f"entry {int(moved[0])} of theta"
            raise Hint(named("one_joint", f"only {which} moved, one angle: update every chain angle, "
                             "theta[chain.dof] += step * dtheta"))
    ref1, _ = _reference(1.0, max_iter)
    if len(errors) == len(ref1) and close(errors, ref1, rtol=1e-6):
        raise Hint(named("full_step", f"your loop takes full steps (step 1): multiply J⁺e by step = {step:g}"))


def _loop_reason(errors: Array, theta: Any, want: Array, step: float, max_iter: int) -> NoReturn:
    if (why := _named_loop(errors, step)) is not None and not close(errors[:PREFIX], want[:PREFIX], rtol=1e-6):
        raise Hint(why)
    _symptom(errors, theta, step, max_iter)
    if len(errors) == len(want) - 1 and close(errors, want[1:], rtol=1e-6):
        raise Hint("your errors are right but the first is missing: errors starts with |e| before the first "
                   "update (iterations + 1 values)")
    if len(errors) == 3 * len(want):
        raise Hint("your errors hold 3 numbers per iteration: store the length |e| = np.linalg.norm(e), not e")
    if len(errors) > max_iter + 1:
        raise Hint(f"you made {len(errors) - 1} updates; stop after max_iter = {max_iter}")
    if abs(len(errors) - len(want)) == 1 and close(errors[: min(len(errors), len(want))], want[: len(errors)]):
        raise Hint(f"your errors are right but you made {len(errors) - 1} updates instead of {len(want) - 1}: "
                   "stop as soon as |e| < tol, and after at most max_iter updates (errors holds |e| before each "
                   "update and after the last: iterations + 1 values)")
    k = next((i for i in range(min(len(errors), len(want))) if not close(errors[i], want[i], rtol=1e-6)),
             min(len(errors), len(want)))
    raise Hint(f"your errors first differ from the library's at iteration {k} (step {step:g}): yours "
               f"{np.round(errors[k:k + 3], 5).tolist()}, the library's {np.round(want[k:k + 3], 5).tolist()}")


def check_ik_loop(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(sk, theta0, target, chain, jacobian, pinv, step, tol, max_iter) → (theta, errors)``: the
    homework's loop, compared with ``ikteach.solve(method="pinv")`` at step 0.5 (converges) and step
    0.05 with ``max_iter = 12`` (stops at the cap)."""

    def run() -> str:
        sk, theta0, chain, target = problem()
        for step, max_iter in ((0.5, 100), (0.05, 12)):
            want, want_theta = _reference(step, max_iter)
            th0 = theta0.copy()
            raw = call(fn, sk, th0, target.copy(), chain, jacobian, lambda J: pinv_matrix(J, 1e-6), step, 1e-3,
                       max_iter)
            if not isinstance(raw, tuple) or len(raw) != 2:
                raise Hint("return a pair (theta, errors): the final pose's theta and the list of |e|")
            if not np.array_equal(th0, theta0):
                raise Hint("your loop changed the theta0 it was given: start with theta = np.array(theta0, float)")
            errors = np.asarray(raw[1], dtype=float).ravel()
            if len(errors) != len(want) or not close(errors, want, rtol=1e-6, atol=1e-9):
                _loop_reason(errors, raw[0], want, step, max_iter)
            got_theta = array(raw[0], want_theta.shape, f"the full pose vector theta ({sk.n_dof} values)")
            if not close(got_theta, want_theta, rtol=1e-6, atol=1e-9):
                raise Hint("your errors are right but the theta you return is not the pose after the last update")
        return ("the same |e| at every iteration as ikteach.solve: step 0.5 converges, step 0.05 stops at "
                "max_iter")

    return verdict("check_ik_loop", run, quiet)
