"""What the mutation run of ``tools/mutation.sh`` found unpinned in ``ik/stopping.py``,
``ik/rules.py`` and ``ik/problem.py``, pinned by behaviour (docs/mutation.md lists what is left).

Each test states a documented property: the ties of the thresholds (``σ = tol`` is cut, a DOF
exactly ``10⁻¹²`` from its limit is at it), the damped rules' defaults as the first step of
``ikteach.solve`` (``λ = 0.1`` for ``dls``, ``w̄ = 10⁻³`` for ``lm``, ``λ = 1`` for ``lm_chan``),
a rule's name and docstring, the checks of the stop settings and of a target, with their words.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest

import ikteach as ik
from ikteach.ik import rules as R
from ikteach.ik import stopping as S

# -- rules: names, docstrings, ties, defaults ---------------------------------------------------------


def test_a_rule_shows_its_functions_docstring_and_a_nameless_one_is_custom() -> None:
    assert ik.SOLVERS["dls"].__doc__ == R.dls.fn.__doc__ and "Damped least squares" in ik.SOLVERS["dls"].__doc__
    nameless = functools.partial(R.dls.fn, lam=0.2)
    assert R.as_rule(nameless).name == "custom"
    assert R.as_rule(ik.SOLVERS["lm"]) is ik.SOLVERS["lm"]
    made = R.rule("mine", R.dls_damping)(R.dls.fn)
    assert (made.name, made.fn, made.damping, made.damped) == ("mine", R.dls.fn, R.dls_damping, True)
    assert not R.as_rule(nameless).damped


def test_a_singular_value_equal_to_tol_is_cut() -> None:
    J = np.array([[1e-6, 0.0], [0.0, 1.0], [0.0, 0.0]])  # σ = 1, 1e-6 exactly
    e = np.array([1.0, 1.0, 0.0])
    np.testing.assert_array_equal(R.pinv(J, e), [0.0, 1.0])
    np.testing.assert_array_equal(R.pinv_matrix(J), [[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    np.testing.assert_array_equal(R.pinv(J, e, tol=1e-7), [1e6, 1.0])
    np.testing.assert_array_equal(R.pinv_nullspace(J, e), [0.0, 1.0])


def test_sdls_of_a_chain_without_columns_is_empty() -> None:
    assert R.sdls(np.zeros((3, 0)), np.ones(3)).shape == (0,)


def _first_step(method: str, d: float) -> None:
    """``solve(max_iter=1)`` moves by ``Jᵀ (J Jᵀ + d I)⁻¹ e`` (the documented formula)."""
    sk = ik.serial_chain([0.3, 0.25, 0.2], dofs=[("rx", "ry", "rz")] * 3)
    ch = ik.Chain(sk, end="link3")
    q0 = np.full(sk.n_dof, 0.2)
    t = np.array([0.1, 0.45, 0.2])
    J = ik.jacobian(sk, q0, ch)
    e = t - ik.effector_points(sk, q0, ch)[0]
    dq = J.T @ np.linalg.solve(J @ J.T + d(float(e @ e)) * np.eye(3), e)
    res = ik.solve(sk, q0, t, ch, method=method, max_iter=1, tol=1e-12, record_poses=True)
    assert res.history.poses is not None
    np.testing.assert_allclose(res.history.poses[1], q0 + dq, rtol=0, atol=1e-12)


@pytest.mark.parametrize(("method", "d"), [("dls", lambda e2: 0.1 ** 2), ("lm", lambda e2: 0.5 * e2 + 1e-3),
                                           ("lm_chan", lambda e2: 1.0 * 0.5 * e2)])
def test_the_damped_rules_first_step_with_their_default_damping(method: str, d) -> None:
    _first_step(method, d)
    assert ik.SOLVERS[method].damping is not None


# -- stopping: the limit band's edges, the settings' checks -------------------------------------------


def test_a_dof_exactly_1e_12_from_its_limit_is_at_it() -> None:
    lo, hi = -1.0, 1.0
    for v in (lo + S.LIMIT_EPS, hi - S.LIMIT_EPS):
        assert S.at_limit([v], [lo], [hi])
        assert S.at_limit_many(np.array([[v]]), np.array([lo]), np.array([hi])).tolist() == [True]
    inside = [float(np.nextafter(lo + S.LIMIT_EPS, 0.0)), float(np.nextafter(hi - S.LIMIT_EPS, 0.0))]
    for v in inside:
        assert not S.at_limit([v], [lo], [hi])
        assert S.at_limit_many(np.array([[v]]), np.array([lo]), np.array([hi])).tolist() == [False]
    assert S.held([hi], ([lo], [hi])) and not S.held([hi], None) and not S.held([0.0], ([lo], [hi]))


def test_at_limit_wants_one_limit_per_dof() -> None:
    with pytest.raises(ValueError):
        S.at_limit([0.0, 0.0], [-1.0], [1.0])


def test_the_float_step_wants_rows_of_one_length() -> None:
    J = [[1.0, 0.0, 0.5], [0.0, 1.0, 0.5], [0.2, 0.1, 1.0]]
    dq = R.damped_step3(J, [0.1, 0.2, 0.3], 0.01)
    assert dq is not None
    np.testing.assert_allclose(dq, np.array(J).T @ R.solve_damped(np.array(J), np.array([0.1, 0.2, 0.3]), 0.01),
                               rtol=1e-13, atol=0)
    with pytest.raises(ValueError):
        R.damped_step3([[1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], [0.1, 0.2, 0.3], 0.01)


@pytest.mark.parametrize(("kw", "words"), [
    ({"tol": 0}, "tol must be a positive finite number, got 0"),
    ({"max_iter": -1}, "max_iter must be a non-negative integer, got -1"),
    ({"window": -2}, "window must be a non-negative integer, got -2"),
    ({"patience": -1}, "patience must be None or a non-negative integer, got -1"),
    ({"stall_tol": -1.0}, "stall_tol must be a number >= 0, got -1.0"),
    ({"progress_tol": "x"}, "progress_tol must be a number >= 0, got 'x'"),
])
def test_the_stop_settings_say_what_is_wrong(kw: dict[str, object], words: str) -> None:
    with pytest.raises(ik.ParameterError) as info:
        S.StopRule(**kw)  # type: ignore[arg-type]
    assert str(info.value) == words
    with pytest.raises(ik.ParameterError) as info:
        S.stop_rule(**kw)  # type: ignore[arg-type]
    assert str(info.value) == words


def test_a_new_best_on_arrays_at_the_absolute_margin() -> None:
    best = np.array([1e-7, 1e-7, 0.5])
    edge = best * (1.0 - S.BEST_REL) - S.BEST_ABS
    err = np.array([edge[0] + 0.5 * S.BEST_ABS, edge[1] - 0.5 * S.BEST_ABS, edge[2]])
    assert S.improves_many(err, best).tolist() == [False, True, False]
    assert [S.improves(float(a), float(b)) for a, b in zip(err, best, strict=True)] == [False, True, False]


def test_max_iter_1_steps_once_on_arrays_too() -> None:
    rule = S.StopRule(max_iter=1)
    assert rule.at_start_many(np.array([1.0, 1e-9]), np.array([True, False])).tolist() == [S.GO_ON, "converged"]
    rule0 = S.StopRule(max_iter=0)
    assert rule0.at_start_many(np.array([1.0, 1.0]), np.array([True, False])).tolist() == ["unreachable", "max_iter"]


def test_zero_stall_and_progress_tolerances_are_settings_and_a_still_pose_at_0_stalls() -> None:
    rule = S.StopRule(stall_tol=0.0, progress_tol=0.0, max_iter=50)
    q = np.zeros((2, 3))
    many = rule.after_step_many(np.array([0.5, 0.5]), 3, np.array([np.inf, np.inf]), np.array([-np.inf, -np.inf]),
                                np.array([False, False]), np.array([0, 0]), np.array([0.0, 1e-300]), q,
                                np.array([False, False]), np.array([1.0, 1.0]))
    assert many.tolist() == ["stalled", S.GO_ON]


def test_the_stall_scale_on_arrays_is_1_plus_theta() -> None:
    rule = S.StopRule(max_iter=50)
    moved = np.array([0.75e-12, 1.5e-12])
    many = rule.after_step_many(np.array([0.5, 0.5]), 3, np.array([np.inf, np.inf]), np.array([-np.inf, -np.inf]),
                                np.array([False, False]), np.array([0, 0]), moved, np.zeros((2, 3)),
                                np.array([False, False]), np.array([1.0, 1.0]))
    assert many.tolist() == ["stalled", S.GO_ON]
