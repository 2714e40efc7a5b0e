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

from ..analysis.targets import reachable_target
from ..errors import ParameterError
from ..io.amc import load_amc
from ..io.asf import load_asf
from ..io.bundled import default_paths, load_default
from ..io.bvh import load_bvh
from ..kinematics.chain import Chain, default_chain_bones
from ..model.skeleton import Motion, Pose, Skeleton
from .chain_choice import chain_note
from .paths import course_file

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
    #: which end (and start) bone the chain took, why, and how to choose another
    chain_note: str = ""

    @property
    def chain(self) -> Chain:
        return Chain(self.sk, start=self.start, end=self.end)

    def __repr__(self) -> str:
        t = ", ".join(f"{v:.4g}" for v in self.target)
        files = Path(self.asf).name + (" + " + Path(self.amc).name if self.amc else "")
        return (f"CourseSetup({files}, scale {self.scale:g}, {self.start} → {self.end}, target ({t}),"
                f" {self.motion.n_frames} frames)")

    def __str__(self) -> str:
        """The one-line summary, then the chain note (what ``print(c)`` shows)."""
        return repr(self) + (f"\n{self.chain_note}" if self.chain_note else "")


def default_bones(sk: Skeleton) -> tuple[str, str]:
    """``lowerback → rfingers`` when the skeleton has them, else the deepest bone's branch from the root's child."""
    return default_chain_bones(sk)


def _env_number(var: str, default: float) -> float:
    """The number in the variable ``var`` (``default`` when unset or empty)."""
    text = os.environ.get(var, "")
    if not text.strip():
        return default
    try:
        return float(text)
    except ValueError:
        raise ParameterError(f"{var} must be a number, got {text!r}") from None


def _env_target(text: str) -> NDArray[np.float64]:
    """``IKTEACH_TARGET="x y z"`` (commas allowed) as a 3-vector."""
    try:
        target = np.array([float(v) for v in text.replace(",", " ").split()])
    except ValueError:
        target = np.zeros(0)
    if target.shape != (3,):
        raise ParameterError(f"IKTEACH_TARGET must be three numbers 'x y z', got {text!r}")
    return target


def _load(asf: str | None, amc: str | None, scale: float) -> tuple[Skeleton, Motion, str, str | None]:
    """The class's skeleton and motion, and the absolute paths they came from."""
    if not asf:
        sk, motion = load_default(scale=scale)
        asf_path, amc_path = (str(p) for p in default_paths())
        return sk, motion, asf_path, amc_path
    asf_file = course_file(asf, "IKTEACH_ASF", "skeleton file")
    if asf_file.suffix.lower() == ".bvh":
        sk, motion = load_bvh(asf_file, scale=scale)
        return sk, motion, str(asf_file), None
    sk = load_asf(asf_file, scale=scale)
    if not amc:
        return sk, Motion(sk, np.zeros((1, sk.n_dof))), str(asf_file), None
    amc_file = course_file(amc, "IKTEACH_AMC", "AMC motion file")
    motion = load_amc(amc_file, sk)
    return motion.skeleton, motion, str(asf_file), str(amc_file)


def course_setup() -> CourseSetup:
    """Read the ``IKTEACH_*`` environment variables (or use the bundled humanoid).

    A relative ``IKTEACH_ASF`` / ``IKTEACH_AMC`` is taken from the folder Jupyter was started in
    (then the working folder and the repository; :func:`ikteach.course.paths.course_file`), so the
    command printed in the notebooks works when pasted at the repository root.
    """
    scale = _env_number("IKTEACH_SCALE", 1.0)
    sk, motion, asf, amc = _load(os.environ.get("IKTEACH_ASF"), os.environ.get("IKTEACH_AMC"), scale)
    frame = int(_env_number("IKTEACH_FRAME", 0))
    pose = motion.pose(min(frame, motion.n_frames - 1))
    start, end = default_bones(sk)
    env_start, env_end = os.environ.get("IKTEACH_START"), os.environ.get("IKTEACH_END")
    start, end = env_start or start, env_end or end
    sk.index(start)
    sk.index(end)
    homework = (Path(asf).name == "nycu_skeleton.asf" and abs(scale - 0.4) < 1e-12
                and (start, end) == ("lowerback", "rfingers"))
    env_t = os.environ.get("IKTEACH_TARGET")
    if env_t:
        target = _env_target(env_t)
    elif homework:
        target = np.array(HOMEWORK_TARGET)
    else:
        target = reachable_target(sk, pose, start, end)
    note = chain_note(sk, start, end, bool(env_start), bool(env_end))
    return CourseSetup(sk, motion, pose, start, end, target, scale, asf, amc, homework, note)
