"""Exercises of notebook 11, "Homework 3, reproduced": the chain's Jacobian, an SVD pseudoinverse
with a tolerance, and the IK loop — each compared with the library on the homework's problem.

The three checkers live in :mod:`.homework_jacobian`, :mod:`.homework_pinv` and
:mod:`.homework_loop`; this module holds the problem they share. They name the mistakes of the
course's numbered list (:mod:`.catalogue`) by their symptoms, alone or together.
"""

from __future__ import annotations

import functools
from typing import Any

import numpy as np

from ...errors import IKFileError
from ...kinematics.chain import Chain
from ...model.skeleton import Skeleton
from ..homework import homework_setup
from ..setup import course_setup
from ._check import Array, Hint
from .catalogue import named

__all__ = ["problem", "poses", "single"]


@functools.lru_cache(maxsize=1)
def problem() -> tuple[Skeleton, Array, Chain, Array]:
    """The homework's problem (the class's own, via ``course_setup()``, if its files are missing)."""
    try:
        c = homework_setup()
    except IKFileError:
        c = course_setup()
    return c.sk, c.pose.theta.copy(), c.chain, c.target.copy()


def poses() -> list[Array]:
    """The homework's start pose and two seeded changes of the chain's angles (±0.6 rad)."""
    sk, theta, chain, _ = problem()
    out = [theta.copy()]
    for seed in (11, 12):
        th = theta.copy()
        th[chain.dof] += np.random.default_rng(seed).uniform(-0.6, 0.6, chain.n_dof)
        out.append(th)
    return out


def single(raw: Any, what: str) -> None:
    """A hint when the student's ``what`` came back in single precision (mistake 21, float32)."""
    if getattr(raw, "dtype", None) == np.float32:
        raise Hint(named("float32", f"your {what} is float32, about 7 significant digits, so it cannot "
                         "agree with the library's float64 to the last digit; compute in float64 (NumPy's "
                         "default)"))
