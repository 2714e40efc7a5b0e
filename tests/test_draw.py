"""SkeletonArtist (draw once, move the same artists) and the notebook plots."""

from __future__ import annotations

import os

os.environ["MPLBACKEND"] = "Agg"

import matplotlib  # noqa: E402

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

import ikteach  # noqa: E402
from ikteach.viz.draw import SkeletonArtist, chain_bones, manipulability_ellipsoid  # noqa: E402
from ikteach.viz.plots import (  # noqa: E402
    plot_damping_sweep,
    plot_error_curves,
    plot_joint_trajectories,
    plot_step_sweep,
)


@pytest.fixture(scope="module")
def humanoid():
    sk, motion = ikteach.load_default()
    return sk, motion


def segments(pts: np.ndarray) -> np.ndarray:
    """(k, 2, 3) segments from a NaN-broken line ``a b nan a b nan …``."""
    assert len(pts) % 3 == 0
    assert np.isnan(pts[2::3]).all()
    return np.stack([pts[0::3], pts[1::3]], axis=1)


def test_bones_are_drawn_where_fk_puts_them(humanoid):
    sk, motion = humanoid
    pose = motion.pose(10)
    art = SkeletonArtist(sk, pose, chain=("lowerback", "rfingers"), pyplot=False)
    fk = ikteach.forward_kinematics(sk, pose)
    chain = set(chain_bones(sk, "lowerback", "rfingers"))
    other = [i for i, n in enumerate(sk.names) if n not in chain]
    inner = [i for i, n in enumerate(sk.names) if n in chain]
    seg = segments(art.data("bones"))
    np.testing.assert_allclose(seg[:, 0], fk.start[other])
    np.testing.assert_allclose(seg[:, 1], fk.end[other])
    seg = segments(art.data("chain"))
    assert len(seg) == len(inner) == 9
    np.testing.assert_allclose(seg[:, 1], fk.end[inner])
    np.testing.assert_allclose(art.data("end")[0], fk.end_of("rfingers"))


def test_update_moves_the_same_artists(humanoid):
    sk, motion = humanoid
    art = SkeletonArtist(sk, motion.pose(0), chain=ikteach.Chain(sk, start="lowerback", end="rfingers"),
                         target=[0.3, 1.2, 0.3], lean=True, pyplot=False)
    lines_before = list(art.ax.lines)
    objs = dict(art.lines)
    before = art.data("bones").copy()
    px0 = art.render()
    art.update(motion.pose(60), target=[0.2, 1.0, 0.4])
    assert list(art.ax.lines) == lines_before  # nothing added, nothing cleared
    assert all(art.lines[k] is objs[k] for k in objs)
    fk = ikteach.forward_kinematics(sk, motion.pose(60))
    after = art.data("bones")
    assert not np.allclose(np.nan_to_num(after), np.nan_to_num(before))
    np.testing.assert_allclose(art.data("chain")[-2], fk.end[sk.index("rfingers")])  # last segment's end
    np.testing.assert_allclose(art.data("target")[0], [0.2, 1.0, 0.4])
    px1 = art.render()
    assert px0.shape == px1.shape and (px0 != px1).any()


def test_y_up_equal_aspect_ground_and_camera(humanoid):
    sk, motion = humanoid
    art = SkeletonArtist(sk, motion.pose(0), pyplot=False)
    ax = art.ax
    spans = [np.diff(ax.get_xlim())[0], np.diff(ax.get_ylim())[0], np.diff(ax.get_zlim())[0]]
    np.testing.assert_allclose(spans, spans[0])
    np.testing.assert_allclose(ax.get_box_aspect() / ax.get_box_aspect()[0], 1.0)
    assert ax._vertical_axis == 1  # the files' y is the plot's vertical axis
    lo, hi = ikteach.forward_kinematics(sk, motion.pose(0)).bounding_box()
    for k, lim in enumerate((ax.get_xlim(), ax.get_ylim(), ax.get_zlim())):
        assert lim[0] <= lo[k] and hi[k] <= lim[1]  # the camera frames the skeleton
    g = art.data("ground")
    g = g[np.isfinite(g[:, 0])]
    np.testing.assert_allclose(g[:, 1], lo[1])  # the floor grid lies at the lowest point
    assert "(m)" in ax.get_xlabel() and "up" in ax.get_ylabel()


def test_lean_mode_turns_the_chrome_off(humanoid):
    sk, motion = humanoid
    full = SkeletonArtist(sk, motion.pose(0), pyplot=False)
    lean = SkeletonArtist(sk, motion.pose(0), lean=True, pyplot=False)
    assert full.ax._axis3don and not lean.ax._axis3don


def test_connectors_where_a_start_is_not_the_parent_end():
    bones = [ikteach.Bone("root", None),
             ikteach.Bone("a", "root", direction=(0, 1, 0), length=1.0, dof=("rz",)),
             ikteach.Bone("b", "a", direction=(1, 0, 0), length=0.5, dof=("rz",), offset=(0.3, 0.6, 0.0)),
             ikteach.Bone("c", "a", direction=(0, 1, 0), length=0.5, dof=("rz",), offset=(0.0, 1.0, 0.0))]
    sk = ikteach.Skeleton(bones)
    art = SkeletonArtist(sk, sk.rest_pose(), pyplot=False)
    seg = segments(art.data("connectors"))
    assert len(seg) == 1  # only b: c starts at a's end
    np.testing.assert_allclose(seg[0], [[0, 0, 0], [0.3, 0.6, 0.0]])


def test_error_vector_jacobian_columns_and_ellipsoid(humanoid):
    sk, motion = humanoid
    pose = motion.pose(0)
    chain = ikteach.Chain(sk, start="lowerback", end="rfingers")
    t = np.array([0.25, 1.3, 0.35])
    art = SkeletonArtist(sk, pose, chain=chain, target=t, pyplot=False)
    art.show_error()
    e = ikteach.forward_kinematics(sk, pose).end_of("rfingers")
    np.testing.assert_allclose(segments(art.data("error"))[0], [e, t])
    art.show_jacobian(scale=0.5)
    J = ikteach.jacobian(sk, pose, chain)
    seg = segments(art.data("jacobian"))
    assert len(seg) == chain.n_dof
    fk = ikteach.forward_kinematics(sk, pose)
    pivots = fk.start[sk.dof_bone[chain.dof]]
    np.testing.assert_allclose(seg[:, 0], pivots)
    np.testing.assert_allclose(seg[:, 1] - seg[:, 0], 0.5 * J.T, atol=1e-12)
    art.show_ellipsoid(scale=0.3)
    pts = art.data("ellipsoid")
    pts = pts[np.isfinite(pts[:, 0])] - e
    M = np.linalg.inv(J @ J.T)
    q = np.einsum("ki,ij,kj->k", pts, M, pts)
    np.testing.assert_allclose(q, 0.3**2, rtol=1e-6)  # every point lies on x^T (J J^T)^-1 x = s^2
    # overlays follow the pose
    art.update(motion.pose(90))
    J2 = ikteach.jacobian(sk, motion.pose(90), chain)
    seg2 = segments(art.data("jacobian"))
    np.testing.assert_allclose(seg2[:, 1] - seg2[:, 0], 0.5 * J2.T, atol=1e-12)
    assert art.lines["ellipsoid"].get_visible()
    art.show_jacobian(on=False)
    assert not art.lines["jacobian"].get_visible()


def test_ellipsoid_semi_axes_are_singular_directions():
    J = np.array([[2.0, 0, 0, 0], [0, 1.0, 0, 0], [0, 0, 0.5, 0]])
    pts = manipulability_ellipsoid(J)
    pts = pts[np.isfinite(pts[:, 0])]
    np.testing.assert_allclose(np.abs(pts).max(axis=0), [2.0, 1.0, 0.5], rtol=1e-2)


def test_bone_names_on_demand(humanoid):
    sk, motion = humanoid
    art = SkeletonArtist(sk, motion.pose(0), names=True, pyplot=False)
    assert [t.get_text() for t in art._texts] == sk.names
    art.update(motion.pose(30))
    fk = ikteach.forward_kinematics(sk, motion.pose(30))
    i = sk.index("head")
    np.testing.assert_allclose(art._texts[i].get_position_3d(), 0.5 * (fk.start[i] + fk.end[i]))
    art.show_names(False)
    assert art._texts == [] and not art.ax.texts


def test_chain_given_as_chain_or_names_is_the_same(humanoid):
    sk, motion = humanoid
    a = SkeletonArtist(sk, motion.pose(0), chain=ikteach.Chain(sk, start="lowerback", end="rfingers"), pyplot=False)
    b = SkeletonArtist(sk, motion.pose(0), chain=("lowerback", "rfingers"), pyplot=False)
    np.testing.assert_array_equal(a._chain_idx, b._chain_idx)
    a.set_chain(("thorax", "lhand"))
    assert set(sk.names[i] for i in a._chain_idx) == {"thorax", "lclavicle", "lhumerus", "lradius", "lwrist", "lhand"}


def test_bvh_skeleton_draws(data):
    sk, motion = ikteach.load_bvh(data / "bvh" / "02_01.bvh")
    art = SkeletonArtist(sk, motion.pose(0), chain=ikteach.Chain(sk, start="LowerBack", end="RThumb"), pyplot=False)
    fk = ikteach.forward_kinematics(sk, motion.pose(0))
    pts = np.concatenate([art.data("bones"), art.data("chain"), art.data("connectors")])
    pts = pts[np.isfinite(pts[:, 0])]
    for p in fk.start:  # every joint is reached by some drawn segment
        assert np.min(np.linalg.norm(pts - p, axis=1)) < 1e-9
    assert art.render().std() > 0


# -- plots ------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def solves(humanoid):
    sk, motion = humanoid
    chain = ikteach.Chain(sk, start="lowerback", end="rfingers")
    t = ikteach.forward_kinematics(sk, motion.pose(0)).end_of("rfingers") + [0.1, 0.15, 0.05]
    return {m: ikteach.solve(sk, motion.pose(0), t, chain=chain, method=m, step=0.5, record_poses=True)
            for m in ("pinv", "dls", "transpose")}, chain, t


def _check_labelled(fig):
    for ax in fig.axes:
        assert ax.get_legend() is not None and ax.get_legend().get_texts()
        assert ax.get_ylabel()
    assert any(ax.get_title() for ax in fig.axes)
    assert any(ax.get_xlabel() for ax in fig.axes)


def test_error_curves(solves):
    res, _, _ = solves
    fig = plot_error_curves(res, tol=1e-3, pyplot=False)
    ax = fig.axes[0]
    _check_labelled(fig)
    assert ax.get_yscale() == "log"
    assert "(m)" in ax.get_ylabel()
    assert len(ax.get_lines()) == 4  # three methods and tol
    for line, r in zip(ax.get_lines(), res.values(), strict=False):
        np.testing.assert_allclose(line.get_ydata(), r.history.error)
    fig2 = plot_error_curves(list(res.values()), pyplot=False)
    assert [t.get_text().split()[0] for t in fig2.axes[0].get_legend().get_texts()] == list(res)


def test_step_and_damping_sweeps(humanoid, solves):
    sk, motion = humanoid
    _, chain, t = solves
    steps = [0.05, 0.2, 1.0]
    rs = [ikteach.solve(sk, motion.pose(0), t, chain=chain, method="pinv", step=s, max_iter=40) for s in steps]
    fig = plot_step_sweep(steps, rs, tol=1e-3, pyplot=False)
    _check_labelled(fig)
    top, bottom = fig.axes
    np.testing.assert_allclose(top.get_lines()[0].get_ydata(), [r.iterations for r in rs])
    assert "step" in bottom.get_xlabel() and bottom.get_xscale() == "log" and "(m)" in bottom.get_ylabel()
    lams = [0.01, 0.1, 1.0]
    rs = [ikteach.solve(sk, motion.pose(0), t, chain=chain, method="dls", lam=lam, max_iter=40) for lam in lams]
    fig = plot_damping_sweep(lams, rs, pyplot=False)
    _check_labelled(fig)
    assert "λ" in fig.axes[1].get_xlabel() and "(m)" in fig.axes[1].get_xlabel()
    fig = plot_damping_sweep(lams, iterations=[3, 4, 9], errors=[1e-4, 2e-4, 9e-4], unit="m", pyplot=False)
    _check_labelled(fig)
    with pytest.raises(ValueError):
        plot_step_sweep([0.1, 0.2], iterations=[1], errors=[1, 2], pyplot=False)


def test_joint_trajectories(humanoid, solves):
    sk, motion = humanoid
    res, chain, _ = solves
    fig = plot_joint_trajectories(sk, res["pinv"], pyplot=False)
    _check_labelled(fig)
    ax = fig.axes[0]
    assert "degrees" in ax.get_ylabel() and "iteration" in ax.get_xlabel()
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert all(tuple(lab.split(".")) in chain.dof_names for lab in labels)
    fig = plot_joint_trajectories(sk, motion, dofs=[("lfemur", "rx")], pyplot=False)
    line = fig.axes[0].get_lines()[0]
    np.testing.assert_allclose(line.get_ydata(), np.degrees(motion.frames[:, sk.dof_index("lfemur", "rx")]))
    assert "(s)" in fig.axes[0].get_xlabel()
    np.testing.assert_allclose(line.get_xdata()[-1], (motion.n_frames - 1) * motion.frame_time)
