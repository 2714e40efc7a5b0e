"""The outcome of :func:`ikteach.solve`: a frozen record that says whether it succeeded and why not."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ..kinematics.chain import Chain
from ..model.skeleton import Pose
from .stopping import Reason
from .trace import IKHistory

Array = NDArray[np.float64]


@dataclass(frozen=True)
class IKResult:
    """The outcome of :func:`ikteach.solve`; says honestly whether it succeeded and why not.

    ``pose`` the best pose seen (the last one when converged), ``success`` whether ``|e| < tol``,
    ``reason`` why it stopped (a :data:`ikteach.Reason`; ``message`` says it in words),
    ``iterations`` the steps taken, ``error`` ``|e|`` of ``pose`` (length units), ``history`` the
    trace, ``target`` ``(n_eff, 3)``, ``method`` the rule's name, ``seconds`` the wall time."""

    pose: Pose
    success: bool
    reason: Reason
    iterations: int
    error: float
    history: IKHistory
    target: Array
    chain: Chain
    method: str
    seconds: float = 0.0
    message: str = field(default="")

    @property
    def theta(self) -> Array:
        return self.pose.theta

    def __repr__(self) -> str:
        return (f"IKResult({'success' if self.success else 'failure'}: {self.reason}, "
                f"{self.iterations} iterations, |e| = {self.error:.3g}, method {self.method!r})")
