"""FABRIK, forward and backward reaching IK (Aristidou & Lasenby 2011): a step without a Jacobian.

FABRIK moves *joint positions*, not angles: it keeps every bone's length and slides the joints
along lines, first from the effectors back to the base, then from the base out again. The
skeleton's pose is angles, so each iteration here is the reaching pass on the positions the pose
gives, then each bone's rotation recovered from the reached positions, within that bone's own DOF.

**The joints.** A *node* is the pivot (start) ``p`` of a bone that has a chain DOF, or an effector
point ``x_l``. A node's *parent* is the pivot of the nearest bone above it that has a chain DOF
(for an effector point: that bone may be its own bone). Bones without chain DOF in between are
rigid in their parent's frame, so the distance ``L_n = |p_n − p_parent(n)|`` is a constant of the
chain (measured once, at the start pose; ``L_n = 0`` where joints coincide). A node without a
parent is a *base*. The nodes are ordered parents first (pivots by their place in the skeleton,
then the effector points in the chain's order), so every effector point is a leaf. Several
effectors make the nodes a tree; FABRIK's multi-end rule puts a joint where branches meet at the
centroid of what each branch asks for (Aristidou & Lasenby 2011, §4.2).

**One iteration**, from the current pose ``q`` (positions ``p_n`` by forward kinematics):

1. *forward reaching*, nodes from the last to the first: an effector point goes to its target,
   ``p'_l = t_l``; a pivot goes, for each child ``c``, to the point at distance ``L_c`` from
   ``p'_c`` on the line towards its present position, and takes the mean over its children::

       p'_n = mean_c ( p'_c + L_c · (p_n − p'_c) / |p_n − p'_c| )

2. *backward reaching*, nodes from the first to the last: a base returns to where it is,
   ``p''_n = p_n`` (with root translation the root base stays at ``p'_n``: it may move); every
   other node goes to the point at distance ``L_n`` from its parent's new place on the line
   towards its forward place::

       p''_n = p''_parent + L_n · (p'_n − p''_parent) / |p'_n − p''_parent|

   (when the two points coincide the direction is the bone's present one, ``p_n − p_parent``).
   For a single chain and a target beyond reach, these two passes converge on the chain
   stretched along the line from its base to the target (the paper's unreachable case).

3. *rotation recovery*, bones from the root outwards, and within a bone its translation DOF
   first, then its rotation DOF in the order they multiply (the order of the kernel's axes): each
   DOF is set exactly to the value that brings the nodes below the bone (its subtree: the child
   nodes, theirs, …, down to the effector points), at their present positions ``x_k`` (forward
   kinematics with every DOF set so far), closest to their reached places ``p''_k``. For a
   rotation about the world axis ``a`` through the bone's pivot ``p`` that is the CCD angle
   (the formula of :func:`ikteach.ik.ccd.rotation_delta`)::

       δ = atan2(Σ_k a·(r_x × r_t), Σ_k r_x⊥·r_t⊥),   r_x = x_k − p,  r_t = p''_k − p

   the exact minimiser of ``Σ_k |x_k − p''_k|²`` over turns about ``a`` alone (``⊥``: the part
   perpendicular to ``a``); for a translation DOF the move ``(p''_n − p_n)·a`` of the bone's own
   pivot. With joint limits each DOF is clipped as it is set (as in CCD). So a 1-DOF bone turns
   about its axis only, and a 2- or 3-DOF bone by one exact coordinate step per DOF within its
   own DOF: a coordinate-descent projection, onto the bone's axes, of the rotation that carries
   the old positions below it onto the reached ones (the least-squares optimum for a 1-DOF bone,
   a first sweep towards it for 2 or 3 DOF). The whole subtree, not only the child node, is
   aligned because a DOF whose axis runs along its bone (a twist) cannot move its own child, and
   only the nodes beyond choose the plane of a hinge (an elbow) below it: aligning the child nodes
   alone left both unused, and that variant stalled on 30 of 30 random reachable targets of the
   bundled humanoid's arm, where this one converged on all 30. Nodes at the pivot itself (``L =
   0``) contribute nothing; a bone with nothing to align is left as it is, and a chain DOF that
   moves no effector (a bone off the effectors' paths) is not touched.

The reached positions are a means, not the result: the pose's error is measured by forward
kinematics on the recovered angles, so the solve loop's stop rules (converged, unreachable,
limits, stalled, …) judge FABRIK exactly as they judge the Jacobian methods.

**Cost** per iteration: the two passes are ``O(nodes)`` vector operations; the recovery evaluates
the chain's forward kinematics once per chain DOF (``n_dof`` FK in all, as a CCD sweep), which
dominates, plus ``O(nodes below)`` products per DOF for its angle. No matrix is built or
inverted. Everything is plain, deterministic float arithmetic in a fixed order (no random
numbers, no dictionary order). Lengths in skeleton units, angles in radians.

Reference: A. Aristidou and J. Lasenby, *FABRIK: A fast, iterative solver for the Inverse
Kinematics problem*, Graphical Models 73(5), 243–260 (2011), Algorithm 1 and §4.2.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..kinematics.kernel import ChainKinematics, RotAxis, TransAxis, Vec3
from .ccd import NOISE
from .problem import IKProblem

Array = NDArray[np.float64]
Frames = tuple[list[Vec3], list[RotAxis], list[TransAxis], list[Vec3]]


@dataclass(frozen=True)
class FabrikTree:
    """The joints FABRIK moves (see the module's text), parents before children.

    ``step[n]`` the kernel step of node ``n``'s bone (a pivot node) or ``-1`` (an effector point),
    ``effector[n]`` the effector index of an effector point or ``-1``, ``parent[n]`` the parent
    node or ``-1`` (a base), ``length[n]`` ``L_n`` (skeleton units; 0 for a base), ``children[n]``
    the child nodes, ``below[n]`` every node under ``n`` (in node order), ``free[n]`` whether a
    base may move (its bone translates), ``dofs[n]`` the chain columns of a pivot node's bone in
    the order they are recovered, each with ``True`` for a rotation and ``False`` for a
    translation."""

    step: tuple[int, ...]
    effector: tuple[int, ...]
    parent: tuple[int, ...]
    length: tuple[float, ...]
    children: tuple[tuple[int, ...], ...]
    below: tuple[tuple[int, ...], ...]
    free: tuple[bool, ...]
    dofs: tuple[tuple[tuple[int, bool], ...], ...]


def _dof_columns(frames: Frames) -> dict[int, list[tuple[int, bool]]]:
    """Step → its chain columns: translations first, then rotations in the order they multiply."""
    _, axes, taxes, _ = frames
    cols: dict[int, list[tuple[int, bool]]] = {}
    for c, s, _a in taxes:
        cols.setdefault(s, []).append((c, False))
    for c, s, _a, _p in axes:
        cols.setdefault(s, []).append((c, True))
    return cols


def _above(kin: ChainKinematics, s: int, moving: dict[int, list[tuple[int, bool]]]) -> int:
    """The nearest step at or above step ``s`` whose bone has a chain DOF (``-1``: none)."""
    while s >= 0 and s not in moving:
        s = kin.parent_step[s]
    return s


def _pivot_steps(kin: ChainKinematics, owner: Sequence[int], moving: dict[int, list[tuple[int, bool]]]
                 ) -> list[int]:
    """The steps of the DOF bones at or above the effectors' bones ``owner``, in order."""
    pivots: set[int] = set()
    for s in owner:
        while s >= 0:  # the DOF bones above an effector, up to its base
            pivots.add(s)
            s = _above(kin, kin.parent_step[s], moving)
    return sorted(pivots)


def _nodes(kin: ChainKinematics, moving: dict[int, list[tuple[int, bool]]]
           ) -> tuple[list[int], list[int], list[int]]:
    """``(steps, effectors, parent)``: the pivot nodes' steps, the effector points' indices (an
    effector that no chain DOF moves is left out) and every node's parent node (``-1``: a base)."""
    owner = [_above(kin, s, moving) for s in kin.effector_steps]  # each effector point's parent bone
    steps = _pivot_steps(kin, owner, moving)
    node_of = {s: n for n, s in enumerate(steps)}
    effs = [l for l, s in enumerate(owner) if s >= 0]
    parent = [node_of.get(_above(kin, kin.parent_step[s], moving), -1) for s in steps]
    return steps, effs, parent + [node_of[owner[l]] for l in effs]


def fabrik_tree(kin: ChainKinematics, q0: Sequence[float]) -> FabrikTree:
    """The nodes of the chain of ``kin`` and their constant distances, measured at the pose ``q0``."""
    frames = kin.frames(q0)
    xs, _, _, P = frames
    moving = _dof_columns(frames)
    steps, effs, parent = _nodes(kin, moving)
    n_eff = len(effs)
    where = [P[s] for s in steps] + [xs[l] for l in effs]
    length = tuple(0.0 if p < 0 else _distance(where[n], where[p]) for n, p in enumerate(parent))
    children = tuple(tuple(c for c, p in enumerate(parent) if p == n) for n in range(len(parent)))
    free = tuple(parent[n] < 0 and any(not rot for _, rot in moving[s]) for n, s in enumerate(steps))
    return FabrikTree(tuple(steps) + (-1,) * n_eff, (-1,) * len(steps) + tuple(effs), tuple(parent), length,
                      children, _below(parent), free + (False,) * n_eff,
                      tuple(tuple(moving[s]) for s in steps) + ((),) * n_eff)


def _below(parent: Sequence[int]) -> tuple[tuple[int, ...], ...]:
    """Per node, every node under it (its descendants), in node order."""
    under: list[list[int]] = [[] for _ in parent]
    for k in range(len(parent)):
        n = parent[k]
        while n >= 0:
            under[n].append(k)
            n = parent[n]
    return tuple(tuple(u) for u in under)


def _norm(d0: float, d1: float, d2: float) -> float:
    """``√(d0² + d1² + d2²)`` written out (one correctly rounded square root, the same in ik.js)."""
    return math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)


def turn_angle(a: Vec3, p: Vec3, pairs: Sequence[tuple[Vec3, Vec3]]) -> float:
    """``δ = atan2(Σ a·(r_x × r_t), Σ r_x⊥·r_t⊥)`` with ``r_x = x − p``, ``r_t = t − p`` over the
    pairs ``(x, t)``: the turn about the unit axis ``a`` through ``p`` that minimises
    ``Σ |x − t|²`` (:func:`ikteach.ik.ccd.rotation_delta` on plain floats). 0 when the sums are
    round-off, ``hypot(num, den) ≤ NOISE · Σ |r_x| |r_t|`` (CCD's :data:`~ikteach.ik.ccd.NOISE`):
    every pair lies on the axis (a twist with nothing off its bone to turn), where ``atan2`` of
    noise would be an arbitrary angle."""
    a0, a1, a2 = a
    num = den = size = 0.0
    for x, t in pairs:
        r0, r1, r2 = x[0] - p[0], x[1] - p[1], x[2] - p[2]
        s0, s1, s2 = t[0] - p[0], t[1] - p[1], t[2] - p[2]
        num += a0 * (r1 * s2 - r2 * s1) + a1 * (r2 * s0 - r0 * s2) + a2 * (r0 * s1 - r1 * s0)
        den += (r0 * s0 + r1 * s1 + r2 * s2) - (a0 * r0 + a1 * r1 + a2 * r2) * (a0 * s0 + a1 * s1 + a2 * s2)
        size += _norm(r0, r1, r2) * _norm(s0, s1, s2)
    if math.hypot(num, den) <= NOISE * size:
        return 0.0
    return math.atan2(num, den)


def positions(tree: FabrikTree, frames: Frames) -> list[Vec3]:
    """Every node's present position: a pivot's ``P[step]``, an effector point's ``xs[l]``."""
    xs, _, _, P = frames
    return [P[s] if s >= 0 else xs[l] for s, l in zip(tree.step, tree.effector, strict=True)]


def _toward(a: Vec3, b: Vec3, L: float, fallback: Vec3) -> Vec3:
    """The point at distance ``L`` from ``a`` towards ``b`` (along ``fallback``, a unit vector or
    zero, when ``b = a``)."""
    d0, d1, d2 = b[0] - a[0], b[1] - a[1], b[2] - a[2]
    r = _norm(d0, d1, d2)
    if r > 0.0:
        d0, d1, d2 = d0 / r, d1 / r, d2 / r
    else:
        d0, d1, d2 = fallback
    return a[0] + L * d0, a[1] + L * d1, a[2] + L * d2


def _distance(a: Vec3, b: Vec3) -> float:
    """``|b − a|`` (by :func:`_norm`)."""
    return _norm(b[0] - a[0], b[1] - a[1], b[2] - a[2])


def _unit(a: Vec3, b: Vec3) -> Vec3:
    """``(b − a) / |b − a|``, or zero when ``b = a``."""
    d0, d1, d2 = b[0] - a[0], b[1] - a[1], b[2] - a[2]
    r = _norm(d0, d1, d2)
    if r > 0.0:
        return d0 / r, d1 / r, d2 / r
    return 0.0, 0.0, 0.0


def forward_reach(tree: FabrikTree, p: Sequence[Vec3], target: Array) -> list[Vec3]:
    """Step 1: the effector points on their targets, each pivot at the mean over its children of
    ``p'_c + L_c (p_n − p'_c)/|p_n − p'_c|`` (nodes last to first)."""
    new: list[Vec3] = list(p)
    for n in reversed(range(len(tree.parent))):
        if tree.effector[n] >= 0:
            t = target[tree.effector[n]]
            new[n] = (float(t[0]), float(t[1]), float(t[2]))
            continue
        sx = sy = sz = 0.0
        for c in tree.children[n]:
            x = _toward(new[c], p[n], tree.length[c], _unit(p[c], p[n]))
            sx, sy, sz = sx + x[0], sy + x[1], sz + x[2]
        k = len(tree.children[n])
        new[n] = (sx / k, sy / k, sz / k)
    return new


def backward_reach(tree: FabrikTree, p: Sequence[Vec3], fwd: Sequence[Vec3]) -> list[Vec3]:
    """Step 2: each base back at ``p_n`` (a free base at ``p'_n``), every other node at distance
    ``L_n`` from its parent's new place towards its forward place (nodes first to last)."""
    out: list[Vec3] = list(p)
    for n, par in enumerate(tree.parent):
        if par < 0:
            out[n] = fwd[n] if tree.free[n] else p[n]
        else:
            out[n] = _toward(out[par], fwd[n], tree.length[n], _unit(p[par], p[n]))
    return out


def recover(kin: ChainKinematics, tree: FabrikTree, q: list[float], frames: Frames, reached: Sequence[Vec3],
            lower: Sequence[float], upper: Sequence[float], limits: bool) -> list[float]:
    """Step 3: each DOF, bone after bone from the root, set to bring the nodes below the bone (its
    own pivot, for a translation) closest to their reached places; clipped when ``limits``."""
    stale = False  # whether q changed since ``frames`` was computed
    for n, cols in enumerate(tree.dofs):
        for c, rot in cols:
            if stale:
                frames = kin.frames(q)
            now = positions(tree, frames)
            _, axes, taxes, P = frames
            if rot:
                a = next(ax for cc, _s, ax, _p in axes if cc == c)
                q[c] += turn_angle(a, P[tree.step[n]], [(now[k], reached[k]) for k in tree.below[n]])
            else:
                a = next(ax for cc, _s, ax in taxes if cc == c)
                x, t = now[n], reached[n]
                q[c] += (t[0] - x[0]) * a[0] + (t[1] - x[1]) * a[1] + (t[2] - x[2]) * a[2]
            if limits:
                q[c] = min(max(q[c], lower[c]), upper[c])
            stale = True
    return q


def fabrik_iteration(kin: ChainKinematics, tree: FabrikTree, q: Sequence[float], target: Array,
                     lower: Sequence[float], upper: Sequence[float], limits: bool) -> list[float]:
    """One FABRIK iteration from the chain DOF ``q`` towards ``target`` ``(n_eff, 3)``: forward
    reaching, backward reaching, rotation recovery (the module's steps 1–3); the new ``q``."""
    q_new = list(map(float, q))
    frames = kin.frames(q_new)
    p = positions(tree, frames)
    reached = backward_reach(tree, p, forward_reach(tree, p, target))
    return recover(kin, tree, q_new, frames, reached, lower, upper, limits)


class FABRIKStep:
    """One FABRIK iteration (:func:`fabrik_iteration`) per solve iteration: the step of
    ``method="fabrik"`` (no Jacobian; ``step``, the clamps and the line search do not apply). The
    tree of joints and their distances is built once, at the problem's start pose."""

    name = "fabrik"
    needs_jacobian = False

    def __init__(self, problem: IKProblem) -> None:
        self.problem = problem
        self.tree = fabrik_tree(problem.kinematics, problem.q0.tolist())
        self.lo: list[float] = problem.chain.lower.tolist()
        self.hi: list[float] = problem.chain.upper.tolist()

    def __call__(self, q: list[float], e: list[float], err: float, J: list[list[float]] | None
                 ) -> tuple[list[float], float, float]:
        p = self.problem
        q_new = fabrik_iteration(p.kinematics, self.tree, q, p.target, self.lo, self.hi, p.limits)
        return q_new, math.dist(q_new, q), 1.0
