"""The course homework's problem, from the copies of its files shipped with the package.

The homework (IK on the course skeleton): the chain ``lowerback → rfingers`` of
``nycu_skeleton.asf`` in the posture of ``nycu_IK.amc``, lengths and root translation scaled by
0.4, the target :data:`~ikteach.course.setup.HOMEWORK_TARGET`; stop when ``|t − x| < 1e-3``, at
most 10000 iterations; the SVD pseudoinverse with tolerance ``1e-6``; step 0.5 against 0.0001.
:func:`homework_setup` gives that problem whatever ``IKTEACH_*`` variables say, so a notebook can
show a lesson on the data that shows it.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import numpy as np

from ..errors import IKFileError
from ..io.amc import load_amc
from ..io.asf import load_asf
from .setup import HOMEWORK_TARGET, CourseSetup

HOMEWORK_SCALE = 0.4
HOMEWORK_CHAIN = ("lowerback", "rfingers")


def homework_paths() -> tuple[Path, Path]:
    """``(asf, amc)``: the shipped copies of ``nycu_skeleton.asf`` and ``nycu_IK.amc``."""
    base = Path(str(resources.files("ikteach") / "data" / "homework"))
    return base / "nycu_skeleton.asf", base / "nycu_IK.amc"


def homework_setup() -> CourseSetup:
    """The homework's skeleton, start pose, chain and target (scale 0.4), from the shipped files.

    Raises :class:`~ikteach.errors.IKFileError` when the files are missing (a trimmed install).
    """
    asf, amc = homework_paths()
    for p in (asf, amc):
        if not p.is_file():
            raise IKFileError(str(p), None, "the homework file is not installed with ikteach")
    motion = load_amc(amc, load_asf(asf, scale=HOMEWORK_SCALE))
    sk = motion.skeleton  # the ASF's (with mocapPlayer's added DOF if the AMC says :FORCE-ALL-JOINTS-BE-3DOF)
    start, end = HOMEWORK_CHAIN
    return CourseSetup(sk, motion, motion.pose(0), start, end, np.array(HOMEWORK_TARGET), HOMEWORK_SCALE,
                       str(asf), str(amc), True)
