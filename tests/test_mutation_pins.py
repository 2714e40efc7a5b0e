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
from conftest import data_path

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


# -- the second run (876 mutants): what it found unpinned, through the public API ----------------------

_UNDER_MUTMUT = any("__mutmut_" in n for n in vars(R))  # mutmut's trampolines add frames to every call


@pytest.fixture(scope="module")
def arm() -> tuple[ik.Skeleton, ik.Chain, np.ndarray]:
    sk = ik.serial_chain([0.3, 0.25, 0.2], dofs=[("rx", "ry", "rz")] * 3)
    return sk, ik.Chain(sk, end="link3"), np.full(sk.n_dof, 0.2)


def test_your_own_rule_shows_its_docstring() -> None:
    def mine(J: np.ndarray, e: np.ndarray, **_: object) -> np.ndarray:
        """Δθ = Jᵀ e, my own."""
        return J.T @ e

    assert ik.method(mine).method.rule.__doc__ == "Δθ = Jᵀ e, my own."


def test_the_old_names_warn_with_their_words() -> None:
    J = np.array([[1.0, 0.0], [0.0, 2.0], [0.0, 0.0]])
    with pytest.warns(DeprecationWarning) as got:
        Jp = ik.pinv_matrix(J, tol=1.5)
    assert [str(w.message) for w in got] == [
        "pinv_matrix: `tol` is now called `pinv_tol` (the old name goes in the next release)"]
    np.testing.assert_array_equal(Jp, ik.pinv_matrix(J, 1.5))
    damping = ik.SOLVERS["lm_chan"].damping
    assert damping is not None
    with pytest.warns(DeprecationWarning) as got:
        d = damping(0.5, lam=2.0)
    assert [str(w.message) for w in got] == [
        "lm_chan: `lam` is now called `mu` (the old name goes in the next release)"]
    assert d == damping(0.5, mu=2.0) == 0.5


@pytest.mark.skipif(_UNDER_MUTMUT, reason="under mutmut every call goes through a trampoline (two more frames)")
def test_an_old_name_is_reported_at_the_callers_line() -> None:
    J, e = np.eye(3), np.ones(3)
    with pytest.warns(DeprecationWarning) as got:
        ik.pinv_matrix(J, tol=0.5)                    # a function
        ik.SOLVERS["pinv"](J, e, tol=0.5)             # a rule, through Rule.__call__
        ik.SOLVERS["pinv_nullspace"](J, e, tol=0.5)
        damping = ik.SOLVERS["lm_chan"].damping
        assert damping is not None
        damping(0.5, lam=2.0)
    assert [(w.filename, w.lineno) for w in got] == [(__file__, got[0].lineno + k) for k in (0, 1, 2, 5)]


@pytest.mark.parametrize(("kw", "words"), [
    ({"tol": [1e-3]}, "tol must be a positive finite number, got [0.001]"),
    ({"max_iter": [3]}, "max_iter must be a non-negative integer, got [3]"),
    ({"stall_tol": [1e-12]}, "stall_tol must be a number >= 0, got [1e-12]"),
    ({"patience": [5]}, "patience must be None or a non-negative integer, got [5]"),
    ({"window": [3]}, "window must be a non-negative integer, got [3]"),
    ({"progress_tol": [1e-4]}, "progress_tol must be a number >= 0, got [0.0001]"),
])
def test_an_unhashable_stop_setting_is_named_with_its_value(arm, kw: dict[str, object], words: str) -> None:
    sk, ch, q0 = arm
    with pytest.raises(ik.ParameterError) as info:
        ik.solve(sk, q0, [0.1, 0.45, 0.2], ch, **kw)
    assert str(info.value) == words


@pytest.mark.parametrize(("q", "at"), [([0.0, 0.0], 1e-12 * (1.0 + 0.0)), ([2e6, 0.0], 1e-12 * 1e6)])
def test_a_step_of_exactly_the_stall_threshold_stalls(q: list[float], at: float) -> None:
    """``|Δθ| ≤ stall_tol · (1 + |θ|)`` and ``|Δθ| ≤ stall_tol · 10⁶`` (the cap): a step of
    exactly the threshold stalls, one a rounding step more does not."""
    rule = ik.Stop(stall_tol=1e-12)
    progress, start = S.Progress(1, np.inf, 0), S.Start(-1.0, False, None, 1.0)
    assert rule.after_step(0.5, at, q, progress, start) == "stalled"
    assert rule.after_step(0.5, float(np.nextafter(at, 1.0)), q, progress, start) is None


# -- problem: the checks of a chain, a pose and a target, with their words ------------------------------


def test_a_chain_of_another_skeleton_is_refused(arm) -> None:
    sk, ch, q0 = arm
    other = ik.serial_chain([0.3, 0.25, 0.2], dofs=[("rx", "ry", "rz")] * 3)
    for solve in (ik.solve, ik.solve_batch):
        with pytest.raises(ik.ChainError) as info:
            solve(other, None, [[0.1, 0.2, 0.3]], ch)
        assert str(info.value) == "the chain was built for another skeleton"


def test_start_and_end_make_the_chain(arm) -> None:
    sk, _, q0 = arm
    pivot = ik.effector_points(sk, q0, ik.Chain(sk, end="link1"))[0]
    t = pivot + [0.1, 0.3, 0.1]
    r = ik.solve(sk, q0, t, start="link2", end="link3")
    b = ik.solve_batch(sk, q0, [t], start="link2", end="link3")
    for chain in (r.chain, b.chain):
        assert chain.start == "link2" and [bone for bone, _ in chain.dof_names] == ["link2"] * 3 + ["link3"] * 3
    assert r.reason == b.reason[0] == "converged"
    np.testing.assert_array_equal(r.pose.theta[:3], q0[:3])  # link1 is not in the chain: it stays


@pytest.mark.parametrize(("target", "one", "many"), [
    ("abc", "target must be numbers (x, y, z), got 'abc'", "targets must be numbers (x, y, z), got 'abc'"),
    (["a", "b", "c"], "target must be numbers (x, y, z), got ['a', 'b', 'c']",
     "targets must be numbers (x, y, z), got ['a', 'b', 'c']"),
    ([1, 2], "target must have shape (1, 3) for 1 effector(s); got (2,)",
     "targets must have shape (N, 3) for one effector or (N, 1, 3); got (2,)"),
])
def test_a_bad_target_is_named_and_its_shape_said(arm, target: object, one: str, many: str) -> None:
    sk, ch, q0 = arm
    with pytest.raises(ik.TargetError) as info:
        ik.solve(sk, q0, target, ch)
    assert str(info.value) == one
    with pytest.raises(ik.TargetError) as info:
        ik.solve_batch(sk, q0, target, ch)
    assert str(info.value) == many


def test_non_finite_targets_are_counted_by_row(arm) -> None:
    sk, ch, q0 = arm
    T = [[0.1, 0.2, 0.3], [np.nan, 0.0, 0.0], [0.1, 0.2, 0.3], [0.0, np.inf, 0.0]]
    with pytest.raises(ik.TargetError) as info:
        ik.solve_batch(sk, q0, T, ch)
    assert str(info.value) == "targets must be finite: 2 row(s) contain NaN or inf (first: row 1)"


def test_a_wrong_start_pose_is_called_the_start_pose(arm) -> None:
    sk, ch, _ = arm
    words = "the start pose has shape (2,); this skeleton has 9 DOF, so expected (9,)"
    for solve in (ik.solve, ik.solve_batch):
        with pytest.raises(ik.PoseError) as info:
            solve(sk, [0.0, 0.0], [[0.1, 0.2, 0.3]], ch)
        assert str(info.value) == words


def test_limits_clip_the_start_pose_from_both_sides() -> None:
    sk = ik.serial_chain([0.3, 0.25, 0.2], limits=[[(-0.5, 0.5)]] * 3)
    ch = ik.Chain(sk, end="link3")
    r = ik.solve(sk, [0.9, -0.9, 0.3], [0.1, 0.4, 0.0], ch, limits=True, max_iter=0)
    b = ik.solve_batch(sk, [0.9, -0.9, 0.3], [[0.1, 0.4, 0.0]], ch, limits=True, max_iter=0)
    assert r.pose.theta.tolist() == b.theta[0].tolist() == [0.5, -0.5, 0.3]


# -- problem: pinned bones keep their start positions as targets ----------------------------------------


def test_targets_for_the_end_bones_are_completed_with_the_pinned_ones(arm) -> None:
    sk, _, q0 = arm
    ch = ik.Chain(sk, end="link3", pin=["link1"])
    pinned = ik.effector_points(sk, q0, ch)[1]
    t = [[0.1, 0.45, 0.2], [0.2, 0.3, 0.1]]
    for one in (t[0], [t[0]]):  # (3,) or (n_end, 3)
        np.testing.assert_array_equal(ik.solve(sk, q0, one, ch).target, [t[0], pinned])
    for many in (t, [[row] for row in t]):  # (N, 3) or (N, n_end, 3)
        b = ik.solve_batch(sk, q0, many, ch)
        np.testing.assert_array_equal(b.target, [[t[0], pinned], [t[1], pinned]])
        assert b.reason.tolist() == [ik.solve(sk, q0, row, ch).reason for row in t]
    with pytest.raises(ik.TargetError) as info:
        ik.solve(sk, q0, np.zeros((5, 3)), ch)
    assert str(info.value) == "target must have shape (2, 3) for 2 effector(s); got (5, 3)"
    with pytest.raises(ik.TargetError) as info:
        ik.solve_batch(sk, q0, [[0.1, 0.2, 0.3], [0.1, 0.2]], ch)
    assert str(info.value) == "targets must be numbers (x, y, z), got [[0.1, 0.2, 0.3], [0.1, 0.2]]"


# -- problem: the gap beyond reach, on a batch too ---------------------------------------------------


def test_with_root_translation_no_target_is_beyond_reach_in_a_batch() -> None:
    sk = ik.load_asf(data_path("asf/nycu_skeleton.asf"), scale=0.4)
    ch = ik.Chain(sk, start="root", end=["rfingers", "lfingers"], root_translation=True)
    x = ik.effector_points(sk, None, ch)
    T = np.stack([x + [5.0, 0.0, 0.0], x + [0.0, 0.0, 5.0], x + [3.0, 1.0, -2.0]])  # 3 rows, 2 effectors
    b = ik.solve_batch(sk, None, T, ch)
    assert b.reason.tolist() == ["converged"] * 3
    assert b.iterations.tolist() == [ik.solve(sk, None, row, ch).iterations for row in T]


def test_the_batch_gap_is_measured_from_the_chains_first_pivot(arm) -> None:
    sk, _, q0 = arm
    ch = ik.Chain(sk, start="link2", end="link3")  # pivot: the end of link1, 0.3 from the origin
    p = ik.effector_points(sk, q0, ik.Chain(sk, end="link1"))[0]
    t = p - 0.5 * p / np.linalg.norm(p)  # 0.5 from the pivot (reach 0.45), 0.2 from the origin
    assert ik.solve(sk, q0, t, ch).reason == ik.solve_batch(sk, q0, [t], ch).reason[0] == "unreachable"


def test_a_target_exactly_1e_9_reach_beyond_reach_is_not_beyond_it() -> None:
    R = 1953125 / 2**21  # R · 10⁻⁹ = 2⁻³⁰ exactly in floats, and R + 2⁻³⁰ is a float
    assert R * 1e-9 == 2.0**-30
    sk = ik.serial_chain([R])
    ch = ik.Chain(sk, end="link1")
    at, above = [R + 2.0**-30, 0.0, 0.0], [R + 2.0**-29, 0.0, 0.0]
    assert ik.solve(sk, None, at, ch, tol=1e-12).reason == "stalled"  # gap = 10⁻⁹ reach: not beyond
    assert ik.solve_batch(sk, None, [at], ch, tol=1e-12).reason.tolist() == ["stalled"]
    assert ik.solve(sk, None, above, ch, tol=1e-12).reason == "unreachable"
