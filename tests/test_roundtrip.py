"""Writers: ASF→ASF, AMC→AMC, BVH→BVH give the same numbers (1e-9); ASF/AMC→BVH keeps every joint.

Nothing in the user's file is modified: every input's sha256 is the same before and after.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
import pytest
from conftest import AMC_ASF, ASF_FILES, BVH_FILES, data_path

import ikteach


def sha(p: Path) -> str:
    return hashlib.sha256(p.read_bytes()).hexdigest()


def _same_skeleton(a: ikteach.Skeleton, b: ikteach.Skeleton, tol: float = 1e-9) -> None:
    assert a.names == b.names
    assert a.dof_names == b.dof_names
    np.testing.assert_array_equal(a.parent, b.parent)
    for attr in ("offset", "vector", "C"):
        np.testing.assert_allclose(getattr(a, attr), getattr(b, attr), rtol=0, atol=tol, err_msg=attr)
    for attr in ("lower", "upper"):
        x, y = getattr(a, attr), getattr(b, attr)
        np.testing.assert_array_equal(np.isinf(x), np.isinf(y))
        fin = np.isfinite(x)
        np.testing.assert_allclose(x[fin], y[fin], rtol=0, atol=tol, err_msg=attr)
    for ba, bb in zip(a.bones, b.bones, strict=True):
        assert ba.dof == bb.dof and ba.axis_order == bb.axis_order
        assert ba.matrix_order() == bb.matrix_order()


@pytest.mark.parametrize("rel", ASF_FILES)
@pytest.mark.parametrize("angle", ["deg", "rad"])
@pytest.mark.parametrize("scale", [1.0, 0.4])
def test_asf_roundtrip(tmp_path: Path, rel: str, angle: str, scale: float) -> None:
    src = data_path(rel)
    before = sha(src)
    sk = ikteach.load_asf(src, scale=scale)
    out = tmp_path / "out.asf"
    ikteach.save_asf(out, sk, angle=angle)
    back = ikteach.load_asf(out, scale=scale)
    _same_skeleton(sk, back)
    assert back.meta["angle_unit"] == angle
    # a second generation changes nothing either
    out2 = tmp_path / "out2.asf"
    ikteach.save_asf(out2, back, angle=angle)
    _same_skeleton(sk, ikteach.load_asf(out2, scale=scale), tol=1e-12)
    # the same world positions for a real motion
    amc = next(a for a, s in AMC_ASF.items() if s == rel)
    m = ikteach.load_amc(data_path(amc), sk)
    fa = ikteach.forward_kinematics(sk, m)
    fb = ikteach.forward_kinematics(back, m.frames)
    assert np.abs(fa.end - fb.end).max() < 1e-9
    assert sha(src) == before


@pytest.mark.parametrize(("amc", "asf"), list(AMC_ASF.items()))
@pytest.mark.parametrize("degrees", [True, False])
def test_amc_roundtrip(tmp_path: Path, amc: str, asf: str, degrees: bool) -> None:
    amc_p, asf_p = data_path(amc), data_path(asf)
    before = (sha(amc_p), sha(asf_p))
    sk = ikteach.load_asf(asf_p, scale=0.4)
    m = ikteach.load_amc(amc_p, sk)
    out = tmp_path / "out.amc"
    ikteach.save_amc(out, sk, m, angle="deg" if degrees else "rad")
    back = ikteach.load_amc(out, sk)
    np.testing.assert_array_equal(back.frame_numbers, m.frame_numbers)
    np.testing.assert_allclose(back.frames, m.frames, rtol=0, atol=1e-9)
    fa = ikteach.forward_kinematics(sk, m)
    fb = ikteach.forward_kinematics(sk, back)
    assert np.abs(fa.end - fb.end).max() < 1e-9
    assert (sha(amc_p), sha(asf_p)) == before


@pytest.mark.parametrize("rel", BVH_FILES)
def test_bvh_roundtrip(tmp_path: Path, rel: str) -> None:
    src = data_path(rel)
    before = sha(src)
    sk, m = ikteach.load_bvh(src)
    out = tmp_path / "out.bvh"
    ikteach.save_bvh(out, sk, m)
    sk2, m2 = ikteach.load_bvh(out)
    _same_skeleton(sk, sk2)
    assert sk2.meta["joint_order"] == sk.meta["joint_order"]
    assert sk2.meta["end_sites"].keys() == sk.meta["end_sites"].keys()
    np.testing.assert_allclose(m2.frames, m.frames, rtol=0, atol=1e-9)
    assert m2.frame_time == m.frame_time
    fa, fb = ikteach.forward_kinematics(sk, m), ikteach.forward_kinematics(sk2, m2)
    assert np.abs(fa.start - fb.start).max() < 1e-9 and np.abs(fa.end - fb.end).max() < 1e-9
    assert sha(src) == before


@pytest.mark.parametrize(("amc", "asf"), list(AMC_ASF.items()))
def test_asf_amc_to_bvh_keeps_joint_world_positions(tmp_path: Path, amc: str, asf: str) -> None:
    amc_p, asf_p = data_path(amc), data_path(asf)
    before = (sha(amc_p), sha(asf_p))
    sk = ikteach.load_asf(asf_p)
    m = ikteach.load_amc(amc_p, sk)
    out = tmp_path / "out.bvh"
    ikteach.save_bvh(out, sk, m)
    skb, mb = ikteach.load_bvh(out)
    assert set(skb.names) == set(sk.names)
    assert mb.n_frames == m.n_frames
    fa = ikteach.forward_kinematics(sk, m)
    fb = ikteach.forward_kinematics(skb, mb)
    idx = [skb.index(n) for n in sk.names]
    assert np.abs(fa.start - fb.start[:, idx]).max() < 1e-6
    assert np.abs(fa.end - fb.end[:, idx]).max() < 1e-6
    assert (sha(amc_p), sha(asf_p)) == before


def test_bvh_to_amc_to_bvh(tmp_path: Path) -> None:
    """A BVH skeleton written as AMC (its own DOF) and read back with the same skeleton."""
    sk, m = ikteach.load_bvh(data_path(BVH_FILES[0]))
    out = tmp_path / "bvh.amc"
    ikteach.save_amc(out, sk, m)
    back = ikteach.load_amc(out, sk)
    np.testing.assert_allclose(back.frames, m.frames, rtol=0, atol=1e-9)


def test_bundled_roundtrips(tmp_path: Path) -> None:
    sk, m = ikteach.load_default()
    ikteach.save_asf(tmp_path / "h.asf", sk)
    ikteach.save_amc(tmp_path / "h.amc", sk, m)
    sk2 = ikteach.load_asf(tmp_path / "h.asf")
    _same_skeleton(sk, sk2)
    np.testing.assert_allclose(ikteach.load_amc(tmp_path / "h.amc", sk2).frames, m.frames, atol=1e-9)
    ikteach.save_bvh(tmp_path / "h.bvh", sk, m)
    skb, mb = ikteach.load_bvh(tmp_path / "h.bvh")
    fa, fb = ikteach.forward_kinematics(sk, m), ikteach.forward_kinematics(skb, mb)
    idx = [skb.index(n) for n in sk.names]
    assert np.abs(fa.end - fb.end[:, idx]).max() < 1e-6
