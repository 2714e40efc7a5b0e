"""Property tests (seeded random and hypothesis) on the 12-DOF arm chain and the bundled skeleton."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import ikteach as ik

ARM = ik.serial_chain([0.18, 0.30, 0.25, 0.08], dofs=[("rx", "ry", "rz")] * 4)
CHAIN = ik.Chain(ARM, end="link4")
Q0 = np.full(12, 0.1)  # slightly bent
LIM = [[(-1.0, 1.0), (-0.5, 0.8), (-1.5, 0.3)]] * 4
ARM_LIM = ik.serial_chain([0.18, 0.30, 0.25, 0.08], dofs=[("rx", "ry", "rz")] * 4, limits=LIM)
CHAIN_LIM = ik.Chain(ARM_LIM, end="link4")


def fk_target(q):
    return ik.effector_points(ARM, q, CHAIN)[0]


@pytest.mark.parametrize("method", ["dls", "lm"])
def test_fk_targets_are_reached(method) -> None:
    rng = np.random.default_rng(12)
    n, ok = 300, 0
    for _ in range(n):
        t = fk_target(rng.uniform(-np.pi, np.pi, 12))
        res = ik.solve(ARM, Q0, t, CHAIN, method=method, tol=1e-4 * CHAIN.reach, max_iter=200)
        assert np.all(np.isfinite(res.pose.theta))
        ok += res.success
        if res.success:
            assert np.linalg.norm(ik.effector_points(ARM, res.pose, CHAIN)[0] - t) < 1e-4 * CHAIN.reach
    assert ok / n >= 0.99


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(-np.pi, np.pi), min_size=12, max_size=12))
def test_hypothesis_fk_targets_lm(q) -> None:
    t = fk_target(np.array(q))
    res = ik.solve(ARM, Q0, t, CHAIN, method="lm", tol=1e-4 * CHAIN.reach, max_iter=200)
    assert res.success and res.reason == "converged"


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


@settings(max_examples=80, deadline=None)
@given(st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1)).filter(lambda v: np.linalg.norm(v) > 0.1),
       st.floats(1.02, 4.0))
def test_unreachable_ends_pointing_at_the_target(direction, k) -> None:
    pivot = ik.forward_kinematics(ARM, Q0).start_of(CHAIN.first_pivot)
    dist = k * CHAIN.reach
    t = pivot + dist * unit(direction)
    res = ik.solve(ARM, Q0, t, CHAIN, method="lm", tol=1e-4 * CHAIN.reach)
    assert res.reason == "unreachable" and not res.success
    assert np.all(np.isfinite(res.pose.theta))
    end = ik.effector_points(ARM, res.pose, CHAIN)[0]
    assert np.linalg.norm(end - t) <= dist - 0.95 * CHAIN.reach
    assert res.iterations < 200


@pytest.mark.parametrize("method", ["pinv", "dls", "sdls", "transpose", "lstsq", "lm_chan"])
def test_unreachable_is_finite_and_flagged_for_every_method(method) -> None:
    rng = np.random.default_rng(3)
    for _ in range(20):
        t = unit(rng.normal(size=3)) * rng.uniform(1.1, 5.0) * CHAIN.reach
        res = ik.solve(ARM, Q0, t, CHAIN, method=method, tol=1e-4 * CHAIN.reach, max_iter=500)
        assert res.reason == "unreachable" and np.all(np.isfinite(res.pose.theta))
        assert res.error >= np.linalg.norm(t) - CHAIN.reach - 1e-9  # never better than the bound


@settings(max_examples=40, deadline=None)
@given(st.lists(st.floats(-3, 3), min_size=12, max_size=12),
       st.sampled_from(["lm", "dls", "pinv", "sdls", "transpose", "ccd"]),
       st.floats(0.1, 1.5))
def test_limits_are_never_violated(q, method, scale) -> None:
    t = ik.effector_points(ARM_LIM, np.array(q), CHAIN_LIM)[0] * scale
    res = ik.solve(ARM_LIM, np.zeros(12), t, CHAIN_LIM, method=method, limits=True, max_iter=100,
                   record_poses=True)
    th = res.history.poses[:, CHAIN_LIM.dof]
    assert np.all(th >= CHAIN_LIM.lower) and np.all(th <= CHAIN_LIM.upper)
    assert np.all(np.isfinite(res.pose.theta))


@settings(max_examples=50, deadline=None)
@given(st.one_of(st.lists(st.floats(allow_nan=True, allow_infinity=True), min_size=0, max_size=5),
                 st.tuples(st.floats(), st.floats(), st.just(np.nan))))
def test_bad_targets_never_give_a_nan_pose(t) -> None:
    arr = np.asarray(t, dtype=float)
    if arr.shape == (3,) and np.all(np.isfinite(arr)):
        res = ik.solve(ARM, Q0, arr, CHAIN, method="lm", max_iter=50)
        assert np.all(np.isfinite(res.pose.theta))
    else:
        with pytest.raises(ValueError, match="target"):
            ik.solve(ARM, Q0, t, CHAIN)


def test_bundled_clavicle_to_hand() -> None:
    sk, motion = ik.load_default()
    pose = motion.pose(0)
    ch = ik.Chain(sk, start="rclavicle", end="rhand")
    rng = np.random.default_rng(5)
    ok = 0
    for _ in range(100):
        th = pose.theta.copy()
        th[ch.dof] += rng.uniform(-0.8, 0.8, ch.n_dof)
        t = ik.forward_kinematics(sk, th).end_of("rhand")
        res = ik.solve(sk, pose, t, ch, method="lm", tol=1e-4 * ch.reach)
        ok += res.success
    assert ok >= 99
