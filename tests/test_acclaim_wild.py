"""ASF/AMC files from every writer we have: each loads; its forward kinematics agrees with an
independent longhand Acclaim FK (written here from the format, not the library's code) on the
first, middle and last frame to 1e-12 × the skeleton's size; bone lengths hold in every frame; and
save → load gives the same numbers.

Writers: CMU/VICON (subjects 07 and 09, as shipped with the USC mocapPlayer starter), the NYCU
course files, CMU's mocapPlayer (an AMC it wrote, with ``:FORCE-ALL-JOINTS-BE-3DOF``), PyAsfAmc
(tabs, unit words, capitalised names). Files are in ``tests/data`` (credited in its README).
CMU files: the data used here was obtained from mocap.cs.cmu.edu. The database was created with
funding from NSF EIA-0196217.
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pytest
from conftest import data_path

import ikteach

CORPUS = {  # amc -> (asf, writer)
    "amc/09_06-run.amc": ("asf/09-run.asf", "CMU/VICON"),
    "amc/07_05-walk.amc": ("asf/07-walk.asf", "CMU/VICON"),
    "amc/nycu_walk.amc": ("asf/nycu_skeleton.asf", "NYCU course"),
    "amc/nycu_IK.amc": ("asf/nycu_skeleton.asf", "NYCU course"),
    "wild/asfamc/mocapplayer_131_04-dance-be-N20_b_q.amc": ("wild/asfamc/mocapplayer_131-dance.asf", "mocapPlayer"),
    "wild/asfamc/pyasfamc_test.amc": ("wild/asfamc/pyasfamc_test.asf", "PyAsfAmc"),
}
EXPECTED_WARNINGS = {  # what each file makes the reader assume (file name, line, phrase)
    "pyasfamc_test.asf": [(4, "units mass 'kg' is a word"), (5, "units length 'm' is a word")],
}


# -- an independent reader and FK, straight from the format description ------------------------

def _R(axis: str, deg: float) -> np.ndarray:
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    if axis == "x":
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == "y":
        return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def _euler(order: str, angles: dict[str, float]) -> np.ndarray:
    """The rotation that applies ``order[0]`` first: ``R_order[2] · R_order[1] · R_order[0]``."""
    M = np.eye(3)
    for a in order.lower():
        M = _R(a, angles.get(a, 0.0)) @ M
    return M


def _read_asf(path: Path) -> dict:
    bones: dict[str, dict] = {}
    parent: dict[str, str] = {}
    root = {"order": [], "axis": "XYZ", "position": [0.0] * 3, "orientation": [0.0] * 3}
    section, cur = None, None
    for raw in path.read_text().splitlines():
        toks = raw.split("#")[0].split()
        if not toks:
            continue
        key = toks[0].lower()
        if key.startswith(":"):
            section = key
        elif section == ":root":
            root[key] = [t.lower() for t in toks[1:]] if key == "order" else (
                toks[1].upper() if key == "axis" else [float(t) for t in toks[1:4]])
        elif section == ":bonedata" and key == "begin":
            cur = {"dof": [], "axis": [0.0] * 3, "axis_order": "XYZ"}
        elif section == ":bonedata" and key == "end":
            bones[cur["name"]] = cur
        elif section == ":bonedata" and key in ("name", "length"):
            cur[key] = toks[1] if key == "name" else float(toks[1])
        elif section == ":bonedata" and key in ("direction", "axis"):
            cur[key] = [float(t) for t in toks[1:4]]
            if key == "axis" and len(toks) > 4:
                cur["axis_order"] = toks[4].upper()
        elif section == ":bonedata" and key == "dof":
            cur["dof"] = [t.lower() for t in toks[1:]]
        elif section == ":hierarchy" and key not in ("begin", "end"):
            for c in toks[1:]:
                parent[c] = toks[0]
    return {"bones": bones, "parent": parent, "root": root}


def _read_amc_frames(path: Path, wanted: set[int]) -> dict[int, dict[str, list[float]]]:
    """``{frame index (0-based): {bone: values as written}}`` for the wanted frame indices; the key
    ``":FORCE-ALL-JOINTS-BE-3DOF"`` is there (empty) in every frame when the header has it."""
    out: dict[int, dict[str, list[float]]] = {}
    k, force = -1, False
    for raw in path.read_text().splitlines():
        toks = raw.split()
        if toks and toks[0].upper() == ":FORCE-ALL-JOINTS-BE-3DOF":
            force = True
        if not toks or toks[0].startswith(("#", ":")):
            continue
        if len(toks) == 1 and toks[0].isdigit():
            k += 1
            if k in wanted:
                out[k] = {":FORCE-ALL-JOINTS-BE-3DOF": []} if force else {}
        elif k in out:
            out[k][toks[0]] = [float(t) for t in toks[1:]]
    return out


def longhand_fk(asf: dict, values: dict[str, list[float]]) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """``{bone: (start, end)}``: ``W_b = W_parent · C_b · M_b · C_b⁻¹``, ``end_b = start_b + W_b · L_b d̂_b``,
    with ``M_b = Rz · Ry · Rx`` of the AMC angles (degrees; the first values of a line are the bone's DOF
    in ``dof`` order, as mocapPlayer reads them; under ``:FORCE-ALL-JOINTS-BE-3DOF`` the rotations a
    bone with DOF lacks follow, in x, y, z order, as mocapPlayer's ``enableAllRotationalDOFs`` adds
    them) and the root at ``position + (tx, ty, tz)``."""
    force = ":FORCE-ALL-JOINTS-BE-3DOF" in values
    r = asf["root"]
    rv = dict(zip(r["order"], values.get("root", [0.0] * len(r["order"])), strict=False))
    C = _euler(r["axis"], dict(zip("xyz", r["orientation"], strict=True)))
    M = _euler("xyz", {a: rv.get("r" + a, 0.0) for a in "xyz"})
    p0 = np.array(r["position"]) + np.array([rv.get("t" + a, 0.0) for a in "xyz"])
    W = {"root": C @ M @ C.T}
    out = {"root": (p0, p0)}
    todo = [c for c, p in asf["parent"].items() if p.lower() == "root"]
    while todo:
        b = todo.pop()
        bone = asf["bones"][b]
        dof = bone["dof"] + ([a for a in ("rx", "ry", "rz") if a not in bone["dof"]] if force and bone["dof"] else [])
        ang = dict(zip(dof, values[b], strict=True)) if b in values else {}
        C = _euler(bone["axis_order"], dict(zip("xyz", bone["axis"], strict=True)))
        M = _euler("xyz", {a: ang.get("r" + a, 0.0) for a in "xyz"})
        Wp = W[next(k for k in W if k.lower() == asf["parent"][b].lower())]
        W[b] = Wp @ C @ M @ C.T
        d = np.array(bone["direction"])
        d = d / np.linalg.norm(d) if np.linalg.norm(d) > 0 else d
        start = out[next(k for k in out if k.lower() == asf["parent"][b].lower())][1]
        out[b] = (start, start + W[b] @ (bone["length"] * d))
        todo += [c for c, p in asf["parent"].items() if p == b]
    return out


# -- the tests ----------------------------------------------------------------------------------

def _load(amc: str) -> tuple[ikteach.Skeleton, ikteach.Motion, list[str]]:
    """The motion's skeleton (``motion.skeleton``: under :FORCE-ALL-JOINTS-BE-3DOF, the ASF's with
    the added DOF), the motion and the file warnings."""
    asf, _ = CORPUS[amc]
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        sk = ikteach.load_asf(data_path(asf))
        motion = ikteach.load_amc(data_path(amc), sk)
    return motion.skeleton, motion, [str(w.message) for w in rec if issubclass(w.category, ikteach.IKFileWarning)]


def _size(sk: ikteach.Skeleton) -> float:
    fk = ikteach.forward_kinematics(sk, None)
    lo, hi = fk.bounding_box()
    return float(np.max(hi - lo))


@pytest.mark.parametrize("amc", sorted(CORPUS))
def test_loads_with_exactly_the_expected_warnings(amc: str) -> None:
    asf, _ = CORPUS[amc]
    sk, motion, msgs = _load(amc)
    assert motion.n_frames >= 1 and np.isfinite(motion.frames).all()
    want = EXPECTED_WARNINGS.get(Path(asf).name, []) + EXPECTED_WARNINGS.get(Path(amc).name, [])
    assert len(msgs) == len(want), msgs
    for (line, phrase), msg in zip(want, msgs, strict=True):
        where = Path(asf).name if "units" in phrase else Path(amc).name
        assert where in msg and phrase in msg, msg
        if line is not None:
            assert f":{line}: " in msg, msg


@pytest.mark.parametrize("amc", sorted(CORPUS))
def test_fk_agrees_with_a_longhand_acclaim_fk_on_first_middle_last_frame(amc: str) -> None:
    asf_rel, _ = CORPUS[amc]
    sk, motion, _ = _load(amc)
    n = motion.n_frames
    picks = sorted({0, n // 2, n - 1})
    asf = _read_asf(data_path(asf_rel))
    frames = _read_amc_frames(data_path(amc), set(picks))
    fk = ikteach.forward_kinematics(sk, motion.frames[picks])
    size = _size(sk)
    worst = 0.0
    for j, k in enumerate(picks):
        ref = longhand_fk(asf, frames[k])
        for b, (start, end) in ref.items():
            i = sk.index(b)
            worst = max(worst, float(np.abs(fk.start[j, i] - start).max()), float(np.abs(fk.end[j, i] - end).max()))
    assert len(ref) == sk.n_bones
    assert worst <= 1e-12 * size, f"{amc}: max |Δ| = {worst:.3g} = {worst / size:.3g} × size {size:.4g}"


@pytest.mark.parametrize("amc", sorted(CORPUS))
def test_bone_lengths_hold_in_every_frame(amc: str) -> None:
    sk, motion, _ = _load(amc)
    fk = ikteach.forward_kinematics(sk, motion)
    lengths = np.linalg.norm(fk.end - fk.start, axis=-1)
    want = np.array([b.length for b in sk.bones])
    assert np.abs(lengths - want).max() <= 1e-9 * _size(sk)


@pytest.mark.parametrize("amc", sorted(CORPUS))
def test_save_then_load_gives_the_same_numbers(amc: str, tmp_path: Path) -> None:
    sk, motion, _ = _load(amc)
    ikteach.save_asf(tmp_path / "s.asf", sk, angle="rad")
    ikteach.save_amc(tmp_path / "m.amc", sk, motion, angle="rad")
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        sk2 = ikteach.load_asf(tmp_path / "s.asf")
        m2 = ikteach.load_amc(tmp_path / "m.amc", sk2)
    assert sk2.names == sk.names and sk2.dof_names == sk.dof_names
    for attr in ("offset", "vector", "C", "lower", "upper"):
        np.testing.assert_array_equal(getattr(sk2, attr), getattr(sk, attr), err_msg=attr)
    np.testing.assert_array_equal(m2.frames, motion.frames)
    np.testing.assert_array_equal(m2.frame_numbers, motion.frame_numbers)
    assert all("units length" in str(w.message) for w in rec)  # only PyAsfAmc's 'length m', written back as it was


@pytest.mark.parametrize("amc", sorted(CORPUS))
def test_asf_amc_to_bvh_and_back_keeps_every_joint_in_every_frame(amc: str, tmp_path: Path) -> None:
    sk, motion, _ = _load(amc)
    ikteach.save_bvh(tmp_path / "out.bvh", sk, motion)
    skb, mb = ikteach.load_bvh(tmp_path / "out.bvh")
    assert set(skb.names) == set(sk.names) and mb.n_frames == motion.n_frames
    fa, fb = ikteach.forward_kinematics(sk, motion), ikteach.forward_kinematics(skb, mb)
    idx = [skb.index(n) for n in sk.names]
    size = _size(sk)
    assert np.abs(fa.start - fb.start[:, idx]).max() <= 1e-9 * size
    assert np.abs(fa.end - fb.end[:, idx]).max() <= 1e-9 * size
