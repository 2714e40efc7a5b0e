"""One contract for every method in the registry, and for a throw-away method this file registers.

Each registered method (every Jacobian rule, CCD, FABRIK, and ``throwaway``: a damped rule
``Δθ = Jᵀ (J Jᵀ + c I)⁻¹ e`` with its own parameter ``c``, registered here and nowhere else) on the
same problems: a reachable target, an unreachable one, joint limits that hold the chain, a
singular (straight) start pose, a non-finite target, a zero-length chain and a pose of the wrong
length. The contract: only the reasons of ``REASONS``, and those a problem allows; the pose
returned is finite, inside the limits, no worse than the start, and the one whose error the result
reports; bad input is the project's own error (``TargetError``, ``PoseError``); for a damped method
``solve_batch`` equals ``solve`` row by row. Then the throw-away method goes, without an edit,
through the command line, the reach panel and notebook 09's table and colour code.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import ikteach as ik
from ikteach.ik.params import Param
from ikteach.ik.registry import Method
from ikteach.ik.rules import Rule, solve_damped

ROOT = Path(__file__).resolve().parent.parent
LENGTHS = [0.18, 0.30, 0.25, 0.08]


def _throwaway_damping(e2, *, c=1e-2, **_):
    return c + 0.0 * e2


def _throwaway(J, e, *, c=1e-2, **_):
    """``Δθ = Jᵀ (J Jᵀ + c I)⁻¹ e`` (``c`` length²): a method no notebook, panel or CLI knows."""
    return J.T @ solve_damped(J, e, float(c))


THROWAWAY = Method("throwaway", "a test's own damped rule", (Param("c", "constant damping", "length²", 1e-2),),
                   rule=Rule("throwaway", _throwaway, _throwaway_damping), reference="this test")


@pytest.fixture(scope="module", autouse=True)
def throwaway():
    m = ik.register(THROWAWAY)
    yield m
    ik.unregister("throwaway")


def _methods() -> list[str]:
    return [*ik.METHODS, *([] if "throwaway" in ik.METHODS else ["throwaway"])]


def _arm(limits=None):
    sk = ik.serial_chain(LENGTHS, dofs=[("rx", "ry", "rz")] * 4, limits=limits)
    return sk, ik.Chain(sk, end="link4")


def _check_result(sk, ch, t, start, r, allowed) -> None:
    """The parts of the contract every solve keeps."""
    assert r.reason in ik.REASONS and r.reason in allowed, (r.method, r.reason, r.message)
    assert r.success == (r.reason == "converged")
    th = r.pose.theta
    assert np.all(np.isfinite(th))
    x = ik.effector_points(sk, r.pose, ch)
    assert r.error == pytest.approx(float(np.linalg.norm(np.asarray(t) - x)), abs=1e-12)  # the pose it reports
    e0 = float(np.linalg.norm(np.asarray(t) - ik.effector_points(sk, start, ch)))
    assert r.error <= e0 + 1e-12  # the best pose seen is returned, never worse than the start
    errs = r.history.error
    if r.reason == "converged":  # the last pose, within tol
        assert r.error == pytest.approx(errs[-1], abs=1e-12)
    else:  # the best: a later error lower only by rounding (1e-9 relative) is not a new best
        assert np.min(errs) <= r.error <= np.min(errs) * (1 + 1e-9) + 1e-15


@pytest.mark.parametrize("method", _methods())
def test_reachable(method) -> None:
    sk, ch = _arm()
    q = np.random.default_rng(7).uniform(-1.0, 1.0, ch.n_dof)
    t = ik.ChainKinematics(ch, np.zeros(sk.n_dof)).evaluate_many(q[None], jac=False)[0][0, 0]
    start = np.full(sk.n_dof, 0.1)
    r = ik.solve(sk, start, t, ch, method=method, tol=1e-4 * ch.reach, max_iter=300)
    _check_result(sk, ch, t, start, r, set(ik.REASONS) - {"unreachable", "limits", "numerical"})
    assert r.method == method


@pytest.mark.parametrize("method", _methods())
def test_unreachable(method) -> None:
    sk, ch = _arm()
    t = np.array([0.0, 2.0 * ch.reach, 0.0])
    start = np.full(sk.n_dof, 0.1)
    r = ik.solve(sk, start, t, ch, method=method, max_iter=300)
    _check_result(sk, ch, t, start, r, {"unreachable", "singular"})
    assert r.error >= 2.0 * ch.reach - ch.reach - 1e-9  # |e| ≥ |t − p_0| − reach


@pytest.mark.parametrize("method", _methods())
def test_at_the_limits(method) -> None:
    sk, ch = _arm(limits=[[(-0.3, 0.3)] * 3] * 4)
    t = np.array([0.0, -0.2, 0.5])  # behind the chain: the limits hold it away
    start = np.zeros(sk.n_dof)
    r = ik.solve(sk, start, t, ch, method=method, limits=True, max_iter=300)
    _check_result(sk, ch, t, start, r, {"limits", "stalled", "max_iter", "singular", "diverged", "converged"})
    q = r.pose.theta[ch.dof]
    assert np.all(q >= ch.lower - 1e-12) and np.all(q <= ch.upper + 1e-12)
    assert r.reason != "converged"


@pytest.mark.parametrize("method", _methods())
def test_singular_start_pose(method) -> None:
    sk, ch = _arm()  # the rest pose is a straight arm: J has rank 2 along it
    assert ik.singular_values(ik.jacobian(sk, np.zeros(sk.n_dof), ch))[-1] < 1e-12
    t = np.array([0.2, 0.5, 0.2])
    start = np.zeros(sk.n_dof)
    r = ik.solve(sk, start, t, ch, method=method, max_iter=300)
    _check_result(sk, ch, t, start, r, set(ik.REASONS) - {"unreachable", "limits"})


@pytest.mark.parametrize("method", _methods())
def test_non_finite_target_and_wrong_pose(method) -> None:
    sk, ch = _arm()
    for bad in ([np.nan, 0.0, 0.0], [0.0, np.inf, 0.0]):
        with pytest.raises(ik.TargetError):
            ik.solve(sk, None, bad, ch, method=method)
    for pose in (np.zeros(sk.n_dof + 1), np.zeros(3), [[0.0] * sk.n_dof]):
        with pytest.raises(ik.PoseError):
            ik.solve(sk, pose, [0.1, 0.2, 0.3], ch, method=method)


@pytest.mark.parametrize("method", _methods())
def test_zero_length_chain(method) -> None:
    sk = ik.serial_chain([0.0, 0.0, 0.0], dofs=[("rz", "rx")] * 3)
    ch = ik.Chain(sk, end="link3")
    assert ch.reach == 0.0
    t = np.array([0.1, 0.0, 0.0])
    r = ik.solve(sk, None, t, ch, method=method, max_iter=50)
    _check_result(sk, ch, t, np.zeros(sk.n_dof), r, {"unreachable", "singular"})
    assert r.error == pytest.approx(0.1, abs=1e-12)


def test_wrong_lengths_of_a_secondary_goal_are_pose_errors() -> None:
    sk, ch = _arm()
    with pytest.raises(ik.PoseError, match="φ"):
        ik.solve(sk, None, [0.1, 0.2, 0.3], ch, method="pinv_nullspace", secondary=lambda q: np.zeros(3))
    with pytest.raises(ik.PoseError, match="phi"):
        ik.solve(sk, None, [0.1, 0.2, 0.3], ch, method="pinv_nullspace", phi=np.zeros(5))
    with pytest.raises(ik.ParameterError, match="jacobian"):
        ik.solve(sk, None, [0.1, 0.2, 0.3], ch, jacobian=lambda s, th, c: np.zeros((2, ch.n_dof)))


@pytest.mark.parametrize("method", [m for m in _methods() if m == "throwaway" or ik.REGISTRY[m].damped])
@pytest.mark.parametrize("limits", [False, True])
def test_solve_batch_equals_solve_row_by_row(method, limits) -> None:
    sk, ch = _arm(limits=[[(-1.5, 1.5)] * 3] * 4)
    q = np.random.default_rng(3).uniform(-1.5, 1.5, (12, ch.n_dof))
    T = ik.ChainKinematics(ch, np.zeros(sk.n_dof)).evaluate_many(q, jac=False)[0][:, 0]
    T = np.vstack([T, [[0.0, 2.0, 0.0]], [[0.0, -0.2, 0.5]]])
    start = np.full(sk.n_dof, 0.1)
    batch = ik.solve_batch(sk, start, T, ch, method=method, limits=limits, tol=1e-5)
    full = batch.full_theta()
    for i, t in enumerate(T):
        one = ik.solve(sk, start, t, ch, method=method, limits=limits, tol=1e-5)
        assert (one.reason, one.iterations) == (batch.reason[i], batch.iterations[i]), (i, one)
        np.testing.assert_allclose(one.pose.theta, full[i], atol=1e-9)


def test_the_command_line_takes_the_throwaway_method(capsys) -> None:
    from ikteach.cli import main

    sk, motion = ik.load_default()
    t = ik.forward_kinematics(sk, motion.pose(0)).end_of("rhand") + [2.0, 1.0, 0.5]
    code = main(["solve", "--start", "rclavicle", "--end", "rhand", "--method", "throwaway", "--param", "c=0.05",
                 "--target", *map(str, t), "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and out["method"] == "throwaway" and out["params"] == {"c": 0.05}
    assert main(["solve", "--start", "rclavicle", "--end", "rhand", "--method", "throwaway", "--param", "lam=1",
                 "--target", *map(str, t)]) == 2
    assert "not of throwaway" in capsys.readouterr().err


def test_the_panel_takes_the_throwaway_method() -> None:
    sk, motion = ik.load_default()
    panel = ik.ReachPanel(sk, motion.pose(0), view="matplotlib", live=False)
    assert "throwaway" in panel.method_w.options
    panel.method_w.value = "throwaway"
    assert panel.result is not None and panel.result.method == "throwaway" and panel.message_text == ""
    assert panel.lam_w.disabled and "throwaway takes no λ (its parameters: c)" in panel.lam_w.tooltip
    assert not panel.step_w.disabled
    panel.method_w.value = "ccd"
    assert panel.step_w.disabled and panel.result.method == "ccd"
    panel.method_w.value = "dls"
    assert not panel.lam_w.disabled and not panel.step_w.disabled


def _cells(nb: Path, *needles: str) -> list[str]:
    cells = json.loads(nb.read_text())["cells"]
    return ["".join(c["source"]) for c in cells if c["cell_type"] == "code"
            and any(n in "".join(c["source"]) for n in needles)]


def test_notebook_09s_table_and_colours_take_the_throwaway_method() -> None:
    """Notebook 09's table and figure code, run as it is on a small benchmark of every method,
    the throw-away one included: each method gets its own colour from the registry."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sk, ch = _arm()
    T = ik.random_reachable_targets(sk, np.full(sk.n_dof, 0.3), ch, 3, seed=1)
    methods = list(ik.METHODS)
    assert "throwaway" in methods and len(methods) > 12  # more than the lecture palette's twelve colours
    rows = ik.benchmark(sk, np.full(sk.n_dof, 0.3), ch, T, methods, tol=1e-3 * ch.reach, max_iter=50)
    loop = ik.benchmark(sk, np.full(sk.n_dof, 0.3), ch, T, ["lm"], use_batch=False, tol=1e-3 * ch.reach, max_iter=50)
    table = {"arm": {r.method: r for r in rows} | {"lm (loop)": loop[0]},
             "arm again": {r.method: r for r in rows} | {"lm (loop)": loop[0]}}
    ns = {"ikteach": ik, "np": np, "plt": plt, "METHODS": methods, "TABLE": table,
          "CHAINS": {"arm": (sk, None, ch), "arm again": (sk, None, ch)}}
    code = _cells(ROOT / "notebooks" / "09_benchmark_table.ipynb", "BATCHED =", "COLOUR =")
    assert len(code) == 2
    for src in code:
        exec(compile(src, "notebook 09", "exec"), ns)  # noqa: S102  # the notebook's own code
    assert set(ns["COLOUR"]) >= set(methods) and ns["COLOUR"]["throwaway"] == ik.REGISTRY["throwaway"].colour
    assert len({ns["COLOUR"][m] for m in methods}) == len(methods)
    assert "throwaway" in ns["BATCHED"]
    plt.close("all")
