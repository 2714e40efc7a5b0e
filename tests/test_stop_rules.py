"""Each stop rule of :func:`ikteach.solve` pinned by what it does, at its documented threshold.

Every case runs ``ikteach.solve`` on a one-link arm (length ``L``, ``rz``) whose step is scripted:
the rule :func:`toward` turns the link by the angle ``δ`` between the end point and the target's
azimuth, and ``step=ρ`` takes a fraction of it, so ``δ_k = (1 − ρ)^k δ_0``, ``|Δθ_k| = ρ |δ_k|``
and ``|e_k|`` follows in closed form. Each threshold is then met by two cases, one just inside
(0.75 ×) and one just outside (1.5 ×), so that changing the threshold (or a count) by a factor of
2 either way changes a reason or an iteration count that the test asserts; where the expected
stop is read from a reference run, the test also checks that thresholds 2 × and ½ × away would
stop elsewhere. The thresholds are the documented ones (:mod:`ikteach.ik.stopping`):
``tol = 1e-3``, ``max_iter = 200``, ``stall_tol = 1e-12`` (and the cap ``1e6`` on ``1 + |θ|``),
``patience = 20``, ``window = 10``, ``progress_tol = 1e-4``, a new best below ``best·(1 − 1e-9)
− 1e-15``, a DOF at its limit within ``1e-12``, beyond reach when ``gap > 1e-9 · reach``, and
``normal`` singular when ``cond(J Jᵀ) > 1e12``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import ikteach as ik

INSIDE, OUTSIDE = 0.75, 1.5  # a case just inside a threshold and one just outside it


def arm(dofs: tuple[str, ...] = ("rz",), limits: list[tuple[float, float]] | None = None,
        length: float = 1.0) -> tuple[ik.Skeleton, ik.Chain]:
    sk = ik.serial_chain([length], dofs=[dofs], limits=[limits] if limits is not None else None)
    return sk, ik.Chain(sk, end="link1")


def toward(col: int = 0):
    """The scripted rule: ``Δθ_col = δ``, the signed angle (about z) from the end point to the
    target's azimuth; the column of ``rz`` is ``z × x = (−x_y, x_x, 0)``, so ``x`` is read from ``J``."""
    def rule(J: np.ndarray, e: np.ndarray, **_: object) -> np.ndarray:
        cx, cy = J[1, col], -J[0, col]
        tx, ty = cx + e[0], cy + e[1]
        out = np.zeros(J.shape[1])
        out[col] = math.atan2(cx * ty - cy * tx, cx * tx + cy * ty)
        return out
    return rule


def on_circle(angle: float, radius: float = 1.0, z: float = 0.0) -> tuple[float, float, float]:
    return (radius * math.cos(angle), radius * math.sin(angle), z)


def run(step: float, delta0: float = 1.0, theta0: float = 0.0, radius: float = 1.0, **kw: object) -> ik.IKResult:
    sk, ch = arm()
    return ik.solve(sk, [theta0], on_circle(theta0 + delta0, radius), ch, method=toward(), step=step, **kw)


def first(errors: np.ndarray, test) -> int:
    return next(k for k in range(len(errors)) if test(k))


# -- converged: |e_k| < tol ---------------------------------------------------------------------------


def test_converged_at_the_first_error_below_the_default_tol() -> None:
    ref = run(0.4, tol=1e-300, patience=None, max_iter=40)  # |e| falls by 0.6 per iteration
    errors = ref.history.error
    k = {tol: first(errors, lambda i, t=tol: errors[i] < t) for tol in (5e-4, 1e-3, 2e-3)}
    assert len(set(k.values())) == 3  # a tol 2 × or ½ × away stops elsewhere
    res = run(0.4)
    assert (res.reason, res.iterations, res.success) == ("converged", k[1e-3], True)
    assert res.error == errors[k[1e-3]] < 1e-3


def test_converged_is_strictly_below_tol_at_the_start_and_after_a_step() -> None:
    errors = run(0.4, tol=1e-300, patience=None, max_iter=12).history.error
    assert run(0.4, tol=float(errors[5])).iterations == 6  # |e_5| = tol is not below it
    assert run(0.4, tol=float(np.nextafter(errors[5], 1.0))).iterations == 5
    at_start = run(0.4, tol=float(np.nextafter(errors[0], 1.0)))
    assert (at_start.reason, at_start.iterations) == ("converged", 0)
    assert run(0.4, tol=float(errors[0])).iterations == 1


# -- max_iter ------------------------------------------------------------------------------------------


def test_max_iter_default_200_and_as_given() -> None:
    res = run(0.005)  # |e| falls by 0.5 % an iteration: a new best every time, far from tol
    assert (res.reason, res.iterations) == ("max_iter", 200)
    assert np.all(np.diff(res.history.error) < 0) and res.error > 0.3
    assert (run(0.005, max_iter=37).reason, run(0.005, max_iter=37).iterations) == ("max_iter", 37)
    zero = run(0.005, max_iter=0)
    assert (zero.reason, zero.iterations) == ("max_iter", 0)


# -- patience, and what a new best is -----------------------------------------------------------------


def _rel_step(f: float, delta0: float = 0.5) -> float:
    """The step that lowers |e| by ``f · 10⁻⁹`` of itself per iteration (``|e| = 2 sin(δ/2)``)."""
    return f * 1e-9 / ((delta0 / 2) / math.tan(delta0 / 2))


# |e| falls by a fraction d of itself per iteration; a new best needs the fall since the last one
# to pass 1e-9 |e| + 1e-15, i.e. m ≈ 1e-9 / d iterations. With d = 1e-9 / (20 g): g = 1.5 gives
# m = 30 > patience (it stops after 20), g = 0.75 gives m = 15 (a new best every 15: it runs on).
SLOW_FALL, FAST_FALL = 1 / (20 * OUTSIDE), 1 / (20 * INSIDE)


def test_patience_default_20_iterations_without_a_new_best() -> None:
    res = run(_rel_step(SLOW_FALL), delta0=0.5, max_iter=100)  # lower, but not by a new best's margin
    assert (res.reason, res.iterations) == ("stalled", 20)
    assert res.history.error[-1] < res.history.error[0]
    assert run(_rel_step(SLOW_FALL), delta0=0.5, patience=7).iterations == 7
    never = run(_rel_step(SLOW_FALL), delta0=0.5, patience=None, max_iter=60)
    assert (never.reason, never.iterations) == ("max_iter", 60)


def test_a_new_best_beats_the_old_by_1e_9_of_it() -> None:
    res = run(_rel_step(FAST_FALL), delta0=0.5, max_iter=100)  # a new best every 15 iterations: runs on
    assert (res.reason, res.iterations) == ("max_iter", 100)


def test_a_new_best_beats_the_old_by_1e_15_absolute() -> None:
    # a tiny arm: |e| ≈ 1e-7, so 10⁻⁹ |e| = 1e-16 and the absolute 1e-15 decides
    sk, ch = arm(length=1e-6)
    err0 = 2e-6 * math.sin(0.05)
    for g, want in ((SLOW_FALL, ("stalled", 20)), (FAST_FALL, ("max_iter", 100))):
        rho = g * (1e-9 + 1e-15 / err0) / (0.05 / math.tan(0.05))
        res = ik.solve(sk, [0.0], on_circle(0.1, 1e-6), ch, method=toward(), step=rho, tol=1e-12, max_iter=100)
        assert (res.reason, res.iterations) == want, g


def test_diverged_when_no_new_best_and_the_error_ends_above_the_start() -> None:
    res = run(2.05, delta0=0.01)  # overshoots by 5 %: |e| grows every iteration
    assert (res.reason, res.iterations) == ("diverged", 20)
    assert res.error == res.history.error[0]  # the best pose is the start


# -- stalled: the pose stopped moving ----------------------------------------------------------------


def _still_step(f: float, theta0: float, threshold: float, delta0: float = 0.1) -> float:
    return f * threshold / delta0


@pytest.mark.parametrize("theta0", [0.0, 3.0])
def test_stalled_when_the_step_is_below_stall_tol_times_1_plus_theta(theta0: float) -> None:
    scale = 1.0 + abs(theta0)
    inside = run(_still_step(INSIDE, theta0, 1e-12 * scale), delta0=0.1, theta0=theta0)
    assert (inside.reason, inside.iterations) == ("stalled", 1)
    outside = run(_still_step(OUTSIDE, theta0, 1e-12 * scale), delta0=0.1, theta0=theta0)
    assert outside.iterations > 1  # it moves on (until patience, or max_iter)
    given = run(_still_step(INSIDE, theta0, 1e-6 * scale), delta0=0.1, theta0=theta0, stall_tol=1e-6)
    assert given.iterations == 1
    assert run(_still_step(OUTSIDE, theta0, 1e-6 * scale), delta0=0.1, theta0=theta0, stall_tol=1e-6).iterations > 1


def test_the_stall_scale_is_capped_at_1e6() -> None:
    # |θ| = 1e7: the scale is min(10⁶, 1 + |θ|) = 10⁶, so the threshold is 1e-3 with stall_tol = 1e-9
    inside = run(_still_step(INSIDE, 1e7, 1e-3, 0.5), delta0=0.5, theta0=1e7, stall_tol=1e-9, max_iter=30)
    assert (inside.reason, inside.iterations) == ("stalled", 1)
    outside = run(_still_step(OUTSIDE, 1e7, 1e-3, 0.5), delta0=0.5, theta0=1e7, stall_tol=1e-9, max_iter=30)
    assert (outside.reason, outside.iterations) == ("max_iter", 30)


# -- unreachable: beyond reach, and slow or at the bound ---------------------------------------------


BEYOND = 1.5  # the target's distance from the pivot; reach 1, so gap = 0.5


def _beyond_errors() -> np.ndarray:
    ref = run(0.05, radius=BEYOND, tol=1e-300, window=10**6, patience=None, max_iter=200)
    assert (ref.reason, ref.iterations) == ("unreachable", 200)  # the time-out of a target beyond reach
    return ref.history.error


def _slow(errors: np.ndarray, window: int, progress_tol: float) -> int:
    return first(errors, lambda k: k >= window and errors[k - window] - errors[k] <= progress_tol * errors[k])


def test_unreachable_within_tol_of_the_bound() -> None:
    errors = _beyond_errors()
    gap = BEYOND - 1.0
    k = {tol: first(errors, lambda i, t=tol: errors[i] - gap < t) for tol in (5e-4, 1e-3, 2e-3)}
    assert len(set(k.values())) == 3 and k[5e-4] < _slow(errors, 10, 1e-4)
    res = run(0.05, radius=BEYOND)
    assert (res.reason, res.iterations, res.success) == ("unreachable", k[1e-3], False)


def test_unreachable_when_slow_over_the_window() -> None:
    errors = _beyond_errors()
    k = _slow(errors, 10, 1e-4)
    others = {_slow(errors, 5, 1e-4), _slow(errors, 20, 1e-4), _slow(errors, 10, 2e-4), _slow(errors, 10, 5e-5)}
    assert k not in others
    res = run(0.05, radius=BEYOND, tol=1e-12)
    assert (res.reason, res.iterations) == ("unreachable", k)
    given = run(0.05, radius=BEYOND, tol=1e-12, window=3, progress_tol=1e-3)
    assert given.iterations == _slow(errors, 3, 1e-3)


@pytest.mark.parametrize(("f", "beyond"), [(INSIDE, False), (OUTSIDE, True)])
def test_beyond_reach_means_a_gap_over_1e_9_of_the_reach(f: float, beyond: bool) -> None:
    res = run(0.3, delta0=1.0, radius=1.0 + f * 1e-9, tol=1e-13, max_iter=150)
    assert (res.reason == "unreachable") is beyond, res
    if not beyond:
        assert res.reason in ("stalled", "max_iter") and not res.success


def test_the_time_out_and_max_iter_0_of_a_target_beyond_reach_say_unreachable() -> None:
    res = run(0.05, radius=BEYOND, max_iter=0)
    assert (res.reason, res.iterations) == ("unreachable", 0)
    near = run(0.05, radius=BEYOND, max_iter=0, tol=2.0)  # |e_0| < tol: converged before anything
    assert near.reason == "converged"


# -- limits: slow (or stuck) with a DOF at its limit --------------------------------------------------


@pytest.mark.parametrize("side", [1.0, -1.0])
@pytest.mark.parametrize(("f", "want"), [(INSIDE, "limits"), (OUTSIDE, "stalled")])
def test_limits_when_a_dof_is_within_1e_12_of_its_limit(side: float, f: float, want: str) -> None:
    """``rx`` twists the link about itself (its column is zero; the rule leaves it) and sits
    ``f · 10⁻¹²`` inside its limit ±1; the target is off the arm's plane, inside its reach, so the
    error levels off above tol. At the limit that is ``limits``, else the error stalls."""
    sk, ch = arm(("rx", "rz"), [(-1.0, 1.0), (-10.0, 10.0)])
    start = [side * (1.0 - f * 1e-12), 0.0]
    res = ik.solve(sk, start, on_circle(1.0, 0.8, 0.3), ch, method=toward(1), step=0.3, limits=True)
    assert res.reason == want, res
    assert res.pose.theta[0] == start[0]


# -- numerical and singular ---------------------------------------------------------------------------


def test_numerical_when_the_rule_gives_a_non_finite_step() -> None:
    sk, ch = arm()
    res = ik.solve(sk, [0.0], on_circle(1.0), ch, method=lambda J, e, **_: np.array([np.nan]))
    assert (res.reason, res.iterations) == ("numerical", 0)
    assert np.isfinite(res.pose.theta).all()


def test_numerical_when_the_error_becomes_non_finite() -> None:
    bones = [ik.Bone("root", None, dof=("tx", "ty", "tz")), ik.Bone("link1", "root", (1.0, 0.0, 0.0), 1.0, dof=("rz",))]
    sk = ik.Skeleton(bones)
    ch = ik.Chain(sk, end="link1", root_translation=True)
    push = np.zeros(ch.n_dof)
    push[list(ch.dof_names).index(("root", "tx"))] = 1e308
    res = ik.solve(sk, None, (0.5, 0.5, 0.0), ch, method=lambda J, e, **_: push, max_iter=10)
    assert (res.reason, res.iterations) == ("numerical", 2)  # 1e308, then inf
    assert np.isfinite(res.pose.theta).all()


def _bent(beta: float) -> tuple[ik.Skeleton, ik.Chain, np.ndarray]:
    sk = ik.serial_chain([1.0, 1.0], dofs=[("rx", "ry", "rz")] * 2)
    pose = np.zeros(sk.n_dof)
    pose[sk.dof_index("link2", "rz")] = beta
    return sk, ik.Chain(sk, end="link2"), pose


def _cond(beta: float) -> float:
    sk, ch, pose = _bent(beta)
    J = ik.jacobian(sk, pose, ch)
    return float(np.linalg.cond(J @ J.T))


def _bend_for(cond: float) -> float:
    lo, hi = 1e-9, 1e-2  # cond falls as the bend grows (≈ 1/β²)
    for _ in range(200):
        mid = math.sqrt(lo * hi)
        lo, hi = (mid, hi) if _cond(mid) > cond else (lo, mid)
    return hi


@pytest.mark.parametrize(("f", "singular"), [(INSIDE, False), (OUTSIDE, True)])
def test_normal_is_singular_when_cond_of_J_Jt_exceeds_1e12(f: float, singular: bool) -> None:
    beta = _bend_for(f * 1e12)
    assert _cond(beta) == pytest.approx(f * 1e12, rel=0.05)
    sk, ch, pose = _bent(beta)
    res = ik.solve(sk, pose, (0.5, 1.0, 0.3), ch, method="normal", max_iter=1)
    assert (res.reason == "singular") is singular, res
    assert res.iterations == (0 if singular else 1)
