"""ikteach.convergence_order: error ratios and the order of convergence, on sequences of known
order and on solves whose order follows from their formula (pinv: Gauss–Newton on a zero-residual
problem, quadratic; DLS with a fixed λ: linear with rate λ²/(σ_min² + λ²) at the solution)."""

from __future__ import annotations

import numpy as np
import pytest

import ikteach


def test_linear_sequence_has_order_one_and_its_rate():
    c = ikteach.convergence_order(0.3 * 0.2 ** np.arange(12))
    assert c.kind == "linear"
    assert c.order == pytest.approx(1.0, abs=1e-9)
    assert c.rate == pytest.approx(0.2)
    assert np.allclose(c.ratio, 0.2)


def test_quadratic_sequence_has_order_two():
    e = [0.1]
    for _ in range(4):
        e.append(3.0 * e[-1] ** 2)
    c = ikteach.convergence_order(e)
    assert c.kind == "quadratic"
    assert c.order == pytest.approx(2.0, rel=1e-9)
    assert np.allclose(c.ratio2, 3.0)


def test_superlinear_sequence_between_one_and_two():
    e = [0.5]
    for _ in range(6):
        e.append(e[-1] ** 1.35)
    c = ikteach.convergence_order(e)
    assert c.kind == "superlinear" and c.order == pytest.approx(1.35, rel=1e-9)


def test_errors_at_the_floor_are_dropped_with_all_after():
    e = [1.0, 0.1, 0.01, 1e-3, 1e-4, 1e-17, 3e-16]
    c = ikteach.convergence_order(e)
    assert list(c.errors) == e[:5] and c.floor == pytest.approx(1e-12)
    c0 = ikteach.convergence_order([1.0, 0.5, 0.25, 0.0])
    assert len(c0.errors) == 3 and c0.kind == "too few iterations"
    assert "too few" in str(c0)


def test_growing_errors_are_not_converging():
    assert ikteach.convergence_order(1.5 ** np.arange(8)).kind == "not converging"


def test_bad_errors_are_a_parameter_error():
    with pytest.raises(ikteach.ParameterError, match="finite"):
        ikteach.convergence_order([1.0, np.nan, 0.1])
    with pytest.raises(ikteach.ParameterError, match="≥ 0"):
        ikteach.convergence_order([1.0, -0.1])


@pytest.fixture(scope="module")
def course():
    return ikteach.course_setup()


def _solve(cs, method, **kw):
    R = cs.chain.reach
    return ikteach.solve(cs.sk, cs.pose, cs.target, chain=cs.chain, method=method,
                         tol=1e-11 * R, max_iter=200, patience=None, **kw)


def test_pseudoinverse_converges_quadratically(course):
    r = _solve(course, "pinv")
    c = ikteach.convergence_order(r, floor=1e-12 * course.chain.reach)
    assert r.success and c.kind == "quadratic", c
    assert c.ratio[-1] < 1e-3


def test_dls_converges_linearly_at_the_rate_its_formula_predicts(course):
    R = course.chain.reach
    lam = 0.05 * R
    r = _solve(course, "dls", lam=lam)
    c = ikteach.convergence_order(r, floor=1e-12 * R)
    assert r.success and c.kind == "linear", c
    s = ikteach.singular_values(ikteach.jacobian(course.sk, r.pose, course.chain))
    predicted = lam**2 / (s[-1] ** 2 + lam**2)
    assert c.rate == pytest.approx(predicted, rel=0.02)
    assert c.order == pytest.approx(1.0, abs=0.05)


def test_result_and_its_error_array_give_the_same(course):
    r = _solve(course, "lm")
    a = ikteach.convergence_order(r)
    b = ikteach.convergence_order(r.history.error)
    assert np.array_equal(a.ratio, b.ratio) and a.kind == b.kind
