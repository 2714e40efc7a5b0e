"""Chains: the tree path as the course builds it, DOF switched off, root translation, pins, reach."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import data_path

import ikteach as ik


@pytest.fixture(scope="module")
def sk():
    return ik.load_asf(data_path("asf/nycu_skeleton.asf"), scale=0.4)


def test_course_chain(sk) -> None:
    ch = ik.Chain(sk, start="lowerback", end="rfingers")
    assert ch.bones == ["rfingers", "rhand", "rwrist", "rradius", "rhumerus", "rclavicle", "thorax", "upperback",
                        "lowerback"]
    assert ch.n_dof == 19 and len(ch.dof_names) == 19
    # each bone contributes exactly its own DOF (the course: no column for a DOF the bone lacks)
    for b in ch.bones:
        assert [d for bb, d in ch.dof_names if bb == b] == list(sk.bone(b).dof)
    assert ch.first_pivot == "lowerback" and ch.effectors == ["rfingers"]
    assert "9 bones, 19 DOF" in repr(ch)


def test_tree_path_through_the_root(sk) -> None:
    assert ik.tree_path(sk, "lfemur", "rfingers")[-4:] == ["lowerback", "root", "lhipjoint", "lfemur"]
    assert ik.tree_path(sk, "rfingers", "rfingers") == ["rfingers"]
    assert ik.tree_path(sk, "root", "rhand")[-1] == "root"
    ch = ik.Chain(sk, start="lfemur", end="rfingers")
    assert "lfemur" in ch.bones and ch.first_pivot == "root"


def test_exclude_and_root_translation(sk) -> None:
    full = ik.Chain(sk, start="lowerback", end="rfingers")
    ch = ik.Chain(sk, start="lowerback", end="rfingers", exclude=[("rhumerus", "ry"), "rwrist"])
    assert ("rhumerus", "ry") not in ch.dof_names and not any(b == "rwrist" for b, _ in ch.dof_names)
    assert ch.n_dof == full.n_dof - 2
    rt = ik.Chain(sk, start="lowerback", end="rfingers", root_translation=True)
    assert [d for b, d in rt.dof_names if b == "root"] == ["tx", "ty", "tz"]
    with pytest.raises(ik.IKTeachError, match="no DOF"):
        ik.Chain(sk, start="rfingers", end="rfingers", exclude=["rfingers"])


def test_bad_names_list_the_valid_ones(sk) -> None:
    for kw in ({"start": "lowerbak", "end": "rfingers"}, {"start": "lowerback", "end": "rfinger"},
               {"start": "lowerback", "end": "rfingers", "pin": ["ltoe"]},
               {"start": "lowerback", "end": "rfingers", "exclude": ["nobone"]}):
        with pytest.raises(ik.BoneNameError, match="valid bones: root"):
            ik.Chain(sk, **kw)
    with pytest.raises(ik.IKTeachError, match="end bone"):
        ik.Chain(sk, start="lowerback")


def test_pins_and_several_ends(sk) -> None:
    ch = ik.Chain(sk, start="lowerback", end=["rfingers", "lfingers"], pin=["head", "rfingers"])
    assert ch.effectors == ["rfingers", "lfingers", "head"] and ch.n_effectors == 3
    assert ch.pinned == ["head", "rfingers"]


def test_reach_bounds_the_distance(sk) -> None:
    ch = ik.Chain(sk, start="lowerback", end="rfingers")
    rng = np.random.default_rng(0)
    for _ in range(50):
        th = rng.uniform(-np.pi, np.pi, sk.n_dof)
        fk = ik.forward_kinematics(sk, th)
        assert np.linalg.norm(fk.end_of("rfingers") - fk.start_of(ch.first_pivot)) <= ch.reach + 1e-9
    arm = ik.serial_chain([0.18, 0.30, 0.25, 0.08], dofs=[("rx", "ry", "rz")] * 4)
    assert ik.Chain(arm, end="link4").reach == pytest.approx(0.81)
    np.testing.assert_array_equal(ik.Chain(arm, end="link4").lower, np.full(12, -np.inf))


def test_a_chain_through_the_root_solves_with_every_method() -> None:
    """Path bones below the root on the start's branch move no effector: the solvers leave them
    alone (zero Jacobian columns; CCD skips them) and still reach the target."""
    sk, motion = ik.load_default()
    ch = ik.Chain(sk, start="lfemur", end="rhand")
    pose = motion.pose(0)
    anc = set(sk.ancestors("rhand"))
    off = [j for j, (b, _) in enumerate(ch.dof_names) if b not in anc]
    assert off, "the chain has DOF on the start's branch"
    target = ik.effector_points(sk, pose, ch)[0] + 0.05
    for method in ("ccd", "dls", "pinv"):
        r = ik.solve(sk, pose, target, chain=ch, method=method, max_iter=200)
        assert r.success, (method, r)
        np.testing.assert_array_equal(r.pose.theta[ch.dof[off]], pose.theta[ch.dof[off]])
