"""The method registry and the checked parameters (issue 17, items 1-3).

Every method is one registry entry; ``METHODS``/``SOLVERS`` are views of it; a keyword is checked
against the chosen method's entry (a typo names the closest known name, another method's
parameter names the methods that take it, a value out of bounds gives the bounds and the unit);
old names still work with a ``DeprecationWarning``; the records ``Stop`` and ``Stepping`` give
the same solve as the flat keywords.
"""

from __future__ import annotations

import inspect
import warnings

import numpy as np
import pytest

import ikteach as ik
from ikteach.ik import rules as R
from ikteach.ik import stopping as S


@pytest.fixture(scope="module")
def arm():
    sk = ik.serial_chain([0.18, 0.30, 0.25, 0.08], dofs=[("rx", "ry", "rz")] * 4)
    ch = ik.Chain(sk, end="link4")
    return sk, ch, np.full(12, 0.1), np.array([0.3, 0.4, 0.2])


def test_methods_and_solvers_are_views_of_the_registry() -> None:
    assert tuple(ik.METHODS) == tuple(ik.REGISTRY)
    assert set(ik.SOLVERS) == {n for n, m in ik.REGISTRY.items() if m.needs_jacobian}
    assert "ccd" in ik.METHODS and "ccd" not in ik.SOLVERS
    assert all(ik.SOLVERS[n] is ik.REGISTRY[n].rule for n in ik.SOLVERS)
    colours = [m.colour for m in ik.REGISTRY.values()]
    assert len(set(colours)) == len(colours) and all(c.startswith("#") for c in colours)
    assert ik.DEFAULT_METHOD in ik.REGISTRY
    for m in ik.REGISTRY.values():
        for p in m.params:
            assert p.unit in ("length", "length²", "length/radian", "radians", "none") and p.meaning


def test_the_views_answer_like_a_mapping_and_a_sequence_with_clear_messages() -> None:
    """``name in REGISTRY`` and ``.get`` work for any name (the unknown-name error is a KeyError
    too); indexing names a wrong name, a method without a rule, or a name where a position goes."""
    assert "nope" not in ik.REGISTRY and ik.REGISTRY.get("nope") is None
    assert "nope" not in ik.SOLVERS and ik.SOLVERS.get("ccd") is None and ik.SOLVERS.get("dls") is not None
    with pytest.raises(ik.UnknownMethodError, match="unknown method 'dsl'; did you mean `dls`") as err:
        ik.REGISTRY["dsl"]
    assert isinstance(err.value, ik.ParameterError) and isinstance(err.value, KeyError)
    assert str(err.value).startswith("unknown method"), str(err.value)  # not in a KeyError's quotes
    with pytest.raises(ik.UnknownMethodError, match="unknown method 'nope'; choose one of transpose"):
        ik.SOLVERS["nope"]
    with pytest.raises(KeyError, match="'ccd' has no Δθ rule.*REGISTRY\\['ccd'\\] is the method"):
        ik.SOLVERS["ccd"]
    with pytest.raises(TypeError, match=r"sequence of method names.*REGISTRY\['lm'\].*SOLVERS\['lm'\]"):
        ik.METHODS["lm"]  # type: ignore[call-overload]
    assert ik.METHODS[0] == next(iter(ik.REGISTRY)) and list(ik.METHODS[:2]) == list(ik.REGISTRY)[:2]


def test_one_default_method_everywhere() -> None:
    from ikteach.viz.reach_state import ReachState
    from ikteach.viz.widgets import ReachPanel

    for fn in (ik.solve, ik.solve_batch, ik.reach_in_motion, ReachState.build, ReachPanel.__init__):
        assert inspect.signature(fn).parameters["method"].default == ik.DEFAULT_METHOD, fn


def test_a_typo_names_the_closest_parameter(arm) -> None:
    sk, ch, q0, t = arm
    with pytest.raises(ik.ParameterError, match="`lamda`: did you mean `lam`"):
        ik.solve(sk, q0, t, ch, method="dls", lamda=5.0)
    with pytest.raises(ik.ParameterError, match="did you mean `max_iter`"):
        ik.solve(sk, q0, t, ch, maxiter=5)
    with pytest.raises(ik.ParameterError, match="did you mean `dls`"):
        ik.solve(sk, q0, t, ch, method="dsl")


def test_another_methods_parameter_says_who_takes_it(arm) -> None:
    sk, ch, q0, t = arm
    with pytest.raises(ik.ParameterError, match="`lam` is a parameter of dls, dls_svd, lm_chan, not of lm"):
        ik.solve(sk, q0, t, ch, method="lm", lam=5.0)
    with pytest.raises(ik.ParameterError, match="`wbar` is a parameter of lm, not of pinv"):
        ik.solve(sk, q0, t, ch, method="pinv", wbar=0.1)
    with pytest.raises(ik.ParameterError, match="`wbar` is a parameter of lm, not of dls"):
        ik.solve_batch(sk, q0, t[None], ch, method="dls", wbar=0.1)
    # None means "not given": the panel and the command line pass lam=None for every method
    assert ik.solve(sk, q0, t, ch, method="lm", lam=None).success


def test_step_settings_do_not_apply_to_ccd(arm) -> None:
    sk, ch, q0, t = arm
    with pytest.raises(ik.ParameterError, match="step.*Jacobian methods, not to ccd"):
        ik.solve(sk, q0, t, ch, method="ccd", step=0.5)
    with pytest.raises(ik.ParameterError, match="line_search"):
        ik.solve(sk, q0, t, ch, method="ccd", line_search=True)
    assert ik.solve(sk, q0, t, ch, method="ccd", step=1.0).success  # the default is no setting


@pytest.mark.parametrize("method,kw,unit", [("dls", {"lam": -0.1}, "length"), ("lm", {"wbar": -1.0}, "length²"),
                                            ("lm_chan", {"mu": float("nan")}, "none"),
                                            ("sdls", {"gamma_max": 0.0}, "radians"),
                                            ("pinv", {"pinv_tol": -1e-6}, "length/radian")])
def test_out_of_bounds_values_are_refused_with_their_unit(arm, method, kw, unit) -> None:
    sk, ch, q0, t = arm
    with pytest.raises(ik.ParameterError, match=next(iter(kw))) as err:
        ik.solve(sk, q0, t, ch, method=method, **kw)
    assert unit in str(err.value) or "finite" in str(err.value)


def test_old_names_work_with_a_deprecation_warning(arm) -> None:
    sk, ch, q0, t = arm
    new = ik.solve(sk, q0, t, ch, method="lm_chan", mu=2.0)
    with pytest.warns(DeprecationWarning, match="`lam` is now called `mu`"):
        old = ik.solve(sk, q0, t, ch, method="lm_chan", lam=2.0)
    assert old.iterations == new.iterations and np.array_equal(old.pose.theta, new.pose.theta)
    J, e = np.random.default_rng(0).normal(size=(3, 6)), np.array([0.1, -0.2, 0.3])
    with pytest.warns(DeprecationWarning, match="`tol` is now called `pinv_tol`"):
        a = R.pinv(J, e, tol=0.5)
    assert np.array_equal(a, R.pinv(J, e, pinv_tol=0.5))
    with pytest.warns(DeprecationWarning):
        assert np.array_equal(R.pinv_matrix(J, tol=0.5), R.pinv_matrix(J, 0.5))
    with pytest.warns(DeprecationWarning):
        assert ik.REGISTRY["lm_chan"].rule(J, e, lam=3.0).tolist() == R.lm_chan(J, e, mu=3.0).tolist()


def test_records_and_flat_keywords_give_the_same_solve(arm) -> None:
    sk, ch, q0, t = arm
    flat = ik.solve(sk, q0, t, ch, method="dls", lam=0.3, tol=1e-6, max_iter=40, patience=None, step=0.7,
                    clamp_angle=0.2, line_search=True, shrink=0.6)
    rec = ik.solve(sk, q0, t, ch, method=ik.method("dls", lam=0.3), stop=ik.Stop(tol=1e-6, max_iter=40, patience=None),
                   stepping=ik.Stepping(step=0.7, clamp_angle=0.2, line_search=ik.Armijo(shrink=0.6)))
    assert (flat.reason, flat.iterations) == (rec.reason, rec.iterations)
    assert np.array_equal(flat.pose.theta, rec.pose.theta) and np.array_equal(flat.history.step, rec.history.step)
    # a flat keyword overrides the record's field
    assert ik.solve(sk, q0, t, ch, stop=ik.Stop(max_iter=40), max_iter=1).iterations == 1


def test_signatures_are_small() -> None:
    assert len(inspect.signature(ik.solve).parameters) <= 10
    assert len(inspect.signature(S.StopRule.after_step).parameters) - 1 <= 5  # without self


def test_method_setting_is_checked_once_and_frozen() -> None:
    m = ik.method("dls", lam=0.5)
    assert m.name == "dls" and m.params == {"lam": 0.5}
    with pytest.raises(AttributeError):
        m.values = ()  # type: ignore[misc]
    assert ik.method(m, lam=0.25).params == {"lam": 0.25}
    with pytest.raises(ik.ParameterError):
        ik.method("dls", gamma_max=1.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert ik.method("lm_chan", mu=1.5).params == {"mu": 1.5}


def test_a_users_own_rule_takes_its_own_keywords(arm) -> None:
    sk, ch, q0, t = arm
    seen = {}

    def half_pinv(J, e, *, gain=0.5, **_):
        seen["gain"] = gain
        return gain * np.linalg.pinv(J) @ e

    r = ik.solve(sk, q0, t, ch, method=half_pinv, gain=0.9, max_iter=5)
    assert seen["gain"] == 0.9 and r.method == "half_pinv"


def test_save_amc_takes_angle_like_save_asf(tmp_path) -> None:
    sk, motion = ik.load_default()
    clip = ik.Motion(sk, motion.frames[:2])
    ik.save_amc(tmp_path / "a.amc", sk, clip, angle="rad")
    with pytest.warns(DeprecationWarning, match="angle="):
        ik.save_amc(tmp_path / "b.amc", sk, clip, degrees=False)
    assert (tmp_path / "a.amc").read_text() == (tmp_path / "b.amc").read_text()
    assert ":RADIANS" in (tmp_path / "a.amc").read_text()
    with pytest.raises(ik.ParameterError, match="angle"):
        ik.save_amc(tmp_path / "c.amc", sk, clip, angle="grad")
    assert "angle" in inspect.signature(ik.save_asf).parameters


def test_the_docs_method_table_is_the_registry() -> None:
    from ikteach.ik.registry import methods_table

    text = methods_table()
    for name, m in ik.REGISTRY.items():
        assert f"| `{name}` | {m.summary} |" in text
    assert f"is `{ik.DEFAULT_METHOD}`" in text
