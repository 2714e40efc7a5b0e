"""BVH reader: counts from the text, channel mapping, and joint world positions against ``bvhio``.

``bvhio`` (PyPI, maintained; used only here) computes in single precision (PyGLM ``vec3``/``quat``),
so its positions carry float32 rounding of about 1e-7 relative; we compare to 1e-6 of the
skeleton's size and, separately, to 1e-9 against a longhand double-precision BVH FK.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import bvh_text, data_path

import ikteach

BVH = "bvh/02_01.bvh"


def test_counts_and_frame_time_match_the_file() -> None:
    path = data_path(BVH)
    txt = bvh_text(path)
    sk, motion = ikteach.load_bvh(path)
    n_joints = sum(1 for ln in path.read_text().splitlines() if ln.split()[:1] in (["ROOT"], ["JOINT"]))
    assert sk.n_bones == len(txt["joints"]) == n_joints == 31
    n_channels = sum(len(c) for c in txt["channels"].values())
    assert sk.n_dof == n_channels == 6 + 3 * 30
    assert motion.n_frames == txt["n_frames"] == len(txt["rows"]) == 344
    assert motion.frame_time == pytest.approx(0.0083333)
    assert set(sk.names) == set(txt["joints"])
    assert sk.root == "Hips"
    for j in txt["joints"]:
        np.testing.assert_allclose(sk.offset[sk.index(j)], txt["offsets"][j], atol=1e-15)
        want = [{"xposition": "tx", "yposition": "ty", "zposition": "tz", "xrotation": "rx", "yrotation": "ry",
                 "zrotation": "rz"}[c.lower()] for c in txt["channels"][j]]
        assert list(sk.bone(j).dof) == want


def test_every_value_maps_to_its_channel() -> None:
    path = data_path(BVH)
    txt = bvh_text(path)
    sk, motion = ikteach.load_bvh(path)
    for f in (0, 1, 172, 343):
        row = txt["rows"][f]
        k = 0
        for j in txt["joints"]:
            for c in txt["channels"][j]:
                dof = ("t" if c.lower().endswith("position") else "r") + c[0].lower()
                v = row[k]
                want = math.radians(v) if dof[0] == "r" else v
                assert motion.frames[f, sk.dof_index(j, dof)] == pytest.approx(want, rel=1e-15, abs=1e-300)
                k += 1
        assert k == len(row)


# -- longhand BVH FK in double precision ------------------------------------------------------------


def _rot(axis: str, deg: float) -> np.ndarray:
    a = math.radians(deg)
    c, s = math.cos(a), math.sin(a)
    if axis == "X":
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == "Y":
        return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def longhand_bvh_positions(path, frame: int) -> dict[str, np.ndarray]:
    """World joint positions: local = Trans(p)·R, R = product in channel order, p = the position
    channel on each axis that has one, the OFFSET on the others (position channels replace OFFSET)."""
    lines = path.read_text().splitlines()
    txt = bvh_text(path)
    row = txt["rows"][frame]
    # parents from brace nesting
    parent: dict[str, str | None] = {}
    stack: list[str | None] = []
    last: str | None = None
    for ln in lines:
        t = ln.split()
        if not t:
            continue
        if t[0] == "MOTION":
            break
        if t[0] in ("ROOT", "JOINT"):
            last = t[1]
            parent[last] = stack[-1] if stack else None
        elif t[0] == "End":
            last = None
        elif t[0] == "{":
            stack.append(last)
        elif t[0] == "}":
            stack.pop()
    pos: dict[str, np.ndarray] = {}
    W: dict[str, np.ndarray] = {}
    k = 0
    for j in txt["joints"]:
        trans = np.array(txt["offsets"][j], dtype=float)
        R = np.eye(3)
        for c in txt["channels"][j]:
            v = row[k]
            k += 1
            if c.endswith("position"):
                trans["XYZ".index(c[0])] = v
            else:
                R = R @ _rot(c[0], v)
        p = parent[j]
        if p is None:
            pos[j], W[j] = trans, R
        else:
            pos[j], W[j] = pos[p] + W[p] @ trans, W[p] @ R
    return pos


@pytest.mark.parametrize("frame", [0, 1, 57, 200, 343])
def test_positions_agree_with_longhand_double_precision(frame: int) -> None:
    path = data_path(BVH)
    sk, motion = ikteach.load_bvh(path)
    fk = ikteach.forward_kinematics(sk, motion.pose(frame))
    ref = longhand_bvh_positions(path, frame)
    for j, p in ref.items():
        np.testing.assert_allclose(fk.start_of(j), p, rtol=0, atol=1e-9)


# -- against the PyPI reader bvhio ------------------------------------------------------------------


@pytest.fixture(scope="module")
def bvhio_root():
    bvhio = pytest.importorskip("bvhio", reason="bvhio (PyPI BVH reader, test extra) is not installed")
    return bvhio.readAsHierarchy(str(data_path(BVH)))


@pytest.mark.parametrize("frame", [0, 1, 100, 250, 343])
def test_joint_world_positions_agree_with_bvhio(bvhio_root, frame: int) -> None:
    sk, motion = ikteach.load_bvh(data_path(BVH))
    fk = ikteach.forward_kinematics(sk, motion)
    size = float(np.ptp(fk.start.reshape(-1, 3), axis=0).max())  # the clip's extent, ~tens of units
    bvhio_root.loadPose(frame)
    names = []
    for joint, _, _ in bvhio_root.layout():
        names.append(joint.Name)
        theirs = np.array(list(joint.PositionWorld), dtype=float)
        mine = fk.start[frame, sk.index(joint.Name)]
        np.testing.assert_allclose(mine, theirs, rtol=0, atol=1e-6 * size, err_msg=f"{joint.Name} frame {frame}")
    assert sorted(names) == sorted(sk.names)
