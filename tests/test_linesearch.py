"""The backtracking line search and the step-size metrics (ikteach.linesearch)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import ikteach
from ikteach.linesearch import backtracking, overshoot, path_length, predicted_iterations, solve_backtracking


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


def test_solve_backtracking_rescues_a_step_that_diverges() -> None:
    sk, ch, pose, target = _arm_problem()
    fixed = ikteach.solve(sk, pose, target, chain=ch, method="pinv", step=2.5, max_iter=300)
    res, steps = solve_backtracking(sk, pose, target, chain=ch, step=2.5, record_poses=True)
    assert not fixed.success
    assert res.success and res.error < 1e-3
    assert np.all(np.diff(res.history.error) < 0)  # every accepted iteration decreases |e|
    assert len(steps) == res.iterations and np.all(steps <= 2.5) and np.all(steps > 0)
    assert path_length(res) >= np.linalg.norm(target - ikteach.forward_kinematics(sk, pose).end_of("link2")) - 1e-12


def test_overshoot_zero_for_small_steps_positive_for_large() -> None:
    sk, ch, pose, target = _arm_problem()
    small = ikteach.solve(sk, pose, target, chain=ch, method="pinv", step=0.3, record_poses=True)
    big = ikteach.solve(sk, pose, target, chain=ch, method="pinv", step=1.7, record_poses=True)
    assert overshoot(small) < 1e-3
    assert overshoot(big) > 0.01
    with pytest.raises(ValueError, match="record_poses"):
        overshoot(ikteach.solve(sk, pose, target, chain=ch, method="pinv"))
