"""The ``ikteach`` command line: ``info`` and ``fk`` (text, ``--json``, ``--csv``) and its errors."""

from __future__ import annotations

import argparse
import csv
import io
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import data_path

import ikteach
from ikteach import cli


def run(capsys, *argv: str) -> tuple[int, str, str]:
    rc = cli.main(list(argv))
    out, err = capsys.readouterr()
    return rc, out, err


def test_parser_has_the_subcommands_in_one_table() -> None:
    assert {"info", "fk"} <= set(cli.COMMANDS)
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    assert set(sub.choices) == set(cli.COMMANDS)
    for name, cmd in cli.COMMANDS.items():
        assert sub.choices[name].get_default("_run") is cmd.run
        assert cmd.run.__name__ == f"_cmd_{name}"


def test_help_and_version(capsys) -> None:
    rc, out, _ = run(capsys, "--help")
    assert rc == 0 and "info" in out and "fk" in out
    rc, out, _ = run(capsys, "--version")
    assert rc == 0 and ikteach.__version__ in out
    rc, _, err = run(capsys)
    assert rc == 2 and "usage" in err


def test_info_bundled_default_text(capsys) -> None:
    rc, out, err = run(capsys, "info")
    assert rc == 0 and err == ""
    sk, motion = ikteach.load_default()
    assert f"bones:     {sk.n_bones}" in out
    assert f"DOF:       {sk.n_dof}" in out
    assert f"frames:    {motion.n_frames}" in out
    assert "bounding box" in out and "hierarchy:" in out
    assert "      lfemur (rx ry rz)" in out  # indented under root > lhipjoint


def test_info_json_is_one_object(capsys) -> None:
    rc, out, _ = run(capsys, "info", "--json")
    assert rc == 0
    obj = json.loads(out)
    assert isinstance(obj, dict)
    sk, motion = ikteach.load_default()
    assert obj["bones"] == sk.n_bones and obj["dof"] == sk.n_dof and obj["frames"] == motion.n_frames
    assert obj["frame_time"] == pytest.approx(motion.frame_time)
    assert [h["bone"] for h in obj["hierarchy"]] == sk.names
    fk = ikteach.forward_kinematics(sk, motion)
    lo, hi = fk.bounding_box()
    # info computes the box block by block (kinematics/clip.py): equal up to round-off of the size
    size = float(np.max(hi - lo))
    np.testing.assert_allclose(obj["bounding_box"]["min"], lo, rtol=1e-12, atol=1e-12 * size)
    np.testing.assert_allclose(obj["bounding_box"]["max"], hi, rtol=1e-12, atol=1e-12 * size)


def test_info_real_asf_with_amc_and_bvh(capsys) -> None:
    asf, amc = data_path("asf/07-walk.asf"), data_path("amc/07_05-walk.amc")
    rc, out, _ = run(capsys, "info", str(asf), "--amc", str(amc), "--json")
    obj = json.loads(out)
    assert rc == 0 and obj["bones"] == 31 and obj["dof"] == 62 and obj["frames"] == 517
    assert obj["units"]["length"] == pytest.approx(0.45) and obj["units"]["angle"] == "deg"
    rc, out, _ = run(capsys, "info", str(asf), "--json")
    obj = json.loads(out)
    assert rc == 0 and obj["frames"] is None and obj["bounding_box"]["over"] == "rest pose"
    rc, out, _ = run(capsys, "info", str(data_path("bvh/02_01.bvh")))
    assert rc == 0 and "frames:    344" in out and "Hips (tx ty tz rz ry rx)" in out


def test_fk_json_matches_the_reference(capsys) -> None:
    asf, amc = data_path("asf/09-run.asf"), data_path("amc/09_06-run.amc")
    rc, out, err = run(capsys, "fk", str(asf), str(amc), "--frame", "1", "--json")
    assert rc == 0 and err == ""
    obj = json.loads(out)
    assert obj["frame"] == 1 and len(obj["end"]) == 31
    np.testing.assert_allclose(obj["end"]["root"], (0.0917792, 17.1113, -36.2281), atol=1e-12)
    assert obj["end"]["head"][1] == pytest.approx(27.8, abs=0.06)
    assert obj["end"]["ltoes"][1] == pytest.approx(0.41, abs=0.01)
    # default frame is the first; --frame is the file's frame number (frame 2 = index 1)
    rc, out2, _ = run(capsys, "fk", str(asf), str(amc), "--json")
    assert json.loads(out2)["end"] == obj["end"]
    rc, out3, _ = run(capsys, "fk", str(asf), str(amc), "--frame", "2", "--json")
    sk = ikteach.load_asf(asf)
    fk = ikteach.forward_kinematics(sk, ikteach.load_amc(amc, sk).pose(1))
    for n, v in json.loads(out3)["end"].items():
        np.testing.assert_allclose(v, fk.end_of(n), atol=1e-12)


def test_fk_csv_and_scale(capsys) -> None:
    asf, amc = data_path("asf/09-run.asf"), data_path("amc/09_06-run.amc")
    rc, out, _ = run(capsys, "fk", str(asf), str(amc), "--frame", "1", "--csv", "--scale", "0.4")
    assert rc == 0
    rows = list(csv.reader(io.StringIO(out)))
    assert rows[0] == ["bone", "x", "y", "z"] and len(rows) == 32
    d = {r[0]: [float(x) for x in r[1:]] for r in rows[1:]}
    np.testing.assert_allclose(d["root"], 0.4 * np.array([0.0917792, 17.1113, -36.2281]), atol=1e-12)
    sk = ikteach.load_asf(asf, scale=0.4)
    fk = ikteach.forward_kinematics(sk, ikteach.load_amc(amc, sk).pose(0))
    np.testing.assert_allclose(d["rfingers"], fk.end_of("rfingers"), rtol=0, atol=1e-12)


def test_fk_text_and_rest_pose(capsys) -> None:
    asf = data_path("asf/09-run.asf")
    rc, out, _ = run(capsys, "fk", str(asf))
    assert rc == 0 and "rest pose" in out and len(out.splitlines()) == 2 + 31
    rc, out, _ = run(capsys, "fk")  # bundled humanoid, first frame
    assert rc == 0 and "frame 1" in out


def test_fk_bvh_alone(capsys) -> None:
    bvh = data_path("bvh/02_01.bvh")
    rc, out, _ = run(capsys, "fk", str(bvh), "--frame", "3", "--json")
    assert rc == 0
    obj = json.loads(out)
    sk, motion = ikteach.load_bvh(bvh)
    fk = ikteach.forward_kinematics(sk, motion.pose(2))
    assert obj["frame"] == 3 and obj["format"] == "bvh"
    np.testing.assert_allclose(obj["end"]["Head"], fk.end_of("Head"), atol=1e-12)


@pytest.mark.parametrize(
    ("argv", "phrase"),
    [
        (["fk", "{asf}", "{amc}", "--frame", "0"], "frame 0 is not in the motion (its frames are numbered 1..141)"),
        (["fk", "{asf}", "{amc}", "--frame", "142"], "frame 142 is not in the motion"),
        (["fk", "{asf}", "--frame", "3"], "--frame needs a motion"),
        (["fk", "{amc}"], "an AMC file needs its skeleton"),
        (["fk", "{bvh}", "{amc}"], "a BVH file holds its own motion"),
        (["fk", "/no/such/file.asf"], "/no/such/file.asf: no such ASF file"),
        (["info", "{asf}", "--amc", "/no/such.amc"], "/no/such.amc: no such AMC file"),
        (["info", "{asf}", "--scale", "-1"], "scale must be a positive finite number"),
        (["fk", "{asf}", "{asf}"], "09-run.asf:3: unknown AMC keyword ':version'"),  # an ASF given as the AMC
    ],
)
def test_user_errors_go_to_stderr_with_status_2(capsys, argv: list[str], phrase: str) -> None:
    paths = {"asf": str(data_path("asf/09-run.asf")), "amc": str(data_path("amc/09_06-run.amc")),
             "bvh": str(data_path("bvh/02_01.bvh"))}
    rc, out, err = run(capsys, *[a.format(**paths) for a in argv])
    assert rc == 2
    assert out == ""
    assert err.startswith("ikteach: error: ") and phrase in err


def test_json_and_csv_are_exclusive(capsys) -> None:
    rc, _, err = run(capsys, "fk", "--json", "--csv")
    assert rc == 2 and "not allowed with" in err


EXE = shutil.which("ikteach", path=str(Path(sys.executable).parent)) or shutil.which("ikteach")


@pytest.mark.skipif(EXE is None, reason="the ikteach console script is not installed")
def test_console_script_runs() -> None:
    exe = str(EXE)
    r = subprocess.run([exe, "info", "--json"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert isinstance(json.loads(r.stdout), dict)
    r = subprocess.run([exe, "fk", "/no/such.bvh"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "no such BVH file" in r.stderr and r.stdout == ""
