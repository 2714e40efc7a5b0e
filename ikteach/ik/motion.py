"""IK on a motion clip: a reach blended in and out over a stretch of frames; limb ends of any skeleton.

For frames ``f`` of a clip with the effector at ``x_f`` (original motion) and a wanted target
``g_f``, the reach weight ``w_f`` (:func:`blend_weights`) rises smoothly from 0 to 1, holds, and
falls back to 0. Each frame's IK target is the blend

    t_f = x_f + w_f · (g_f − x_f),

so the hand leaves its recorded path, reaches the target while ``w_f = 1``, and returns to the
recorded motion; frames with ``w_f = 0`` are left untouched. Each frame is solved from its own
recorded pose plus the previous frame's correction (warm start), which keeps the edited motion
smooth. The smooth step is ``s(u) = 3u² − 2u³`` (zero slope at both ends).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import ParameterError, TargetError
from ..kinematics.chain import Chain
from ..kinematics.fk import forward_kinematics
from ..model.skeleton import Motion, Pose, Skeleton, theta_of
from .registry import DEFAULT_METHOD, takes
from .result import IKResult
from .solve import solve

Array = NDArray[np.float64]

__all__ = ["MotionIKResult", "blend_weights", "extremities", "hold_motion", "pick_bone", "reach_in_motion",
           "smoothstep"]


def smoothstep(u: ArrayLike) -> Array:
    """``s(u) = 3u² − 2u³`` on ``[0, 1]`` (clipped outside): 0 → 1 with zero slope at both ends."""
    v: Array = np.clip(np.asarray(u, dtype=float), 0.0, 1.0)
    return v * v * (3.0 - 2.0 * v)


def blend_weights(n_frames: int, start: int, stop: int, ramp: int) -> Array:
    """Reach weights ``w`` ``(n_frames,)``: 0 before ``start`` and from ``stop`` on, rising over
    ``ramp`` frames after ``start`` (``w[start] = 0``, ``w[start + ramp] = 1``), 1 in between, and
    falling over the ``ramp`` frames before ``stop`` (``w[stop − ramp] = 1``, ``w[stop] = 0``).
    Needs ``0 ≤ start``, ``start + 2·ramp ≤ stop``, ``ramp ≥ 1``."""
    if ramp < 1 or start < 0 or start + 2 * ramp > stop:
        raise ParameterError(f"need ramp >= 1 and 0 <= start, start + 2*ramp <= stop; got start={start}, "
                         f"stop={stop}, ramp={ramp}")
    f = np.arange(n_frames, dtype=float)
    up = smoothstep((f - start) / ramp)
    down = smoothstep((stop - f) / ramp)
    w = np.minimum(up, down)
    w[(f <= start) | (f >= stop)] = 0.0
    return w


def hold_motion(pose: Pose, n_frames: int, frame_time: float = 1.0 / 30.0) -> Motion:
    """A clip that holds ``pose`` for ``n_frames`` frames (for a class whose file has one frame)."""
    return Motion(pose.skeleton, np.repeat(pose.theta[None, :], n_frames, axis=0), frame_time=frame_time,
                  source="held pose")


def pick_bone(sk: Skeleton, *candidates: str) -> str | None:
    """The first of ``candidates`` the skeleton has (case-insensitive), else ``None``."""
    lower = {n.lower(): n for n in sk.names}
    for c in candidates:
        if c.lower() in lower:
            return lower[c.lower()]
    return None


_NAMES = {
    "right_hand": ("rfingers", "rhand", "rwrist", "RightHandIndex1", "RightHand", "RightWrist"),
    "left_hand": ("lfingers", "lhand", "lwrist", "LeftHandIndex1", "LeftHand", "LeftWrist"),
    "right_foot": ("rtoes", "rfoot", "RightToeBase", "RightToe", "RightFoot"),
    "left_foot": ("ltoes", "lfoot", "LeftToeBase", "LeftToe", "LeftFoot"),
}


def extremities(sk: Skeleton, pose: Pose | ArrayLike | None = None) -> dict[str, str]:
    """Bones for ``right_hand``, ``left_hand``, ``right_foot``, ``left_foot``.

    CMU/ASF and common BVH names first; otherwise the leaves of the tree: the two highest (at
    ``pose``, default the rest pose) are the hands, the two lowest the feet, and of each pair the
    one with the smaller ``x`` is called "right" (a guess; check it on your skeleton).
    """
    out: dict[str, str] = {}
    for key, names in _NAMES.items():
        b = pick_bone(sk, *names)
        if b is not None:
            out[key] = b
    if len(out) == 4:
        return out
    th = theta_of(sk, pose)
    fk = forward_kinematics(sk, th)
    leaves = [n for n in sk.names if not sk.children(n)]
    by_y = sorted(leaves, key=lambda n: float(fk.end_of(n)[1]))
    feet, hands = by_y[:2], by_y[-2:]
    if len(leaves) < 4:
        hands = feet = by_y
    for (r, l), pair in ((("right_hand", "left_hand"), hands), (("right_foot", "left_foot"), feet)):
        by_x = sorted(pair, key=lambda n: float(fk.end_of(n)[0]))
        out.setdefault(r, by_x[0])
        out.setdefault(l, by_x[-1])
    return out


@dataclass(frozen=True)
class MotionIKResult:
    """The edited clip and how well it reached.

    ``motion`` the new clip; ``weights`` ``(n_frames,)``; ``targets`` the blended targets ``t_f``
    ``(n_frames, 3)``; ``error`` ``|t_f − x_f|`` after IK (0 where ``w_f = 0``, length units);
    ``goal_error`` the distance from the hand to the wanted target ``g_f`` in the frames where
    ``w_f = 1``; ``results`` the per-frame :class:`IKResult` (``None`` where untouched).
    """

    motion: Motion
    weights: Array
    targets: Array
    error: Array
    goal_error: Array
    results: tuple[IKResult | None, ...]

    @property
    def frames_solved(self) -> int:
        return sum(r is not None for r in self.results)


def reach_in_motion(sk: Skeleton, motion: Motion, chain: Chain, goal: ArrayLike | Callable[[int], ArrayLike], *,
                    start: int, stop: int, ramp: int, method: str | Callable[..., Array] = DEFAULT_METHOD,
                    pull: float = 0.5,
                    warm_start: bool = False, **solve_kw: object) -> MotionIKResult:
    """Blend a reach for ``goal`` into ``motion`` between frames ``start`` and ``stop``.

    ``goal``: a point ``(3,)``, a path ``(n_frames, 3)``, or a function ``frame → (3,)`` (length
    units). ``chain``: its first end bone is the reaching one (pinned bones stay where each frame
    has them). ``solve_kw`` go to :func:`ikteach.solve` (e.g. ``tol``, ``max_iter``, ``lam``).

    A chain with more DOF than the 3 coordinates it must match has many poses per target; to stay
    close to the recording, each frame starts from its recorded pose (``warm_start=True``: from
    the previous frame's result instead) and, with a method that takes a ``secondary`` goal
    (``pinv_nullspace``; the registry says which), the secondary goal
    ``φ = pull · (θ_recorded − θ)`` pulls the pose back towards the recording inside the null space
    (Buss 2004, eq. 9), so the edit fades out with the weight instead of leaving a changed pose
    behind.
    """
    n = motion.n_frames
    w = blend_weights(n, start, stop, ramp)
    if callable(goal):
        G = np.array([np.asarray(goal(f), dtype=float) for f in range(n)])
    else:
        G = np.asarray(goal, dtype=float)
        G = np.broadcast_to(G, (n, 3)).copy() if G.shape == (3,) else G
    if G.shape != (n, 3):
        raise TargetError(f"goal must be (3,), ({n}, 3) or a function of the frame; got shape {G.shape}")
    fk = forward_kinematics(sk, motion.frames)
    X = fk.end_of(chain.end)
    T = X + w[:, None] * (G - X)
    frames = np.array(motion.frames, dtype=float)
    err = np.zeros(n)
    results: list[IKResult | None] = [None] * n
    correction = np.zeros(sk.n_dof)
    run: Callable[..., IKResult] = solve  # solve_kw go to solve unchanged (it checks them)
    pulls = takes(method, "secondary")  # a method with a secondary goal in the null space
    for f in range(n):
        if w[f] <= 0.0:
            correction[:] = 0.0
            continue
        th0 = frames[f] + (correction if warm_start else 0.0)
        kw = dict(solve_kw)
        if pull > 0 and pulls:
            q_rec = motion.frames[f][chain.dof].copy()
            kw["secondary"] = lambda q, q_rec=q_rec: pull * (q_rec - q)
        r = run(sk, th0, T[f], chain=chain, method=method, **kw)
        frames[f] = r.pose.theta
        correction = r.pose.theta - motion.frames[f]
        err[f] = r.error
        results[f] = r
    new = Motion(sk, frames, frame_numbers=motion.frame_numbers, frame_time=motion.frame_time,
                 source=f"{motion.source or 'clip'} + reach")
    full = w >= 1.0 - 1e-12
    Xn = forward_kinematics(sk, frames[full]).end_of(chain.end) if full.any() else np.zeros((0, 3))
    goal_err = np.linalg.norm(Xn - G[full], axis=-1) if full.any() else np.zeros(0)
    return MotionIKResult(new, w, T, err, goal_err, tuple(results))


def frames_where(weights: Sequence[float] | Array, value: float = 1.0) -> NDArray[np.intp]:
    """Indices of the frames whose weight equals ``value`` (default: the full-reach frames)."""
    return np.flatnonzero(np.isclose(np.asarray(weights, dtype=float), value))
