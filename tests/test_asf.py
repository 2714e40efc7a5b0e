"""ASF reader: every real file loads and its bones, DOF, limits, units and hierarchy match the text."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import ASF_FILES, asf_text, data_path

import ikteach


@pytest.mark.parametrize("rel", ASF_FILES)
def test_real_asf_counts_match_the_file(rel: str) -> None:
    path = data_path(rel)
    txt = asf_text(path)
    sk = ikteach.load_asf(path)
    n_begin = sum(1 for ln in path.read_text().splitlines() if ln.strip() == "begin") - 1  # minus :hierarchy
    assert n_begin == len(txt["bones"]) == 30
    assert sk.n_bones == n_begin + 1  # + root
    n_dof = len(txt["root_order"]) + sum(len(b["dof"]) for b in txt["bones"])
    assert sk.n_dof == n_dof == 62
    assert sk.root == "root"
    assert set(sk.names) == {"root"} | {b["name"] for b in txt["bones"]}
    for b in txt["bones"]:
        bone = sk.bone(b["name"])
        assert list(bone.dof) == b["dof"], b["name"]
        assert len(bone.limits) == b["limits"] == len(b["dof"])
        assert bone.length == pytest.approx(b["length"], rel=1e-15)
        d = np.array(b["direction"])
        np.testing.assert_allclose(bone.direction, d / np.linalg.norm(d), atol=1e-15)
        np.testing.assert_allclose(bone.axis, np.radians(b["axis"]), atol=1e-15)
        assert bone.axis_order == b["order"]
    # bones without a dof line (lhipjoint / rhipjoint) have no DOF
    assert sk.bone("lhipjoint").dof == () and sk.bone("rhipjoint").dof == ()
    parents = {c: p for p, kids in txt["hierarchy"] for c in kids}
    for n in sk.names[1:]:
        assert sk.bone(n).parent == parents[n]
    # topological order: every parent comes before its children
    assert all(sk.parent[i] < i for i in range(1, sk.n_bones))
    assert sk.meta["length_unit"] == pytest.approx(float(txt["units"]["length"]))
    assert sk.meta["angle_unit"] == txt["units"]["angle"] == "deg"


def test_limits_in_radians_and_root_dof_order(data) -> None:
    sk = ikteach.load_asf(data / "asf/09-run.asf")
    assert [d for b, d in sk.dof_names if b == "root"] == ["tx", "ty", "tz", "rx", "ry", "rz"]
    lf = sk.bone("lfemur")
    np.testing.assert_allclose(lf.limits, np.radians([(-160, 20), (-70, 70), (-60, 70)]), rtol=1e-15)
    k = sk.dof_index("lfemur", "ry")
    assert sk.lower[k] == pytest.approx(math.radians(-70)) and sk.upper[k] == pytest.approx(math.radians(70))
    # the three-digit exponent 7.62852e-016 parsed as a number
    assert sk.bone("lfoot").axis[1] == pytest.approx(math.radians(7.62852e-16), abs=1e-30)
    # the root has no limits: unbounded
    assert np.all(np.isinf(sk.lower[:6])) and np.all(np.isinf(sk.upper[:6]))


def test_scale_multiplies_lengths_and_root_position(data) -> None:
    a = ikteach.load_asf(data / "asf/09-run.asf")
    b = ikteach.load_asf(data / "asf/09-run.asf", scale=0.4)
    np.testing.assert_allclose(b.vector, 0.4 * a.vector, atol=1e-15)
    np.testing.assert_allclose(b.offset, 0.4 * a.offset, atol=1e-15)
    np.testing.assert_array_equal(a.C, b.C)


def test_asf_dof_any_case_and_order_limits_inf_tabs_crlf(tmp_path) -> None:
    text = (
        "# comment\r\n:version 1.10\r\n:name tiny\r\n:units\r\n\tmass 1.0\r\n\tlength 1\r\n\tangle deg\r\n"
        ":root\r\n  orientation 0 0 0\r\n  position 1 2 3   \r\n  axis XYZ\r\n  order TX TY TZ RZ RY RX\r\n"
        ":bonedata\r\n  begin\r\n    id 1\r\n    name a   # trailing comment\r\n    direction 0 2 0\r\n"
        "    length 2\r\n    axis 0 0 90 ZYX\r\n    DOF RZ rx\r\n    limits (-inf inf)\r\n      (-10 10)\r\n  end\r\n"
        ":hierarchy\r\n  begin\r\n    root a\r\n  end\r\n"
    )
    p = tmp_path / "tiny.asf"
    p.write_bytes(text.encode())
    sk = ikteach.load_asf(p)
    assert sk.names == ["root", "a"]
    a = sk.bone("a")
    assert a.dof == ("rz", "rx")
    assert a.matrix_order() == ("rx", "rz")  # M = Rx · Rz: rz (listed first) applies first
    assert a.limits[0] == (-math.inf, math.inf)
    assert a.limits[1] == pytest.approx((math.radians(-10), math.radians(10)))
    np.testing.assert_allclose(a.direction, (0, 1, 0))
    np.testing.assert_allclose(sk.offset[0], (1, 2, 3))
    assert [d for b, d in sk.dof_names if b == "root"] == ["tx", "ty", "tz", "rz", "ry", "rx"]
    # old Mac line endings too
    p2 = tmp_path / "tiny_cr.asf"
    p2.write_bytes(text.replace("\r\n", "\r").encode())
    assert ikteach.load_asf(p2).names == sk.names


def test_bundled_humanoid_loads() -> None:
    sk, motion = ikteach.load_default()
    assert sk.n_bones >= 25
    assert {"lowerback", "rfingers", "lhand", "head", "ltoes"} <= set(sk.names)
    assert motion.n_frames > 1
    assert np.all(np.isfinite(motion.frames))


def test_bone_with_dof_but_no_limits_is_unbounded(tmp_path, data) -> None:
    """Found by the mutation test: deleting a one-line ``limits`` leaves a bone with DOF and no limits."""
    lines = (data / "asf/09-run.asf").read_text().splitlines()
    k = next(i for i, ln in enumerate(lines) if ln.strip() == "name ltibia")
    k += next(j for j, ln in enumerate(lines[k:]) if ln.strip().startswith("limits"))
    p = tmp_path / "nolimits.asf"
    p.write_text("\n".join(lines[:k] + lines[k + 1:]) + "\n")
    sk = ikteach.load_asf(p)
    assert sk.bone("ltibia").dof == ("rx",) and sk.bone("ltibia").limits == ()
    i = sk.dof_index("ltibia", "rx")
    assert sk.lower[i] == -math.inf and sk.upper[i] == math.inf
