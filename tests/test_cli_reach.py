"""``ikteach reach`` and ``ikteach play``: the files they write open and hold the right frames."""

from __future__ import annotations

import os

os.environ["MPLBACKEND"] = "Agg"

import matplotlib  # noqa: E402

matplotlib.use("Agg")

import re  # noqa: E402
import shutil  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402

import pytest  # noqa: E402
from PIL import Image  # noqa: E402

import ikteach  # noqa: E402
from ikteach.cli import main  # noqa: E402
from ikteach.viz import animate  # noqa: E402

FRAME_RE = re.compile(r"frames\[\d+\] = \"data:image/png;base64,")
HOMEWORK_TARGET = ["-0.0692501", "3.85358", "-1.63441"]


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_reach_bundled_gif(tmp_path, capsys):
    out = tmp_path / "reach.gif"
    code, stdout, err = run(capsys, "reach", "--start", "lowerback", "--end", "rfingers", "--method", "dls",
                            "--out", out)
    assert code == 0, err
    m = re.search(r"(\d+) frames; lowerback -> rfingers, dls: (\w+) after (\d+) iterations", stdout)
    assert m, stdout
    with Image.open(out) as im:
        assert im.format == "GIF"
        assert im.n_frames == int(m.group(1)) == int(m.group(3)) + 1


def test_reach_course_files_html(data, tmp_path, capsys):
    out = tmp_path / "hw.html"
    code, stdout, err = run(capsys, "reach", data / "asf" / "nycu_skeleton.asf", "--amc", data / "amc" / "nycu_IK.amc",
                            "--frame", 1, "--scale", 0.4, "--start", "lowerback", "--end", "rfingers",
                            "--target", *HOMEWORK_TARGET, "--method", "pinv", "--step", 0.1, "--max-iter", 10000,
                            "--out", out)
    assert code == 0, err
    assert "converged" in stdout
    html = out.read_text()
    n = int(re.search(r"(\d+) frames", stdout).group(1))
    assert len(FRAME_RE.findall(html)) == n
    assert "anim-slider" in html and ".play_animation()" in html
    assert html.lstrip().startswith("<!DOCTYPE html>")


def test_reach_caps_long_solves(tmp_path, capsys):
    out = tmp_path / "long.gif"
    code, stdout, err = run(capsys, "reach", "--method", "transpose", "--step", 0.01, "--max-iter", 120,
                            "--max-frames", 12, "--out", out)
    assert code == 0, err
    assert "--max-frames" in err
    with Image.open(out) as im:
        assert im.n_frames == 12


@pytest.mark.skipif(shutil.which("ffmpeg") is None, reason="ffmpeg is not installed")
def test_reach_mp4(tmp_path, capsys):
    out = tmp_path / "reach.mp4"
    code, _, err = run(capsys, "reach", "--out", out)
    assert code == 0, err
    head = out.read_bytes()[:12]
    assert head[4:8] == b"ftyp"


def test_mp4_without_ffmpeg_says_so(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(animate, "ffmpeg_available", lambda: False)
    code, _, err = run(capsys, "reach", "--out", tmp_path / "x.mp4")
    assert code == 2 and "ffmpeg" in err and ".gif" in err
    assert not (tmp_path / "x.mp4").exists()


def test_bad_bone_lists_valid_names(tmp_path, capsys):
    code, _, err = run(capsys, "reach", "--end", "rfinger", "--out", tmp_path / "x.gif")
    assert code != 0
    assert "rfinger" in err and "valid bones" in err and "rfingers" in err and "lowerback" in err
    assert not (tmp_path / "x.gif").exists()


def test_bad_suffix_and_bad_method(tmp_path, capsys):
    code, _, err = run(capsys, "reach", "--out", tmp_path / "x.png")
    assert code == 2 and ".gif" in err
    code, _, err = run(capsys, "reach", "--method", "magic", "--out", tmp_path / "x.gif")
    assert code == 2 and "magic" in err


def test_play_bundled_gif_with_skip(tmp_path, capsys):
    out = tmp_path / "walk.gif"
    code, stdout, err = run(capsys, "play", "--skip", 9, "--out", out)
    assert code == 0, err
    _, motion = ikteach.load_default()
    expected = len(range(0, motion.n_frames, 9))
    with Image.open(out) as im:
        assert im.n_frames == expected
    assert f"{expected} frames" in stdout


def test_play_course_clip_html(data, tmp_path, capsys):
    out = tmp_path / "walk.html"
    code, _, err = run(capsys, "play", data / "asf" / "nycu_skeleton.asf", data / "amc" / "nycu_walk.amc",
                       "--scale", 0.4, "--skip", 5, "--out", out)
    assert code == 0, err
    assert len(FRAME_RE.findall(out.read_text())) == len(range(0, 148, 5))


def test_play_bvh(data, tmp_path, capsys):
    out = tmp_path / "bvh.gif"
    code, _, err = run(capsys, "play", data / "bvh" / "02_01.bvh", "--skip", 40, "--out", out)
    assert code == 0, err
    with Image.open(out) as im:
        assert im.n_frames == len(range(0, 344, 40))


def test_play_needs_a_motion(data, tmp_path, capsys):
    code, _, err = run(capsys, "play", data / "asf" / "nycu_skeleton.asf", "--out", tmp_path / "x.gif")
    assert code == 2 and "AMC" in err


def test_console_script_help_lists_the_commands():
    out = subprocess.run([sys.executable, "-m", "ikteach.cli", "--help"], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0
    assert "reach" in out.stdout and "play" in out.stdout
