"""Forward kinematics against an independent reference (W_i = W_p C_i M_i C_i⁻¹ written out longhand).

The longhand FK below uses plain Python lists and loops, its own ``Rx``/``Ry``/``Rz`` and numbers
parsed from the file text by the tests' own readers, never the library's array code.
"""

from __future__ import annotations

import math
import random
import re
import warnings

import numpy as np
import pytest
import scipy
from conftest import AMC_ASF, BVH_FILES, amc_text, asf_text, data_path
from scipy.spatial.transform import Rotation

import ikteach

# -- longhand 3x3 algebra -------------------------------------------------------------------------


def rx(a: float) -> list[list[float]]:
    c, s = math.cos(a), math.sin(a)
    return [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]


def ry(a: float) -> list[list[float]]:
    c, s = math.cos(a), math.sin(a)
    return [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]


def rz(a: float) -> list[list[float]]:
    c, s = math.cos(a), math.sin(a)
    return [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]


ROT = {"x": rx, "y": ry, "z": rz}
EYE = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]


def mm(A: list[list[float]], B: list[list[float]]) -> list[list[float]]:
    out = [[0.0] * 3 for _ in range(3)]
    for i in range(3):
        for j in range(3):
            for k in range(3):
                out[i][j] += A[i][k] * B[k][j]
    return out


def mv(A: list[list[float]], v: list[float]) -> list[float]:
    out = [0.0, 0.0, 0.0]
    for i in range(3):
        for k in range(3):
            out[i] += A[i][k] * v[k]
    return out


def tr(A: list[list[float]]) -> list[list[float]]:
    return [[A[j][i] for j in range(3)] for i in range(3)]


def axis_matrix(angles_deg: list[float], order: str) -> list[list[float]]:
    """ASF ``axis ax ay az ORDER``: the rotations apply in ORDER, so XYZ gives Rz·Ry·Rx."""
    R = EYE
    for ch in order.lower():
        R = mm(ROT[ch](math.radians(angles_deg["xyz".index(ch)])), R)
    return R


def dof_matrix(dofs: list[str], values_deg: list[float]) -> list[list[float]]:
    """AMC values in the order of the ASF dof line, first listed applied first: rx ry rz → Rz·Ry·Rx."""
    R = EYE
    for d, v in zip(dofs, values_deg, strict=True):
        if d.startswith("r"):
            R = mm(ROT[d[1]](math.radians(v)), R)
    return R


def longhand_fk(asf: dict, frame: dict[str, list[float]], bone: str) -> tuple[list[float], list[float]]:
    """``(start, end)`` of ``bone``: W_i = W_p·C_i·M_i·C_i⁻¹, end_i = start_i + length_i·W_i·d_i."""
    parent = {c: p for p, kids in asf["hierarchy"] for c in kids}
    chain = [bone]
    while chain[-1] != "root":
        chain.append(parent[chain[-1]])
    chain.reverse()
    bones = {b["name"]: b for b in asf["bones"]}
    # root
    r = asf["root"]
    vals = frame.get("root", [0.0] * len(asf["root_order"]))
    C = axis_matrix(r["orientation"], r["axis"][0])
    M = dof_matrix(asf["root_order"], vals)
    W = mm(mm(C, M), tr(C))
    t = [0.0, 0.0, 0.0]
    for d, v in zip(asf["root_order"], vals, strict=True):
        if d.startswith("t"):
            t["xyz".index(d[1])] = v
    start = [t[k] + r["position"][k] for k in range(3)]
    end = start
    for name in chain[1:]:
        b = bones[name]
        C = axis_matrix(b["axis"], b["order"])
        M = dof_matrix(b["dof"], frame.get(name, [0.0] * len(b["dof"])))
        W = mm(W, mm(mm(C, M), tr(C)))
        d = b["direction"]
        n = math.sqrt(d[0] ** 2 + d[1] ** 2 + d[2] ** 2)
        start = end
        v = mv(W, [b["length"] * d[k] / n for k in range(3)])
        end = [start[k] + v[k] for k in range(3)]
    return start, end


# -- the reference ---------------------------------------------------------------------------------


def test_reference_frame1_of_09_06_run(data) -> None:
    sk = ikteach.load_asf(data / "asf/09-run.asf")
    motion = ikteach.load_amc(data / "amc/09_06-run.amc", sk)
    fk = ikteach.forward_kinematics(sk, motion.pose(0))
    np.testing.assert_allclose(fk.start_of("root"), (0.0917792, 17.1113, -36.2281), atol=1e-12)
    np.testing.assert_allclose(fk.end_of("root"), (0.0917792, 17.1113, -36.2281), atol=1e-12)
    assert fk.end_of("head")[1] == pytest.approx(27.8, abs=0.06)
    assert fk.end_of("ltoes")[1] == pytest.approx(0.41, abs=0.01)
    assert fk.start.shape == (31, 3) and fk.end.shape == (31, 3) and fk.rotation.shape == (31, 3, 3)


@pytest.mark.parametrize("bone", ["root", "lowerback", "head", "ltoes", "rfoot", "rfingers", "lthumb", "rclavicle"])
def test_longhand_formula_agrees(bone: str) -> None:
    asf_path = data_path("asf/09-run.asf")
    amc_path = data_path("amc/09_06-run.amc")
    asf = asf_text(asf_path)
    frames = amc_text(amc_path)
    sk = ikteach.load_asf(asf_path)
    motion = ikteach.load_amc(amc_path, sk)
    for f in (0, 1, 70, len(frames) - 1):
        start, end = longhand_fk(asf, frames[f][1], bone)
        fk = ikteach.forward_kinematics(sk, motion.pose(f))
        np.testing.assert_allclose(fk.start_of(bone), start, rtol=0, atol=1e-9)
        np.testing.assert_allclose(fk.end_of(bone), end, rtol=0, atol=1e-9)


def test_longhand_head_and_ltoes_reference_values() -> None:
    asf = asf_text(data_path("asf/09-run.asf"))
    frame1 = amc_text(data_path("amc/09_06-run.amc"))[0][1]
    assert longhand_fk(asf, frame1, "root")[1] == pytest.approx([0.0917792, 17.1113, -36.2281])
    assert longhand_fk(asf, frame1, "head")[1][1] == pytest.approx(27.8, abs=0.06)
    assert longhand_fk(asf, frame1, "ltoes")[1][1] == pytest.approx(0.41, abs=0.01)


def test_motion_fk_is_vectorised_and_matches_per_pose(data) -> None:
    sk = ikteach.load_asf(data / "asf/07-walk.asf")
    motion = ikteach.load_amc(data / "amc/07_05-walk.amc", sk)
    fk = ikteach.forward_kinematics(sk, motion)
    assert fk.end.shape == (517, sk.n_bones, 3) and fk.rotation.shape == (517, sk.n_bones, 3, 3)
    for f in (0, 200, 516):
        one = ikteach.forward_kinematics(sk, motion.pose(f))
        np.testing.assert_allclose(fk.end[f], one.end, atol=1e-12)
        np.testing.assert_allclose(fk.rotation[f], one.rotation, atol=1e-12)
    assert fk.end_of("lhand").shape == (517, 3)
    # world rotations stay orthonormal
    WtW = np.einsum("fbji,fbjk->fbik", fk.rotation, fk.rotation)
    np.testing.assert_allclose(WtW, np.broadcast_to(np.eye(3), WtW.shape), atol=1e-12)
    # rest pose: every bone is length * direction away from its parent's end
    rest = ikteach.forward_kinematics(sk, sk.rest_pose())
    np.testing.assert_allclose(rest.end - rest.start, sk.vector, atol=1e-12)


# -- lengths are kept ------------------------------------------------------------------------------

CLIPS = [(amc, asf) for amc, asf in AMC_ASF.items()] + [(bvh, None) for bvh in BVH_FILES]


@pytest.mark.parametrize(("clip", "asf"), CLIPS)
def test_every_bone_keeps_its_length_in_every_frame(clip: str, asf: str | None) -> None:
    if asf is None:
        sk, motion = ikteach.load_bvh(data_path(clip))
    else:
        sk = ikteach.load_asf(data_path(asf))
        motion = ikteach.load_amc(data_path(clip), sk)
    fk = ikteach.forward_kinematics(sk, motion)
    lengths = np.linalg.norm(fk.end - fk.start, axis=-1)  # (frames, bones)
    want = np.linalg.norm(sk.vector, axis=-1)
    assert np.abs(lengths - want).max() < 1e-9
    # and each bone starts where its parent's offset puts it: |start_i - start_p| = |offset_i|
    par = sk.parent[1:]
    gaps = np.linalg.norm(fk.start[:, 1:] - fk.start[:, par], axis=-1)
    off = np.linalg.norm(sk.offset[1:], axis=-1)
    if asf is not None:  # ASF: a bone starts exactly at its parent's end
        assert np.abs(fk.start[:, 1:] - fk.end[:, par]).max() < 1e-9
    else:  # BVH: only the translation channels of the root move; joints are rigidly offset
        assert np.abs(gaps - off).max() < 1e-9


def test_bundled_motion_keeps_lengths() -> None:
    sk, motion = ikteach.load_default()
    fk = ikteach.forward_kinematics(sk, motion)
    assert np.abs(np.linalg.norm(fk.end - fk.start, axis=-1) - np.linalg.norm(sk.vector, axis=-1)).max() < 1e-9


# -- the same skeleton written differently gives the same world positions --------------------------

PERMS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]
NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def _rewrite_asf(text: str, *, seed: int, orientation: tuple[float, float, float]) -> tuple[str, str]:
    """``(base, variant)`` ASF texts describing the same skeleton.

    ``base`` is the file with a non-zero root orientation (degrees, ``axis XYZ``). ``variant`` has
    ``angle rad``, every ``axis`` line (and the root's orientation) re-expressed in another order
    token so that ``C`` is the same matrix, limits in radians and the ``:root`` lines shuffled.
    """
    rng = random.Random(seed)
    lines = text.splitlines()
    base: list[str] = []
    var: list[str] = []
    section = None
    root_lines: list[str] = []
    k_bone = 0
    for raw in lines:
        s = raw.strip()
        if s.startswith(":"):
            if section == ":root":
                rng.shuffle(root_lines)
                var.extend(root_lines)
            section = s.split()[0]
            base.append(raw)
            var.append(raw)
            continue
        toks = s.split()
        if section == ":units" and toks and toks[0] == "angle":
            base.append(raw)
            var.append("  angle rad")
        elif section == ":root":
            if toks[0] == "orientation":
                base.append("   orientation " + " ".join(repr(v) for v in orientation))
                new_order = "ZXY"
                C = Rotation.from_euler("xyz", orientation, degrees=True)  # XYZ: Rz·Ry·Rx (extrinsic)
                e = C.as_euler(new_order.lower())  # radians, in the order of new_order
                per_axis = [e[new_order.lower().index(ch)] for ch in "xyz"]
                root_lines.append("   orientation " + " ".join(repr(float(v)) for v in per_axis))
            elif toks[0] == "axis":
                base.append(raw)
                root_lines.append("   axis ZXY")
            else:
                base.append(raw)
                root_lines.append(raw)
        elif section == ":bonedata" and toks and toks[0] == "axis":
            base.append(raw)
            ang = [float(t) for t in toks[1:4]]
            assert toks[4] == "XYZ"
            new_order = PERMS[(k_bone % 5) + 1]
            k_bone += 1
            C = Rotation.from_euler("xyz", ang, degrees=True)
            with warnings.catch_warnings():  # gimbal lock (e.g. lfoot's -90°) is fine: C is checked below
                warnings.simplefilter("ignore", UserWarning)
                e = C.as_euler(new_order.lower())
            per_axis = [e[new_order.lower().index(ch)] for ch in "xyz"]
            np.testing.assert_allclose(Rotation.from_euler(new_order.lower(), e).as_matrix(), C.as_matrix(),
                                       atol=1e-14)
            var.append("     axis " + " ".join(repr(float(v)) for v in per_axis) + " " + new_order)
        elif section == ":bonedata" and "(" in s:
            base.append(raw)
            var.append(re.sub(NUM, lambda m: repr(math.radians(float(m.group(0)))), raw))
        else:
            base.append(raw)
            var.append(raw)
    return "\n".join(base) + "\n", "\n".join(var) + "\n"


@pytest.mark.skipif(tuple(int(x) for x in scipy.__version__.split(".")[:2]) < (1, 11),
                    reason="the test's generator needs SciPy >= 1.11's as_euler at gimbal lock (1.10 is 2e-8 off); "
                           "ikteach itself does not use scipy.spatial")
def test_rad_units_other_axis_order_and_shuffled_root_give_same_positions(tmp_path) -> None:
    asf_path = data_path("asf/09-run.asf")
    amc_path = data_path("amc/09_06-run.amc")
    base_text, var_text = _rewrite_asf(asf_path.read_text(), seed=3, orientation=(10.0, -25.0, 40.0))
    assert "angle rad" in var_text and " ZXY" in var_text and " YZX" in var_text
    (tmp_path / "base.asf").write_text(base_text)
    (tmp_path / "var.asf").write_text(var_text)
    sk0 = ikteach.load_asf(asf_path)
    skb = ikteach.load_asf(tmp_path / "base.asf")
    skv = ikteach.load_asf(tmp_path / "var.asf")
    assert skv.meta["angle_unit"] == "rad" and skv.bone("lfemur").axis_order != "XYZ"
    assert skv.bones[0].axis_order == "ZXY"
    np.testing.assert_allclose(skv.C, skb.C, atol=1e-13)
    np.testing.assert_allclose(skv.lower, skb.lower, atol=1e-13)
    np.testing.assert_allclose(skv.upper, skb.upper, atol=1e-13)
    mb = ikteach.load_amc(amc_path, skb)
    mv_ = ikteach.load_amc(amc_path, skv)
    np.testing.assert_array_equal(mb.frames, mv_.frames)  # the AMC says :DEGREES either way
    fb = ikteach.forward_kinematics(skb, mb)
    fv = ikteach.forward_kinematics(skv, mv_)
    assert np.abs(fb.end - fv.end).max() < 1e-9
    assert np.abs(fb.start - fv.start).max() < 1e-9
    # the root orientation really is honoured: it moves the body compared with the original file
    f0 = ikteach.forward_kinematics(sk0, ikteach.load_amc(amc_path, sk0))
    assert np.abs(f0.end - fb.end).max() > 1.0
    # and agrees with the longhand formula for the rotated root
    asf_b = asf_text(tmp_path / "base.asf")
    frame1 = amc_text(amc_path)[0][1]
    for bone in ("head", "rfingers", "ltoes"):
        _, end = longhand_fk(asf_b, frame1, bone)
        np.testing.assert_allclose(fv.end_of(bone)[0], end, atol=1e-9)


def test_fk_accepts_theta_arrays_and_rejects_bad_shapes() -> None:
    sk, motion = ikteach.load_default()
    a = ikteach.forward_kinematics(sk, motion.frames[:3])
    b = ikteach.forward_kinematics(sk, motion.pose(2).theta)
    np.testing.assert_allclose(a.end[2], b.end, atol=1e-12)
    with pytest.raises(ValueError):
        ikteach.forward_kinematics(sk, np.zeros(sk.n_dof + 1))
