"""Real BVH files from many writers (``tests/data/wild/bvh``, credited in ``tests/data/README.md``,
plus the non-redistributable ones in ``../shared/data`` when present, and CMU's ``02_01``).

For every file: it loads with the counts its text gives; world joint positions agree with a
longhand float64 BVH FK written here (1e-10 × the clip's size), with bvhio (float32 inside:
1e-6 × size) and with pybvh (float64: 1e-9 × size) on the first, middle and last frame; bone
lengths hold in every frame (files without position channels below the root); save → load gives
the same doubles.
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pytest
from conftest import SHARED

import ikteach

HERE = Path(__file__).resolve().parent / "data" / "wild" / "bvh"

#: file -> the program that wrote it (see tests/data/README.md, section "Files from other writers")
WRITERS = {
    "cmu_cgspeed_example.bvh": "CMU mocap, cgspeed BVH conversion",
    "dme_style_transfer_fixed.bvh": "deep-motion-editing (its BVH writer)",
    "fairmotion_sinusoidal.bvh": "fairmotion (its BVH writer)",
    "pymo_AV_8Walk_Meredith_HVHA_Rep1.bvh": "PyMO demo data (non-zero root OFFSET)",
    "mixamo_bvhpython_test_freebvh.bvh": "Mixamo export",
    "bvhio_example.bvh": "bvhio's example file",
    "sl_opencollar_kneel.bvh": "Second Life animation (QAvimator-style)",
    "sl_opencollar_kneel_alt.bvh": "Second Life animation (Poser-style export)",
    "sl_opencollar_stiffneck_bento.bvh": "Second Life Bento animation (Blender + Avastar)",
}
SHARED_FILES = ["wild/bvh/bandai1_bow_active_001.bvh"]  # CC BY-NC: read there, never copied


def _files() -> list[Path]:
    out = sorted(HERE.glob("*.bvh")) + [HERE.parent.parent / "bvh" / "02_01.bvh"]
    out += [SHARED / rel for rel in SHARED_FILES if (SHARED / rel).is_file()]
    return out


FILES = _files()


def _id(p: Path) -> str:
    return ("shared:" if p.is_relative_to(SHARED) else "") + p.name


def test_the_corpus_has_six_writers_in_the_repository() -> None:
    here = sorted(p.name for p in HERE.glob("*.bvh"))
    assert here == sorted(WRITERS)
    assert len(set(WRITERS.values())) >= 6


# -- a longhand reader and FK (independent of ikteach) ------------------------------------------------


def longhand(path: Path) -> dict:
    """Joints, parents, offsets, channels and frame rows, read the plainest way."""
    text = path.read_bytes().decode("utf-8-sig", errors="replace").replace("\r\n", "\n").replace("\r", "\n")
    head, _, motion = text.partition("MOTION")
    words = head.replace("{", " { ").replace("}", " } ").split()
    joints, parent, offset, channels, stack = [], {}, {}, {}, []
    k, current, in_end = 0, None, False
    while k < len(words):
        w = words[k]
        if w in ("ROOT", "JOINT"):
            current = words[k + 1]
            parent[current] = stack[-1] if stack else None
            joints.append(current)
            k += 2
            continue
        if w == "End":
            in_end = True
        elif w == "{":
            stack.append(None if in_end else current)
        elif w == "}":
            stack.pop()
            in_end = False
        elif w == "OFFSET":
            if not in_end:
                offset[current] = [float(x) for x in words[k + 1: k + 4]]
            k += 4
            continue
        elif w == "CHANNELS":
            n = int(words[k + 1])
            channels[current] = words[k + 2: k + 2 + n]
            k += 2 + n
            continue
        k += 1
    lines = [ln for ln in motion.split("\n") if ln.strip()]
    n_frames = int(lines[0].split(":")[1])
    rows = [[float(t) for t in ln.split()] for ln in lines[2:]]
    return {"joints": joints, "parent": parent, "offset": offset, "channels": channels, "n_frames": n_frames,
            "rows": rows}


def _rot(axis: str, deg: float) -> np.ndarray:
    a = math.radians(deg)
    c, s = math.cos(a), math.sin(a)
    return {"X": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]), "Y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
            "Z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])}[axis.upper()]


def longhand_positions(txt: dict, frame: int) -> dict[str, np.ndarray]:
    """local = Trans(p)·R: p = the position channel on each axis that has one, else the OFFSET."""
    row = txt["rows"][frame]
    pos: dict[str, np.ndarray] = {}
    W: dict[str, np.ndarray] = {}
    k = 0
    for j in txt["joints"]:
        p = np.array(txt["offset"][j], dtype=float)
        R = np.eye(3)
        for c in txt["channels"].get(j, []):
            if c.lower().endswith("position"):
                p["xyz".index(c[0].lower())] = row[k]
            else:
                R = R @ _rot(c[0], row[k])
            k += 1
        par = txt["parent"][j]
        pos[j], W[j] = (p, R) if par is None else (pos[par] + W[par] @ p, W[par] @ R)
    return pos


# -- the tests -------------------------------------------------------------------------------------------


@pytest.fixture(scope="module", params=FILES, ids=_id)
def clip(request) -> tuple[Path, ikteach.Skeleton, ikteach.Motion, dict, ikteach.FKResult, float]:
    path = request.param
    sk, m = ikteach.load_bvh(path)
    txt = longhand(path)
    fk = ikteach.forward_kinematics(sk, m)
    size = float(np.ptp(fk.start.reshape(-1, 3), axis=0).max())
    return path, sk, m, txt, fk, size


def _frames(m: ikteach.Motion) -> list[int]:
    return sorted({0, m.n_frames // 2, m.n_frames - 1})


def test_loads_with_the_counts_of_its_text(clip) -> None:
    path, sk, m, txt, _, _ = clip
    assert sk.names == txt["joints"] or sorted(sk.names) == sorted(txt["joints"])
    assert sk.n_dof == sum(len(c) for c in txt["channels"].values())
    assert m.n_frames == txt["n_frames"] == len(txt["rows"])
    assert np.isfinite(m.frames).all()


def test_positions_agree_with_longhand_float64_fk(clip) -> None:
    _, sk, m, txt, fk, size = clip
    for f in _frames(m):
        for j, p in longhand_positions(txt, f).items():
            np.testing.assert_allclose(fk.start[f, sk.index(j)], p, rtol=0, atol=1e-10 * size, err_msg=f"{j} {f}")


def test_positions_agree_with_bvhio(clip) -> None:
    bvhio = pytest.importorskip("bvhio", reason="bvhio (PyPI BVH reader, test extra) is not installed")
    path, sk, m, _, fk, size = clip
    root = bvhio.readAsHierarchy(str(path))
    worst = 0.0
    for f in _frames(m):
        root.loadPose(f)
        for joint, _, _ in root.layout():
            theirs = np.array(list(joint.PositionWorld), dtype=float)
            worst = max(worst, float(np.abs(fk.start[f, sk.index(joint.Name)] - theirs).max()))
    assert worst <= 1e-6 * size, f"{worst / size:.2e} of the size"


def _position_channels_below_root(sk: ikteach.Skeleton) -> bool:
    return any(d.startswith("t") for b in sk.bones[1:] for d in b.dof)


def test_positions_agree_with_pybvh(clip) -> None:
    pybvh = pytest.importorskip("pybvh", reason="pybvh (PyPI BVH reader, bench/test extra) is not installed")
    path, sk, m, _, fk, size = clip
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            b = pybvh.read_bvh_file(path)
        except ValueError:
            # pybvh does not model position channels below the root (and says so); nothing else may fail
            assert _position_channels_below_root(sk)
            return
    names = [n.name for n in b.nodes]
    for f in _frames(m):
        pos = b.node_positions(f)
        for i, n in enumerate(names):
            if n in sk.names:
                np.testing.assert_allclose(fk.start[f, sk.index(n)], pos[i], rtol=0, atol=1e-9 * size)


def test_bone_lengths_hold_in_every_frame(clip) -> None:
    _, sk, m, _, fk, size = clip
    if _position_channels_below_root(sk):
        pytest.skip("position channels below the root: joint distances may change by design")
    par = sk.parent[1:]
    d = np.linalg.norm(fk.start[:, 1:] - fk.start[:, par], axis=-1)
    np.testing.assert_allclose(d, np.broadcast_to(np.linalg.norm(sk.offset[1:], axis=-1), d.shape),
                               rtol=0, atol=1e-9 * size)
    seg = np.linalg.norm(fk.end - fk.start, axis=-1)
    np.testing.assert_allclose(seg, np.broadcast_to(np.linalg.norm(sk.vector, axis=-1), seg.shape),
                               rtol=0, atol=1e-9 * size)


def test_save_then_load_is_exact(clip, tmp_path: Path) -> None:
    _, sk, m, _, _, _ = clip
    out = tmp_path / "again.bvh"
    ikteach.save_bvh(out, sk, m)
    sk2, m2 = ikteach.load_bvh(out)
    assert sk2.names == sk.names and sk2.dof_names == sk.dof_names
    np.testing.assert_array_equal(sk2.offset, sk.offset)
    np.testing.assert_array_equal(sk2.vector, sk.vector)
    np.testing.assert_array_equal(m2.frames, m.frames)
    assert m2.frame_time == m.frame_time


# -- what the issue measured -------------------------------------------------------------------------------


def test_bandai_namco_comes_out_at_its_real_size() -> None:
    p = SHARED / "wild/bvh/bandai1_bow_active_001.bvh"
    if not p.is_file():
        pytest.skip(f"{p} not present (CC BY-NC: only in ../shared/data)")
    sk, m = ikteach.load_bvh(p)
    fk = ikteach.forward_kinematics(sk, m.pose(0))
    assert fk.start_of("Head")[1] == pytest.approx(141.0, abs=1.0)  # a standing actor, not 282
    lo, hi = ikteach.forward_kinematics(sk, m).bounding_box()
    assert hi[1] < 150 and abs(lo[1]) < 1.0


def test_pymo_walk_stands_on_the_floor() -> None:
    sk, m = ikteach.load_bvh(HERE / "pymo_AV_8Walk_Meredith_HVHA_Rep1.bvh")
    assert np.any(sk.offset[0] != 0)  # a non-zero root OFFSET: the channels replace it
    fk = ikteach.forward_kinematics(sk, m)
    feet_y = fk.end[..., 1].min(axis=1)  # the lowest point (a toe) of every frame
    hip_y = fk.start[:, 0, 1]
    assert hip_y.min() > 30  # the hip about 35 units (inches) up …
    assert np.all(np.abs(feet_y) < 0.1 * hip_y)  # … and the toes on the floor, not a hip height above it
    channels = np.array(longhand(HERE / "pymo_AV_8Walk_Meredith_HVHA_Rep1.bvh")["rows"])[:, :3]
    # the hip is where its channels say (to an ulp of the OFFSET)
    np.testing.assert_allclose(fk.start[:, 0], channels, rtol=0, atol=1e-12)
