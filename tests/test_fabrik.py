"""FABRIK (``method="fabrik"``, :mod:`ikteach.ik.fabrik`): it reaches what is reachable on real and
built skeletons, turns each bone within its own DOF, keeps joint limits, says ``unreachable`` for a
target beyond reach with the chain stretched towards it, and is deterministic."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import data_path

import ikteach as ik
from ikteach.ik.fabrik import backward_reach, fabrik_tree, forward_reach, positions, turn_angle
from ikteach.ik.problem import ik_problem
from ikteach.kinematics.chain import default_chain_bones


def _bundled():
    sk, motion = ik.load_default()
    return sk, motion.frames[0], ik.Chain(sk, start="lowerback", end="rfingers")


def _course():
    sk = ik.load_asf(data_path("asf/nycu_skeleton.asf"), scale=0.4)
    pose = ik.load_amc(data_path("amc/nycu_IK.amc"), sk).pose(0)
    return sk, pose.theta, ik.Chain(sk, start="lowerback", end="rfingers")


def _cmu07():
    sk = ik.load_asf(data_path("asf/07-walk.asf"))
    return sk, ik.load_amc(data_path("amc/07_05-walk.amc"), sk).frames[0], ik.Chain(sk, start="lowerback",
                                                                                   end="rhand")


def _bvh():
    sk, motion = ik.load_bvh(data_path("bvh/02_01.bvh"))
    start, end = default_chain_bones(sk)
    return sk, motion.frames[0], ik.Chain(sk, start=start, end=end)


def _arm():
    sk = ik.serial_chain([0.18, 0.30, 0.25, 0.08], directions=[(1, 0, 0), (0, 1, 0), (0.6, 0.0, 0.8), (0, 0, 1)],
                         dofs=[("rx", "ry", "rz"), ("ry",), ("rx", "rz"), ("rz", "ry", "rx")])
    return sk, np.full(sk.n_dof, 0.2), ik.Chain(sk, end="link4")


SKELETONS = {"bundled": _bundled, "course": _course, "cmu07": _cmu07, "bvh02": _bvh, "mixed arm": _arm}


@pytest.mark.parametrize("name", SKELETONS)
def test_reaches_reachable_targets(name) -> None:
    sk, theta, ch = SKELETONS[name]()
    tol = 1e-3 * ch.reach
    T = ik.random_reachable_targets(sk, theta, ch, 8, seed=7)
    for t in T:
        r = ik.solve(sk, theta, t, ch, method="fabrik", tol=tol, max_iter=500)
        assert r.success and r.reason == "converged" and r.method == "fabrik", (name, r)
        x = ik.forward_kinematics(sk, r.pose).end_of(ch.end)
        assert np.linalg.norm(x - t) == pytest.approx(r.error, abs=1e-12) and r.error < tol
        outside = np.setdiff1d(np.arange(sk.n_dof), ch.dof)
        np.testing.assert_array_equal(r.theta[outside], np.asarray(theta)[outside])  # only chain DOF move


def test_one_dof_bones_turn_about_their_axis_only() -> None:
    sk = ik.planar_arm((1.0, 0.7, 0.4))
    ch = ik.Chain(sk, end="link3")
    t = (0.3, 1.5, 0.0)
    r = ik.solve(sk, np.full(3, 0.3), t, ch, method="fabrik", tol=1e-9, max_iter=500, record_poses=True)
    assert r.success and sk.n_dof == 3
    fk = ik.forward_kinematics(sk, r.history.poses)
    for b in ("link1", "link2", "link3"):  # every joint stays in the arm's plane, z = 0
        assert np.abs(fk.end_of(b)[..., 2]).max() < 1e-12


def test_excluded_dof_stay_and_two_dof_bones_use_only_theirs() -> None:
    sk, theta, _ = _course()
    ch = ik.Chain(sk, start="lowerback", end="rfingers", exclude=[("rhumerus", "ry"), ("thorax", "rx")])
    assert ("rhumerus", "ry") not in ch.dof_names and ("rclavicle", "ry") in ch.dof_names
    t = ik.random_reachable_targets(sk, theta, ch, 1, seed=3)[0]
    r = ik.solve(sk, theta, t, ch, method="fabrik", tol=1e-3, max_iter=500)
    assert r.success
    for bone, dof in (("rhumerus", "ry"), ("thorax", "rx")):
        k = sk.dof_names.index((bone, dof))
        assert r.theta[k] == theta[k]


def test_turn_angle_is_the_least_squares_turn() -> None:
    rng = np.random.default_rng(11)
    a = rng.normal(size=3)
    a /= np.linalg.norm(a)
    p = rng.normal(size=3)
    X = rng.normal(size=(4, 3))
    delta = 0.7
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    R = np.eye(3) + math.sin(delta) * K + (1 - math.cos(delta)) * K @ K  # Rodrigues
    T = p + (X - p) @ R.T
    assert turn_angle(tuple(a), tuple(p), [(tuple(x), tuple(t)) for x, t in zip(X, T, strict=True)]) \
        == pytest.approx(delta, abs=1e-12)
    noisy = T + rng.normal(scale=0.05, size=T.shape)  # the best turn: no nearby angle does better
    best = turn_angle(tuple(a), tuple(p), [(tuple(x), tuple(t)) for x, t in zip(X, noisy, strict=True)])

    def cost(d):
        K2 = np.eye(3) + math.sin(d) * K + (1 - math.cos(d)) * K @ K
        return float(np.sum((p + (X - p) @ K2.T - noisy) ** 2))
    assert all(cost(best) <= cost(best + h) for h in (-1e-3, 1e-3, -0.1, 0.1))
    on_axis = [(tuple(p + 2 * a), tuple(p + 3 * a))]  # nothing off the axis: no turn, not noise
    assert turn_angle(tuple(a), tuple(p), on_axis) == 0.0


def test_reaching_passes_keep_lengths_and_base() -> None:
    sk, theta, ch = _bundled()
    pr = ik_problem(sk, theta, ik.random_reachable_targets(sk, theta, ch, 1, seed=5)[0], ch)
    tree = fabrik_tree(pr.kinematics, pr.q0.tolist())
    p = positions(tree, pr.kinematics.frames(pr.q0.tolist()))
    fwd = forward_reach(tree, p, pr.target)
    out = backward_reach(tree, p, fwd)
    l = tree.effector.index(0)
    np.testing.assert_allclose(fwd[l], pr.target[0])  # forward: the effector on its target
    for n, par in enumerate(tree.parent):
        if par < 0:
            assert out[n] == p[n]  # backward: the base back where it was
        else:
            assert math.dist(out[n], out[par]) == pytest.approx(tree.length[n], abs=1e-12)
            assert math.dist(fwd[n], fwd[par]) == pytest.approx(tree.length[n], abs=1e-12)  # one child each


def test_limits_hold_in_every_iteration() -> None:
    sk, theta, ch = _course()
    assert np.isfinite(ch.lower).any()
    T = ik.random_reachable_targets(sk, theta, ch, 5, seed=2)
    n_ok = 0
    for t in T:
        r = ik.solve(sk, theta, t, ch, method="fabrik", limits=True, tol=1e-3, max_iter=300, record_poses=True)
        q = r.history.poses[:, ch.dof]
        assert np.all(q >= ch.lower - 1e-12) and np.all(q <= ch.upper + 1e-12)
        assert r.reason in ("converged", "limits", "stalled", "max_iter")
        n_ok += r.success
    assert n_ok >= 4


@pytest.mark.parametrize("name", ["ball joints", "planar"])
def test_unreachable_stretches_the_chain_towards_the_target(name) -> None:
    if name == "planar":
        sk = ik.planar_arm((1.0, 0.7, 0.4))
        theta, ch, u = np.array([0.4, 0.5, -0.3]), ik.Chain(sk, end="link3"), np.array([0.6, 0.8, 0.0])
    else:
        sk = ik.serial_chain([0.18, 0.30, 0.25, 0.08], directions=[(1, 0, 0), (0, 1, 0), (0.6, 0.0, 0.8), (0, 0, 1)],
                             dofs=[("rx", "ry", "rz")] * 4)
        theta, ch, u = np.full(sk.n_dof, 0.2), ik.Chain(sk, end="link4"), np.array([0.0, 0.6, 0.8])
    base = ik.forward_kinematics(sk, theta).start_of(ch.first_pivot)
    t = base + 2 * ch.reach * u
    r = ik.solve(sk, theta, t, ch, method="fabrik", tol=1e-6, max_iter=500)
    gap = np.linalg.norm(t - base) - ch.reach
    assert r.reason == "unreachable" and not r.success
    assert r.error - gap < 1e-3 * ch.reach  # stretched out, pointing at the target


def test_unreachable_with_a_twist_joint_ends_as_close_as_lm() -> None:
    sk, theta, ch = _arm()  # link2 turns only about its own direction: the chain cannot stretch fully
    t = ik.forward_kinematics(sk, theta).start_of(ch.first_pivot) + 2 * ch.reach * np.array([0.0, 0.6, 0.8])
    r = ik.solve(sk, theta, t, ch, method="fabrik", tol=1e-6, max_iter=500)
    lm = ik.solve(sk, theta, t, ch, method="lm", tol=1e-6, max_iter=500)
    assert r.reason == lm.reason == "unreachable"
    assert r.error <= 1.01 * lm.error


def test_zero_length_chain_and_zero_length_bone() -> None:
    sk = ik.serial_chain([0.0, 0.0, 0.0], dofs=[("rx", "ry", "rz")] * 3)
    ch = ik.Chain(sk, end="link3")
    theta = np.full(sk.n_dof, 0.1)
    r = ik.solve(sk, theta, (1.0, 0.0, 0.0), ch, method="fabrik")
    assert r.reason == "unreachable" and np.isfinite(r.theta).all()
    assert r.error == pytest.approx(1.0)
    sk = ik.serial_chain([0.5, 0.0, 0.4, 0.3], dofs=[("rx", "ry", "rz"), ("rz",), ("rx", "rz"), ("ry", "rz")])
    ch = ik.Chain(sk, end="link4")
    t = ik.random_reachable_targets(sk, np.zeros(sk.n_dof), ch, 1, seed=1)[0]
    r = ik.solve(sk, np.full(sk.n_dof, 0.2), t, ch, method="fabrik", tol=1e-6, max_iter=500)
    assert r.success


def test_non_finite_target_and_line_search_are_refused() -> None:
    sk, theta, ch = _bundled()
    with pytest.raises(ik.TargetError):
        ik.solve(sk, theta, (np.nan, 0.0, 0.0), ch, method="fabrik")
    with pytest.raises(ik.ParameterError, match="fabrik"):
        ik.solve(sk, theta, (0.0, 1.0, 0.0), ch, method="fabrik", line_search=True)


def test_several_effectors_pinned_bone_and_root_translation() -> None:
    sk, theta, _ = _bundled()
    ch = ik.Chain(sk, start="lowerback", end=["rfingers", "lfingers"])
    here = ik.effector_points(sk, theta, ch)
    tgt = here + np.array([[0.1, 0.05, 0.05], [-0.05, 0.05, 0.1]]) * ch.reach
    r = ik.solve(sk, theta, tgt, ch, method="fabrik", tol=1e-3, max_iter=500)
    assert r.success, r
    np.testing.assert_allclose(ik.effector_points(sk, r.pose, ch), tgt, atol=1e-3)
    ch = ik.Chain(sk, start="root", end="rfingers", root_translation=True, pin=["lfoot"])
    x0 = ik.effector_points(sk, theta, ch)
    t = x0[0] + np.array([0.2, -0.3, 0.1]) * ch.reach
    r = ik.solve(sk, theta, t, ch, method="fabrik", tol=1e-3, max_iter=500)
    assert r.success, r
    foot = ik.effector_points(sk, r.pose, ch)[1]
    assert np.linalg.norm(foot - x0[1]) < 1e-3


def test_deterministic() -> None:
    sk, theta, ch = _course()
    t = ik.random_reachable_targets(sk, theta, ch, 2, seed=9)
    a = ik.solve(sk, theta, t[0], ch, method="fabrik", tol=1e-6, max_iter=200, record_poses=True)
    ik.solve(sk, theta, t[1], ch, method="fabrik", limits=True)  # another problem in between
    b = ik.solve(sk, theta, t[0], ch, method="fabrik", tol=1e-6, max_iter=200, record_poses=True)
    np.testing.assert_array_equal(a.theta, b.theta)
    np.testing.assert_array_equal(a.history.poses, b.history.poses)
    assert a.iterations == b.iterations and a.reason == b.reason


def test_fabrik_is_a_method_everywhere() -> None:
    assert "fabrik" in ik.METHODS and "fabrik" not in ik.SOLVERS


def test_cli_and_panel_run_fabrik(capsys) -> None:
    import json

    from ikteach.cli import main
    args = [str(data_path("asf/nycu_skeleton.asf")), "--amc", str(data_path("amc/nycu_IK.amc")), "--scale", "0.4",
            "--start", "lowerback", "--end", "rfingers", "--target", "-0.0692501", "3.85358", "-1.63441"]
    rc = main(["solve", *args, "--method", "fabrik", "--max-iter", "500", "--json"])
    out = capsys.readouterr()
    assert rc == 0, out.err
    d = json.loads(out.out)
    assert d["method"] == "fabrik" and d["reason"] == "converged" and d["error"] < 1e-3
    sk, motion = ik.load_default()
    pose = motion.pose(0)
    e = ik.forward_kinematics(sk, pose).end_of("rfingers")
    panel = ik.ReachPanel(sk, pose, start="lowerback", end="rfingers", target=e + [0.1, 0.1, 0.05], max_iter=200,
                          live=False)
    panel.method_w.value = "fabrik"
    assert panel.result.method == "fabrik" and panel.result.success


def test_the_page_solves_fabrik_itself() -> None:
    from ikteach.viz.page_link import page_methods, why_kernel

    assert {"ccd", "fabrik"} <= set(page_methods())  # ik.js runs it: the panel need not ask the kernel
    assert why_kernel("fabrik", {}) == ""
