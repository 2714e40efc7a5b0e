"""The private fast kernel (``ikteach/kinematics/kernel.py``) pinned to the readable reference.

For every bone of every skeleton we have (the bundled humanoid, skeletons built in code with odd
axis frames, DOF subsets and translations, every ASF and BVH file in ``tests/data`` and those
of ``../shared/data`` that are not copies of them), several chains ending there (from the root
with the root's translation, from another branch through the root, with DOF switched off, with
several effectors and a pin), the
kernel's effector points and Jacobian (:meth:`ChainKinematics.evaluate`, ``evaluate_many``,
``point_rows``, ``point_jacobian``), its axes and pivots (``frames``, ``pivot``) and its
``theta`` (``full_theta``) equal :func:`ikteach.forward_kinematics` and :func:`ikteach.jacobian`
to ``1e-12`` of the skeleton's size (the summed lengths of its offsets and bones).
"""

from __future__ import annotations

import hashlib
import warnings
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np
import pytest
from conftest import DATA, SHARED

import ikteach as ik
from ikteach.kinematics.jacobian import world_axes
from ikteach.kinematics.kernel import ChainKinematics

REL_TOL = 1e-12


def _files() -> dict[str, Path]:
    """Every ASF and BVH file of ``tests/data``, then those of ``../shared/data`` that are not
    already there (same bytes), by a short id (``data:asf/07-walk.asf``, ``shared:…``)."""
    out: dict[str, Path] = {}
    seen: set[str] = set()
    for label, root in (("data", DATA), ("shared", SHARED)):
        if not root.is_dir():
            continue
        for p in sorted(p for p in root.rglob("*") if p.suffix.lower() in (".asf", ".bvh")):
            digest = hashlib.sha256(p.read_bytes()).hexdigest()
            if digest not in seen:
                seen.add(digest)
                out[f"{label}:{p.relative_to(root).as_posix()}"] = p
    return out


def odd_skeleton() -> ik.Skeleton:
    """Axis orders other than XYZ, odd DOF subsets and orders, a BVH-style matrix order, a
    translation DOF below the root, a bone without DOF and a zero-length bone."""
    deg = np.radians
    bones = [
        ik.Bone("root", None, dof=("tx", "ty", "tz", "rz", "rx", "ry"), axis=tuple(deg([10, -20, 30])),
                axis_order="ZXY", offset=(0.3, -0.2, 0.1)),
        ik.Bone("a", "root", direction=(0, 1, 0), length=1.0, axis=tuple(deg([35, 12, -50])), axis_order="ZYX",
                dof=("rx", "rz")),
        ik.Bone("slide", "a", direction=(0.6, 0.8, 0), length=0.7, axis=tuple(deg([-15, 60, 5])), axis_order="YZX",
                dof=("ty", "ry", "tx"), offset=(0.0, 1.0, 0.0)),
        ik.Bone("fixed", "slide", direction=(0, 0, 1), length=0.5, axis=tuple(deg([80, 0, 25])), axis_order="XZY",
                offset=(0.42, 0.56, 0.0)),
        ik.Bone("c", "fixed", direction=(1, 0, 0), length=0.3, dof=("ry", "rx", "rz"),
                rotation_order=("ry", "rx", "rz"), offset=(0.0, 0.0, 0.5)),
        ik.Bone("knob", "c", length=0.0, dof=("rz",), axis=tuple(deg([5, 5, 5])), offset=(0.3, 0.0, 0.0)),
        ik.Bone("side", "a", direction=(-1, 0, 0), length=0.4, axis=tuple(deg([5, 5, 5])), axis_order="YXZ",
                dof=("rx", "ry"), offset=(0.0, 1.0, 0.0)),
    ]
    return ik.Skeleton(bones, name="odd")


def _builders() -> dict[str, Callable[[], ik.Skeleton]]:
    return {
        "planar_arm": lambda: ik.planar_arm((1.0, 0.7, 0.4)),
        "serial_chain": lambda: ik.serial_chain(
            [0.18, 0.30, 0.25, 0.08], directions=[(1, 0, 0), (0, 1, 0), (0.6, 0.0, 0.8), (0, 0, 1)],
            dofs=[("rx", "ry", "rz"), ("ry",), ("rx", "rz"), ("rz", "ry", "rx")]),
        "odd": odd_skeleton,
        "bundled humanoid": lambda: ik.load_default()[0],
    }


def _load(path: Path) -> ik.Skeleton:
    try:
        with warnings.catch_warnings():  # what the readers warn about is their tests' business
            warnings.simplefilter("ignore", ik.IKFileWarning)
            return ik.load_asf(path) if path.suffix.lower() == ".asf" else ik.load_bvh(path)[0]
    except ik.IKFileError as exc:  # the readers' own tests cover the files they reject
        pytest.skip(f"the reader rejects {path.name}: {exc}")


CASES: dict[str, Callable[[], ik.Skeleton]] = {
    **_builders(), **{name: (lambda p=p: _load(p)) for name, p in _files().items()}}  # type: ignore[misc]


def size(sk: ik.Skeleton) -> float:
    return float(np.linalg.norm(sk.offset, axis=1).sum() + np.linalg.norm(sk.vector, axis=1).sum())


def random_theta(sk: ik.Skeleton, rng: np.random.Generator) -> np.ndarray:
    th = rng.uniform(-np.pi, np.pi, sk.n_dof)
    th[~sk.dof_is_rot] *= size(sk) / 10  # translations in length units
    return th


def chains(sk: ik.Skeleton, end: str, rng: np.random.Generator) -> Iterator[ik.Chain]:
    """Chains ending at ``end``: root → end with the root translation; from a bone on another
    branch (through the root); with every other DOF switched off; two ends and a pin."""
    def make(**kw: object) -> ik.Chain | None:
        try:
            return ik.Chain(sk, **kw)  # type: ignore[arg-type]
        except ik.ChainError:  # no DOF to move (a fixed root, a bone without DOF)
            return None

    anc = set(sk.ancestors(end))
    others = [b for b in sk.names if b not in anc]
    full = make(start=sk.root, end=end, root_translation=True)
    candidates = [full, make(start=str(rng.choice(others)), end=end) if others else None]
    if full is not None and full.n_dof > 1:
        candidates.append(make(start=sk.root, end=end, root_translation=True, exclude=full.dof_names[::2]))
    if others:
        second, pin = (str(b) for b in rng.choice(others, 2)) if len(others) > 1 else (others[0], others[0])
        candidates.append(make(start=sk.root, end=[end, second], pin=[pin], root_translation=True))
    yield from (c for c in candidates if c is not None)


def close(got: object, want: np.ndarray, tol: float, what: str) -> None:
    got = np.asarray(got, dtype=float)
    assert got.shape == want.shape, (what, got.shape, want.shape)
    err = float(np.abs(got - want).max(initial=0.0))
    assert err <= tol, f"{what}: kernel and reference differ by {err:.2e} (tolerance {tol:.1e})"


def effector_ends(sk: ik.Skeleton, fk: ik.FKResult, chain: ik.Chain) -> np.ndarray:
    return np.stack([fk.end_of(e) for e in chain.effectors], axis=-2)


def check_chain(sk: ik.Skeleton, chain: ik.Chain, rng: np.random.Generator, batch: bool = True) -> None:
    tol = REL_TOL * max(size(sk), 1.0)
    theta = random_theta(sk, rng)
    q = random_theta(sk, rng)[chain.dof]
    full = theta.copy()
    full[chain.dof] = q
    fk = ik.forward_kinematics(sk, np.stack([full, theta]))  # the reference at q, and at the base pose
    fk_q = ik.FKResult(sk, fk.start[0], fk.end[0], fk.rotation[0])
    x_ref = effector_ends(sk, fk_q, chain)
    J_ref = ik.jacobian(sk, full, chain)
    kin = ChainKinematics(chain, theta)
    close(kin.full_theta(q), full, 0.0, "full_theta")
    for name, (x, J) in {"evaluate": kin.evaluate(q), "point_jacobian": kin.point_jacobian(q)}.items():
        close(x, x_ref, tol, f"{name} x")
        close(J, J_ref, tol, f"{name} J")
    x_rows, rows = kin.point_rows(q.tolist())
    close(x_rows, x_ref.reshape(-1), tol, "point_rows x")
    close(rows, J_ref, tol, "point_rows J")
    assert kin.point_rows(q.tolist(), jac=False)[1] is None and kin.evaluate(q, jac=False)[1] is None
    if batch:
        check_batch(sk, chain, kin, theta, rng, tol)
    check_frames(sk, chain, kin, fk_q, full, q, tol)
    for b in {a for e in chain.effectors for a in sk.ancestors(e)}:
        close(kin.pivot(b), fk.start[1, sk.index(b)], tol, f"pivot({b})")


def check_batch(sk: ik.Skeleton, chain: ik.Chain, kin: ChainKinematics, theta: np.ndarray,
                rng: np.random.Generator, tol: float) -> None:
    Q = np.stack([random_theta(sk, rng)[chain.dof] for _ in range(2)])
    fulls = np.repeat(theta[None], 2, axis=0)
    fulls[:, chain.dof] = Q
    x_ref = effector_ends(sk, ik.forward_kinematics(sk, fulls), chain)
    J_ref = np.stack([ik.jacobian(sk, f, chain) for f in fulls])
    x, J = kin.evaluate_many(Q)
    close(x, x_ref, tol, "evaluate_many x")
    close(J, J_ref, tol, "evaluate_many J")
    x3, J3 = kin.evaluate(Q.reshape(2, 1, chain.n_dof))  # any batch shape
    close(x3, x_ref[:, None], tol, "evaluate (2, 1) x")
    close(J3, J_ref[:, None], tol, "evaluate (2, 1) J")


def check_frames(sk: ik.Skeleton, chain: ik.Chain, kin: ChainKinematics, fk: ik.FKResult, full: np.ndarray,
                 q: np.ndarray, tol: float) -> None:
    """The axes ``a_k`` and pivots of :meth:`frames` (what CCD uses) are the reference's, for
    exactly the chain DOF of bones that move an effector, and ``drives_of`` names those effectors."""
    xs, axes, taxes, P = kin.frames(q)
    close(xs, effector_ends(sk, fk, chain), tol, "frames x")
    drives = {i: {l for l, e in enumerate(chain.effectors) if sk.names[i] in sk.ancestors(e)}
              for i in range(sk.n_bones)}
    moving = [j for j, k in enumerate(chain.dof) if drives[int(sk.dof_bone[k])]]
    assert {c for c, *_ in axes} == {j for j in moving if sk.dof_is_rot[chain.dof[j]]}
    assert {c for c, *_ in taxes} == {j for j in moving if not sk.dof_is_rot[chain.dof[j]]}
    ref_axes: dict[int, dict[int, np.ndarray]] = {}
    for col, step, a, p in [*axes, *((c, s, a, None) for c, s, a in taxes)]:
        k = int(chain.dof[col])
        i = int(sk.dof_bone[k])
        if i not in ref_axes:
            ref_axes[i] = world_axes(sk, fk, full, i)
        close(a, ref_axes[i][k], tol, f"axis of {sk.dof_names[k]}")
        close(P[step], fk.start[i], tol, f"pivot of {sk.names[i]}")
        if p is not None:
            close(p, fk.start[i], tol, f"pivot of {sk.dof_names[k]}")
        assert kin.drives_of[step] == drives[i]


def seed_of(name: str) -> int:
    """A fixed seed per case (``hash(str)`` changes from one Python process to the next)."""
    return int.from_bytes(hashlib.sha256(name.encode()).digest()[:4], "little")


def test_seeds_are_fixed() -> None:
    assert seed_of("planar_arm") == seed_of("planar_arm") == 0x33f2f106


@pytest.mark.parametrize("name", list(CASES))
def test_kernel_equals_the_reference_on_every_bone(name: str) -> None:
    sk = CASES[name]()
    rng = np.random.default_rng(seed_of(name))
    checked = 0
    for end in sk.names:
        for n, chain in enumerate(chains(sk, end, rng)):
            check_chain(sk, chain, rng, batch=n == 0)  # evaluate() of one q runs evaluate_many too
            checked += 1
    assert checked >= sk.n_bones - 1  # at least one chain ends at every bone but a fixed root


def test_skeletons_of_every_kind_are_pinned() -> None:
    """The list above really holds BVH skeletons, ASF skeletons with axis frames and a skeleton
    with translation DOF below the root, when the data folders are there."""
    names = list(CASES)
    assert {"planar_arm", "serial_chain", "odd", "bundled humanoid"} <= set(names)
    if DATA.is_dir():
        assert any(n.endswith(".bvh") for n in names) and any(n.endswith(".asf") for n in names)
    odd = odd_skeleton()
    assert not odd.dof_is_rot[odd.dof_index("slide", "ty")]


def test_for_pose_reuses_the_kernel_while_the_other_dof_stay() -> None:
    sk = odd_skeleton()
    ch = ik.Chain(sk, start="root", end="c")
    theta = random_theta(sk, np.random.default_rng(1))
    kin = ChainKinematics.for_pose(ch, theta)
    moved_in_chain = theta.copy()
    moved_in_chain[ch.dof] += 0.3
    assert ChainKinematics.for_pose(ch, moved_in_chain) is kin  # chain DOF come in as q
    outside = np.setdiff1d(np.arange(sk.n_dof), ch.dof)
    moved_outside = theta.copy()
    moved_outside[outside[0]] += 0.3
    other = ChainKinematics.for_pose(ch, moved_outside)
    assert other is not kin
    q = theta[ch.dof]
    close(other.point_jacobian(q)[0], ik.effector_points(sk, other.full_theta(q), ch), 1e-12 * size(sk), "x")
