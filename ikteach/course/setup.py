"""What every notebook opens with: the skeleton, motion, chain and target of this class.

By default the bundled humanoid. A class uses its own files by setting ``IKTEACH_ASF`` (and
optionally ``IKTEACH_AMC``, ``IKTEACH_SCALE``, ``IKTEACH_FRAME``, ``IKTEACH_START``,
``IKTEACH_END``, ``IKTEACH_TARGET="x y z"``) before starting Jupyter. For the course homework
files (``nycu_skeleton.asf`` + ``nycu_IK.amc``, scale 0.4) the defaults are the homework's:
start ``lowerback``, end ``rfingers``, target ``(-0.0692501, 3.85358, -1.63441)``.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..io.amc import load_amc
from ..io.asf import load_asf
from ..io.bundled import default_paths, load_default
from ..io.bvh import load_bvh
from ..kinematics.chain import Chain, default_chain_bones
from ..kinematics.fk import forward_kinematics
from ..model.skeleton import Motion, Pose, Skeleton

HOMEWORK_TARGET = (-0.0692501, 3.85358, -1.63441)


@dataclass(frozen=True)
class CourseSetup:
    """The class's skeleton and defaults (all lengths in skeleton units)."""

    sk: Skeleton
    motion: Motion
    pose: Pose
    start: str
    end: str
    target: NDArray[np.float64]
    scale: float
    asf: str
    amc: str | None
    homework: bool

    @property
    def chain(self) -> Chain:
        return Chain(self.sk, start=self.start, end=self.end)

    def __repr__(self) -> str:
        t = ", ".join(f"{v:.4g}" for v in self.target)
        files = Path(self.asf).name + (" + " + Path(self.amc).name if self.amc else "")
        return (f"CourseSetup({files}, scale {self.scale:g}, {self.start} → {self.end}, target ({t}),"
                f" {self.motion.n_frames} frames)")


def default_bones(sk: Skeleton) -> tuple[str, str]:
    """``lowerback → rfingers`` when the skeleton has them, else the deepest bone's branch from the root's child."""
    return default_chain_bones(sk)


def reachable_target(sk: Skeleton, pose: Pose, start: str, end: str, seed: int = 7,
                     spread: float = 0.35) -> NDArray[np.float64]:
    """A target the chain can surely reach: the end point after a seeded random change of the
    chain's angles (``spread`` radians, kept inside the joint limits)."""
    ch = Chain(sk, start=start, end=end)
    rng = np.random.default_rng(seed)
    th = np.array(pose.theta)
    q = th[ch.dof] + rng.uniform(-spread, spread, ch.n_dof)
    th[ch.dof] = np.clip(q, ch.lower, ch.upper)
    return forward_kinematics(sk, th).end_of(end).copy()


def course_setup() -> CourseSetup:
    """Read the ``IKTEACH_*`` environment variables (or use the bundled humanoid)."""
    asf = os.environ.get("IKTEACH_ASF")
    amc = os.environ.get("IKTEACH_AMC")
    scale = float(os.environ.get("IKTEACH_SCALE", "1") or 1)
    if asf:
        if asf.lower().endswith(".bvh"):
            sk, motion = load_bvh(asf, scale=scale)
            amc = None
        else:
            sk = load_asf(asf, scale=scale)
            motion = load_amc(amc, sk) if amc else Motion(sk, np.zeros((1, sk.n_dof)))
    else:
        sk, motion = load_default(scale=scale)
        asf, amc = (str(p) for p in default_paths())
    frame = int(os.environ.get("IKTEACH_FRAME", "0") or 0)
    pose = motion.pose(min(frame, motion.n_frames - 1))
    start, end = default_bones(sk)
    start = os.environ.get("IKTEACH_START") or start
    end = os.environ.get("IKTEACH_END") or end
    sk.index(start)
    sk.index(end)
    homework = (Path(asf).name == "nycu_skeleton.asf" and abs(scale - 0.4) < 1e-12
                and (start, end) == ("lowerback", "rfingers"))
    env_t = os.environ.get("IKTEACH_TARGET")
    if env_t:
        target = np.array([float(v) for v in env_t.replace(",", " ").split()])
        if target.shape != (3,):
            raise ValueError(f"IKTEACH_TARGET must be three numbers 'x y z', got {env_t!r}")
    elif homework:
        target = np.array(HOMEWORK_TARGET)
    else:
        target = reachable_target(sk, pose, start, end)
    return CourseSetup(sk, motion, pose, start, end, target, scale, str(asf), amc, homework)
