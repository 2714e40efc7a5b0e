"""The homework report's code (``ikteach.course.report`` and ``report_loop``): the translation
agrees with the library where the report is right, differs where it is not, and the loop is the
framework's (no patience rule)."""

from __future__ import annotations

import numpy as np
import pytest

import ikteach
from ikteach.course.report import (
    ReportCode,
    ReportCodeError,
    report_columns,
    report_jacobian,
    report_svd_inverse,
    sign_choices,
    svd_convention,
)
from ikteach.course.report_loop import _Batch, report_loop, report_runs

F64 = ReportCode(dtype=np.float64)


@pytest.fixture(scope="module")
def hw() -> ikteach.CourseSetup:
    return ikteach.homework_setup()


def _poses(c: ikteach.CourseSetup) -> list[np.ndarray]:
    out = [c.pose.theta.copy()]
    th = c.pose.theta.copy()
    th[c.chain.dof] += np.random.default_rng(3).uniform(-0.5, 0.5, c.chain.n_dof)
    return out + [th]


def test_columns_are_the_reports(hw: ikteach.CourseSetup) -> None:
    bones, col = report_columns(hw.sk, hw.chain)
    assert bones[0] == "rfingers" and bones[-1] == "lowerback" and len(bones) == 9
    assert len(col) == 19 and len(set(col.tolist())) == 19 and col.max() < 27
    for (b, d), k in zip(hw.chain.dof_names, col, strict=True):
        assert k == 3 * bones.index(b) + "xyz".index(d[1])


@pytest.mark.parametrize("setup", ["homework", "bundled"])
def test_euler_axes_give_the_library_jacobian(setup: str, hw: ikteach.CourseSetup) -> None:
    c = hw if setup == "homework" else ikteach.course_setup()
    _, col = report_columns(c.sk, c.chain)
    for th in _poses(c):
        J = report_jacobian(c.sk, th, c.chain, F64.but(axes="euler"))
        assert J.shape == (3, 3 * len(c.chain.bones))
        np.testing.assert_allclose(J[:, col], ikteach.jacobian(c.sk, th, c.chain), atol=1e-12)
        assert not np.delete(J, col, axis=1).any()          # a DOF the bone lacks: zero column


def test_local_axes_are_the_columns_of_the_bones_own_rotation(hw: ikteach.CourseSetup) -> None:
    sk, chain = hw.sk, hw.chain
    th = _poses(hw)[1]
    J = report_jacobian(sk, th, chain, F64)
    fk = ikteach.forward_kinematics(sk, th)
    e = fk.end_of(chain.end)
    pose = ikteach.Pose(sk, th)
    bones, col = report_columns(sk, chain)
    for (b, d), k in zip(chain.dof_names, col, strict=True):
        ang = {a: pose[b, a] if ("r" + a[1:]) in sk.bone(b).dof else 0.0 for a in ("rx", "ry", "rz")}
        M = ikteach.Rz(ang["rz"]) @ ikteach.Ry(ang["ry"]) @ ikteach.Rx(ang["rx"])
        want = np.cross(M[:, "xyz".index(d[1])], e - fk.start_of(b))
        np.testing.assert_allclose(J[:, k], want, atol=1e-12)
    assert np.abs(J[:, col] - ikteach.jacobian(sk, th, chain)).max() > 0.1   # and it is wrong


@pytest.mark.parametrize("axes", ["local", "world", "euler"])
@pytest.mark.parametrize("lever", ["end", "bone"])
def test_the_batched_jacobian_is_the_readable_one(axes: str, lever: str, hw: ikteach.CourseSetup) -> None:
    code = F64.but(axes=axes, lever=lever)
    th = np.stack(_poses(hw))
    x, J = _Batch(hw.sk, hw.chain, th[0], code)(th)
    for b in range(2):
        np.testing.assert_allclose(J[b], report_jacobian(hw.sk, th[b], hw.chain, code), atol=1e-12)
        np.testing.assert_allclose(x[b], ikteach.forward_kinematics(hw.sk, th[b]).end_of(hw.chain.end),
                                   atol=1e-12)


def test_a_chain_across_the_root_uses_full_fk() -> None:
    c = ikteach.homework_setup()
    chain = ikteach.Chain(c.sk, start="lfemur", end="rfingers")
    th = np.stack(_poses(c)[:1] * 2)
    batch = _Batch(c.sk, chain, th[0], F64)
    assert batch.path is None
    _, J = batch(th)
    np.testing.assert_allclose(J[0], report_jacobian(c.sk, th[0], chain, F64), atol=1e-12)


def test_the_svd_inverse_with_the_transpose_is_the_pseudoinverse(hw: ikteach.CourseSetup) -> None:
    J = report_jacobian(hw.sk, hw.pose.theta, hw.chain, F64.but(axes="euler"))
    for sg in [None, *sign_choices()]:
        np.testing.assert_allclose(report_svd_inverse(J, F64.but(signs=sg)), np.linalg.pinv(J), atol=1e-10)
    J32 = J.astype(np.float32)
    P32 = report_svd_inverse(J32)
    assert P32.dtype == np.float32 and P32.shape == (27, 3)
    np.testing.assert_allclose(P32, np.linalg.pinv(J), rtol=0, atol=1e-4 * np.abs(np.linalg.pinv(J)).max())


def test_without_the_transpose_the_sign_choice_matters(hw: ikteach.CourseSetup) -> None:
    J = ikteach.jacobian(hw.sk, hw.pose, hw.chain)
    P = {sg: report_svd_inverse(J, F64.but(transpose=False, signs=sg)) for sg in sign_choices()}
    for sg in sign_choices():
        flipped = (-sg[0], -sg[1], -sg[2])
        np.testing.assert_allclose(P[sg], P[flipped], atol=1e-12)      # all three flipped: the same
    distinct = {np.round(P[sg], 9).tobytes() for sg in sign_choices()}
    assert len(distinct) == 4
    for sg in sign_choices():   # J J⁺ = U D U with D = diag(signs): a rotation or reflection, not I
        JP = J @ P[sg]
        assert np.allclose(JP @ JP.T, np.eye(3), atol=1e-9) and not np.allclose(JP, np.eye(3), atol=1e-3)


def test_the_convention_makes_the_largest_entry_positive() -> None:
    U = np.linalg.svd(np.random.default_rng(0).normal(size=(4, 3, 7)), full_matrices=False)[0]
    V = U * svd_convention(U)[..., None, :]
    big = np.take_along_axis(V, np.argmax(np.abs(V), axis=-2)[..., None, :], axis=-2)
    assert (big > 0).all()
    np.testing.assert_array_equal(svd_convention(-U), -svd_convention(U))


def test_the_loop_with_correct_pieces_is_the_librarys_solve(hw: ikteach.CourseSetup) -> None:
    run = report_loop(hw.sk, hw.pose.theta, hw.target, hw.chain, 0.5, F64.but(axes="euler"))
    lib = ikteach.solve(hw.sk, hw.pose, hw.target, chain=hw.chain, method="pinv", step=0.5, tol=1e-3,
                        max_iter=10000, patience=None)
    assert run.converged and run.iterations == lib.iterations == 13
    np.testing.assert_allclose(run.errors, lib.history.error, rtol=1e-9)


def test_the_reports_code_and_the_issues_reconstruction(hw: ikteach.CourseSetup) -> None:
    """The listing (local axes, float32) converges slowly at step 0.5; world-matrix axes + the
    bone's own lever arm + V Σ⁺ U (the reconstruction issue 18 measured) in 27 iterations."""
    as_written = report_loop(hw.sk, hw.pose.theta, hw.target, hw.chain, 0.5)
    assert as_written.converged and 20 * 13 < as_written.iterations < 10000
    assert as_written.errors.dtype == np.float64 and as_written.error < 1e-3
    rec = report_loop(hw.sk, hw.pose.theta, hw.target, hw.chain, 0.5,
                      F64.but(axes="world", lever="bone", transpose=False))
    assert rec.converged and rec.iterations == 27 and abs(rec.error - 0.000764) < 5e-6


def test_runs_side_by_side_equal_runs_alone(hw: ikteach.CourseSetup) -> None:
    codes = [(0.5, ReportCode(axes="euler")), (0.3, F64.but(axes="euler")), (0.5, F64.but(axes="euler", degrees=True))]
    together = report_runs(hw.sk, hw.pose.theta, hw.target, hw.chain, codes, max_iter=60)
    for (step, code), run in zip(codes, together, strict=True):
        alone = report_loop(hw.sk, hw.pose.theta, hw.target, hw.chain, step, code, max_iter=60)
        np.testing.assert_array_equal(run.errors, alone.errors)
    assert together[2].iterations == 60 and not together[2].converged      # degrees: π/180 of the step
    assert together[0].converged and together[0].iterations == 13


def test_bad_readings_raise() -> None:
    with pytest.raises(ReportCodeError, match="axes"):
        ReportCode(axes="columns")
    with pytest.raises(ReportCodeError, match="lever"):
        ReportCode(lever="pivot")
    with pytest.raises(ReportCodeError, match="signs"):
        ReportCode(signs=(1, 2, 1))
    c = ikteach.homework_setup()
    with pytest.raises(ReportCodeError, match="step"):
        report_loop(c.sk, c.pose.theta, c.target, c.chain, 0.0)
    with pytest.raises(ReportCodeError, match="share"):
        report_runs(c.sk, c.pose.theta, c.target, c.chain, [(0.5, ReportCode()), (0.5, F64.but(axes="euler"))])
    with pytest.raises(ikteach.IKTeachError):
        report_runs(c.sk, c.pose.theta, c.target, c.chain, [])


def test_the_reports_count_is_a_sample_of_round_off(hw: ikteach.CourseSetup) -> None:
    """Starts 1e-9 rad apart: the report's axes give counts far apart, the correct axes 13 each."""
    th = np.tile(hw.pose.theta, (3, 1))
    th[1:, hw.chain.dof] += 1e-9 * np.random.default_rng(1).normal(size=(2, hw.chain.n_dof))
    rep = report_runs(hw.sk, th, hw.target, hw.chain, [(0.5, F64)] * 3)
    ok = report_runs(hw.sk, th, hw.target, hw.chain, [(0.5, F64.but(axes="euler"))] * 3)
    counts = [r.iterations for r in rep]
    assert all(r.converged for r in rep) and max(counts) > 1.1 * min(counts), counts
    assert [r.iterations for r in ok] == [13, 13, 13]
    with pytest.raises(ReportCodeError, match="rows"):
        report_runs(hw.sk, th, hw.target, hw.chain, [(0.5, F64)] * 2)
