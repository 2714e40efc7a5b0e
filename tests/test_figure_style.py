"""The lecture-hall figure style: every plot function's and animation's text is at least 10 px
high at the site's column width (750 px), figures are not wider than the column, colours are
distinct, labels do not overlap, and a clip's goal is drawn."""

from __future__ import annotations

import os

os.environ["MPLBACKEND"] = "Agg"

import matplotlib  # noqa: E402

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

import ikteach  # noqa: E402
from ikteach.viz.style import COLUMN_PX, FIGURE_WIDTH, drawn_texts, smallest_text_px  # noqa: E402

pytestmark = pytest.mark.filterwarnings("ignore:Animation was deleted without rendering")


@pytest.fixture(scope="module")
def setup():
    sk, motion = ikteach.load_default()
    chain = ikteach.Chain(sk, start="lowerback", end="rfingers")
    t = ikteach.forward_kinematics(sk, motion.pose(0)).end_of("rfingers") + [0.2, 0.3, 0.15]
    res = {m: ikteach.solve(sk, motion.pose(0), t, chain=chain, method=m, record_poses=True, max_iter=30,
                            **({"step": 0.5} if ikteach.REGISTRY[m].stepping else {}))  # ccd takes no step
           for m in ikteach.METHODS}
    return sk, motion, chain, t, res


def _figures(setup):
    sk, motion, chain, t, res = setup
    steps = [0.1, 0.5, 1.0]
    rs = [ikteach.solve(sk, motion.pose(0), t, chain=chain, method="pinv", step=s, max_iter=30) for s in steps]
    art = ikteach.SkeletonArtist(sk, motion.pose(0), chain=chain, target=t, pyplot=False)
    art.show_names(True, bones=chain.bones)
    art.legend()
    return {
        "error curves": ikteach.plot_error_curves(res, tol=1e-3, pyplot=False),
        "step sweep": ikteach.plot_step_sweep(steps, rs, tol=1e-3, pyplot=False),
        "damping sweep": ikteach.plot_damping_sweep(steps, rs, pyplot=False),
        "joint trajectories": ikteach.plot_joint_trajectories(sk, res["pinv"], pyplot=False),
        "skeleton": art.fig,
        "solve animation": ikteach.animate_solve(res["pinv"], dpi=64)._fig,
        "motion animation": ikteach.animate_motion(sk, motion, skip=30, dpi=64, chain=chain, target=t)._fig,
    }


def test_every_text_is_at_least_10_px_at_the_column_width(setup):
    small = {}
    for name, fig in _figures(setup).items():
        px, text = smallest_text_px(fig)
        small[name] = (round(px, 1), text)
        assert px >= 10.0, (name, px, text)
    print(small)


def test_figures_fit_the_column(setup):
    for name, fig in _figures(setup).items():
        w = fig.get_figwidth() * fig.dpi
        assert w <= COLUMN_PX, (name, w)
    assert FIGURE_WIDTH * 100 <= COLUMN_PX - 20


def test_twelve_curves_twelve_colours(setup):
    *_, res = setup
    fig = ikteach.plot_error_curves(res, pyplot=False)
    colours = [matplotlib.colors.to_hex(ln.get_color()) for ln in fig.axes[0].get_lines()]
    assert len(colours) == len(res) >= 12
    assert len(set(colours)) == len(colours)


def test_smallest_text_counts_only_what_is_drawn():
    fig = ikteach.new_figure((4, 3), pyplot=False)
    ax = fig.add_subplot()
    ax.set_title("big", fontsize=20)
    hidden = ax.text(0.5, 0.5, "tiny", fontsize=3)
    hidden.set_visible(False)
    ax.set_axis_off()
    assert [t for _, t in drawn_texts(fig)] == ["big"]
    assert smallest_text_px(fig)[0] == pytest.approx(20 * 100 / 72)
    wide = ikteach.new_figure((15, 3), pyplot=False)
    wax = wide.add_subplot()
    wax.set_title("shrunk", fontsize=10)
    wax.tick_params(labelsize=12)
    px, text = smallest_text_px(wide)
    assert text == "shrunk" and px < 10 * 100 / 72 * 0.65  # 11.6 in of axes: shrunk to ~61 %


def _overlaps(a, b):
    return a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1


def test_solve_animation_ylabel_clears_the_tick_labels(setup):
    *_, res = setup
    for dpi in (64, 80, 100):
        for method in ("pinv", "transpose", "dls"):
            anim = ikteach.animate_solve(res[method], dpi=dpi, freeze=False)
            fig = anim._fig
            fig.canvas.draw()
            r = fig.canvas.get_renderer()
            ax2 = fig.axes[1]
            label = ax2.yaxis.label.get_window_extent(r)
            ticks = [t.get_window_extent(r) for t in ax2.get_yticklabels() if t.get_visible() and t.get_text()]
            assert ticks, "the error axis has labelled ticks"
            assert not any(_overlaps(label, tb) for tb in ticks), (dpi, method)
            assert label.x0 >= 0


def test_motion_animation_draws_the_moving_goal(setup):
    sk, motion, chain, _, _ = setup
    goal = ikteach.forward_kinematics(sk, motion.frames).end_of("rfingers") + [0.1, 0.2, 0.0]
    anim = ikteach.animate_motion(sk, motion, chain=chain, target=goal, skip=20)
    art = anim.artist
    for j in (0, 3, anim.n_frames - 1):
        anim._func(j)
        np.testing.assert_allclose(art.data("target"), goal[20 * j][None])
        err = art.data("error")
        np.testing.assert_allclose(err[1], goal[20 * j])
    lo, hi = art._bounds
    assert np.all(goal[::20] >= lo - 1e-9) and np.all(goal[::20] <= hi + 1e-9)
    with pytest.raises(ikteach.ParameterError, match="one row per clip frame"):
        ikteach.animate_motion(sk, motion, target=np.zeros((5, 4)))
