"""ikteach.analysis: conditioning measures, path tracking, damping sweeps, random targets, benchmark rows."""

from __future__ import annotations

import numpy as np
import pytest

import ikteach
from ikteach.analysis.benchmark import benchmark
from ikteach.analysis.columns import dof_axes, with_all_rotations
from ikteach.analysis.conditioning import condition_number, manipulability, singular_values
from ikteach.analysis.damping import damping_sweep
from ikteach.analysis.targets import random_reachable_targets
from ikteach.analysis.tracking import track


@pytest.fixture(scope="module")
def arm():
    sk = ikteach.planar_arm((1.0, 0.8))
    return sk, ikteach.Chain(sk, start="link1", end="link2")


@pytest.mark.parametrize("t2", [1.2, 0.3, 1e-2, 1e-4])
def test_manipulability_of_planar_arm_is_l1_l2_sin(arm, t2):
    sk, ch = arm
    J = ikteach.jacobian(sk, np.array([0.4, t2]), ch)[:2]
    assert manipulability(J) == pytest.approx(0.8 * abs(np.sin(t2)), rel=1e-9)
    assert manipulability(J) == pytest.approx(np.sqrt(np.linalg.det(J @ J.T)), rel=1e-6)


def test_condition_number_grows_as_the_arm_stretches(arm):
    sk, ch = arm
    c = [condition_number(ikteach.jacobian(sk, np.array([0.1, t]), ch)[:2]) for t in (1.0, 0.1, 0.01)]
    assert c[0] < c[1] < c[2]
    assert c[2] / c[1] == pytest.approx(10, rel=0.05)
    assert condition_number(np.zeros((3, 4))) == float("inf")
    assert manipulability(np.zeros((3, 4))) == 0.0


def test_singular_values_sorted():
    s = singular_values(np.diag([1.0, 3.0, 2.0]))
    assert list(s) == [3.0, 2.0, 1.0]


def test_track_follows_a_reachable_path_and_records_everything(arm):
    sk, ch = arm
    ang = np.linspace(0.2, 1.0, 15)
    path = np.stack([1.2 * np.cos(ang), 1.2 * np.sin(ang), 0 * ang], axis=1)
    tr = track(sk, np.array([0.3, 0.8]), ch, path, method="dls", iterations=20, lam=0.01)
    assert tr.theta.shape == (15, 2) and tr.error.shape == (15,)
    assert tr.error.max() < 1e-3
    assert np.all(np.isfinite(tr.cond)) and np.all(tr.manip > 0)
    assert tr.jitter >= 0 and tr.max_dtheta > 0
    assert len(tr.results) == 15


def test_damping_sweep_trades_error_for_jitter(arm):
    sk, ch = arm
    s = np.linspace(0, 1, 40)
    # out to beyond reach (1.8) and back: the stretched, singular arm
    r = np.concatenate([1.0 + 0.9 * s, 1.9 - 0.9 * s])
    a = np.concatenate([0.5 + 0.3 * s, 0.8 - 0.3 * s])
    path = np.stack([r * np.cos(a), r * np.sin(a), 0 * r], axis=1)
    sw = damping_sweep(sk, np.array([0.2, 1.5]), ch, path, [1e-4, 1e-2, 1.0], iterations=1)
    assert sw.lams.shape == sw.mean_error.shape == sw.jitter.shape == (3,)
    assert sw.jitter[0] > sw.jitter[-1]
    assert sw.mean_error[-1] > sw.mean_error[1]


def test_random_reachable_targets_are_reached_and_seeded():
    cs = ikteach.course_setup()
    ch = cs.chain
    T = random_reachable_targets(cs.sk, cs.pose, ch, 5, seed=3)
    assert T.shape == (5, 3)
    assert np.array_equal(T, random_reachable_targets(cs.sk, cs.pose, ch, 5, seed=3))
    assert not np.array_equal(T, random_reachable_targets(cs.sk, cs.pose, ch, 5, seed=4))
    for t in T:
        assert ikteach.solve(cs.sk, cs.pose, t, chain=ch, method="lm", max_iter=300, tol=1e-4 * ch.reach).success


def test_benchmark_rows(arm):
    sk, ch = arm
    T = random_reachable_targets(sk, np.zeros(2), ch, 30, seed=1)
    rows = benchmark(sk, np.array([0.1, 0.5]), ch, T, ["lm", "transpose", "ccd"], sample={"ccd": 10},
                       max_iter=500, tol=1e-6)
    assert [r.method for r in rows] == ["lm", "transpose", "ccd"]
    assert rows[2].n == 10 and rows[0].n == 30
    for r in rows:
        assert 0 <= r.success_pct <= 100 and r.seconds_per_solve > 0 and r.mean_iterations >= 1
    assert rows[0].success_pct >= 90
    assert rows[0].as_tuple()[0] == "lm"


def test_dof_axes_rebuild_the_analytic_jacobian():
    cs = ikteach.course_setup()
    ch = cs.chain
    a, p = dof_axes(cs.sk, cs.pose, ch)
    e = ikteach.forward_kinematics(cs.sk, cs.pose).end_of(ch.end)
    assert np.allclose(np.linalg.norm(a, axis=1), 1.0)
    assert np.allclose(np.cross(a, e - p).T, ikteach.jacobian(cs.sk, cs.pose, ch), atol=1e-12)


def test_dof_axes_translation_columns():
    cs = ikteach.course_setup()
    ch = ikteach.Chain(cs.sk, start=cs.start, end=cs.end, root_translation=True)
    a, p = dof_axes(cs.sk, cs.pose, ch)
    J = ikteach.jacobian(cs.sk, cs.pose, ch)
    tr = [j for j, (_, d) in enumerate(ch.dof_names) if d.startswith("t")]
    assert len(tr) == 3 and np.all(np.isnan(p[tr]))
    assert np.allclose(a[tr].T, J[:, tr])


def test_with_all_rotations_keeps_fk_and_widens_the_chain():
    cs = ikteach.course_setup()
    ch = cs.chain
    sk3 = with_all_rotations(cs.sk, ch.bones)
    ch3 = ikteach.Chain(sk3, start=ch.start, end=ch.end)
    assert ch3.n_dof == 3 * len([b for b in ch.bones if any(d.startswith("r") for d in cs.sk.bone(b).dof)])
    p3 = ikteach.Pose.from_dict(sk3, cs.pose.as_dict())
    assert np.allclose(ikteach.forward_kinematics(sk3, p3).end, ikteach.forward_kinematics(cs.sk, cs.pose).end)
    J3 = ikteach.jacobian(sk3, p3, ch3)
    real = [ch3.dof_names.index(n) for n in ch.dof_names]
    assert np.allclose(J3[:, real], ikteach.jacobian(cs.sk, cs.pose, ch), atol=1e-12)


def test_benchmark_rows_say_how_far_the_solutions_lie_from_the_start(arm):
    sk, ch = arm
    start = np.array([0.1, 0.5])
    T = random_reachable_targets(sk, np.zeros(2), ch, 12, seed=2)
    rows = {r.method: r for r in benchmark(sk, start, ch, T, ["lm", "fabrik"], max_iter=500, tol=1e-8)}
    for m, r in rows.items():  # the same numbers from the solves themselves
        sols = [ikteach.solve(sk, start, t, chain=ch, method=m, max_iter=500, tol=1e-8) for t in T]
        ok = [s for s in sols if s.success]
        assert len(ok) == round(r.success_pct * len(T) / 100) > 0
        dth = [np.linalg.norm(np.angle(np.exp(1j * (s.theta - start)))) for s in ok]  # each turn in (−π, π]
        assert r.mean_dtheta == pytest.approx(np.mean(dth), rel=1e-6)
        ends = [np.linalg.norm(ikteach.forward_kinematics(sk, s.pose).end_of(b)
                               - ikteach.forward_kinematics(sk, start).end_of(b)) for s in ok for b in ch.bones]
        assert r.mean_displacement == pytest.approx(np.mean(ends), rel=1e-6)
    dth, disp = ikteach.distance_from_start(sk, start, ch, np.array([start, start + [0.3, -0.4], start + 2 * np.pi]))
    assert dth[0] == 0 and disp[0] == 0 and dth[1] == pytest.approx(0.5)
    assert dth[2] == pytest.approx(0, abs=1e-12) and disp[2] == pytest.approx(0, abs=1e-12)  # a full turn: no turn
