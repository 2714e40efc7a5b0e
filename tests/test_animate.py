"""Animations of solves and clips: one frame per recorded iteration / clip frame, player controls, files."""

from __future__ import annotations

import os

os.environ["MPLBACKEND"] = "Agg"

import matplotlib  # noqa: E402

matplotlib.use("Agg")

import base64  # noqa: E402
import io  # noqa: E402
import re  # noqa: E402
import shutil  # noqa: E402

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from PIL import Image  # noqa: E402

import ikteach  # noqa: E402
from ikteach.viz import animate  # noqa: E402
from ikteach.viz.animate import animate_motion, animate_solve, frame_count, save_animation, to_html  # noqa: E402

pytestmark = pytest.mark.filterwarnings("ignore:Animation was deleted without rendering")

FRAME_RE = re.compile(r'frames\[(\d+)\] = "data:image/png;base64,([^"]+)"')
CONTROLS = ("anim-slider", ".play_animation()", ".pause_animation()", ".next_frame()", ".previous_frame()")


@pytest.fixture(scope="module")
def humanoid():
    return ikteach.load_default()


@pytest.fixture(scope="module")
def result(humanoid):
    sk, motion = humanoid
    chain = ikteach.Chain(sk, start="lowerback", end="rfingers")
    t = ikteach.forward_kinematics(sk, motion.pose(0)).end_of("rfingers") + [0.2, 0.3, 0.15]
    res = ikteach.solve(sk, motion.pose(0), t, chain=chain, method="transpose", step=0.5, max_iter=23,
                        record_poses=True)
    assert res.history.poses is not None and len(res.history.poses) == res.iterations + 1 > 10
    return res


def frames_of(html: str) -> list[bytes]:
    found = FRAME_RE.findall(html)
    assert [int(i) for i, _ in found] == list(range(len(found)))
    return [base64.b64decode(b) for _, b in found]


def test_solve_html_one_frame_per_iteration(result):
    anim = animate_solve(result)
    html = to_html(anim, progress=False)
    frames = frames_of(html)
    assert len(frames) == len(result.history.poses) == frame_count(anim)
    for c in CONTROLS:
        assert c in html
    assert frames[0] != frames[-1]
    assert to_html(anim) is html or to_html(anim) == html  # cached like to_jshtml


def test_frames_show_the_recorded_poses(result):
    anim = animate_solve(result, error_curve=False)
    art = anim.artist
    for k in (0, 7, len(result.history.poses) - 1):
        anim._func(k)
        np.testing.assert_allclose(art.theta, result.history.poses[k])
        assert f"iteration {k}/" in art.title.get_text()


def test_max_frames_keeps_first_and_last(result):
    anim = animate_solve(result, max_frames=5)
    assert frame_count(anim) == 5
    assert len(frames_of(to_html(anim, progress=False))) == 5
    art = anim.artist
    anim._func(4)
    np.testing.assert_allclose(art.theta, result.history.poses[-1])


def test_frozen_error_curve_matches_a_real_redraw(result):
    """The error panel is pasted as a picture (speed); its marker must land where a redraw puts it."""
    fast = animate_solve(result, freeze=True)
    slow = animate_solve(result, freeze=False)
    for k in (0, 9, len(result.history.poses) - 1):
        imgs = []
        for a in (fast, slow):
            a._func(k)
            buf = io.BytesIO()
            a._fig.savefig(buf, format="png")
            imgs.append(np.asarray(Image.open(buf).convert("L"), dtype=float))
        assert imgs[0].shape == imgs[1].shape
        diff = np.abs(imgs[0] - imgs[1])
        assert diff.mean() < 1.0 and (diff > 60).mean() < 0.002, (k, diff.mean(), (diff > 60).mean())


def test_no_recorded_poses_is_a_clear_error(humanoid):
    sk, motion = humanoid
    t = ikteach.forward_kinematics(sk, motion.pose(0)).end_of("rfingers") + [0.05, 0, 0]
    res = ikteach.solve(sk, motion.pose(0), t, start="lowerback", end="rfingers")
    with pytest.raises(ValueError, match="record_poses"):
        animate_solve(res)


@pytest.mark.parametrize("skip", [1, 7])
def test_motion_html_one_frame_per_clip_frame(humanoid, skip):
    sk, motion = humanoid
    anim = animate_motion(sk, motion, skip=skip, stop=60)
    frames = frames_of(to_html(anim, progress=False))
    assert len(frames) == len(range(0, 60, skip)) == frame_count(anim)
    anim._func(1)
    np.testing.assert_allclose(anim.artist.theta, motion.frames[skip])
    assert f"frame {int(motion.frame_numbers[skip])}" in anim.artist.title.get_text()


def test_motion_camera_holds_the_whole_clip(humanoid):
    sk, motion = humanoid
    anim = animate_motion(sk, motion, skip=10)
    lo, hi = ikteach.forward_kinematics(sk, motion).bounding_box()
    ax = anim.artist.ax
    for k, lim in enumerate((ax.get_xlim(), ax.get_ylim(), ax.get_zlim())):
        assert lim[0] <= lo[k] and hi[k] <= lim[1]
    with pytest.raises(ValueError):
        animate_motion(sk, motion, skip=0)


def test_gif_frame_counts(result, humanoid, tmp_path):
    sk, motion = humanoid
    p = save_animation(animate_solve(result), tmp_path / "solve.gif", progress=False)
    with Image.open(p) as im:
        assert im.n_frames == len(result.history.poses)
    p = save_animation(animate_motion(sk, motion, skip=12), tmp_path / "clip.gif", progress=False)
    with Image.open(p) as im:
        assert im.n_frames == len(range(0, motion.n_frames, 12))
        assert im.info.get("duration") == pytest.approx(1000 * motion.frame_time * 12, abs=10)


def test_html_file(result, tmp_path):
    p = save_animation(animate_solve(result, max_frames=4), tmp_path / "solve.html", progress=False)
    text = p.read_text()
    assert text.startswith("<!DOCTYPE html>") and len(frames_of(text)) == 4


@pytest.mark.skipif(shutil.which("ffmpeg") is None, reason="ffmpeg is not installed")
def test_mp4(result, tmp_path):
    p = save_animation(animate_solve(result, max_frames=6), tmp_path / "solve.mp4", progress=False)
    assert p.read_bytes()[4:8] == b"ftyp"


def test_mp4_without_ffmpeg_is_a_clear_error(result, tmp_path, monkeypatch):
    monkeypatch.setattr(animate, "ffmpeg_available", lambda: False)
    with pytest.raises(ikteach.IKTeachError, match="ffmpeg.*\\.gif"):
        save_animation(animate_solve(result, max_frames=3), tmp_path / "x.mp4")
    with pytest.raises(ikteach.IKTeachError, match=".gif, .mp4 or .html"):
        save_animation(animate_solve(result, max_frames=3), tmp_path / "x.avi")


def test_long_render_shows_a_progress_bar(humanoid, capsys):
    sk, motion = humanoid
    to_html(animate_motion(sk, motion, skip=2, stop=2 * (animate.PROGRESS_MIN_FRAMES + 5)))
    assert "frame" in capsys.readouterr().err  # tqdm writes to stderr
    to_html(animate_motion(sk, motion, skip=20))
    assert capsys.readouterr().err == ""


def test_hundred_frames_to_jshtml(humanoid):
    """A 100-pose solve becomes a 100-frame jshtml animation (its time: benchmarks/bench_slider.py)."""
    sk, motion = humanoid
    chain = ikteach.Chain(sk, start="lowerback", end="rfingers")
    t = ikteach.forward_kinematics(sk, motion.pose(0)).end_of("rfingers") + [0.2, 0.3, 0.15]
    res = ikteach.solve(sk, motion.pose(0), t, chain=chain, method="transpose", step=0.05, tol=1e-9,
                        max_iter=99, record_poses=True, patience=1000)
    assert len(res.history.poses) == 100, res
    html = to_html(animate_solve(res), progress=False)
    assert len(frames_of(html)) == 100
