"""The driver: the course scenario, honest stop reasons, input checks, custom rules, limits."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from conftest import data_path

import ikteach as ik

TARGET = (-0.0692501, 3.85358, -1.63441)


@pytest.fixture(scope="module")
def course():
    sk = ik.load_asf(data_path("asf/nycu_skeleton.asf"), scale=0.4)
    motion = ik.load_amc(data_path("amc/nycu_IK.amc"), sk)
    chain = ik.Chain(sk, start="lowerback", end="rfingers")
    return sk, motion.pose(0), chain


def test_course_chain_shape(course) -> None:
    sk, pose, chain = course
    assert len(chain.bones) == 9 and chain.n_dof == 19
    assert chain.bones[0] == "rfingers" and chain.bones[-1] == "lowerback"
    assert ik.jacobian(sk, pose, chain).shape == (3, 19)


@pytest.mark.parametrize(("method", "step", "kw"), [
    ("pinv", 0.1, {}), ("lstsq", 0.1, {}), ("pinv", 1.0, {}), ("lstsq", 1.0, {}),
    ("dls", 1.0, {}), ("dls", 1.0, {"lam": 0.05}), ("sdls", 1.0, {}), ("sdls", 0.5, {}),
    ("lm", 1.0, {}), ("numpy_pinv", 0.1, {}),
])
def test_course_scenario_converges(course, method, step, kw) -> None:
    sk, pose, chain = course
    res = ik.solve(sk, pose, TARGET, chain, method=method, step=step, tol=1e-3, max_iter=10000, **kw)
    assert res.success and res.reason == "converged", res
    end = ik.forward_kinematics(sk, res.pose).end_of("rfingers")  # full FK of the returned pose
    assert np.linalg.norm(end - np.array(TARGET)) == pytest.approx(res.error, abs=1e-12)
    assert res.error < 1e-3
    assert res.history.error[-1] == pytest.approx(res.error)
    assert len(res.history.error) == res.iterations + 1 and len(res.history.dtheta_norm) == res.iterations
    # DOF outside the chain are untouched
    outside = np.setdiff1d(np.arange(sk.n_dof), chain.dof)
    np.testing.assert_array_equal(res.pose.theta[outside], pose.theta[outside])


def test_course_small_step_runs_to_max_iter_and_shows_it(course) -> None:
    sk, pose, chain = course
    res = ik.solve(sk, pose, TARGET, chain, method="pinv", step=1e-4, tol=1e-3, max_iter=300)
    assert res.reason == "max_iter" and res.iterations == 300
    assert np.all(np.diff(res.history.error) < 0)  # creeping towards the target


def test_a_diverging_step_shows_in_history(course) -> None:
    sk, pose, chain = course
    res = ik.solve(sk, pose, TARGET, chain, method="pinv", step=2.5, tol=1e-3, max_iter=400, patience=None)
    assert res.reason == "max_iter" and res.iterations == 400
    h = res.history.error
    assert len(h) == 401 and h.max() > 1.5 * h[0]  # the overshoot is all there
    assert res.error == pytest.approx(h.min())     # but the pose returned is the best one seen
    early = ik.solve(sk, pose, TARGET, chain, method="pinv", step=2.5, tol=1e-3, max_iter=400)
    assert early.reason in ("diverged", "stalled") and early.iterations >= 20
    np.testing.assert_array_equal(early.history.error, h[:early.iterations + 1])


def test_result_is_frozen_and_complete(course) -> None:
    sk, pose, chain = course
    res = ik.solve(sk, pose, TARGET, chain, method="dls", record_poses=True)
    with pytest.raises(dataclasses.FrozenInstanceError):
        res.success = False  # type: ignore[misc]
    with pytest.raises(ValueError):
        res.pose.theta[0] = 1.0
    assert res.history.poses.shape == (res.iterations + 1, sk.n_dof)
    assert res.history.effector.shape == (res.iterations + 1, 1, 3)
    np.testing.assert_allclose(res.history.poses[0], pose.theta)
    np.testing.assert_allclose(res.target, [TARGET])
    assert res.chain is chain and res.method == "dls" and res.seconds > 0 and res.message
    assert "converged" in repr(res)


@pytest.mark.parametrize("bad", [
    (np.nan, 1.0, 2.0), (np.inf, 0, 0), (1.0, 2.0), (1, 2, 3, 4), [[1, 2, 3], [4, 5, 6]], "abc", None,
])
def test_bad_targets_are_value_errors_naming_the_target(course, bad) -> None:
    sk, pose, chain = course
    with pytest.raises(ValueError, match="target"):
        ik.solve(sk, pose, bad, chain)


def test_bad_parameters(course) -> None:
    sk, pose, chain = course
    for kw in ({"step": 0}, {"step": np.nan}, {"tol": -1}, {"max_iter": -1}, {"lam": np.inf}, {"method": "nope"}):
        with pytest.raises(ValueError):
            ik.solve(sk, pose, TARGET, chain, **kw)
    with pytest.raises(ValueError, match="NaN"):
        ik.solve(sk, np.full(sk.n_dof, np.nan), TARGET, chain)
    with pytest.raises(ik.BoneNameError, match="valid bones"):
        ik.solve(sk, pose, TARGET, start="lowerback", end="rfinger")


def test_custom_rule_functions(course) -> None:
    sk, pose, chain = course
    seen = []

    def my_pinv(J, e, **params):
        seen.append(params.get("lam"))
        return np.linalg.pinv(J) @ e

    res = ik.solve(sk, pose, TARGET, chain, method=my_pinv, lam=0.3)
    assert res.success and res.method == "my_pinv" and seen[0] == 0.3
    ref = ik.solve(sk, pose, TARGET, chain, method="numpy_pinv")
    np.testing.assert_allclose(res.pose.theta, ref.pose.theta, atol=1e-12)

    # a deliberately wrong variant (the sign flipped) walks away from the target and says so
    bad = ik.solve(sk, pose, TARGET, chain, method=lambda J, e, **_: -np.linalg.pinv(J) @ e, max_iter=100)
    assert not bad.success and bad.reason in ("diverged", "stalled")
    assert bad.history.error[1] > bad.history.error[0]
    # NaN from a rule: reason 'numerical', the pose stays finite
    nan = ik.solve(sk, pose, TARGET, chain, method=lambda J, e, **_: np.full(J.shape[1], np.nan))
    assert nan.reason == "numerical" and np.all(np.isfinite(nan.pose.theta))
    with pytest.raises(ValueError, match="shape"):
        ik.solve(sk, pose, TARGET, chain, method=lambda J, e, **_: np.zeros(3))


def test_custom_jacobian_function(course) -> None:
    sk, pose, chain = course
    res = ik.solve(sk, pose, TARGET, chain, method="dls", jacobian=ik.numerical_jacobian)
    ref = ik.solve(sk, pose, TARGET, chain, method="dls")
    assert res.success and res.iterations == ref.iterations
    np.testing.assert_allclose(res.pose.theta, ref.pose.theta, atol=1e-6)


def test_clamps(course) -> None:
    sk, pose, chain = course
    res = ik.solve(sk, pose, TARGET, chain, method="pinv", clamp_angle=0.05, clamp_error=0.5, max_iter=2000)
    assert res.success
    assert np.max(res.history.dtheta_norm) <= 0.05 * np.sqrt(chain.n_dof) + 1e-12
    res = ik.solve(sk, pose, TARGET, chain, method="pinv", clamp_angle=0.01, record_poses=True, max_iter=5)
    steps = np.abs(np.diff(res.history.poses[:, chain.dof], axis=0))
    assert steps.max() <= 0.01 + 1e-12


def test_ccd(course) -> None:
    sk, pose, chain = course
    res = ik.solve(sk, pose, TARGET, chain, method="ccd", max_iter=500)
    assert res.success and res.method == "ccd"
    arm = ik.serial_chain([0.18, 0.30, 0.25, 0.08], dofs=[("rx", "ry", "rz")] * 4)
    ach = ik.Chain(arm, end="link4")
    t = ik.effector_points(arm, np.linspace(-1, 1, 12), ach)[0]
    res = ik.solve(arm, np.full(12, 0.1), t, ach, method="ccd", tol=1e-6)
    assert res.success


def test_pinned_bone_stays(course) -> None:
    sk, pose, _ = course
    ch = ik.Chain(sk, start="lowerback", end="rfingers", pin=["lfingers"])
    before = ik.forward_kinematics(sk, pose).end_of("lfingers")
    res = ik.solve(sk, pose, TARGET, ch, method="dls", tol=1e-3, max_iter=500)
    assert res.success
    after = ik.forward_kinematics(sk, res.pose).end_of("lfingers")
    assert np.linalg.norm(after - before) < 1e-3
    assert res.target.shape == (2, 3)


def test_multi_effector_targets(course) -> None:
    sk, pose, _ = course
    ch = ik.Chain(sk, start="lowerback", end=["rfingers", "lfingers"])
    here = ik.effector_points(sk, pose, ch)
    tgt = here + np.array([[0.3, 0.2, 0.1], [-0.2, 0.1, 0.2]])
    res = ik.solve(sk, pose, tgt, ch, method="lm", tol=1e-4, max_iter=300)
    assert res.success, res
    np.testing.assert_allclose(ik.effector_points(sk, res.pose, ch), tgt, atol=1e-4)
    with pytest.raises(ValueError, match="target"):
        ik.solve(sk, pose, TARGET, ch)  # one target for two effectors


def test_root_translation_reaches_far_targets(course) -> None:
    sk, pose, _ = course
    ch = ik.Chain(sk, start="lowerback", end="rfingers", root_translation=True)
    far = np.array(TARGET) + np.array([30.0, 0.0, 0.0])
    res = ik.solve(sk, pose, far, ch, method="lm", tol=1e-3)
    assert res.success


def test_normal_method_singular(course) -> None:
    sk, pose, chain = course
    arm = ik.planar_arm((1.0, 1.0))
    res = ik.solve(arm, None, (1.0, 1.0, 0.0), end="link2", method="normal")
    assert res.reason == "singular" and "rank" in res.message
    ok = ik.solve(sk, pose, TARGET, chain, method="normal", step=0.5, max_iter=500)
    assert ok.success  # a full-rank J: the normal equations work


def test_unreachable_course_target(course) -> None:
    sk, pose, chain = course
    far = np.array(TARGET) + np.array([0.0, 0.0, 40.0])
    res = ik.solve(sk, pose, far, chain, method="lm", max_iter=2000)
    assert res.reason == "unreachable" and not res.success and res.iterations < 2000
    assert np.all(np.isfinite(res.pose.theta))


def test_limits_reason_and_bounds() -> None:
    lim = [[(-0.5, 0.5)] * 3] * 4
    arm = ik.serial_chain([0.18, 0.30, 0.25, 0.08], dofs=[("rx", "ry", "rz")] * 4, limits=lim)
    ch = ik.Chain(arm, end="link4")
    res = ik.solve(arm, None, (0.2, 0.5, 0.3), ch, method="lm", limits=True)
    assert res.reason == "limits" and not res.success
    q = res.pose.theta[ch.dof]
    assert np.all(q >= ch.lower) and np.all(q <= ch.upper)
    free = ik.solve(arm, None, (0.2, 0.5, 0.3), ch, method="lm")
    assert free.success


def test_a_users_jacobian_of_another_layout_needs_a_rule_of_the_users_own() -> None:
    """A user's ``jacobian=`` with more columns than the chain has DOF is refused for a library rule
    (it would solve for DOF that do not exist), and accepted for the user's own rule whose Δθ has one
    entry per chain DOF (notebook 10's mistake 7: three columns per bone, then the real ones kept)."""
    sk, motion = ik.load_default()
    pose = motion.pose(0)
    chain = ik.Chain(sk, start="lowerback", end="rfingers")
    t = ik.forward_kinematics(sk, pose).end_of("rfingers") + [0.05, 0.05, 0.0]

    def wide(sk_: object, theta: object, chain_: object) -> np.ndarray:
        J = ik.jacobian(sk, ik.Pose(sk, np.asarray(theta)), chain)
        return np.hstack([J, np.zeros((3, 2))])

    with pytest.raises(ik.ParameterError, match="shape"):
        ik.solve(sk, pose, t, chain=chain, method="pinv", jacobian=wide)

    def keep_real(J: np.ndarray, e: np.ndarray, **_: object) -> np.ndarray:
        return np.linalg.pinv(J)[: chain.n_dof] @ e

    res = ik.solve(sk, pose, t, chain=chain, method=keep_real, jacobian=wide, step=0.5, max_iter=200)
    assert res.success, res
