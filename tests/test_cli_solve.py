"""``ikteach solve``: one JSON object with the result; user errors on stderr with exit status 2."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from conftest import data_path

import ikteach as ik
from ikteach.cli import main

TARGET = ["-0.0692501", "3.85358", "-1.63441"]


def course_args():
    return [str(data_path("asf/nycu_skeleton.asf")), "--amc", str(data_path("amc/nycu_IK.amc")), "--scale", "0.4",
            "--start", "lowerback", "--end", "rfingers", "--target", *TARGET]


@pytest.mark.parametrize(("method", "step"), [("pinv", "0.1"), ("lstsq", "0.1"), ("dls", "1"), ("sdls", "1")])
def test_course_solve_json(capsys, method, step) -> None:
    rc = main(["solve", *course_args(), "--method", method, "--step", step, "--max-iter", "10000", "--json"])
    out = capsys.readouterr()
    assert rc == 0, out.err
    d = json.loads(out.out)
    assert d["success"] is True and d["reason"] == "converged" and d["iterations"] > 0
    assert d["error"] < 1e-3 and d["chain"]["n_dof"] == 19 and len(d["chain"]["bones"]) == 9
    np.testing.assert_allclose(d["target"], [float(v) for v in TARGET])
    # the pose in the JSON reproduces the end point
    sk = ik.load_asf(data_path("asf/nycu_skeleton.asf"), scale=0.4)
    pose = ik.Pose.from_dict(sk, d["pose"])
    end = ik.forward_kinematics(sk, pose).end_of("rfingers")
    np.testing.assert_allclose(end, d["end_point"], atol=1e-9)
    assert np.linalg.norm(end - d["target"]) == pytest.approx(d["error"], abs=1e-9)


def test_text_output_and_unreachable(capsys) -> None:
    rc = main(["solve", *course_args()[:-3], "0", "100", "0", "--method", "lm"])
    out = capsys.readouterr().out
    assert rc == 0 and "unreachable" in out and "end point" in out


def test_limits_flag(capsys) -> None:
    rc = main(["solve", *course_args(), "--method", "dls", "--limits", "--json"])
    d = json.loads(capsys.readouterr().out)
    assert rc == 0 and d["limits"] is True
    sk = ik.load_asf(data_path("asf/nycu_skeleton.asf"), scale=0.4)
    ch = ik.Chain(sk, start="lowerback", end="rfingers")
    q = ik.Pose.from_dict(sk, d["pose"]).theta[ch.dof]
    assert np.all(q >= ch.lower - 1e-9) and np.all(q <= ch.upper + 1e-9)


def test_bad_bone_lists_valid_names(capsys) -> None:
    args = course_args()
    args[args.index("rfingers")] = "rfinger"
    rc = main(["solve", *args, "--json"])
    out = capsys.readouterr()
    assert rc != 0 and out.out == ""
    assert "rfinger" in out.err and "valid bones" in out.err and "rfingers" in out.err and "lowerback" in out.err


@pytest.mark.parametrize("bad", [["nan", "1", "2"], ["1", "inf", "2"]])
def test_non_finite_target_is_a_clear_error(capsys, bad) -> None:
    rc = main(["solve", *course_args()[:-3], *bad, "--json"])
    out = capsys.readouterr()
    assert rc == 2 and out.out == ""
    assert "target" in out.err and "finite" in out.err


def test_bad_method_and_missing_target(capsys) -> None:
    assert main(["solve", *course_args(), "--method", "magic"]) == 2
    assert "magic" in capsys.readouterr().err
    assert main(["solve", str(data_path("asf/nycu_skeleton.asf")), "--start", "lowerback", "--end", "rfingers"]) == 2
    assert "--target" in capsys.readouterr().err


def test_bundled_default_and_subprocess() -> None:
    sk, motion = ik.load_default()
    ch = ik.Chain(sk, start="rclavicle", end="rhand")
    t = ik.forward_kinematics(sk, motion.pose(0)).end_of("rhand") + np.array([0.05, 0.05, 0.0])
    p = subprocess.run([sys.executable, "-m", "ikteach.cli", "solve", "--start", "rclavicle", "--end", "rhand",
                        "--target", *map(str, t), "--method", "lm", "--json"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    d = json.loads(p.stdout)
    assert d["success"] and d["chain"]["n_dof"] == ch.n_dof
