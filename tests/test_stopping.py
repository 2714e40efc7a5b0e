"""The stop rules: one definition, evaluated on floats (solve) and on arrays (solve_batch), pinned to
each other; and the same problems through solve and solve_batch give the same reasons and poses."""

from __future__ import annotations

import math
from collections import Counter
from typing import get_args

import numpy as np
import pytest

import ikteach as ik
from ikteach.errors import ParameterError
from ikteach.ik import stopping as S

LENGTHS = [0.18, 0.30, 0.25, 0.08]


def test_reason_literal_and_descriptions() -> None:
    assert set(get_args(ik.Reason)) == set(ik.REASONS) == {
        "converged", "max_iter", "stalled", "diverged", "unreachable", "limits", "singular", "numerical"}
    assert all(isinstance(v, str) and len(v) > 20 for v in ik.REASONS.values())


def _cases(n: int, seed: int = 0) -> dict[str, np.ndarray]:
    """Random inputs around every threshold of the table (exact ties included)."""
    rng = np.random.default_rng(seed)
    tol = 1e-3
    err = rng.choice([0.5 * tol, tol, 2 * tol, 0.1, 1.0, np.nan, np.inf], n) * rng.choice([1.0, 1.0 + 1e-12], n)
    err0 = np.where(rng.random(n) < 0.5, err * rng.uniform(0.5, 1.5, n), 0.2)
    ago = np.where(rng.random(n) < 0.3, np.inf, err * (1 + rng.choice([0.0, 1e-5, 1e-4, 1e-3, 0.1], n)))
    gap = np.where(rng.random(n) < 0.5, -np.inf, err - rng.choice([0.5 * tol, tol, 2 * tol], n))
    moved = rng.choice([0.0, 1e-13, 1e-12, 1e-9, 0.1], n)
    q = rng.uniform(-2, 2, (n, 4))
    q[rng.random(n) < 0.3, 0] = 0.5  # at the upper limit below
    since = rng.integers(0, 25, n)
    return dict(err=err, err0=err0, ago=ago, gap=gap, beyond=gap > -np.inf, moved=moved, q=q, since=since)


@pytest.mark.parametrize("rule", [S.StopRule(max_iter=30),
                                  S.StopRule(tol=1e-3, max_iter=30, patience=None, window=3, stall_tol=1e-10),
                                  S.StopRule(max_iter=30, patience=0, window=0, progress_tol=0.0)])
@pytest.mark.parametrize("limits", [False, True])
@pytest.mark.parametrize("it", [1, 29, 30])
def test_after_step_on_arrays_equals_after_step_on_floats(rule, limits, it) -> None:
    c = _cases(4000)
    lo, hi = np.full(4, -1.0), np.full(4, 0.5)
    held = S.at_limit_many(c["q"], lo, hi) if limits else np.zeros(len(c["err"]), dtype=bool)
    many = rule.after_step_many(c["err"], it, c["ago"], c["gap"], c["beyond"], c["since"], c["moved"], c["q"],
                                held, c["err0"])
    for i in range(len(many)):
        start = S.Start(float(c["gap"][i]), bool(c["beyond"][i]), (lo.tolist(), hi.tolist()) if limits else None,
                        float(c["err0"][i]))
        one = rule.after_step(float(c["err"][i]), float(c["moved"][i]), c["q"][i].tolist(),
                              S.Progress(it, float(c["ago"][i]), int(c["since"][i])), start)
        assert (one or S.GO_ON) == many[i], (i, {k: v[i] for k, v in c.items()})
    # every reason of the table occurs among the cases, so each branch was compared
    want = {"numerical", "converged", "unreachable", "diverged", "stalled"} | ({"limits"} if limits else set())
    if rule.patience != 0:  # patience 0 stops every finite case with a stuck reason first
        want |= {"max_iter"} if it == rule.max_iter else {S.GO_ON}
    assert want <= set(many)


def test_at_start_and_the_small_tests_on_arrays_equal_floats() -> None:
    c = _cases(3000, seed=1)
    for max_iter in (0, 7):
        rule = S.StopRule(max_iter=max_iter)
        many = rule.at_start_many(c["err"], c["beyond"])
        one = [rule.at_start(float(e), bool(b)) or S.GO_ON for e, b in zip(c["err"], c["beyond"], strict=True)]
        assert list(many) == one
    best = c["err"] * np.random.default_rng(2).choice([1.0, 1 + 1e-10, 1 + 1e-8, 0.5], len(c["err"]))
    np.testing.assert_array_equal(S.improves_many(c["err"], best),
                                  [S.improves(float(a), float(b)) for a, b in zip(c["err"], best, strict=True)])
    held = S.at_limit_many(c["q"], np.full(4, -1.0), np.full(4, 0.5))
    assert list(held) == [S.at_limit(q.tolist(), [-1.0] * 4, [0.5] * 4) for q in c["q"]]
    assert held.any() and not held.all()
    stuck = S.stuck_many(c["beyond"], held, c["err"], c["err0"])
    assert list(stuck) == [S.stuck(bool(b), bool(h), float(e), float(e0))
                           for b, h, e, e0 in zip(c["beyond"], held, c["err"], c["err0"], strict=True)]


def test_stop_rule_checks_its_settings() -> None:
    for kw in ({"tol": 0}, {"tol": math.nan}, {"max_iter": -1}, {"max_iter": 1.5}, {"window": -2},
               {"patience": -1}, {"stall_tol": -1.0}, {"progress_tol": "x"}):
        with pytest.raises(ParameterError, match=next(iter(kw))):
            S.StopRule(**kw)


# -- the same problems through solve and solve_batch ------------------------------------------------

def _compare(sk, pose, targets, ch, method, **kw) -> Counter:
    batch = ik.solve_batch(sk, pose, targets, ch, method=method, **kw)
    full = batch.full_theta()
    for i, t in enumerate(targets):
        one = ik.solve(sk, pose, t, ch, method=method, **kw)
        assert (one.reason, one.iterations) == (batch.reason[i], batch.iterations[i]), (i, one, batch.reason[i])
        assert one.success == batch.success[i]
        np.testing.assert_allclose(one.pose.theta, full[i], atol=1e-9, err_msg=f"target {i}")
        assert one.error == pytest.approx(batch.error[i], abs=1e-9)
    return Counter(batch.reason)


def _arm(limits=None):
    sk = ik.serial_chain(LENGTHS, dofs=[("rx", "ry", "rz")] * 4, limits=limits)
    return sk, ik.Chain(sk, end="link4")


def _fk_targets(ch, n, seed):
    kin = ik.ChainKinematics(ch, np.zeros(ch.skeleton.n_dof))
    return kin.evaluate_many(np.random.default_rng(seed).uniform(-np.pi, np.pi, (n, ch.n_dof)), jac=False)[0][:, 0]


@pytest.mark.parametrize("method", ["lm", "dls", "lm_chan"])
def test_reachable_targets_same_in_solve_and_batch(method) -> None:
    sk, ch = _arm()
    reasons = _compare(sk, np.full(12, 0.1), _fk_targets(ch, 30, 5), ch, method, tol=1e-4 * ch.reach)
    assert reasons["converged"] >= 29


def test_unreachable_targets_same_in_solve_and_batch() -> None:
    sk, ch = _arm()
    rng = np.random.default_rng(6)
    d = rng.normal(size=(30, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    T = d * rng.uniform(1.05, 3.0, 30)[:, None] * ch.reach
    assert _compare(sk, np.full(12, 0.1), T, ch, "lm", tol=1e-4 * ch.reach) == {"unreachable": 30}


def test_joint_limits_same_in_solve_and_batch() -> None:
    sk, ch = _arm([[(-0.6, 0.6)] * 3] * 4)
    reasons = _compare(sk, None, _fk_targets(ch, 40, 3), ch, "lm", limits=True)
    assert reasons["limits"] >= 30


def test_a_diverging_step_same_in_solve_and_batch() -> None:
    # step = 3 overshoots: most end stalled (no new best for `patience` iterations), some diverged
    # (above where they started); solve_batch now says "diverged" exactly where solve does
    sk, ch = _arm()
    reasons = _compare(sk, np.full(12, 0.1), _fk_targets(ch, 40, 0), ch, "lm", step=3.0)
    assert reasons["diverged"] >= 1 and reasons["stalled"] >= 30


def test_a_still_pose_stalls_in_both() -> None:
    # a step so small that the pose stops changing: |Δθ| ≤ stall_tol (1 + |θ|)
    sk, ch = _arm()
    reasons = _compare(sk, np.full(12, 0.1), _fk_targets(ch, 10, 8), ch, "dls", step=1e-14, stall_tol=1e-12)
    assert reasons == {"stalled": 10}


def test_singular_in_both() -> None:
    # dls with λ = 0 on a stretched planar arm: J Jᵀ is exactly singular (its z row is zero)
    arm = ik.planar_arm((1.0, 1.0))
    ch = ik.Chain(arm, end="link2")
    reasons = _compare(arm, None, np.array([[1.0, 1.0, 0.0], [0.5, 1.2, 0.0]]), ch, "dls", lam=0.0)
    assert reasons == {"singular": 2}
