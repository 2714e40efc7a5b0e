"""Analytic Jacobian (∂e/∂θ_k = a_k × (e − p_i)) against central differences through
full FK, on every bone of every skeleton we have, DOF subsets, non-XYZ axis orders, root
translation, several effectors, and the zero columns of bones that do not move the end point."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import ASF_FILES, BVH_FILES, data_path

import ikteach as ik
from ikteach.kinematics.kernel import ChainKinematics


def rel_err(J: np.ndarray, Jn: np.ndarray) -> float:
    return float(np.max(np.abs(J - Jn)) / max(1.0, float(np.max(np.abs(Jn)))))


def random_theta(sk: ik.Skeleton, rng: np.random.Generator, spread: float = 0.8) -> np.ndarray:
    th = rng.uniform(-spread, spread, sk.n_dof)
    th[~sk.dof_is_rot] *= 10.0  # translations in length units
    return th


def check_all_bones(sk: ik.Skeleton, seed: int = 0, n_poses: int = 2) -> int:
    rng = np.random.default_rng(seed)
    checked = 0
    for _ in range(n_poses):
        th = random_theta(sk, rng)
        for end in sk.names[1:]:
            ch = ik.Chain(sk, start=sk.root, end=end, root_translation=True)
            J = ik.jacobian(sk, th, ch)
            Jn = ik.numerical_jacobian(sk, th, ch)
            assert J.shape == (3, ch.n_dof)
            assert rel_err(J, Jn) <= 1e-6, (end, rel_err(J, Jn))
            # the float fast path and the array path give the same numbers
            kin = ChainKinematics(ch, th)
            x1, J1 = kin.evaluate(th[ch.dof])
            x2, J2 = kin.point_jacobian(th[ch.dof])
            np.testing.assert_allclose(J2, J1, rtol=0, atol=1e-12 * max(1.0, np.abs(J1).max()))
            np.testing.assert_allclose(x2, x1, rtol=0, atol=1e-12 * max(1.0, np.abs(x1).max()))
            np.testing.assert_allclose(x2[0], ik.forward_kinematics(sk, th).end_of(end), atol=1e-9)
            checked += 1
    return checked


@pytest.mark.parametrize("rel", ASF_FILES)
def test_every_bone_of_every_asf(rel: str) -> None:
    sk = ik.load_asf(data_path(rel))
    subsets = {tuple(b.dof) for b in sk.bones}
    assert {("rx",), ("ry",), ("rx", "rz")} <= subsets  # the DOF subsets the issue names are covered
    assert check_all_bones(sk) == 2 * (sk.n_bones - 1)


def test_nycu_scaled_every_bone() -> None:
    sk = ik.load_asf(data_path("asf/nycu_skeleton.asf"), scale=0.4)
    check_all_bones(sk, seed=3, n_poses=1)


@pytest.mark.parametrize("rel", BVH_FILES)
def test_every_bone_of_the_bvh(rel: str) -> None:
    sk, _ = ik.load_bvh(data_path(rel))
    check_all_bones(sk, seed=1, n_poses=1)


def test_every_bone_of_the_bundled_skeleton() -> None:
    sk, motion = ik.load_default()
    check_all_bones(sk, seed=2)


def odd_skeleton() -> ik.Skeleton:
    """Axis orders other than XYZ, odd DOF subsets and orders, a BVH-style matrix order."""
    deg = np.radians
    bones = [
        ik.Bone("root", None, dof=("tx", "ty", "tz", "rz", "rx", "ry"), axis=tuple(deg([10, -20, 30])),
                axis_order="ZXY"),
        ik.Bone("a", "root", direction=(0, 1, 0), length=1.0, axis=tuple(deg([35, 12, -50])), axis_order="ZYX",
                dof=("rx", "rz")),
        ik.Bone("b", "a", direction=(0.6, 0.8, 0), length=0.7, axis=tuple(deg([-15, 60, 5])), axis_order="YZX",
                dof=("ry",), offset=(0.0, 1.0, 0.0)),
        ik.Bone("c", "b", direction=(0, 0, 1), length=0.5, axis=tuple(deg([80, 0, 25])), axis_order="XZY",
                dof=("rz", "ry", "rx"), offset=(0.42, 0.56, 0.0)),
        ik.Bone("d", "c", direction=(1, 0, 0), length=0.3, dof=("ry", "rx", "rz"), rotation_order=("ry", "rx", "rz"),
                offset=(0.0, 0.0, 0.5)),
        ik.Bone("side", "a", direction=(-1, 0, 0), length=0.4, axis=tuple(deg([5, 5, 5])), axis_order="YXZ",
                dof=("rx", "ry"), offset=(0.0, 1.0, 0.0)),
    ]
    return ik.Skeleton(bones, name="odd")


def test_non_xyz_axis_orders_and_dof_orders() -> None:
    sk = odd_skeleton()
    assert sk.bone("a").axis_order == "ZYX"
    assert check_all_bones(sk, seed=5, n_poses=5) == 5 * (sk.n_bones - 1)


def test_non_xyz_axis_order_from_an_asf_file(tmp_path) -> None:
    text = """:version 1.10
:name odd
:units
  mass 1.0
  length 1.0
  angle deg
:root
  order TX TY TZ RX RY RZ
  axis XYZ
  position 0 0 0
  orientation 0 0 0
:bonedata
  begin
    id 1
    name upper
    direction 0 1 0
    length 2
    axis 30 -40 20 ZYX
    dof rx rz
  end
  begin
    id 2
    name lower
    direction 1 0 0
    length 1.5
    axis -10 25 70 YXZ
    dof ry
  end
  begin
    id 3
    name tip
    direction 0 0 1
    length 0.5
    axis 45 45 0 XZY
    dof rx ry rz
  end
:hierarchy
  begin
    root upper
    upper lower
    lower tip
  end
"""
    p = tmp_path / "odd.asf"
    p.write_text(text)
    sk = ik.load_asf(p)
    assert sk.bone("upper").axis_order.upper() == "ZYX"
    check_all_bones(sk, seed=9, n_poses=4)


def test_root_translation_columns_are_the_world_axes() -> None:
    sk = odd_skeleton()
    rng = np.random.default_rng(4)
    th = random_theta(sk, rng)
    ch = ik.Chain(sk, start="root", end="d", root_translation=True)
    J = ik.jacobian(sk, th, ch)
    cols = [j for j, (b, d) in enumerate(ch.dof_names) if d.startswith("t")]
    assert [ch.dof_names[j][1] for j in cols] == ["tx", "ty", "tz"]
    np.testing.assert_allclose(J[:, cols], np.eye(3), atol=1e-15)
    without = ik.Chain(sk, start="root", end="d")
    assert without.n_dof == ch.n_dof - 3


def test_translation_columns_of_a_non_root_translation_dof() -> None:
    """A bone with translation DOF below a rotated parent: the held translation is honoured."""
    bones = [ik.Bone("root", None, dof=("rz",)),
             ik.Bone("slide", "root", direction=(1, 0, 0), length=1.0, dof=("tx", "ty", "rx")),
             ik.Bone("tip", "slide", direction=(0, 1, 0), length=0.5, dof=("rz",), offset=(1.0, 0.0, 0.0))]
    sk = ik.Skeleton(bones)
    th = np.array([0.7, 0.2, -0.3, 0.4, 0.9])
    # only the root's translation can join a chain (root_translation=True); others stay as posed
    ch = ik.Chain(sk, start="root", end="tip")
    assert ch.dof_names == [("root", "rz"), ("slide", "rx"), ("tip", "rz")]
    assert rel_err(ik.jacobian(sk, th, ch), ik.numerical_jacobian(sk, th, ch)) <= 1e-6


def test_several_effectors_stack_row_wise() -> None:
    sk = ik.load_asf(data_path("asf/nycu_skeleton.asf"), scale=0.4)
    rng = np.random.default_rng(7)
    th = random_theta(sk, rng, 0.5)
    ch = ik.Chain(sk, start="lowerback", end=["rfingers", "lfingers", "head"], pin=["ltoes"])
    assert ch.effectors == ["rfingers", "lfingers", "head", "ltoes"]
    J = ik.jacobian(sk, th, ch)
    assert J.shape == (12, ch.n_dof)
    Jn = ik.numerical_jacobian(sk, th, ch)
    assert rel_err(J, Jn) <= 1e-6
    # each block is that effector's own Jacobian, in the stacked chain's columns
    for l, eff in enumerate(ch.effectors):
        single = ik.Chain(sk, start=sk.root, end=eff, root_translation=False)
        Js = ik.jacobian(sk, th, single)
        for j, k in enumerate(ch.dof):
            if k in single.dof:
                np.testing.assert_allclose(J[3 * l:3 * l + 3, j], Js[:, list(single.dof).index(k)], atol=1e-12)
            else:
                assert not np.any(J[3 * l:3 * l + 3, j])
    # the pinned toe is not below lowerback: its block is all zero
    assert not np.any(J[9:12])
    x = ik.effector_points(sk, th, ch)
    np.testing.assert_allclose(ChainKinematics(ch, th).point_jacobian(th[ch.dof])[0], x, atol=1e-12)


def test_columns_of_non_ancestors_are_zero() -> None:
    sk = ik.load_asf(data_path("asf/nycu_skeleton.asf"), scale=0.4)
    th = random_theta(sk, np.random.default_rng(8), 0.5)
    ch = ik.Chain(sk, start="lfemur", end="rfingers")  # through the root: the left leg is on the path
    assert ch.bones[0] == "rfingers" and ch.bones[-1] == "lfemur" and "root" in ch.bones
    J = ik.jacobian(sk, th, ch)
    anc = set(sk.ancestors("rfingers"))
    for j, (bone, _) in enumerate(ch.dof_names):
        if bone in anc:
            assert np.linalg.norm(J[:, j]) > 0, bone
        else:
            assert not np.any(J[:, j]), bone
    assert {b for b, _ in ch.dof_names} >= {"lfemur", "root"}
    assert rel_err(J, ik.numerical_jacobian(sk, th, ch)) <= 1e-6


def test_jacobian_columns_are_axis_cross_lever_arm() -> None:
    """Column k is a_k × (e − p_i) with the Euler axes written out longhand
    (a_z = G e_z, a_y = G Rz e_y, a_x = G Rz Ry e_x)."""
    arm = ik.serial_chain([0.18, 0.30, 0.25, 0.08], dofs=[("rx", "ry", "rz")] * 4)
    ch = ik.Chain(arm, end="link4")
    th = np.random.default_rng(11).uniform(-np.pi, np.pi, 12)
    fk = ik.forward_kinematics(arm, th)
    e = fk.end_of("link4")
    J = ik.jacobian(arm, th, ch)
    W_p = np.eye(3)
    for i in range(4):
        ax, ay, az = th[3 * i:3 * i + 3]  # dof rx ry rz: M = Rz(γ) Ry(β) Rx(α)
        G = W_p  # C = I for serial_chain
        a_z = G @ [0, 0, 1]
        a_y = G @ ik.Rz(az) @ [0, 1, 0]
        a_x = G @ ik.Rz(az) @ ik.Ry(ay) @ [1, 0, 0]
        p = fk.start_of(f"link{i + 1}")
        np.testing.assert_allclose(J[:, 3 * i + 0], np.cross(a_x, e - p), atol=1e-12)
        np.testing.assert_allclose(J[:, 3 * i + 1], np.cross(a_y, e - p), atol=1e-12)
        np.testing.assert_allclose(J[:, 3 * i + 2], np.cross(a_z, e - p), atol=1e-12)
        W_p = fk.rotation_of(f"link{i + 1}")


def test_batched_evaluate_matches_single() -> None:
    sk, motion = ik.load_default()
    ch = ik.Chain(sk, start="rclavicle", end="rhand")
    th = motion.pose(0).theta
    kin = ChainKinematics(ch, th)
    Q = th[ch.dof] + np.random.default_rng(0).normal(0, 0.3, (6, ch.n_dof))
    X, JJ = kin.evaluate(Q)
    for k in range(6):
        x, J = kin.point_jacobian(Q[k])
        np.testing.assert_allclose(X[k], x, atol=1e-12)
        np.testing.assert_allclose(JJ[k], J, atol=1e-12)


def test_numerical_jacobian_step_and_shape() -> None:
    arm = ik.planar_arm((1.0, 1.0))
    ch = ik.Chain(arm, end="link2")
    th = np.array([0.3, 0.5])
    l1 = l2 = 1.0
    a, b = th
    J_true = np.array([[-l1 * np.sin(a) - l2 * np.sin(a + b), -l2 * np.sin(a + b)],
                       [l1 * np.cos(a) + l2 * np.cos(a + b), l2 * np.cos(a + b)],
                       [0.0, 0.0]])
    np.testing.assert_allclose(ik.numerical_jacobian(arm, th, ch), J_true, atol=1e-9)
    np.testing.assert_allclose(ik.jacobian(arm, th, ch), J_true, atol=1e-14)
    with pytest.raises(ValueError, match="DOF"):
        ik.jacobian(arm, np.zeros(5), ch)
