"""``:FORCE-ALL-JOINTS-BE-3DOF`` read as CMU's mocapPlayer reads it, on the file mocapPlayer wrote.

mocapPlayer's ``Motion::readAMCfile`` calls ``Skeleton::enableAllRotationalDOFs`` on that keyword:
every bone with DOF gets the rotations it lacks, appended after its own DOF in x, y, z order;
every value is applied and ``DisplaySkeleton::DrawBone`` composes ``Rz · Ry · Rx``. So: the
motion's skeleton has the added DOF, each value of the file is in the motion (none dropped,
no warning), forward kinematics equals a longhand 3-DOF FK to 1e-12 × the skeleton's size on
every 25th frame, and save → load keeps every value.
CMU data: obtained from mocap.cs.cmu.edu (NSF EIA-0196217).
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pytest
from conftest import data_path
from test_acclaim_wild import _read_amc_frames, _read_asf, longhand_fk

import ikteach

ASF = "wild/asfamc/mocapplayer_131-dance.asf"
AMC = "wild/asfamc/mocapplayer_131_04-dance-be-N20_b_q.amc"
XYZ = ("rx", "ry", "rz")


@pytest.fixture(scope="module")
def loaded() -> tuple[ikteach.Skeleton, ikteach.Motion]:
    sk = ikteach.load_asf(data_path(ASF))
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no value is dropped, so nothing to warn about
        motion = ikteach.load_amc(data_path(AMC), sk)
    return sk, motion


def _lines() -> list[tuple[str, list[str]]]:
    """Every bone line of the file as ``(bone, value tokens)``, in file order."""
    out = []
    for raw in data_path(AMC).read_text().splitlines():
        toks = raw.split()
        if toks and not toks[0].startswith((":", "#")) and not toks[0].isdigit():
            out.append((toks[0], toks[1:]))
    return out


def test_the_skeleton_of_the_motion_has_the_added_dof(loaded) -> None:
    sk, motion = loaded
    ext = motion.skeleton
    added = {b.name: tuple(d for d in XYZ if d not in b.dof) for b in sk.bones if b.dof}
    added = {k: v for k, v in added.items() if v}
    assert added and ext.meta["added_dof"] == added
    assert ext.n_dof == sk.n_dof + sum(map(len, added.values()))
    for b, e in zip(sk.bones, ext.bones, strict=True):
        assert b.name == e.name
        if b.name in added:
            assert set(e.dof) == set(b.dof) | set(XYZ) and e.matrix_order() == ("rz", "ry", "rx")
        else:
            assert e.dof == b.dof
    assert sk.n_dof == 62  # the ASF's skeleton is left as it was


def test_every_value_of_the_file_is_in_the_motion(loaded) -> None:
    sk, motion = loaded
    ext, frames = motion.skeleton, motion.frames
    per_frame = sum(1 for b in sk.bones if b.dof)
    lines = _lines()
    assert len(lines) == per_frame * motion.n_frames
    largest = 0.0
    for k, (bone, vals) in enumerate(lines):
        b = sk.bone(bone)
        order = b.dof + tuple(d for d in XYZ if d not in b.dof)
        assert len(vals) == len(order) == len(b.dof) + (3 - sum(d in XYZ for d in b.dof))
        f = k // per_frame
        for d, v in zip(order, vals, strict=True):
            want = math.radians(float(v)) if d in XYZ else float(v) * sk.scale
            got = frames[f, ext.dof_index(bone, d)]
            assert got == pytest.approx(want, rel=1e-15, abs=1e-300), (bone, d, f)
            if d not in b.dof:
                largest = max(largest, abs(float(v)))
    assert largest > 20.0  # the appended values are not round-off (27.1° on a thumb)


def test_fk_equals_the_longhand_3dof_fk_to_1e_12_of_the_size(loaded) -> None:
    _, motion = loaded
    ext = motion.skeleton
    picks = list(range(0, motion.n_frames, 25))
    asf = _read_asf(data_path(ASF))
    values = _read_amc_frames(data_path(AMC), set(picks))
    fk = ikteach.forward_kinematics(ext, motion.frames[picks])
    lo, hi = ikteach.forward_kinematics(ext, None).bounding_box()
    size = float(np.max(hi - lo))
    worst = 0.0
    for j, k in enumerate(picks):
        for b, (start, end) in longhand_fk(asf, values[k]).items():
            i = ext.index(b)
            worst = max(worst, float(np.abs(fk.start[j, i] - start).max()), float(np.abs(fk.end[j, i] - end).max()))
    assert worst <= 1e-12 * size, f"max |Δ| = {worst:.3g} = {worst / size:.3g} × size"


def test_save_then_load_keeps_every_value(loaded, tmp_path: Path) -> None:
    sk, motion = loaded
    ext = motion.skeleton
    ikteach.save_amc(tmp_path / "m.amc", ext, motion, degrees=False)
    again = ikteach.load_amc(tmp_path / "m.amc", ext)
    np.testing.assert_array_equal(again.frames, motion.frames)
    ikteach.save_asf(tmp_path / "s.asf", ext, angle="rad")
    sk2 = ikteach.load_asf(tmp_path / "s.asf")
    m2 = ikteach.load_amc(tmp_path / "m.amc", sk2)
    assert sk2.dof_names == ext.dof_names
    np.testing.assert_array_equal(m2.frames, motion.frames)


def test_the_file_read_with_the_motions_skeleton_gives_the_same_motion(loaded) -> None:
    _, motion = loaded
    again = ikteach.load_amc(data_path(AMC), motion.skeleton)
    assert again.skeleton.dof_names == motion.skeleton.dof_names
    np.testing.assert_array_equal(again.frames, motion.frames)


def test_the_asf_skeleton_is_refused_for_the_3dof_motion(loaded, tmp_path: Path) -> None:
    sk, motion = loaded
    with pytest.raises(ikteach.ParameterError, match="does not belong"):
        ikteach.save_amc(tmp_path / "m.amc", sk, motion)
    with pytest.raises(ikteach.PoseError):
        ikteach.forward_kinematics(sk, motion.frames[0])


def test_the_command_line_uses_the_motions_skeleton(capsys) -> None:
    from ikteach import cli
    assert cli.main(["info", str(data_path(ASF)), "--amc", str(data_path(AMC))]) == 0
    out = capsys.readouterr().out
    assert "DOF:       90 " in out and "lclavicle (ry rz)" not in out
