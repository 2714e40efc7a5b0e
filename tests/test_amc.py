"""AMC reader: every real clip loads; frame counts, frame numbers and every value match the text."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import AMC_ASF, AMC_FILES, amc_text, asf_text, data_path

import ikteach


@pytest.mark.parametrize("rel", AMC_FILES)
def test_real_amc_frames_and_values_match_the_file(rel: str) -> None:
    amc = data_path(rel)
    asf = data_path(AMC_ASF[rel])
    sk = ikteach.load_asf(asf)
    motion = ikteach.load_amc(amc, sk)
    frames = amc_text(amc)
    n_frame_lines = sum(1 for ln in amc.read_text().splitlines() if ln.strip().isdigit())
    assert motion.n_frames == len(frames) == n_frame_lines
    assert motion.frames.shape == (n_frame_lines, sk.n_dof)
    assert list(motion.frame_numbers) == [n for n, _ in frames]
    assert motion.frame_numbers[0] == 1
    assert np.all(np.isfinite(motion.frames))
    # every value, mapped by the ASF dof order (root: :root order), converted degrees -> radians
    dof = {b["name"]: b["dof"] for b in asf_text(asf)["bones"]}
    dof["root"] = asf_text(asf)["root_order"]
    for f, (_, vals) in enumerate(frames):
        for bone, v in vals.items():
            assert len(v) == len(dof[bone])
            for d, x in zip(dof[bone], v, strict=True):
                want = x if d.startswith("t") else math.radians(x)
                assert motion.frames[f, sk.dof_index(bone, d)] == pytest.approx(want, rel=1e-15, abs=1e-300)


def test_expected_frame_counts(data) -> None:
    want = {"amc/nycu_IK.amc": 1, "amc/nycu_walk.amc": 148, "amc/07_05-walk.amc": 517, "amc/09_06-run.amc": 141}
    for rel, n in want.items():
        sk = ikteach.load_asf(data / AMC_ASF[rel])
        assert ikteach.load_amc(data / rel, sk).n_frames == n, rel


def test_other_bone_order_and_out_of_range_angle_kept(data) -> None:
    sk = ikteach.load_asf(data / "asf/nycu_skeleton.asf")
    m = ikteach.load_amc(data / "amc/nycu_IK.amc", sk)
    p = m.pose(0)
    # lthumb -1.31372 -286.656: outside ±180 and outside the ASF limits, kept as written
    assert p["lthumb", "rx"] == pytest.approx(math.radians(-1.31372))
    assert p["lthumb", "rz"] == pytest.approx(math.radians(-286.656))
    assert p["lclavicle", "ry"] == pytest.approx(math.radians(-6.12195e-15), abs=1e-30)
    assert p["root", "tx"] == pytest.approx(0.590969)
    d = p.as_dict()
    assert d["lthumb"]["rz"] == pytest.approx(-286.656)
    assert d["root"]["ty"] == pytest.approx(17.2875)
    # from_dict inverts as_dict
    np.testing.assert_allclose(ikteach.Pose.from_dict(sk, d).theta, p.theta, rtol=1e-15, atol=1e-300)


def test_scale_applies_to_root_translation_only(data) -> None:
    sk1 = ikteach.load_asf(data / "asf/09-run.asf")
    sk4 = ikteach.load_asf(data / "asf/09-run.asf", scale=0.4)
    m1 = ikteach.load_amc(data / "amc/09_06-run.amc", sk1)
    m4 = ikteach.load_amc(data / "amc/09_06-run.amc", sk4)
    tr = ~sk1.dof_is_rot
    np.testing.assert_allclose(m4.frames[:, tr], 0.4 * m1.frames[:, tr], rtol=1e-15)
    np.testing.assert_array_equal(m4.frames[:, ~tr], m1.frames[:, ~tr])


def test_radians_header_and_missing_bones_stay_zero(tmp_path, data) -> None:
    """Without ``:FULLY-SPECIFIED`` a bone left out of a frame is at its rest value 0 (the
    ``:FULLY-SPECIFIED`` case, where it keeps the previous frame's value, is tested below)."""
    sk = ikteach.load_asf(data / "asf/09-run.asf")
    p = tmp_path / "r.amc"
    p.write_text(":RADIANS\n7\nlfemur 0.1 0.2 0.3\nroot 1 2 3 0.5 0 0\n8\nltibia 1.5\n")
    m = ikteach.load_amc(p, sk)
    assert list(m.frame_numbers) == [7, 8]
    assert m.pose(0)["lfemur", "ry"] == pytest.approx(0.2)
    assert m.pose(0)["root", "rx"] == pytest.approx(0.5)
    assert m.pose(1)["ltibia", "rx"] == pytest.approx(1.5)
    assert m.pose(1)["lfemur", "rx"] == 0.0
    assert np.count_nonzero(m.frames[1]) == 1


def test_fully_specified_missing_bone_warns_keeps_previous_value_or_strict_error(tmp_path, data) -> None:
    sk = ikteach.load_asf(data / "asf/09-run.asf")
    p = tmp_path / "r.amc"
    p.write_text(":FULLY-SPECIFIED\n:RADIANS\n7\nlfemur 0.1 0.2 0.3\nroot 1 2 3 0.5 0 0\n8\nltibia 1.5\n")
    with pytest.warns(ikteach.IKFileWarning) as rec:
        m = ikteach.load_amc(p, sk)
    msgs = [str(w.message) for w in rec]
    # frame 7 (line 3) is the first frame: its missing bones stay at 0; frame 8 (line 6) keeps frame 7's values
    first = [x for x in msgs if x.startswith(f"{p}:3: frame 7 has no line for bone(s) ")]
    assert len(first) == 1 and "lowerback" in first[0] and "rest value 0" in first[0], msgs
    assert "lfemur" not in first[0] and "root," not in first[0]
    second = [x for x in msgs if x.startswith(f"{p}:6: frame 8 has no line for bone(s) root, ")]
    assert len(second) == 1 and "lfemur" in second[0] and "previous frame" in second[0], msgs
    assert m.pose(1)["ltibia", "rx"] == pytest.approx(1.5)
    assert m.pose(1)["lfemur", "ry"] == pytest.approx(0.2)
    assert m.pose(1)["root", "rx"] == pytest.approx(0.5)
    np.testing.assert_array_equal(np.delete(m.frames[1], sk.dof_index("ltibia", "rx")),
                                  np.delete(m.frames[0], sk.dof_index("ltibia", "rx")))
    with pytest.raises(ikteach.IKFileError, match="r.amc:3: frame 7 has no line for bone"):
        ikteach.load_amc(p, sk, strict=True)


def test_pose_out_of_range_frame_raises(data) -> None:
    sk = ikteach.load_asf(data / "asf/09-run.asf")
    m = ikteach.load_amc(data / "amc/09_06-run.amc", sk)
    assert m.pose(-1).theta.shape == (sk.n_dof,)
    with pytest.raises(IndexError, match="141 frames"):
        m.pose(141)
    with pytest.raises(ikteach.IKTeachError):
        m.pose(1000)
