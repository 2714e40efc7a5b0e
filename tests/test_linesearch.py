"""The backtracking line search (ikteach.ik.linesearch, ``solve(..., line_search=True)``) and the step-size metrics."""

from __future__ import annotations

import math

import numpy as np
import pytest

import ikteach
from ikteach.ik.linesearch import backtracking
from ikteach.ik.step_size import overshoot, path_length, predicted_iterations, solve_backtracking


def test_backtracking_halves_until_armijo_holds() -> None:
    f = lambda s: (s - 0.3) ** 2  # noqa: E731  minimum at 0.3, f(0) = 0.09, slope -0.6
    ls = backtracking(f, f(0.0), -0.6, 4.0)
    assert ls.accepted and ls.s == 0.5 and ls.evaluations == 4  # 4, 2, 1 rejected, 0.5 accepted
    assert ls.f <= f(0.0) + 1e-4 * ls.s * -0.6


def test_backtracking_gives_up_on_an_ascent_direction() -> None:
    ls = backtracking(lambda s: 1.0 + s, 1.0, -1.0, 1.0, min_step=1e-3)
    assert not ls.accepted and ls.s < 2e-3


def test_backtracking_rejects_bad_parameters() -> None:
    with pytest.raises(ValueError, match="shrink"):
        backtracking(lambda s: s, 0.0, -1.0, shrink=1.5)
    with pytest.raises(ValueError, match="s0"):
        backtracking(lambda s: s, 0.0, -1.0, s0=-1.0)


def test_predicted_iterations_linear_model() -> None:
    assert predicted_iterations(1.0, 1e-3, 1.0) == 1
    assert predicted_iterations(1.0, 1e-3, 0.5) == math.ceil(math.log(1e3) / math.log(2))
    assert predicted_iterations(1.0, 1e-3, 2.0) == math.inf
    assert predicted_iterations(1e-4, 1e-3, 0.1) == 0


def _arm_problem():
    sk = ikteach.planar_arm((1.0, 1.0))
    ch = ikteach.Chain(sk, end="link2")
    pose = ikteach.Pose(sk, np.array([0.3, 0.6]))
    target = ikteach.forward_kinematics(sk, np.array([1.2, 1.1])).end_of("link2")
    return sk, ch, pose, target


def test_line_search_rescues_a_step_that_diverges() -> None:
    sk, ch, pose, target = _arm_problem()
    fixed = ikteach.solve(sk, pose, target, chain=ch, method="pinv", step=2.5, max_iter=300)
    res = ikteach.solve(sk, pose, target, chain=ch, method="pinv", step=2.5, line_search=True, record_poses=True)
    steps = res.history.step
    assert not fixed.success and fixed.history.step is None
    assert res.success and res.error < 1e-3 and res.method == "pinv + backtracking"
    assert np.all(np.diff(res.history.error) < 0)  # every accepted iteration decreases |e|
    assert steps is not None and len(steps) == res.iterations and np.all(steps <= 2.5) and np.all(steps > 0)
    assert path_length(res) >= np.linalg.norm(target - ikteach.forward_kinematics(sk, pose).end_of("link2")) - 1e-12


def test_line_search_accepts_only_armijo_steps() -> None:
    sk, ch, pose, target = _arm_problem()
    res = ikteach.solve(sk, pose, target, chain=ch, method="pinv", step=2.5, line_search="backtracking",
                        armijo=0.3, shrink=0.7, record_poses=True)
    steps = res.history.step
    assert res.success and steps is not None
    # each accepted step is step · shrink^j for some j ≥ 0, and the error fell
    j = np.log(steps / 2.5) / np.log(0.7)
    np.testing.assert_allclose(j, np.round(j), atol=1e-9)
    assert np.all(np.round(j) >= 0) and np.all(np.diff(res.history.error) < 0)


def test_solve_backtracking_is_solve_with_line_search() -> None:
    sk, ch, pose, target = _arm_problem()
    res, steps = solve_backtracking(sk, pose, target, chain=ch, step=2.5, c=1e-3, shrink=0.6)
    same = ikteach.solve(sk, pose, target, chain=ch, method="pinv", step=2.5, line_search=True, armijo=1e-3,
                         shrink=0.6)
    assert res.reason == same.reason and res.iterations == same.iterations
    np.testing.assert_array_equal(steps, same.history.step)
    np.testing.assert_array_equal(res.theta, same.theta)


def test_line_search_with_limits_damped_rules_and_unreachable() -> None:
    lim = [[(-0.5, 0.5)] * 3] * 4
    arm = ikteach.serial_chain([0.18, 0.30, 0.25, 0.08], dofs=[("rx", "ry", "rz")] * 4, limits=lim)
    ch = ikteach.Chain(arm, end="link4")
    res = ikteach.solve(arm, None, (0.2, 0.5, 0.3), ch, method="lm", limits=True, line_search=True, step=2.0)
    q = res.pose.theta[ch.dof]
    assert res.reason == "limits" and np.all(q >= ch.lower) and np.all(q <= ch.upper)
    assert np.all(np.diff(res.history.error) <= 0)
    for method in ("dls", "lm", "lm_chan", "sdls", "transpose"):
        ok = ikteach.solve(arm, None, (0.1, 0.3, 0.2), ch, method=method, line_search=True, max_iter=500)
        assert ok.success, (method, ok)
    far = ikteach.solve(arm, None, (2.0, 0.5, 0.3), ch, method="lm", line_search=True, max_iter=1000)
    assert far.reason == "unreachable" and np.all(np.isfinite(far.theta)) and far.iterations < 1000


def test_line_search_bad_options() -> None:
    sk, ch, pose, target = _arm_problem()
    with pytest.raises(ValueError, match="line_search"):
        ikteach.solve(sk, pose, target, chain=ch, line_search="wolfe")
    with pytest.raises(ValueError, match="ccd"):
        ikteach.solve(sk, pose, target, chain=ch, method="ccd", line_search=True)
    with pytest.raises(ValueError, match="shrink"):
        ikteach.solve(sk, pose, target, chain=ch, line_search=True, shrink=1.5)


def test_overshoot_zero_for_small_steps_positive_for_large() -> None:
    sk, ch, pose, target = _arm_problem()
    small = ikteach.solve(sk, pose, target, chain=ch, method="pinv", step=0.3, record_poses=True)
    big = ikteach.solve(sk, pose, target, chain=ch, method="pinv", step=1.7, record_poses=True)
    assert overshoot(small) < 1e-3
    assert overshoot(big) > 0.01
    with pytest.raises(ValueError, match="record_poses"):
        overshoot(ikteach.solve(sk, pose, target, chain=ch, method="pinv"))
