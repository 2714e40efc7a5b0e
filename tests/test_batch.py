"""solve_batch: the same iteration as solve, vectorised over targets."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import ikteach as ik
from ikteach.kinematics.kernel import ChainKinematics


@pytest.fixture(scope="module")
def arm():
    sk = ik.serial_chain([0.18, 0.30, 0.25, 0.08], dofs=[("rx", "ry", "rz")] * 4)
    return sk, ik.Chain(sk, end="link4")


def fk_targets(sk, ch, n, seed=0):
    kin = ChainKinematics(ch, np.zeros(sk.n_dof))
    Q = np.random.default_rng(seed).uniform(-np.pi, np.pi, (n, ch.n_dof))
    return kin.evaluate_many(Q, jac=False)[0][:, 0, :]


@pytest.mark.parametrize("method", ["lm", "lm_chan", "dls"])
def test_reachable_batch(arm, method) -> None:
    sk, ch = arm
    T = fk_targets(sk, ch, 500)
    tol = 1e-4 * ch.reach
    res = ik.solve_batch(sk, np.full(12, 0.1), T, ch, method=method, tol=tol, max_iter=200)
    assert res.success_rate >= 0.99 and len(res) == 500
    assert res.theta.shape == (500, 12) and np.all(np.isfinite(res.theta))
    ends = ik.forward_kinematics(sk, res.full_theta()).end[:, -1]
    d = np.linalg.norm(ends - T, axis=1)
    np.testing.assert_allclose(d, res.error, atol=1e-12)
    assert np.all(d[res.success] < tol)
    with pytest.raises(dataclasses.FrozenInstanceError):
        res.theta = None  # type: ignore[misc]
    np.testing.assert_allclose(ik.forward_kinematics(sk, res.pose(3)).end_of("link4"), ends[3])


def test_batch_matches_single_solve(arm) -> None:
    sk, ch = arm
    T = fk_targets(sk, ch, 20, seed=1)
    q0 = np.full(12, 0.1)
    res = ik.solve_batch(sk, q0, T, ch, method="lm", tol=1e-6)
    for i in range(20):
        one = ik.solve(sk, q0, T[i], ch, method="lm", tol=1e-6)
        assert one.iterations == res.iterations[i] and one.reason == res.reason[i]
        np.testing.assert_allclose(one.pose.theta, res.theta[i], atol=1e-9)


def test_unreachable_batch(arm) -> None:
    sk, ch = arm
    rng = np.random.default_rng(2)
    d = rng.normal(size=(300, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    dist = rng.uniform(1.05, 3.0, 300) * ch.reach
    res = ik.solve_batch(sk, np.full(12, 0.1), d * dist[:, None], ch, method="lm", tol=1e-4 * ch.reach)
    assert set(res.reason) == {"unreachable"} and not res.success.any()
    assert np.all(np.isfinite(res.theta)) and np.all(np.isfinite(res.error))
    assert np.all(res.error <= dist - 0.95 * ch.reach)  # pointing at the target from the first pivot
    assert res.iterations.max() < 200


def test_batch_limits_and_inputs(arm) -> None:
    lim = [[(-0.6, 0.6)] * 3] * 4
    sk = ik.serial_chain([0.18, 0.30, 0.25, 0.08], dofs=[("rx", "ry", "rz")] * 4, limits=lim)
    ch = ik.Chain(sk, end="link4")
    T = fk_targets(sk, ch, 200, seed=3)
    res = ik.solve_batch(sk, None, T, ch, method="lm", limits=True)
    assert np.all(res.theta >= ch.lower) and np.all(res.theta <= ch.upper)
    assert set(res.reason) <= {"limits", "converged", "max_iter", "stalled"} and "limits" in set(res.reason)
    bad = T.copy()
    bad[5, 1] = np.nan
    with pytest.raises(ValueError, match="targets must be finite.*row 5"):
        ik.solve_batch(sk, None, bad, ch)
    with pytest.raises(ValueError, match="shape"):
        ik.solve_batch(sk, None, T[:, :2], ch)
    with pytest.raises(ValueError, match="method"):
        ik.solve_batch(sk, None, T, ch, method="pinv")
    empty = ik.solve_batch(sk, None, np.zeros((0, 3)), ch)
    assert len(empty) == 0


def test_batch_on_the_bundled_skeleton() -> None:
    sk, motion = ik.load_default()
    pose = motion.pose(0)
    ch = ik.Chain(sk, start="rclavicle", end="rhand")
    kin = ChainKinematics(ch, pose.theta)
    Q = pose.theta[ch.dof] + np.random.default_rng(4).uniform(-0.6, 0.6, (300, ch.n_dof))
    T = kin.evaluate_many(Q, jac=False)[0][:, 0]
    res = ik.solve_batch(sk, pose, T, ch, method="lm", tol=1e-4 * ch.reach)
    assert res.success_rate >= 0.99
